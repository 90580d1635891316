//! Phase 2 as a system: gathers the cells' choices and computes clusters.

use super::rules::cluster::CellChoice;
use super::{CaPhase, CaStep, Clusters, StepStats};
use crate::brick::{ActiveLayer, BestMerge, BrickGrid, GridPos, Occupancy};
use bevy::prelude::*;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(CaStep, cluster.in_set(CaPhase::Cluster));
}

fn cluster(
    cells: Query<(Entity, &GridPos, &BestMerge), With<ActiveLayer>>,
    occupancy: Res<Occupancy>,
    mut out: ResMut<Clusters>,
    mut stats: ResMut<StepStats>,
    mut choices: Local<Vec<CellChoice<Entity>>>,
) {
    choices.clear();
    // `for_each` walks the query's tables directly; an iterator's `next`
    // (as `extend` calls it) checks for the table's end at every cell.
    cells.iter().for_each(|(key, pos, best)| {
        choices.push(CellChoice {
            key,
            pivot: pos.0,
            target: best
                .0
                .and_then(|v| occupancy.brick_at(v).map(|(_, t)| (t.pos, v))),
        })
    });
    out.0.rebuild(&choices);
    stats.clusters = out.0.len();
    stats.largest_cluster = out.0.largest();
}
