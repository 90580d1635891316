//! The end of a time step: count it, and after `max_iterations` steps put
//! the best layer back and move to the next layer that has voxels.

use super::ecs_grid::spawn_brick;
use super::{CaClock, CaConfig, CaPhase, CaStep, LayerBest};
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
) {
    clock.step += 1;
    clock.total_steps += 1;
    if clock.step < config.optimizer.max_iterations {
        return;
    }
    // Restore LM_bestLayer over its window.
    let mut window = Vec::new();
    for y in best.window_start.max(0)..=clock.layer {
        window.extend(occupancy.bricks_in_layer(y));
    }
    window.sort_unstable();
    window.dedup();
    for e in window {
        commands.entity(e).despawn();
    }
    for y in best.window_start.max(0)..=clock.layer {
        clear_layer(&mut occupancy, y);
    }
    for &brick in &best.bricks {
        spawn_brick(&mut commands, &mut occupancy, brick);
    }
    next_layer(&mut clock, &occupancy);
}

fn clear_layer(occupancy: &mut Occupancy, y: i32) {
    let d = occupancy.dims().as_ivec3();
    let cells = (0..d.z).flat_map(move |z| (0..d.x).map(move |x| IVec3::new(x, y, z)));
    occupancy.fill(cells, None);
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
