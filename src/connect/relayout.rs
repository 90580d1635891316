//! Re-layout at component boundaries (after Testuz, Schwartzburg & Pauly,
//! 2013). Two bricks side by side in different components are joined by
//! merging them when their sizes allow; otherwise the bricks around their
//! shared boundary, in its layer and the layers just above and below, are
//! taken out and the window re-tiled, by exact search for the tiling that
//! joins the most on small windows, by greedy restarts on bigger ones. A
//! round keeps its change only when it lowers the number of components
//! without deepening a shortfall, so the stage never makes a layout worse
//! (a layout already short of bricks may go shorter to become one piece).

use super::bridge_brick::{BridgeAttempt, try_bridge};
use super::feasibility::Prover;
use crate::automaton::rules::merge_rule::try_merge;
use crate::brick::{BrickGrid, BrickStore, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::retile::{MAX_EXACT_CELLS, Tiling, Window, best_tilings, greedy_tiling, outside_labels};
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};

/// The component label of every live brick, indexed by key (`u32::MAX` for
/// removed ones), numbered in key order; and how many components there are.
pub fn labels(index: &LayoutIndex) -> (Vec<u32>, usize) {
    let n = index.key_bound();
    let mut uf = UnionFind::new(n);
    for k in index.keys() {
        let b = index.brick(k);
        for c in b.footprint_at(b.end().y) {
            if let Some(above) = index.key_at(c) {
                uf.union(k, above);
            }
        }
    }
    let mut label = vec![u32::MAX; n];
    let mut of_root = vec![u32::MAX; n];
    let mut count = 0;
    for k in index.keys() {
        let r = uf.find(k) as usize;
        if of_root[r] == u32::MAX {
            of_root[r] = count;
            count += 1;
        }
        label[k as usize] = of_root[r];
    }
    (label, count as usize)
}

/// The label of the component with the most voxels (the last of equals):
/// the main piece, which loose parts are to join.
pub fn largest_piece(index: &LayoutIndex, labels: &[u32], count: usize) -> u32 {
    let mut voxels = vec![0u32; count];
    for k in index.keys() {
        voxels[labels[k as usize] as usize] += index.brick(k).volume();
    }
    (0..count).max_by_key(|&l| voxels[l]).unwrap_or(0) as u32
}

/// Pairs of bricks side by side in different components, at most
/// `per_pair` for each pair of components, in layout order.
fn boundary_pairs(index: &LayoutIndex, labels: &[u32], per_pair: usize) -> Vec<(u32, u32)> {
    let mut keys: Vec<u32> = index.keys().collect();
    keys.sort_by_key(|&k| {
        let p = index.brick(k).pos;
        (p.y, p.z, p.x)
    });
    let mut seen: HashMap<(u32, u32), usize> = HashMap::new();
    let mut out = Vec::new();
    for a in keys {
        let ba = index.brick(a);
        for b in index.horizontal_neighbours(&ba) {
            let (la, lb) = (labels[a as usize], labels[b as usize]);
            if la == lb || a > b {
                continue; // same component, or met already from b's side
            }
            let n = seen.entry((la.min(lb), la.max(lb))).or_default();
            if *n < per_pair {
                *n += 1;
                out.push((a, b));
            }
        }
    }
    out
}

/// What the re-layout did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RelayoutOutcome {
    /// Pieces joined by merging two bricks across them.
    pub direct_merges: usize,
    /// Windows re-tiled and kept.
    pub relayouts_kept: usize,
    /// Windows re-tiled in all.
    pub relayouts_tried: usize,
    /// Weak points re-tiled away (see `reinforce`).
    pub reinforcements: usize,
}

/// One round: the first boundary change that lowers the component count.
/// Returns false when no boundary pair could be joined.
/// Gives up once `max_searches` window searches have been made in all.
/// Bricks on voxels the prover has shown stuck only join each other;
/// every re-tiled voxel keeps its colour (`colors`).
pub fn relayout_round(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    colors: &VoxelColors,
    out: &mut RelayoutOutcome,
    max_searches: usize,
    prover: &Prover,
) -> bool {
    let (labels, count) = labels(index);
    if count <= 1 {
        return false;
    }
    let counts = TypeCounts::of(index, library);
    let excess = counts.excess();
    // Greedy windows stay within a quarter of the model: past that, the
    // window is mostly bricks that were never in question.
    let voxels: usize = index.keys().map(|k| index.brick(k).volume() as usize).sum();
    let greedy_cells = (voxels / 4).clamp(MAX_EXACT_CELLS, MAX_WINDOW_CELLS);
    // Pairs by pivot: a failed attempt puts its bricks back under new keys.
    let pairs: Vec<_> = boundary_pairs(index, &labels, 6)
        .into_iter()
        .map(|(a, b)| (index.brick(a).pos, index.brick(b).pos))
        .collect();
    // Every pair with small exact windows first, then every pair with
    // greedy windows that grow bigger, then every pair with a longer exact
    // search, then bridge bricks: the exact search's best tiling leaves
    // later rounds the most room, and most joins need only a quick one.
    for (step, &(pa, pb)) in [
        Step::Window(Search::Exact(QUICK_BUDGET)),
        Step::Window(Search::Greedy),
        Step::Window(Search::Exact(SEARCH_BUDGET)),
        Step::Bridge,
    ]
    .into_iter()
    .flat_map(|s| pairs.iter().map(move |p| (s, p)))
    {
        if out.relayouts_tried >= max_searches {
            return false;
        }
        let (Some(a), Some(b)) = (index.key_at(pa), index.key_at(pb)) else {
            continue;
        };
        let (ba, bb) = (index.brick(a), index.brick(b));
        // A part proven stuck never joins the main piece, but the pieces
        // of a stuck part may still join each other.
        let stuck = |brick: &crate::brick::Brick| brick.cells().any(|c| prover.is_stuck(c));
        if stuck(&ba) != stuck(&bb) {
            continue;
        }
        if step == Step::Window(Search::Exact(QUICK_BUDGET))
            && let Ok(merged) = try_merge(&ba, &bb, library)
        {
            let mut after = counts.clone();
            after.replace(&[ba, bb], &[merged]);
            if after.excess() <= excess {
                index.merge(a, b, merged);
                out.direct_merges += 1;
                return true;
            }
        }
        out.relayouts_tried += 1;
        let joined = match step {
            Step::Window(search) => {
                let start = Attempt {
                    count,
                    counts: &counts,
                    search,
                    greedy_cells,
                    colors,
                };
                try_relayout(index, library, a, b, &start)
            }
            Step::Bridge => {
                let at = BridgeAttempt {
                    count,
                    counts: &counts,
                    colors,
                };
                try_bridge(index, library, a, b, &at)
            }
        };
        if joined {
            out.relayouts_kept += 1;
            return true;
        }
    }
    false
}

/// The layout's state at the start of a round, and how to search.
struct Attempt<'a> {
    count: usize,
    counts: &'a TypeCounts,
    search: Search,
    /// The largest greedy window.
    greedy_cells: usize,
    colors: &'a VoxelColors,
}

/// How a window is re-tiled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Search {
    /// Exact search within this many nodes, on windows of up to
    /// `MAX_EXACT_CELLS`.
    Exact(usize),
    /// Greedy restarts, on windows of up to `Attempt::greedy_cells`.
    Greedy,
}

/// What a round tries on each boundary pair, in turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    /// A window around the pair, re-tiled.
    Window(Search),
    /// One brick across the boundary, the rest of the bricks it cuts
    /// re-tiled (`bridge_brick`): where every window search failed.
    Bridge,
}

/// Re-tiles the neighbourhood of the boundary between `a` and `b` the way
/// `at.search` says; keeps the result only if the layout then has fewer
/// components and, unless it was short of bricks already, no more bricks
/// beyond the quantities than before. The window grows by one ring of
/// bricks when it fails.
///
/// The search scores tilings against the components of the layout without
/// the window; a tiling that promises fewer components is checked exactly.
fn try_relayout(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    a: u32,
    b: u32,
    at: &Attempt,
) -> bool {
    let excess = at.counts.excess();
    let mut region = vec![a, b];
    for _ in 0..WINDOW_GROWTHS {
        let ring: Vec<u32> = region
            .iter()
            .flat_map(|&k| {
                let brick = index.brick(k);
                let mut n = index.horizontal_neighbours(&brick);
                n.extend(index.vertical_neighbours(&brick));
                n
            })
            .collect();
        let before = region.len();
        region.extend(ring);
        region.sort_unstable();
        region.dedup();
        let cells: usize = region
            .iter()
            .map(|&k| index.brick(k).volume() as usize)
            .sum();
        let most = match at.search {
            Search::Exact(_) => MAX_EXACT_CELLS,
            Search::Greedy => at.greedy_cells,
        };
        if cells > most || region.len() == before && before > 2 {
            return false; // too big, or nothing more to grow into
        }
        let window = Window::take_out(index, &region);
        // Over-used types may keep their count but not grow it.
        let counts = window.counts_without(&at.counts.allowing_current_use());
        // Components without the window: the search joins what is left.
        let (without, outside_count) = labels(index);
        let outside = outside_labels(index, &window.cells, &without);
        let touched: HashSet<u32> = outside.values().copied().collect();
        let mut mass = vec![0u32; outside_count];
        for k in index.keys() {
            mass[without[k as usize] as usize] += index.brick(k).volume();
        }
        let joins = |t: &Tiling| outside_count - touched.len() + t.local_components < at.count;
        let cells = &window.cells;
        let search = |counts: &TypeCounts| match at.search {
            Search::Exact(budget) => best_tilings(
                cells,
                &outside,
                library,
                counts.clone(),
                budget,
                at.colors,
                1,
            )
            .into_iter()
            .find(|t| joins(t)),
            Search::Greedy => (0..restarts(cells.len()))
                .filter_map(|seed| {
                    greedy_tiling(
                        cells,
                        &outside,
                        &mass,
                        library,
                        counts.clone(),
                        at.colors,
                        seed,
                    )
                })
                .find(|t| joins(t)),
        };
        // Within the quantities first. A layout already short of bricks may
        // go shorter still to become one piece: a sculpture that falls
        // apart is worse than a longer shopping list.
        let mut limits = vec![(counts.clone(), true)];
        if excess > 0 {
            limits.push((counts.unlimited(), false));
        }
        for (limit, strict) in limits {
            let Some(t) = search(&limit) else { continue };
            let keys = window.place(index, &t.bricks);
            if labels(index).1 < at.count
                && (!strict || TypeCounts::of(index, library).excess() <= excess)
            {
                return true;
            }
            window.withdraw(index, keys);
        }
        region = window.restore(index);
    }
    false
}

/// Rings of bricks the window may grow by.
const WINDOW_GROWTHS: usize = 6;
/// The largest window re-tiled at all.
const MAX_WINDOW_CELLS: usize = 600;
/// Seeds of the greedy re-tiling tried on a window of `cells` voxels: at
/// least a few of each order, and more on small windows, where a restart
/// costs little and the exact search alone has too little room.
fn restarts(cells: usize) -> u64 {
    (GREEDY_WORK / cells.max(1) as u64).clamp(15, 400)
}

/// Voxels re-tiled by the greedy restarts of one window, in all.
const GREEDY_WORK: u64 = 2_000;
/// Search nodes per exact window: a quick look at every pair first, the
/// full search when nothing else has joined any.
const QUICK_BUDGET: usize = 1_000;
const SEARCH_BUDGET: usize = 5_000;
