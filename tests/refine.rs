//! The refinement passes on layouts whose answers are known.

mod common;

use common::*;
use glam::{IVec3, UVec3};
use legolizer::brick::{Brick, BrickColor, BrickGrid, Layout, LayoutIndex, Shortfall, VoxelColors};
use legolizer::config::{BrickLibrary, BrickType, Owned, Settings, Stock};
use legolizer::connectivity::brick_components;
use legolizer::refine::{
    RefineReport, fill_l_conflicts, fit_quantities, merge_closure_rounds, remerge, split_hanging,
};

fn index(dims: [u32; 3], bricks: Vec<Brick>) -> LayoutIndex {
    Layout {
        dims: UVec3::from_array(dims),
        bricks,
    }
    .index()
}

/// A library of (width, length, quantity) bricks, one brick high, owned
/// in any colour.
fn library(types: &[(u32, u32, u32)]) -> BrickLibrary {
    let lib = BrickLibrary::from_types(
        "test".into(),
        types
            .iter()
            .map(|&(width, length, _)| BrickType {
                width,
                height: 1,
                plates: 3,
                length,
                split_probability: 0.5,
                part: format!("{width}x{length}"),
                name: String::new(),
            })
            .collect(),
    );
    let items = types
        .iter()
        .enumerate()
        .map(|(ty, &(_, _, quantity))| Owned {
            ty: ty as u8,
            color: None,
            quantity,
        })
        .collect();
    lib.with_stock(Stock::Owned {
        name: "test".into(),
        items,
        colors: Vec::new(),
    })
}

/// The shipped library, bricks a layer high.
fn basic() -> BrickLibrary {
    Settings::embedded_default().library
}

#[test]
fn a_hanging_brick_and_its_neighbours_are_split() {
    // A 1x4 on a 1x4 (connected), and a 1x2 beside the top one hanging free.
    let mut idx = index(
        [6, 2, 2],
        vec![
            Brick::wildcard([0, 0, 0], [4, 1, 1]),
            Brick::wildcard([0, 1, 0], [4, 1, 1]),
            Brick::wildcard([0, 1, 1], [2, 1, 1]),
        ],
    );
    assert_eq!(
        split_hanging(&mut idx, &VoxelColors::default(), &basic()),
        2,
        "the hanging 1x2 and the 1x4 beside it"
    );
    let layout = idx.layout();
    assert_eq!(
        layout
            .bricks
            .iter()
            .filter(|b| b.dims == UVec3::ONE)
            .count(),
        6
    );
    assert!(
        layout
            .bricks
            .contains(&Brick::wildcard([0, 0, 0], [4, 1, 1])),
        "the bottom brick is not touched"
    );
    // Connected layouts are left alone.
    let mut idx = index(
        [4, 2, 1],
        vec![
            Brick::wildcard([0, 0, 0], [4, 1, 1]),
            Brick::wildcard([0, 1, 0], [2, 1, 1]),
        ],
    );
    assert_eq!(
        split_hanging(&mut idx, &VoxelColors::default(), &basic()),
        0
    );
}

#[test]
fn an_l_conflict_gets_a_voxel_in_its_corner() {
    // Three lone 1x1s in an L around the empty (1, 0, 0).
    let bricks = vec![
        Brick::wildcard([0, 0, 0], [1, 1, 1]),
        Brick::wildcard([0, 0, 1], [1, 1, 1]),
        Brick::wildcard([1, 0, 1], [1, 1, 1]),
    ];
    let mut idx = index([2, 1, 2], bricks.clone());
    assert_eq!(
        fill_l_conflicts(&mut idx, |_| true, &mut VoxelColors::default()),
        vec![IVec3::new(1, 0, 0)]
    );
    assert!(idx.key_at(IVec3::new(1, 0, 0)).is_some());
    let mut idx = index([2, 1, 2], bricks);
    assert!(
        fill_l_conflicts(&mut idx, |_| false, &mut VoxelColors::default()).is_empty(),
        "not where it is not allowed"
    );
    // An L of one component is no conflict.
    let mut idx = index(
        [2, 2, 2],
        vec![
            Brick::wildcard([0, 0, 0], [1, 1, 2]),
            Brick::wildcard([1, 0, 1], [1, 1, 1]),
            Brick::wildcard([0, 1, 0], [2, 1, 2]),
        ],
    );
    assert!(fill_l_conflicts(&mut idx, |_| true, &mut VoxelColors::default()).is_empty());
}

#[test]
fn merge_closure_of_the_seed_library() {
    let s = Settings::embedded_default();
    // 1x1 → 1x2 → {1x3, 1x4, 2x2} → {1x6, 1x8, 2x3, 2x4} → {2x6, 2x8}.
    assert_eq!(merge_closure_rounds(&s.library), 4);
    assert_eq!(merge_closure_rounds(&library(&[(1, 1, 9), (1, 2, 9)])), 1);
    assert_eq!(
        merge_closure_rounds(&library(&[(1, 1, 9), (1, 3, 9)])),
        0,
        "a 1x3 is not two of anything"
    );
}

#[test]
fn remerge_saves_bricks_and_keeps_the_cover() {
    let mut app = run(asset("sphere.obj"), settings(12, 1, &[]));
    let voxels = target_voxels(app.world());
    let lib = Settings::embedded_default().library;
    let units = Layout {
        dims: layout(&mut app).dims,
        bricks: voxels
            .iter()
            .map(|&v| Brick::unit(v, BrickColor::Wildcard))
            .collect(),
    }
    .sorted();
    let mut idx = units.index();
    let merges = remerge(&mut idx, &lib, None);
    let after = idx.layout();
    assert_eq!(after.bricks.len(), units.bricks.len() - merges);
    assert!(after.bricks.len() < units.bricks.len() / 2);
    assert_exact_cover(&after, &voxels, &lib);
}

#[test]
fn feasible_quantities_are_met() {
    // A 1x4 on a 1x4; only one 1x4 is owned but plenty of 1x2.
    let lib = library(&[(1, 1, 10), (1, 2, 10), (1, 4, 1)]);
    let mut idx = index(
        [4, 2, 1],
        vec![
            Brick::wildcard([0, 0, 0], [4, 1, 1]),
            Brick::wildcard([0, 1, 0], [4, 1, 1]),
        ],
    );
    let fit = fit_quantities(&mut idx, &lib);
    assert!(fit.shortfalls.is_empty(), "{:?}", fit.shortfalls);
    let layout = idx.layout();
    assert_eq!(layout.bricks.iter().filter(|b| b.dims.x == 4).count(), 1);
    assert_eq!(layout.bricks.iter().filter(|b| b.dims.x == 2).count(), 2);
    assert_eq!(brick_components(&layout).count(), 1);
}

#[test]
fn infeasible_quantities_are_reported_exactly() {
    // A column of three 1x1s with two owned: nothing else fits.
    let lib = library(&[(1, 1, 2), (1, 2, 10)]);
    let mut idx = index(
        [1, 3, 1],
        (0..3)
            .map(|y| Brick::wildcard([0, y, 0], [1, 1, 1]))
            .collect(),
    );
    let fit = fit_quantities(&mut idx, &lib);
    assert_eq!(
        fit.shortfalls,
        vec![Shortfall {
            label: "1x1".into(),
            part: "1x1".into(),
            color: None,
            color_name: None,
            used: 3,
            owned: 2,
            missing: 1,
        }]
    );
    assert_eq!(fit.shortfalls[0].missing, 1);
}

#[test]
fn quantity_fitting_never_disconnects() {
    // A 1x4 bridging two 1x1 posts: splitting it into two 1x2 would cut
    // the bridge, so the 1x4 stays and is reported short.
    let lib = library(&[(1, 1, 10), (1, 2, 10), (1, 4, 0)]);
    let mut idx = index(
        [4, 2, 1],
        vec![
            Brick::wildcard([0, 0, 0], [1, 1, 1]),
            Brick::wildcard([3, 0, 0], [1, 1, 1]),
            Brick::wildcard([0, 1, 0], [4, 1, 1]),
        ],
    );
    let fit = fit_quantities(&mut idx, &lib);
    assert_eq!(brick_components(&idx.layout()).count(), 1);
    assert_eq!(fit.shortfalls.len(), 1);
    assert_eq!(fit.shortfalls[0].label, "1x4");
}

#[test]
fn refinement_keeps_an_exact_cover_of_the_model_plus_added_voxels() {
    for (model, resolution) in [
        ("heart.obj", 16),
        ("stick-figure.obj", 24),
        ("sphere.obj", 16),
    ] {
        // Refinement's own output: the connect stage stays off.
        let mut s = settings(resolution, 5, &[]);
        s.config.connect.enabled = false;
        let library = s.library.clone();
        let mut app = run(asset(model), s);
        let mut voxels = target_voxels(app.world());
        let report = app.world().resource::<RefineReport>().clone();
        voxels.extend(report.voxels_added.iter().copied());
        let layout = layout(&mut app);
        assert_exact_cover(&layout, &voxels, &library);
        assert_occupancy_agrees(app.world_mut());
    }
}
