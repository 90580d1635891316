//! A layout as plain data: what the build command writes, what refinement
//! and the tests work on, and a voxel index over it.

use super::grid_view::{BrickGrid, BrickStore};
use super::{Brick, VoxelColors};
use crate::cell_index::{each_row, index_in, voxel_at};
use crate::config::BrickLibrary;
use glam::{IVec3, UVec3};
use serde::Serialize;

/// Bricks in a grid of `dims` voxels.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Layout {
    /// The grid's size in voxels.
    pub dims: UVec3,
    /// The bricks, which cover disjoint voxels.
    pub bricks: Vec<Brick>,
}

impl Layout {
    /// Bricks in a canonical order (by layer, then z, then x of the pivot),
    /// so equal layouts compare equal however they were built.
    pub fn sorted(mut self) -> Self {
        self.bricks
            .sort_by_key(|b| (b.pos.y, b.pos.z, b.pos.x, b.dims.to_array()));
        self
    }

    /// An index of the bricks by voxel, for edits and look-ups.
    pub fn index(&self) -> LayoutIndex {
        LayoutIndex::new(self.clone())
    }
}

/// No brick at this voxel.
const EMPTY: u32 = u32::MAX;

/// A layout with a voxel → brick index, implementing the automaton's grid
/// traits. Removed bricks leave `None` slots so keys stay stable.
#[derive(Debug, Clone)]
pub struct LayoutIndex {
    dims: UVec3,
    slots: Vec<Option<(Brick, u32)>>,
    /// The key covering each voxel, or `EMPTY`: four bytes a voxel, since
    /// a grid at resolution 256 has ten million of them.
    cells: Vec<u32>,
}

impl LayoutIndex {
    /// Indexes `layout`.
    pub fn new(layout: Layout) -> Self {
        let d = layout.dims;
        let mut index = Self {
            dims: d,
            slots: Vec::with_capacity(layout.bricks.len()),
            cells: vec![EMPTY; (d.x * d.y * d.z) as usize],
        };
        for b in layout.bricks {
            index.insert(b);
        }
        index
    }

    /// Adds a brick; panics if it leaves the grid or overlaps another one,
    /// which is always a bug in the caller.
    pub fn insert(&mut self, brick: Brick) -> u32 {
        let key = self.slots.len() as u32;
        let dims = self.dims;
        each_row(dims, brick.pos, brick.end(), |row| {
            let start = row.start;
            let cells = &mut self.cells[row];
            if let Some(i) = cells.iter().position(|&k| k != EMPTY) {
                panic!("bricks overlap at {}", voxel_at(dims, start + i));
            }
            cells.fill(key);
        });
        self.slots.push(Some((brick, 0)));
        key
    }

    /// Takes the brick `key` out and returns it.
    pub fn remove(&mut self, key: u32) -> Brick {
        let (brick, _) = self.slots[key as usize].take().expect("live brick");
        each_row(self.dims, brick.pos, brick.end(), |row| {
            self.cells[row].fill(EMPTY)
        });
        brick
    }

    /// One past the largest key handed out so far: the length of a table
    /// indexed by key.
    pub fn key_bound(&self) -> usize {
        self.slots.len()
    }

    /// The keys of the bricks still in the index.
    pub fn keys(&self) -> impl Iterator<Item = u32> + '_ {
        self.slots
            .iter()
            .enumerate()
            .filter(|(_, s)| s.is_some())
            .map(|(i, _)| i as u32)
    }

    /// The bricks still in the index as a layout, sorted so the same bricks
    /// give the same layout.
    pub fn layout(&self) -> Layout {
        Layout {
            dims: self.dims,
            bricks: self.slots.iter().flatten().map(|(b, _)| *b).collect(),
        }
        .sorted()
    }

    /// The grid's size in voxels.
    pub fn dims(&self) -> UVec3 {
        self.dims
    }

    /// Whether `c` lies inside the grid.
    pub fn in_grid(&self, c: IVec3) -> bool {
        index_in(self.dims, c).is_some()
    }

    /// Bricks in the index.
    pub fn len(&self) -> usize {
        self.slots.iter().flatten().count()
    }

    /// Whether the index holds no brick.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl BrickGrid for LayoutIndex {
    type Key = u32;

    #[inline]
    fn key_at(&self, c: IVec3) -> Option<u32> {
        index_in(self.dims, c)
            .map(|i| self.cells[i])
            .filter(|&k| k != EMPTY)
    }

    #[inline]
    fn brick(&self, key: u32) -> Brick {
        self.slots[key as usize].expect("live brick").0
    }
}

impl BrickStore for LayoutIndex {
    fn count_failure(&mut self, key: u32) -> u32 {
        let (_, fails) = self.slots[key as usize].as_mut().expect("live brick");
        *fails += 1;
        *fails
    }

    fn merge(&mut self, a: u32, b: u32, merged: Brick) -> u32 {
        self.remove(a);
        self.remove(b);
        self.insert(merged)
    }

    fn split(&mut self, key: u32, colors: &VoxelColors, library: &BrickLibrary) {
        let brick = self.remove(key);
        for piece in super::split_pieces(&brick, library, colors) {
            self.insert(piece);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn index_of(bricks: Vec<Brick>) -> LayoutIndex {
        Layout {
            dims: UVec3::new(4, 3, 5),
            bricks,
        }
        .index()
    }

    #[test]
    fn every_voxel_of_a_brick_names_it_until_it_is_removed() {
        let tall = Brick::wildcard([1, 0, 2], [2, 2, 3]);
        let mut index = index_of(vec![Brick::wildcard([0, 0, 0], [1, 1, 1]), tall]);
        let d = index.dims().as_ivec3();
        let covered = |i: &LayoutIndex| -> Vec<(IVec3, u32)> {
            let mut found = Vec::new();
            for y in 0..d.y {
                for z in 0..d.z {
                    for x in 0..d.x {
                        let c = IVec3::new(x, y, z);
                        if let Some(k) = i.key_at(c) {
                            found.push((c, k));
                        }
                    }
                }
            }
            found
        };
        let mut expected: Vec<(IVec3, u32)> = vec![(IVec3::ZERO, 0)];
        expected.extend(tall.cells().map(|c| (c, 1)));
        expected.sort_by_key(|&(c, _)| (c.y, c.z, c.x));
        assert_eq!(covered(&index), expected);
        assert_eq!(index.remove(1), tall);
        assert_eq!(covered(&index), vec![(IVec3::ZERO, 0)]);
        // Just outside every side, and far off, nothing is found.
        for c in [
            IVec3::new(-1, 0, 0),
            IVec3::new(0, -1, 0),
            IVec3::new(0, 0, -1),
            IVec3::new(4, 0, 0),
            IVec3::new(0, 3, 0),
            IVec3::new(0, 0, 5),
            IVec3::splat(i32::MIN),
        ] {
            assert_eq!(index.key_at(c), None, "{c}");
        }
    }

    #[test]
    #[should_panic(expected = "bricks overlap at [2, 1, 3]")]
    fn an_overlap_names_the_first_voxel_taken() {
        // The second brick's voxels taken by the first begin at (2, 1, 3)
        // in row order (layer, then z, then x).
        index_of(vec![
            Brick::wildcard([2, 1, 3], [2, 1, 2]),
            Brick::wildcard([0, 0, 0], [4, 3, 4]),
        ]);
    }
}
