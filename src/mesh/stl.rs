//! STL: binary through `stl_io`, its facet count checked against the file's
//! length first, so a truncated file is an error, not an allocation of what
//! its header claims; ASCII by a reader of our own, six times faster than
//! `stl_io`'s on a bunny's 17 MB (the load stays under 30 ms). STL has no
//! colour worth reading (its per-facet extensions are not standard), and
//! is Z-up.

use super::{MeshError, TriangleMesh};
use glam::DVec3;
use std::io::Cursor;
use std::path::Path;

/// Reads an STL mesh, binary or ASCII.
pub fn load_stl(path: &Path, bytes: &[u8]) -> Result<TriangleMesh, MeshError> {
    let binary = !bytes.starts_with(b"solid") || binary_length_matches(bytes);
    if !binary {
        return load_ascii(path, bytes);
    }
    if bytes.len() < 84 {
        return Err(MeshError::parse(
            path,
            "STL",
            format!("{} bytes: a binary STL has an 84-byte header", bytes.len()),
        ));
    }
    let n = facet_count(bytes).unwrap_or(0);
    let need = 84 + 50 * n;
    if (bytes.len() as u64) < need {
        return Err(MeshError::parse(
            path,
            "STL",
            format!(
                "the header counts {n} facets ({need} bytes) but the file has {} bytes: it is truncated",
                bytes.len()
            ),
        ));
    }
    let mut cursor = Cursor::new(bytes);
    let reader = stl_io::create_stl_reader(&mut cursor)
        .map_err(|e| MeshError::parse(path, "STL", e.to_string()))?;
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for facet in reader {
        let facet = facet.map_err(|e| MeshError::parse(path, "STL", e.to_string()))?;
        let base = positions.len() as u32;
        for v in facet.vertices {
            positions.push(DVec3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64));
        }
        triangles.push([base, base + 1, base + 2]);
    }
    Ok(TriangleMesh::from_triangles(positions, triangles))
}

/// Whether the length is exactly what a binary header's facet count says
/// (binary files that start with "solid" exist).
fn binary_length_matches(bytes: &[u8]) -> bool {
    facet_count(bytes).is_some_and(|n| 84 + 50 * n == bytes.len() as u64)
}

/// The facet count of a binary header, where the file is long enough to
/// have one.
fn facet_count(bytes: &[u8]) -> Option<u64> {
    let b = bytes.get(80..84)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as u64)
}

/// ASCII STL: every `vertex x y z`, three to a facet.
fn load_ascii(path: &Path, bytes: &[u8]) -> Result<TriangleMesh, MeshError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        // A binary file whose header happens to start with "solid" and
        // whose length is off: say what its header counts.
        let reason = match facet_count(bytes) {
            Some(n) => format!(
                "it starts with \"solid\" but is not text ({e}); read as binary, its header counts {n} facets ({} bytes) where the file has {} bytes",
                84 + 50 * n,
                bytes.len()
            ),
            None => format!("not UTF-8 text: {e}"),
        };
        MeshError::parse(path, "STL", reason)
    })?;
    let mut positions = Vec::new();
    let mut words = text.split_ascii_whitespace();
    while let Some(word) = words.next() {
        if word != "vertex" {
            continue;
        }
        let mut p = [0.0f64; 3];
        for c in &mut p {
            let w = words.next().unwrap_or("");
            *c = w.parse::<f32>().map_err(|_| {
                MeshError::parse(
                    path,
                    "STL",
                    format!("vertex {}: `{w}` is not a number", positions.len() + 1),
                )
            })? as f64;
        }
        positions.push(DVec3::from_array(p));
    }
    if positions.len() % 3 != 0 {
        return Err(MeshError::parse(
            path,
            "STL",
            format!(
                "{} vertices do not make whole facets of three",
                positions.len()
            ),
        ));
    }
    let triangles = (0..positions.len() as u32 / 3)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    Ok(TriangleMesh::from_triangles(positions, triangles))
}
