//! Starting a run over in the same world: the viewer's "rerun", a new model
//! dropped on the window, a config file saved in an editor.

use super::{PipelineRequest, PipelineState};
use bevy::prelude::*;

/// Goes back to the load stage with `request`. Every stage clears its own
/// bricks and results on entering it (see `run_state::reset`), so this
/// needs to know none of them.
pub fn restart(world: &mut World, request: PipelineRequest) {
    world.insert_resource(request);
    world
        .resource_mut::<NextState<PipelineState>>()
        .set(PipelineState::Load);
}
