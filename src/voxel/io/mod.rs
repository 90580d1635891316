//! Voxel files: the project's JSON, MagicaVoxel `.vox` and `.binvox`, read
//! and written by extension.

mod binvox;
mod json;
mod magica;

use super::grid::{GridError, GridSpec, VoxelGrid};
use crate::config::UpAxis;
use bevy::platform::collections::HashMap;
use glam::{DVec3, UVec3};
use std::path::{Path, PathBuf};

/// A grid with its placement and, where the file has them, the sRGB
/// colour of its cells, as read from or written to a voxel file.
#[derive(Debug, Clone, PartialEq)]
pub struct VoxelModel {
    /// Where the grid sits in model space.
    pub spec: GridSpec,
    /// The occupied cells.
    pub grid: VoxelGrid,
    /// Colours of occupied cells; empty when the model has none.
    pub colors: HashMap<UVec3, [u8; 3]>,
}

impl VoxelModel {
    /// A model without colour.
    pub fn uncolored(spec: GridSpec, grid: VoxelGrid) -> Self {
        Self {
            spec,
            grid,
            colors: HashMap::new(),
        }
    }

    /// The model stood on another side: read with its format's `native`
    /// up direction, turned so that the file's `up` points up instead.
    /// Every cell keeps its colour; nothing is mirrored.
    pub fn turned(&self, native: UpAxis, up: UpAxis) -> Self {
        let turn = |p: DVec3| up.turn(native.unturn(p));
        // A turn is linear: the grid's far corner goes to `far`, its near
        // one stays at the origin.
        let far = turn(self.grid.dims().as_dvec3());
        let lo = far.min(DVec3::ZERO);
        let dims = far.abs().round().as_uvec3();
        let cell = |c: UVec3| (turn(c.as_dvec3() + 0.5) - lo).floor().as_uvec3();
        let grid = VoxelGrid::from_cells(dims, self.grid.occupied().map(cell));
        let colors = self
            .colors
            .iter()
            .map(|(&c, &rgb)| (cell(c), rgb))
            .collect();
        let size = turn(self.spec.voxel_size).abs();
        let spec = GridSpec {
            dims,
            origin: self.spec.origin,
            voxel_size: size,
        };
        Self { spec, grid, colors }
    }
}

/// A voxel file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VoxelFormat {
    /// The project's own JSON: dimensions, placement and cells.
    Json,
    /// MagicaVoxel's `.vox`, with its palette.
    MagicaVoxel,
    /// `.binvox`, as binvox and many tools write it.
    Binvox,
}

impl VoxelFormat {
    /// The direction the format's grid, as read, takes as up: MagicaVoxel
    /// is z-up and read turned to y-up; JSON and binvox are y-up.
    pub fn native_up(self) -> UpAxis {
        match self {
            Self::MagicaVoxel => UpAxis::Z,
            Self::Json | Self::Binvox => UpAxis::Y,
        }
    }

    /// The format a file's extension names; `None` for others.
    pub fn from_path(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "json" => Some(Self::Json),
            "vox" => Some(Self::MagicaVoxel),
            "binvox" => Some(Self::Binvox),
            _ => None,
        }
    }
}

/// Why a reader refused its bytes.
#[derive(Debug)]
pub(crate) enum ReadError {
    /// Not a valid file of the format.
    Bad(String),
    /// A valid file whose grid the memory guard refuses.
    Grid(GridError),
}

impl From<String> for ReadError {
    fn from(s: String) -> Self {
        Self::Bad(s)
    }
}

impl From<&str> for ReadError {
    fn from(s: &str) -> Self {
        Self::Bad(s.to_string())
    }
}

impl From<GridError> for ReadError {
    fn from(e: GridError) -> Self {
        Self::Grid(e)
    }
}

/// A voxel file that cannot be read or written.
#[derive(Debug, thiserror::Error)]
pub enum VoxelIoError {
    /// The file cannot be read.
    #[error("{path}: the file {reason}\n  fix: check the path; give a regular voxel file")]
    Read {
        /// The file.
        path: PathBuf,
        /// What went wrong, as the system or the parser said it.
        reason: String,
    },
    /// The file is not valid in its format.
    #[error("{path}: not a valid {format} file: {reason}\n  fix: {fix}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The format it was read as.
        format: &'static str,
        /// What went wrong, as the system or the parser said it.
        reason: String,
        /// What to do about it.
        fix: &'static str,
    },
    /// The file's grid is refused by the memory guard.
    #[error("{path}: {source}")]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Why the grid is refused.
        source: GridError,
    },
    /// The file cannot be written.
    #[error("{path}: {reason}\n  fix: {fix}")]
    Unwritable {
        /// The file.
        path: PathBuf,
        /// What went wrong, as the system or the parser said it.
        reason: String,
        /// What to do about it.
        fix: &'static str,
    },
}

/// The largest voxel file read.
const MAX_FILE_BYTES: u64 = 2 << 30;

/// Reads a voxel file; a grid over `max_cells` cells, or over the free
/// memory, is refused before it is allocated.
///
/// `object` picks one object of a `.vox` scene by name; the other formats
/// hold one and refuse it.
pub fn read(
    path: &Path,
    format: VoxelFormat,
    max_cells: u64,
    object: Option<&str>,
) -> Result<VoxelModel, VoxelIoError> {
    let bytes = crate::bounded_file::read_bounded(path, MAX_FILE_BYTES).map_err(|e| {
        VoxelIoError::Read {
            path: path.into(),
            reason: e.to_string(),
        }
    })?;
    let parsed = match (format, object) {
        (VoxelFormat::MagicaVoxel, _) => magica::parse(&bytes, max_cells, object),
        (_, Some(name)) => Err(ReadError::Bad(format!(
            "the file holds one unnamed model, so no object named `{name}`"
        ))),
        (VoxelFormat::Json, None) => json::parse(&bytes, max_cells),
        (VoxelFormat::Binvox, None) => binvox::parse(&bytes, max_cells),
    };
    parsed.map_err(|e| match e {
        ReadError::Bad(reason) => VoxelIoError::Parse {
            path: path.into(),
            format: format.name(),
            reason,
            fix: format.fix(),
        },
        ReadError::Grid(source) => VoxelIoError::TooLarge {
            path: path.into(),
            source,
        },
    })
}

/// Encodes a model; the caller writes the bytes atomically.
pub fn encode(
    model: &VoxelModel,
    format: VoxelFormat,
    path: &Path,
) -> Result<Vec<u8>, VoxelIoError> {
    let encoded = match format {
        VoxelFormat::Json => Ok(json::encode(model)),
        VoxelFormat::MagicaVoxel => magica::encode(model),
        VoxelFormat::Binvox => Ok(binvox::encode(model)),
    };
    encoded.map_err(|reason| VoxelIoError::Unwritable {
        path: path.into(),
        reason,
        fix: "MagicaVoxel models are at most 256 voxels per side: lower --resolution or write .json/.binvox",
    })
}

impl VoxelFormat {
    fn name(self) -> &'static str {
        match self {
            Self::Json => "voxel JSON",
            Self::MagicaVoxel => "MagicaVoxel .vox",
            Self::Binvox => "binvox",
        }
    }

    fn fix(self) -> &'static str {
        match self {
            Self::Json => {
                "the file must be {\"dims\": [nx, ny, nz], \"origin\": [..], \"voxel_size\": [..], \"cells\": [[i, j, k], ...]}, with an optional \"colors\": [[r, g, b], ...] per cell"
            }
            Self::MagicaVoxel => "save the model again from MagicaVoxel",
            Self::Binvox => {
                "the file must start with `#binvox 1` and a `dim`, `translate`, `scale` and `data` header"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_model_stood_on_its_end_keeps_each_cell_colour_and_turns_back() {
        // A y-up bar of two cells along x: red at x 0, blue at x 1.
        let dims = UVec3::new(2, 1, 1);
        let grid = VoxelGrid::from_cells(dims, [UVec3::ZERO, UVec3::X]);
        let mut model = VoxelModel::uncolored(GridSpec::unit(dims), grid);
        model.colors.insert(UVec3::ZERO, [255, 0, 0]);
        model.colors.insert(UVec3::X, [0, 0, 255]);
        // Its +x end up: one column two cells high, red below, blue above.
        let up = model.turned(UpAxis::Y, UpAxis::X);
        assert_eq!(up.grid.dims(), UVec3::new(1, 2, 1));
        assert_eq!(up.colors[&UVec3::ZERO], [255, 0, 0]);
        assert_eq!(up.colors[&UVec3::Y], [0, 0, 255]);
        assert_eq!(up.grid.count(), 2);
        // Turned back from +x to the y-up it was read with, it is the same.
        assert_eq!(up.turned(UpAxis::X, UpAxis::Y), model);
    }
}
