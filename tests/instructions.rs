//! Build order, LDraw, parts list and wanted list.

mod common;

use common::*;
use glam::{IVec3, UVec3};
use legolizer::brick::{Brick, BrickColor, Layout};
use legolizer::config::{BrickLibrary, Settings};
use legolizer::connectivity::brick_components;
use legolizer::instruct::booklet::{OUTLINE, Projection, make_booklet, to_html};
use legolizer::instruct::ldraw::{LdrawDoc, to_ldraw, to_mpd};
use legolizer::instruct::parts::{part_counts, to_bricklink_xml, to_csv};
use legolizer::instruct::{BuildPlan, TableWeights, build_order, plan, tipping_steps};
use legolizer::stability::bodies_of;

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
    to_ldraw(&doc, layout, &plan.order.steps, &library())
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
    assert_eq!(text.matches("0 STEP").count(), p.order.steps.len() - 1);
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

/// Walks the flat steps as a person builds them (each step of one layer
/// or of two adjacent ones): after each step, the
/// assembly it builds (with the subassemblies it has attached, each
/// finished before) is one piece, but for feet: a step of bricks on the
/// table may leave it in pieces when the next step of the same assembly
/// stands on them. Returns the bricks each step placed under a brick of its
/// assembly that was already there.
fn walk_steps(layout: &Layout, p: &BuildPlan) -> Vec<usize> {
    let mut built: Vec<Vec<usize>> = vec![Vec::new(); p.order.assemblies.len()];
    let mut under = Vec::new();
    let mut seen = vec![0; layout.bricks.len()];
    let table = layout.bricks.iter().map(|b| b.pos.y).min().unwrap_or(0);
    for (s, step) in p.order.steps.iter().enumerate() {
        let a = step.assembly;
        assert!(!step.bricks.is_empty(), "step {s} is empty");
        for &i in &step.bricks {
            seen[i] += 1;
            let b = layout.bricks[i];
            assert!(
                (step.layer..=step.top_layer).contains(&b.pos.y)
                    && step.top_layer - step.layer <= 1,
                "step {s} spans more than two adjacent layers"
            );
            let covered = built[a].iter().any(|&j| {
                let o = layout.bricks[j];
                o.pos.y == b.end().y
                    && o.pos.x < b.end().x
                    && b.pos.x < o.end().x
                    && o.pos.z < b.end().z
                    && b.pos.z < o.end().z
            });
            if covered {
                under.push(i);
            }
        }
        built[a].extend(&step.bricks);
        for &sub in &step.attaches {
            assert_eq!(p.order.assemblies[sub].attached_to, Some((a, s)));
            assert!(
                p.order.assemblies[sub].steps.iter().all(|&t| t < s),
                "subassembly {sub} is finished before step {s} attaches it"
            );
            let sub_bricks = std::mem::take(&mut built[sub]);
            assert!(!sub_bricks.is_empty());
            built[a].extend(sub_bricks);
        }
        let prefix = Layout {
            dims: layout.dims,
            bricks: built[a].iter().map(|&i| layout.bricks[i]).collect(),
        };
        let feet = step.bricks.iter().all(|&i| layout.bricks[i].pos.y == table)
            && p.order
                .steps
                .get(s + 1)
                .is_some_and(|next| next.assembly == a);
        assert!(
            brick_components(&prefix).count() == 1 || feet,
            "assembly {a} falls apart after step {s}"
        );
    }
    assert!(seen.iter().all(|&n| n == 1), "every brick placed once");
    under
}

/// Whether any brick of `layout` holds `b` from beneath.
fn rests_on_something(layout: &Layout, b: &Brick) -> bool {
    layout.bricks.iter().any(|o| {
        o.end().y == b.pos.y
            && o.pos.x < b.end().x
            && b.pos.x < o.end().x
            && o.pos.z < b.end().z
            && b.pos.z < o.end().z
    })
}

fn default_plan(layout: &Layout, per_step: usize) -> BuildPlan {
    plan(
        layout.clone(),
        &library(),
        &Settings::embedded_default().palette,
        per_step,
    )
}

#[test]
fn every_prefix_of_the_build_order_is_connected() {
    let mut app = run(asset("heart.obj"), settings(16, 2, &[]));
    let layout = layout(&mut app);
    assert_eq!(
        brick_components(&layout).count(),
        1,
        "the refined heart is one piece"
    );
    let p = default_plan(&layout, 6);
    let under = walk_steps(&layout, &p);
    let mut counted = p.order.placed_below.clone();
    counted.sort_unstable();
    let mut found = under;
    found.sort_unstable();
    assert_eq!(found, counted, "placed-below bricks are the ones reported");
    // Bottom-up: it starts on the lowest layer.
    assert_eq!(p.order.steps[0].layer, 0);
}

#[test]
fn a_second_leg_is_a_subassembly_built_up_from_the_table() {
    // Two 1x1 legs, 3 high, under a 1x4 bar, a 1x1 tower on its left end:
    // the left leg and the bar are the main model; the right leg is built
    // up on its own and attached with the bar.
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
    let p = build_order(&layout, 6, None);
    let at = |s: &legolizer::instruct::Step| -> Vec<(i32, i32)> {
        s.bricks
            .iter()
            .map(|&i| (layout.bricks[i].pos.x, layout.bricks[i].pos.y))
            .collect()
    };
    let steps: Vec<(usize, Vec<(i32, i32)>, Vec<usize>)> = p
        .steps
        .iter()
        .map(|s| (s.assembly, at(s), s.attaches.clone()))
        .collect();
    // A step takes in the next layer's bricks while it has room, within
    // two adjacent layers: each leg in two steps.
    assert_eq!(
        steps,
        vec![
            (0, vec![(0, 0), (0, 1)], vec![]),
            (0, vec![(0, 2)], vec![]),
            (1, vec![(3, 0), (3, 1)], vec![]),
            (1, vec![(3, 2)], vec![]),
            (0, vec![(0, 3), (0, 4)], vec![1]),
            (0, vec![(0, 5)], vec![]),
        ]
    );
    assert_eq!(p.assemblies[1].attached_to, Some((0, 4)));
    // One brick a step: a step a layer.
    let one = build_order(&layout, 1, None);
    assert_eq!(one.steps.len(), 9);
    assert!(one.steps.iter().all(|s| s.bricks.len() == 1));
    assert_eq!(one.assemblies[1].attached_to, Some((0, 6)));
    assert!(p.placed_below.is_empty());
}

#[test]
fn a_foot_goes_down_on_the_table_before_the_brick_standing_on_it() {
    // A 1x3 bar on two 1x1 feet at its ends. Built as one piece from the
    // left foot, the bar would go on second and tip over that foot: the
    // centre of mass of foot and bar is at x = (0.43 g × 0.5 + 1.19 g × 1.5)
    // / 1.62 g = 1.23, past the foot's edge at 1. So the right foot goes
    // down first, and nothing tips.
    let layout = Layout {
        dims: UVec3::new(3, 2, 1),
        bricks: vec![
            Brick::wildcard([0, 0, 0], [1, 1, 1]),
            Brick::wildcard([2, 0, 0], [1, 1, 1]),
            Brick::wildcard([0, 1, 0], [3, 1, 1]),
        ],
    }
    .sorted();
    let p = build_order(&layout, 6, None);
    let steps: Vec<Vec<IVec3>> = p
        .steps
        .iter()
        .map(|s| s.bricks.iter().map(|&i| layout.bricks[i].pos).collect())
        .collect();
    // The feet, then the bar: one step of three bricks.
    assert_eq!(
        steps,
        vec![vec![
            IVec3::new(0, 0, 0),
            IVec3::new(2, 0, 0),
            IVec3::new(0, 1, 0)
        ]]
    );
    assert_eq!((p.steps[0].layer, p.steps[0].top_layer), (0, 1));
    assert!(p.placed_below.is_empty());
    let s = Settings::embedded_default();
    assert!(tipping_steps(&layout, &p, &s.library, &s.physics).is_empty());
    // A brick a step: foot, foot, bar, and nothing tips; the order the
    // connected prefixes alone would give, foot, bar, foot: the bar tips.
    let mut one_piece_first = build_order(&layout, 1, None);
    assert_eq!(one_piece_first.steps.len(), 3);
    assert!(tipping_steps(&layout, &one_piece_first, &s.library, &s.physics).is_empty());
    one_piece_first.steps.swap(1, 2);
    assert_eq!(
        tipping_steps(&layout, &one_piece_first, &s.library, &s.physics),
        vec![1]
    );
}

#[test]
fn a_brick_that_leans_out_waits_for_the_one_that_balances_it() {
    // A 2x2 foot (1.15 g, x 3 to 5) and, on it, a 1x4 leaning left
    // (1.57 g, centre x 2), a 1x2 leaning right (0.81 g, centre x 5) and
    // a 1x4 further right (1.57 g, centre x 6), one brick a step. In the
    // sweep's order the left 1x4 goes first, and foot and 1x4 have their
    // centre of mass at x = (1.15 × 4 + 1.57 × 2) / 2.72 = 2.85, off the
    // foot. With the weights the 1x2 goes first (centre 4.41), then the
    // left 1x4 (3.34), then the right one (4.16): nothing tips.
    let layout = Layout {
        dims: UVec3::new(8, 2, 2),
        bricks: vec![
            Brick::wildcard([3, 0, 0], [2, 1, 2]),
            Brick::wildcard([0, 1, 0], [4, 1, 1]),
            Brick::wildcard([4, 1, 0], [2, 1, 1]),
            Brick::wildcard([4, 1, 1], [4, 1, 1]),
        ],
    }
    .sorted();
    let s = Settings::embedded_default();
    let bodies = bodies_of(&layout, &s.library, &s.physics);
    let weights = TableWeights {
        bodies: &bodies,
        plate_height: s.physics.plate_height(),
    };
    let placed = |p: &legolizer::instruct::BuildOrder| -> Vec<[i32; 3]> {
        p.steps
            .iter()
            .map(|s| layout.bricks[s.bricks[0]].pos.to_array())
            .collect()
    };
    let swept = build_order(&layout, 1, None);
    assert_eq!(
        placed(&swept),
        vec![[3, 0, 0], [0, 1, 0], [4, 1, 0], [4, 1, 1]]
    );
    assert_eq!(
        tipping_steps(&layout, &swept, &s.library, &s.physics),
        vec![1]
    );
    let balanced = build_order(&layout, 1, Some(weights));
    assert_eq!(
        placed(&balanced),
        vec![[3, 0, 0], [4, 1, 0], [0, 1, 0], [4, 1, 1]]
    );
    assert!(tipping_steps(&layout, &balanced, &s.library, &s.physics).is_empty());
}

#[test]
fn a_brick_with_nothing_under_it_goes_in_after_the_brick_holding_it() {
    // A 1x4 bar on a post two high; a 1x1 hangs under the bar's far end,
    // one layer above the table.
    let layout = Layout {
        dims: UVec3::new(4, 3, 1),
        bricks: vec![
            Brick::wildcard([0, 0, 0], [1, 1, 1]),
            Brick::wildcard([0, 1, 0], [1, 1, 1]),
            Brick::wildcard([3, 1, 0], [1, 1, 1]),
            Brick::wildcard([0, 2, 0], [4, 1, 1]),
        ],
    }
    .sorted();
    let p = build_order(&layout, 6, None);
    let order: Vec<IVec3> = p.bricks().iter().map(|&i| layout.bricks[i].pos).collect();
    assert_eq!(
        order,
        vec![
            IVec3::new(0, 0, 0),
            IVec3::new(0, 1, 0),
            IVec3::new(0, 2, 0),
            IVec3::new(3, 1, 0)
        ]
    );
    let hanging = layout
        .bricks
        .iter()
        .position(|b| b.pos == IVec3::new(3, 1, 0))
        .unwrap();
    assert_eq!(p.placed_below, vec![hanging]);
    assert_eq!(
        p.steps.last().map(|s| s.bricks.clone()),
        Some(vec![hanging]),
        "the hanging brick is a step of its own"
    );
}

#[test]
fn the_stick_figure_is_built_upward() {
    let mut app = run(asset("stick-figure.obj"), settings(24, 1, &[]));
    let layout = layout(&mut app);
    let p = default_plan(&layout, 6);
    let under = walk_steps(&layout, &p);
    // Outside subassemblies, a brick goes in under one already there only
    // when nothing could hold it from beneath.
    for &i in &under {
        assert!(
            !rests_on_something(&layout, &layout.bricks[i]),
            "brick {:?} is built downward",
            layout.bricks[i]
        );
    }
    let mut counted = p.order.placed_below.clone();
    counted.sort_unstable();
    let mut found = under;
    found.sort_unstable();
    assert_eq!(found, counted);
    // Both legs start on the table: one in the main model, the other a
    // subassembly.
    assert!(p.order.assemblies.iter().any(|a| a.attached_to.is_some()));
    assert!(p.order.steps.iter().all(|s| s.bricks.len() <= 6));
}

#[test]
fn steps_hold_at_most_the_configured_bricks_of_two_adjacent_layers() {
    let mut app = run(asset("sphere.obj"), settings(16, 1, &[]));
    let layout = layout(&mut app);
    let p = plan(
        layout.clone(),
        &library(),
        &Settings::embedded_default().palette,
        3,
    );
    let mut seen = 0;
    for s in &p.order.steps {
        assert!(!s.bricks.is_empty() && s.bricks.len() <= 3);
        assert!(s.top_layer - s.layer <= 1);
        assert!(
            s.bricks
                .iter()
                .all(|&i| (s.layer..=s.top_layer).contains(&layout.bricks[i].pos.y))
        );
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

/// The type-1 part lines a multi-part LDraw file places, its submodels
/// expanded: each reference's rotation and offset applied to the lines of
/// the file it names, colour 16 taking the reference's colour. Lines come
/// back as (colour, position, rotation, part).
fn expand_mpd(text: &str) -> Vec<(u16, [i64; 3], [i64; 9], String)> {
    let mut files: Vec<(String, Vec<&str>)> = Vec::new();
    for line in text.lines() {
        if let Some(name) = line.strip_prefix("0 FILE ") {
            files.push((name.trim().to_lowercase(), Vec::new()));
        } else if let Some((_, lines)) = files.last_mut() {
            lines.push(line);
        }
    }
    assert!(!files.is_empty(), "an MPD starts with 0 FILE");
    fn walk(
        files: &[(String, Vec<&str>)],
        name: &str,
        color: u16,
        at: [i64; 3],
        rot: [i64; 9],
        depth: usize,
        out: &mut Vec<(u16, [i64; 3], [i64; 9], String)>,
    ) {
        assert!(depth < 16, "submodels nest in a cycle");
        let (_, lines) = files
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no 0 FILE {name}"));
        for l in lines.iter().filter(|l| l.starts_with("1 ")) {
            let w: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(w.len(), 15, "type-1 line: {l}");
            let c: u16 = w[1].parse().unwrap();
            let c = if c == 16 { color } else { c };
            let n: Vec<i64> = w[2..14].iter().map(|v| v.parse().unwrap()).collect();
            let p = [n[0], n[1], n[2]];
            let m: [i64; 9] = n[3..12].try_into().unwrap();
            // Parent rotation times child position, plus the parent's offset.
            let pos: [i64; 3] =
                std::array::from_fn(|r| at[r] + (0..3).map(|k| rot[3 * r + k] * p[k]).sum::<i64>());
            let m2: [i64; 9] = std::array::from_fn(|i| {
                let (r, c) = (i / 3, i % 3);
                (0..3).map(|k| rot[3 * r + k] * m[3 * k + c]).sum()
            });
            let file = w[14].to_lowercase();
            if file.ends_with(".dat") {
                out.push((c, pos, m2, file));
            } else {
                walk(files, &file, c, pos, m2, depth + 1, out);
            }
        }
    }
    let mut out = Vec::new();
    let main = files[0].0.clone();
    walk(
        &files,
        &main,
        16,
        [0; 3],
        [1, 0, 0, 0, 1, 0, 0, 0, 1],
        0,
        &mut out,
    );
    out
}

#[test]
fn the_mpd_places_the_same_bricks_as_the_flat_file() {
    let mut app = run(asset("stick-figure.obj"), settings(24, 1, &[]));
    let layout = layout(&mut app);
    let p = default_plan(&layout, 6);
    assert!(p.order.subassemblies() > 0, "the figure has a subassembly");
    let doc = LdrawDoc {
        title: "test",
        file_name: "test.mpd",
        author: "tests",
        notes: &[],
        default_color: 71,
    };
    let mpd = to_mpd(&doc, &layout, &p.order, &library());
    // One file for the model and one a subassembly.
    assert_eq!(
        mpd.matches("0 FILE ").count(),
        p.order.assemblies.len(),
        "{mpd}"
    );
    let mut from_mpd = expand_mpd(&mpd);
    let mut flat = expand_mpd(&format!("0 FILE flat.ldr\n{}", write(&layout, &p)));
    assert_eq!(flat.len(), layout.bricks.len());
    from_mpd.sort();
    flat.sort();
    assert_eq!(from_mpd, flat);
}

/// The pixels of a PNG, decoded by the image crate.
fn pixels(png: &[u8]) -> image::RgbaImage {
    image::load_from_memory_with_format(png, image::ImageFormat::Png)
        .expect("a PNG")
        .to_rgba8()
}

/// The corners, on screen, of a brick's box with its studs, by the
/// projection's documented formula (computed here, not by the crate).
fn screen_corners(b: &Brick, proj: &Projection) -> Vec<(f32, f32)> {
    let d = proj.dims.as_vec3();
    let turn = |p: glam::Vec3| match proj.view {
        0 => p,
        1 => glam::Vec3::new(d.z - p.z, p.y, p.x),
        2 => glam::Vec3::new(d.x - p.x, p.y, d.z - p.z),
        _ => glam::Vec3::new(p.z, p.y, d.x - p.x),
    };
    let lo = b.pos.as_vec3();
    // Studs stand 1.7 mm on 8 mm studs; a layer is `proj.layer` studs.
    let hi = b.end().as_vec3() + glam::Vec3::new(0.0, 1.7 / 8.0 / proj.layer, 0.0);
    let mut out = Vec::new();
    for k in 0..8 {
        let c = glam::Vec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        );
        let t = turn(c);
        let x = (t.x - t.z) * 30f32.to_radians().cos();
        let y = (t.x + t.z) * 0.5 - t.y * proj.layer * (2.0f32 / 3.0).sqrt();
        out.push((
            proj.origin.x + proj.scale * x,
            proj.origin.y + proj.scale * y,
        ));
    }
    out
}

/// Whether (x, y) lies in the convex hull of `points`, within `slack`
/// pixels.
fn in_hull(points: &[(f32, f32)], x: f32, y: f32, slack: f32) -> bool {
    // The hull of a box's projection is the convex polygon of its corners:
    // the point is inside when no direction separates it from them.
    (0..72).all(|k| {
        let a = (k as f32 * 5.0).to_radians();
        let (dx, dy) = (a.cos(), a.sin());
        let most = points
            .iter()
            .map(|&(px, py)| px * dx + py * dy)
            .fold(f32::MIN, f32::max);
        x * dx + y * dy <= most + slack
    })
}

#[test]
fn the_booklet_has_a_picture_a_step_outlining_its_new_bricks() {
    let mut app = run(asset("figure.obj"), settings(24, 1, &[]));
    let layout = layout(&mut app);
    let s = Settings::embedded_default();
    let p = default_plan(&layout, 6);
    let booklet = make_booklet(&p, &library(), &s.full_palette, 71, "figure").expect("a booklet");
    assert_eq!(booklet.pages.len(), p.order.steps.len());
    let html = to_html(&booklet);
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert_eq!(
        html.matches("<img class=\"model\"").count(),
        p.order.steps.len() + 1,
        "the cover and one picture a step"
    );
    assert_eq!(
        html.matches("class=\"page step\"").count(),
        p.order.steps.len()
    );
    assert!(html.contains("page-break-after: always"));
    // Every part of the model is on the cover with its count.
    let total: usize = booklet.parts.iter().map(|(_, n)| n).sum();
    assert_eq!(total, layout.bricks.len());
    for page in &booklet.pages {
        let step = &p.order.steps[page.step];
        assert!(step.bricks.iter().all(|i| page.new_bricks.contains(i)));
        let counted: usize = page.parts.iter().map(|(_, n)| n).sum();
        assert_eq!(counted, step.bricks.len());
        let img = pixels(&page.picture.png);
        assert_eq!(
            (img.width(), img.height()),
            (page.picture.width, page.picture.height)
        );
        let hulls: Vec<Vec<(f32, f32)>> = page
            .new_bricks
            .iter()
            .map(|&i| screen_corners(&layout.bricks[i], &page.picture.projection))
            .collect();
        let mut lit = 0;
        for (x, y, px) in img.enumerate_pixels() {
            if px.0[..3] == OUTLINE {
                lit += 1;
                let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                assert!(
                    hulls.iter().any(|h| in_hull(h, cx, cy, 1.5)),
                    "step {}: outline pixel ({x}, {y}) is not on a new brick",
                    page.step
                );
            }
        }
        assert!(lit > 0, "step {} outlines nothing", page.step);
    }
}

#[test]
fn thin_limbs_still_get_steps_of_a_handful_of_bricks() {
    // The stick figure at 32 (294 bricks): its legs and arms are a brick
    // or two a layer, so steps of one layer held a median of 2; a step
    // that takes in the next layer's bricks holds 4 or more.
    let mut app = run(asset("stick-figure.obj"), settings(32, 1, &[]));
    let layout = layout(&mut app);
    assert!(layout.bricks.len() > 150, "{}", layout.bricks.len());
    let p = default_plan(&layout, 6);
    let sizes = p.order.step_sizes();
    assert!(sizes.median >= 4, "{sizes:?}");
    assert!(sizes.max <= 6, "{sizes:?}");
    // Every step within two adjacent layers and joined to what is built.
    walk_steps(&layout, &p);
    assert_eq!(p.order.steps[0].layer, 0, "it starts on the table");
}

#[test]
fn the_cover_shows_the_side_with_the_face_whichever_side_it_is() {
    // A white block of 1x1 bricks, 6 wide, 4 high, 6 deep, with a face (a
    // red and black checker, two eyes and a mouth's worth) on one of its
    // four sides. A fixed corner view shows two of the four sides; the
    // cover must show the face on every one.
    const RED: [u8; 3] = [180, 0, 0];
    let side_cells = |side: usize, a: i32, y: i32| -> IVec3 {
        match side {
            0 => IVec3::new(a, y, 0),
            1 => IVec3::new(5, y, a),
            2 => IVec3::new(a, y, 5),
            _ => IVec3::new(0, y, a),
        }
    };
    for side in 0..4 {
        let mut face = std::collections::HashMap::new();
        for a in 1..5 {
            for y in 1..3 {
                face.insert(side_cells(side, a, y), if (a + y) % 2 == 0 { 4 } else { 0 });
            }
        }
        let mut bricks = Vec::new();
        for x in 0..6 {
            for y in 0..4 {
                for z in 0..6 {
                    let c = IVec3::new(x, y, z);
                    let color = face.get(&c).copied().unwrap_or(15);
                    bricks.push(Brick::unit(c, BrickColor::Ldraw(color)));
                }
            }
        }
        let layout = Layout {
            dims: UVec3::new(6, 4, 6),
            bricks,
        }
        .sorted();
        let s = Settings::embedded_default();
        let p = default_plan(&layout, 6);
        let booklet =
            make_booklet(&p, &library(), &s.full_palette, 71, "block").expect("a booklet");
        let cover = pixels(&booklet.cover.png);
        // The face's red, lit or shaded, is a pixel with far more red than
        // green: none of the white block's.
        let red = cover
            .pixels()
            .filter(|p| p.0[3] > 0 && p.0[0] > 60 && u32::from(p.0[0]) > 3 * u32::from(p.0[1]))
            .count();
        assert!(red > 50, "side {side}: {red} red pixels on the cover");
        assert!(s.full_palette.get(4).is_some_and(|c| c.rgb == RED));
    }
}
