//! Building instructions: the build order and its steps, the diagnosis, and
//! the files a person builds from (LDraw, parts list, wanted list, report).

pub mod booklet;
mod diagnosis;
pub mod ldraw;
mod order;
pub mod parts;
mod prefix_balance;
pub mod report;

pub use diagnosis::{Diagnosis, LoosePart, diagnose};
pub use order::{Assembly, BuildOrder, Step, StepSizes, TableWeights, build_order};
use prefix_balance::steps_that_tip;
pub use prefix_balance::tipping_steps;

use crate::brick::{Brick, Layout, TypeCounts, name_colors, world_layout};
use crate::color::LegoPalette;
use crate::config::Physics;
use crate::config::Stock;
use crate::connect::{ConnectReport, Obstacle, Prover, obstacles, weak_points};
use crate::connectivity::{BrickComponents, brick_components};
use crate::run_state::{PipelineRequest, PipelineState, RunTimes, forget};
use crate::stability::{StabilityReport, StabilityVerdict, bodies_of};
use bevy::prelude::*;
use std::time::Instant;

/// The finished plan: the layout, its steps and whether it builds.
#[derive(Resource, Debug, Clone)]
pub struct BuildPlan {
    /// The finished layout.
    pub layout: Layout,
    /// Its pieces.
    pub components: BrickComponents,
    /// The steps, subassemblies and bricks placed below.
    pub order: BuildOrder,
    /// Whether it can be built, and why not.
    pub diagnosis: Diagnosis,
    /// Steps after which what stands on the table would tip over (only
    /// judged when the stability stage runs on a table).
    pub tipping_steps: Vec<usize>,
}

/// Computes the plan for a layout, with its obstacles and weak points (and
/// no stability verdict).
pub fn plan(
    layout: Layout,
    library: &crate::config::BrickLibrary,
    palette: &LegoPalette,
    bricks_per_step: usize,
) -> BuildPlan {
    let voxels: Vec<IVec3> = layout
        .bricks
        .iter()
        .flat_map(|b| b.cells().collect::<Vec<_>>())
        .collect();
    let mut proof = obstacles(&voxels);
    proof.extend(
        Prover::new(&voxels, library)
            .prove_loose(&layout.index())
            .into_iter()
            .map(|p| p.obstacle),
    );
    let weak = weak_points(&layout);
    plan_with(
        layout,
        library,
        palette,
        bricks_per_step,
        proof,
        &weak,
        None,
        None,
    )
}

/// The plan when the connect stage has found the obstacles and weak points.
/// With `table` (the force model's constants), the order keeps what
/// stands on the table standing where it can (see `build_order`), and the
/// steps after which it would still tip are found.
pub fn plan_with(
    layout: Layout,
    library: &crate::config::BrickLibrary,
    palette: &LegoPalette,
    bricks_per_step: usize,
    obstacles: Vec<Obstacle>,
    weak: &[Brick],
    stability: Option<StabilityVerdict>,
    table: Option<&Physics>,
) -> BuildPlan {
    let components = brick_components(&layout);
    let bodies =
        table.map(|physics| (bodies_of(&layout, library, physics), physics.plate_height()));
    let weights = bodies.as_ref().map(|(bodies, plate_height)| TableWeights {
        bodies,
        plate_height: *plate_height,
    });
    let order = build_order(&layout, bricks_per_step, weights);
    let tipping_steps = weights.map_or_else(Vec::new, |w| steps_that_tip(&order, w));
    let mut shortfalls = TypeCounts::of(&layout.index(), library).shortfalls();
    name_colors(&mut shortfalls, palette);
    let mut diagnosis = diagnose(&layout, &components, shortfalls, obstacles, weak, stability);
    diagnosis.within_inventory = matches!(*library.stock, Stock::Owned { .. });
    BuildPlan {
        layout,
        components,
        order,
        diagnosis,
        tipping_steps,
    }
}

pub(crate) fn plugin(app: &mut App) {
    app.add_systems(OnEnter(PipelineState::Load), forget::<BuildPlan>)
        .add_systems(OnEnter(PipelineState::Instruct), make_plan);
}

fn make_plan(world: &mut World) {
    let start = Instant::now();
    let layout = world_layout(world).layout();
    let settings = &world.resource::<PipelineRequest>().settings;
    let connect = world.resource::<ConnectReport>();
    let stability = world
        .resource::<StabilityReport>()
        .analysis
        .as_ref()
        .map(|a| StabilityVerdict::of(a, settings.config.stability.support));
    let config = &settings.config.stability;
    let on_table = config.enabled && config.support == crate::config::Support::Table;
    let plan = plan_with(
        layout,
        &settings.library,
        &settings.full_palette,
        settings.config.instruct.bricks_per_step as usize,
        connect.obstacles.clone(),
        &connect.weak_points,
        stability,
        on_table.then_some(&settings.physics),
    );
    world.insert_resource(plan);
    world
        .resource_mut::<RunTimes>()
        .0
        .record("order", start.elapsed());
    world
        .resource_mut::<NextState<PipelineState>>()
        .set(PipelineState::Done);
}
