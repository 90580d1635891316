//! OBJ input through tobj: every object and group, triangulated, with each
//! triangle's material (MTL `Kd` and `map_Kd`), texture coordinates and
//! vertex colours (`v x y z r g b`).

use super::mtl::{MtlMaterial, read_mtl};
use super::{Material, MeshError, References, Texture, TriangleMesh, load_texture};
use glam::DVec3;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Loads every object and group of the OBJ, or only those named `object`;
/// its material file and textures are read where `references` allows.
pub fn load_obj(
    path: &Path,
    object: Option<&str>,
    references: References,
) -> Result<TriangleMesh, MeshError> {
    if path.is_dir() {
        return Err(MeshError::Directory { path: path.into() });
    }
    // Read the bytes ourselves so that a missing file and a parse error are
    // told apart, and materials resolve relative to the OBJ.
    let bytes = crate::bounded_file::read_bounded(path, super::MAX_FILE_BYTES).map_err(|e| {
        MeshError::Open {
            path: path.into(),
            reason: e.to_string(),
        }
    })?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    // Materials go through our own defensive reader (tobj's panics on some
    // broken files); a missing or broken .mtl only loses colours.
    let read = RefCell::new(Vec::<MtlMaterial>::new());
    let warnings = RefCell::new(Vec::<String>::new());
    let (models, _) = tobj::load_obj_buf(&mut bytes.as_slice(), &options, |mtl| {
        let found = match references
            .resolve(&dir, Path::new(mtl))
            .map_err(|e| format!("{}: the material file {e}", path.display()))
            .and_then(|p| read_mtl(&p))
        {
            Ok((found, w)) => {
                warnings.borrow_mut().extend(w);
                found
            }
            Err(w) => {
                warnings
                    .borrow_mut()
                    .push(format!("{w}; colours from it are lost"));
                Vec::new()
            }
        };
        let mut read = read.borrow_mut();
        let mut names: HashMap<String, usize> = HashMap::new();
        let mut list = Vec::new();
        // tobj offsets these indices by the materials it already has, which
        // are the ones in `read`.
        for m in found {
            names.insert(m.name.clone(), list.len());
            list.push(tobj::Material {
                name: m.name.clone(),
                ..Default::default()
            });
            read.push(m);
        }
        Ok((list, names.into_iter().collect()))
    })
    .map_err(|e| MeshError::Parse {
        path: path.into(),
        format: "OBJ",
        reason: e.to_string(),
    })?;
    let mut warnings = warnings.into_inner();
    let materials = load_textures(read.into_inner(), &dir, references, &mut warnings);

    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    let mut material = Vec::new();
    let mut texcoords = Vec::new();
    let mut vertex_colors = Vec::new();
    if let Some(name) = object
        && !models.iter().any(|m| m.name == name)
    {
        let mut names: Vec<&str> = models.iter().map(|m| m.name.as_str()).collect();
        names.dedup();
        return Err(MeshError::NoSuchObject {
            path: path.into(),
            name: name.into(),
            known: format!("the objects {}", names.join(", ")),
        });
    }
    for model in models.iter().filter(|m| object.is_none_or(|o| m.name == o)) {
        let mesh = &model.mesh;
        let base = positions.len() as u32;
        let n = mesh.positions.len() / 3;
        positions.extend(
            mesh.positions
                .chunks_exact(3)
                .map(|p| DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)),
        );
        if mesh.texcoords.len() == 2 * n {
            texcoords.resize(base as usize, None);
            texcoords.extend(mesh.texcoords.chunks_exact(2).map(|t| Some([t[0], t[1]])));
        }
        if mesh.vertex_color.len() == 3 * n {
            vertex_colors.resize(base as usize, None);
            vertex_colors.extend(
                mesh.vertex_color
                    .chunks_exact(3)
                    .map(|c| Some([c[0], c[1], c[2]])),
            );
        }
        let id = mesh
            .material_id
            .filter(|&m| m < materials.len())
            .map(|m| m as u32);
        for tri in mesh.indices.chunks_exact(3) {
            triangles.push([tri[0] + base, tri[1] + base, tri[2] + base]);
            material.push(id);
        }
    }
    if !texcoords.is_empty() {
        texcoords.resize(positions.len(), None);
    }
    if !vertex_colors.is_empty() {
        vertex_colors.resize(positions.len(), None);
    }
    let mut mesh = TriangleMesh::from_painted_triangles(positions, triangles, material);
    mesh.materials = materials;
    mesh.texcoords = texcoords;
    mesh.vertex_colors = vertex_colors;
    mesh.warnings = warnings;
    if mesh.triangles.is_empty() {
        return Err(MeshError::Empty {
            path: path.into(),
            skipped: mesh.skipped,
        });
    }
    Ok(mesh)
}

/// Turns the MTL materials into the mesh's, decoding each texture once; a
/// texture that cannot be used is a warning, and its material keeps `Kd`.
fn load_textures(
    read: Vec<MtlMaterial>,
    dir: &Path,
    references: References,
    warnings: &mut Vec<String>,
) -> Vec<Material> {
    let mut decoded: HashMap<PathBuf, Option<Arc<Texture>>> = HashMap::new();
    read.into_iter()
        .map(|m| {
            let texture = m.texture.and_then(|path| {
                decoded
                    .entry(path.clone())
                    .or_insert_with(|| {
                        match references
                            .check(dir, path.clone())
                            .map_err(|e| e.to_string())
                            .and_then(|p| load_texture(&p).map_err(|e| e.to_string()))
                        {
                            Ok(t) => Some(Arc::new(t)),
                            Err(e) => {
                                warnings.push(format!(
                                    "{e}; material `{}` keeps its Kd colour",
                                    m.name
                                ));
                                None
                            }
                        }
                    })
                    .clone()
            });
            Material {
                name: m.name,
                diffuse: m.diffuse,
                texture,
            }
        })
        .collect()
}
