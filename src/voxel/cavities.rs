//! Enclosed cavities: empty voxels no path of empty voxels leads out of
//! the grid from. A mesh with a hole in its skin (the Stanford bunny's
//! base) or two overlapping shells leaves such bubbles inside the solid.
//! Nobody sees them, but hollowing gives each a shell of its own, a loose
//! part inside the model: joined back by a column of a voxel or two, it
//! became a brick no layout could join. So the solid is the inside of
//! the surface, bubbles and all.

use super::components::NEIGHBOURS_6;
use super::grid::VoxelGrid;

/// Fills the enclosed cavities of `solid`; returns how many voxels.
pub(crate) fn fill_cavities(solid: &mut VoxelGrid) -> usize {
    let d = solid.dims();
    let mut outside = vec![false; solid.len()];
    let mut stack: Vec<usize> = Vec::new();
    for (i, out) in outside.iter_mut().enumerate() {
        let c = solid.coord(i);
        let on_edge =
            c.x == 0 || c.y == 0 || c.z == 0 || c.x + 1 == d.x || c.y + 1 == d.y || c.z + 1 == d.z;
        if on_edge && !solid.get_index(i) {
            *out = true;
            stack.push(i);
        }
    }
    while let Some(i) = stack.pop() {
        let c = solid.coord(i).as_ivec3();
        for n in NEIGHBOURS_6.map(|o| c + o) {
            if solid.contains(n) {
                let j = solid.index(n.as_uvec3());
                if !outside[j] && !solid.get_index(j) {
                    outside[j] = true;
                    stack.push(j);
                }
            }
        }
    }
    let mut filled = 0;
    for (i, out) in outside.into_iter().enumerate() {
        if !out && !solid.get_index(i) {
            solid.set_index(i, true);
            filled += 1;
        }
    }
    filled
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

    #[test]
    fn a_bubble_is_filled_and_a_dent_open_to_the_outside_is_not() {
        // A 7 × 7 × 7 cube with a 3 × 3 × 3 bubble in its middle and a
        // 1 × 2 × 1 dent from its top face down.
        let mut solid = VoxelGrid::new(UVec3::splat(7));
        for i in 0..343 {
            let c = UVec3::new(i % 7, i / 49, (i / 7) % 7);
            let bubble = (2..5).contains(&c.x) && (2..5).contains(&c.y) && (2..5).contains(&c.z);
            let dent = c.x == 1 && c.z == 1 && c.y >= 5;
            solid.set(c, !bubble && !dent);
        }
        assert_eq!(solid.count(), 343 - 27 - 2);
        assert_eq!(fill_cavities(&mut solid), 27);
        assert_eq!(solid.count(), 343 - 2);
        assert!(!solid.get(UVec3::new(1, 6, 1)) && !solid.get(UVec3::new(1, 5, 1)));
        // Nothing is left to fill.
        assert_eq!(fill_cavities(&mut solid), 0);
    }
}
