//! The automaton's rules on small hand-built layouts whose answers are
//! worked out by hand.

use glam::{IVec3, UVec3};
use legolizer::automaton::rules::cluster::Cluster;
use legolizer::automaton::rules::energy::{EnergyTerms, brick_energy, brick_terms};
use legolizer::automaton::rules::merge_rule::{MergeFailure, try_merge};
use legolizer::automaton::rules::merge_split::{MergeScratch, fail_alone, merge_cluster};
use legolizer::automaton::rules::probe::best_merge;
use legolizer::brick::{Brick, BrickColor, BrickGrid, Layout, LayoutIndex, VoxelColors};
use legolizer::config::{BrickLibrary, Settings};
use rand::SeedableRng;
use rand::rngs::Xoshiro256PlusPlus;

const W: BrickColor = BrickColor::Wildcard;
const RED: BrickColor = BrickColor::Ldraw(4);
const BLUE: BrickColor = BrickColor::Ldraw(1);

fn b(pos: [i32; 3], dims: [u32; 3], color: BrickColor) -> Brick {
    Brick {
        pos: IVec3::from_array(pos),
        dims: UVec3::from_array(dims),
        color,
    }
}

fn grid(bricks: Vec<Brick>) -> LayoutIndex {
    Layout {
        dims: UVec3::new(10, 4, 10),
        bricks,
    }
    .index()
}

fn library() -> BrickLibrary {
    Settings::embedded_default().library
}

#[test]
fn dir_altern_counts_crossing_neighbours() {
    // A 1x4 along x on three 1x2 along z: all three cross it.
    let cell = b([0, 1, 0], [4, 1, 1], W);
    let crossing = grid(vec![
        b([0, 0, 0], [1, 1, 2], W),
        b([1, 0, 0], [1, 1, 2], W),
        b([3, 0, 0], [1, 1, 2], W),
    ]);
    assert_eq!(brick_terms(&crossing, &cell).dir_altern, 3);
    // The same cell on two 1x2 along x: none crosses it.
    let parallel = grid(vec![b([0, 0, 0], [2, 1, 1], W), b([2, 0, 0], [2, 1, 1], W)]);
    assert_eq!(brick_terms(&parallel, &cell).dir_altern, 0);
    // A square cell has no direction.
    let square = b([0, 1, 0], [2, 1, 2], W);
    assert_eq!(brick_terms(&crossing, &square).dir_altern, 0);
}

#[test]
fn connection_terms_count_distinct_bricks_and_their_areas() {
    // A 2x4 cell between a 2x3 and a 1x2 below and a 1x6 and a 2x4 above:
    // 4 bricks, areas 6 + 2 + 6 + 8 = 22 (the seed's Figure 3.22a).
    let cell = b([0, 1, 0], [4, 1, 2], W);
    let g = grid(vec![
        b([0, 0, 0], [3, 1, 2], W),
        b([3, 0, 0], [1, 1, 2], W),
        b([0, 2, 0], [6, 1, 1], W),
        b([0, 2, 1], [4, 1, 2], W),
    ]);
    let t = brick_terms(&g, &cell);
    assert_eq!((t.num_conn_bricks, t.area_conn_bricks), (4, 22));
    // Three 1x1 neighbours: 3 bricks of area 1 (Figure 3.22b).
    let cell = b([0, 1, 0], [1, 1, 3], W);
    let g = grid(vec![
        b([0, 0, 0], [1, 1, 1], W),
        b([0, 0, 2], [1, 1, 1], W),
        b([0, 2, 1], [1, 1, 1], W),
    ]);
    let t = brick_terms(&g, &cell);
    assert_eq!((t.num_conn_bricks, t.area_conn_bricks), (3, 3));
}

#[test]
fn distinct_colours_and_the_full_term_set() {
    let cell = b([0, 1, 0], [2, 1, 1], W);
    let g = grid(vec![
        b([0, 0, 0], [1, 1, 1], RED),
        b([1, 0, 0], [1, 1, 1], RED),
        b([0, 2, 0], [1, 1, 1], W),
    ]);
    let t = brick_terms(&g, &cell);
    assert_eq!(
        t,
        EnergyTerms {
            num_bricks: 1,
            dir_altern: 0,
            // Below: two 1x1 share the cell's outer edges (3 + 3, the middle
            // cut is inside the cell); above: the 1x1 shares 3 edges.
            same_vedge: 9,
            num_conn_bricks: 3,
            area_conn_bricks: 3,
            // Red below; the wildcard above is no colour of its own.
            num_distinct_color: 1,
        }
    );
    let mut w = Settings::embedded_default().config.optimizer.weights;
    assert_eq!(w.same_vedge, 0.0);
    assert_eq!(t.total(&w), 7.0 - 4.0 * 3.0 - 3.0 - 2.0);
    // The energy, which skips the seams while their weight is 0, is the
    // terms' total with and without that weight.
    assert_eq!(brick_energy(&g, &cell, &w), 7.0 - 4.0 * 3.0 - 3.0 - 2.0);
    w.same_vedge = 0.5;
    assert_eq!(
        brick_energy(&g, &cell, &w),
        7.0 - 4.0 * 3.0 - 3.0 - 2.0 + 4.5
    );
    // A blue brick above instead: two real colours.
    let g = grid(vec![
        b([0, 0, 0], [1, 1, 1], RED),
        b([1, 0, 0], [1, 1, 1], RED),
        b([0, 2, 0], [1, 1, 1], BrickColor::Ldraw(1)),
    ]);
    assert_eq!(brick_terms(&g, &cell).num_distinct_color, 2);
}

#[test]
fn same_vedge_counts_shared_outline() {
    // The same 1x2 directly below: the whole outline (6 unit edges) is shared.
    let cell = b([0, 1, 0], [2, 1, 1], W);
    assert_eq!(
        brick_terms(&grid(vec![b([0, 0, 0], [2, 1, 1], W)]), &cell).same_vedge,
        6
    );
    // Shifted by one: only the two long edges over the overlap are shared.
    assert_eq!(
        brick_terms(&grid(vec![b([1, 0, 0], [2, 1, 1], W)]), &cell).same_vedge,
        2
    );
}

#[test]
fn merges_follow_definition_4() {
    let lib = library();
    // Case 1: along x, sharing the whole face.
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [1, 1, 2], W),
            &b([1, 0, 0], [1, 1, 2], W),
            &lib
        ),
        Ok(b([0, 0, 0], [2, 1, 2], W))
    );
    // Case 2: along z, and the order does not matter.
    assert_eq!(
        try_merge(
            &b([0, 0, 2], [1, 1, 2], W),
            &b([0, 0, 0], [1, 1, 2], W),
            &lib
        ),
        Ok(b([0, 0, 0], [1, 1, 4], W))
    );
    // Case 3: along y, with a library that has a 1x1x2.
    let mut s = Settings::embedded_default();
    let mut types = s.library.types.clone();
    let mut tall = types[0].clone();
    tall.height = 2;
    types.push(tall);
    s.library = BrickLibrary::from_types("tall".into(), types);
    assert_eq!(
        try_merge(
            &b([0, 1, 0], [1, 1, 1], W),
            &b([0, 0, 0], [1, 1, 1], W),
            &s.library
        ),
        Ok(b([0, 0, 0], [1, 2, 1], W))
    );
    assert_eq!(
        try_merge(
            &b([0, 1, 0], [1, 1, 1], W),
            &b([0, 0, 0], [1, 1, 1], W),
            &lib
        ),
        Err(MergeFailure::NotInLibrary)
    );
}

#[test]
fn merge_failures_of_figure_3_18() {
    let lib = library();
    // Position mismatch: side by side but shifted along z.
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [1, 1, 2], W),
            &b([1, 0, 1], [1, 1, 2], W),
            &lib
        ),
        Err(MergeFailure::PositionMismatch)
    );
    // Not touching at all.
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [1, 1, 1], W),
            &b([2, 0, 0], [1, 1, 1], W),
            &lib
        ),
        Err(MergeFailure::PositionMismatch)
    );
    // 1x4 + 1x1 = 1x5, not in the library.
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [4, 1, 1], W),
            &b([4, 0, 0], [1, 1, 1], W),
            &lib
        ),
        Err(MergeFailure::NotInLibrary)
    );
    // Colour clash; the wildcard takes the other colour.
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [1, 1, 1], RED),
            &b([1, 0, 0], [1, 1, 1], BLUE),
            &lib
        ),
        Err(MergeFailure::ColorClash)
    );
    assert_eq!(
        try_merge(
            &b([0, 0, 0], [1, 1, 1], W),
            &b([1, 0, 0], [1, 1, 1], RED),
            &lib
        ),
        Ok(b([0, 0, 0], [2, 1, 1], RED))
    );
}

/// A 1x1 at (1, 1, 0) between two 1x1s; below lie a 1x1 under the left
/// pair's first cell and a 1x2 under the right pair; and `more`.
fn probe_layout(more: &[Brick]) -> LayoutIndex {
    let mut bricks = vec![
        b([0, 1, 0], [1, 1, 1], W),
        b([1, 1, 0], [1, 1, 1], W),
        b([2, 1, 0], [1, 1, 1], W),
        b([0, 0, 0], [1, 1, 1], W),
        b([1, 0, 0], [2, 1, 1], W),
    ];
    bricks.extend_from_slice(more);
    grid(bricks)
}

#[test]
fn probe_picks_the_lowest_energy_merge() {
    let lib = library();
    let w = Settings::embedded_default().config.optimizer.weights;
    let mut g = probe_layout(&[]);
    let key = g.key_at(IVec3::new(1, 1, 0)).unwrap();
    let cell = g.brick(key);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    // Left merge: 1x2 over {1x1, 1x2}: 2 bricks, area 3, dirAltern 0.
    // Right merge: 1x2 over the 1x2 only: 1 brick, area 2.
    assert_eq!(
        best_merge(&g, &cell, &lib, &w, None, || &mut rng),
        Some(IVec3::new(0, 1, 0))
    );
    // With the left neighbour red and the cell blue, only the right is possible.
    g.remove(g.key_at(IVec3::new(0, 1, 0)).unwrap());
    g.insert(b([0, 1, 0], [1, 1, 1], RED));
    g.remove(key);
    let key = g.insert(b([1, 1, 0], [1, 1, 1], BLUE));
    let cell = g.brick(key);
    assert_eq!(
        best_merge(&g, &cell, &lib, &w, None, || &mut rng),
        Some(IVec3::new(2, 1, 0))
    );
    // Red on both sides: nothing is possible.
    g.remove(g.key_at(IVec3::new(2, 1, 0)).unwrap());
    g.insert(b([2, 1, 0], [1, 1, 1], RED));
    assert_eq!(best_merge(&g, &cell, &lib, &w, None, || &mut rng), None);
}

#[test]
fn known_energies_are_weighed_once_per_brick_until_cleared() {
    use legolizer::automaton::rules::energy::brick_energy;
    use legolizer::automaton::rules::energy_cache::LayerEnergies;
    use legolizer::automaton::rules::probe::candidates;
    let lib = library();
    let w = Settings::embedded_default().config.optimizer.weights;
    let mut g = probe_layout(&[]);
    let cell = g.brick(g.key_at(IVec3::new(1, 1, 0)).unwrap());
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let mut known = LayerEnergies::default();
    // With the table the answer is the one without (the left merge), and
    // the table now holds the two merges the probes offered, each with the
    // energy weighed afresh.
    assert_eq!(
        best_merge(&g, &cell, &lib, &w, Some(&mut known), || &mut rng),
        Some(IVec3::new(0, 1, 0))
    );
    let offered: Vec<(Brick, f64)> = candidates(&g, &cell, &lib, &w)
        .filter_map(|c| c.merge.ok())
        .collect();
    assert_eq!(offered.len(), 2);
    assert_eq!(known.len(), 2);
    for (brick, e) in &offered {
        assert_eq!(known.energy(&g, brick, &w), *e);
    }
    assert_eq!(known.len(), 2, "nothing weighed twice");
    // A brick's own colour is not part of its energy, so the same place and
    // size in red is the same entry.
    let (left, left_energy) = offered[0];
    assert_eq!(left.pos, IVec3::new(0, 1, 0));
    let red = Brick { color: RED, ..left };
    assert_eq!(brick_energy(&g, &red, &w), left_energy);
    assert_eq!(known.energy(&g, &red, &w), left_energy);
    assert_eq!(known.len(), 2);
    // The table holds only while the layers beside stay: with the 1x1 under
    // the left merge gone, that merge touches one brick below, not two, and
    // the table answers the old energy until it is cleared.
    g.remove(g.key_at(IVec3::new(0, 0, 0)).unwrap());
    let fresh = brick_energy(&g, &left, &w);
    assert_ne!(fresh, left_energy);
    assert_eq!(known.energy(&g, &left, &w), left_energy);
    known.clear();
    assert!(known.is_empty());
    assert_eq!(known.energy(&g, &left, &w), fresh);
}

#[test]
fn deferred_merges_complete_a_cluster() {
    // Figure 3.19b: A → B where A is 1x2 (along z) and B a 1x1 beside it;
    // B → C, C a 1x1 next to B along z. A+B does not fit (1x2 + 1x1 side by
    // side), but once B+C is a 1x2 along z, A merges with it into a 2x2.
    let lib = library();
    let mut g = grid(vec![
        b([0, 0, 0], [1, 1, 2], W),
        b([1, 0, 0], [1, 1, 1], W),
        b([1, 0, 1], [1, 1, 1], W),
    ]);
    let keys: Vec<u32> = g.keys().collect();
    let cluster = Cluster {
        cells: &keys,
        // A's edge comes first so it must be deferred.
        edges: &[
            (IVec3::new(0, 0, 0), IVec3::new(1, 0, 0)),
            (IVec3::new(1, 0, 0), IVec3::new(1, 0, 1)),
        ],
        loners: &[],
    };
    let mut scratch = MergeScratch::default();
    let colors = VoxelColors::default();
    let out = merge_cluster(&mut g, cluster, &lib, 11, &colors, |_| 0.0, &mut scratch);
    assert_eq!(out.merges, 2);
    assert_eq!(out.failures, 0);
    assert_eq!(g.layout().bricks, vec![b([0, 0, 0], [2, 1, 2], W)]);
}

#[test]
fn bricks_split_only_past_the_fail_limit_and_with_their_probability() {
    let lib = library();
    let mut g = grid(vec![b([0, 0, 0], [4, 1, 1], W)]);
    let key = g.keys().next().unwrap();
    let (cells, loners) = ([key], [(key, IVec3::ZERO)]);
    let cluster = Cluster {
        cells: &cells,
        edges: &[],
        loners: &loners,
    };
    let mut scratch = MergeScratch::default();
    let colors = VoxelColors::default();
    let mut merge =
        |roll: f64| merge_cluster(&mut g, cluster, &lib, 11, &colors, |_| roll, &mut scratch);
    // Eleven failures are allowed; the twelfth may split (1x4: p = 0.6).
    for n in 1..=11 {
        let out = merge(0.0);
        assert_eq!((out.failures, out.splits), (1, 0), "failure {n}");
    }
    // A roll of 0.7 does not pass p = 0.6.
    let out = merge(0.7);
    assert_eq!(out.splits, 0);
    let out = merge(0.5);
    assert_eq!(out.splits, 1);
    let bricks = g.layout().bricks;
    assert_eq!(bricks.len(), 4);
    assert!(bricks.iter().all(|b| b.dims == UVec3::ONE));
}

#[test]
fn a_brick_that_cannot_split_draws_no_roll() {
    // A 1x1 (split probability 0) far past the fail limit: it fails every
    // time, never splits, and its roll is never drawn.
    let lib = library();
    let mut g = grid(vec![b([0, 0, 0], [1, 1, 1], W)]);
    let alone = [(g.keys().next().unwrap(), IVec3::ZERO)];
    let colors = VoxelColors::default();
    for n in 1..=20 {
        let no_draw = |_| -> f64 { panic!("a roll drawn for a 1x1") };
        let out = fail_alone(&mut g, &alone, &lib, 11, &colors, no_draw);
        assert_eq!((out.failures, out.splits), (1, 0), "failure {n}");
    }
    assert_eq!(g.layout().bricks, vec![b([0, 0, 0], [1, 1, 1], W)]);
}

#[test]
fn cells_alone_fail_and_split_as_loners_of_a_cluster_do() {
    // A 1x1 and a 1x4, each alone: eleven failures each are allowed, then
    // the 1x4 (p = 0.6) splits on a roll of 0.5 and the 1x1 never does.
    let lib = library();
    let mut g = grid(vec![b([0, 0, 0], [1, 1, 1], W), b([2, 0, 0], [4, 1, 1], W)]);
    let alone: Vec<(u32, IVec3)> = g.keys().map(|k| (k, g.brick(k).pos)).collect();
    let colors = VoxelColors::default();
    for n in 1..=11 {
        let out = fail_alone(&mut g, &alone, &lib, 11, &colors, |_| 0.5);
        assert_eq!((out.failures, out.splits), (2, 0), "failure {n}");
    }
    let out = fail_alone(&mut g, &alone, &lib, 11, &colors, |_| 0.5);
    assert_eq!((out.failures, out.splits), (2, 1));
    let bricks = g.layout().bricks;
    assert_eq!(bricks.len(), 5);
    assert!(bricks.iter().all(|b| b.dims == UVec3::ONE));
}

#[test]
fn the_probe_candidates_say_what_each_neighbour_offers() {
    use legolizer::automaton::rules::probe::{Candidate, NoMerge, candidates};
    let lib = library();
    let w = Settings::embedded_default().config.optimizer.weights;
    // The probe layout with a 1x6 beyond the cell at z = 1, to refuse a
    // size.
    let mut g = probe_layout(&[b([1, 1, 1], [1, 1, 6], W)]);
    let key = g.key_at(IVec3::new(1, 1, 0)).unwrap();
    let cell = g.brick(key);
    let found: Vec<Candidate> = candidates(&g, &cell, &lib, &w).collect();
    // Weights 7 a brick, −4 a brick below, −1 a stud below, nothing above:
    // left, a 1x2 over the 1x1 and the 1x2, 7 − 8 − 3 = −4; right, a 1x2
    // over the 1x2 alone, 7 − 4 − 2 = +1; −z is outside the grid; +z is
    // the 1x6, and a 1x7 is no library size.
    let expected = vec![
        Candidate {
            probe: IVec3::new(0, 1, 0),
            merge: Ok((b([0, 1, 0], [2, 1, 1], W), -4.0)),
        },
        Candidate {
            probe: IVec3::new(1, 1, -1),
            merge: Err(NoMerge::Empty),
        },
        Candidate {
            probe: IVec3::new(2, 1, 0),
            merge: Ok((b([1, 1, 0], [2, 1, 1], W), 1.0)),
        },
        Candidate {
            probe: IVec3::new(1, 1, 1),
            merge: Err(NoMerge::Refused(MergeFailure::NotInLibrary)),
        },
    ];
    assert_eq!(found, expected);
    // The probe phase takes the lowest of them.
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    assert_eq!(
        best_merge(&g, &cell, &lib, &w, None, || &mut rng),
        Some(IVec3::new(0, 1, 0))
    );
    // A red neighbour beside a blue cell is refused for its colour.
    g.remove(g.key_at(IVec3::new(0, 1, 0)).unwrap());
    g.insert(b([0, 1, 0], [1, 1, 1], RED));
    g.remove(key);
    g.insert(b([1, 1, 0], [1, 1, 1], BLUE));
    let cell = g.brick(g.key_at(IVec3::new(1, 1, 0)).unwrap());
    assert_eq!(
        candidates(&g, &cell, &lib, &w).next().map(|c| c.merge),
        Some(Err(NoMerge::Refused(MergeFailure::ColorClash)))
    );
}
