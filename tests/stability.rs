//! The force model against the lever rule, worked out by hand with the
//! masses of config/stability/stablelego.ron, and the models `analyze`
//! reads.

mod common;

use glam::IVec3;
use legolizer::brick::{Brick, Layout, TypeCounts};
use legolizer::config::{Physics, Settings, Support};
use legolizer::stability::ldraw_model::{heat_code, heat_color, heatmap_ldraw, read_model};
use legolizer::stability::{Analysis, Body, Exactness, analyze};
use legolizer::stability::{
    Repair, RepairInput, RoundOutcome, StabilityReport, analyze_index, repair_round,
};
use std::path::Path;

const BRICK: i32 = 3;

/// A brick `len` studs along x and `wide` along z at layer `layer`.
fn brick(x: i32, layer: i32, z: i32, len: i32, wide: i32, grams: f64) -> Body {
    Body {
        min: IVec3::new(x, layer * BRICK, z),
        size: IVec3::new(len, BRICK, wide),
        grams,
    }
}

/// The optimum's analysis, after checking the certificate against it:
/// the same verdict, and where it stands, a bound no less than the
/// optimum.
fn run(bodies: &[Body], support: Support) -> Analysis {
    let physics = Physics::stablelego();
    let exact = analyze(bodies, support, &physics, Exactness::Optimum).expect("the solver answers");
    let bound = analyze(bodies, support, &physics, Exactness::Bound).expect("the solver answers");
    assert_eq!(exact.exactness, Exactness::Optimum);
    assert_eq!(bound.stands, exact.stands, "{bound:?}\n{exact:?}");
    if let (Some(b), Some(o)) = (bound.max_utilisation, exact.max_utilisation) {
        assert!(b >= o - 1e-5, "a bound of {b} under the optimum {o}");
    }
    // A model that does not stand gets the optimum's verdict; where parts
    // cannot be held, the rest's shares may be a certificate's.
    if !exact.stands && exact.unheld.is_empty() {
        assert_eq!(bound, exact);
    }
    assert_eq!(bound.unheld, exact.unheld);
    exact
}

// Masses, grams (StableLego's).
const M2X2: f64 = 1.15;
const M1X2: f64 = 0.81;
const M1X4: f64 = 1.57;
const M1X6: f64 = 2.28;
const M1X8: f64 = 3.03;

/// Two 2x2 bricks on x 0..2 and a 1x8 arm on top from `arm_x`.
fn tower_with_arm(arm_x: i32) -> Vec<Body> {
    vec![
        brick(0, 0, 0, 2, 2, M2X2),
        brick(0, 1, 0, 2, 2, M2X2),
        brick(arm_x, 2, 0, 8, 1, M1X8),
    ]
}

#[test]
fn a_tower_with_a_long_arm_tips_over_on_a_table() {
    // Centre of mass along x: (2 · 1.15 · 1 + 3.03 · 4) / (2.3 + 3.03)
    // = 14.42 / 5.33 = 2.705, past the tower's edge at x = 2.
    let a = run(&tower_with_arm(0), Support::Table);
    assert!(!a.stands);
    assert_eq!(a.pieces, 1);
    assert!(a.max_utilisation.is_none());
    assert_eq!(a.unheld.len(), 1, "{:?}", a.unheld);
    let why = &a.unheld[0].why;
    assert!(why.contains("tips over"), "{why}");
    assert!(why.contains("(x 2.7, z"), "{why}");
    // On a baseplate the knobs of the foot hold it down.
    assert!(run(&tower_with_arm(0), Support::Baseplate).stands);
}

#[test]
fn the_same_arm_balanced_on_both_sides_stands() {
    // The arm from x = −3 to 5 has its centre at x = 1, over the tower's
    // middle: it rests on the knobs' points and pulls on none.
    let a = run(&tower_with_arm(-3), Support::Table);
    assert!(a.stands, "{:?}", a.unheld);
    assert!(a.max_utilisation.unwrap() < 1e-3, "{:?}", a.max_utilisation);
}

/// A 1x6 foot on x 0..6 and `steps` 1x4 bricks above, brick k on
/// x k+2..k+6: each steps one stud further out and keeps three studs on
/// the one below.
fn stair(steps: i32) -> Vec<Body> {
    let mut bodies = vec![brick(0, 0, 0, 6, 1, M1X6)];
    bodies.extend((1..=steps).map(|k| brick(k + 2, k, 0, 4, 1, M1X4)));
    bodies
}

#[test]
fn a_stair_stands_four_steps_high_and_tips_at_the_fifth() {
    // The table holds the foot over x 0..6. Centre of mass along x, from
    // the foot's 2.28 g at 3 and each step's 1.57 g at k + 4:
    //   4 steps: (6.84 + 1.57 · (5 + 6 + 7 + 8)) / 8.56 = 47.66 / 8.56 = 5.568 < 6
    //   5 steps: (6.84 + 1.57 · 35) / 10.13 = 61.79 / 10.13 = 6.100 > 6
    for steps in 1..=4 {
        let a = run(&stair(steps), Support::Table);
        assert!(a.stands, "{steps} steps: {:?}", a.unheld);
    }
    for steps in 5..=6 {
        let a = run(&stair(steps), Support::Table);
        assert!(!a.stands, "{steps} steps stand");
        assert!(a.unheld[0].why.contains("tips over"));
    }
    let a = run(&stair(5), Support::Table);
    assert!(
        a.unheld[0].why.contains("(x 6.1, z 0.5)"),
        "{}",
        a.unheld[0].why
    );
}

/// On a baseplate: a 2x2 foot, a 1x8 beam held by one of its knobs (the
/// beam on x 1..9 over the foot's stud x 1, z 0) and `load` 1x2 bricks
/// stacked on the beam's far end (x 7..9).
fn one_stud_cantilever(load: i32) -> Vec<Body> {
    let mut bodies = vec![brick(0, 0, 0, 2, 2, M2X2), brick(1, 1, 0, 8, 1, M1X8)];
    bodies.extend((0..load).map(|k| brick(7, 2 + k, 0, 2, 1, M1X2)));
    bodies
}

/// The share of a contact point's clutch the cantilever needs, by hand:
/// the beam tips about the knob's outer contact point (x 1.75); the three
/// others pull, at x 1.25 (half a stud back) and at x 1.5 either side (a
/// quarter), so at most `f` each they hold a moment of f · (0.5 + 0.25 +
/// 0.25) = f: the share is the moment about the pivot over the 100 g a
/// point holds.
fn cantilever_share(load: i32) -> f64 {
    let moment = M1X8 * (5.0 - 1.75) + load as f64 * M1X2 * (8.0 - 1.75);
    moment / 100.0
}

#[test]
fn a_one_stud_joint_holds_a_small_load_and_fails_a_large_one() {
    for (load, holds) in [(0, true), (17, true), (19, false)] {
        let a = run(&one_stud_cantilever(load), Support::Baseplate);
        let share = a.max_utilisation.expect("equilibrium exists");
        let expected = cantilever_share(load);
        assert!(
            (share - expected).abs() < 2e-3,
            "load {load}: {share} vs {expected}"
        );
        assert_eq!(a.stands, holds, "load {load}: {share}");
        // The most used joint is the beam's one stud on the foot.
        let worst = &a.joints[0];
        assert_eq!((worst.lower, worst.upper, worst.knobs), (Some(0), 1, 1));
        assert_eq!(worst.at, [1, 3, 0]);
        assert!((a.utilisation[1] - expected).abs() < 2e-3);
    }
    // 17 bricks: (9.8475 + 17 · 5.0625) / 100 = 0.959; 19: 1.060.
    assert!((cantilever_share(17) - 0.959).abs() < 1e-3);
    assert!((cantilever_share(19) - 1.060).abs() < 1e-3);
}

#[test]
fn a_brick_beside_the_rest_with_nothing_below_is_named() {
    // A 1x2 pressed only against the side of a 2x2.
    let bodies = [brick(0, 0, 0, 2, 2, M2X2), brick(2, 1, 0, 2, 1, M1X2)];
    let a = run(&bodies, Support::Table);
    assert!(!a.stands);
    assert_eq!(a.pieces, 2);
    assert_eq!(a.unheld[0].bodies, [1]);
    assert!(a.unheld[0].why.contains("nothing is below it"));
    // The rest is analysed on its own: the 2x2 rests on the table.
    assert_eq!(a.max_utilisation, Some(0.0));
    // With the one-stud cantilever beside it on a baseplate, the rest's
    // share is the cantilever's.
    let mut bodies = one_stud_cantilever(17);
    bodies.push(brick(9, 1, 0, 2, 1, M1X2));
    let a = run(&bodies, Support::Baseplate);
    assert!(!a.stands);
    assert_eq!(a.unheld.len(), 1);
    assert_eq!(a.unheld[0].piece, [bodies.len() - 1]);
    let share = a.max_utilisation.unwrap();
    assert!((share - cantilever_share(17)).abs() < 2e-3, "{share}");
    assert!((a.utilisation[1] - share).abs() < 1e-9);
}

#[test]
fn random_stacks_on_a_baseplate_stand_when_nothing_is_loaded_much() {
    // A column of 2x4 bricks alternating their direction: every knob
    // presses, none pulls, on a table or a baseplate.
    let mut bodies = Vec::new();
    for k in 0..8 {
        bodies.push(if k % 2 == 0 {
            brick(0, k, 1, 4, 2, 2.16)
        } else {
            Body {
                min: IVec3::new(1, k * BRICK, 0),
                size: IVec3::new(2, BRICK, 4),
                grams: 2.16,
            }
        });
    }
    for support in [Support::Table, Support::Baseplate] {
        let a = run(&bodies, support);
        assert!(a.stands);
        assert!(a.max_utilisation.unwrap() < 1e-3);
    }
}

/// StableLego's stairs (their test_lego/stair_19.json): 2x4 bricks on a
/// baseplate, each two studs further out along its length than the one
/// below.
fn stablelego_stair(bricks: i32) -> Vec<Body> {
    (0..bricks)
        .map(|k| brick(2 * k, k, 0, 4, 2, 2.16))
        .collect()
}

#[test]
fn stablelegos_stairs_stand_at_19_and_collapse_at_20_as_they_published() {
    // The joint of the first and second brick carries the most: the 18
    // (19) bricks above, 2.16 g each, centred at x 2 · 9.5 + 2 = 21 (22),
    // about the outer contact point at x 3.625. Its four knobs' points
    // hold at most T · (2 · (1.375 + 1 + 1) + 2 · 0.375) = 7.5 T =
    // 750 g·stud: 38.88 · 17.375 = 675.5 (0.90 T) holds, 41.04 · 18.375 =
    // 754.1 (1.005 T) does not.
    let a = run(&stablelego_stair(19), Support::Baseplate);
    assert!(a.stands, "{:?}", a.max_utilisation);
    assert!((a.max_utilisation.unwrap() - 675.5 / 750.0).abs() < 5e-3);
    let a = run(&stablelego_stair(20), Support::Baseplate);
    assert!(!a.stands);
    assert!((a.max_utilisation.unwrap() - 754.1 / 750.0).abs() < 5e-3);
    assert_eq!(a.joints[0].lower, Some(0));
}

/// StableLego's sticks (their test_lego/stick_*.json) on a baseplate: a
/// 1x8 foot, a 1x4 on its last two studs, a 1x4 two studs further, then a
/// horizontal stick of 1x8 and 1x6 bricks alternating between layers 2
/// and 3, overlapping two studs, out to x 48, with `loads` 1x4 bricks
/// stacked on its end (from layer 3 up); `propped`: a 1x2 beside the foot
/// under the first 1x4 (their "good" version).
fn stablelego_stick(loads: i32, propped: bool) -> Vec<Body> {
    let mut b = vec![
        brick(0, 0, 0, 8, 1, M1X8),
        brick(6, 1, 0, 4, 1, M1X4),
        brick(8, 2, 0, 4, 1, M1X4),
        brick(10, 3, 0, 8, 1, M1X8),
        brick(16, 2, 0, 8, 1, M1X8),
    ];
    for (k, x) in [22, 26, 30, 34, 38, 42].into_iter().enumerate() {
        b.push(brick(x, 3 - (k as i32 % 2), 0, 6, 1, M1X6));
    }
    b.extend((0..loads).map(|k| brick(44, 3 + k, 0, 4, 1, M1X4)));
    if propped {
        b.push(brick(8, 0, 0, 2, 1, M1X2));
    }
    b
}

#[test]
fn stablelegos_sticks_and_the_propped_stair_get_their_published_verdicts() {
    // Light (two loads) stands, heavy (three) collapses, heavy with the
    // prop stands; the stair of 20 with a 1x2 under its second brick
    // stands.
    for (name, bodies, stands) in [
        ("stick_light", stablelego_stick(2, false), true),
        ("stick_heavy", stablelego_stick(3, false), false),
        ("stick_heavy_good", stablelego_stick(3, true), true),
        (
            "stair_20_good",
            {
                let mut b = stablelego_stair(20);
                b.push(Body {
                    min: IVec3::new(4, 0, 0),
                    size: IVec3::new(1, BRICK, 2),
                    grams: M1X2,
                });
                b
            },
            true,
        ),
    ] {
        let a = run(&bodies, Support::Baseplate);
        assert_eq!(a.stands, stands, "{name}: {:?}", a.max_utilisation);
    }
}

fn settings() -> Settings {
    Settings::embedded_default()
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn ldraw_models_read_turned_bricks_plates_and_submodels() {
    let dir = tempfile::tempdir().unwrap();
    let s = settings();
    // A 1x4 along LDraw Z (turned), a 2x2 plate on its end and, in a
    // submodel moved up a brick, a 1x2 on the plate.
    let text = "0 FILE main.ldr\n\
        1 4 0 0 -40 0 0 1 0 1 0 -1 0 0 3010.dat\n\
        1 4 10 -8 -60 1 0 0 0 1 0 0 0 1 3022.dat\n\
        1 16 0 -8 0 1 0 0 0 1 0 0 0 1 sub.ldr\n\
        0 NOFILE\n\
        0 FILE sub.ldr\n\
        1 1 10 -24 -70 1 0 0 0 1 0 0 0 1 3004.dat\n";
    let p = write(dir.path(), "m.mpd", text);
    let m = read_model(&p, &s.library, &s.physics).unwrap();
    assert_eq!(m.parts, ["3010", "3022", "3004"]);
    // The turned 1x4 runs along z: LDraw z −80..0 is our z 0..4; its x
    // −10..10 LDU puts the grid lines at odd multiples of 10 LDU, so it
    // spans x −1..0 on the grid.
    assert_eq!(m.bodies[0].size, IVec3::new(1, 3, 4));
    assert_eq!((m.bodies[0].min.x, m.bodies[0].min.z), (-1, 0));
    // The plate: x −10..30 LDU, z −80..−40; the 1x2 z −80..−60.
    assert_eq!((m.bodies[1].min.x, m.bodies[1].min.z), (-1, 2));
    assert_eq!((m.bodies[2].min.x, m.bodies[2].min.z), (-1, 3));
    assert_eq!(m.bodies[1].size, IVec3::new(2, 1, 2));
    assert_eq!(m.bodies[2].size, IVec3::new(2, 3, 1));
    // The plate sits on the brick, the 1x2 on the plate.
    assert_eq!(m.bodies[1].min.y, m.bodies[0].max().y);
    assert_eq!(m.bodies[2].min.y, m.bodies[1].max().y);
}

#[test]
fn ldraw_models_that_cannot_be_analysed_say_where_and_why() {
    let dir = tempfile::tempdir().unwrap();
    let s = settings();
    let cases = [
        (
            "1 4 0 0 0 1 0 0 0 1 0 0 0 1 3062b.dat\n",
            ":1:",
            "not a basic brick",
        ),
        (
            "1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n1 4 0 0 0 1 0 0 0 0 -1 0 1 0 3001.dat\n",
            ":2:",
            "tilted",
        ),
        (
            "1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n1 4 5 -24 0 1 0 0 0 1 0 0 0 1 3001.dat\n",
            ":2:",
            "off the stud grid",
        ),
        (
            "1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n1 4 20 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n",
            "",
            "overlap",
        ),
        (
            "1 4 0 0 x 1 0 0 0 1 0 0 0 1 3001.dat\n",
            ":1:",
            "not a number",
        ),
        (
            "0 FILE a.ldr\n1 16 0 0 0 1 0 0 0 1 0 0 0 1 a.ldr\n",
            ":2:",
            "nests",
        ),
        ("0 just a comment\n", "", "no bricks"),
        // Scaled by 2 along x, a half along z: determinant 1, no rotation.
        ("1 4 0 0 0 2 0 0 0 1 0 0 0 0.5 3001.dat\n", ":1:", "sheared"),
        // Sheared: x taken to (1000, 0, 1), z to (999, 0, 1).
        (
            "1 4 59980 0 0 1000 0 999 0 1 0 1 0 1 3001.dat\n",
            ":1:",
            "sheared",
        ),
        // Lines after `0 NOFILE` and before any `0 FILE` are no file's.
        (
            "0 NOFILE\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n",
            "",
            "no bricks",
        ),
    ];
    for (i, (text, line, what)) in cases.iter().enumerate() {
        let p = write(dir.path(), &format!("bad{i}.ldr"), text);
        let err = read_model(&p, &s.library, &s.physics)
            .unwrap_err()
            .to_string();
        assert!(err.contains(what), "{text}: {err}");
        assert!(err.contains(&format!("bad{i}.ldr{line}")), "{text}: {err}");
        assert!(err.contains("fix:"), "{err}");
    }
}

#[test]
fn submodels_that_place_each_other_over_and_over_are_counted_not_expanded() {
    let dir = tempfile::tempdir().unwrap();
    let s = settings();
    // 30 submodels (nesting stays under its limit of 32), each placing
    // the next twice: 2^30 bricks.
    let mut text = String::new();
    for i in 0..30 {
        text += &format!("0 FILE s{i}.ldr\n");
        for _ in 0..2 {
            text += &format!("1 4 0 0 0 1 0 0 0 1 0 0 0 1 s{}.ldr\n", i + 1);
        }
        text += "0 NOFILE\n";
    }
    text += "0 FILE s30.ldr\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n";
    let p = write(dir.path(), "dag.mpd", &text);
    let err = read_model(&p, &s.library, &s.physics)
        .unwrap_err()
        .to_string();
    assert!(err.contains("places 1073741824 parts"), "{err}");
    assert!(err.contains("over the limit of 200000"), "{err}");
}

#[test]
fn a_latin1_ldraw_file_reads_as_latin1() {
    let dir = tempfile::tempdir().unwrap();
    let s = settings();
    let p = dir.path().join("caf\u{e9}.ldr");
    std::fs::write(
        &p,
        b"0 Caf\xe9 by Ren\xe9\n1 4 0 0 0 1 0 0 0 1 0 0 0 1 3001.dat\n",
    )
    .unwrap();
    let m = read_model(&p, &s.library, &s.physics).unwrap();
    assert_eq!(m.parts, ["3001"]);
}

#[test]
fn the_heat_map_goes_black_to_red_and_white_past_capacity() {
    assert_eq!(heat_color(Some(0.0)), [0, 0, 0]);
    assert_eq!(heat_color(Some(0.5)), [128, 0, 0]);
    assert_eq!(heat_color(Some(1.0)), [255, 0, 0]);
    assert_eq!(heat_color(Some(1.2)), [255, 255, 255]);
    assert_eq!(heat_color(None), [255, 255, 255]);
    // Written back, the heat map reads as the same bodies.
    let dir = tempfile::tempdir().unwrap();
    let s = settings();
    let bodies = one_stud_cantilever(3);
    let model = legolizer::stability::ldraw_model::Model {
        parts: ["3003", "3008", "3004", "3004", "3004"]
            .map(String::from)
            .to_vec(),
        bodies: bodies.clone(),
    };
    let text = heatmap_ldraw(
        &model,
        &[Some(0.1), Some(0.5), None, Some(0.0), Some(1.0)],
        "t",
        "heat.ldr",
    );
    assert!(text.contains("0 Name: heat.ldr\n"), "{text}");
    // 10% black, 50% dark red, not held white, 0% black, 100% red.
    let codes: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("1 "))
        .map(|l| l.split_whitespace().nth(1).unwrap())
        .collect();
    assert_eq!(codes, ["0", "320", "15", "0", "4"]);
    assert_eq!(heat_code(Some(0.3)), 308);
    assert_eq!(heat_code(Some(1.01)), 15);
    let p = write(dir.path(), "heat.ldr", &text);
    let back = read_model(&p, &s.library, &s.physics).unwrap();
    let shift = bodies[0].min - back.bodies[0].min;
    for (a, b) in bodies.iter().zip(&back.bodies) {
        assert_eq!((a.min, a.size), (b.min + shift, b.size));
    }
}

#[test]
fn a_stair_that_tips_gets_a_support_column_to_the_table_when_allowed() {
    // The five-step stair above, as a layout: a 1x6 foot and 1x4 steps.
    let mut bricks = vec![Brick::wildcard([0, 0, 0], [6, 1, 1])];
    bricks.extend((1..=5).map(|k| Brick::wildcard([k + 2, k, 0], [4, 1, 1])));
    let layout = Layout {
        dims: glam::UVec3::new(11, 6, 1),
        bricks,
    };
    let s = settings();
    let colors = legolizer::brick::VoxelColors::default();
    let mut input = RepairInput {
        library: &s.library,
        colors: &colors,
        physics: &s.physics,
        support: Support::Table,
        solid: None,
        ground_supports: false,
    };
    let mut index = layout.index();
    let before = analyze_index(&index, &input).unwrap();
    assert!(!before.stands);
    // Not allowed: nothing to do.
    assert_eq!(
        repair_round(&mut index, &before, &input, &mut Vec::new()),
        RoundOutcome::Exhausted
    );
    input.ground_supports = true;
    let mut tried = Vec::new();
    let RoundOutcome::Repaired(repair, after) =
        repair_round(&mut index, &before, &input, &mut tried)
    else {
        panic!("no repair");
    };
    // The centre of mass is at x 6.1 (see the stair test): the column goes
    // under the first step's stud x 6, the one nearest it, one voxel tall,
    // and the hull then reaches x 7.
    assert_eq!(repair, Repair::Ground(vec![IVec3::new(6, 0, 0)]));
    assert!(after.stands, "{:?}", after.unheld);
    let mut voxels: Vec<IVec3> = layout
        .bricks
        .iter()
        .flat_map(|b| b.cells().collect::<Vec<_>>())
        .collect();
    voxels.push(IVec3::new(6, 0, 0));
    common::assert_exact_cover(&index.layout(), &voxels, &s.library);
}

/// The heart built with a clutch a hundredth of StableLego's, so joints
/// are over capacity and the stage repairs; and the same run without
/// repair.
fn weak_clutch_heart(repair: bool) -> (Layout, StabilityReport, Vec<IVec3>, Settings) {
    let mut s = common::settings(16, 3, &[]);
    // Limited bricks, so a repair could overdraw them.
    s.use_inventory(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("config/inventories/lego-5623x2.ron"),
    )
    .unwrap();
    s.physics.clutch_capacity_n /= 100.0;
    s.config.stability.repair = repair;
    let mut app = common::run(common::asset("heart.obj"), s.clone());
    let report = app.world().resource::<StabilityReport>().clone();
    let voxels = common::target_voxels(app.world());
    (common::layout(&mut app), report, voxels, s)
}

#[test]
fn repairs_keep_the_cover_library_sizes_and_lower_the_largest_share() {
    let (plain, plain_report, _, _) = weak_clutch_heart(false);
    let (fixed, report, _, s) = weak_clutch_heart(true);
    let before = report.before.expect("analysed");
    assert_eq!(plain_report.before, Some(before));
    let first = before.max_utilisation.expect("it balances");
    assert!(
        first > 1.0,
        "the weak clutch should overload a joint: {first}"
    );
    assert!(!report.repairs.is_empty(), "no repair was kept");
    let last = report.analysis.as_ref().unwrap().max_utilisation.unwrap();
    assert!(last < first, "{last} after {first}");
    // The voxels are the ones before repair and the ones repairs added.
    let mut voxels: Vec<IVec3> = plain
        .bricks
        .iter()
        .flat_map(|b| b.cells().collect::<Vec<_>>())
        .collect();
    voxels.extend(report.added_cells());
    common::assert_exact_cover(&fixed, &voxels, &s.library);
    // No type short by more than it was before the repairs.
    let short = |l: &Layout| TypeCounts::of(&l.index(), &s.library).shortfalls();
    let was = short(&plain);
    for now in short(&fixed) {
        let then = was
            .iter()
            .find(|w| (w.part.as_str(), w.color) == (now.part.as_str(), now.color))
            .map_or(0, |w| w.missing);
        assert!(now.missing <= then, "{now:?} short, {then} before");
    }
}

#[test]
fn the_stick_figures_head_stands_on_its_neck_once_its_floor_runs_over_the_neck() {
    // Hollowing kept the head's floor only around the neck: at 40 the
    // head hung by a knob or two (100% to 133% of a knob's clutch after
    // repair for seeds 1 to 3). With the floor continued over the neck's
    // walls the neck holds it by all of its top, well within the clutch.
    for seed in 1..=3 {
        let mut app = common::run(
            common::asset("stick-figure.obj"),
            common::settings(40, seed, &[]),
        );
        let voxels = common::final_voxels(app.world());
        let report = app.world().resource::<StabilityReport>().clone();
        let before = report.before.expect("analysed");
        assert!(before.stands, "seed {seed}: {before:?}");
        assert!(
            before.max_utilisation.is_some_and(|u| u < 0.5),
            "seed {seed}: {before:?}"
        );
        let s = common::settings(40, seed, &[]);
        common::assert_exact_cover(&common::layout(&mut app), &voxels, &s.library);
    }
}
