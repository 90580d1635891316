//! The seed's pointer matrix Pm: for every voxel, the brick covering it.

use super::{Brick, BrickColor, BrickGrid};
use bevy::prelude::*;

/// The pointer matrix of the seed (Figure 3.17): which brick entity
/// covers each voxel of the grid, and beside it each placed entity's brick.
///
/// The brick table is a copy of the entities' position, size and colour
/// components, kept by [`place`](Self::place): the automaton looks up a
/// neighbour's brick several times per cell per time step, and an index
/// into a list costs a fraction of a query's lookup.
#[derive(Resource, Debug, Clone, Default)]
pub struct Occupancy {
    dims: UVec3,
    cells: Vec<Option<Entity>>,
    /// The brick last placed for each entity, by entity index.
    bricks: Vec<Brick>,
}

impl Occupancy {
    /// An empty matrix of `dims` voxels.
    pub fn new(dims: UVec3) -> Self {
        Self {
            dims,
            cells: vec![None; (dims.x * dims.y * dims.z) as usize],
            bricks: Vec::new(),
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

    /// Points every voxel of `brick` at `entity`, whose brick it now is.
    pub fn place(&mut self, brick: &Brick, entity: Entity) {
        self.fill(brick, Some(entity));
        let i = entity.index_u32() as usize;
        if self.bricks.len() <= i {
            self.bricks
                .resize(i + 1, Brick::unit(IVec3::ZERO, BrickColor::Wildcard));
        }
        self.bricks[i] = *brick;
    }

    /// Clears every voxel of `brick`.
    pub fn remove(&mut self, brick: &Brick) {
        self.fill(brick, None);
    }

    /// Row by row: a merge places a brick, so this runs several times per
    /// cell per time step.
    fn fill(&mut self, brick: &Brick, entity: Option<Entity>) {
        let (p, e, d) = (brick.pos, brick.end(), self.dims.as_ivec3());
        assert!(
            p.cmpge(IVec3::ZERO).all() && e.cmple(d).all(),
            "brick inside the grid"
        );
        for y in p.y..e.y {
            for z in p.z..e.z {
                let row = ((y * d.z + z) * d.x) as usize;
                self.cells[row + p.x as usize..row + e.x as usize].fill(entity);
            }
        }
    }

    /// The brick of an entity the matrix points at (any other entity's
    /// answer is meaningless).
    #[inline]
    pub fn brick(&self, entity: Entity) -> Brick {
        self.bricks[entity.index_u32() as usize]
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

/// The world as the automaton's rules see it: the matrix for which brick
/// covers a voxel, its table for the brick itself.
impl BrickGrid for Occupancy {
    type Key = Entity;

    #[inline]
    fn key_at(&self, c: IVec3) -> Option<Entity> {
        self.get(c)
    }

    #[inline]
    fn brick(&self, key: Entity) -> Brick {
        Occupancy::brick(self, key)
    }
}
