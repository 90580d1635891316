//! Refinement after the automaton (the end of the seed's section 3.4): the
//! four passes run as a `Refine` stage, one pass per frame, each in its own
//! system set so a viewer can play them one by one.
//!
//! Every pass is a plain function over a `LayoutIndex`; its system takes
//! the layout out of the world, runs the pass and puts the result back.

mod hanging;
mod lshape;
mod quantity;
mod remerge;

pub use hanging::split_hanging;
pub use lshape::fill_l_conflicts;
pub use quantity::{QuantityFit, fit_quantities};
pub use remerge::{merge_closure_rounds, remerge, remerge_keys, risk};

use crate::brick::{TypeCounts, VoxelColors, sync_world, world_layout};
use crate::config::LConflictFill;
use crate::run_state::{PipelineRequest, PipelineState, RunTimes, VoxelData, not_held, reset};
use bevy::prelude::*;
use glam::IVec3;
use std::time::Instant;

/// The refinement passes, in the order they run.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RefinePass {
    /// Splits bricks that are a piece on their own, with their neighbours
    /// in the layer, back to 1x1 (the seed's first procedure).
    #[default]
    Hanging,
    /// Fills the empty corner of L-shaped conflicts between pieces.
    LConflicts,
    /// Merges again, riskiest bricks first, which only ever joins pieces.
    Remerge,
    /// Fits the layout to the inventory's quantities.
    Quantities,
}

impl RefinePass {
    /// The pass in plain words, for the progress line and the viewer.
    pub fn name(self) -> &'static str {
        match self {
            Self::Hanging => "splitting hanging bricks",
            Self::LConflicts => "filling L-shaped gaps",
            Self::Remerge => "merging again",
            Self::Quantities => "fitting the bricks you own",
        }
    }

    fn next(self) -> Option<Self> {
        match self {
            Self::Hanging => Some(Self::LConflicts),
            Self::LConflicts => Some(Self::Remerge),
            Self::Remerge => Some(Self::Quantities),
            Self::Quantities => None,
        }
    }
}

/// The pass the refine stage runs next.
#[derive(Resource, Debug, Clone, Copy, Default)]
pub struct NextRefinePass(pub RefinePass);

/// What refinement did, for the report.
#[derive(Resource, Debug, Clone, Default)]
pub struct RefineReport {
    /// Bricks the hanging pass split.
    pub hanging_split: usize,
    /// Voxels the L-conflict pass added to the model.
    pub voxels_added: Vec<IVec3>,
    /// Merges the remerge pass made.
    pub remerges: usize,
    /// What fitting to the inventory did.
    pub quantity: QuantityFit,
    /// Pieces before refinement.
    pub components_before: usize,
}

pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<NextRefinePass>()
        .init_resource::<RefineReport>()
        .add_systems(OnEnter(PipelineState::Load), reset::<RefineReport>);
    for pass in [
        RefinePass::Hanging,
        RefinePass::LConflicts,
        RefinePass::Remerge,
        RefinePass::Quantities,
    ] {
        app.configure_sets(
            Update,
            pass.run_if(in_state(PipelineState::Refine))
                .run_if(not_held)
                .run_if(|request: Res<PipelineRequest>| request.settings.config.refine.enabled)
                .run_if(move |next: Res<NextRefinePass>| next.0 == pass),
        );
    }
    app.add_systems(OnEnter(PipelineState::Refine), start_refine)
        .add_systems(Update, hanging_pass.in_set(RefinePass::Hanging))
        .add_systems(Update, l_conflict_pass.in_set(RefinePass::LConflicts))
        .add_systems(Update, remerge_pass.in_set(RefinePass::Remerge))
        .add_systems(Update, quantity_pass.in_set(RefinePass::Quantities));
}

fn start_refine(world: &mut World) {
    let index = world_layout(world);
    let before = crate::connectivity::brick_components(&index.layout()).count();
    world.insert_resource(NextRefinePass::default());
    world.insert_resource(RefineReport {
        components_before: before,
        ..Default::default()
    });
    if !world
        .resource::<PipelineRequest>()
        .settings
        .config
        .refine
        .enabled
    {
        world
            .resource_mut::<NextState<PipelineState>>()
            .set(PipelineState::Connect);
    }
}

/// Runs one pass on the world's layout and moves on to the next pass (or
/// the next stage).
fn run_pass(
    world: &mut World,
    pass: RefinePass,
    f: impl FnOnce(&mut World, &mut crate::brick::LayoutIndex),
) {
    let start = Instant::now();
    let mut index = world_layout(world);
    f(world, &mut index);
    sync_world(world, &index.layout());
    let elapsed = start.elapsed();
    world.resource_mut::<RunTimes>().0.add("refine", elapsed);
    match pass.next() {
        Some(next) => world.resource_mut::<NextRefinePass>().0 = next,
        None => world
            .resource_mut::<NextState<PipelineState>>()
            .set(PipelineState::Connect),
    }
}

fn hanging_pass(world: &mut World) {
    run_pass(world, RefinePass::Hanging, |world, index| {
        let colors = world.resource::<VoxelColors>().clone();
        let library = world.resource::<PipelineRequest>().settings.library.clone();
        world.resource_mut::<RefineReport>().hanging_split =
            split_hanging(index, &colors, &library);
    });
}

fn l_conflict_pass(world: &mut World) {
    run_pass(world, RefinePass::LConflicts, |world, index| {
        let fill = world
            .resource::<PipelineRequest>()
            .settings
            .config
            .refine
            .l_conflicts;
        let data = world.resource::<VoxelData>();
        let solid = data.preprocessed.as_ref().map(|p| p.clean.clone());
        let mut colors = world.resource_mut::<VoxelColors>();
        let added = match (fill, solid) {
            (LConflictFill::Never, _) => Vec::new(),
            (LConflictFill::Inside, Some(solid)) => {
                fill_l_conflicts(index, |c| solid.get_signed(c), &mut colors)
            }
            _ => fill_l_conflicts(index, |_| true, &mut colors),
        };
        world.resource_mut::<RefineReport>().voxels_added = added;
    });
}

fn remerge_pass(world: &mut World) {
    run_pass(world, RefinePass::Remerge, |world, index| {
        let library = world.resource::<PipelineRequest>().settings.library.clone();
        world.resource_mut::<RefineReport>().remerges = remerge(index, &library, None);
    });
}

fn quantity_pass(world: &mut World) {
    run_pass(world, RefinePass::Quantities, |world, index| {
        let settings = &world.resource::<PipelineRequest>().settings;
        let library = settings.library.clone();
        let fit = if settings.config.refine.fit_quantities {
            fit_quantities(index, &library)
        } else {
            QuantityFit {
                shortfalls: TypeCounts::of(index, &library).shortfalls(),
                ..Default::default()
            }
        };
        world.resource_mut::<RefineReport>().quantity = fit;
    });
}
