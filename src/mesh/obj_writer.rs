//! Writing a triangle mesh as Wavefront OBJ, for the generated sample models.

use super::TriangleMesh;
use std::fmt::Write;

/// An OBJ file and the MTL file it names, when the mesh has materials.
pub struct ObjFiles {
    /// The OBJ text.
    pub obj: String,
    /// The MTL text, when the mesh has materials.
    pub mtl: Option<String>,
}

/// The mesh's geometry alone.
pub fn to_obj(mesh: &TriangleMesh, comment: &str) -> String {
    to_obj_with_materials(mesh, comment, "unused.mtl", "png").obj
}

/// The mesh with its vertex colours (`v x y z r g b`), texture coordinates
/// and materials. The OBJ names `mtl_name` as its material file; a material
/// with a texture names it `NAME.EXT` (`texture_ext`: `png`, `tga`, …),
/// which the caller writes beside it.
pub fn to_obj_with_materials(
    mesh: &TriangleMesh,
    comment: &str,
    mtl_name: &str,
    texture_ext: &str,
) -> ObjFiles {
    let mut out = String::new();
    for line in comment.lines() {
        let _ = writeln!(out, "# {line}");
    }
    let has_materials = !mesh.materials.is_empty();
    if has_materials {
        let _ = writeln!(out, "mtllib {mtl_name}");
    }
    for (i, p) in mesh.positions.iter().enumerate() {
        match mesh.vertex_colors.get(i).copied().flatten() {
            Some([r, g, b]) => {
                let _ = writeln!(
                    out,
                    "v {:.6} {:.6} {:.6} {r:.4} {g:.4} {b:.4}",
                    p.x, p.y, p.z
                );
            }
            None => {
                let _ = writeln!(out, "v {:.6} {:.6} {:.6}", p.x, p.y, p.z);
            }
        }
    }
    let has_uv = !mesh.texcoords.is_empty();
    if has_uv {
        for t in &mesh.texcoords {
            let [u, v] = t.unwrap_or([0.0, 0.0]);
            let _ = writeln!(out, "vt {u:.6} {v:.6}");
        }
    }
    let mut current = None;
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let material = mesh.material.get(t).copied().flatten();
        if has_materials && material != current {
            if let Some(m) = material {
                let _ = writeln!(out, "usemtl {}", mesh.materials[m as usize].name);
            }
            current = material;
        }
        let [a, b, c] = tri.map(|v| v + 1);
        if has_uv {
            let _ = writeln!(out, "f {a}/{a} {b}/{b} {c}/{c}");
        } else {
            let _ = writeln!(out, "f {a} {b} {c}");
        }
    }
    let mtl = has_materials.then(|| {
        let mut mtl = String::new();
        for line in comment.lines() {
            let _ = writeln!(mtl, "# {line}");
        }
        for m in &mesh.materials {
            let [r, g, b] = m.diffuse;
            let _ = writeln!(mtl, "newmtl {}\nKd {r:.4} {g:.4} {b:.4}", m.name);
            if m.texture.is_some() {
                let _ = writeln!(mtl, "map_Kd {}.{texture_ext}", m.name);
            }
        }
        mtl
    });
    ObjFiles { obj: out, mtl }
}
