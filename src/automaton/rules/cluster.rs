//! Phase 2: the potential mergeable clusters, i.e. the weakly connected
//! components of the graph whose edges are the cells' best merges.

use crate::union_find::UnionFind;
use bevy::platform::collections::HashMap;
use glam::IVec3;
use std::hash::Hash;

/// One cell as phase 2 sees it: its key, pivot and best merge (the probed
/// voxel and the key of the brick there).
#[derive(Debug, Clone, Copy)]
pub struct CellChoice<K> {
    /// The brick the cell belongs to.
    pub key: K,
    /// The brick's pivot voxel, which names it in the seed's Algorithm 7.
    pub pivot: IVec3,
    /// The neighbour brick it wants to merge with and that brick's pivot;
    /// `None` when no merge is possible.
    pub target: Option<(K, IVec3)>,
}

/// A potential mergeable cluster: its cells in pivot order and the best-
/// merge edges among them, as (source pivot, probed voxel) so that they stay
/// meaningful while phase 3 merges the cells they started from.
#[derive(Debug, Clone, PartialEq)]
pub struct Cluster<K> {
    /// The bricks of the cluster, each once.
    pub cells: Vec<K>,
    /// The wanted merges between them, pivot to pivot.
    pub edges: Vec<(IVec3, IVec3)>,
    /// Cells with no possible merge, with their pivots.
    pub loners: Vec<(K, IVec3)>,
}

/// Clusters in order of their first cell's pivot (layer, z, x); a cell with
/// no best merge is a cluster of its own without edges.
pub fn clusters<K: Copy + Eq + Hash>(choices: &[CellChoice<K>]) -> Vec<Cluster<K>> {
    let mut order: Vec<usize> = (0..choices.len()).collect();
    order.sort_by_key(|&i| pivot_order(choices[i].pivot));
    let mut index: HashMap<K, u32> = HashMap::with_capacity(choices.len());
    for (n, &i) in order.iter().enumerate() {
        index.insert(choices[i].key, n as u32);
    }
    let mut uf = UnionFind::new(order.len());
    for (n, &i) in order.iter().enumerate() {
        if let Some((target, _)) = choices[i].target {
            // A target outside the listed cells (a brick below, for a
            // vertical merge) joins nothing else this step.
            if let Some(&t) = index.get(&target) {
                uf.union(n as u32, t);
            }
        }
    }
    let (labels, count) = uf.labels();
    let mut out: Vec<Cluster<K>> = (0..count)
        .map(|_| Cluster {
            cells: Vec::new(),
            edges: Vec::new(),
            loners: Vec::new(),
        })
        .collect();
    for (n, &i) in order.iter().enumerate() {
        let c = &choices[i];
        let cluster = &mut out[labels[n] as usize];
        cluster.cells.push(c.key);
        match c.target {
            Some((_, voxel)) => cluster.edges.push((c.pivot, voxel)),
            None => cluster.loners.push((c.key, c.pivot)),
        }
    }
    out
}

/// Sort key of a pivot: layer, then z, then x.
pub fn pivot_order(p: IVec3) -> (i32, i32, i32) {
    (p.y, p.z, p.x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains_and_loners_form_clusters() {
        let c = |key: u32, x: i32, target: Option<u32>| CellChoice {
            key,
            pivot: IVec3::new(x, 0, 0),
            target: target.map(|t| (t, IVec3::new(t as i32, 0, 0))),
        };
        // 0 → 1 ← 2, 3 alone, 4 → 5
        let found = clusters(&[
            c(0, 0, Some(1)),
            c(1, 1, None),
            c(2, 2, Some(1)),
            c(3, 3, None),
            c(4, 4, Some(5)),
            c(5, 5, Some(4)),
        ]);
        assert_eq!(found.len(), 3);
        assert_eq!(found[0].cells, vec![0, 1, 2]);
        assert_eq!(found[0].edges.len(), 2);
        assert_eq!(found[1].cells, vec![3]);
        assert!(found[1].edges.is_empty());
        assert_eq!(found[1].loners, vec![(3, IVec3::new(3, 0, 0))]);
        assert_eq!(found[0].loners, vec![(1, IVec3::new(1, 0, 0))]);
        assert_eq!(found[2].cells, vec![4, 5]);
    }
}
