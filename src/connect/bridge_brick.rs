//! Bridge bricks: when no window search joins two pieces side by side,
//! one brick is laid across their boundary and only the rest of the
//! bricks it cuts into is re-tiled. Fixing the one brick the join needs
//! leaves the search a few cells instead of a window of forty, where the
//! exact search runs out of nodes and the greedy one merges the wrong
//! pairs first: a figure's arm, one layer thick where it meets the
//! shoulder, is joined by a brick from the shoulder to under the arm's
//! upper layer.

use super::relayout::labels;
use crate::brick::{Brick, BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::retile::{Window, best_tilings, flat_footprints, outside_labels, painted};
use bevy::platform::collections::HashSet;
use glam::IVec3;

/// Search nodes for the tiling of what a bridge leaves of the bricks it
/// cuts: a handful of cells.
const REST_BUDGET: usize = 1_000;

/// What a bridge is judged against: the layout's pieces before it and
/// the quantities it must respect.
pub(super) struct BridgeAttempt<'a> {
    pub count: usize,
    pub counts: &'a TypeCounts,
    pub colors: &'a VoxelColors,
}

/// Lays a library brick across the boundary of the side-by-side bricks
/// `a` and `b` (both one layer high): every footprint and place that
/// covers cells of both, in the colour its voxels keep, that reaches a
/// piece on each side (a brick of it above or below, or all of it under
/// the bridge), with the rest of the bricks it cuts re-tiled. Keeps the
/// first that leaves fewer pieces without going further beyond the
/// quantities; otherwise the layout is as it was.
pub(super) fn try_bridge(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    a: u32,
    b: u32,
    at: &BridgeAttempt,
) -> bool {
    let (ba, bb) = (index.brick(a), index.brick(b));
    if ba.dims.y != 1 || bb.dims.y != 1 || ba.pos.y != bb.pos.y {
        return false;
    }
    let excess = at.counts.excess();
    let lo = ba.pos.min(bb.pos);
    let hi = ba.end().max(bb.end());
    let mut pieces = Pieces::of(index, ba.pos, bb.pos);
    for (dims, _) in flat_footprints(library) {
        for z in lo.z - dims.z as i32 + 1..hi.z {
            for x in lo.x - dims.x as i32 + 1..hi.x {
                let Some(bridge) = painted(IVec3::new(x, lo.y, z), dims, at.colors) else {
                    continue;
                };
                let Some(cut) = cut_bricks(index, &bridge, pieces.a, pieces.b) else {
                    continue;
                };
                if !pieces.bridged_by(index, &bridge, &cut) {
                    continue;
                }
                if lay(index, library, &bridge, &cut, at, excess) {
                    return true;
                }
                // The layout is as it was, under new keys.
                pieces = Pieces::of(index, ba.pos, bb.pos);
            }
        }
    }
    false
}

/// The pieces of the layout (by brick key) and the keys of the pair's
/// bricks, found by place.
struct Pieces {
    label: Vec<u32>,
    bricks_of: Vec<usize>,
    a: u32,
    b: u32,
}

impl Pieces {
    fn of(index: &LayoutIndex, a: IVec3, b: IVec3) -> Self {
        let (label, count) = labels(index);
        let mut bricks_of = vec![0usize; count];
        for k in index.keys() {
            bricks_of[label[k as usize] as usize] += 1;
        }
        let key = |p: IVec3| {
            index
                .key_at(p)
                .expect("the pair's bricks are in the layout")
        };
        Self {
            label,
            bricks_of,
            a: key(a),
            b: key(b),
        }
    }

    /// Whether `bridge`, laid over the bricks `cut`, reaches the pieces of
    /// both: a brick of each above or below it, or all of a piece under it.
    fn bridged_by(&self, index: &LayoutIndex, bridge: &Brick, cut: &[u32]) -> bool {
        let touching = index.vertical_neighbours(bridge);
        [self.a, self.b].iter().all(|&k| {
            let side = self.label[k as usize];
            let absorbed = cut
                .iter()
                .filter(|&&c| self.label[c as usize] == side)
                .count();
            absorbed == self.bricks_of[side as usize]
                || touching
                    .iter()
                    .any(|&n| self.label[n as usize] == side && !cut.contains(&n))
        })
    }
}

/// The bricks `bridge` cuts into, when it covers cells of both `a` and
/// `b`, lies on layout voxels only and cuts one-layer bricks only, and is
/// not one of the two already.
fn cut_bricks(index: &LayoutIndex, bridge: &Brick, a: u32, b: u32) -> Option<Vec<u32>> {
    let mut cut = Vec::new();
    for c in bridge.cells() {
        let k = index.key_at(c)?;
        if index.brick(k).dims.y != 1 {
            return None;
        }
        if !cut.contains(&k) {
            cut.push(k);
        }
    }
    let same = |k: u32| index.brick(k) == *bridge;
    (cut.contains(&a) && cut.contains(&b) && !same(a) && !same(b)).then_some(cut)
}

/// Takes `cut` out, lays `bridge` and tiles the rest of their cells; keeps
/// it when the layout has fewer pieces than `at.count` and no more excess
/// than `excess`.
fn lay(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    bridge: &Brick,
    cut: &[u32],
    at: &BridgeAttempt,
    excess: i64,
) -> bool {
    let window = Window::take_out(index, cut);
    let mut limit = window.counts_without(&at.counts.allowing_current_use());
    if !limit.has_room(bridge) {
        window.restore(index);
        return false;
    }
    limit.replace(&[], &[*bridge]);
    let under: HashSet<IVec3> = bridge.cells().collect();
    let rest: Vec<IVec3> = window
        .cells
        .iter()
        .copied()
        .filter(|c| !under.contains(c))
        .collect();
    let mut keys = window.place(index, &[*bridge]);
    let (without, _) = labels(index);
    let outside = outside_labels(index, &rest, &without);
    let tiling = if rest.is_empty() {
        Some(Vec::new())
    } else {
        best_tilings(&rest, &outside, library, limit, REST_BUDGET, at.colors, 1)
            .into_iter()
            .next()
            .map(|t| t.bricks)
    };
    if let Some(bricks) = tiling {
        keys.extend(window.place(index, &bricks));
        if labels(index).1 < at.count && TypeCounts::of(index, library).excess() <= excess {
            return true;
        }
    }
    window.withdraw(index, keys);
    window.restore(index);
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{BrickColor, Layout};
    use crate::config::Settings;
    use glam::UVec3;

    fn brick(pos: IVec3, dims: UVec3) -> Brick {
        let mut b = Brick::unit(pos, BrickColor::Wildcard);
        b.dims = dims;
        b
    }

    #[test]
    fn a_bridge_joins_an_arm_whose_upper_layer_starts_past_the_shoulder() {
        // Layer 0: a 1x2 shoulder at x 0..2 under a 1x2 at x 0..2 in layer
        // 1, beside it a 1x4 arm at x 2..6. Layer 2: the arm's upper 1x3 at
        // x 3..6, over nothing of the shoulder. Two pieces: the shoulder
        // pair, the arm. A 1x4 at x 1..5 in layer 1 sits on the shoulder at
        // x 1 and under the arm's upper layer at x 3 and 4: one piece.
        let layout = Layout {
            dims: UVec3::new(6, 3, 1),
            bricks: vec![
                brick(IVec3::ZERO, UVec3::new(2, 1, 1)),
                brick(IVec3::Y, UVec3::new(2, 1, 1)),
                brick(IVec3::new(2, 1, 0), UVec3::new(4, 1, 1)),
                brick(IVec3::new(3, 2, 0), UVec3::new(3, 1, 1)),
            ],
        };
        let library = Settings::embedded_default().library;
        let mut index = LayoutIndex::new(layout.clone());
        assert_eq!(labels(&index).1, 2);
        let (a, b) = (1, 2);
        let counts = TypeCounts::of(&index, &library);
        let colors = VoxelColors::default();
        let at = BridgeAttempt {
            count: 2,
            counts: &counts,
            colors: &colors,
        };
        assert!(try_bridge(&mut index, &library, a, b, &at));
        assert_eq!(labels(&index).1, 1);
        // Exact cover of the same voxels, library sizes only.
        let mut after: Vec<IVec3> = index
            .keys()
            .flat_map(|k| index.brick(k).cells().collect::<Vec<_>>())
            .collect();
        let mut before: Vec<IVec3> = layout.bricks.iter().flat_map(|b| b.cells()).collect();
        after.sort_by_key(|c| (c.y, c.z, c.x));
        before.sort_by_key(|c| (c.y, c.z, c.x));
        assert_eq!(after, before);
        for k in index.keys() {
            assert!(library.find(index.brick(k).dims).is_some());
        }
    }

    #[test]
    fn no_bridge_joins_pieces_that_only_one_layer_holds() {
        // In layer 0: a 1x2 under a 1x2 (a piece), then a 1x8 and a 1x2
        // side by side with nothing above or below (two pieces). A bridge
        // across the 1x8 and the last 1x2 has nothing above or below it
        // either: the pieces only multiply, so none is kept.
        let layout = Layout {
            dims: UVec3::new(12, 2, 1),
            bricks: vec![
                brick(IVec3::ZERO, UVec3::new(2, 1, 1)),
                brick(IVec3::new(2, 0, 0), UVec3::new(8, 1, 1)),
                brick(IVec3::new(10, 0, 0), UVec3::new(2, 1, 1)),
                brick(IVec3::Y, UVec3::new(2, 1, 1)),
            ],
        };
        let library = Settings::embedded_default().library;
        let mut index = LayoutIndex::new(layout);
        let count = labels(&index).1;
        assert_eq!(count, 3);
        let counts = TypeCounts::of(&index, &library);
        let colors = VoxelColors::default();
        let at = BridgeAttempt {
            count,
            counts: &counts,
            colors: &colors,
        };
        assert!(!try_bridge(&mut index, &library, 1, 2, &at));
        assert_eq!(labels(&index).1, 3);
    }
}
