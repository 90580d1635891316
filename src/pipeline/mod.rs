//! The pipeline as Bevy states, one per stage, so that a headless run and a
//! viewer drive the same systems and can both tell where the run is.

mod headless;
mod optimize_stage;
mod prepare_stages;
mod restart;

pub use headless::{headless_app, layout_of, run_to_end};
pub use restart::restart;

use crate::config::Settings;
use crate::prepare::InputStats;
use crate::stage_times::StageTimes;
use crate::voxel::{Preprocessed, Voxelized};
use bevy::prelude::*;
use std::path::PathBuf;

/// The stages a run goes through.
#[derive(States, Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum PipelineState {
    #[default]
    Load,
    Voxelize,
    Preprocess,
    Paint,
    Optimize,
    Refine,
    Connect,
    Stability,
    Instruct,
    Done,
    Failed,
}

/// What to run: the input file and the settings.
#[derive(Resource, Debug, Clone)]
pub struct PipelineRequest {
    pub input: PathBuf,
    pub settings: Settings,
}

/// The voxel stages' results, filled in as the run goes.
#[derive(Resource, Debug, Clone, Default)]
pub struct VoxelData {
    pub stats: InputStats,
    pub voxelized: Option<Voxelized>,
    pub preprocessed: Option<Preprocessed>,
}

/// Time per stage of this run.
#[derive(Resource, Debug, Clone, Default)]
pub struct RunTimes(pub StageTimes);

/// Why the run failed, when it did.
#[derive(Resource, Debug, Clone, Default)]
pub struct PipelineFailure(pub Option<String>);

/// How many time steps the optimizer may run per frame: `None` runs to the
/// end of the active layer in one frame (headless), `Some(n)` is what a
/// viewer or a step-by-step test asks for.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct StepBudget(pub Option<u32>);

/// Holds the stages that run one pass per frame (refine, connect) while a
/// viewer is paused; headless runs never hold.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct PipelineHold(pub bool);

/// Run condition: the pipeline is not held.
pub fn not_held(hold: Res<PipelineHold>) -> bool {
    !hold.0
}

/// Every headless plugin of the pipeline.
pub struct LegolizerPlugin;

impl Plugin for LegolizerPlugin {
    fn build(&self, app: &mut App) {
        app.init_state::<PipelineState>()
            .init_resource::<VoxelData>()
            .init_resource::<RunTimes>()
            .init_resource::<PipelineFailure>()
            .init_resource::<StepBudget>()
            .init_resource::<PipelineHold>();
        app.add_plugins((
            crate::automaton::plugin,
            prepare_stages::plugin,
            crate::paint::plugin,
            optimize_stage::plugin,
            crate::refine::plugin,
            crate::connect::plugin,
            crate::stability::plugin,
            crate::instruct::plugin,
        ));
    }
}
