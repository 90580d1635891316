use std::path::PathBuf;

/// Why a mesh file could not be loaded, naming the file and what to do.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file cannot be opened.
    #[error("{path}: the file {reason}\n  fix: check the path; give a regular mesh file")]
    Open {
        /// The file.
        path: PathBuf,
        /// What went wrong, as the system or the parser said it.
        reason: String,
    },
    /// The path names a directory.
    #[error(
        "{path}: is a directory\n  fix: pass a mesh file (.obj, .stl, .ply, .gltf, .glb) or a voxel file (.vox, .binvox, .json)"
    )]
    Directory {
        /// The directory.
        path: PathBuf,
    },
    /// The file is not valid in its format.
    #[error(
        "{path}: not a valid {format} file: {reason}\n  fix: export the model again as {format}"
    )]
    Parse {
        /// The file.
        path: PathBuf,
        /// The format it was read as.
        format: &'static str,
        /// What went wrong, as the system or the parser said it.
        reason: String,
    },
    /// The file has no triangle a model can be made of.
    #[error(
        "{path}: no usable triangle ({skipped} degenerate or non-finite skipped)\n  fix: the file must contain faces with at least three distinct vertices"
    )]
    Empty {
        /// The file.
        path: PathBuf,
        /// Faces skipped as degenerate or non-finite.
        skipped: usize,
    },
    /// `--object` names an object the file does not have.
    #[error(
        "{path}: no object is named `{name}`; it has {known}\n  fix: pick one of them with --object, or leave --object out to load them all"
    )]
    NoSuchObject {
        /// The file.
        path: PathBuf,
        /// The object asked for.
        name: String,
        /// The objects the file has.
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
