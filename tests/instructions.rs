//! Build order, LDraw, parts list and wanted list.

mod common;

use common::*;
use glam::{IVec3, UVec3};
use legolizer::brick::{Brick, BrickColor, Layout};
use legolizer::config::{BrickLibrary, Settings};
use legolizer::connectivity::brick_components;
use legolizer::instruct::ldraw::{LdrawDoc, to_ldraw};
use legolizer::instruct::parts::{part_counts, to_bricklink_xml, to_csv};
use legolizer::instruct::{BuildPlan, build_order, group_steps, plan};

fn library() -> BrickLibrary {
    Settings::embedded_default().library
}

/// Reads type-1 lines back into grid bricks, independently of the writer:
/// part → footprint from the library, rotation → orientation, then LDraw
/// (x, −y, −z) back to the grid.
/// The model is centred on x and z: `dims` (the grid's) undoes that.
fn parse_ldraw(text: &str, library: &BrickLibrary, dims: UVec3) -> Vec<(Brick, [i32; 9])> {
    text.lines()
        .filter(|l| l.starts_with("1 "))
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(w.len(), 15, "type-1 line: {l}");
            let n: Vec<i32> = w[2..14].iter().map(|v| v.parse().unwrap()).collect();
            let part = w[14].trim_end_matches(".dat");
            let ty = library
                .types
                .iter()
                .find(|t| t.part == part)
                .expect("known part");
            let m: [i32; 9] = n[3..12].try_into().unwrap();
            // The part's X axis (its length) goes to world column 0 of m.
            let (ex, ez) = if m[0] != 0 {
                (ty.length, ty.width)
            } else {
                (ty.width, ty.length)
            };
            let (x, y, z) = (n[0] + 10 * dims.x as i32, n[1], n[2] - 10 * dims.z as i32);
            let pos = IVec3::new(
                (2 * x - 20 * ex as i32) / 40,
                -y / 24 - ty.height as i32,
                (-2 * z - 20 * ez as i32) / 40,
            );
            (
                Brick {
                    pos,
                    dims: UVec3::new(ex, ty.height, ez),
                    color: BrickColor::Wildcard,
                },
                m,
            )
        })
        .collect()
}

fn write(layout: &Layout, plan: &BuildPlan) -> String {
    let doc = LdrawDoc {
        title: "test",
        file_name: "test.ldr",
        author: "tests",
        notes: &[],
        default_color: 71,
    };
    to_ldraw(&doc, layout, &plan.steps, &library())
}

#[test]
fn ldraw_reads_back_as_the_same_layout() {
    let mut app = run(asset("heart.obj"), settings(16, 2, &[]));
    let layout = layout(&mut app);
    let p = plan(
        layout.clone(),
        &library(),
        &Settings::embedded_default().palette,
        8,
    );
    let text = write(&layout, &p);
    assert!(text.starts_with("0 test\n0 Name: test.ldr\n0 Author: tests\n"));
    // Between steps only: no empty step at the end.
    assert_eq!(text.matches("0 STEP").count(), p.steps.len() - 1);
    assert!(text.lines().last().unwrap().starts_with("1 "));
    let mut back: Vec<Brick> = parse_ldraw(&text, &library(), layout.dims)
        .into_iter()
        .map(|(b, _)| b)
        .collect();
    back.sort_by_key(|b| (b.pos.y, b.pos.z, b.pos.x));
    assert_eq!(back, layout.bricks);
}

#[test]
fn a_chiral_model_keeps_its_handedness() {
    // An L: a 1x4 along +x and a 1x3 along +z from the same corner, and a
    // 1x1 on the far end of the z arm.
    let layout = Layout {
        dims: UVec3::new(4, 2, 4),
        bricks: vec![
            Brick::wildcard([0, 0, 0], [4, 1, 1]),
            Brick::wildcard([0, 0, 1], [1, 1, 3]),
            Brick::wildcard([0, 1, 3], [1, 1, 1]),
        ],
    }
    .sorted();
    let p = plan(
        layout.clone(),
        &library(),
        &Settings::embedded_default().palette,
        8,
    );
    let lines = parse_ldraw(&write(&layout, &p), &library(), layout.dims);
    let centre = |part: &str| {
        let text = write(&layout, &p);
        let l = text
            .lines()
            .find(|l| l.ends_with(part))
            .unwrap()
            .to_string();
        let n: Vec<f64> = l
            .split_whitespace()
            .skip(2)
            .take(3)
            .map(|v| v.parse().unwrap())
            .collect();
        glam::DVec3::new(n[0], n[1], n[2])
    };
    // In LDraw space (right-handed, −Y up): from the corner 1x1 column...
    let x_arm = centre("3010.dat"); // the 1x4
    let z_arm = centre("3622.dat"); // the 1x3
    let top = centre("3005.dat"); // the 1x1, on top of the z arm's end
    let up = glam::DVec3::new(0.0, -1.0, 0.0);
    let ldraw_turn = (x_arm - z_arm).cross(top - z_arm).dot(up).signum();
    // The same triple in the grid (right-handed, +Y up).
    let c = |b: &Brick| b.pos.as_dvec3() + b.dims.as_dvec3() * glam::DVec3::new(0.5, 1.0, 0.5);
    let g: Vec<glam::DVec3> = layout.bricks.iter().map(c).collect();
    let (gx, gz, gt) = (g[0], g[1], g[2]);
    let grid_turn = (gx - gz).cross(gt - gz).dot(glam::DVec3::Y).signum();
    assert_eq!(ldraw_turn, grid_turn, "the LDraw model is mirrored");
    // The z arm is turned a quarter, the x arm is not.
    let rot = |dims: [u32; 3]| {
        lines
            .iter()
            .find(|(b, _)| b.dims.to_array() == dims)
            .unwrap()
            .1
    };
    assert_eq!(rot([4, 1, 1]), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    let m = rot([1, 1, 3]);
    assert_eq!((m[0], m[4], m[8]), (0, 1, 0));
    let det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
        + m[2] * (m[3] * m[7] - m[4] * m[6]);
    assert_eq!(det, 1, "a rotation, not a reflection");
}

#[test]
fn every_prefix_of_the_build_order_is_connected() {
    let mut app = run(asset("heart.obj"), settings(16, 2, &[]));
    let layout = layout(&mut app);
    let components = brick_components(&layout);
    assert_eq!(components.count(), 1, "the refined heart is one piece");
    let order = build_order(&layout, &components);
    let mut sorted = order.clone();
    sorted.sort_unstable();
    assert_eq!(
        sorted,
        (0..layout.bricks.len()).collect::<Vec<_>>(),
        "a permutation"
    );
    for k in 1..=order.len() {
        let prefix = Layout {
            dims: layout.dims,
            bricks: order[..k].iter().map(|&i| layout.bricks[i]).collect(),
        };
        assert_eq!(
            brick_components(&prefix).count(),
            1,
            "prefix of {k} bricks falls apart"
        );
    }
    // Bottom-up: it starts on the lowest layer.
    let lowest = layout.bricks.iter().map(|b| b.pos.y).min().unwrap();
    assert_eq!(layout.bricks[order[0]].pos.y, lowest);
}

#[test]
fn legs_are_finished_before_the_order_climbs() {
    // Two 1x1 legs, 3 high, under a 1x4 bar: the second leg can only be
    // reached from the bar, and is built down right after it, before the
    // tower above the bar.
    let mut bricks = vec![
        Brick::wildcard([0, 3, 0], [4, 1, 1]),
        Brick::wildcard([0, 4, 0], [1, 1, 1]),
        Brick::wildcard([0, 5, 0], [1, 1, 1]),
    ];
    for y in 0..3 {
        bricks.push(Brick::wildcard([0, y, 0], [1, 1, 1]));
        bricks.push(Brick::wildcard([3, y, 0], [1, 1, 1]));
    }
    let layout = Layout {
        dims: UVec3::new(4, 6, 1),
        bricks,
    }
    .sorted();
    let components = brick_components(&layout);
    let order = build_order(&layout, &components);
    let ys: Vec<(i32, i32)> = order
        .iter()
        .map(|&i| (layout.bricks[i].pos.x, layout.bricks[i].pos.y))
        .collect();
    assert_eq!(
        ys,
        vec![
            (0, 0),
            (0, 1),
            (0, 2),
            (0, 3),
            (3, 2),
            (3, 1),
            (3, 0),
            (0, 4),
            (0, 5)
        ]
    );
    let steps = group_steps(&layout, &components, &order, 8);
    assert!(
        steps
            .iter()
            .all(|s| s.bricks.iter().all(|&i| layout.bricks[i].pos.y == s.layer))
    );
}

#[test]
fn steps_hold_at_most_the_configured_bricks_of_one_layer() {
    let mut app = run(asset("sphere.obj"), settings(16, 1, &[]));
    let layout = layout(&mut app);
    let p = plan(
        layout.clone(),
        &library(),
        &Settings::embedded_default().palette,
        3,
    );
    let mut seen = 0;
    for s in &p.steps {
        assert!(!s.bricks.is_empty() && s.bricks.len() <= 3);
        assert!(s.bricks.iter().all(|&i| layout.bricks[i].pos.y == s.layer));
        seen += s.bricks.len();
    }
    assert_eq!(seen, layout.bricks.len());
}

#[test]
fn parts_list_and_wanted_list_add_up() {
    let mut app = run(asset("sphere.obj"), settings(16, 1, &[]));
    let layout = layout(&mut app);
    let parts = part_counts(
        &layout,
        &library(),
        &Settings::embedded_default().palette,
        71,
    );
    let csv = to_csv(&parts);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("part,name,color,ldraw_color,bricklink_color,quantity")
    );
    let total: u32 = lines
        .map(|l| l.rsplit(',').next().unwrap().parse::<u32>().unwrap())
        .sum();
    assert_eq!(total as usize, layout.bricks.len());
    let xml = to_bricklink_xml(&parts);
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "INVENTORY");
    let mut qty = 0;
    for item in root.children().filter(|n| n.is_element()) {
        assert_eq!(item.tag_name().name(), "ITEM");
        let field = |name: &str| {
            item.children()
                .find(|c| c.has_tag_name(name))
                .and_then(|c| c.text())
                .unwrap()
        };
        assert_eq!(field("ITEMTYPE"), "P");
        assert!(library().types.iter().any(|t| t.part == field("ITEMID")));
        assert_eq!(field("COLOR"), "86", "LDraw 71 is BrickLink 86");
        qty += field("MINQTY").parse::<usize>().unwrap();
    }
    assert_eq!(qty, layout.bricks.len());
}
