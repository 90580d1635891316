//! The pipeline as Bevy states, one per stage, so that a headless run and a
//! viewer drive the same systems and can both tell where the run is.

mod headless;
mod optimize_stage;
mod prepare_stages;
mod restart;

pub use headless::{covered_voxels, headless_app, layout_of, run_to_end};
pub use restart::restart;

pub use crate::run_state::{
    PipelineFailure, PipelineHold, PipelineRequest, PipelineState, RunTimes, StageError,
    StepBudget, VoxelData, not_held,
};

use bevy::prelude::*;

/// Every headless plugin of the pipeline. It only composes: each stage
/// registers its own systems and resets its own results on entering
/// [`PipelineState::Load`].
pub struct LegolizerPlugin;

impl Plugin for LegolizerPlugin {
    fn build(&self, app: &mut App) {
        app.add_plugins((
            crate::run_state::plugin,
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
