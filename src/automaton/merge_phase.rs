//! Phase 3 as a system: merges and splits, cluster by cluster.

use super::ecs_grid::{BrickEdits, EcsStore};
use super::rules::cell_rng::{Purpose, cell_rng};
use super::rules::merge_split::{MergeOutcome, MergeScratch, fail_alone, merge_cluster};
use super::{CaClock, CaConfig, CaPhase, CaStep, Clusters, StepStats};
use crate::brick::VoxelColors;
use bevy::prelude::*;
use rand::RngExt;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(CaStep, merge_split.in_set(CaPhase::MergeSplit));
}

fn merge_split(
    mut edits: BrickEdits,
    clusters: Res<Clusters>,
    config: Res<CaConfig>,
    clock: Res<CaClock>,
    colors: Res<VoxelColors>,
    mut stats: ResMut<StepStats>,
    mut scratch: Local<MergeScratch<Entity>>,
) {
    let opt = &config.optimizer;
    let mut store = EcsStore::new(&mut edits, clock.layer);
    let mut outcome = MergeOutcome::default();
    let roll =
        |pivot| cell_rng(opt.seed, clock.layer, clock.step, pivot, Purpose::Split).random::<f64>();
    for cluster in clusters.0.iter() {
        outcome.add(merge_cluster(
            &mut store,
            cluster,
            &config.library,
            opt.merge_fail_limit,
            &colors,
            roll,
            &mut scratch,
        ));
    }
    // After every merge: a split piece then takes over an entity a merge
    // let go, where there is one.
    outcome.add(fail_alone(
        &mut store,
        clusters.0.alone(),
        &config.library,
        opt.merge_fail_limit,
        &colors,
        roll,
    ));
    store.finish();
    stats.outcome = outcome;
}
