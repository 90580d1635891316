//! A model stands the way a person would set it on the table: `--up auto`
//! turns a mesh read with the wrong up axis onto the side that stands, and
//! `--base auto` lays a plinth under a model that would tip as it is.

mod common;

use common::{run, settings};
use glam::DVec3;
use legolizer::config::{Base, UpAxis};
use legolizer::input::Orientation;
use legolizer::mesh::{TriangleMesh, shapes, to_obj};
use legolizer::pipeline::VoxelData;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-standing").join(name);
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

fn said(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string() + &String::from_utf8_lossy(&o.stderr)
}

/// A bust modelled z-up, as scans and CAD tools write them: a chest
/// 12 × 8 × 5 standing on its flat cut (z = 0) and a head 4 × 6 × 5 on it,
/// set back so that the back of the head reaches 1 past the back of the
/// chest. Read y-up, as OBJ's convention has it, it lies on the back of its
/// head, alone on the table, with the chest's weight beyond it: the centre
/// of mass is at z = (480 · 2.5 + 120 · 8.5) / 600 = 3.7, the head's
/// footprint from z = 6 to 11. Its other sides: the face down (a base of
/// 12 × 5 = 60), a shoulder down (8 × 5 = 40), the top of the head down
/// (4 × 6 = 24); the cut gives 12 × 8 = 96, the largest.
fn bust() -> TriangleMesh {
    let mut m = shapes::cuboid(
        DVec3::new(-6.0, -4.0, 0.0),
        DVec3::new(6.0, 4.0, 5.0),
        false,
    );
    m.append(&shapes::cuboid(
        DVec3::new(-2.0, -5.0, 5.0),
        DVec3::new(2.0, 1.0, 10.0),
        false,
    ));
    m
}

fn write_bust(dir: &Path) -> PathBuf {
    let path = dir.join("bust.obj");
    std::fs::write(&path, to_obj(&bust(), "a bust modelled z-up")).unwrap();
    path
}

#[test]
fn up_auto_stands_a_z_up_bust_on_its_cut() {
    let dir = scratch("bust");
    let path = write_bust(&dir);
    let app = run(path.clone(), settings(24, 1, &[]));
    let stats = app.world().resource::<VoxelData>().stats;
    assert_eq!(stats.up, Some(UpAxis::Z));
    let Orientation::Turned { convention, margin } = stats.orientation else {
        panic!("turned, not {:?}", stats.orientation);
    };
    assert_eq!(convention, UpAxis::Y);
    assert!(
        margin < 0.0,
        "the convention's centre lies outside: {margin}"
    );
    // Built and analysed from the written file, it stands.
    let ldr = dir.join("bust.ldr");
    let o = legolizer(&[
        "build",
        path.to_str().unwrap(),
        "-r",
        "24",
        "-o",
        ldr.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", said(&o));
    assert!(said(&o).contains("+z up: stood on +y"), "{}", said(&o));
    let o = legolizer(&["analyze", ldr.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", said(&o));
    assert!(said(&o).contains("stands"), "{}", said(&o));
}

#[test]
fn up_y_keeps_the_bust_on_its_head_and_says_it_tips() {
    let dir = scratch("bust-y");
    let path = write_bust(&dir);
    let ldr = dir.join("bust.ldr");
    let o = legolizer(&[
        "build",
        path.to_str().unwrap(),
        "-r",
        "24",
        "--up",
        "y",
        "--base",
        "none",
        "-o",
        ldr.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", said(&o));
    assert!(said(&o).contains("it tips over"), "{}", said(&o));
    // `-y` reads as a direction, not a flag: the bust on its face.
    let o = legolizer(&[
        "build",
        path.to_str().unwrap(),
        "-r",
        "24",
        "--up",
        "-y",
        "-o",
        ldr.to_str().unwrap(),
    ]);
    assert!(said(&o).contains("-y up"), "{}", said(&o));
}

/// A figure of voxels: a body 6 × 6 × 6 on two 1x1 feet three layers high
/// at x = 4, so its centre of mass (x = 3) lies behind them.
fn figure(dir: &Path) -> PathBuf {
    let feet = (0..3).flat_map(|y| [[4, y, 1], [4, y, 4]]);
    let body = (3..9).flat_map(|y| (0..6).flat_map(move |x| (0..6).map(move |z| [x, y, z])));
    let cells: Vec<[u32; 3]> = feet.chain(body).collect();
    let json = serde_json::json!({
        "dims": [6, 9, 6], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": cells,
    });
    let path = dir.join("figure.json");
    std::fs::write(&path, json.to_string()).unwrap();
    path
}

#[test]
fn a_figure_on_two_small_feet_gets_a_plinth_and_stands() {
    let dir = scratch("figure");
    let path = figure(&dir);
    let app = run(path.clone(), settings(16, 1, &[]));
    let data = app.world().resource::<VoxelData>();
    // A voxel model keeps its up.
    assert_eq!(data.stats.orientation, Orientation::Authored);
    let pre = data.preprocessed.as_ref().unwrap();
    let plinth = pre
        .plinth
        .as_ref()
        .expect("a plinth under a figure that tips");
    assert!(plinth.posts.is_empty(), "both feet reach the table");
    // It holds the feet (x = 4, z = 1 and 4) and the centre (3, 3) with a
    // stud and the margin around it: x from floor(1.75) to 5, z from 1 to
    // ceil(4.25).
    assert_eq!(
        (plinth.min.to_array(), plinth.max.to_array()),
        ([1, 1], [5, 5])
    );
    // Every grid moved up two layers: the feet start at layer 2.
    assert!(pre.hollow.get(glam::UVec3::new(4, 2, 1)));
    assert!(!pre.hollow.get(glam::UVec3::new(0, 0, 0)));
    let ldr = dir.join("figure.ldr");
    let html = dir.join("figure.html");
    let o = legolizer(&[
        "build",
        path.to_str().unwrap(),
        "-o",
        ldr.to_str().unwrap(),
        "--instructions",
        html.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", said(&o));
    // The cover says so.
    let booklet = std::fs::read_to_string(&html).unwrap();
    assert!(booklet.contains("<div class=\"verdict builds\"><strong>Builds and stands"));
    assert!(said(&o).contains("a plinth 4x4 studs"), "{}", said(&o));
    let o = legolizer(&["analyze", ldr.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", said(&o));
    // The base's bricks are Black (LDraw 0): every brick of layers 0 and
    // 1 (LDraw y −24 and −48), and no other, as the figure has no colour.
    let text = std::fs::read_to_string(&ldr).unwrap();
    let bricks: Vec<(&str, &str)> = text
        .lines()
        .filter(|l| l.starts_with("1 "))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f[1], f[3])
        })
        .collect();
    let in_base = |y: &str| y == "-24" || y == "-48";
    assert!(bricks.iter().any(|&(_, y)| in_base(y)));
    for (colour, y) in bricks {
        assert_eq!(
            colour == "0",
            in_base(y),
            "a brick of colour {colour} at y {y}"
        );
    }
}

#[test]
fn base_none_leaves_the_figure_to_tip_with_exit_3() {
    let dir = scratch("figure-none");
    let path = figure(&dir);
    let mut s = settings(16, 1, &[]);
    s.config.stability.base = Base::None;
    let app = run(path.clone(), s);
    let data = app.world().resource::<VoxelData>();
    assert!(data.preprocessed.as_ref().unwrap().plinth.is_none());
    let ldr = dir.join("figure.ldr");
    let html = dir.join("figure.html");
    let o = legolizer(&[
        "build",
        path.to_str().unwrap(),
        "--base",
        "none",
        "-o",
        ldr.to_str().unwrap(),
        "--instructions",
        html.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", said(&o));
    assert!(said(&o).contains("it tips over"), "{}", said(&o));
    // The cover says why, and the steps that tip say to hold them.
    let booklet = std::fs::read_to_string(&html).unwrap();
    let cover = &booklet[booklet
        .find("class=\"verdict fails\"")
        .expect("a failing verdict")..];
    assert!(cover.contains("Does not build as it is"));
    let reason = &cover[..cover.find("</div>").unwrap()];
    assert!(
        reason.contains("it tips over: the centre of mass"),
        "{reason}"
    );
    assert!(booklet.contains("would tip over on its own: hold it until it is finished"));
}

#[test]
fn an_unknown_base_or_up_is_refused_naming_the_values() {
    let dir = scratch("bad-flags");
    let path = figure(&dir);
    let out = dir.join("figure.ldr");
    for (flag, value, known) in [("--base", "pedestal", "plinth"), ("--up", "-w", "-z")] {
        let o = legolizer(&[
            "build",
            path.to_str().unwrap(),
            flag,
            value,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", said(&o));
        assert!(
            said(&o).contains(value) && said(&o).contains(known),
            "{}",
            said(&o)
        );
        assert!(!out.exists(), "nothing written");
    }
}
