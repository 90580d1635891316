//! Starting a run over in the same world: the viewer's "rerun", a new model
//! dropped on the window, a config file saved in an editor.

use super::{PipelineFailure, PipelineRequest, PipelineState, RunTimes, VoxelData};
use crate::automaton::{CaClock, PhaseGate};
use crate::brick::GridPos;
use crate::instruct::BuildPlan;
use bevy::prelude::*;

/// Despawns every brick, clears the run's results and goes back to the load
/// stage with `request`.
pub fn restart(world: &mut World, request: PipelineRequest) {
    let bricks: Vec<Entity> = world
        .query_filtered::<Entity, With<GridPos>>()
        .iter(world)
        .collect();
    for e in bricks {
        world.despawn(e);
    }
    world.remove_resource::<BuildPlan>();
    world.insert_resource(VoxelData::default());
    world.insert_resource(RunTimes::default());
    world.insert_resource(PipelineFailure::default());
    world.insert_resource(CaClock::default());
    world.insert_resource(PhaseGate::default());
    world.insert_resource(request);
    world
        .resource_mut::<NextState<PipelineState>>()
        .set(PipelineState::Load);
}
