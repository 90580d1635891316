//! The lever rule on a voxel shell, before any brick is placed: whether a
//! model stood this way would keep its centre of mass over what touches the
//! table. Bricks cover the shell's voxels exactly and weigh about the same
//! per voxel, so the bricks' verdict follows this one's.

use crate::convex_hull::{area, convex_hull, depth_inside};
use crate::voxel::VoxelGrid;
use glam::DVec2;

/// How far inside its footprint a centre of mass must lie to call a side
/// one the model stands on, in studs: a stud's pitch is 8 mm, so 2 mm.
/// The bricks' studs and the hollow interior move the centre a little from
/// the voxels'.
pub(crate) const MARGIN: f64 = 0.25;

/// How a voxel shell stands on layer 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stance {
    /// How far the centre of mass lies inside the hull of layer 0, in
    /// studs; negative when it lies outside and the model tips.
    pub margin: f64,
    /// The area of that hull, in studs².
    pub base: f64,
    /// The centre of mass's height above the table, in stud pitches.
    pub height: f64,
    /// The centre of mass over the table (x, z), in studs.
    pub centre: DVec2,
}

impl Stance {
    /// The stance of `shell` (the voxels bricks will cover), each voxel of
    /// one weight, layers `layer_height` stud pitches high.
    pub fn of(shell: &VoxelGrid, layer_height: f64) -> Self {
        let mut moment = glam::DVec3::ZERO;
        let mut count = 0usize;
        let mut feet = Vec::new();
        for c in shell.occupied() {
            moment += c.as_dvec3() + 0.5;
            count += 1;
            if c.y == 0 {
                let (x, z) = (c.x as f64, c.z as f64);
                feet.extend([(x, z), (x + 1.0, z), (x, z + 1.0), (x + 1.0, z + 1.0)]);
            }
        }
        let centre = moment / count.max(1) as f64;
        let hull = convex_hull(feet.into_iter().map(|(x, z)| DVec2::new(x, z)).collect());
        Self {
            margin: depth_inside(&hull, DVec2::new(centre.x, centre.z)),
            base: area(&hull),
            height: centre.y * layer_height,
            centre: DVec2::new(centre.x, centre.z),
        }
    }

    /// Whether the centre lies inside the footprint by the margin.
    pub fn stands(&self) -> bool {
        self.margin >= MARGIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

    #[test]
    fn a_column_on_its_own_foot_stands_and_an_arm_past_it_tips() {
        // A 2x2 column four layers high: centre at (1, 1), 1 inside.
        let column: Vec<UVec3> = (0..4)
            .flat_map(|y| [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(x, z)| UVec3::new(x, y, z)))
            .collect();
        let grid = VoxelGrid::from_cells(UVec3::new(8, 5, 2), column.iter().copied());
        let s = Stance::of(&grid, 1.2);
        assert_eq!((s.margin, s.base), (1.0, 4.0));
        assert!((s.height - 2.0 * 1.2).abs() < 1e-12);
        assert!(s.stands());
        // An arm of 16 voxels along x at layer 4 from x = 0 to 7: the
        // centre moves to x = (16 · 1 + 16 · 4) / 32 = 2.5, past the foot.
        let arm = (0..8).flat_map(|x| [UVec3::new(x, 4, 0), UVec3::new(x, 4, 1)]);
        let grid = VoxelGrid::from_cells(UVec3::new(8, 5, 2), column.into_iter().chain(arm));
        let s = Stance::of(&grid, 1.2);
        assert!((s.margin + 0.5).abs() < 1e-12, "{s:?}");
        assert!(!s.stands());
    }
}
