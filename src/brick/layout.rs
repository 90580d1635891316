//! A layout as plain data: what the build command writes, what refinement
//! and the tests work on, and a voxel index over it.

use super::grid_view::{BrickGrid, BrickStore};
use super::{Brick, VoxelColors};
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

    fn cell(&self, c: IVec3) -> Option<usize> {
        let d = self.dims.as_ivec3();
        (c.cmpge(IVec3::ZERO).all() && c.cmplt(d).all())
            .then(|| ((c.y * d.z + c.z) * d.x + c.x) as usize)
    }

    /// Adds a brick; panics if it leaves the grid or overlaps another one,
    /// which is always a bug in the caller.
    pub fn insert(&mut self, brick: Brick) -> u32 {
        let key = self.slots.len() as u32;
        for c in brick.cells() {
            let i = self.cell(c).expect("brick inside the grid");
            assert!(self.cells[i] == EMPTY, "bricks overlap at {c}");
            self.cells[i] = key;
        }
        self.slots.push(Some((brick, 0)));
        key
    }

    /// Takes the brick `key` out and returns it.
    pub fn remove(&mut self, key: u32) -> Brick {
        let (brick, _) = self.slots[key as usize].take().expect("live brick");
        for c in brick.cells() {
            let i = self.cell(c).expect("inside");
            self.cells[i] = EMPTY;
        }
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
        self.cell(c).is_some()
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

    fn key_at(&self, c: IVec3) -> Option<u32> {
        self.cell(c).map(|i| self.cells[i]).filter(|&k| k != EMPTY)
    }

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

    fn split(&mut self, key: u32, colors: &VoxelColors) {
        let brick = self.remove(key);
        for c in brick.cells() {
            self.insert(Brick::unit(c, colors.color_at(c)));
        }
    }
}
