//! Solidifying a shell (the seed's Algorithm 2): an empty voxel becomes
//! solid when all six axis rays from it hit an occupied voxel.

use super::grid::VoxelGrid;
use glam::UVec3;

/// Along every grid line the first and last occupied voxel bound what the
/// rays can hit, so the six ray tests become two comparisons per axis and
/// the whole pass is linear in the grid size.
pub fn solidify(shell: &VoxelGrid) -> VoxelGrid {
    let dims = shell.dims();
    let mut enclosed = vec![0u8; shell.len()];
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for iv in 0..dims[v] {
            for iu in 0..dims[u] {
                let at = |d: u32| {
                    let mut c = UVec3::ZERO;
                    c[axis] = d;
                    c[u] = iu;
                    c[v] = iv;
                    c
                };
                let first = (0..dims[axis]).find(|&d| shell.get(at(d)));
                let last = (0..dims[axis]).rev().find(|&d| shell.get(at(d)));
                if let (Some(first), Some(last)) = (first, last) {
                    for d in first + 1..last {
                        enclosed[shell.index(at(d))] += 1;
                    }
                }
            }
        }
    }
    let mut out = shell.clone();
    for (i, &n) in enclosed.iter().enumerate() {
        if n == 3 {
            out.set_index(i, true);
        }
    }
    out
}
