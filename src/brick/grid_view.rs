//! What the automaton's rules need to see of a layout, so that the same
//! pure functions run over the ECS world and over plain test layouts.

use super::{Brick, VoxelColors};
use crate::config::BrickLibrary;
use glam::IVec3;
use std::hash::Hash;

/// Read access: which brick covers a voxel.
pub trait BrickGrid {
    /// Identifies a brick: an `Entity` in the world, an index in a layout.
    type Key: Copy + Eq + Ord + Hash + std::fmt::Debug;

    /// The brick covering voxel `c`, if any.
    fn key_at(&self, c: IVec3) -> Option<Self::Key>;
    /// The brick named by `key`.
    fn brick(&self, key: Self::Key) -> Brick;

    /// The brick covering voxel `c` with its key, if any.
    fn brick_at(&self, c: IVec3) -> Option<(Self::Key, Brick)> {
        self.key_at(c).map(|k| (k, self.brick(k)))
    }

    /// The distinct bricks touching `brick`'s four sides (the horizontal
    /// neighbourhood of the seed's Definition 3), in probe order.
    fn horizontal_neighbours(&self, brick: &Brick) -> Vec<Self::Key> {
        let (p, e) = (brick.pos, brick.end());
        let mut out: Vec<Self::Key> = Vec::new();
        let mut add = |c: IVec3| {
            if let Some(k) = self.key_at(c)
                && !out.contains(&k)
            {
                out.push(k);
            }
        };
        for y in p.y..e.y {
            for x in p.x..e.x {
                add(IVec3::new(x, y, p.z - 1));
                add(IVec3::new(x, y, e.z));
            }
            for z in p.z..e.z {
                add(IVec3::new(p.x - 1, y, z));
                add(IVec3::new(e.x, y, z));
            }
        }
        out
    }

    /// The distinct bricks directly above and below `brick` (Definition 2).
    fn vertical_neighbours(&self, brick: &Brick) -> Vec<Self::Key> {
        let mut out: Vec<Self::Key> = Vec::new();
        self.vertical_neighbours_into(brick, &mut out);
        out
    }

    /// [`Self::vertical_neighbours`] appended to `out`, for a caller that
    /// builds one list for many bricks.
    fn vertical_neighbours_into(&self, brick: &Brick, out: &mut Vec<Self::Key>) {
        let first = out.len();
        for y in [brick.pos.y - 1, brick.end().y] {
            self.footprint_runs(brick, y, |k| {
                if !out[first..].contains(&k) {
                    out.push(k);
                }
            });
        }
    }

    /// Calls `each` with the brick of every run of voxels of layer `y`
    /// under `brick`'s footprint, row by row: a brick covering several
    /// voxels of a row comes once for them, found without a search (it may
    /// come again in another row). Neighbour lists and energies look at
    /// every brick's footprint above and below.
    #[inline]
    fn footprint_runs(&self, brick: &Brick, y: i32, mut each: impl FnMut(Self::Key)) {
        let (p, e) = (brick.pos, brick.end());
        for z in p.z..e.z {
            let mut last = None;
            for x in p.x..e.x {
                let k = self.key_at(IVec3::new(x, y, z));
                if k != last {
                    last = k;
                    if let Some(k) = k {
                        each(k);
                    }
                }
            }
        }
    }
}

/// Write access for the merge/split phase.
pub trait BrickStore: BrickGrid {
    /// Counts one more failed merge of the brick and returns how many have
    /// failed (the seed's mergeFailCount): one look-up, not a read and a
    /// write, as it runs for most cells of every time step.
    fn count_failure(&mut self, key: Self::Key) -> u32;
    /// Replaces `a` and `b` by `merged`, which covers exactly their voxels.
    fn merge(&mut self, a: Self::Key, b: Self::Key, merged: Brick) -> Self::Key;
    /// Replaces a brick by 1x1 bricks (Definition 5; `split_pieces`), each
    /// in the colour its voxels must keep: a hidden voxel is the wildcard
    /// again.
    fn split(&mut self, key: Self::Key, colors: &VoxelColors, library: &BrickLibrary);
}
