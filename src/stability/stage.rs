//! The stage as Bevy systems: the analysis on entering, then one repair
//! a frame while the sculpture does not stand, so a viewer can watch and
//! step the repairs like connect's rounds.

use super::{
    Analysis, Exactness, NotAnalysed, Repair, RepairInput, RoundOutcome, analyze, bodies_of,
    not_analysed, repair_round,
};
use crate::brick::{Brick, VoxelColors, sync_world, world_layout};
use crate::run_state::{
    PipelineFailure, PipelineRequest, PipelineState, RunTimes, VoxelData, not_held, reset,
};
use bevy::prelude::*;
use serde::Serialize;
use std::time::Instant;

/// The verdict on the layout the connect stage handed over.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BeforeRepair {
    /// Whether it stood.
    pub stands: bool,
    /// Its largest share of a knob's clutch; `None`: nothing held it.
    pub max_utilisation: Option<f64>,
    /// Parts nothing could hold.
    pub unheld: usize,
}

/// What the stability stage found and did.
#[derive(Resource, Debug, Clone, Default)]
pub struct StabilityReport {
    /// Of the final layout; `None` when the stage is off
    /// (`stability.enabled: false`).
    pub analysis: Option<Analysis>,
    /// The bricks `analysis` speaks of, in its order.
    pub bricks: Vec<Brick>,
    /// The verdict before any repair; `None` when the stage is off.
    pub before: Option<BeforeRepair>,
    /// The repairs kept, in order.
    pub repairs: Vec<Repair>,
    /// Not analysed, and why: more bricks than `stability.max_bricks`,
    /// or more than the free memory holds the program of.
    pub skipped: Option<NotAnalysed>,
    /// Repair rounds run (kept or not).
    pub rounds: usize,
}

impl StabilityReport {
    /// Each analysed brick with its heat-map share (`None`: not held).
    pub fn brick_shares(&self) -> Vec<(Brick, Option<f64>)> {
        let Some(a) = &self.analysis else {
            return Vec::new();
        };
        self.bricks.iter().copied().zip(a.heat_shares()).collect()
    }

    /// The upper bricks of the most used joints, most used first.
    pub fn weakest_bricks(&self, count: usize) -> Vec<Brick> {
        self.analysis.as_ref().map_or(Vec::new(), |a| {
            a.weakest(count)
                .iter()
                .map(|j| self.bricks[j.upper])
                .collect()
        })
    }

    /// The voxels the repairs added, hidden ones and support columns
    /// alike: with the shell's, what the final layout covers.
    pub fn added_cells(&self) -> impl Iterator<Item = IVec3> + '_ {
        self.repairs
            .iter()
            .flat_map(|r| match r {
                Repair::Hidden(v) | Repair::Ground(v) => v.as_slice(),
                Repair::Retiled(_) => &[],
            })
            .copied()
    }

    /// Voxels the repairs added: hidden ones inside, and support columns
    /// down to the table.
    pub fn added_voxels(&self) -> (usize, usize) {
        self.repairs.iter().fold((0, 0), |(h, g), r| match r {
            Repair::Hidden(v) => (h + v.len(), g),
            Repair::Ground(v) => (h, g + v.len()),
            Repair::Retiled(_) => (h, g),
        })
    }
}

/// Joints and parts the repair has tried, each once.
#[derive(Resource, Default)]
struct RepairWork {
    tried: Vec<[i32; 3]>,
}

pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<StabilityReport>()
        .add_systems(OnEnter(PipelineState::Load), reset::<StabilityReport>)
        .add_systems(OnEnter(PipelineState::Stability), start_stability)
        .add_systems(
            Update,
            repair_step
                .run_if(in_state(PipelineState::Stability))
                .run_if(not_held),
        );
}

/// Analyses the layout the connect stage handed over.
fn start_stability(world: &mut World) {
    let start = Instant::now();
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let stability = &settings.config.stability;
    world.insert_resource(RepairWork::default());
    let mut report = StabilityReport::default();
    let layout = world_layout(world).layout();
    let skipped = not_analysed(layout.bricks.len(), stability.max_bricks);
    if stability.enabled && skipped.is_some() {
        report.skipped = skipped;
    } else if stability.enabled {
        let bodies = bodies_of(&layout, &settings.library, &settings.physics);
        match analyze(
            &bodies,
            stability.support,
            &settings.physics,
            Exactness::Bound,
        ) {
            Ok(a) => {
                report.before = Some(BeforeRepair {
                    stands: a.stands,
                    max_utilisation: a.max_utilisation,
                    unheld: a.unheld.len(),
                });
                report.analysis = Some(a);
                report.bricks = layout.bricks;
            }
            Err(e) => {
                world.resource_mut::<PipelineFailure>().0 = Some(e.into());
                world
                    .resource_mut::<NextState<PipelineState>>()
                    .set(PipelineState::Failed);
            }
        }
    }
    world.insert_resource(report);
    world
        .resource_mut::<RunTimes>()
        .0
        .add("stability", start.elapsed());
}

/// One repair round a frame while the sculpture does not stand and rounds
/// remain (`stability.max_repairs`); then on to the instructions.
fn repair_step(world: &mut World) {
    let start = Instant::now();
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let stability = &settings.config.stability;
    let mut report = world.resource::<StabilityReport>().clone();
    let working = stability.repair && report.rounds < stability.max_repairs as usize;
    let repaired = match &report.analysis {
        Some(current) if working && !current.stands => {
            let colors = world.resource::<VoxelColors>().clone();
            let solid = world
                .resource::<VoxelData>()
                .preprocessed
                .as_ref()
                .map(|p| p.clean.clone());
            let input = RepairInput {
                library: &settings.library,
                colors: &colors,
                physics: &settings.physics,
                support: stability.support,
                solid: solid.as_ref(),
                ground_supports: stability.ground_supports,
            };
            let mut index = world_layout(world);
            let mut work = world.remove_resource::<RepairWork>().unwrap_or_default();
            let outcome = repair_round(&mut index, current, &input, &mut work.tried);
            world.insert_resource(work);
            (outcome, index.layout())
        }
        _ => (RoundOutcome::Exhausted, Default::default()),
    };
    match repaired {
        (RoundOutcome::Repaired(repair, analysis), layout) => {
            sync_world(world, &layout);
            report.repairs.push(repair);
            report.analysis = Some(analysis);
            report.bricks = layout.bricks;
            report.rounds += 1;
        }
        (RoundOutcome::Unchanged, _) => report.rounds += 1,
        (RoundOutcome::Exhausted, _) => {
            world
                .resource_mut::<NextState<PipelineState>>()
                .set(PipelineState::Instruct);
        }
    }
    world.insert_resource(report);
    world
        .resource_mut::<RunTimes>()
        .0
        .add("stability", start.elapsed());
}
