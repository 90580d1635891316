//! What the automaton's rules need to see of a layout, so that the same
//! pure functions run over the ECS world and over plain test layouts.

use super::Brick;
use glam::IVec3;
use std::hash::Hash;

/// Read access: which brick covers a voxel.
pub trait BrickGrid {
    /// Identifies a brick: an `Entity` in the world, an index in a layout.
    type Key: Copy + Eq + Ord + Hash + std::fmt::Debug;

    fn key_at(&self, c: IVec3) -> Option<Self::Key>;
    fn brick(&self, key: Self::Key) -> Brick;

    fn brick_at(&self, c: IVec3) -> Option<(Self::Key, Brick)> {
        self.key_at(c).map(|k| (k, self.brick(k)))
    }
}

/// Write access for the merge/split phase.
pub trait BrickStore: BrickGrid {
    fn fails(&self, key: Self::Key) -> u32;
    fn set_fails(&mut self, key: Self::Key, fails: u32);
    /// Replaces `a` and `b` by `merged`, which covers exactly their voxels.
    fn merge(&mut self, a: Self::Key, b: Self::Key, merged: Brick) -> Self::Key;
    /// Replaces a brick by 1x1x1 bricks of its colour (Definition 5).
    fn split(&mut self, key: Self::Key);
}
