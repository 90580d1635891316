//! Re-tiling the one-layer bricks around one brick: its window is the
//! brick with the bricks beside, above and below it; the exact search
//! treats every outside brick it touches as a piece of its own, so its
//! tilings tie together as many of them as possible, and the caller judges
//! the best-ranked ones on the whole layout.

use super::MAX_EXACT_CELLS;
use super::exact_tiling::best_tilings;
use super::window::{Tiling, Window};
use crate::brick::{BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::IVec3;

/// How hard one window is searched.
pub(crate) struct AroundSearch {
    /// Search nodes of the exact search.
    pub budget: usize,
    /// Tilings of a window weighed...
    pub candidates: usize,
    /// ...and how many of them, best ranked first, are judged on the whole
    /// layout.
    pub checked: usize,
}

/// Re-tiles the window around the brick `key`. A tiling is a candidate
/// when it ties no fewer of the bricks around as the old bricks did and
/// `rank` (of the window's bricks) is no lower; the best-ranked
/// candidates are placed one at a time and the first `accept` takes is
/// kept. Never uses more of a type than `counts` allows or the layout
/// used already. Returns whether a tiling was kept; otherwise the layout
/// is as it was.
pub(crate) fn retile_around(
    index: &mut LayoutIndex,
    key: u32,
    library: &BrickLibrary,
    colors: &VoxelColors,
    counts: &TypeCounts,
    search: &AroundSearch,
    rank: fn(&LayoutIndex, &[u32]) -> usize,
    mut accept: impl FnMut(&LayoutIndex, &Tiling) -> bool,
) -> bool {
    let brick = index.brick(key);
    let mut region = vec![key];
    region.extend(index.horizontal_neighbours(&brick));
    region.extend(index.vertical_neighbours(&brick));
    // The window is re-tiled in single layers: on brick layers tall bricks
    // stay; on plate layers a brick comes out as plates that can stagger
    // with the plates beside it.
    let plates = library.plates_per_layer() == 1;
    region.retain(|&r| plates || index.brick(r).dims.y == 1);
    if !region.contains(&key) {
        return false;
    }
    region.sort_unstable();
    region.dedup();
    let cells: u32 = region.iter().map(|&r| index.brick(r).volume()).sum();
    if cells as usize > MAX_EXACT_CELLS {
        return false;
    }
    let before = rank(index, &region);
    let pieces_before = local_pieces(index, &region);
    let window = Window::take_out(index, &region);
    let limit = window.counts_without(&counts.allowing_current_use());
    let outside: HashMap<IVec3, u32> = window
        .cells
        .iter()
        .flat_map(|&c| [c + IVec3::Y, c - IVec3::Y])
        .filter_map(|v| index.key_at(v).map(|k| (v, k)))
        .collect();
    let tilings = best_tilings(
        &window.cells,
        &outside,
        library,
        limit,
        search.budget,
        colors,
        search.candidates,
    );
    let mut ranked: Vec<(usize, Tiling)> = tilings
        .into_iter()
        .filter(|t| t.local_components <= pieces_before)
        .map(|t| {
            let keys = window.place(index, &t.bricks);
            let n = rank(index, &keys);
            window.withdraw(index, keys);
            (n, t)
        })
        .filter(|(n, _)| *n >= before)
        .collect();
    ranked.sort_by_key(|(n, _)| std::cmp::Reverse(*n));
    for (_, t) in ranked.into_iter().take(search.checked) {
        let keys = window.place(index, &t.bricks);
        if accept(index, &t) {
            return true;
        }
        window.withdraw(index, keys);
    }
    window.restore(index);
    false
}

/// Pieces among `keys` and the bricks they touch, joined only through
/// contacts of `keys`: what the window search scores.
fn local_pieces(index: &LayoutIndex, keys: &[u32]) -> usize {
    let mut nodes: HashMap<u32, u32> = HashMap::new();
    let mut edges = Vec::new();
    for &k in keys {
        for n in index.vertical_neighbours(&index.brick(k)) {
            edges.push((k, n));
        }
    }
    for &(a, b) in &edges {
        for k in [a, b] {
            let next = nodes.len() as u32;
            nodes.entry(k).or_insert(next);
        }
    }
    for &k in keys {
        let next = nodes.len() as u32;
        nodes.entry(k).or_insert(next);
    }
    let mut uf = UnionFind::new(nodes.len());
    let mut pieces = nodes.len();
    for (a, b) in edges {
        if uf.union(nodes[&a], nodes[&b]) {
            pieces -= 1;
        }
    }
    pieces
}

/// Distinct pairs of bricks in vertical contact with at least one of
/// `keys`: more pairs, more paths through the window.
pub(crate) fn contact_pairs(index: &LayoutIndex, keys: &[u32]) -> usize {
    let mut pairs: HashSet<(u32, u32)> = HashSet::new();
    for &k in keys {
        for n in index.vertical_neighbours(&index.brick(k)) {
            pairs.insert((k.min(n), k.max(n)));
        }
    }
    pairs.len()
}

/// Studs that `keys` share with the bricks above and below them (each
/// pair of voxels once): more studs, more clutch.
pub(crate) fn shared_studs(index: &LayoutIndex, keys: &[u32]) -> usize {
    let mut studs: HashSet<(IVec3, IVec3)> = HashSet::new();
    for &k in keys {
        let b = index.brick(k);
        for c in b.cells() {
            for d in [IVec3::Y, -IVec3::Y] {
                let v = c + d;
                if index.key_at(v).is_some_and(|n| n != k) {
                    let pair = if d.y > 0 { (c, v) } else { (v, c) };
                    studs.insert(pair);
                }
            }
        }
    }
    studs.len()
}
