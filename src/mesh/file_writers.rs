//! Writing a mesh as STL (binary and ASCII), PLY (ASCII and binary) and
//! glTF (JSON with a separate buffer, and GLB): the sample models in every
//! format the tool reads, for the benchmark's format rows and the tests.

use super::TriangleMesh;
use glam::DVec3;

fn triangles(m: &TriangleMesh) -> Vec<[DVec3; 3]> {
    (0..m.triangles.len()).map(|t| m.triangle(t)).collect()
}

/// Binary STL: an 80-byte header, the facet count, 50 bytes a facet.
pub fn binary_stl(m: &TriangleMesh) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(m.triangles.len() as u32).to_le_bytes());
    for t in triangles(m) {
        out.extend_from_slice(&[0u8; 12]);
        for p in t {
            for c in p.to_array() {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// ASCII STL.
pub fn ascii_stl(m: &TriangleMesh) -> String {
    let mut out = String::from("solid ell\n");
    for t in triangles(m) {
        out.push_str("facet normal 0 0 0\nouter loop\n");
        for p in t {
            out.push_str(&format!("vertex {} {} {}\n", p.x, p.y, p.z));
        }
        out.push_str("endloop\nendfacet\n");
    }
    out.push_str("endsolid ell\n");
    out
}

fn ply_header(m: &TriangleMesh, format: &str, colour: bool, faces: usize) -> String {
    let colours = if colour {
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    } else {
        ""
    };
    format!(
        "ply\nformat {format} 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n{colours}element face {faces}\nproperty list uchar int vertex_indices\nend_header\n",
        m.positions.len()
    )
}

/// ASCII PLY, each vertex in `colour` when one is given.
pub fn ascii_ply(m: &TriangleMesh, colour: Option<[u8; 3]>) -> String {
    let mut out = ply_header(m, "ascii", colour.is_some(), m.triangles.len());
    for p in &m.positions {
        out.push_str(&format!("{} {} {}", p.x, p.y, p.z));
        if let Some([r, g, b]) = colour {
            out.push_str(&format!(" {r} {g} {b}"));
        }
        out.push('\n');
    }
    for t in &m.triangles {
        out.push_str(&format!("3 {} {} {}\n", t[0], t[1], t[2]));
    }
    out
}

/// Binary little-endian PLY.
pub fn binary_ply(m: &TriangleMesh) -> Vec<u8> {
    let mut out = ply_header(m, "binary_little_endian", false, m.triangles.len()).into_bytes();
    for p in &m.positions {
        for c in p.to_array() {
            out.extend_from_slice(&(c as f32).to_le_bytes());
        }
    }
    for t in &m.triangles {
        out.push(3);
        for i in t {
            out.extend_from_slice(&(*i as i32).to_le_bytes());
        }
    }
    out
}

/// The buffer of a glTF: positions (f32 × 3), then indices (u32).
pub fn gltf_buffer(m: &TriangleMesh) -> Vec<u8> {
    let mut out = Vec::new();
    for p in &m.positions {
        for c in p.to_array() {
            out.extend_from_slice(&(c as f32).to_le_bytes());
        }
    }
    for t in &m.triangles {
        for i in t {
            out.extend_from_slice(&i.to_le_bytes());
        }
    }
    out
}

/// The glTF JSON; `uri` names the buffer (`None` for a GLB's own chunk).
/// The glTF JSON of `m` with one material of linear `color`; `uri` names
/// the buffer file (`None` for a GLB's own chunk); `index_count` overrides
/// the index accessor's count (a test of accessors that do not fit).
pub fn gltf_json(
    m: &TriangleMesh,
    uri: Option<&str>,
    color: [f32; 4],
    index_count: Option<usize>,
) -> String {
    let (lo, hi) = m.bounds().unwrap();
    let n = m.positions.len();
    let positions = n * 12;
    let indices = m.triangles.len() * 12;
    let uri = uri.map_or(String::new(), |u| format!(r#""uri": "{u}", "#));
    format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
 "nodes": [{{"mesh": 0, "name": "ell"}}],
 "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1, "material": 0}}]}}],
 "materials": [{{"pbrMetallicRoughness": {{"baseColorFactor": [{}, {}, {}, {}]}}}}],
 "buffers": [{{{uri}"byteLength": {}}}],
 "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": {positions}}}, {{"buffer": 0, "byteOffset": {positions}, "byteLength": {indices}}}],
 "accessors": [{{"bufferView": 0, "componentType": 5126, "count": {n}, "type": "VEC3", "min": [{}, {}, {}], "max": [{}, {}, {}]}},
               {{"bufferView": 1, "componentType": 5125, "count": {}, "type": "SCALAR"}}]}}"#,
        color[0],
        color[1],
        color[2],
        color[3],
        positions + indices,
        lo.x,
        lo.y,
        lo.z,
        hi.x,
        hi.y,
        hi.z,
        index_count.unwrap_or(m.triangles.len() * 3)
    )
}

/// GLB: the glTF JSON and its buffer in one file.
pub fn glb(m: &TriangleMesh) -> Vec<u8> {
    let mut json = gltf_json(m, None, [1.0; 4], None).into_bytes();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let mut bin = gltf_buffer(m);
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::new();
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}
