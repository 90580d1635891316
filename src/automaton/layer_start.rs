//! The first step of a layer marks its bricks active and records the layer
//! as it starts as the best one so far (the seed's initial bestLayerCost).

use super::rules::energy::brick_energy;
use super::{CaClock, CaConfig, CaPhase, CaStep, EnergyCache, LayerBest, StepStats};
use crate::brick::{ActiveLayer, BrickEnergy, Occupancy};
use bevy::prelude::*;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(
        CaStep,
        (
            start_layer.run_if(first_step),
            skip_layer_start.run_if(not(first_step)),
        )
            .in_set(CaPhase::LayerStart),
    );
}

/// A step past a layer's first: the phase has nothing to do, and says so.
fn skip_layer_start(mut stats: ResMut<StepStats>) {
    stats.started_layer = false;
}

fn first_step(clock: Res<CaClock>) -> bool {
    clock.step == 0 && !clock.finished
}

fn start_layer(
    mut commands: Commands,
    clock: Res<CaClock>,
    config: Res<CaConfig>,
    occupancy: Res<Occupancy>,
    mut best: ResMut<LayerBest>,
    mut stats: ResMut<StepStats>,
    mut known: ResMut<EnergyCache>,
) {
    let layer = occupancy.bricks_in_layer(clock.layer);
    let weights = &config.optimizer.weights;
    let energies: Vec<f64> = layer
        .iter()
        .map(|&e| brick_energy(&*occupancy, &occupancy.brick(e), weights))
        .collect();
    let cost = energies.iter().sum();
    // The energies are fresh, and none weighed before holds: the layer
    // below was optimized since.
    for (&e, &energy) in layer.iter().zip(&energies) {
        commands
            .entity(e)
            .insert((ActiveLayer, BrickEnergy(Some(energy))));
    }
    known.0.iter_mut().for_each(|k| k.clear());
    stats.started_layer = true;
    stats.start_bricks = layer.len();
    stats.start_cost = cost;
    let mut snapshot = LayerBest {
        cost,
        bricks: Vec::new(),
        window: LayerBest::window_of(clock.layer, config.library.max_height(), occupancy.dims().y),
    };
    snapshot.bricks = snapshot
        .window_bricks(&occupancy)
        .iter()
        .map(|&e| occupancy.brick(e))
        .collect();
    *best = snapshot;
}
