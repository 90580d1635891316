//! OBJ input through tobj: every object and group, triangulated, with each
//! triangle's material diffuse colour.

use super::TriangleMesh;
use glam::DVec3;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("{path}: cannot open: {reason}\n  fix: check the path")]
    Open { path: PathBuf, reason: String },
    #[error(
        "{path}: is a directory\n  fix: pass a mesh file (.obj) or a voxel file (.vox, .binvox, .json)"
    )]
    Directory { path: PathBuf },
    #[error(
        "{path}: not a valid OBJ file: {reason}\n  fix: export the model again as a Wavefront OBJ"
    )]
    Parse { path: PathBuf, reason: String },
    #[error(
        "{path}: no usable triangle ({skipped} degenerate or non-finite skipped)\n  fix: the file must contain faces (`f` lines) with at least three distinct vertices"
    )]
    Empty { path: PathBuf, skipped: usize },
}

pub fn load_obj(path: &Path) -> Result<TriangleMesh, MeshError> {
    if path.is_dir() {
        return Err(MeshError::Directory { path: path.into() });
    }
    // Read the bytes ourselves so that a missing file and a parse error are
    // told apart, and materials resolve relative to the OBJ.
    let bytes = std::fs::read(path).map_err(|e| MeshError::Open {
        path: path.into(),
        reason: e.to_string(),
    })?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let (models, materials) = tobj::load_obj_buf(&mut bytes.as_slice(), &options, |mtl| {
        tobj::load_mtl(dir.join(mtl))
    })
    .map_err(|e| MeshError::Parse {
        path: path.into(),
        reason: e.to_string(),
    })?;
    // A missing or broken .mtl only loses colours, never the shape.
    let materials = materials.unwrap_or_default();

    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    let mut colors = Vec::new();
    for model in &models {
        let mesh = &model.mesh;
        let base = positions.len() as u32;
        positions.extend(
            mesh.positions
                .chunks_exact(3)
                .map(|p| DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)),
        );
        let color = mesh
            .material_id
            .and_then(|id| materials.get(id))
            .and_then(|m| m.diffuse);
        for tri in mesh.indices.chunks_exact(3) {
            triangles.push([tri[0] + base, tri[1] + base, tri[2] + base]);
            colors.push(color);
        }
    }
    let mesh = TriangleMesh::from_colored_triangles(positions, triangles, colors);
    if mesh.triangles.is_empty() {
        return Err(MeshError::Empty {
            path: path.into(),
            skipped: mesh.skipped,
        });
    }
    Ok(mesh)
}
