//! `legolizer build` end to end: files, exit status, diagnosis.

use std::path::PathBuf;
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-cli-build").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn asset(name: &str) -> String {
    format!("{}/assets/models/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn legolizer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn a_buildable_model_writes_every_file_and_exits_0() {
    let dir = scratch("heart");
    let p = |f: &str| dir.join(f).to_str().unwrap().to_string();
    let o = legolizer(&[
        "build",
        &asset("heart.obj"),
        "-o",
        &p("heart.ldr"),
        "--parts",
        &p("heart.csv"),
        "--bricklink",
        &p("heart.xml"),
        "--report",
        &p("heart.json"),
        "--instructions",
        &p("heart.html"),
        "-r",
        "16",
        "--seed",
        "2",
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.contains("this builds: one connected piece"), "{out}");
    for f in [
        "heart.ldr",
        "heart.csv",
        "heart.xml",
        "heart.json",
        "heart.html",
    ] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    let ldr = std::fs::read_to_string(dir.join("heart.ldr")).unwrap();
    assert!(ldr.contains("0 // BUILDABLE"));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("heart.json")).unwrap()).unwrap();
    assert_eq!(report["buildable"], true);
    assert_eq!(report["components"], 1);
    assert_eq!(report["seed"], 2);
    // The booklet: the cover and a picture a step.
    let steps = report["instructions"]["steps"].as_u64().unwrap() as usize;
    assert_eq!(steps, ldr.matches("0 STEP").count() + 1);
    let html = std::fs::read_to_string(dir.join("heart.html")).unwrap();
    assert_eq!(html.matches("<img class=\"model\"").count(), steps + 1);
    let used: u64 = report["per_type"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["used"].as_u64().unwrap())
        .sum();
    assert_eq!(used, report["bricks"].as_u64().unwrap());
    for stage in [
        "load",
        "voxelize",
        "preprocess",
        "paint",
        "optimize",
        "refine",
        "order",
        "booklet",
    ] {
        assert!(
            report["seconds_per_stage"][stage].is_number(),
            "no time for {stage}"
        );
    }
}

#[test]
fn short_of_bricks_is_diagnosed_with_exit_3_and_files_marked() {
    let dir = scratch("short");
    let cfg = dir.join("few.ron");
    let lib = dir.join("few-bricks.ron");
    let default = include_str!("../config/default.ron")
        .replace("bricks/basic.ron", "few-bricks.ron")
        .replace("inventory: None,", "inventory: Some(\"few-owned.ron\"),");
    std::fs::write(&cfg, default).unwrap();
    std::fs::write(
        &lib,
        r#"(name: "few", bricks: [
            (size: (1, 1, 1), split_probability: 0.0, part: "3005", name: "Brick 1 x 1"),
            (size: (1, 1, 2), split_probability: 0.7, part: "3004", name: "Brick 1 x 2"),
        ])"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("few-owned.ron"),
        r#"(name: "few", bricks: [(part: "3005", quantity: 5), (part: "3004", quantity: 3)])"#,
    )
    .unwrap();
    let out_ldr = dir.join("s.ldr");
    let report = dir.join("s.json");
    let o = legolizer(&[
        "build",
        &asset("sphere.obj"),
        "-o",
        out_ldr.to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
        "-r",
        "8",
        "--config",
        cfg.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(3), "{out}");
    assert!(out.contains("not buildable: short of "), "{out}");
    assert!(out.contains("× 1x2 (any colour)"), "{out}");
    let ldr = std::fs::read_to_string(&out_ldr).unwrap();
    assert!(ldr.contains("0 // NOT BUILDABLE"), "{ldr}");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(r["buildable"], false);
    let short: Vec<(String, u64)> = r["shortfalls"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["label"].as_str().unwrap().to_string(),
                s["used"].as_u64().unwrap() - s["owned"].as_u64().unwrap(),
            )
        })
        .collect();
    for (label, n) in short {
        assert!(
            out.contains(&format!("{n} × {label} (any colour)")),
            "{out}"
        );
    }
}

#[test]
fn disconnected_parts_are_located() {
    // A row of voxels in one layer, built of 1x1 bricks only, can never connect.
    let dir = scratch("apart");
    let json = dir.join("apart.json");
    std::fs::write(
        &json,
        r#"{"dims": [3, 1, 1], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [[0,0,0],[1,0,0],[2,0,0]]}"#,
    )
    .unwrap();
    let out = dir.join("apart.ldr");
    let o = legolizer(&[
        "build",
        json.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--bricks",
        "1x1",
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(3), "{stdout}");
    // Each loose part says whether it is proven stuck: the one at x 1 is,
    // (its obstacle is named), the one at x 2 was neither joined nor proven.
    assert!(stdout.contains("3 components: 1 brick at layer 0 around (x 1, z 0) (proven: no layout joins it); 1 brick at layer 0 around (x 2, z 0) (not joined, not proven) hang free"), "{stdout}");
}

#[test]
fn bad_build_arguments_fail_cleanly() {
    let dir = scratch("bad");
    let out = dir.join("x.ldr");
    for (args, needle) in [
        (vec!["--bricks", "1x1,1x5"], "the library has no 1x5 brick"),
        (vec!["--bricks", "1x2"], "must include 1x1"),
        (vec!["--bricks", "big"], "is not a size"),
        (vec!["--parts", "parts.txt"], "--parts writes .csv"),
        (
            vec!["--instructions", "booklet.pdf"],
            "--instructions writes .html",
        ),
    ] {
        let mut a = vec![
            "build",
            &*asset("heart.obj").leak(),
            "-o",
            out.to_str().unwrap(),
        ];
        a.extend(args);
        let o = legolizer(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(needle), "{err}");
        assert!(!out.exists());
    }
    let o = legolizer(&[
        "build",
        &asset("heart.obj"),
        "-o",
        dir.join("x.stl").to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("unsupported output type"));
}

#[test]
fn bricks_flag_restricts_the_library_in_either_orientation() {
    let dir = scratch("restrict");
    let out = dir.join("b.json");
    let o = legolizer(&[
        "build",
        &asset("block-6x2x6.vox"),
        "-o",
        out.to_str().unwrap(),
        "--bricks",
        "1x1,2x1",
    ]);
    assert!(
        matches!(o.status.code(), Some(0) | Some(3)),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let types: std::collections::BTreeSet<String> = doc["bricks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["type"].as_str().unwrap().to_string())
        .collect();
    assert!(types.iter().all(|t| t == "1x1" || t == "1x2"), "{types:?}");
}

#[test]
fn bad_bench_and_view_arguments_fail_cleanly() {
    let o = legolizer(&["bench", "--quick", "--resolutions", "0"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("--resolutions") && err.contains("fix:"),
        "{err}"
    );
    if cfg!(feature = "viewer") {
        let o = legolizer(&["view", &asset("heart.obj"), "--screenshot", "shot.jpg"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains("--screenshot writes PNG"), "{err}");
        let o = legolizer(&["view", "no/such/model.obj"]);
        assert!(String::from_utf8_lossy(&o.stderr).contains("no such file"));
        // The viewer cuts the library down as build does, and refuses
        // what build refuses, before any window opens.
        let o = legolizer(&["view", &asset("heart.obj"), "--bricks", "1x1,1x7"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(
            err.contains("--bricks: the library has no 1x7 brick"),
            "{err}"
        );
    }
}

#[test]
fn analyze_agrees_with_the_build_report_on_the_file_build_wrote() {
    let dir = scratch("analyze");
    let p = |f: &str| dir.join(f).to_str().unwrap().to_string();
    let o = legolizer(&[
        "build",
        &asset("stick-figure.obj"),
        "-o",
        &p("figure.mpd"),
        "--report",
        &p("build.json"),
        "-r",
        "24",
    ]);
    assert!(o.status.code() == Some(0) || o.status.code() == Some(3));
    let build: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(p("build.json")).unwrap()).unwrap();
    let verdict = &build["stability"]["verdict"];
    let o = legolizer(&[
        "analyze",
        &p("figure.mpd"),
        "--report",
        &p("analyze.json"),
        "--heatmap",
        &p("heat.ldr"),
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    let analyzed: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(p("analyze.json")).unwrap()).unwrap();
    let a = &analyzed["analysis"];
    assert_eq!(a["stands"], verdict["stands"], "{out}");
    assert_eq!(analyzed["bricks"], build["bricks"]);
    let (x, y) = (
        a["max_utilisation"].as_f64().unwrap(),
        verdict["max_utilisation"].as_f64().unwrap(),
    );
    assert!((x - y).abs() < 1e-4, "{x} vs {y}");
    let stands = verdict["stands"].as_bool().unwrap() && a["pieces"] == 1;
    assert_eq!(o.status.code(), Some(if stands { 0 } else { 3 }), "{out}");
    assert!(out.contains("weakest joints:"), "{out}");
    // The heat map has every part, in a heat colour.
    let heat = std::fs::read_to_string(p("heat.ldr")).unwrap();
    let parts = heat
        .lines()
        .filter(|l| {
            l.starts_with("1 ")
                && ["0", "308", "320", "4", "15"].contains(&l.split_whitespace().nth(1).unwrap())
        })
        .count();
    assert_eq!(parts as u64, build["bricks"].as_u64().unwrap());
}

#[test]
fn analyze_refuses_what_it_cannot_read_with_exit_1() {
    let dir = scratch("analyze-bad");
    let bad = dir.join("bad.ldr");
    std::fs::write(&bad, "1 4 0 0 0 1 0 0 0 1 0 0 0 1 3062b.dat\n").unwrap();
    let o = legolizer(&["analyze", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("bad.ldr:1:") && err.contains("fix:"), "{err}");
    // More parts than stability.max_bricks: refused before any solving.
    let config = include_str!("../config/default.ron")
        .replace("max_bricks: 100000", "max_bricks: 100")
        .replace(
            "\"bricks/basic.ron\"",
            concat!(
                "\"",
                env!("CARGO_MANIFEST_DIR"),
                "/config/bricks/basic.ron\""
            ),
        );
    assert!(
        config.contains("max_bricks: 100,"),
        "the default names its limit"
    );
    std::fs::write(dir.join("c.ron"), config).unwrap();
    let many: String = (0..101)
        .map(|i| format!("1 4 {} 0 0 1 0 0 0 1 0 0 0 1 3005.dat\n", 20 * i))
        .collect();
    let big = dir.join("big.ldr");
    std::fs::write(&big, many).unwrap();
    let o = legolizer(&[
        "analyze",
        big.to_str().unwrap(),
        "--config",
        dir.join("c.ron").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("101 bricks are more than stability.max_bricks (100)"),
        "{err}"
    );
}
