//! Hidden columns: a column of voxels that hollowing took out of the solid
//! can hold a part up from below, or hang it from above. The connect stage
//! bridges a part that provably cannot join the rest with one (a one-layer
//! lid whose middle no brick from the rim reaches, say); the stability
//! stage props up an overhang whose joint is over capacity. Only voxels
//! whose six neighbours all lie in the solid qualify, so a column never
//! shows on the surface.

use crate::brick::{BrickGrid, LayoutIndex};
use crate::voxel::VoxelGrid;
use bevy::platform::collections::HashSet;
use glam::IVec3;

/// A vertical run of hidden solid voxels from a voxel of `part` to a
/// layout voxel outside it; `None` when there is none. Runs landing on a
/// voxel for which `settled` holds (the main piece) come first, then the
/// one from the earliest voxel of `part` (the caller puts the stuck voxel
/// first), then the shortest, downward before upward.
///
/// A pillar at the edge of the stuck part that stands on the main piece
/// lets the bricks around the stuck voxel reach it; one from the stuck
/// voxel itself would often land on another part just as stuck.
pub(crate) fn hidden_column(
    part: &[IVec3],
    index: &LayoutIndex,
    solid: &VoxelGrid,
    settled: impl Fn(IVec3) -> bool,
) -> Option<Vec<IVec3>> {
    let in_part: HashSet<IVec3> = part.iter().copied().collect();
    let hidden = |v: IVec3| {
        solid.get_signed(v)
            && index.key_at(v).is_none()
            && [IVec3::X, IVec3::Y, IVec3::Z]
                .iter()
                .all(|&d| solid.get_signed(v + d) && solid.get_signed(v - d))
    };
    let mut best: Option<((bool, usize, usize), Vec<IVec3>)> = None;
    for (order, &c) in part.iter().enumerate() {
        for step in [-IVec3::Y, IVec3::Y] {
            let mut column = Vec::new();
            let mut v = c + step;
            while hidden(v) {
                column.push(v);
                v += step;
            }
            let lands = index.key_at(v).is_some() && !in_part.contains(&v);
            let rank = (!settled(v), order, column.len());
            if lands && !column.is_empty() && best.as_ref().is_none_or(|(r, _)| rank < *r) {
                best = Some((rank, column));
            }
        }
    }
    best.map(|(_, column)| column)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, BrickColor, Layout};
    use glam::UVec3;

    #[test]
    fn a_column_of_hidden_voxels_holds_the_part_up() {
        // A solid 5x5x5 cube whose shell is the floor (y = 0) and the lid
        // (y = 4): the lid's centre is held up by the hidden column below it.
        let mut solid = VoxelGrid::new(UVec3::splat(5));
        for i in 0..125 {
            solid.set_index(i, true);
        }
        let mut layout = Layout {
            dims: UVec3::splat(5),
            bricks: Vec::new(),
        };
        for y in [0, 4] {
            for z in 0..5 {
                for x in 0..5 {
                    layout
                        .bricks
                        .push(Brick::unit(IVec3::new(x, y, z), BrickColor::Wildcard));
                }
            }
        }
        let index = layout.index();
        let centre = IVec3::new(2, 4, 2);
        let anywhere = |_: IVec3| true;
        let column = hidden_column(&[centre], &index, &solid, anywhere).expect("a bridge");
        assert_eq!(
            column,
            vec![
                IVec3::new(2, 3, 2),
                IVec3::new(2, 2, 2),
                IVec3::new(2, 1, 2)
            ]
        );
        // A column onto the settled piece beats one from the stuck voxel.
        let part = [centre, IVec3::new(3, 4, 2)];
        let settled = |v: IVec3| v == IVec3::new(3, 0, 2);
        let column = hidden_column(&part, &index, &solid, settled).expect("a bridge");
        assert_eq!(column[0], IVec3::new(3, 3, 2));
        // Next to the walls the voxels show on the surface: no bridge there.
        let edge = [IVec3::new(0, 4, 2)];
        assert_eq!(hidden_column(&edge, &index, &solid, anywhere), None);
        // A part whose column would only land on itself gets none either.
        let both = [centre, IVec3::new(2, 0, 2)];
        assert_eq!(hidden_column(&both, &index, &solid, anywhere), None);
    }
}
