//! Reinforcing weak points: a brick whose loss would split the sculpture
//! is re-tiled together with the bricks around it, and a tiling is kept
//! when the whole layout then has fewer weak points, no more pieces and no
//! deeper shortfall.

use super::exact_tiling::best_tilings;
use super::relayout::{MAX_EXACT_CELLS, RelayoutOutcome, labels};
use super::weak_points::weak_points_in;
use super::window::{Tiling, Window};
use crate::brick::{BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::IVec3;

/// Search nodes per reinforcing window: a quick look, since most weak
/// points are where the shape itself is thin and no tiling helps.
const REINFORCE_BUDGET: usize = 500;
/// Tilings of a window weighed per weak point...
const CANDIDATES: usize = 4;
/// ...and how many of them, most contacts first, are checked against the
/// whole layout.
const CHECKED: usize = 2;

/// One pass over the weak points not in `tried`, in layout order, keeping
/// every re-tiling that lowers the count; returns whether one did. Every
/// weak point tried is added to `tried`; at most `max_tries` are tried in
/// all, and each try counts as a window search. A tiling never uses more
/// of a type than the user owns or than the layout used already.
///
/// The window's search treats every outside brick it touches as a piece of
/// its own, so the tilings it returns tie together as many of them as
/// possible; one that ties all of them can never split the layout (every
/// path through the old window goes through the new one), others are
/// checked. Of those that tie no fewer than the old bricks and have no
/// fewer contacts, the ones with the most contacts are checked against the
/// whole layout's weak points.
pub fn reinforce_pass(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    colors: &VoxelColors,
    out: &mut RelayoutOutcome,
    max_searches: usize,
    max_tries: usize,
    tried: &mut HashSet<IVec3>,
) -> bool {
    let weak = weak_points_in(index);
    let mut current = weak.len();
    let (_, pieces) = labels(index);
    let mut counts = TypeCounts::of(index, library);
    let mut any = false;
    'points: for w in &weak {
        if tried.len() >= max_tries || out.relayouts_tried >= max_searches {
            break;
        }
        if !tried.insert(w.pos) {
            continue;
        }
        out.relayouts_tried += 1;
        // An earlier re-tiling of this pass may have taken it away.
        let Some(k) = index.key_at(w.pos).filter(|&k| index.brick(k) == *w) else {
            continue;
        };
        let mut region = vec![k];
        region.extend(index.horizontal_neighbours(w));
        region.extend(index.vertical_neighbours(w));
        // Tall bricks stay: the window is re-tiled in single layers.
        region.retain(|&r| index.brick(r).dims.y == 1);
        if !region.contains(&k) {
            continue;
        }
        region.sort_unstable();
        region.dedup();
        let cells: u32 = region.iter().map(|&r| index.brick(r).volume()).sum();
        if cells as usize > MAX_EXACT_CELLS {
            continue;
        }
        let before = contacts(index, &region);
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
            REINFORCE_BUDGET,
            colors,
            CANDIDATES,
        );
        let mut ranked: Vec<(usize, Tiling)> = tilings
            .into_iter()
            .filter(|t| t.local_components <= pieces_before)
            .map(|t| {
                let keys = window.place(index, &t.bricks);
                let n = contacts(index, &keys);
                window.withdraw(index, keys);
                (n, t)
            })
            .filter(|(n, _)| *n >= before)
            .collect();
        ranked.sort_by_key(|(n, _)| std::cmp::Reverse(*n));
        for (_, t) in ranked.into_iter().take(CHECKED) {
            let keys = window.place(index, &t.bricks);
            if t.local_components == 1 || labels(index).1 <= pieces {
                let now = weak_points_in(index).len();
                if now < current {
                    current = now;
                    counts = TypeCounts::of(index, library);
                    out.reinforcements += 1;
                    any = true;
                    continue 'points;
                }
            }
            window.withdraw(index, keys);
        }
        window.restore(index);
    }
    any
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

/// Distinct pairs of bricks in vertical contact with at least one of `keys`.
fn contacts(index: &LayoutIndex, keys: &[u32]) -> usize {
    let mut pairs: HashSet<(u32, u32)> = HashSet::new();
    for &k in keys {
        for n in index.vertical_neighbours(&index.brick(k)) {
            pairs.insert((k.min(n), k.max(n)));
        }
    }
    pairs.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, Layout};
    use crate::config::Settings;
    use glam::UVec3;

    #[test]
    fn a_bridge_of_one_brick_is_re_tiled_into_a_ring() {
        // Two 2x2 below; above them a 2x2 across the middle and a 1x2 at
        // each end: the middle brick and both lower ones are weak points.
        let layout = Layout {
            dims: UVec3::new(4, 2, 2),
            bricks: vec![
                Brick::wildcard([0, 0, 0], [2, 1, 2]),
                Brick::wildcard([2, 0, 0], [2, 1, 2]),
                Brick::wildcard([0, 1, 0], [1, 1, 2]),
                Brick::wildcard([1, 1, 0], [2, 1, 2]),
                Brick::wildcard([3, 1, 0], [1, 1, 2]),
            ],
        };
        let mut index = layout.index();
        assert_eq!(weak_points_in(&index).len(), 3);
        let library = Settings::embedded_default().library;
        let mut out = RelayoutOutcome::default();
        let mut tried = HashSet::new();
        let colors = VoxelColors::default();
        assert!(reinforce_pass(
            &mut index, &library, &colors, &mut out, 100, 100, &mut tried
        ));
        assert!(out.reinforcements >= 1);
        let after = index.layout();
        assert!(weak_points_in(&index).len() < 3, "{after:?}");
        assert_eq!(labels(&index).1, 1);
        let cells: usize = after.bricks.iter().map(|b| b.volume() as usize).sum();
        assert_eq!(cells, 16);
        assert!(after.bricks.iter().all(|b| library.find(b.dims).is_some()));
    }
}
