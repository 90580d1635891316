//! Loading what the user points the tool at: a mesh or a voxel model.

use crate::mesh::{self, MeshError, TriangleMesh};
use crate::voxel::io::{self, VoxelFormat, VoxelIoError, VoxelModel};
use std::path::{Path, PathBuf};

/// A loaded input, before voxelization.
#[derive(Debug, Clone)]
pub enum ModelInput {
    Mesh(TriangleMesh),
    Voxels(VoxelModel),
}

#[derive(Debug, thiserror::Error)]
pub enum InputError {
    #[error("{path}: no such file\n  fix: check the path; the sample models are in assets/models/")]
    Missing { path: PathBuf },
    #[error(
        "{path}: unsupported file type\n  fix: give a mesh (.obj) or a voxel model (.vox, .binvox, .json)"
    )]
    UnknownFormat { path: PathBuf },
    #[error(transparent)]
    Mesh(#[from] MeshError),
    #[error(transparent)]
    Voxels(#[from] VoxelIoError),
}

/// Loads a mesh or voxel model; a voxel grid over `max_cells` cells (or the
/// free memory) is refused before it is allocated.
pub fn load(path: &Path, max_cells: u64) -> Result<ModelInput, InputError> {
    if !path.exists() {
        return Err(InputError::Missing { path: path.into() });
    }
    if path.is_dir() {
        return Err(MeshError::Directory { path: path.into() }.into());
    }
    let is_obj = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("obj"));
    if is_obj {
        return Ok(ModelInput::Mesh(mesh::load_obj(path)?));
    }
    match VoxelFormat::from_path(path) {
        Some(format) => Ok(ModelInput::Voxels(io::read(path, format, max_cells)?)),
        None => Err(InputError::UnknownFormat { path: path.into() }),
    }
}
