//! The connect stage: one piece where one exists, proof where none can.

mod common;

use bevy::prelude::*;
use common::*;
use legolizer::brick::{BrickColor, TypeCounts, VoxelColors};
use legolizer::connect::ConnectReport;
use legolizer::connectivity::brick_components;
use legolizer::pipeline::{PipelineRequest, PipelineState, headless_app};
use std::collections::HashMap;
use std::process::Command;

#[test]
fn the_6x2x6_block_with_1x2_bricks_ends_as_one_piece() {
    for seed in 1..=5 {
        let s = settings(16, seed, &["1x1", "1x2"]);
        let library = s.library.clone();
        let mut app = run(asset("block-6x2x6.vox"), s);
        let voxels = target_voxels(app.world());
        let layout = layout(&mut app);
        assert_exact_cover(&layout, &voxels, &library);
        assert_eq!(brick_components(&layout).count(), 1, "seed {seed}");
        assert!(
            TypeCounts::of(&layout.index(), &library)
                .shortfalls()
                .is_empty()
        );
    }
}

#[test]
fn every_connect_round_keeps_the_cover_and_never_adds_components() {
    let s = settings(16, 3, &["1x1", "1x2"]);
    let library = s.library.clone();
    let mut app = headless_app(PipelineRequest {
        input: asset("block-6x3x6.vox"),
        settings: s,
    });
    let mut last = usize::MAX;
    let mut rounds = 0;
    loop {
        app.update();
        let state = *app.world().resource::<State<PipelineState>>().get();
        if state == PipelineState::Connect {
            let mut voxels = target_voxels(app.world());
            let bridging = &app.world().resource::<ConnectReport>().bridging_voxels;
            voxels.extend(bridging.iter().copied());
            let layout = layout(&mut app);
            assert_exact_cover(&layout, &voxels, &library);
            assert!(
                TypeCounts::of(&layout.index(), &library)
                    .shortfalls()
                    .is_empty()
            );
            assert_occupancy_agrees(app.world_mut());
            let n = brick_components(&layout).count();
            assert!(n <= last, "a round added components: {last} → {n}");
            last = n;
            rounds += 1;
        }
        if matches!(state, PipelineState::Done | PipelineState::Failed) {
            break;
        }
    }
    assert!(rounds >= 1);
    let report = app.world().resource::<ConnectReport>();
    assert_eq!(report.components_after, 1, "{report:?}");
}

#[test]
fn blocks_meeting_along_an_edge_are_proven_impossible() {
    // Two 2x2x2 blocks that share only the edge x = 2, y = 2.
    let mut cells = block([0, 0, 0], [2, 2, 2]);
    cells.extend(block([2, 2, 0], [4, 4, 2]));
    let model = voxel_model("edge", [4, 4, 2], &cells);
    let dir = model.parent().unwrap().to_path_buf();
    let config = dir.join("keep.ron");
    let text = include_str!("../config/default.ron")
        .replace("isolated: Join", "isolated: Keep")
        .replace(
            "bricks/basic.ron",
            concat!(env!("CARGO_MANIFEST_DIR"), "/config/bricks/basic.ron"),
        );
    std::fs::write(&config, text).unwrap();
    let out = dir.join("edge.ldr");
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "build",
            model.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--config",
            config.to_str().unwrap(),
            // The upper block would tip on its edge: no base, so the proof
            // is about the blocks alone.
            "--base",
            "none",
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        stdout.contains("no layout can connect it: the part of 8 voxels at (x 2, y 2, z 0) touches the rest only along an edge"),
        "{stdout}"
    );
    assert!(
        stdout.contains("fix: the voxels themselves cannot be one piece"),
        "{stdout}"
    );
    let ldr = std::fs::read_to_string(&out).unwrap();
    assert!(ldr.contains("touches the rest only along an edge"));
}

/// The voxels of the box from `lo` to `hi` (exclusive).
fn block(lo: [i32; 3], hi: [i32; 3]) -> Vec<[i32; 3]> {
    let mut out = Vec::new();
    for y in lo[1]..hi[1] {
        for z in lo[2]..hi[2] {
            for x in lo[0]..hi[0] {
                out.push([x, y, z]);
            }
        }
    }
    out
}

/// Writes a JSON voxel model into its own temporary folder.
fn voxel_model(name: &str, dims: [u32; 3], cells: &[[i32; 3]]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("legolizer-connect-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join(format!("{name}.json"));
    let doc = serde_json::json!({
        "dims": dims,
        "origin": [0, 0, 0],
        "voxel_size": [1, 1, 1],
        "cells": cells,
    });
    std::fs::write(&model, doc.to_string()).unwrap();
    model
}

/// A solid 6x5x6 box, hollowed to a floor two layers thick, one-voxel
/// walls and a lid of one layer: with bricks of at most 2x2, none from the
/// rim reaches the lid's middle.
fn lidded_box() -> std::path::PathBuf {
    voxel_model("lid", [6, 5, 6], &block([0, 0, 0], [6, 5, 6]))
}

#[test]
fn hidden_bridging_voxels_hold_up_a_lid_that_cannot_join_otherwise() {
    let run_box = |seed: u64, bridging: bool| {
        let mut s = settings(16, seed, &["1x1", "1x2", "2x2"]);
        s.config.preprocess.shell = legolizer::config::ShellThickness {
            bottom: 2,
            ..legolizer::config::ShellThickness::uniform(1)
        };
        s.config.connect.bridging = bridging;
        let library = s.library.clone();
        let mut app = run(lidded_box(), s);
        let report = app.world().resource::<ConnectReport>().clone();
        let voxels = target_voxels(app.world());
        (layout(&mut app), voxels, report, library)
    };
    for seed in 1..=5 {
        // Without bridging the lid's middle is proven stuck.
        let (layout, _, report, _) = run_box(seed, false);
        assert!(brick_components(&layout).count() > 1);
        assert!(report.bridging_voxels.is_empty());
        let o = report.obstacles.first().expect("a proof");
        assert_eq!(o.at[1], 4, "{o:?}");
        // With it, a hidden column under the lid makes it one piece.
        let (layout, mut voxels, report, library) = run_box(seed, true);
        assert_eq!(brick_components(&layout).count(), 1, "{report:?}");
        assert!(report.obstacles.is_empty(), "{report:?}");
        assert!(!report.bridging_voxels.is_empty());
        for v in &report.bridging_voxels {
            // All six neighbours inside the solid box: never on the surface.
            assert!((1..5).contains(&v.x) && (1..4).contains(&v.y) && (1..5).contains(&v.z));
            assert!(!voxels.contains(v), "{v} was in the shell already");
        }
        voxels.extend(report.bridging_voxels.iter().copied());
        assert_exact_cover(&layout, &voxels, &library);
        assert!(
            TypeCounts::of(&layout.index(), &library)
                .shortfalls()
                .is_empty()
        );
    }
}

/// A red body 4 × 6 × 4 with a yellow arm at its front edge: a shoulder
/// four voxels long and one layer thick at layer 4 (x 4..8, z 0), and the
/// arm hanging from its end at x 8..10, z 0..2, layers 1–4. The shoulder
/// touches the body only side by side, at a red voxel on the body's front
/// (a hidden one would be the wildcard and join anything), so only a yield
/// joins them: the shoulder's voxels turning red, even three deep, leave a
/// yellow brick between them and the arm with nothing above or below it;
/// the body's voxel turning yellow lets one 1x6 run from the body to the
/// arm.
fn armed_body() -> std::path::PathBuf {
    let body = block([0, 0, 0], [4, 6, 4]);
    let mut arm = block([4, 4, 0], [8, 5, 1]);
    arm.extend(block([8, 1, 0], [10, 5, 2]));
    let (red, yellow) = ([201, 26, 9], [242, 205, 55]);
    let colors: Vec<[u8; 3]> = body
        .iter()
        .map(|_| red)
        .chain(arm.iter().map(|_| yellow))
        .collect();
    let dir = std::env::temp_dir().join("legolizer-connect-armed");
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("armed.json");
    let cells: Vec<[i32; 3]> = body.into_iter().chain(arm).collect();
    let doc = serde_json::json!({
        "dims": [10, 6, 4], "origin": [0, 0, 0], "voxel_size": [1, 1, 1],
        "cells": cells, "colors": colors,
    });
    std::fs::write(&model, doc.to_string()).unwrap();
    model
}

#[test]
fn an_arm_in_another_colour_joins_where_the_body_yields_at_the_shoulder() {
    for seed in 1..=3 {
        let s = settings(16, seed, &[]);
        let library = s.library.clone();
        let mut app = run(armed_body(), s);
        let voxels = final_voxels(app.world());
        let recolored = app.world().resource::<ConnectReport>().recolored.clone();
        let colors = app.world().resource::<VoxelColors>().clone();
        let layout = layout(&mut app);
        assert_exact_cover(&layout, &voxels, &library);
        assert_eq!(brick_components(&layout).count(), 1, "seed {seed}");
        // The body's one voxel beside the shoulder gives way.
        assert_eq!(recolored, [IVec3::new(3, 4, 0)], "seed {seed}");
        // Every brick has the colour its voxels keep, the yielded ones
        // included, and each yielded voxel has a voxel of its new colour
        // beside it, across the boundary it yielded at.
        let at: HashMap<IVec3, BrickColor> = layout
            .bricks
            .iter()
            .flat_map(|b| b.cells().map(move |c| (c, b.color)))
            .collect();
        for (c, color) in &at {
            if let BrickColor::Ldraw(code) = colors.color_at(*c) {
                assert_eq!(*color, BrickColor::Ldraw(code), "seed {seed} at {c}");
            }
        }
        for c in &recolored {
            assert_eq!(c.y, 4, "seed {seed}: {c} is not at the shoulder's layer");
            let beside = [IVec3::X, IVec3::NEG_X, IVec3::Z, IVec3::NEG_Z]
                .iter()
                .any(|&d| at.get(&(*c + d)) == Some(&colors.color_at(*c)));
            assert!(
                beside,
                "seed {seed}: {c} took a colour nothing beside it has"
            );
        }
    }
}
