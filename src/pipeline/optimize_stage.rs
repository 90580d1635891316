//! The optimize stage: one 1x1 brick per voxel, then the automaton's time
//! step schedule, run as far as the step budget (or, headless, a slice of
//! time) allows each frame.

use super::{PipelineRequest, PipelineState, RunTimes, StepBudget, VoxelData};
use crate::automaton::ecs_grid::spawn_brick;
use crate::automaton::{CaClock, CaConfig, CaStep, LayerTrace, PhaseGate, StepStats};
use crate::brick::{GridPos, Occupancy, VoxelColors, start_cells};
use crate::run_state::reset;
use bevy::prelude::*;
use std::time::{Duration, Instant};

pub(super) fn plugin(app: &mut App) {
    app.add_systems(
        OnEnter(PipelineState::Load),
        (
            despawn_bricks,
            reset::<CaClock>,
            reset::<PhaseGate>,
            reset::<StepStats>,
            reset::<LayerTrace>,
        ),
    )
    .add_systems(OnEnter(PipelineState::Optimize), spawn_unit_bricks)
    .add_systems(Update, drive.run_if(in_state(PipelineState::Optimize)));
}

/// A rerun starts from no bricks; this stage spawns them.
fn despawn_bricks(mut commands: Commands, bricks: Query<Entity, With<GridPos>>) {
    for e in &bricks {
        commands.entity(e).despawn();
    }
}

/// The seed's initial state: every occupied voxel a 1x1 cell in its
/// voxel's colour (the wildcard where it is hidden or uncoloured), or on
/// plate layers with bricks, 1x1 bricks where three layers stack alike
/// (`start_cells`).
fn spawn_unit_bricks(
    mut commands: Commands,
    request: Res<PipelineRequest>,
    data: Res<VoxelData>,
    colors: Res<VoxelColors>,
) {
    let hollow = &data
        .preprocessed
        .as_ref()
        .expect("preprocessed before optimizing")
        .hollow;
    let mut occupancy = Occupancy::new(hollow.dims());
    let cells: Vec<IVec3> = hollow.occupied().map(|c| c.as_ivec3()).collect();
    for brick in start_cells(&cells, &request.settings.library, &colors) {
        spawn_brick(&mut commands, &mut occupancy, brick);
    }
    let mut clock = CaClock {
        layer: -1,
        layers: hollow.dims().y as i32,
        ..Default::default()
    };
    crate::automaton::next_layer(&mut clock, &occupancy);
    commands.insert_resource(occupancy);
    commands.insert_resource(clock);
    commands.insert_resource(CaConfig {
        library: request.settings.library.clone(),
        optimizer: request.settings.config.optimizer,
    });
}

/// How long a headless frame of this stage runs whole layers before it
/// lets the frame end: a frame costs most of a millisecond of its own, as
/// much as a small layer's steps, and a progress message a tenth of a
/// second old is still current.
const HEADLESS_SLICE: Duration = Duration::from_millis(100);

/// Runs time steps: headless, whole layers until the slice is spent; in a
/// viewer, the budget's number of steps (a layer change does not end the
/// frame's budget, so the rate holds) or the rest of the active layer.
/// Only this system runs in the stage, so where frames end never changes
/// the layout.
fn drive(world: &mut World) {
    let start = Instant::now();
    let budget = *world.resource::<StepBudget>();
    let mut layer = world.resource::<CaClock>().layer;
    let mut steps = 0;
    loop {
        let clock = world.resource::<CaClock>();
        if clock.finished || matches!(budget, StepBudget::Steps(b) if steps >= b) {
            break;
        }
        if clock.layer != layer {
            match budget {
                StepBudget::ToLayerEnd => break,
                StepBudget::Headless if start.elapsed() >= HEADLESS_SLICE => break,
                _ => layer = clock.layer,
            }
        }
        world.run_schedule(CaStep);
        steps += 1;
    }
    let elapsed = start.elapsed();
    world.resource_mut::<RunTimes>().0.add("optimize", elapsed);
    if world.resource::<CaClock>().finished {
        world
            .resource_mut::<NextState<PipelineState>>()
            .set(PipelineState::Refine);
    }
}
