//! Collars: where a wall of the shell meets an overhang above it (a head
//! on its neck, a body on its legs) or a ledge below it (a neck on its
//! shoulders), hollowing keeps the overhang's floor around the wall but
//! not over it, since the voxels over the wall are deep inside the solid
//! along every axis. The wall then ends under removed voxels and holds
//! the part above only where some other wall happens to reach it: the
//! neck of a figure at resolution 64 held its head by one knob, nine
//! times more than a knob's clutch.
//!
//! A collar puts back, over each wall voxel that such an overhang meets,
//! the removed voxels through the overhang's floor thickness, so the floor
//! runs on over the wall's top and the bricks of the floor's layers stand
//! on the wall. The voxels come from the solid's inside, so the surface
//! never changes.

use super::components::NEIGHBOURS_IN_LAYER;
use super::grid::VoxelGrid;
use crate::config::ShellThickness;
use glam::IVec3;

/// Puts the collars into `shell` (the hollowed `solid`): over (and under)
/// every shell voxel with air beside it and the overhang (or ledge)
/// beyond that air, up to `shell`'s bottom (or top) thickness of removed
/// voxels. Returns how many voxels it put back.
pub(crate) fn add_collars(
    shell: &mut VoxelGrid,
    solid: &VoxelGrid,
    thickness: &ShellThickness,
) -> usize {
    let removed = |v: IVec3| solid.get_signed(v) && !shell.get_signed(v);
    let mut back = Vec::new();
    for u in shell.occupied().map(|c| c.as_ivec3()) {
        for (up, layers) in [(IVec3::Y, thickness.bottom), (IVec3::NEG_Y, thickness.top)] {
            let meets = NEIGHBOURS_IN_LAYER
                .iter()
                .any(|&d| !solid.get_signed(u + d) && solid.get_signed(u + d + up));
            if !meets {
                continue;
            }
            back.extend(
                (1..=layers.max(0))
                    .map(|k| u + up * k)
                    .take_while(|&v| removed(v)),
            );
        }
    }
    back.sort_unstable_by_key(|v| (v.y, v.z, v.x));
    back.dedup();
    for &v in &back {
        shell.set(v.as_uvec3(), true);
    }
    back.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::voxel::components::components;
    use crate::voxel::hollow::hollow;
    use glam::UVec3;

    /// A stem of 4 × 4 voxels (x and z in 2..6), 3 layers high, under a
    /// cap of 10 × 10 voxels, 4 layers high.
    fn stem_under_cap() -> VoxelGrid {
        let mut solid = VoxelGrid::new(UVec3::new(10, 7, 10));
        for c in (0..700).map(|i| UVec3::new(i % 10, i / 100, (i / 10) % 10)) {
            let stem = c.y < 3 && (2..6).contains(&c.x) && (2..6).contains(&c.z);
            if stem || c.y >= 3 {
                solid.set(c, true);
            }
        }
        solid
    }

    #[test]
    fn the_caps_floor_runs_on_over_the_stems_walls() {
        let solid = stem_under_cap();
        let mut shell = hollow(&solid, &ShellThickness::uniform(1));
        // Hollowing keeps the stem's ring (its 4 × 4 less the 2 × 2 core)
        // and the cap's floor only outside the stem: nothing over the ring.
        let over_stem = |c: UVec3| (2..6).contains(&c.x) && (2..6).contains(&c.z);
        let core = |c: UVec3| (3..5).contains(&c.x) && (3..5).contains(&c.z);
        for x in 0..10 {
            for z in 0..10 {
                let c = UVec3::new(x, 3, z);
                assert_eq!(shell.get(c), !over_stem(c), "floor at {c}");
            }
        }
        assert_eq!(components(&shell).sizes.len(), 2, "the stem is cut off");
        // The collar: the 12 ring voxels' tops, one layer (the floor's
        // thickness), and nothing over the core.
        assert_eq!(
            add_collars(&mut shell, &solid, &ShellThickness::uniform(1)),
            12
        );
        for x in 0..10 {
            for z in 0..10 {
                let c = UVec3::new(x, 3, z);
                assert_eq!(shell.get(c), !core(c), "floor at {c}");
                if over_stem(c) {
                    assert!(!shell.get(UVec3::new(x, 4, z)), "above the floor at {c}");
                }
            }
        }
        assert_eq!(components(&shell).sizes.len(), 1);
        for c in shell.occupied() {
            assert!(solid.get(c), "{c} lies outside the model");
        }
    }

    #[test]
    fn a_collar_is_as_thick_as_the_floor_and_none_is_made_without_a_junction() {
        let solid = stem_under_cap();
        let thick = ShellThickness {
            bottom: 2,
            ..ShellThickness::uniform(1)
        };
        let mut shell = hollow(&solid, &thick);
        assert_eq!(add_collars(&mut shell, &solid, &thick), 24);
        assert!(shell.get(UVec3::new(2, 4, 2)) && !shell.get(UVec3::new(2, 5, 2)));
        // A plain box has walls but no overhang beyond them.
        let mut solid = VoxelGrid::new(UVec3::splat(6));
        for c in (0..216).map(|i| UVec3::new(i % 6, i / 36, (i / 6) % 6)) {
            solid.set(c, true);
        }
        let mut shell = hollow(&solid, &ShellThickness::uniform(1));
        let before = shell.clone();
        assert_eq!(
            add_collars(&mut shell, &solid, &ShellThickness::uniform(1)),
            0
        );
        assert_eq!(shell, before);
    }
}
