//! The connect stage, beyond the seed: join the components the refinement
//! left, find the bricks the sculpture hangs by, and prove it when no
//! layout can connect the shape. One re-layout round runs per frame, so a
//! viewer can watch the pieces join.

mod exact_tiling;
mod feasibility;
mod greedy_tiling;
mod relayout;
mod weak_points;
mod window;

pub use feasibility::{Obstacle, ObstacleKind, Prover, obstacles};
pub use relayout::{RelayoutOutcome, labels, relayout_round};
pub use weak_points::weak_points;

use crate::brick::{Brick, sync_world, world_layout};
use crate::pipeline::{PipelineRequest, PipelineState, RunTimes, not_held};
use bevy::prelude::*;
use std::time::Instant;

/// What the connect stage did and found.
#[derive(Resource, Debug, Clone, Default)]
pub struct ConnectReport {
    pub rounds: usize,
    pub outcome: RelayoutOutcome,
    pub components_before: usize,
    pub components_after: usize,
    /// Articulation bricks of the final layout.
    pub weak_points: Vec<Brick>,
    /// Why no layout can be one piece, when that is provable.
    pub obstacles: Vec<Obstacle>,
}

/// The connect stage's proofs over the model's voxels, kept between rounds.
#[derive(Resource)]
struct Proofs(Prover);

pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<ConnectReport>()
        .add_systems(OnEnter(PipelineState::Connect), start_connect)
        .add_systems(
            Update,
            connect_round
                .run_if(in_state(PipelineState::Connect))
                .run_if(not_held),
        );
}

fn start_connect(world: &mut World) {
    let start = Instant::now();
    let index = world_layout(world);
    let voxels: Vec<IVec3> = index
        .layout()
        .bricks
        .iter()
        .flat_map(|b| b.cells().collect::<Vec<_>>())
        .collect();
    let library = world.resource::<PipelineRequest>().settings.library.clone();
    let (_, components) = labels(&index);
    world.insert_resource(ConnectReport {
        components_before: components,
        components_after: components,
        obstacles: obstacles(&voxels),
        ..Default::default()
    });
    world.insert_resource(Proofs(Prover::new(&voxels, &library)));
    world
        .resource_mut::<RunTimes>()
        .0
        .record("connect", start.elapsed());
}

/// One round per frame; the last one records the weak points and moves on.
fn connect_round(world: &mut World) {
    let start = Instant::now();
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let mut index = world_layout(world);
    let mut report = world.resource::<ConnectReport>().clone();
    let mut outcome = report.outcome;
    // Loose parts that provably cannot join are named, and left alone.
    let mut proofs = world.remove_resource::<Proofs>().expect("entered Connect");
    report.obstacles.extend(proofs.0.prove_loose(&index));
    // Parts proven impossible stay apart, but the rest may still join. The
    // work is bounded by a count of window searches, not by time, so the
    // same config and seed give the same layout on any machine.
    let connect = settings.config.connect;
    let progressed = connect.enabled
        && report.rounds < connect.max_rounds as usize
        && relayout_round(
            &mut index,
            &settings.library,
            &mut outcome,
            connect.max_searches as usize,
            &proofs.0,
        );
    world.insert_resource(proofs);
    if progressed {
        sync_world(world, &index.layout());
    }
    let layout = index.layout();
    let (_, components) = labels(&index);
    report.outcome = outcome;
    report.components_after = components;
    if progressed {
        report.rounds += 1;
    } else {
        report.weak_points = weak_points(&layout);
        world
            .resource_mut::<NextState<PipelineState>>()
            .set(PipelineState::Instruct);
    }
    world.insert_resource(report);
    let elapsed = start.elapsed();
    let mut times = world.resource_mut::<RunTimes>();
    match times.0.stages.iter_mut().find(|(n, _)| n == "connect") {
        Some((_, t)) => *t += elapsed.as_secs_f64(),
        None => times.0.record("connect", elapsed),
    }
}
