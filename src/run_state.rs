//! What every stage of a run shares: the stage the run is in, what was
//! asked, what the voxel stages produced, the time each stage took and why
//! a run failed. It lives below the stages so that each can read it without
//! importing the pipeline that schedules them.

use crate::config::Settings;
use crate::input::InputStats;
use crate::stage_times::StageTimes;
use crate::voxel::{Preprocessed, Voxelized};
use bevy::prelude::*;
use std::path::PathBuf;

/// The stages a run goes through.
#[derive(States, Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum PipelineState {
    /// Reading the input file; every stage resets its results on entering it.
    #[default]
    Load,
    /// Turning a mesh into voxels (voxel input passes through).
    Voxelize,
    /// Filling, hollowing and cleaning the voxel grid.
    Preprocess,
    /// Giving each voxel a colour from the palette.
    Paint,
    /// The cellular automaton, layer by layer.
    Optimize,
    /// The thesis's refinement passes.
    Refine,
    /// Joining the pieces into one.
    Connect,
    /// Checking that the sculpture stands, and repairing what would fall.
    Stability,
    /// Build order and the output files.
    Instruct,
    /// The run finished.
    Done,
    /// The run stopped with the error in [`PipelineFailure`].
    Failed,
}

/// What to run: the input file and the settings.
#[derive(Resource, Debug, Clone)]
pub struct PipelineRequest {
    /// The model file.
    pub input: PathBuf,
    /// The configuration, library and palette the run uses.
    pub settings: Settings,
}

/// The voxel stages' results, filled in as the run goes.
#[derive(Resource, Debug, Clone, Default)]
pub struct VoxelData {
    /// What the input held.
    pub stats: InputStats,
    /// The voxelize stage's grid.
    pub voxelized: Option<Voxelized>,
    /// The preprocess stage's grids.
    pub preprocessed: Option<Preprocessed>,
}

/// Time per stage of this run.
#[derive(Resource, Debug, Clone, Default)]
pub struct RunTimes(pub StageTimes);

/// The failing stage's own error, boxed so that this module, below every
/// stage, needs to know none of their error types.
pub type StageError = Box<dyn std::error::Error + Send + Sync>;

/// Why the run failed, when it did.
#[derive(Resource, Debug, Default)]
pub struct PipelineFailure(pub Option<StageError>);

/// How many time steps the optimizer may run in a frame.
#[derive(Resource, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum StepBudget {
    /// Headless: whole layers until a tenth of a second is spent.
    #[default]
    Headless,
    /// At most this many steps, across layer changes: a viewer's rate, or
    /// a test that steps by hand.
    Steps(u32),
    /// The rest of the active layer and not a step of the next: the
    /// viewer's "to the end of the layer".
    ToLayerEnd,
}

/// Holds the stages that run one pass per frame (refine, connect) while a
/// viewer is paused; headless runs never hold.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct PipelineHold(pub bool);

/// Run condition: the pipeline is not held.
pub fn not_held(hold: Res<PipelineHold>) -> bool {
    !hold.0
}

/// The run's shared state, reset to empty whenever a run (re)starts.
pub(crate) fn plugin(app: &mut App) {
    app.init_state::<PipelineState>()
        .init_resource::<VoxelData>()
        .init_resource::<RunTimes>()
        .init_resource::<PipelineFailure>()
        .init_resource::<StepBudget>()
        .init_resource::<PipelineHold>()
        .add_systems(
            OnEnter(PipelineState::Load),
            (
                reset::<VoxelData>,
                reset::<RunTimes>,
                reset::<PipelineFailure>,
            ),
        );
}

/// A system that sets a stage's result back to empty: each stage adds one
/// per result on entering [`PipelineState::Load`], so a rerun starts clean
/// without one place knowing every stage's resources.
pub(crate) fn reset<R: Resource + Default>(mut commands: Commands) {
    commands.insert_resource(R::default());
}

/// Like [`reset`], for a result that exists only once its stage has run.
pub(crate) fn forget<R: Resource>(mut commands: Commands) {
    commands.remove_resource::<R>();
}
