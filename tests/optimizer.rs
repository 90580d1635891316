//! The optimizer as it runs in the ECS: invariants after every time step,
//! reproducibility, and the seed's pressure test.

mod common;

use bevy::prelude::*;
use common::*;
use legolizer::automaton::CaClock;
use legolizer::config::Settings;
use legolizer::connect::ConnectReport;
use legolizer::connectivity::brick_components;
use legolizer::layout_stats::layout_stats;
use legolizer::pipeline::{PipelineRequest, PipelineState, StepBudget, headless_app};
use legolizer::refine::RefineReport;

#[test]
fn every_time_step_keeps_an_exact_cover_and_a_true_pointer_matrix() {
    let mut settings = settings(10, 7, &[]);
    // Not the default 98, so the count below is this test's own.
    settings.config.optimizer.max_iterations = 37;
    let library = settings.library.clone();
    let mut app = headless_app(PipelineRequest {
        input: asset("heart.obj"),
        settings,
    });
    app.insert_resource(StepBudget::Steps(1));
    let mut steps = 0;
    let mut layers_seen = std::collections::BTreeSet::new();
    loop {
        app.update();
        let state = *app.world().resource::<State<PipelineState>>().get();
        assert_ne!(state, PipelineState::Failed);
        if matches!(state, PipelineState::Optimize | PipelineState::Done)
            && app.world().contains_resource::<CaClock>()
        {
            let mut voxels = target_voxels(app.world());
            if state == PipelineState::Done {
                // Refinement and connect may add voxels after the automaton.
                let w = app.world();
                voxels.extend(w.resource::<RefineReport>().voxels_added.iter().copied());
                voxels.extend(
                    w.resource::<ConnectReport>()
                        .bridging_voxels
                        .iter()
                        .copied(),
                );
            }
            let layout = layout(&mut app);
            assert_exact_cover(&layout, &voxels, &library);
            assert_occupancy_agrees(app.world_mut());
            layers_seen.insert(app.world().resource::<CaClock>().layer);
            steps += 1;
        }
        if state == PipelineState::Done {
            break;
        }
    }
    let clock = app.world().resource::<CaClock>();
    assert!(clock.finished);
    assert_eq!(
        clock.total_steps as usize,
        (layers_seen.len() - 1) * 37,
        "37 steps per layer with voxels"
    );
    assert!(steps > 37 * 5);
    // It did optimize: the energy of the layout is below that of the 1x1
    // bricks it started from.
    let layout = layout(&mut app);
    let weights = Settings::embedded_default().config.optimizer.weights;
    let units = legolizer::brick::Layout {
        dims: layout.dims,
        bricks: layout
            .bricks
            .iter()
            .flat_map(|b| {
                b.cells()
                    .map(|c| legolizer::brick::Brick::unit(c, b.color))
                    .collect::<Vec<_>>()
            })
            .collect(),
    };
    let energy = |l: &legolizer::brick::Layout| layout_stats(l, &library, &weights).total_energy;
    assert!(
        energy(&layout) < energy(&units),
        "{} vs {}",
        energy(&layout),
        energy(&units)
    );
}

#[test]
fn the_same_seed_gives_the_same_layout_with_or_without_parallel_probing() {
    let run_with = |seed: u64, parallel: bool| {
        let mut s = settings(16, seed, &[]);
        s.config.optimizer.parallel_probe = parallel;
        layout(&mut run(asset("sphere.obj"), s))
    };
    let a = run_with(3, true);
    assert_eq!(a, run_with(3, true), "same seed, same layout");
    assert_eq!(a, run_with(3, false), "parallel and serial probing agree");
    assert_ne!(a, run_with(4, true), "another seed, another layout");
}

#[test]
fn pressure_test_blocks_keep_the_invariants() {
    // The seed's Table 5.1 cases; the component counts are reported by the
    // benchmark, the invariants are checked here.
    for block in ["block-6x2x6.vox", "block-6x3x6.vox"] {
        for bricks in [&["1x1", "1x2"][..], &["1x1", "1x2", "2x2"][..]] {
            for iterations in [98, 198] {
                let mut s = settings(16, 1, bricks);
                s.config.optimizer.max_iterations = iterations;
                let library = s.library.clone();
                let mut app = run(asset(block), s);
                let voxels = target_voxels(app.world());
                assert_eq!(voxels.len(), if block.contains("6x2") { 72 } else { 108 });
                let layout = layout(&mut app);
                assert_exact_cover(&layout, &voxels, &library);
                let components = brick_components(&layout).count();
                assert!(
                    components >= 1 && components < voxels.len() / 2,
                    "{block} {bricks:?} {iterations}: {components}"
                );
            }
        }
    }
}

#[test]
fn a_library_with_tall_bricks_merges_along_y() {
    let mut s = settings(16, 1, &["1x1", "1x2"]);
    let mut types = s.library.types.clone();
    let mut tall = types[0].clone();
    tall.height = 2;
    tall.part = "test-1x1x2".into();
    types.push(tall);
    s.library = legolizer::config::BrickLibrary::from_types("with 1x1x2".into(), types);
    let library = s.library.clone();
    // A block: tall bricks may appear anywhere, and the cover stays exact.
    let mut app = run(asset("block-6x3x6.vox"), s.clone());
    let voxels = target_voxels(app.world());
    let block = layout(&mut app);
    assert_exact_cover(&block, &voxels, &library);
    assert_occupancy_agrees(app.world_mut());
    // A column one voxel across: the only merges there are along y.
    let column = std::env::temp_dir().join("legolizer-tall-column.json");
    std::fs::write(
        &column,
        r#"{"dims": [1, 6, 1], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [[0,0,0],[0,1,0],[0,2,0],[0,3,0],[0,4,0],[0,5,0]]}"#,
    )
    .unwrap();
    let mut app = run(column, s);
    let voxels = target_voxels(app.world());
    let pillar = layout(&mut app);
    assert_exact_cover(&pillar, &voxels, &library);
    assert!(
        pillar.bricks.iter().any(|b| b.dims.y == 2),
        "cells merged into 1x1x2 pillars: {:?}",
        pillar.bricks
    );
}

#[test]
fn a_rerun_in_the_same_world_gives_what_a_fresh_world_gives() {
    // The viewer's rerun: one world runs the sphere, then the heart. Every
    // stage clears its own bricks and results on entering the load stage,
    // so nothing of the sphere may be left in the heart's run.
    let fresh = |model: &str| {
        let mut app = run(asset(model), settings(12, 3, &[]));
        let report = app.world().resource::<ConnectReport>().clone();
        (layout(&mut app), report.bridging_voxels)
    };
    let mut app = run(asset("sphere.obj"), settings(12, 3, &[]));
    let sphere = layout(&mut app);
    legolizer::pipeline::restart(
        app.world_mut(),
        PipelineRequest {
            input: asset("heart.obj"),
            settings: settings(12, 3, &[]),
        },
    );
    legolizer::pipeline::run_to_end(&mut app, |_| {}).expect("the rerun runs");
    let heart = layout(&mut app);
    let bridging = app
        .world()
        .resource::<ConnectReport>()
        .bridging_voxels
        .clone();
    assert_ne!(heart, sphere, "the models differ, so the test can tell");
    assert_eq!((heart, bridging), fresh("heart.obj"));
    assert_occupancy_agrees(app.world_mut());
}

#[test]
fn the_phase_summaries_of_a_step_are_what_the_rules_give() {
    use legolizer::automaton::rules::cell_rng::{Purpose, cell_rng};
    use legolizer::automaton::rules::cluster::{CellChoice, ClusterSet};
    use legolizer::automaton::rules::energy::brick_energy;
    use legolizer::automaton::rules::merge_split::{MergeScratch, fail_alone, merge_cluster};
    use legolizer::automaton::rules::probe::best_merge;
    use legolizer::automaton::{CaPhase, StepStats};
    use legolizer::brick::{BrickGrid, VoxelColors};
    use rand::RngExt;

    // The seed's 6×2×6 pressure test, seed 1: the first step of layer 1.
    let s = settings(16, 1, &[]);
    let (library, opt) = (s.library.clone(), s.config.optimizer);
    let mut app = headless_app(PipelineRequest {
        input: asset("block-6x2x6.vox"),
        settings: s,
    });
    app.insert_resource(StepBudget::Steps(0));
    while *app.world().resource::<State<PipelineState>>().get() != PipelineState::Optimize {
        app.update();
    }
    let before = layout(&mut app);
    let colors = app.world().resource::<VoxelColors>().clone();
    app.insert_resource(StepBudget::Steps(1));
    app.update();
    let stats = app.world().resource::<StepStats>().clone();

    // The same step by the rules alone, on plain data.
    let mut index = before.index();
    let in_layer = |i: &legolizer::brick::LayoutIndex| -> Vec<u32> {
        i.keys().filter(|&k| i.brick(k).pos.y == 0).collect()
    };
    let energy = |i: &legolizer::brick::LayoutIndex| -> f64 {
        in_layer(i)
            .iter()
            .map(|&k| brick_energy(i, &i.brick(k), &opt.weights))
            .sum()
    };
    let start_cost = energy(&index);
    let choices: Vec<CellChoice<u32>> = in_layer(&index)
        .into_iter()
        .map(|key| {
            let cell = index.brick(key);
            let rng = || cell_rng(opt.seed, 0, 0, cell.pos, Purpose::TieBreak);
            let best = best_merge(&index, &cell, &library, &opt.weights, None, rng);
            CellChoice {
                key,
                pivot: cell.pos,
                target: best.and_then(|v| index.brick_at(v).map(|(_, t)| (t.pos, v))),
            }
        })
        .collect();
    let picked = choices.iter().filter(|c| c.target.is_some()).count();
    let mut found = ClusterSet::default();
    found.rebuild(&choices);
    let largest = found.largest();
    let (mut merges, mut failures, mut splits) = (0, 0, 0);
    let mut scratch = MergeScratch::default();
    let roll = |pivot| cell_rng(opt.seed, 0, 0, pivot, Purpose::Split).random::<f64>();
    for cluster in found.iter() {
        let o = merge_cluster(
            &mut index,
            cluster,
            &library,
            opt.merge_fail_limit,
            &colors,
            roll,
            &mut scratch,
        );
        (merges, failures, splits) = (merges + o.merges, failures + o.failures, splits + o.splits);
    }
    let alone = found.alone();
    let o = fail_alone(
        &mut index,
        alone,
        &library,
        opt.merge_fail_limit,
        &colors,
        roll,
    );
    (failures, splits) = (failures + o.failures, splits + o.splits);
    let cost = energy(&index);

    // By hand: 36 cells of one colour, each with a neighbour to become a
    // 1x2 with; nothing has failed before, so nothing splits.
    assert_eq!((picked, splits), (36, 0));
    let expected = [
        format!("layer start: 36 bricks active, layer cost {start_cost:.0}"),
        "probe: 36 cells picked a merge, 0 found none".to_string(),
        format!("cluster: {} clusters, largest {largest}", found.len()),
        format!("merge/split: {merges} merged, {failures} failed, 0 split"),
        format!(
            "score: layer cost {cost:.0} (best {:.0})",
            cost.min(start_cost)
        ),
        "advance: next step on layer 1".to_string(),
    ];
    let said: Vec<String> = CaPhase::ORDER.iter().map(|&p| stats.did(p)).collect();
    assert_eq!(said, expected);
    // The numbers are not trivial: merges happened, and lowered the cost.
    assert!(merges > 0 && cost < start_cost, "{said:?}");
}

/// The heart at 10 with 37 steps a layer, stopped at its first optimize
/// frame with no step run.
fn heart_at_its_first_step() -> App {
    let mut s = settings(10, 7, &[]);
    s.config.optimizer.max_iterations = 37;
    let mut app = headless_app(PipelineRequest {
        input: asset("heart.obj"),
        settings: s,
    });
    app.insert_resource(StepBudget::Steps(0));
    while *app.world().resource::<State<PipelineState>>().get() != PipelineState::Optimize {
        app.update();
    }
    app.update();
    app
}

#[test]
fn to_the_layer_end_stops_at_the_next_layers_first_step() {
    let mut app = heart_at_its_first_step();
    let clock = |app: &App| {
        let c = app.world().resource::<CaClock>();
        (c.layer, c.step, c.total_steps)
    };
    assert_eq!(clock(&app), (0, 0, 0));
    // From a step in the middle of layer 0, and again from layer 1's first.
    app.insert_resource(StepBudget::Steps(5));
    app.update();
    assert_eq!(clock(&app), (0, 5, 5));
    for layer in 1..=2 {
        app.insert_resource(StepBudget::ToLayerEnd);
        app.update();
        assert_eq!(clock(&app), (layer, 0, 37 * layer as u64));
        assert_eq!(
            *app.world().resource::<State<PipelineState>>().get(),
            PipelineState::Optimize
        );
    }
}

#[test]
fn a_frames_step_budget_runs_on_across_a_layer_change() {
    let mut app = heart_at_its_first_step();
    // 30 steps of layer 0's 37, then 20 more: 7 to its end, 13 into layer 1.
    app.insert_resource(StepBudget::Steps(30));
    app.update();
    app.insert_resource(StepBudget::Steps(20));
    app.update();
    let c = app.world().resource::<CaClock>();
    assert_eq!((c.layer, c.step, c.total_steps), (1, 13, 50));
}

#[test]
fn layer_start_says_it_did_nothing_past_a_layers_first_step() {
    use legolizer::automaton::{CaPhase, StepStats};
    let mut app = heart_at_its_first_step();
    app.insert_resource(StepBudget::Steps(1));
    app.update();
    let first = app.world().resource::<StepStats>().clone();
    assert!(first.started_layer);
    assert!(first.did(CaPhase::LayerStart).contains("bricks active"));
    app.update();
    let second = app.world().resource::<StepStats>().clone();
    assert!(!second.started_layer);
    assert_eq!(
        second.did(CaPhase::LayerStart),
        "layer start: nothing to do, not the layer's first step"
    );
}
