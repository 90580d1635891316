//! Where a voxel of a box-shaped grid lies in memory: layer by layer, row
//! by row (y, then z, then x), the order the voxel grids, the pointer
//! matrix and the layout index all keep.

use glam::{IVec3, UVec3};
use std::ops::Range;

/// The memory index of voxel `c` of a grid of `dims`, which must lie in it.
#[inline]
pub(crate) fn index_of(dims: UVec3, c: UVec3) -> usize {
    ((c.y as usize * dims.z as usize) + c.z as usize) * dims.x as usize + c.x as usize
}

/// The memory index of voxel `c`, or `None` outside the grid. A negative
/// coordinate wraps to a number past any side, so one unsigned comparison
/// an axis checks both ends (the automaton and the connect stage's searches
/// look up millions of voxels).
#[inline]
pub(crate) fn index_in(dims: UVec3, c: IVec3) -> Option<usize> {
    let (x, y, z) = (c.x as u32, c.y as u32, c.z as u32);
    if x >= dims.x || y >= dims.y || z >= dims.z {
        return None;
    }
    Some(index_of(dims, UVec3::new(x, y, z)))
}

/// The voxel at memory index `i`.
#[inline]
pub(crate) fn voxel_at(dims: UVec3, i: usize) -> UVec3 {
    let (nx, nz) = (dims.x as usize, dims.z as usize);
    UVec3::new(
        (i % nx) as u32,
        (i / (nx * nz)) as u32,
        ((i / nx) % nz) as u32,
    )
}

/// Calls `each` with every row of memory indices the box from `lo` up to
/// (not including) `hi` covers, in memory order; panics if the box leaves
/// the grid, which is always a bug in the caller (a brick placed outside
/// its grid). Every placed or removed brick fills its rows through it.
#[inline]
pub(crate) fn each_row(dims: UVec3, lo: IVec3, hi: IVec3, mut each: impl FnMut(Range<usize>)) {
    assert!(
        lo.cmpge(IVec3::ZERO).all() && hi.cmple(dims.as_ivec3()).all(),
        "brick inside the grid"
    );
    let (lo, hi) = (lo.as_uvec3(), hi.as_uvec3());
    for y in lo.y..hi.y {
        for z in lo.z..hi.z {
            let row = index_of(dims, UVec3::new(0, y, z));
            each(row + lo.x as usize..row + hi.x as usize);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_run_x_then_z_then_y_and_invert() {
        let dims = UVec3::new(3, 4, 5);
        for i in 0..60 {
            assert_eq!(index_of(dims, voxel_at(dims, i)), i);
        }
        assert_eq!(index_of(dims, UVec3::new(1, 0, 0)), 1);
        assert_eq!(index_of(dims, UVec3::new(0, 0, 1)), 3);
        assert_eq!(index_of(dims, UVec3::new(0, 1, 0)), 15);
        // Just outside every side, and far off, is no index.
        for c in [
            IVec3::new(-1, 0, 0),
            IVec3::new(0, -1, 0),
            IVec3::new(0, 0, -1),
            IVec3::new(3, 0, 0),
            IVec3::new(0, 4, 0),
            IVec3::new(0, 0, 5),
            IVec3::MIN,
            IVec3::MAX,
        ] {
            assert_eq!(index_in(dims, c), None, "{c}");
        }
        assert_eq!(index_in(dims, IVec3::new(2, 3, 4)), Some(59));
    }

    #[test]
    fn a_box_covers_its_rows_and_nothing_else() {
        let dims = UVec3::new(3, 4, 5);
        let mut rows: Vec<Range<usize>> = Vec::new();
        each_row(dims, IVec3::new(1, 1, 2), IVec3::new(3, 3, 3), |r| {
            rows.push(r)
        });
        // Layers 1 and 2, row z = 2 of each, x from 1 to 3.
        assert_eq!(rows, vec![22..24, 37..39]);
    }

    #[test]
    #[should_panic(expected = "brick inside the grid")]
    fn a_box_past_a_side_is_a_bug() {
        each_row(
            UVec3::new(3, 4, 5),
            IVec3::ZERO,
            IVec3::new(4, 1, 1),
            |_| {},
        );
    }
}
