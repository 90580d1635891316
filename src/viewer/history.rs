//! What the components chart plots: the number of connected pieces over
//! the whole run, one point at each layer's end and at every refinement
//! pass, connect round and stability repair, each stage its own line.

use crate::automaton::CaClock;
use crate::brick::world_layout;
use crate::connectivity::brick_components;
use crate::pipeline::PipelineState;
use bevy::prelude::*;

#[derive(Resource, Debug, Clone, Default)]
pub struct History {
    /// (stage, pieces) in the order they were taken: the chart's x axis is
    /// this order, so every refine pass and connect round gets its own
    /// place instead of sharing the automaton's last step.
    pub components: Vec<(PipelineState, usize)>,
    last_layer: i32,
    last_steps: u64,
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<History>().add_systems(Last, record);
}

fn record(world: &mut World) {
    let Some(clock) = world.get_resource::<CaClock>().cloned() else {
        return;
    };
    let state = *world.resource::<State<PipelineState>>().get();
    let mut history = world.resource_mut::<History>();
    if clock.total_steps < history.last_steps {
        *history = History::default(); // a restart
    }
    let new_layer = clock.layer != history.last_layer;
    history.last_layer = clock.layer;
    history.last_steps = clock.total_steps;
    let sample = (new_layer && state == PipelineState::Optimize)
        || (matches!(
            state,
            PipelineState::Refine | PipelineState::Connect | PipelineState::Stability
        ) && bricks_changed(world));
    if sample && world.contains_resource::<crate::brick::Occupancy>() {
        let n = brick_components(&world_layout(world).layout()).count();
        world.resource_mut::<History>().components.push((state, n));
    }
}

fn bricks_changed(world: &mut World) -> bool {
    world
        .query_filtered::<(), crate::brick::Placed>()
        .iter(world)
        .next()
        .is_some()
}
