//! The layer's cost after the step; a lower one becomes the best layer.

use super::ecs_grid::brick_of;
use super::rules::energy::brick_energy;
use super::{CaClock, CaConfig, CaPhase, CaStep, LayerBest, LayerTrace, StepStats};
use crate::brick::{ActiveLayer, BrickColor, BrickDims, BrickEnergy, GridPos, Occupancy};
use bevy::prelude::*;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(CaStep, score.in_set(CaPhase::Score));
}

/// The active bricks with their energies, which the phase fills in.
type ActiveEnergies<'w, 's> = Query<
    'w,
    's,
    (
        &'static GridPos,
        &'static BrickDims,
        &'static BrickColor,
        &'static mut BrickEnergy,
    ),
    With<ActiveLayer>,
>;

fn score(
    mut active: ActiveEnergies,
    occupancy: Res<Occupancy>,
    config: Res<CaConfig>,
    mut clock: ResMut<CaClock>,
    mut best: ResMut<LayerBest>,
    mut stats: ResMut<StepStats>,
    mut trace: ResMut<LayerTrace>,
) {
    let weights = &config.optimizer.weights;
    let reuse = config.energies_stay();
    let cost: f64 = active
        .iter_mut()
        .map(|(pos, dims, color, mut energy)| match energy.0 {
            Some(e) if reuse => e,
            _ => {
                let e = brick_energy(&*occupancy, &brick_of(pos, dims, color), weights);
                energy.0 = Some(e);
                e
            }
        })
        .sum();
    stats.layer_cost = cost;
    stats.bricks_in_layer = active.iter().len();
    clock.cell_updates += stats.bricks_in_layer as u64;
    if cost < best.cost {
        best.cost = cost;
        best.bricks = best
            .window_bricks(&occupancy)
            .into_iter()
            .map(|e| occupancy.brick(e))
            .collect();
    }
    stats.best_cost = best.cost;
    if trace.layer != clock.layer || clock.step == 0 {
        trace.layer = clock.layer;
        trace.costs.clear();
    }
    trace.costs.push([cost, best.cost]);
}
