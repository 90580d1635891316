//! Hollowing a solid model to a shell (the seed's Algorithm 5).
//!
//! Six ray sweeps count, for every voxel, how deep it lies inside the run of
//! occupied voxels seen from each direction. A voxel deeper than that
//! direction's thickness from all six sides is interior and removed, so each
//! side keeps exactly its configured thickness.

use super::grid::VoxelGrid;
use crate::config::ShellThickness;
use glam::UVec3;

pub fn hollow(solid: &VoxelGrid, shell: &ShellThickness) -> VoxelGrid {
    let dims = solid.dims();
    let mut deep = vec![0u8; solid.len()];
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for positive in [true, false] {
            let thickness = shell.for_ray(axis, positive).max(0) as u32;
            for iv in 0..dims[v] {
                for iu in 0..dims[u] {
                    let mut run = 0u32;
                    for step in 0..dims[axis] {
                        let d = if positive {
                            step
                        } else {
                            dims[axis] - 1 - step
                        };
                        let mut c = UVec3::ZERO;
                        c[axis] = d;
                        c[u] = iu;
                        c[v] = iv;
                        let i = solid.index(c);
                        if !solid.get_index(i) {
                            run = 0;
                            continue;
                        }
                        run += 1;
                        if run > thickness {
                            deep[i] += 1;
                        }
                    }
                }
            }
        }
    }
    let mut out = solid.clone();
    for (i, &n) in deep.iter().enumerate() {
        if n == 6 {
            out.set_index(i, false);
        }
    }
    out
}
