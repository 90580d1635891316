//! Reinforcing weak points: a brick whose loss would split the sculpture
//! is re-tiled together with the bricks around it, and a tiling is kept
//! when the whole layout then has fewer weak points, no more pieces and no
//! deeper shortfall.

use super::relayout::RelayoutOutcome;
use super::weak_points::BrickGraph;
use crate::brick::{BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::retile::{AroundSearch, contact_pairs, retile_around};
use bevy::platform::collections::HashSet;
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
    // The graph as the pass found it or last changed it: a tiling's count
    // looks again at the bricks it changed only.
    let mut graph = BrickGraph::of(index);
    let (weak, pieces) = graph.weak_points_and_pieces(index);
    let mut current = weak.len();
    let mut counts = TypeCounts::of(index, library);
    let mut any = false;
    for w in &weak {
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
        let search = AroundSearch {
            budget: REINFORCE_BUDGET,
            candidates: CANDIDATES,
            checked: CHECKED,
        };
        let kept = retile_around(
            index,
            k,
            library,
            colors,
            &counts,
            &search,
            contact_pairs,
            |index, t| {
                let (now, pieces_now) = graph.weak_points_and_pieces(index);
                if t.local_components != 1 && pieces_now > pieces {
                    return false;
                }
                let now = now.len();
                let fewer = now < current;
                if fewer {
                    current = now;
                }
                fewer
            },
        );
        if kept {
            counts = TypeCounts::of(index, library);
            graph = BrickGraph::of(index);
            out.reinforcements += 1;
            any = true;
        }
    }
    any
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, Layout};
    use crate::config::Settings;
    use crate::connect::relayout::labels;
    use crate::connect::weak_points::weak_points_in;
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
