//! Plates (`grid.vertical`): layers a plate high, plates where the surface
//! changes within a brick's height and bricks where three plate layers
//! stack alike, in every stage down to the LDraw file `analyze` reads.

mod common;

use bevy::prelude::*;
use common::{assert_exact_cover, final_voxels, layout, run, settings};
use glam::DVec3;
use legolizer::config::{Settings, Vertical, VoxelMethod};
use legolizer::mesh::{TriangleMesh, shapes, to_obj};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-plates").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, mesh: &TriangleMesh) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, to_obj(mesh, name)).unwrap();
    path
}

/// Ray parity alone, so that which voxels fill is the arithmetic below.
fn in_vertical(resolution: u32, vertical: Vertical) -> Settings {
    let mut s = settings(resolution, 1, &[]);
    s.config.voxelize.method = VoxelMethod::Ray;
    s.use_vertical(vertical)
        .expect("the shipped library has plates");
    s
}

/// A ramp a little under one brick high (1.15 studs; a brick is 1.2) over
/// 3 studs along x, 2 studs deep, on a block a brick high: steps 0.42, 0.8
/// and 1.15 over the block's top at 1.2. At a resolution of 3 a stud is a
/// voxel; the grid, centred on the model (2.35 high), starts 0.025 below
/// it, so brick layers' middles are 0.575 and 1.775 up, plate layers'
/// 0.175 + 0.4 k. The steps' tops, 1.62, 2.0 and 2.35, fill brick layer 1
/// under the last two only, and plate layers up to 4, 5 and 6.
fn ramp() -> TriangleMesh {
    let mut m = shapes::cuboid(DVec3::ZERO, DVec3::new(3.0, 1.2, 2.0), false);
    for (x, h) in [(0.0, 0.42), (1.0, 0.8), (2.0, 1.15)] {
        m.append(&shapes::cuboid(
            DVec3::new(x, 1.2, 0.0),
            DVec3::new(x + 1.0, 1.2 + h, 2.0),
            false,
        ));
    }
    m
}

/// The height of each stud column along x (at z = 0) in layers: one past
/// its highest brick.
fn column_heights(app: &mut App, columns: i32) -> Vec<i32> {
    let l = layout(app);
    (0..columns)
        .map(|x| {
            l.bricks
                .iter()
                .filter(|b| b.pos.x <= x && x < b.end().x && b.pos.z == 0)
                .map(|b| b.end().y)
                .max()
                .unwrap_or(0)
        })
        .collect()
}

#[test]
fn a_ramp_a_brick_high_is_three_plate_steps_in_mixed_and_one_brick_step_in_bricks() {
    let dir = scratch("ramp");
    let path = write(&dir, "ramp.obj", &ramp());
    let mut bricks = run(path.clone(), in_vertical(3, Vertical::Bricks));
    assert_eq!(column_heights(&mut bricks, 3), [1, 2, 2]);
    let s = in_vertical(3, Vertical::Mixed);
    let library = s.library.clone();
    let mut mixed = run(path, s);
    assert_eq!(column_heights(&mut mixed, 3), [4, 5, 6]);
    let l = layout(&mut mixed);
    // The block under the ramp is bricks; the first two steps are plates.
    assert!(
        l.bricks
            .iter()
            .filter(|b| b.pos.y == 0)
            .all(|b| b.dims.y == 3)
    );
    assert!(
        l.bricks
            .iter()
            .filter(|b| b.pos.y == 3)
            .any(|b| b.dims.y == 1)
    );
    assert_exact_cover(&l, &final_voxels(mixed.world()), &library);
}

#[test]
fn a_block_three_plates_high_is_bricks_not_plates() {
    let dir = scratch("block");
    let block = shapes::cuboid(DVec3::ZERO, DVec3::new(4.0, 1.15, 2.0), false);
    let path = write(&dir, "block.obj", &block);
    let s = in_vertical(4, Vertical::Mixed);
    let library = s.library.clone();
    let mut app = run(path, s);
    let l = layout(&mut app);
    assert_eq!(l.dims.y, 3, "three plate layers");
    assert!(!l.bricks.is_empty());
    for b in &l.bricks {
        assert_eq!(b.dims.y, 3, "{b:?} is a brick");
        assert!(!library.get(library.find(b.dims).unwrap()).is_plate());
    }
    assert_exact_cover(&l, &final_voxels(app.world()), &library);
}

#[test]
fn the_ldraw_of_a_mixed_model_reads_back_in_analyze_with_plates_at_8_ldu() {
    let dir = scratch("ldraw");
    let ldr = dir.join("sphere.ldr");
    let build = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(["build", "assets/models/sphere.obj", "-r", "12"])
        .args(["--vertical", "mixed", "-o"])
        .arg(&ldr)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&build.stdout).to_string()
        + &String::from_utf8_lossy(&build.stderr);
    assert!(build.status.success(), "{said}");
    let text = std::fs::read_to_string(&ldr).unwrap();
    let parts: Vec<(i32, String)> = text
        .lines()
        .filter(|l| l.starts_with("1 "))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f[3].parse().unwrap(), f[14].to_string())
        })
        .collect();
    let plates = [
        "3024", "3023", "3623", "3710", "3666", "3460", "3022", "3021", "3020", "3795", "3034",
    ];
    let is_plate = |p: &str| plates.iter().any(|n| p == format!("{n}.dat"));
    assert!(parts.iter().any(|(_, p)| is_plate(p)), "plates in the file");
    assert!(
        parts.iter().any(|(_, p)| !is_plate(p)),
        "bricks in the file"
    );
    // Every part's top lies on a plate line, and some only on a plate's.
    assert!(parts.iter().all(|(y, _)| y % 8 == 0));
    assert!(parts.iter().any(|(y, _)| y % 24 != 0));
    let analyze = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .arg("analyze")
        .arg(&ldr)
        .output()
        .unwrap();
    let report = String::from_utf8_lossy(&analyze.stdout).to_string()
        + &String::from_utf8_lossy(&analyze.stderr);
    // Exit 0: read without an overlap or an unknown part, one piece that
    // stands, as `build` said.
    assert!(analyze.status.success(), "{report}");
    assert!(
        report.contains(&format!("{} parts in 1 piece", parts.len())),
        "{report}"
    );
}

#[test]
fn a_library_without_plates_is_refused_for_plates_naming_the_fix() {
    let dir = scratch("no-plates");
    let library = dir.join("bricks.ron");
    std::fs::write(
        &library,
        "(name: \"bricks only\", bricks: [(size: (1, 1, 1), split_probability: 0.0, part: \"3005\", name: \"Brick 1 x 1\")])",
    )
    .unwrap();
    let config =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/config/default.ron"))
            .unwrap()
            .replace("\"bricks/basic.ron\"", "\"bricks.ron\"")
            .replace("vertical: Bricks", "vertical: Plates");
    let path = dir.join("config.ron");
    std::fs::write(&path, config).unwrap();
    let err = Settings::load(&path).unwrap_err().to_string();
    assert!(err.contains("bricks.ron"), "{err}");
    assert!(err.contains("lists no plates"), "{err}");
    assert!(err.contains("vertical: Bricks"), "{err}");
}

#[test]
fn the_layout_json_of_a_plates_model_reads_back_as_plates() {
    let dir = scratch("json");
    let out = dir.join("sphere.json");
    let legolizer = |args: &[&std::ffi::OsStr]| {
        Command::new(env!("CARGO_BIN_EXE_legolizer"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap()
    };
    let build = legolizer(&[
        "build".as_ref(),
        "assets/models/sphere.obj".as_ref(),
        "-r".as_ref(),
        "12".as_ref(),
        "--vertical".as_ref(),
        "plates".as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    assert!(
        build.status.success(),
        "{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(doc["plates_per_layer"], 1);
    let parts = doc["bricks"].as_array().unwrap().len();
    // Read with the default config (bricks a layer high): the file's own
    // layers and parts decide, so it is read as plates.
    let analyze = legolizer(&["analyze".as_ref(), out.as_os_str()]);
    let report = String::from_utf8_lossy(&analyze.stdout).to_string();
    assert!(analyze.status.success(), "{report}");
    assert!(
        report.contains(&format!("{parts} parts in 1 piece")),
        "{report}"
    );
    // The same layout read as bricks a layer high would stand three times
    // as tall; a plate where the file says a brick is refused.
    let text = std::fs::read_to_string(&out)
        .unwrap()
        .replacen("\"3024\"", "\"3005\"", 1);
    std::fs::write(&out, text).unwrap();
    let wrong = legolizer(&["analyze".as_ref(), out.as_os_str()]);
    let said = String::from_utf8_lossy(&wrong.stderr).to_string();
    assert_eq!(wrong.status.code(), Some(1), "{said}");
    assert!(said.contains("is not the size of part 3005"), "{said}");
}

#[test]
fn a_plinth_on_plate_layers_is_two_bricks_high_and_built_of_bricks() {
    let mut s = in_vertical(24, Vertical::Mixed);
    s.config.stability.base = legolizer::config::Base::Plinth;
    let mut app = run(common::asset("stick-figure.obj"), s);
    let plinth = common::preprocessed(app.world())
        .plinth
        .clone()
        .expect("a plinth was asked for");
    assert_eq!(plinth.layers, 6, "two bricks of three plate layers");
    // The slab's voxels stack alike three by three: its lowest layer is
    // bricks, and the model stands on layer 6, a brick layer's place.
    let l = layout(&mut app);
    let inside = |b: &legolizer::brick::Brick| {
        let (lo, hi) = (plinth.min.as_ivec2(), plinth.max.as_ivec2());
        (lo.x..hi.x).contains(&b.pos.x) && (lo.y..hi.y).contains(&b.pos.z)
    };
    let slab: Vec<_> = l
        .bricks
        .iter()
        .filter(|b| b.pos.y == 0 && inside(b))
        .collect();
    assert!(!slab.is_empty());
    assert!(slab.iter().all(|b| b.dims.y == 3), "{slab:?}");
}
