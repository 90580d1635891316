//! From an input file to the hollow voxel model the optimizer fills: load,
//! voxelize, preprocess, each step timed.

use crate::config::Settings;
use crate::input::{self, InputError, ModelInput};
use crate::mesh;
use crate::stage_times::StageTimes;
use crate::voxel::{self, GridError, GridSpec, Preprocessed, Voxelized};
use std::path::Path;

/// Every grid from input to hollow shell, with what each step did.
#[derive(Debug, Clone)]
pub struct Prepared {
    pub voxelized: Voxelized,
    pub preprocessed: Preprocessed,
    /// Triangles used and skipped (zero for voxel input).
    pub triangles: usize,
    pub skipped_triangles: usize,
    pub from_voxels: bool,
    pub times: StageTimes,
}

#[derive(Debug, thiserror::Error)]
pub enum PrepareError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{path}: {source}")]
    Grid { path: String, source: GridError },
}

pub fn prepare(path: &Path, settings: &Settings) -> Result<Prepared, PrepareError> {
    let mut times = StageTimes::default();
    let input = times.time("load", || input::load(path))?;
    let grid_err = |source| PrepareError::Grid {
        path: path.display().to_string(),
        source,
    };
    let (voxelized, triangles, skipped, from_voxels) = match input {
        ModelInput::Mesh(mut mesh) => {
            let grid = &settings.config.grid;
            mesh::to_y_up(&mut mesh, grid.up);
            let (lo, hi) = mesh.bounds().ok_or(GridError::NoExtent).map_err(grid_err)?;
            let spec = GridSpec::fit(lo, hi, grid.resolution, grid.voxel_aspect, grid.max_cells)
                .map_err(grid_err)?;
            let method = settings.config.voxelize.method;
            let v = times.time("voxelize", || voxel::voxelize_mesh(&mesh, spec, method));
            (v, mesh.triangles.len(), mesh.skipped, false)
        }
        ModelInput::Voxels(model) => {
            let d = model.grid.dims().as_u64vec3();
            let cells = d.x * d.y * d.z;
            let budget = settings.config.grid.max_cells;
            if cells > budget {
                return Err(grid_err(GridError::TooLarge {
                    nx: d.x,
                    ny: d.y,
                    nz: d.z,
                    cells,
                    budget,
                    mib: cells * 6 / (1 << 20),
                }));
            }
            let v = times.time("voxelize", || {
                voxel::repair_voxel_input(model.spec, model.grid)
            });
            (v, 0, 0, true)
        }
    };
    let preprocessed = times.time("preprocess", || {
        voxel::preprocess(&voxelized.solid, &settings.config.preprocess)
    });
    Ok(Prepared {
        voxelized,
        preprocessed,
        triangles,
        skipped_triangles: skipped,
        from_voxels,
        times,
    })
}
