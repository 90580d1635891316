//! The sculpture keeps the model's shape: thin legs reach the ground,
//! nothing floats, parts touching along an edge are joined, and a model
//! that cannot become a sculpture is refused.

mod common;

use common::*;
use glam::{DVec3, IVec3};
use legolizer::config::{Base, Isolated};
use legolizer::mesh::{TriangleMesh, shapes, to_obj};
use legolizer::voxel::fidelity::feet;
use std::path::PathBuf;
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-shape").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A table 16 wide: a top 1 thick on four legs `leg` thick, 8 tall, each
/// between two voxel centres at resolution 16 (voxel x spans x..x + 1).
fn table(leg: f64) -> TriangleMesh {
    let b = |lo: [f64; 3], hi: [f64; 3]| {
        shapes::cuboid(DVec3::from_array(lo), DVec3::from_array(hi), false)
    };
    let mut mesh = b([0.0, 8.0, 0.0], [16.0, 9.0, 12.0]);
    for (x, z) in [(1.55, 1.55), (13.55, 1.55), (1.55, 9.55), (13.55, 9.55)] {
        mesh.append(&b([x, 0.0, z], [x + leg, 8.0, z + leg]));
    }
    mesh
}

#[test]
fn legs_half_a_voxel_thick_all_reach_the_ground() {
    let dir = scratch("table");
    let path = dir.join("table.obj");
    // Resolution 16 on a 16-wide table: voxels 1 wide, legs 0.5.
    std::fs::write(&path, to_obj(&table(0.5), "a table")).unwrap();
    let mut s = settings(16, 1, &[]);
    s.config.voxelize.method = legolizer::config::VoxelMethod::SeedHybrid;
    // The table is 9 / 1.2 = 7.5 voxels tall.
    let height = |g: &legolizer::voxel::VoxelGrid| g.occupied().map(|c| c.y + 1).max().unwrap_or(0);
    let app = run(path.clone(), s);
    let clean = &preprocessed(app.world()).clean;
    assert!(
        height(clean) <= 3,
        "the seed's hybrid loses legs thinner than a voxel: {}",
        height(clean)
    );
    let mut app = run(path, settings(16, 1, &[]));
    let clean = preprocessed(app.world()).clean.clone();
    assert_eq!(feet(&clean), (4, Some(0)), "four feet on layer 0");
    assert_eq!(height(&clean), 8, "legs all the way down");
    for x in [1u32, 2, 13, 14] {
        for z in [1u32, 2, 9, 10] {
            let column = (0..7)
                .filter(|&y| clean.get(glam::UVec3::new(x, y, z)))
                .count();
            assert!(
                column == 0 || column == 7,
                "a leg column at ({x}, {z}) has {column} of 7"
            );
        }
    }
    let layout = layout(&mut app);
    let ground: Vec<IVec3> = layout
        .bricks
        .iter()
        .filter(|b| b.pos.y == 0)
        .map(|b| b.pos)
        .collect();
    let corners = [(1, 1), (13, 1), (1, 9), (13, 9)];
    for (x, z) in corners {
        assert!(
            ground
                .iter()
                .any(|p| (p.x - x).abs() <= 2 && (p.z - z).abs() <= 2),
            "a brick on the ground under the leg at ({x}, {z}): {ground:?}"
        );
    }
}

/// The table with its legs splayed: each leaves the top at its corner
/// and reaches the floor `out` farther out in x and z.
fn splayed_table(leg: f64, out: f64) -> TriangleMesh {
    let mut mesh = shapes::cuboid(
        DVec3::new(0.0, 8.0, 0.0),
        DVec3::new(16.0, 9.0, 12.0),
        false,
    );
    for (x, z, dx, dz) in [
        (1.55, 1.55, -1.0, -1.0),
        (13.55, 1.55, 1.0, -1.0),
        (1.55, 9.55, -1.0, 1.0),
        (13.55, 9.55, 1.0, 1.0),
    ] {
        let mut l = shapes::cuboid(
            DVec3::new(x, 0.0, z),
            DVec3::new(x + leg, 8.0, z + leg),
            false,
        );
        for p in &mut l.positions {
            let t = (8.0 - p.y) / 8.0;
            p.x += dx * out * t;
            p.z += dz * out * t;
        }
        mesh.append(&l);
    }
    mesh
}

#[test]
fn slanted_legs_half_a_voxel_thick_all_reach_the_ground_and_join() {
    let dir = scratch("splayed");
    let path = dir.join("table.obj");
    // Voxels 1 wide (16 along the top), legs 0.5 thick leaning 1.5 out in
    // both x and z: a leg moves by a fifth of a voxel a layer each way.
    std::fs::write(&path, to_obj(&splayed_table(0.5, 1.5), "a splayed table")).unwrap();
    for seed in 1..=3 {
        let mut app = run(path.clone(), settings(16, seed, &[]));
        let pre = preprocessed(app.world()).clone();
        assert_eq!(feet(&pre.clean), (4, Some(0)), "four feet on layer 0");
        let layout = layout(&mut app);
        assert_eq!(
            legolizer::connectivity::brick_components(&layout).count(),
            1,
            "seed {seed}: every leg joins the top"
        );
    }
}

#[test]
fn the_heart_stands_on_layer_0_and_ldraw_on_y_0() {
    let mut app = run(asset("heart.obj"), settings(32, 1, &[]));
    let layout = layout(&mut app);
    assert_eq!(layout.bricks.iter().map(|b| b.pos.y).min(), Some(0));
    let dir = scratch("heart");
    let out = dir.join("heart.ldr");
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "build",
            asset("heart.obj").to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = std::fs::read_to_string(out).unwrap();
    // A part's y is the top of its brick (−24 per layer): the lowest bricks
    // are at −24, and x and z are centred.
    let lines: Vec<Vec<i32>> = text
        .lines()
        .filter(|l| l.starts_with("1 "))
        .map(|l| {
            l.split_whitespace()
                .skip(2)
                .take(3)
                .map(|v| v.parse().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(lines.iter().map(|p| p[1]).max(), Some(-24));
    let (min_x, max_x) = (
        lines.iter().map(|p| p[0]).min().unwrap(),
        lines.iter().map(|p| p[0]).max().unwrap(),
    );
    assert!(
        (min_x + max_x).abs() <= 40,
        "centred on x: {min_x}..{max_x}"
    );
}

/// Two 2 × 2 × 2 blocks that share only an edge, as voxel JSON.
fn edge_blocks(dir: &std::path::Path) -> PathBuf {
    let mut cells = Vec::new();
    for (lo, hi) in [([0, 0, 0], [2, 2, 2]), ([2, 2, 0], [4, 4, 2])] {
        for x in lo[0]..hi[0] {
            for y in lo[1]..hi[1] {
                for z in lo[2]..hi[2] {
                    cells.push(format!("[{x},{y},{z}]"));
                }
            }
        }
    }
    let path = dir.join("edge.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"dims": [4, 4, 2], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [{}]}}"#,
            cells.join(",")
        ),
    )
    .unwrap();
    path
}

#[test]
fn blocks_touching_along_an_edge_are_joined_or_removed_as_configured() {
    let dir = scratch("edge");
    let input = edge_blocks(&dir);
    let mut s = settings(16, 1, &[]);
    s.config.preprocess.isolated = Isolated::Join;
    // The joined blocks lean over their edge and would tip: no base, so
    // the grid is the blocks alone.
    s.config.stability.base = Base::None;
    let mut app = run(input.clone(), s.clone());
    let pre = preprocessed(app.world()).clone();
    assert_eq!(
        (pre.cleaning.parts_joined, pre.cleaning.voxels_added),
        (1, 1)
    );
    assert_eq!(pre.clean.count(), 17);
    let voxels = target_voxels(app.world());
    let layout = layout(&mut app);
    assert_exact_cover(&layout, &voxels, &s.library);
    assert_eq!(
        legolizer::connectivity::brick_components(&layout).count(),
        1
    );
    s.config.preprocess.isolated = Isolated::Remove;
    let app = run(input, s);
    let pre = preprocessed(app.world()).clone();
    assert_eq!(
        (pre.cleaning.parts_removed, pre.cleaning.voxels_removed),
        (1, 8)
    );
    assert_eq!(pre.clean.count(), 8);
}

#[test]
fn a_flat_model_is_refused_with_its_extents_and_a_fix() {
    let dir = scratch("flat");
    let path = dir.join("square.obj");
    std::fs::write(
        &path,
        "v 0 0 0\nv 4 0 0\nv 4 0 4\nv 0 0 4\nf 1 2 3\nf 1 3 4\n",
    )
    .unwrap();
    let out = dir.join("square.ldr");
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(["build", path.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("square.obj: no sculpture can be made"),
        "{err}"
    );
    assert!(err.contains("32.0 × 0.0 × 32.0 voxels"), "{err}");
    assert!(
        err.contains("fix: pass the axis that points up with --up"),
        "{err}"
    );
    assert!(!out.exists(), "no file is written");
    // Standing up, it is a wall one voxel thick: built.
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "build",
            path.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--up",
            "z",
        ])
        .output()
        .unwrap();
    // Built: it stands (0) or the files say why not (3); never an error
    // or a crash.
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{:?}: {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.exists(), "the sculpture is written");
}

/// A ball of radius 6 with a horn half a voxel thick (at resolution 16)
/// standing out 4 to the side, between voxel centres.
fn horned_ball(dir: &std::path::Path) -> PathBuf {
    let mut mesh = shapes::sphere(DVec3::splat(8.0), 6.0, 64);
    mesh.append(&shapes::cuboid(
        DVec3::new(13.0, 7.6, 7.6),
        DVec3::new(18.0, 8.1, 8.1),
        false,
    ));
    let path = dir.join("horned.obj");
    std::fs::write(&path, to_obj(&mesh, "a ball with a horn")).unwrap();
    path
}

#[test]
fn a_horn_half_a_voxel_thick_keeps_its_bricks_and_is_named_when_keeping_is_off() {
    let dir = scratch("horn");
    let model = horned_ball(&dir);
    let build = |extra: &[&str]| {
        let (out, report) = (dir.join("h.ldr"), dir.join("h.json"));
        let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
            .args(["build", model.to_str().unwrap(), "-r", "16", "-o"])
            .arg(&out)
            .arg("--report")
            .arg(&report)
            .args(extra)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(report).unwrap()).unwrap();
        (String::from_utf8_lossy(&o.stdout).to_string(), report)
    };
    // The default (hybrid) keeps the horn: bricks reach past the ball's
    // voxels (x 2 to 14 of the model, grid x 0 to 12) and nothing is lost.
    let (said, report) = build(&[]);
    assert!(said.contains("shape: no small feature lost"), "{said}");
    assert_eq!(report["shape"]["lost"], serde_json::json!([]));
    let reach = |report: &serde_json::Value| report["shape"]["hausdorff_mm"].as_f64().unwrap();
    assert!(reach(&report) < 8.0, "{}", reach(&report));
    // The seed's hybrid keeps no voxel of it: named, a part of about
    // 4 studs (32 mm) from the ball's surface to its tip.
    let (said, report) = build(&["--method", "seed-hybrid"]);
    let lost = report["shape"]["lost"].as_array().unwrap();
    assert_eq!(lost.len(), 1, "{said}");
    let size = lost[0]["size_mm"].as_f64().unwrap();
    assert!(size > 28.0 && size <= 40.0, "{size}");
    assert!(
        said.contains(&format!(
            "shape: 1 small feature lost: a part of {size:.0} mm at (x"
        )),
        "{said}"
    );
    assert!(said.contains("has no brick"), "{said}");
    assert!(
        reach(&report) > 24.0,
        "its tip is 3 studs or more from a brick: {}",
        reach(&report)
    );
}
