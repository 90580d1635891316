//! The components that make a brick an entity.

use super::{Brick, BrickColor};
use bevy::prelude::*;

/// The brick's pivot: its lowest-corner voxel.
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq)]
pub struct GridPos(pub IVec3);

/// Extent along x, y, z in voxels (width, height, length).
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq)]
pub struct BrickDims(pub UVec3);

/// The filter for bricks placed since a system last looked: spawned, or
/// reshaped in place by a merge (which keeps the first brick's entity), so
/// `Added` alone would miss most new bricks of the automaton.
pub type Placed = Changed<BrickDims>;

/// How often this brick's merges have failed (the seed's mergeFailCount).
#[derive(Component, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MergeFails(pub u32);

/// Phase 1's choice: the voxel probed in the best merge direction, whose
/// brick this one wants to merge with; `None` when no merge is possible.
#[derive(Component, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BestMerge(pub Option<IVec3>);

/// The brick's energy where it lies (the seed's Definition 6), once the
/// score phase has computed it. It depends on the bricks directly above
/// and below, which no time step changes while the library's bricks are
/// all one layer tall, so the score phase computes it once per brick and
/// layer instead of once per step; `None` until then.
#[derive(Component, Debug, Clone, Copy, Default, PartialEq)]
pub struct BrickEnergy(pub Option<f64>);

/// Marks the bricks of the layer the automaton is working on.
#[derive(Component, Debug, Clone, Copy, Default)]
pub struct ActiveLayer;

/// Everything a freshly placed brick carries.
#[derive(Bundle, Debug, Clone)]
pub struct BrickBundle {
    /// The brick's lowest corner.
    pub pos: GridPos,
    /// Its size in voxels.
    pub dims: BrickDims,
    /// Its colour.
    pub color: BrickColor,
    /// A new brick has failed no merge yet.
    pub fails: MergeFails,
    /// A new brick has probed for no merge yet.
    pub best: BestMerge,
    /// A new brick's energy is not known yet.
    pub energy: BrickEnergy,
}

impl BrickBundle {
    /// The components of `brick`, with fresh counters.
    pub fn new(brick: Brick) -> Self {
        Self {
            pos: GridPos(brick.pos),
            dims: BrickDims(brick.dims),
            color: brick.color,
            fails: MergeFails(0),
            best: BestMerge(None),
            energy: BrickEnergy(None),
        }
    }
}
