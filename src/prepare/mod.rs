//! From an input file to the painted, hollow voxel model the optimizer
//! fills: load, voxelize, preprocess, paint. Each step is a plain function,
//! so the CLI can chain them directly and the pipeline states can run one
//! per stage.

use crate::brick::VoxelColors;
use crate::config::{Settings, UpAxis, Vertical};
use crate::input::{self, InputError, InputStats, ModelInput};
use crate::mesh;
use crate::paint::{PaintReport, SurfaceSource, paint_model};
use crate::stage_times::StageTimes;
use crate::voxel::{self, GridError, GridSpec, Preprocessed, Voxelized};
use glam::{DVec3, UVec3};
use std::path::Path;

mod base;
pub(crate) mod orient;
mod stance;

/// Every grid from input to hollow shell and the colours painted on it,
/// with what each step did.
#[derive(Debug, Clone)]
pub struct Prepared {
    pub voxelized: Voxelized,
    pub preprocessed: Preprocessed,
    pub colors: VoxelColors,
    pub paint: PaintReport,
    pub stats: InputStats,
    pub times: StageTimes,
}

#[derive(Debug, thiserror::Error)]
pub enum PrepareError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error("{path}: {source}")]
    Grid { path: String, source: GridError },
    #[error(
        "{path}: no sculpture can be made: the model spans {x:.1} × {y:.1} × {z:.1} voxels (x, y up, z){thin}\n  fix: {fix}"
    )]
    NoVoxels {
        path: String,
        x: f64,
        y: f64,
        z: f64,
        thin: &'static str,
        fix: &'static str,
    },
}

impl PrepareError {
    /// Why a mesh of these extents (in voxels) gave no voxel, and what to do.
    fn no_voxels(path: &Path, extent: glam::DVec3) -> Self {
        let flat_up = extent.y < 1.0 && extent.x >= 1.0 && extent.z >= 1.0;
        let (thin, fix) = if flat_up {
            (
                ", thinner than a voxel along the up axis: a single layer of bricks side by side never holds together (is it lying down?)",
                "pass the axis that points up with --up x, --up y or --up z",
            )
        } else if extent.min_element() < 1.0 {
            (
                ", and no voxel lies inside it: it is thinner than a voxel along one axis",
                "raise --resolution, or use --up to stand it up",
            )
        } else {
            (
                ", and no voxel lies inside it",
                "close the mesh, or raise --resolution so its thin parts span voxels",
            )
        };
        Self::NoVoxels {
            path: path.display().to_string(),
            x: extent.x,
            y: extent.y,
            z: extent.z,
            thin,
            fix,
        }
    }
}

/// Places the input on the grid with its `up` direction (resolved, never
/// `Auto`) pointing up and voxelizes it (or repairs voxel input); returns
/// what the model says about its surface colour, for painting.
pub fn voxelize_input(
    path: &Path,
    input: ModelInput,
    settings: &Settings,
    up: UpAxis,
) -> Result<(Voxelized, InputStats, SurfaceSource), PrepareError> {
    let grid_err = |source| PrepareError::Grid {
        path: path.display().to_string(),
        source,
    };
    let grid = &settings.config.grid;
    match input {
        ModelInput::Mesh(mut mesh, _) => {
            let size = mesh.bounds().map_or(DVec3::ZERO, |(lo, hi)| hi - lo);
            mesh::to_y_up(&mut mesh, up);
            let (lo, hi) = mesh.bounds().ok_or(GridError::NoExtent).map_err(grid_err)?;
            let spec = GridSpec::fit(
                lo,
                hi,
                grid.resolution,
                grid.voxel_aspect,
                grid.vertical,
                grid.max_cells,
            )
            .map_err(grid_err)?;
            // Flatter than a voxel along the up axis, a model is one layer
            // of bricks side by side: never one piece. Refuse it, as a
            // model that gives no voxel at all.
            let extent = (hi - lo) / spec.voxel_size;
            if extent.y < 1.0 {
                return Err(PrepareError::no_voxels(path, extent));
            }
            let v = voxel::voxelize_mesh(&mesh, spec, settings.config.voxelize.method);
            if v.solid.count() == 0 {
                return Err(PrepareError::no_voxels(path, extent));
            }
            let stats = InputStats {
                triangles: mesh.triangles.len(),
                skipped_triangles: mesh.skipped,
                from_voxels: false,
                up: Some(up),
                size: size.to_array(),
                ..Default::default()
            };
            Ok((v, stats, SurfaceSource::Mesh(mesh)))
        }
        ModelInput::Voxels(model, native) => {
            let model = if up == native {
                model
            } else {
                model.turned(native, up)
            };
            // The reader checked the budget before it allocated the grid.
            let d = model.grid.dims().as_u64vec3();
            let stats = InputStats {
                from_voxels: true,
                up: Some(up),
                ..Default::default()
            };
            if model.grid.count() == 0 {
                return Err(PrepareError::NoVoxels {
                    path: path.display().to_string(),
                    x: d.x as f64,
                    y: d.y as f64,
                    z: d.z as f64,
                    thin: ", and none of its cells is occupied",
                    fix: "give a model with at least one voxel",
                });
            }
            // In plate layers, each of the model's layers is three of them:
            // the model keeps its size, and colours keep their cells.
            let k = 3 / grid.vertical.plates_per_layer();
            let spec = GridSpec {
                dims: model.spec.dims * UVec3::new(1, k, 1),
                origin: model.spec.origin,
                voxel_size: model.spec.voxel_size / DVec3::new(1.0, k as f64, 1.0),
            };
            let cells = model.grid.stretched(k);
            let colors = SurfaceSource::Voxels(model.colors, model.spec);
            Ok((voxel::repair_voxel_input(spec, cells), stats, colors))
        }
    }
}

/// Cleans and hollows the voxelized model and puts it on the ground.
pub fn preprocess_grounded(voxelized: &mut Voxelized, settings: &Settings) -> Preprocessed {
    // The shell's top and bottom are counted in brick layers: on plate
    // layers three of them, so a floor is as thick as in bricks and a
    // brick fits in it.
    let per_layer = settings.config.grid.vertical.plates_per_layer() as i32;
    let mut config = settings.config.preprocess;
    config.shell.bottom *= 3 / per_layer;
    config.shell.top *= 3 / per_layer;
    let mut pre = voxel::preprocess(&voxelized.solid, &config);
    voxel::ground(voxelized, &mut pre);
    // On plate layers, soles less than a brick above the table reach it,
    // as they would on brick layers.
    if per_layer < 3 {
        voxel::level_feet(voxelized, &mut pre, 3 / per_layer as u32);
    }
    // With bricks among the plates, a hollow's hidden inside takes whole
    // bricks' heights.
    if settings.config.grid.vertical == Vertical::Mixed {
        voxel::fill_hidden_triples(&mut pre);
    }
    pre
}

/// After preprocessing, how the model stands: a mesh that would tip is
/// turned onto a side that stands (`orient`), and a model that still
/// would gets a base (`base`). Returns where colours come from when the
/// model was turned, as its grids were voxelized again.
pub fn stand(
    path: &Path,
    input: &ModelInput,
    settings: &Settings,
    stats: &mut InputStats,
    voxelized: &mut Voxelized,
    pre: &mut Preprocessed,
) -> Option<SurfaceSource> {
    let turned = orient::stand_up(path, input, settings, stats, pre).map(|upright| {
        let source;
        (*voxelized, *pre, *stats, source) = upright.into_parts();
        source
    });
    if let Some(plinth) = base::plinth_for(settings, pre) {
        voxel::lay_plinth(voxelized, pre, plinth);
    }
    turned
}

/// All four steps, timed; with `up: Auto` a model that would tip is
/// stood on a side that stands (`orient::stand_up`).
pub fn prepare(path: &Path, settings: &Settings) -> Result<Prepared, PrepareError> {
    let mut times = StageTimes::default();
    let input = times.time("load", || {
        input::load(path, input::LoadOptions::of(settings))
    })?;
    let first = orient::first_up(&input, settings);
    let (mut voxelized, mut stats, mut source) = times.time("voxelize", || {
        voxelize_input(path, input.clone(), settings, first)
    })?;
    let mut preprocessed = times.time("preprocess", || {
        preprocess_grounded(&mut voxelized, settings)
    });
    if let Some(turned) = times.time("orient", || {
        stand(
            path,
            &input,
            settings,
            &mut stats,
            &mut voxelized,
            &mut preprocessed,
        )
    }) {
        source = turned;
    }
    let (colors, paint) = times.time("paint", || {
        paint_model(&source, &voxelized, &preprocessed, settings)
    });
    Ok(Prepared {
        voxelized,
        preprocessed,
        colors,
        paint,
        stats,
        times,
    })
}
