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
    /// A voxel model with its grid, and the direction its format takes as
    /// up (the grid as read has it at +y).
    Voxels(VoxelModel, UpAxis),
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
            Some(format) => Ok(ModelInput::Voxels(
                io::read(path, format, options.max_cells, options.object)?,
                format.native_up(),
            )),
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
    /// The direction of the input taken as up, after `Auto` is resolved.
    pub up: Option<UpAxis>,
    /// Why that direction.
    pub orientation: Orientation,
    /// The model's size in its own units, before it is turned upright.
    pub size: [f64; 3],
}

/// Why the input stands the way it does.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub enum Orientation {
    /// `--up` (or `grid.up`) named the direction.
    #[default]
    Given,
    /// The format's convention, which stands.
    Convention,
    /// The convention would tip: its centre of mass lies `outside` studs
    /// beyond its footprint (or within `stance::MARGIN` of its edge), so
    /// the side that stands on the largest base was taken.
    Turned {
        /// The format's convention.
        convention: UpAxis,
        /// How far inside the footprint the convention's centre lies, in
        /// studs (negative: outside).
        margin: f64,
    },
    /// No side stands on its own: the convention is kept, and a base is
    /// what holds it.
    NoSideStands,
    /// A voxel model that would tip keeps the up of the editor it was
    /// made in, whose floor is its base; a base is what holds it.
    Authored,
}

impl Orientation {
    /// What happened, in words, for the summary: "" when it was given.
    pub fn describe(self, up: UpAxis) -> String {
        match self {
            Orientation::Given => String::new(),
            Orientation::Convention => format!("{} up, the format's convention", up.name()),
            Orientation::Turned { convention, margin } => format!(
                "{} up: stood on {} (the format's convention) its centre of mass would lie {:.1} studs {} its footprint, so it is stood on the side that stands on the largest base",
                up.name(),
                convention.name(),
                margin.abs(),
                if margin < 0.0 {
                    "outside"
                } else {
                    "only inside the edge of"
                }
            ),
            Orientation::Authored => format!(
                "{} up, as it was made: a voxel model is not turned over",
                up.name()
            ),
            Orientation::NoSideStands => format!(
                "{} up, the format's convention: no side of the model stands on its own",
                up.name()
            ),
        }
    }
}
