//! The seed's pointer matrix Pm: for every voxel, the brick covering it.

use bevy::prelude::*;

/// The pointer matrix of the seed (Figure 3.17): which brick entity
/// covers each voxel of the grid.
#[derive(Resource, Debug, Clone, Default)]
pub struct Occupancy {
    dims: UVec3,
    cells: Vec<Option<Entity>>,
}

impl Occupancy {
    /// An empty matrix of `dims` voxels.
    pub fn new(dims: UVec3) -> Self {
        Self {
            dims,
            cells: vec![None; (dims.x * dims.y * dims.z) as usize],
        }
    }

    /// The grid's size in voxels.
    pub fn dims(&self) -> UVec3 {
        self.dims
    }

    #[inline]
    fn index(&self, c: IVec3) -> Option<usize> {
        let d = self.dims.as_ivec3();
        if c.cmplt(IVec3::ZERO).any() || c.cmpge(d).any() {
            return None;
        }
        Some(((c.y * d.z + c.z) * d.x + c.x) as usize)
    }

    /// The brick entity at `c`; `None` outside the grid or where no brick is.
    #[inline]
    pub fn get(&self, c: IVec3) -> Option<Entity> {
        self.index(c).and_then(|i| self.cells[i])
    }

    /// Points every voxel of `cells` at `entity` (or clears them).
    pub fn fill(&mut self, cells: impl Iterator<Item = IVec3>, entity: Option<Entity>) {
        for c in cells {
            let i = self.index(c).expect("brick inside the grid");
            self.cells[i] = entity;
        }
    }

    /// Every (voxel, brick) pair, in index order.
    pub fn iter(&self) -> impl Iterator<Item = (IVec3, Entity)> + '_ {
        let d = self.dims.as_ivec3();
        self.cells.iter().enumerate().filter_map(move |(i, e)| {
            let i = i as i32;
            e.map(|e| (IVec3::new(i % d.x, i / (d.x * d.z), (i / d.x) % d.z), e))
        })
    }

    /// Distinct bricks reaching into layer `y` (in entity order).
    pub fn bricks_in_layer(&self, y: i32) -> Vec<Entity> {
        let d = self.dims.as_ivec3();
        if y < 0 || y >= d.y {
            return Vec::new();
        }
        let start = (y * d.z * d.x) as usize;
        let mut found: Vec<Entity> = self.cells[start..start + (d.z * d.x) as usize]
            .iter()
            .flatten()
            .copied()
            .collect();
        found.sort_unstable();
        found.dedup();
        found
    }
}
