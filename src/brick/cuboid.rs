use super::BrickColor;
use glam::{IVec3, UVec3};
use serde::Serialize;

/// A brick as plain data: the pivot (its lowest-corner voxel), its extent
/// along x, y, z (width, height, length in the seed's Definition 3) and its
/// colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub struct Brick {
    /// The lowest corner, in voxels (y up).
    pub pos: IVec3,
    /// The size in voxels: width along x, height, length along z.
    pub dims: UVec3,
    /// The colour, or a wildcard for a hidden brick.
    pub color: BrickColor,
}

/// A horizontal axis, for a brick's long direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Along x.
    X,
    /// Along z.
    Z,
}

impl Brick {
    /// A brick of no particular colour from plain coordinates: the
    /// shorthand for layouts written out by hand.
    pub fn wildcard(pos: [i32; 3], dims: [u32; 3]) -> Self {
        Self {
            pos: IVec3::from_array(pos),
            dims: UVec3::from_array(dims),
            color: BrickColor::Wildcard,
        }
    }

    /// A 1x1 brick at `pos`: what every voxel starts as.
    pub fn unit(pos: IVec3, color: BrickColor) -> Self {
        Self {
            pos,
            dims: UVec3::ONE,
            color,
        }
    }

    /// One past the last voxel along each axis.
    pub fn end(&self) -> IVec3 {
        self.pos + self.dims.as_ivec3()
    }

    /// Every voxel the brick covers.
    pub fn cells(&self) -> impl Iterator<Item = IVec3> + '_ {
        let (p, d) = (self.pos, self.dims.as_ivec3());
        (0..d.y).flat_map(move |y| {
            (0..d.z).flat_map(move |z| (0..d.x).map(move |x| p + IVec3::new(x, y, z)))
        })
    }

    /// The (x, z) voxels of the footprint at layer `y`.
    pub fn footprint_at(&self, y: i32) -> impl Iterator<Item = IVec3> + '_ {
        let (p, d) = (self.pos, self.dims.as_ivec3());
        (0..d.z).flat_map(move |z| (0..d.x).map(move |x| IVec3::new(p.x + x, y, p.z + z)))
    }

    /// Studs on top: width times length.
    pub fn area(&self) -> u32 {
        self.dims.x * self.dims.z
    }

    /// Voxels covered.
    pub fn volume(&self) -> u32 {
        self.dims.x * self.dims.y * self.dims.z
    }

    /// The longest horizontal axis; `None` for square footprints (1x1, 2x2),
    /// which have no direction for the masonry term.
    pub fn long_axis(&self) -> Option<Axis> {
        match self.dims.x.cmp(&self.dims.z) {
            std::cmp::Ordering::Greater => Some(Axis::X),
            std::cmp::Ordering::Less => Some(Axis::Z),
            std::cmp::Ordering::Equal => None,
        }
    }
}
