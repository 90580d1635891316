//! Phase 3 as a system: merges and splits, cluster by cluster.

use super::ecs_grid::{BrickEdits, EcsStore};
use super::rules::cell_rng::{Purpose, cell_rng};
use super::rules::merge_split::{MergeOutcome, MergeScratch, merge_cluster};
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
    for cluster in clusters.0.iter() {
        let roll = |pivot| {
            cell_rng(opt.seed, clock.layer, clock.step, pivot, Purpose::Split).random::<f64>()
        };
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
    store.finish();
    stats.outcome = outcome;
}
