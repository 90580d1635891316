//! The hybrid repairs of the ray result from a thicker, solid reference
//! (the seed's Algorithms 3 and 4), and the thin parts the ray result
//! misses (beyond the seed).

use super::components::{CUBE_OFFSETS, NEIGHBOURS_6};
use super::grid::VoxelGrid;
use glam::IVec3;

/// Adds every voxel of the box `shell` (voxels the surface passes through)
/// that neither is a voxel of `ray` nor shares a face with one: where the
/// ray result has nothing there, the surface is a part thinner than a voxel
/// (a leg, an antenna, a sheet) that no voxel centre lies inside. Every
/// point of the surface then lies in a voxel of the result or in one
/// beside it, within one voxel. Elsewhere the ray result keeps its own,
/// thinner, boundary, so the model is not thickened everywhere as the box
/// method thickens it. Returns voxels added.
pub fn add_thin_parts(solid: &mut VoxelGrid, ray: &VoxelGrid, shell: &VoxelGrid) -> usize {
    let mut added = 0;
    for i in 0..shell.len() {
        if !shell.get_index(i) || ray.get_index(i) {
            continue;
        }
        let c = ray.coord(i).as_ivec3();
        if !NEIGHBOURS_6.iter().any(|o| ray.get_signed(c + *o)) {
            solid.set_index(i, true);
            added += 1;
        }
    }
    added
}

/// Adds every voxel of the solid box result that lies in a part of it at
/// most two voxels thick: one with no voxel within one step (of the 26
/// around it, or itself) whose six neighbours all lie in the solid box.
/// There the box result is the shape: a thin slanted leg crosses voxel
/// centres only here and there, so the ray result has a voxel in one layer
/// and none in the next, and the layers meet at an edge (no brick joins
/// them) or not at all, where the box result is a staircase of faces.
/// Thicker parts keep the ray result's boundary. Returns voxels added.
pub fn add_thin_box_parts(solid: &mut VoxelGrid, solid_box: &VoxelGrid) -> usize {
    let core = |c: IVec3| {
        solid_box.get_signed(c) && NEIGHBOURS_6.iter().all(|o| solid_box.get_signed(c + *o))
    };
    let mut added = 0;
    for i in 0..solid_box.len() {
        if !solid_box.get_index(i) || solid.get_index(i) {
            continue;
        }
        let c = solid_box.coord(i).as_ivec3();
        if !CUBE_OFFSETS.iter().any(|o| core(c + *o)) {
            solid.set_index(i, true);
            added += 1;
        }
    }
    added
}

/// Algorithm 3: add a reference voxel to `ray` wherever doing so lowers the
/// number of 6-connected components in its 3×3×3 neighbourhood, i.e. where
/// it bridges pieces the ray method broke apart. Returns voxels added.
pub fn repair_connectivity(ray: &mut VoxelGrid, reference: &VoxelGrid) -> usize {
    let mut added = 0;
    for i in 0..ray.len() {
        if ray.get_index(i) || !reference.get_index(i) {
            continue;
        }
        let c = ray.coord(i).as_ivec3();
        let mut mask = 0u32;
        for (bit, offset) in CUBE_OFFSETS.iter().enumerate() {
            if ray.get_signed(c + *offset) {
                mask |= 1 << bit;
            }
        }
        let before = count_components_27(mask);
        let after = count_components_27(mask | 1 << CENTRE);
        if after < before {
            ray.set_index(i, true);
            added += 1;
        }
    }
    added
}

/// Algorithm 4: fill an empty voxel whose six neighbours are all occupied in
/// the reference or in the grid itself (the seed checks both, for references
/// that did not solidify). Returns voxels added.
pub fn fill_holes(ray: &mut VoxelGrid, reference: &VoxelGrid) -> usize {
    let mut added = 0;
    for i in 0..ray.len() {
        if ray.get_index(i) {
            continue;
        }
        let c = ray.coord(i).as_ivec3();
        let surrounded = NEIGHBOURS_6.iter().all(|d| {
            let n = c + *d;
            reference.get_signed(n) || ray.get_signed(n)
        });
        if surrounded {
            ray.set_index(i, true);
            added += 1;
        }
    }
    added
}

const CENTRE: usize = 13;

/// For each bit, the bits of its 6-neighbours inside the 3×3×3 cube.
const CUBE_NEIGHBOURS: [u32; 27] = {
    let mut out = [0u32; 27];
    let mut b = 0;
    while b < 27 {
        let (x, y, z) = (b % 3, (b / 3) % 3, b / 9);
        let mut m = 0;
        if x > 0 {
            m |= 1 << (b - 1);
        }
        if x < 2 {
            m |= 1 << (b + 1);
        }
        if y > 0 {
            m |= 1 << (b - 3);
        }
        if y < 2 {
            m |= 1 << (b + 3);
        }
        if z > 0 {
            m |= 1 << (b - 9);
        }
        if z < 2 {
            m |= 1 << (b + 9);
        }
        out[b] = m;
        b += 1;
    }
    out
};

/// 6-connected components among the set bits of a 3×3×3 mask.
fn count_components_27(mut remaining: u32) -> u32 {
    let mut count = 0;
    while remaining != 0 {
        let mut component = remaining & remaining.wrapping_neg();
        loop {
            let mut grown = component;
            let mut bits = component;
            while bits != 0 {
                let b = bits.trailing_zeros() as usize;
                grown |= CUBE_NEIGHBOURS[b];
                bits &= bits - 1;
            }
            grown &= remaining;
            if grown == component {
                break;
            }
            component = grown;
        }
        remaining &= !component;
        count += 1;
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_of_small_masks() {
        assert_eq!(count_components_27(0), 0);
        assert_eq!(count_components_27(1), 1);
        // Two opposite corners: not 6-connected.
        assert_eq!(count_components_27(1 | 1 << 26), 2);
        // A straight line through the centre along x.
        assert_eq!(count_components_27(1 << 12 | 1 << 13 | 1 << 14), 1);
        // Ends of that line without the centre.
        assert_eq!(count_components_27(1 << 12 | 1 << 14), 2);
    }
}
