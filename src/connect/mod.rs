//! The connect stage, beyond the seed: join the components the refinement
//! left, prove it when no layout can connect the shape (and, if allowed,
//! hold such a part up with hidden voxels), then re-tile around the bricks
//! the sculpture hangs by. One round runs per frame, so a viewer can watch
//! the pieces join.

mod bare_cover;
mod bridge_brick;
mod color_yield;
mod feasibility;
mod flap_anchor;
mod reinforce;
mod relayout;
mod weak_points;

use color_yield::{Yielding, unused, yielding_voxels};
pub use feasibility::{Obstacle, ObstacleKind, Proof, Prover, obstacles};
use flap_anchor::flap_anchor;
use relayout::largest_piece;
pub use relayout::{RelayoutOutcome, labels, relayout_round};
pub use weak_points::weak_points;
use weak_points::weak_points_in;

use crate::brick::{
    Brick, BrickColor, BrickGrid, LayoutIndex, TypeCounts, VoxelColors, sync_world, world_layout,
};
use crate::config::{BrickLibrary, Isolated};
use crate::hidden_column::hidden_column;
use crate::run_state::{PipelineRequest, PipelineState, RunTimes, VoxelData, not_held, reset};
use crate::voxel::VoxelGrid;
use bevy::platform::collections::HashSet;
use bevy::prelude::*;
use reinforce::reinforce_pass;
use std::time::Instant;

/// What the connect stage did and found.
#[derive(Resource, Debug, Clone, Default)]
pub struct ConnectReport {
    /// Connect rounds run.
    pub rounds: usize,
    /// What the rounds did.
    pub outcome: RelayoutOutcome,
    /// Pieces the stage was handed.
    pub components_before: usize,
    /// Pieces it handed on.
    pub components_after: usize,
    /// Articulation bricks of the final layout.
    pub weak_points: Vec<Brick>,
    /// How many the seed's passes alone left.
    pub weak_points_before: usize,
    /// Why no layout can be one piece, when that is provable.
    pub obstacles: Vec<Obstacle>,
    /// Hidden voxels added to hold up parts that could not join otherwise.
    pub bridging_voxels: Vec<IVec3>,
    /// Voxels added on the surface where no hidden column holds a part
    /// that provably cannot join: one under or over a flap.
    pub anchor_voxels: Vec<IVec3>,
    /// Visible voxels that took the colour across a boundary between a
    /// loose part and the main piece (the part's side or the piece's),
    /// since no brick in their own colours joins them.
    pub recolored: Vec<IVec3>,
}

/// What the connect stage keeps between rounds: its proofs over the
/// model's voxels and the weak points it has tried to reinforce.
#[derive(Resource)]
struct ConnectWork {
    prover: Prover,
    weak_tried: HashSet<IVec3>,
    /// No boundary pair could be joined: reinforcing never changes which
    /// pieces there are, so joining is not tried again until a bridge is.
    joins_exhausted: bool,
}

pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<ConnectReport>()
        .add_systems(OnEnter(PipelineState::Load), reset::<ConnectReport>)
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
    let voxels = voxels_of(&index);
    let library = world.resource::<PipelineRequest>().settings.library.clone();
    let (_, components) = labels(&index);
    world.insert_resource(ConnectReport {
        components_before: components,
        components_after: components,
        weak_points_before: weak_points_in(&index).len(),
        obstacles: obstacles(&voxels),
        ..Default::default()
    });
    world.insert_resource(ConnectWork {
        prover: Prover::new(&voxels, &library),
        weak_tried: HashSet::new(),
        joins_exhausted: false,
    });
    world
        .resource_mut::<RunTimes>()
        .0
        .record("connect", start.elapsed());
}

/// Every voxel of the layout.
fn voxels_of(index: &LayoutIndex) -> Vec<IVec3> {
    index
        .keys()
        .flat_map(|k| index.brick(k).cells().collect::<Vec<_>>())
        .collect()
}

/// Leaves out the side-by-side obstacles named by a part that has joined
/// the main piece since: a hook's proof is about its region, which a later
/// part caught in it names again.
fn drop_joined_parts(
    index: &LayoutIndex,
    labels: &[u32],
    count: usize,
    obstacles: &mut Vec<Obstacle>,
) {
    let main = largest_piece(index, labels, count);
    obstacles.retain(|o| {
        o.kind != ObstacleKind::SideBySide
            || index
                .key_at(IVec3::from_array(o.at))
                .is_none_or(|k| labels[k as usize] != main)
    });
}

/// Adds the first bridge column that one of the proven parts has, as 1x1
/// bricks, when the library has enough of them to spare; with `anchors`
/// (parts are not to be kept as they are, `isolated` is not `Keep`), where
/// none has one, a voxel on the surface that ties a flap in
/// (`flap_anchor`).
fn bridge(
    index: &mut LayoutIndex,
    proofs: &[Proof],
    solid: &VoxelGrid,
    library: &BrickLibrary,
    report: &mut ConnectReport,
    anchors: bool,
) -> bool {
    if library.find(UVec3::ONE).is_none() {
        return false;
    }
    let counts = TypeCounts::of(index, library);
    let (labels, count) = labels(index);
    let main = largest_piece(index, &labels, count);
    let settled = |v: IVec3| index.key_at(v).is_some_and(|k| labels[k as usize] == main);
    let units = |c: &Vec<IVec3>| -> Vec<Brick> {
        c.iter()
            .map(|&v| Brick::unit(v, BrickColor::Wildcard))
            .collect()
    };
    let column = proofs
        .iter()
        .filter_map(|p| hidden_column(&p.part, index, solid, settled))
        .find(|c| counts.fits(&units(c)));
    if let Some(column) = column {
        for &v in &column {
            index.insert(Brick::unit(v, BrickColor::Wildcard));
        }
        report.bridging_voxels.extend(column);
        return true;
    }
    // No hidden column: a flap gets one voxel on the surface.
    if !anchors {
        return false;
    }
    let Some(anchor) = proofs
        .iter()
        .filter(|p| p.obstacle.kind == ObstacleKind::SideBySide)
        .filter_map(|p| flap_anchor(&p.part, index, settled))
        .find(|&v| counts.fits(&units(&vec![v])))
    else {
        return false;
    };
    index.insert(Brick::unit(anchor, BrickColor::Wildcard));
    report.anchor_voxels.push(anchor);
    true
}

/// One more joining round once joining in the model's colours is
/// exhausted, with the loose parts' voxels beside the main piece in its
/// colours (`color_yield`), one voxel deep, then deeper while nothing
/// joins; a yield no join used is taken back, the rest are added to
/// `recolored`.
fn join_with_yields(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    colors: &mut VoxelColors,
    outcome: &mut RelayoutOutcome,
    searches: usize,
    prover: &Prover,
    recolored: &mut Vec<IVec3>,
) -> bool {
    let mut tried = false;
    for depth in 1..=MAX_YIELD_DEPTH {
        for side in [Yielding::LoosePart, Yielding::MainPiece] {
            let yields = yielding_voxels(index, colors, depth, side);
            if yields.is_empty() {
                continue;
            }
            tried = true;
            for y in &yields {
                colors.recolor(y.cell, y.to);
            }
            let joined = relayout_round(index, library, colors, outcome, searches, prover);
            for y in &yields {
                if unused(index, y) {
                    colors.recolor(y.cell, y.from);
                } else {
                    recolored.push(y.cell);
                }
            }
            if joined {
                return true;
            }
        }
        if !tried {
            return false;
        }
    }
    false
}

/// How far into a loose part its colour yields at most: three voxels let
/// a brick across the boundary reach the part's bricks above or below
/// where those start a step or two in.
const MAX_YIELD_DEPTH: usize = 3;

/// One round per frame; the last one records the weak points and moves on.
fn connect_round(world: &mut World) {
    let start = Instant::now();
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let mut colors = world.resource::<VoxelColors>().clone();
    let mut index = world_layout(world);
    let mut report = world.resource::<ConnectReport>().clone();
    let mut outcome = report.outcome;
    let connect = settings.config.connect;
    let working = connect.enabled && report.rounds < connect.max_rounds as usize;
    // Loose parts that provably cannot join are named and left alone, or
    // held up by a bridge of hidden voxels.
    let mut work = world
        .remove_resource::<ConnectWork>()
        .expect("entered Connect");
    let found = work.prover.prove_loose(&index);
    let bridged = working
        && connect.bridging
        && !found.is_empty()
        && world
            .resource::<VoxelData>()
            .preprocessed
            .as_ref()
            .is_some_and(|p| {
                let anchors = settings.config.preprocess.isolated() != Isolated::Keep;
                bridge(
                    &mut index,
                    &found,
                    &p.clean,
                    &settings.library,
                    &mut report,
                    anchors,
                )
            });
    if bridged {
        // The voxels changed: every proof starts over.
        work.prover = Prover::new(&voxels_of(&index), &settings.library);
        work.joins_exhausted = false;
        report
            .obstacles
            .retain(|o| o.kind != ObstacleKind::SideBySide);
    } else {
        report
            .obstacles
            .extend(found.into_iter().map(|p| p.obstacle));
    }
    // Parts proven impossible stay apart, but the rest may still join. The
    // work is bounded by a count of window searches, not by time, so the
    // same config and seed give the same layout on any machine.
    // Once nothing more joins, weak points are re-tiled where that removes
    // some.
    let searches = connect.max_searches as usize;
    let mut progressed = bridged;
    if working && !progressed && !work.joins_exhausted {
        progressed = relayout_round(
            &mut index,
            &settings.library,
            &colors,
            &mut outcome,
            searches,
            &work.prover,
        );
        if !progressed {
            let recolored = report.recolored.len();
            progressed = join_with_yields(
                &mut index,
                &settings.library,
                &mut colors,
                &mut outcome,
                searches,
                &work.prover,
                &mut report.recolored,
            );
            if report.recolored.len() > recolored {
                world.insert_resource(colors.clone());
            }
        }
        work.joins_exhausted = !progressed;
    }
    if working && !progressed {
        progressed = reinforce_pass(
            &mut index,
            &settings.library,
            &colors,
            &mut outcome,
            searches,
            connect.max_reinforcements as usize,
            &mut work.weak_tried,
        );
    }
    world.insert_resource(work);
    let layout = index.layout();
    if progressed {
        sync_world(world, &layout);
    }
    let (label, components) = labels(&index);
    report.outcome = outcome;
    report.components_after = components;
    if progressed {
        report.rounds += 1;
    } else {
        report.weak_points = weak_points(&layout);
        drop_joined_parts(&index, &label, components, &mut report.obstacles);
        world
            .resource_mut::<NextState<PipelineState>>()
            .set(PipelineState::Stability);
    }
    world.insert_resource(report);
    let elapsed = start.elapsed();
    world.resource_mut::<RunTimes>().0.add("connect", elapsed);
}
