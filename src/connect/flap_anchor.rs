//! A voxel that gives a flap a knob: a part one layer thick that touches
//! the rest only side by side (a finger, a bunny's toe on the table, a
//! skirt's hem) is proven beyond the reach of every brick, and where no
//! hidden column holds it (`hidden_column`), one voxel more on the surface
//! does, as a builder would add one brick under it. It goes beside the
//! part, above or below one of its voxels, where it reaches the main piece:
//! straight on through the next voxel (a one-voxel pillar), or side by side
//! in its own layer with a voxel of the main piece that has a knob joint
//! above or below, so one brick across them ties the flap in.

use crate::brick::{BrickGrid, LayoutIndex};
use bevy::platform::collections::HashSet;
use glam::IVec3;

/// The voxel to add for `part`, or `None`: below the part before above,
/// a pillar before a side-by-side tie, the part's earliest voxel first.
/// `settled` holds for voxels of the main piece.
pub(crate) fn flap_anchor(
    part: &[IVec3],
    index: &LayoutIndex,
    settled: impl Fn(IVec3) -> bool,
) -> Option<IVec3> {
    let in_part: HashSet<IVec3> = part.iter().copied().collect();
    let free = |v: IVec3| index.in_grid(v) && index.key_at(v).is_none();
    let held = |v: IVec3| {
        settled(v)
            && [IVec3::Y, -IVec3::Y]
                .iter()
                .any(|&d| index.key_at(v + d).is_some() && !in_part.contains(&(v + d)))
    };
    let sides = [IVec3::X, -IVec3::X, IVec3::Z, -IVec3::Z];
    let mut best: Option<((usize, bool, usize), IVec3)> = None;
    for (order, &p) in part.iter().enumerate() {
        for (above, step) in [(false, -IVec3::Y), (true, IVec3::Y)] {
            let n = p + step;
            if !free(n) {
                continue;
            }
            let kind = if settled(n + step) {
                0
            } else if sides.iter().any(|&d| held(n + d)) {
                1
            } else {
                continue;
            };
            let rank = (kind, above, order);
            if best.as_ref().is_none_or(|(r, _)| rank < *r) {
                best = Some((rank, n));
            }
        }
    }
    best.map(|(_, n)| n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, BrickColor, Layout};
    use glam::UVec3;

    fn unit(x: i32, y: i32, z: i32) -> Brick {
        Brick::unit(IVec3::new(x, y, z), BrickColor::Wildcard)
    }

    #[test]
    fn a_toe_on_the_table_gets_a_voxel_above_it_beside_a_held_voxel() {
        // A 2x2 tower two layers high at x 0..2; a toe of two voxels on the
        // table at x 2..4, z 0, touching the tower only side by side.
        let mut bricks: Vec<Brick> = (0..2)
            .flat_map(|y| (0..2).flat_map(move |z| (0..2).map(move |x| unit(x, y, z))))
            .collect();
        bricks.extend([unit(2, 0, 0), unit(3, 0, 0)]);
        let index = LayoutIndex::new(Layout {
            dims: UVec3::new(4, 3, 2),
            bricks,
        });
        let settled = |v: IVec3| v.x < 2 && v.y >= 0;
        let toe = [IVec3::new(2, 0, 0), IVec3::new(3, 0, 0)];
        // Nothing below the table; above the toe's first voxel, (2, 1, 0)
        // lies beside the tower's (1, 1, 0), which has a voxel below it.
        assert_eq!(
            flap_anchor(&toe, &index, settled),
            Some(IVec3::new(2, 1, 0))
        );
        // A toe far from the tower has no anchor.
        let far = [IVec3::new(3, 0, 0)];
        assert_eq!(flap_anchor(&far, &index, settled), None);
    }

    #[test]
    fn a_pillar_to_the_main_piece_comes_before_a_tie() {
        // A flap voxel at (1, 2, 0) over an empty (1, 1, 0) with the main
        // piece's (1, 0, 0) below that: a one-voxel pillar.
        let bricks = vec![
            unit(0, 0, 0),
            unit(1, 0, 0),
            unit(0, 1, 0),
            unit(0, 2, 0),
            unit(1, 2, 0),
        ];
        let index = LayoutIndex::new(Layout {
            dims: UVec3::new(2, 3, 1),
            bricks,
        });
        let settled = |v: IVec3| v != IVec3::new(1, 2, 0) && index.key_at(v).is_some();
        assert_eq!(
            flap_anchor(&[IVec3::new(1, 2, 0)], &index, settled),
            Some(IVec3::new(1, 1, 0))
        );
    }
}
