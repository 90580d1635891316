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
    roll: impl FnMut(IVec3) -> f64,
    scratch: &mut MergeScratch<S::Key>,
) -> MergeOutcome {
    let mut outcome = MergeOutcome::default();
    merge_edges(store, cluster, library, &mut scratch.pending, &mut outcome);
    // Cells whose merge failed, and cells that had no merge to try and were
    // not merged into by a neighbour (their key is unchanged).
    let failed = &mut scratch.failed;
    failed.clear();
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
    let rule = SplitRule {
        library,
        merge_fail_limit,
        colors,
    };
    rule.fail(store, failed.iter().copied(), roll, &mut outcome);
    outcome
}

/// Phase 3 for the cells alone: each has no merge to try, so each fails
/// once more and may split, as in [`merge_cluster`].
pub fn fail_alone<S: BrickStore>(
    store: &mut S,
    alone: &[(S::Key, IVec3)],
    library: &BrickLibrary,
    merge_fail_limit: u32,
    colors: &VoxelColors,
    roll: impl FnMut(IVec3) -> f64,
) -> MergeOutcome {
    let mut outcome = MergeOutcome::default();
    let rule = SplitRule {
        library,
        merge_fail_limit,
        colors,
    };
    rule.fail(store, alone.iter().map(|&(key, _)| key), roll, &mut outcome);
    outcome
}

/// Definition 5: when a brick that failed to merge splits.
struct SplitRule<'a> {
    library: &'a BrickLibrary,
    merge_fail_limit: u32,
    colors: &'a VoxelColors,
}

impl SplitRule<'_> {
    /// Counts one more failure of each of the distinct bricks `keys`, and
    /// splits those past the limit that pass their split test.
    fn fail<S: BrickStore>(
        &self,
        store: &mut S,
        keys: impl Iterator<Item = S::Key>,
        mut roll: impl FnMut(IVec3) -> f64,
        outcome: &mut MergeOutcome,
    ) {
        for key in keys {
            let brick = store.brick(key);
            let fails = store.count_failure(key);
            outcome.failures += 1;
            let ty = self
                .library
                .find(brick.dims)
                .expect("bricks have library sizes");
            let p = self.library.get(ty).split_probability;
            // A draw in [0, 1) is never below 0: a brick that cannot split
            // (a 1x1 by default) draws none, and no other draw depends on it.
            if fails > self.merge_fail_limit && p > 0.0 && roll(brick.pos) < p {
                store.split(key, self.colors, self.library);
                outcome.splits += 1;
            }
        }
    }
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
