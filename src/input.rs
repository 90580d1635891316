//! Loading what the user points the tool at: a mesh (OBJ, STL, PLY,
//! glTF/GLB) or a voxel model (MagicaVoxel `.vox`, `.binvox`, JSON), by
//! extension.

use crate::config::{Settings, UpAxis};
use crate::mesh::{self, MeshError, TriangleMesh};
use crate::voxel::io::{self, VoxelFormat, VoxelIoError, VoxelModel};
use std::path::{Path, PathBuf};

/// A loaded input, before voxelization.
#[derive(Debug, Clone)]
pub enum ModelInput {
    /// A mesh and the axis that points up by its format's convention.
    Mesh(TriangleMesh, UpAxis),
    /// A voxel model with its grid.
    Voxels(VoxelModel),
}

/// The extensions `load` reads, for messages.
pub const SUPPORTED: &str =
    ".obj, .stl, .ply, .gltf, .glb (meshes), .vox, .binvox, .json (voxel models)";

/// What `load` needs besides the path.
#[derive(Debug, Clone, Copy)]
pub struct LoadOptions<'a> {
    /// The memory guard's cell budget for voxel files.
    pub max_cells: u64,
    /// Only the object (OBJ group, glTF node, `.vox` model) of this name.
    pub object: Option<&'a str>,
    /// Which files the model may name (material files, textures, buffers).
    pub references: mesh::References,
}

impl<'a> LoadOptions<'a> {
    /// What loading the input needs of `settings`: the cell budget and the
    /// object.
    pub fn of(settings: &'a Settings) -> Self {
        Self {
            max_cells: settings.config.grid.max_cells,
            object: settings.object.as_deref(),
            references: if settings.confine {
                mesh::References::Confined
            } else {
                mesh::References::Anywhere
            },
        }
    }
}

/// A model that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The file does not exist.
    #[error("{path}: no such file\n  fix: check the path; the sample models are in assets/models/")]
    Missing {
        /// The file.
        path: PathBuf,
    },
    /// The file's extension names no format the tool reads.
    #[error("{path}: unsupported file type\n  fix: give one of {SUPPORTED}")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The mesh file cannot be read.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// The voxel file cannot be read.
    #[error(transparent)]
    Voxels(#[from] VoxelIoError),
}

/// Loads a mesh or voxel model; a voxel grid over the cell budget (or the
/// free memory) is refused before it is allocated.
pub fn load(path: &Path, options: LoadOptions) -> Result<ModelInput, InputError> {
    if !path.exists() {
        return Err(InputError::Missing { path: path.into() });
    }
    if path.is_dir() {
        return Err(MeshError::Directory { path: path.into() }.into());
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let mesh = |load: &dyn Fn(&Path, &[u8], Option<&str>) -> Result<TriangleMesh, MeshError>,
                up| {
        let bytes = read_mesh(path)?;
        let mesh = load(path, &bytes, options.object)?;
        if mesh.triangles.is_empty() {
            return Err(MeshError::Empty {
                path: path.into(),
                skipped: mesh.skipped,
            }
            .into());
        }
        Ok(ModelInput::Mesh(mesh, up))
    };
    match ext.as_str() {
        "obj" => Ok(ModelInput::Mesh(
            mesh::load_obj(path, options.object, options.references)?,
            UpAxis::Y,
        )),
        "stl" => mesh(
            &|p, b, o| no_objects(p, o).and_then(|()| mesh::load_stl(p, b)),
            UpAxis::Z,
        ),
        "ply" => mesh(
            &|p, b, o| no_objects(p, o).and_then(|()| mesh::load_ply(p, b)),
            UpAxis::Y,
        ),
        "gltf" | "glb" => mesh(
            &|p, b, o| mesh::load_gltf(p, b, o, options.references),
            UpAxis::Y,
        ),
        _ => match VoxelFormat::from_path(path) {
            Some(format) => Ok(ModelInput::Voxels(io::read(
                path,
                format,
                options.max_cells,
                options.object,
            )?)),
            None => Err(InputError::UnknownFormat { path: path.into() }),
        },
    }
}

/// STL and PLY hold one object: `--object` has nothing to pick.
fn no_objects(path: &Path, object: Option<&str>) -> Result<(), MeshError> {
    match object {
        Some(name) => Err(MeshError::NoSuchObject {
            path: path.into(),
            name: name.into(),
            known: "one unnamed object".into(),
        }),
        None => Ok(()),
    }
}

fn read_mesh(path: &Path) -> Result<Vec<u8>, MeshError> {
    crate::bounded_file::read_bounded(path, mesh::MAX_FILE_BYTES).map_err(|e| MeshError::Open {
        path: path.into(),
        reason: e.to_string(),
    })
}

/// What the input held.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InputStats {
    /// Triangles used (zero for voxel input).
    pub triangles: usize,
    /// Triangles skipped as degenerate or not finite.
    pub skipped_triangles: usize,
    /// Whether the input was a voxel model rather than a mesh.
    pub from_voxels: bool,
    /// The axis taken as up (meshes), after `Auto` is resolved.
    pub up: Option<UpAxis>,
    /// The model's size in its own units, before it is turned upright.
    pub size: [f64; 3],
}
