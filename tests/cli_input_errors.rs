//! Bad input through the real binary: a clear error naming the file and
//! the fix, a non-zero exit, no panic and no output file.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-cli-input").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn legolizer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs `voxelize input -o out` and returns stderr, checking the failure
/// contract on the way.
fn voxelize_fails(input: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "voxelize",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = legolizer(&args);
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(1), "stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stderr.contains("fix:"), "no fix in: {stderr}");
    assert!(!out.exists(), "a failed run wrote {}", out.display());
    let leftovers: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains("tmp-legolizer"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    stderr
}

#[test]
fn missing_file() {
    let dir = scratch("missing");
    let input = dir.join("nope.obj");
    let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
    assert!(err.contains("nope.obj: no such file"), "{err}");
}

#[test]
fn a_directory() {
    let dir = scratch("directory");
    let sub = dir.join("model.obj");
    std::fs::create_dir_all(&sub).unwrap();
    let err = voxelize_fails(&sub, &dir.join("out.json"), &[]);
    assert!(err.contains("is a directory"), "{err}");
}

#[test]
fn a_file_that_is_not_obj() {
    let dir = scratch("not-obj");
    let input = dir.join("picture.obj");
    std::fs::write(
        &input,
        [0x89u8, b'P', b'N', b'G', 0xff, 0xfe, 0x00, 0x01, b'\n'],
    )
    .unwrap();
    let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
    assert!(err.contains("picture.obj"), "{err}");
    let text = dir.join("notes.obj");
    std::fs::write(&text, "these are my shopping notes\nmilk\n").unwrap();
    let err = voxelize_fails(&text, &dir.join("out.json"), &[]);
    assert!(err.contains("notes.obj"), "{err}");
}

#[test]
fn face_indices_out_of_range() {
    let dir = scratch("indices");
    let input = dir.join("bad.obj");
    std::fs::write(&input, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
    assert!(
        err.contains("bad.obj") && err.contains("out of bounds"),
        "{err}"
    );
}

#[test]
fn only_degenerate_triangles() {
    let dir = scratch("degenerate");
    let input = dir.join("flat.obj");
    std::fs::write(
        &input,
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nv nan 0 0\nf 1 2 3\nf 1 2 4\n",
    )
    .unwrap();
    let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
    assert!(
        err.contains("no usable triangle (2 degenerate or non-finite skipped)"),
        "{err}"
    );
}

#[test]
fn unsupported_extensions() {
    let dir = scratch("extensions");
    let input = dir.join("model.3ds");
    std::fs::write(&input, "solid x\nendsolid x\n").unwrap();
    let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
    assert!(err.contains("unsupported file type"), "{err}");
    assert!(err.contains(".stl, .ply, .gltf, .glb"), "{err}");
    // An STL without facets has no triangle to use.
    let stl = dir.join("empty.stl");
    std::fs::write(&stl, "solid x\nendsolid x\n").unwrap();
    let err = voxelize_fails(&stl, &dir.join("out.json"), &[]);
    assert!(err.contains("no usable triangle"), "{err}");
    let obj = dir.join("tri.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let err = voxelize_fails(&obj, &dir.join("out.png"), &[]);
    assert!(err.contains("unsupported output type"), "{err}");
}

#[test]
fn broken_voxel_files() {
    let dir = scratch("voxels");
    for (name, bytes) in [
        ("a.vox", b"VOX garbage".to_vec()),
        ("b.binvox", b"#binvox 1\ndim 2 2 2\ndata\n\x01".to_vec()),
        ("c.json", br#"{"dims": [2, 2, 2], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [[5, 0, 0]]}"#.to_vec()),
    ] {
        let input = dir.join(name);
        std::fs::write(&input, bytes).unwrap();
        let err = voxelize_fails(&input, &dir.join("out.json"), &[]);
        assert!(err.contains(name) && err.contains("not a valid"), "{err}");
    }
}

#[test]
fn absurd_resolution_and_memory_guard() {
    let dir = scratch("resolution");
    let obj = dir.join("tri.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n").unwrap();
    let err = voxelize_fails(&obj, &dir.join("out.json"), &["--resolution", "0"]);
    assert!(err.contains("--resolution: 0 gives no voxel"), "{err}");
    let err = voxelize_fails(&obj, &dir.join("out.json"), &["--resolution", "999999"]);
    assert!(err.contains("absurd"), "{err}");
    let err = voxelize_fails(&obj, &dir.join("out.json"), &["--resolution", "2000"]);
    assert!(
        err.contains("over the budget") && err.contains("max_cells"),
        "{err}"
    );
}

#[test]
fn invalid_config_is_reported_by_check_config_and_voxelize() {
    let dir = scratch("config");
    let cfg = dir.join("bad.ron");
    std::fs::write(&cfg, "(grid: (resolution: 3)").unwrap();
    let o = legolizer(&["check-config", cfg.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("bad.ron:1:"), "{err}");
    let obj = dir.join("tri.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n").unwrap();
    let err = voxelize_fails(
        &obj,
        &dir.join("out.json"),
        &["--config", cfg.to_str().unwrap()],
    );
    assert!(err.contains("bad.ron:1:"), "{err}");
}
