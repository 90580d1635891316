//! Hollowing a solid model to a shell (the seed's Algorithm 5).
//!
//! Six ray sweeps count, for every voxel, how deep it lies inside the run of
//! occupied voxels seen from each direction. A voxel deeper than that
//! direction's thickness from all six sides is interior and removed, so each
//! side keeps exactly its configured thickness.
//!
//! Every sweep walks the grid in memory order (layer, row, column), keeping
//! one run length per ray, so a grid of ten million voxels is read six
//! times from start to end (or end to start) rather than along strides.

use super::grid::VoxelGrid;
use crate::config::ShellThickness;

pub fn hollow(solid: &VoxelGrid, shell: &ShellThickness) -> VoxelGrid {
    let d = solid.dims();
    let (nx, ny, nz) = (d.x as usize, d.y as usize, d.z as usize);
    let mut deep = vec![0u8; solid.len()];
    let thickness = |axis: usize, positive: bool| shell.for_ray(axis, positive).max(0) as u32;
    let mut sweep = Sweep {
        solid,
        deep: &mut deep,
    };
    for positive in [true, false] {
        // Along x: each row is contiguous.
        let t = thickness(0, positive);
        for row in 0..ny * nz {
            let mut run = 0;
            for x in ordered(nx, positive) {
                sweep.step(row * nx + x, &mut run, t);
            }
        }
        // Along z: one run per column of the layer.
        let t = thickness(2, positive);
        let mut runs = vec![0u32; nx];
        for y in 0..ny {
            runs.fill(0);
            for z in ordered(nz, positive) {
                for (x, run) in runs.iter_mut().enumerate() {
                    sweep.step((y * nz + z) * nx + x, run, t);
                }
            }
        }
        // Along y: one run per voxel of a layer.
        let t = thickness(1, positive);
        let mut runs = vec![0u32; nx * nz];
        for y in ordered(ny, positive) {
            for (j, run) in runs.iter_mut().enumerate() {
                sweep.step(y * nx * nz + j, run, t);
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

/// `0..n`, upward or downward.
fn ordered(n: usize, upward: bool) -> Box<dyn Iterator<Item = usize>> {
    if upward {
        Box::new(0..n)
    } else {
        Box::new((0..n).rev())
    }
}

/// One ray's step: the run of occupied voxels so far, and the depth count.
struct Sweep<'a> {
    solid: &'a VoxelGrid,
    deep: &'a mut [u8],
}

impl Sweep<'_> {
    #[inline]
    fn step(&mut self, i: usize, run: &mut u32, thickness: u32) {
        if self.solid.get_index(i) {
            *run += 1;
            if *run > thickness {
                self.deep[i] += 1;
            }
        } else {
            *run = 0;
        }
    }
}
