//! Repairs of what would fall, one a round, each kept only when the
//! largest share of capacity falls (or a part that could not be held can
//! be) and the pieces do not multiply: re-tiling around a joint over
//! capacity so more studs hold it, a column of hidden voxels under (or
//! over) its upper brick, and, where the config allows, a column of
//! support voxels from a part that tips down to the table.

use super::analysis::{Analysis, analyze};
use super::body::bodies_of;
use super::forces::{Exactness, over_capacity};
use super::tipping::Balance;
use crate::brick::{Brick, BrickColor, BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::{BrickLibrary, Physics, Support};
use crate::connectivity::brick_components;
use crate::hidden_column::hidden_column;
use crate::retile::{AroundSearch, retile_around, shared_studs};
use crate::voxel::VoxelGrid;
use glam::{DVec2, IVec3};

/// Search of one window around a joint: a quick look, each candidate is
/// judged by a whole analysis.
const SEARCH: AroundSearch = AroundSearch {
    budget: 2_000,
    candidates: 4,
    checked: 2,
};

/// What a repair round works on.
pub struct RepairInput<'a> {
    /// The sizes a re-tiling may use, with their quantities.
    pub library: &'a BrickLibrary,
    /// The voxels' colours, which re-tiled bricks keep.
    pub colors: &'a VoxelColors,
    /// The force model's constants.
    pub physics: &'a Physics,
    /// What the sculpture stands on.
    pub support: Support,
    /// The model's solid voxels, for hidden columns; `None`: none added.
    pub solid: Option<&'a VoxelGrid>,
    /// Whether voxels may be added below a foot to reach the ground.
    pub ground_supports: bool,
}

/// What one round did.
#[derive(Debug, Clone, PartialEq)]
pub enum Repair {
    /// Re-tiled around the joint at this place (studs, plates).
    Retiled([i32; 3]),
    /// Added these hidden voxels under or over a joint.
    Hidden(Vec<IVec3>),
    /// Added these voxels below a part down to the table.
    Ground(Vec<IVec3>),
}

/// A measure of how far from standing: parts that cannot be held, then
/// the largest share of capacity (lower is better).
fn badness(a: &Analysis) -> (usize, f64) {
    (a.unheld.len(), a.max_utilisation.unwrap_or(f64::INFINITY))
}

/// Analyses the layout in `index`.
pub fn analyze_index(index: &LayoutIndex, input: &RepairInput) -> Option<Analysis> {
    let layout = index.layout();
    let bodies = bodies_of(&layout, input.library, input.physics);
    analyze(&bodies, input.support, input.physics, Exactness::Bound).ok()
}

fn pieces(index: &LayoutIndex) -> usize {
    brick_components(&index.layout()).count()
}

/// What one round came to.
#[derive(Debug, Clone, PartialEq)]
pub enum RoundOutcome {
    /// A repair was kept; the analysis after it.
    Repaired(Repair, Analysis),
    /// A joint (or part) was tried and nothing helped; others remain.
    Unchanged,
    /// Nothing is left to try.
    Exhausted,
}

/// One round: the worst joint over capacity not in `tried` (or, once none
/// is left and the config allows, the first part that tips) is worked on
/// and added to `tried`, so each is tried once and a round costs a few
/// analyses at most.
pub fn repair_round(
    index: &mut LayoutIndex,
    current: &Analysis,
    input: &RepairInput,
    tried: &mut Vec<[i32; 3]>,
) -> RoundOutcome {
    let layout = index.layout();
    let pieces_before = pieces(index);
    let mut best: Option<Analysis> = None;
    let better = |index: &LayoutIndex, best: &mut Option<Analysis>| -> bool {
        if pieces(index) > pieces_before {
            return false;
        }
        match analyze_index(index, input) {
            Some(a) if badness(&a) < badness(current) => {
                *best = Some(a);
                true
            }
            _ => false,
        }
    };
    let next = current
        .joints
        .iter()
        .take_while(|j| over_capacity(j.utilisation))
        .find(|j| !tried.contains(&j.at));
    if let Some(joint) = next {
        tried.push(joint.at);
        let bricks: Vec<Brick> = joint
            .lower
            .into_iter()
            .chain([joint.upper])
            .map(|b| layout.bricks[b])
            .collect();
        let counts = TypeCounts::of(index, input.library);
        for b in &bricks {
            let Some(key) = index.key_at(b.pos).filter(|&k| index.brick(k) == *b) else {
                continue;
            };
            let kept = retile_around(
                index,
                key,
                input.library,
                input.colors,
                &counts,
                &SEARCH,
                shared_studs,
                |index, _| better(index, &mut best),
            );
            if kept && let Some(a) = best {
                return RoundOutcome::Repaired(Repair::Retiled(joint.at), a);
            }
        }
        if let Some(solid) = input.solid {
            let upper = layout.bricks[joint.upper];
            let part: Vec<IVec3> = upper.cells().collect();
            if let Some(column) = hidden_column(&part, index, solid, |_| true)
                && add_column(index, &column, input.library, BrickColor::Wildcard)
            {
                if better(index, &mut best)
                    && let Some(a) = best
                {
                    return RoundOutcome::Repaired(Repair::Hidden(column), a);
                }
                remove_column(index, &column);
            }
        }
        return RoundOutcome::Unchanged;
    }
    if input.ground_supports && input.support == Support::Table && !current.unheld.is_empty() {
        let u = &current.unheld[0];
        let key = tried_key(u.at);
        if !tried.contains(&key) {
            tried.push(key);
            if let Some(column) = ground_column(index, &layout, &u.piece, input)
                && add_column(index, &column, input.library, BrickColor::Wildcard)
            {
                if better(index, &mut best)
                    && let Some(a) = best
                {
                    return RoundOutcome::Repaired(Repair::Ground(column), a);
                }
                remove_column(index, &column);
            }
            return RoundOutcome::Unchanged;
        }
    }
    RoundOutcome::Exhausted
}

/// A key for a part in `tried`, apart from joints' (those lie on planes
/// at or above the first layer's top).
fn tried_key(at: [i32; 3]) -> [i32; 3] {
    [at[0], -1 - at[1], at[2]]
}

/// Adds 1x1 bricks at `column` when the stock has them.
fn add_column(
    index: &mut LayoutIndex,
    column: &[IVec3],
    library: &BrickLibrary,
    color: BrickColor,
) -> bool {
    let units: Vec<Brick> = column.iter().map(|&v| Brick::unit(v, color)).collect();
    if library.find(glam::UVec3::ONE).is_none()
        || !TypeCounts::of(index, library).fits(&units)
        || column
            .iter()
            .any(|&v| !index.in_grid(v) || index.key_at(v).is_some())
    {
        return false;
    }
    for b in units {
        index.insert(b);
    }
    true
}

fn remove_column(index: &mut LayoutIndex, column: &[IVec3]) {
    for &v in column {
        if let Some(k) = index.key_at(v) {
            index.remove(k);
        }
    }
}

/// A column of empty voxels from under a brick of the part down to the
/// table: under the voxel nearest the part's centre of mass that has
/// nothing below it all the way down (the shortest such column on ties).
fn ground_column(
    index: &LayoutIndex,
    layout: &crate::brick::Layout,
    part: &[usize],
    input: &RepairInput,
) -> Option<Vec<IVec3>> {
    let bodies = bodies_of(layout, input.library, input.physics);
    let centre = Balance::of(&bodies, part, input.physics.plate_height()).centre;
    let mut best: Option<((i64, i32), Vec<IVec3>)> = None;
    for &i in part {
        let b = layout.bricks[i];
        if b.pos.y == 0 {
            continue;
        }
        for foot in b.footprint_at(b.pos.y) {
            let column: Vec<IVec3> = (0..b.pos.y).rev().map(|y| foot.with_y(y)).collect();
            if column.iter().any(|&v| index.key_at(v).is_some()) {
                continue;
            }
            let d = DVec2::new(foot.x as f64 + 0.5, foot.z as f64 + 0.5) - centre;
            let rank = ((d.length() * 1000.0) as i64, b.pos.y);
            if best.as_ref().is_none_or(|(r, _)| rank < *r) {
                best = Some((rank, column));
            }
        }
    }
    best.map(|(_, c)| c)
}
