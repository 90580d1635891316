//! Voxel files round-trip, keep handedness, and the CLI writes them.

use glam::{DVec3, UVec3};
use legolizer::voxel::io::{self, VoxelFormat, VoxelModel};
use legolizer::voxel::{GridSpec, VoxelGrid};
use std::process::Command;

/// A chiral shape: an L in the floor plus a post on its +z arm.
fn chiral() -> VoxelModel {
    let dims = UVec3::new(4, 3, 5);
    let mut cells: Vec<UVec3> = (0..4).map(|x| UVec3::new(x, 0, 0)).collect();
    cells.extend((1..5).map(|z| UVec3::new(0, 0, z)));
    cells.extend((1..3).map(|y| UVec3::new(0, y, 4)));
    VoxelModel::uncolored(
        GridSpec {
            dims,
            origin: DVec3::new(-1.0, 0.5, 2.0),
            voxel_size: DVec3::new(0.5, 0.5, 0.5),
        },
        VoxelGrid::from_cells(dims, cells),
    )
}

/// The chiral shape with a colour per cell: its x arm red, the rest blue.
fn painted() -> VoxelModel {
    let mut m = chiral();
    m.colors = m
        .grid
        .occupied()
        .map(|c| (c, if c.z == 0 { [200, 0, 0] } else { [0, 0, 200] }))
        .collect();
    m
}

fn roundtrip(model: &VoxelModel, format: VoxelFormat, name: &str) -> VoxelModel {
    let path = std::env::temp_dir().join(format!("legolizer-io-{name}"));
    let bytes = io::encode(model, format, &path).unwrap();
    std::fs::write(&path, bytes).unwrap();
    io::read(&path, format, 1 << 27, None).unwrap()
}

#[test]
fn json_round_trips_exactly() {
    let m = chiral();
    assert_eq!(roundtrip(&m, VoxelFormat::Json, "a.json"), m);
}

#[test]
fn colours_round_trip_through_json_and_vox() {
    let m = painted();
    assert_eq!(roundtrip(&m, VoxelFormat::Json, "c.json"), m);
    let back = roundtrip(&m, VoxelFormat::MagicaVoxel, "c.vox");
    assert_eq!(back.grid, m.grid);
    assert_eq!(back.colors, m.colors);
}

#[test]
fn json_colours_must_match_the_cells() {
    let path = std::env::temp_dir().join("legolizer-io-bad-colours.json");
    std::fs::write(
        &path,
        r#"{"dims": [2, 1, 1], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [[0, 0, 0], [1, 0, 0]], "colors": [[1, 2, 3]]}"#,
    )
    .unwrap();
    let e = io::read(&path, VoxelFormat::Json, 1 << 27, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("colors has 1 entries but cells has 2"), "{e}");
    std::fs::write(
        &path,
        r#"{"dims": [2, 1, 1], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [[0, 0, 0], [1, 0, 0]], "colors": [[1, 2, 3], null]}"#,
    )
    .unwrap();
    let m = io::read(&path, VoxelFormat::Json, 1 << 27, None).unwrap();
    assert_eq!(m.colors.len(), 1);
    assert_eq!(m.colors[&UVec3::ZERO], [1, 2, 3]);
}

#[test]
fn binvox_round_trips_cells_and_placement() {
    let m = chiral();
    let back = roundtrip(&m, VoxelFormat::Binvox, "a.binvox");
    assert_eq!(back.grid, m.grid);
    assert_eq!(back.spec.origin, m.spec.origin);
    assert_eq!(back.spec.voxel_size, m.spec.voxel_size);
}

#[test]
fn magicavoxel_round_trips_cells_without_mirroring() {
    let m = chiral();
    let back = roundtrip(&m, VoxelFormat::MagicaVoxel, "a.vox");
    assert_eq!(back.grid, m.grid);
    // In the file (z up): grid (x, y, z) is file (x, n_z − 1 − z, y), a
    // rotation about x. The x arm's end, the z arm's end and the post's top
    // must land there, so the L keeps its turn.
    let file = std::env::temp_dir().join("legolizer-io-a.vox");
    let data = dot_vox::load(file.to_str().unwrap()).unwrap();
    let voxels = &data.models[0].voxels;
    let has = |x, y, z| voxels.iter().any(|v| (v.x, v.y, v.z) == (x, y, z));
    assert!(has(3, 4, 0), "x arm end");
    assert!(has(0, 0, 0), "z arm end");
    assert!(has(0, 0, 2), "post top");
    assert_eq!(voxels.len(), 10);
}

#[test]
fn magicavoxel_refuses_grids_over_256() {
    let m = VoxelModel::uncolored(
        GridSpec::unit(UVec3::new(300, 1, 1)),
        VoxelGrid::new(UVec3::new(300, 1, 1)),
    );
    let err = io::encode(&m, VoxelFormat::MagicaVoxel, std::path::Path::new("x.vox")).unwrap_err();
    assert!(err.to_string().contains("256"), "{err}");
}

#[test]
fn cli_voxelizes_a_mesh_to_every_format_and_stage() {
    let dir = std::env::temp_dir().join("legolizer-cli-voxelize");
    std::fs::create_dir_all(&dir).unwrap();
    let obj = dir.join("cube.obj");
    // A closed unit cube.
    std::fs::write(
        &obj,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n\
         f 1 5 7 3\nf 2 4 8 6\nf 1 2 6 5\nf 3 7 8 4\nf 1 3 4 2\nf 5 6 8 7\n",
    )
    .unwrap();
    for (stage, expected) in [
        ("raw", 1000),
        ("solid", 1000),
        ("clean", 1000),
        ("hollow", 1000 - 6 * 6 * 6),
    ] {
        for ext in ["json", "vox", "binvox"] {
            let out = dir.join(format!("cube-{stage}.{ext}"));
            let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
                .args([
                    "voxelize",
                    obj.to_str().unwrap(),
                    "-o",
                    out.to_str().unwrap(),
                ])
                .args(["--stage", stage, "--resolution", "10"])
                .args([
                    "--config",
                    concat!(
                        env!("CARGO_MANIFEST_DIR"),
                        "/tests/fixtures/cube-voxels.ron"
                    ),
                ])
                .output()
                .unwrap();
            let stdout = String::from_utf8_lossy(&o.stdout);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            assert!(stdout.contains("grid 10x10x10"), "{stdout}");
            let format = VoxelFormat::from_path(&out).unwrap();
            assert_eq!(
                io::read(&out, format, 1 << 27, None).unwrap().grid.count(),
                expected,
                "{stage} {ext}"
            );
        }
    }
}
