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

use super::components::{NEIGHBOURS_6, components};
use super::grid::VoxelGrid;
use crate::config::ShellThickness;

/// The shell of `solid`: voxels within `shell`'s thickness of the
/// outside, seen along each axis.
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

/// Joins back the parts of `shell` that hollowing cut off `solid` (a stem
/// under a cap loses its top when the cap's inside goes): from each
/// loose part, the shortest path of removed interior voxels that ends on
/// top of (or under) the rest is put back, so a brick on the path holds
/// the part. Those voxels are hidden inside the solid, so the surface
/// never changes. A part no such path reaches touches the rest only side
/// by side (where no brick holds it) or not at all; with `remove_loose` it
/// is dropped, as cleaning drops loose parts, and so is a shard of fewer
/// than `MIN_REJOINED` voxels. Returns the voxels put back and dropped.
pub fn reconnect(shell: &mut VoxelGrid, solid: &VoxelGrid, remove_loose: bool) -> (usize, usize) {
    let (mut added, mut dropped) = (0, 0);
    // A voxel of each part that no path leaves (the solid itself is apart
    // there), so it is not tried again.
    let mut stuck: Vec<usize> = Vec::new();
    loop {
        let comps = components(shell);
        let stuck_parts: Vec<u32> = stuck.iter().filter_map(|&i| comps.labels[i]).collect();
        // The smallest part first walks to anything else of the shell.
        let Some(part) = (1..comps.sizes.len() as u32)
            .rev()
            .find(|p| !stuck_parts.contains(p))
        else {
            return (added, dropped);
        };
        let small = comps.sizes[part as usize] < MIN_REJOINED;
        let path = if small && remove_loose {
            None
        } else {
            shortest_path(shell, solid, &comps.labels, part)
        };
        match path {
            Some(path) => {
                for i in &path {
                    shell.set_index(*i, true);
                }
                added += path.len();
            }
            None if remove_loose => {
                for (i, l) in comps.labels.iter().enumerate() {
                    if *l == Some(part) {
                        shell.set_index(i, false);
                        dropped += 1;
                    }
                }
            }
            None => {
                let first = comps.labels.iter().position(|l| *l == Some(part));
                stuck.extend(first);
            }
        }
    }
}

/// Cut-off parts smaller than this are shards of the shell, not features
/// of the model: they are dropped rather than joined, since tying a shard
/// to the rest by a thin column takes bricks the connect stage can rarely
/// place.
const MIN_REJOINED: usize = 27;

/// Breadth-first through `solid`'s voxels that are not in `shell`, from the
/// voxels labelled `part` to a voxel of the rest of the shell directly
/// above or below; the voxels in between.
fn shortest_path(
    shell: &VoxelGrid,
    solid: &VoxelGrid,
    labels: &[Option<u32>],
    part: u32,
) -> Option<Vec<usize>> {
    const NONE: u32 = u32::MAX;
    let mut from = vec![NONE; shell.len()];
    let mut queue = std::collections::VecDeque::new();
    for (i, l) in labels.iter().enumerate() {
        if *l == Some(part) {
            from[i] = i as u32;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        let c = shell.coord(i).as_ivec3();
        for d in NEIGHBOURS_6 {
            let n = c + d;
            if !solid.get_signed(n) {
                continue;
            }
            let j = shell.index(n.as_uvec3());
            if from[j] != NONE {
                continue;
            }
            if shell.get_index(j) && labels[j] != Some(part) && d.y == 0 {
                continue; // beside the rest: no brick holds that
            }
            from[j] = i as u32;
            if shell.get_index(j) {
                // Reached another part: walk back to the start.
                let mut path = Vec::new();
                let mut k = i;
                while labels[k] != Some(part) {
                    path.push(k);
                    k = from[k] as usize;
                }
                return Some(path);
            }
            queue.push_back(j);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

    #[test]
    fn a_stem_cut_off_under_a_cap_is_joined_back() {
        // A 3 × 4 × 3 stem under an 8 × 3 × 8 cap: hollowing with shell 1
        // empties the cap's inside and the stem's core, so the stem's ring
        // no longer touches the cap.
        let dims = UVec3::new(8, 7, 8);
        let mut solid = VoxelGrid::new(dims);
        for c in (0..dims.x * dims.y * dims.z).map(|i| UVec3::new(i % 8, i / 64, (i / 8) % 8)) {
            let stem = c.y < 4 && (3..6).contains(&c.x) && (3..6).contains(&c.z);
            if stem || c.y >= 4 {
                solid.set(c, true);
            }
        }
        let mut shell = hollow(&solid, &ShellThickness::uniform(1));
        assert_eq!(components(&shell).sizes.len(), 2, "the stem is cut off");
        let (added, dropped) = reconnect(&mut shell, &solid, true);
        assert_eq!(components(&shell).sizes.len(), 1);
        // Two hidden voxels up from the stem's ring to a shell voxel
        // directly above: never a join side by side.
        assert_eq!((added, dropped), (2, 0));
        for c in shell.occupied() {
            assert!(solid.get(c));
        }
        // Too small a stem is a shard: dropped.
        let mut shell = hollow(&solid, &ShellThickness::uniform(1));
        let stem: Vec<UVec3> = shell.occupied().filter(|c| c.y < 3).collect();
        for c in &stem {
            shell.set(*c, false);
        }
        let shard = components(&shell).sizes[1];
        assert!(shard < MIN_REJOINED);
        let (added, dropped) = reconnect(&mut shell, &solid, true);
        assert_eq!((added, dropped), (0, shard));
    }
}
