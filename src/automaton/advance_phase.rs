//! The end of a time step: count it, and after `max_iterations` steps put
//! the best layer back and move to the next layer that has voxels.

use super::ecs_grid::spawn_brick;
use super::{CaClock, CaConfig, CaPhase, CaStep, LayerBest, StepStats};
use crate::brick::Occupancy;
use bevy::prelude::*;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(CaStep, advance.in_set(CaPhase::Advance));
}

fn advance(
    mut commands: Commands,
    mut clock: ResMut<CaClock>,
    config: Res<CaConfig>,
    best: Res<LayerBest>,
    mut occupancy: ResMut<Occupancy>,
    mut stats: ResMut<StepStats>,
) {
    clock.step += 1;
    clock.total_steps += 1;
    stats.moved_up = clock.step >= config.optimizer.max_iterations;
    if !stats.moved_up {
        stats.next_layer = clock.layer;
        stats.finished = false;
        return;
    }
    // Restore LM_bestLayer over its window: every brick reaching into it
    // goes, cell by cell (a tall one may reach past the window), and the
    // snapshot's bricks, which cover the same voxels, come back.
    for e in best.window_bricks(&occupancy) {
        let brick = occupancy.brick(e);
        occupancy.remove(&brick);
        commands.entity(e).despawn();
    }
    for &brick in &best.bricks {
        spawn_brick(&mut commands, &mut occupancy, brick);
    }
    next_layer(&mut clock, &occupancy);
    stats.next_layer = clock.layer;
    stats.finished = clock.finished;
}

/// Moves the clock to the next layer with bricks, or finishes.
pub fn next_layer(clock: &mut CaClock, occupancy: &Occupancy) {
    clock.step = 0;
    loop {
        clock.layer += 1;
        if clock.layer >= clock.layers {
            clock.finished = true;
            return;
        }
        if !occupancy.bricks_in_layer(clock.layer).is_empty() {
            return;
        }
    }
}
