use std::path::PathBuf;

/// Why a mesh file could not be loaded, naming the file and what to do.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("{path}: cannot open: {reason}\n  fix: check the path")]
    Open { path: PathBuf, reason: String },
    #[error(
        "{path}: is a directory\n  fix: pass a mesh file (.obj, .stl, .ply, .gltf, .glb) or a voxel file (.vox, .binvox, .json)"
    )]
    Directory { path: PathBuf },
    #[error(
        "{path}: not a valid {format} file: {reason}\n  fix: export the model again as {format}"
    )]
    Parse {
        path: PathBuf,
        format: &'static str,
        reason: String,
    },
    #[error(
        "{path}: no usable triangle ({skipped} degenerate or non-finite skipped)\n  fix: the file must contain faces with at least three distinct vertices"
    )]
    Empty { path: PathBuf, skipped: usize },
    #[error(
        "{path}: no object is named `{name}`; it has {known}\n  fix: pick one of them with --object, or leave --object out to load them all"
    )]
    NoSuchObject {
        path: PathBuf,
        name: String,
        known: String,
    },
}

impl MeshError {
    /// A parse error of `format` in the file at `path`.
    pub fn parse(path: &std::path::Path, format: &'static str, reason: impl Into<String>) -> Self {
        Self::Parse {
            path: path.into(),
            format,
            reason: reason.into(),
        }
    }
}
