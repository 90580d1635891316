//! Phase 2: the potential mergeable clusters, i.e. the weakly connected
//! components of the graph whose edges are the cells' best merges.

use crate::union_find::UnionFind;
use glam::IVec3;

/// One cell as phase 2 sees it: its key, pivot and best merge (the pivot
/// of the brick it wants and the voxel it probed there).
#[derive(Debug, Clone, Copy)]
pub struct CellChoice<K> {
    /// The brick the cell belongs to.
    pub key: K,
    /// The brick's pivot voxel, which names it in the seed's Algorithm 7.
    pub pivot: IVec3,
    /// The neighbour brick it wants to merge with, as (that brick's pivot,
    /// the voxel probed in it); `None` when no merge is possible. A pivot
    /// names one brick, since the brick covering a voxel is one.
    pub target: Option<(IVec3, IVec3)>,
}

/// A potential mergeable cluster: its cells in pivot order and the best-
/// merge edges among them, as (source pivot, probed voxel) so that they stay
/// meaningful while phase 3 merges the cells they started from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cluster<'a, K> {
    /// The bricks of the cluster, each once.
    pub cells: &'a [K],
    /// The wanted merges between them, pivot to pivot.
    pub edges: &'a [(IVec3, IVec3)],
    /// Cells with no possible merge, with their pivots.
    pub loners: &'a [(K, IVec3)],
}

/// The clusters of one time step, in order of their first cell's pivot
/// (layer, z, x); a cell with no best merge is a cluster of its own
/// without edges.
///
/// The clusters lie one after another in three flat lists, and every list
/// and scratch buffer is kept from step to step: phase 2 runs every step,
/// and one allocation per cluster cost more than finding them.
#[derive(Debug, Clone)]
pub struct ClusterSet<K> {
    cells: Vec<K>,
    edges: Vec<(IVec3, IVec3)>,
    loners: Vec<(K, IVec3)>,
    /// Where each cluster's cells, edges and loners end in the lists.
    ends: Vec<[u32; 3]>,
    scratch: Scratch,
}

/// The buffers [`ClusterSet::rebuild`] works in.
#[derive(Debug, Clone)]
struct Scratch {
    /// Each cell's pivot order and place in the choices, sorted: the
    /// clusters' order, and where a target's pivot is found by bisection.
    order: Vec<(u64, u32)>,
    sets: UnionFind,
    labels: Vec<u32>,
    root_ids: Vec<u32>,
    /// The next free slot of each cluster in cells, edges and loners.
    fill: Vec<[u32; 3]>,
}

impl<K> Default for ClusterSet<K> {
    fn default() -> Self {
        Self {
            cells: Vec::new(),
            edges: Vec::new(),
            loners: Vec::new(),
            ends: Vec::new(),
            scratch: Scratch {
                order: Vec::new(),
                sets: UnionFind::default(),
                labels: Vec::new(),
                root_ids: Vec::new(),
                fill: Vec::new(),
            },
        }
    }
}

impl<K: Copy> ClusterSet<K> {
    /// The clusters of `choices`, replacing those of the last step.
    pub fn rebuild(&mut self, choices: &[CellChoice<K>]) {
        let Some(first) = choices.first() else {
            self.cells.clear();
            self.edges.clear();
            self.loners.clear();
            self.ends.clear();
            return;
        };
        let s = &mut self.scratch;
        // Pivots are distinct, so an unstable sort gives the one order.
        s.order.clear();
        s.order.extend(
            choices
                .iter()
                .enumerate()
                .map(|(i, c)| (pivot_order(c.pivot), i as u32)),
        );
        s.order.sort_unstable();
        s.sets.reset(choices.len());
        for (n, &(_, i)) in s.order.iter().enumerate() {
            if let Some((target, _)) = choices[i as usize].target {
                // A target outside the listed cells (a brick below, for a
                // vertical merge) joins nothing else this step.
                let wanted = pivot_order(target);
                if let Ok(t) = s.order.binary_search_by_key(&wanted, |&(o, _)| o) {
                    s.sets.union(n as u32, t as u32);
                }
            }
        }
        let count = s.sets.labels_into(&mut s.labels, &mut s.root_ids);
        // Count each cluster's cells, edges and loners, then place them in
        // pivot order at their cluster's place in the flat lists.
        self.ends.clear();
        self.ends.resize(count, [0; 3]);
        for (n, &(_, i)) in s.order.iter().enumerate() {
            let end = &mut self.ends[s.labels[n] as usize];
            end[0] += 1;
            end[if choices[i as usize].target.is_some() {
                1
            } else {
                2
            }] += 1;
        }
        s.fill.clear();
        let mut total = [0; 3];
        for end in &mut self.ends {
            s.fill.push(total);
            for (t, e) in total.iter_mut().zip(end.iter_mut()) {
                *t += *e;
                *e = *t;
            }
        }
        // Every slot is written below; the fillers only size the lists.
        self.cells.resize(total[0] as usize, first.key);
        self.edges
            .resize(total[1] as usize, (IVec3::ZERO, IVec3::ZERO));
        self.loners
            .resize(total[2] as usize, (first.key, IVec3::ZERO));
        for (n, &(_, i)) in s.order.iter().enumerate() {
            let c = &choices[i as usize];
            let fill = &mut s.fill[s.labels[n] as usize];
            self.cells[fill[0] as usize] = c.key;
            fill[0] += 1;
            match c.target {
                Some((_, voxel)) => {
                    self.edges[fill[1] as usize] = (c.pivot, voxel);
                    fill[1] += 1;
                }
                None => {
                    self.loners[fill[2] as usize] = (c.key, c.pivot);
                    fill[2] += 1;
                }
            }
        }
    }
}

impl<K> ClusterSet<K> {
    /// The clusters in order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = Cluster<'_, K>> + '_ {
        (0..self.ends.len()).map(move |i| {
            let start = if i == 0 { [0; 3] } else { self.ends[i - 1] };
            let [c, e, l] = self.ends[i].map(|x| x as usize);
            let [cs, es, ls] = start.map(|x| x as usize);
            Cluster {
                cells: &self.cells[cs..c],
                edges: &self.edges[es..e],
                loners: &self.loners[ls..l],
            }
        })
    }

    /// The number of clusters.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }
}

/// Sort key of a pivot: layer, then z, then x, as one number, for a sort
/// that runs every time step: 21 bits a coordinate, each offset to be
/// non-negative, which holds any grid (at most 2048 voxels a side).
pub fn pivot_order(p: IVec3) -> u64 {
    const OFFSET: i32 = 1 << 20;
    let bits = |v: i32| {
        debug_assert!(
            (-OFFSET..OFFSET).contains(&v),
            "coordinate {v} within 21 bits"
        );
        (v + OFFSET) as u64
    };
    (bits(p.y) << 42) | (bits(p.z) << 21) | bits(p.x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pivot_order_is_layer_then_z_then_x() {
        // Every pair of a few coordinates each way, negative ones too: the
        // number sorts as the (y, z, x) tuple does.
        let values = [-(1 << 20), -3, -1, 0, 1, 2, 63, 2047, (1 << 20) - 1];
        let mut pivots = Vec::new();
        for &y in &values[..4] {
            for &z in &values {
                for &x in &values {
                    pivots.push(IVec3::new(x, y, z));
                }
            }
        }
        for &a in &pivots {
            for &b in &pivots {
                assert_eq!(
                    pivot_order(a).cmp(&pivot_order(b)),
                    (a.y, a.z, a.x).cmp(&(b.y, b.z, b.x)),
                    "{a} against {b}"
                );
            }
        }
    }

    #[test]
    fn chains_and_loners_form_clusters() {
        let c = |key: u32, x: i32, target: Option<u32>| CellChoice {
            key,
            pivot: IVec3::new(x, 0, 0),
            target: target.map(|t| (IVec3::new(t as i32, 0, 0), IVec3::new(t as i32, 0, 0))),
        };
        // 0 → 1 ← 2, 3 alone, 4 → 5, listed out of pivot order.
        let mut set = ClusterSet::default();
        set.rebuild(&[
            c(5, 5, Some(4)),
            c(0, 0, Some(1)),
            c(1, 1, None),
            c(3, 3, None),
            c(2, 2, Some(1)),
            c(4, 4, Some(5)),
        ]);
        let found: Vec<Cluster<u32>> = set.iter().collect();
        assert_eq!(found.len(), 3);
        assert_eq!(found[0].cells, [0, 1, 2]);
        assert_eq!(
            found[0].edges,
            [
                (IVec3::new(0, 0, 0), IVec3::new(1, 0, 0)),
                (IVec3::new(2, 0, 0), IVec3::new(1, 0, 0))
            ]
        );
        assert_eq!(found[0].loners, [(1, IVec3::new(1, 0, 0))]);
        assert_eq!(found[1].cells, [3]);
        assert!(found[1].edges.is_empty());
        assert_eq!(found[1].loners, [(3, IVec3::new(3, 0, 0))]);
        assert_eq!(found[2].cells, [4, 5]);
        assert_eq!(found[2].edges.len(), 2);
        // A second step reuses the set: nothing of the first is left.
        set.rebuild(&[c(7, 1, None)]);
        let found: Vec<Cluster<u32>> = set.iter().collect();
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].cells, [7]);
        assert_eq!(found[0].loners, [(7, IVec3::new(1, 0, 0))]);
        set.rebuild(&[]);
        assert!(set.is_empty());
    }
}
