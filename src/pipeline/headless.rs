//! Running the pipeline without a window: the CLI, the tests and the
//! benchmarks all use this.

use super::{LegolizerPlugin, PipelineFailure, PipelineRequest, PipelineState};
use crate::brick::{BrickColor, BrickDims, GridPos, Layout, Occupancy};
use crate::connect::ConnectReport;
use crate::refine::RefineReport;
use crate::run_state::{StageError, VoxelData};
use crate::stability::StabilityReport;
use bevy::ecs::schedule::SingleThreadedExecutor;
use bevy::prelude::*;
use bevy::state::app::StatesPlugin;

/// An app with every headless plugin, ready to run `request`.
///
/// Every schedule runs on the single-threaded executor: a frame runs one
/// stage's system, so the multi-threaded one only adds hand-offs to pool
/// threads (the bunny at 64: 15-20 ms of its 0.4 s). The probe's parallel
/// iteration still uses the task pools.
pub fn headless_app(request: PipelineRequest) -> App {
    let mut app = App::new();
    app.add_plugins((MinimalPlugins, StatesPlugin, LegolizerPlugin));
    app.insert_resource(request);
    for (_, schedule) in app.world_mut().resource_mut::<Schedules>().iter_mut() {
        schedule.set_executor(SingleThreadedExecutor::new());
    }
    app
}

/// Updates the app until the pipeline is done or has failed, calling
/// `progress` after every frame (for progress bars).
pub fn run_to_end(app: &mut App, mut progress: impl FnMut(&World)) -> Result<(), StageError> {
    loop {
        app.update();
        progress(app.world());
        match app.world().resource::<State<PipelineState>>().get() {
            PipelineState::Done => return Ok(()),
            PipelineState::Failed => {
                let mut failure = app.world_mut().resource_mut::<PipelineFailure>();
                return Err(failure
                    .0
                    .take()
                    .unwrap_or_else(|| "the pipeline failed".into()));
            }
            _ => {}
        }
    }
}

/// Every voxel the finished layout must cover: the shell the optimizer
/// tiled and what refinement, bridging and the stability repairs added;
/// `None` before preprocessing has run.
pub fn covered_voxels(world: &World) -> Option<Vec<IVec3>> {
    let hollow = &world.resource::<VoxelData>().preprocessed.as_ref()?.hollow;
    let mut voxels: Vec<IVec3> = hollow.occupied().map(|c| c.as_ivec3()).collect();
    voxels.extend(
        world
            .resource::<RefineReport>()
            .voxels_added
            .iter()
            .copied(),
    );
    let connect = world.resource::<ConnectReport>();
    voxels.extend(connect.bridging_voxels.iter().copied());
    voxels.extend(connect.anchor_voxels.iter().copied());
    voxels.extend(world.resource::<StabilityReport>().added_cells());
    Some(voxels)
}

/// The current brick layout of the world as plain data.
pub fn layout_of(world: &mut World) -> Layout {
    let dims = world
        .get_resource::<Occupancy>()
        .map_or(UVec3::ZERO, Occupancy::dims);
    let mut query = world.query::<(&GridPos, &BrickDims, &BrickColor)>();
    let bricks = query
        .iter(world)
        .map(|(p, d, c)| crate::brick::Brick {
            pos: p.0,
            dims: d.0,
            color: *c,
        })
        .collect();
    Layout { dims, bricks }.sorted()
}
