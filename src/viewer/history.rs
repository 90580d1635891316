//! What the live charts plot: the active layer's cost over time steps, the
//! number of connected components over the run.

use crate::automaton::{CaClock, StepStats};
use crate::brick::world_layout;
use crate::connectivity::brick_components;
use crate::pipeline::PipelineState;
use bevy::prelude::*;

#[derive(Resource, Debug, Clone, Default)]
pub struct History {
    /// (total time step, layer cost).
    pub cost: Vec<[f64; 2]>,
    /// (total time step, components), sampled at each layer's end and each
    /// refinement or connect frame.
    pub components: Vec<[f64; 2]>,
    last_step: u64,
    last_layer: i32,
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<History>().add_systems(Last, record);
}

fn record(world: &mut World) {
    let Some(clock) = world.get_resource::<CaClock>().cloned() else {
        return;
    };
    let state = *world.resource::<State<PipelineState>>().get();
    let cost = world.resource::<StepStats>().layer_cost;
    let mut history = world.resource_mut::<History>();
    if clock.total_steps < history.last_step {
        *history = History::default(); // a restart
    }
    let stepped = clock.total_steps > history.last_step;
    let new_layer = clock.layer != history.last_layer;
    if stepped {
        history.cost.push([clock.total_steps as f64, cost]);
    }
    history.last_step = clock.total_steps;
    history.last_layer = clock.layer;
    let sample = (new_layer && state == PipelineState::Optimize)
        || (matches!(state, PipelineState::Refine | PipelineState::Connect)
            && bricks_changed(world));
    if sample && world.contains_resource::<crate::brick::Occupancy>() {
        let n = brick_components(&world_layout(world).layout()).count();
        // Refine and connect frames do not advance the step count; a
        // nudge keeps their points in order along the axis.
        let t =
            clock.total_steps as f64 + world.resource::<History>().components.len() as f64 * 1e-3;
        world
            .resource_mut::<History>()
            .components
            .push([t, n as f64]);
    }
}

fn bricks_changed(world: &mut World) -> bool {
    world
        .query_filtered::<(), Added<crate::brick::GridPos>>()
        .iter(world)
        .next()
        .is_some()
}
