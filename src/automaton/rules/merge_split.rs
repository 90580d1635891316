//! Phase 3: merge along each cluster's best-merge edges, deferring a merge
//! until its neighbour's merge makes the sizes fit (the seed's Figure
//! 3.19b); count failed merges; split a brick that failed too often, with
//! its type's split probability (Definition 5).

use super::cluster::Cluster;
use super::merge_rule::try_merge;
use crate::brick::{BrickStore, VoxelColors};
use crate::config::BrickLibrary;
use glam::IVec3;

/// What phase 3 did in one cluster.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MergeOutcome {
    /// Merges made.
    pub merges: u32,
    /// Merges wanted that could not be made.
    pub failures: u32,
    /// Bricks split back into unit bricks.
    pub splits: u32,
}

impl MergeOutcome {
    /// Adds another cluster's outcome to this one.
    pub fn add(&mut self, o: MergeOutcome) {
        self.merges += o.merges;
        self.failures += o.failures;
        self.splits += o.splits;
    }
}

/// The lists [`merge_cluster`] works in, kept from cluster to cluster (it
/// runs for every cluster of every time step).
#[derive(Debug, Clone)]
pub struct MergeScratch<K> {
    pending: Vec<(IVec3, IVec3)>,
    failed: Vec<K>,
}

impl<K> Default for MergeScratch<K> {
    fn default() -> Self {
        Self {
            pending: Vec::new(),
            failed: Vec::new(),
        }
    }
}

/// Merges one cluster. `roll(pivot)` draws the split test of the brick with
/// that pivot, in [0, 1); a split brick's pieces take their voxels' colours.
pub fn merge_cluster<S: BrickStore>(
    store: &mut S,
    cluster: Cluster<'_, S::Key>,
    library: &BrickLibrary,
    merge_fail_limit: u32,
    colors: &VoxelColors,
    mut roll: impl FnMut(IVec3) -> f64,
    scratch: &mut MergeScratch<S::Key>,
) -> MergeOutcome {
    let mut outcome = MergeOutcome::default();
    let failed = &mut scratch.failed;
    failed.clear();
    if cluster.edges.is_empty() {
        // Only cells with no merge to try, distinct and untouched by any
        // merge: most clusters of a layer that has settled.
        failed.extend(cluster.loners.iter().map(|&(key, _)| key));
    } else {
        merge_edges(store, cluster, library, &mut scratch.pending, &mut outcome);
        // Cells whose merge failed, and cells that had no merge to try and
        // were not merged into by a neighbour (their key is unchanged).
        failed.extend(scratch.pending.iter().filter_map(|&(s, _)| store.key_at(s)));
        failed.extend(
            cluster
                .loners
                .iter()
                .filter(|&&(key, pivot)| store.key_at(pivot) == Some(key))
                .map(|&(key, _)| key),
        );
        failed.sort_unstable();
        failed.dedup();
    }
    for &key in failed.iter() {
        let brick = store.brick(key);
        let fails = store.count_failure(key);
        outcome.failures += 1;
        let ty = library.find(brick.dims).expect("bricks have library sizes");
        let p = library.get(ty).split_probability;
        // A draw in [0, 1) is never below 0: a brick that cannot split
        // (a 1x1 by default) draws none, and no other draw depends on it.
        if fails > merge_fail_limit && p > 0.0 && roll(brick.pos) < p {
            store.split(key, colors);
            outcome.splits += 1;
        }
    }
    outcome
}

/// Makes the cluster's merges, leaving in `pending` the edges whose merge
/// could not be made.
fn merge_edges<S: BrickStore>(
    store: &mut S,
    cluster: Cluster<'_, S::Key>,
    library: &BrickLibrary,
    pending: &mut Vec<(IVec3, IVec3)>,
    outcome: &mut MergeOutcome,
) {
    // Edges are retried while any merge succeeds: a merge that does not fit
    // yet may fit once the brick it points at has merged with another.
    pending.clear();
    pending.extend_from_slice(cluster.edges);
    loop {
        let before = pending.len();
        pending.retain(|&(source, target)| {
            let (Some(a), Some(b)) = (store.key_at(source), store.key_at(target)) else {
                return false;
            };
            if a == b {
                return false; // already one brick
            }
            match try_merge(&store.brick(a), &store.brick(b), library) {
                Ok(merged) => {
                    store.merge(a, b, merged);
                    outcome.merges += 1;
                    false
                }
                Err(_) => true,
            }
        });
        if pending.len() == before {
            break;
        }
    }
}
