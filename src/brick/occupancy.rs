//! The seed's pointer matrix Pm: for every voxel, the brick covering it.

use super::{Brick, BrickColor, BrickGrid};
use crate::cell_index::{each_row, index_in, voxel_at};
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

    /// The brick entity at `c`; `None` outside the grid or where no brick is.
    #[inline]
    pub fn get(&self, c: IVec3) -> Option<Entity> {
        index_in(self.dims, c).and_then(|i| self.cells[i])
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
        each_row(self.dims, brick.pos, brick.end(), |row| {
            self.cells[row].fill(entity)
        });
    }

    /// The brick of an entity the matrix points at (any other entity's
    /// answer is meaningless).
    #[inline]
    pub fn brick(&self, entity: Entity) -> Brick {
        self.bricks[entity.index_u32() as usize]
    }

    /// Every (voxel, brick) pair, in index order.
    pub fn iter(&self) -> impl Iterator<Item = (IVec3, Entity)> + '_ {
        self.cells
            .iter()
            .enumerate()
            .filter_map(move |(i, e)| e.map(|e| (voxel_at(self.dims, i).as_ivec3(), e)))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn voxels_inside_are_found_and_every_side_outside_is_not() {
        let dims = UVec3::new(3, 2, 4);
        let mut occupancy = Occupancy::new(dims);
        let entity = World::new().spawn_empty().id();
        occupancy.place(&Brick::wildcard([0, 0, 0], [3, 2, 4]), entity);
        let d = dims.as_ivec3();
        for y in -1..=d.y {
            for z in -1..=d.z {
                for x in -1..=d.x {
                    let c = IVec3::new(x, y, z);
                    let inside =
                        (0..d.x).contains(&x) && (0..d.y).contains(&y) && (0..d.z).contains(&z);
                    assert_eq!(occupancy.get(c), inside.then_some(entity), "{c}");
                }
            }
        }
        // Far outside, and coordinates whose wrap would land inside a
        // smaller grid, too.
        for c in [
            IVec3::MIN,
            IVec3::MAX,
            IVec3::new(i32::MIN, 0, 0),
            IVec3::new(0, -4, 0),
        ] {
            assert_eq!(occupancy.get(c), None, "{c}");
        }
        // The row layout: each voxel is its own cell.
        occupancy.remove(&Brick::wildcard([1, 1, 2], [1, 1, 1]));
        let left: Vec<IVec3> = occupancy.iter().map(|(c, _)| c).collect();
        assert_eq!(left.len(), 23);
        assert!(!left.contains(&IVec3::new(1, 1, 2)));
    }
}
