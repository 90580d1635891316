//! The layer's cost after the step; a lower one becomes the best layer.

use super::ecs_grid::brick_of;
use super::rules::energy::brick_energy;
use super::{CaClock, CaConfig, CaPhase, CaStep, EnergyCache, LayerBest, LayerTrace, StepStats};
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
    energies: Res<EnergyCache>,
) {
    let weights = &config.optimizer.weights;
    let grid = &*occupancy;
    // While energies stay, a brick keeps its energy from step to step, and
    // a new one (a merge, a split's piece) was most likely weighed already.
    let mut known = config
        .energies_stay()
        .then(|| energies.0.borrow_local_mut());
    let cost: f64 = active
        .iter_mut()
        .map(|(pos, dims, color, mut energy)| {
            let brick = brick_of(pos, dims, color);
            let e = match (energy.0, known.as_deref_mut()) {
                (Some(e), Some(_)) => e,
                (_, Some(known)) => known.energy(grid, &brick, weights),
                (_, None) => brick_energy(grid, &brick, weights),
            };
            energy.0 = Some(e);
            e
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
