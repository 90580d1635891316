//! Colours yield where nothing else joins: no brick spans two colours, so
//! a loose part side by side with the main piece in another colour (an
//! arm in skin colour beside a shirt, one layer to two high) can often be
//! joined by no layout, and the prover, which knows shapes but not
//! colours, cannot show that either. Once joining in the model's colours
//! is exhausted, the part's voxels beside the main piece take the colour
//! of the voxel they touch there (a sleeve at the arm's end), so a brick
//! may cross the boundary; each keeps it only where a join used it.

use super::relayout::{labels, largest_piece};
use crate::brick::{BrickColor, BrickGrid, LayoutIndex, VoxelColors};
use crate::voxel::components::NEIGHBOURS_IN_LAYER;
use bevy::platform::collections::HashMap;
use glam::IVec3;

/// A voxel's colour giving way: the voxel, its own colour and the one it
/// takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Yield {
    pub cell: IVec3,
    pub from: u16,
    pub to: u16,
}

/// Which side of a boundary between a loose part and the main piece gives
/// way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Yielding {
    /// The loose part's voxels take the main piece's colour: a sleeve at
    /// an arm's end.
    LoosePart,
    /// The main piece's voxels take the loose part's colour: a blade held
    /// in a hand becomes one brick with the voxel of the hand it crosses,
    /// which has bricks above and below it.
    MainPiece,
}

/// The painted voxels of the `side` that lie side by side with a painted
/// voxel of the other side in another colour, each yielding to that
/// colour (the first neighbour's, in the order of `NEIGHBOURS_IN_LAYER`),
/// and with them that side's voxels of the same colour up to `depth` − 1
/// steps farther in within the layer (a brick across the boundary must
/// reach the bricks above or below it), in layout order.
pub(super) fn yielding_voxels(
    index: &LayoutIndex,
    colors: &VoxelColors,
    depth: usize,
    side: Yielding,
) -> Vec<Yield> {
    let (labels, count) = labels(index);
    if count <= 1 {
        return Vec::new();
    }
    let main = largest_piece(index, &labels, count);
    let loose = |v: IVec3| index.key_at(v).is_some_and(|k| labels[k as usize] != main);
    let in_main = |v: IVec3| index.key_at(v).is_some_and(|k| labels[k as usize] == main);
    let gives_way = |v: IVec3| match side {
        Yielding::LoosePart => loose(v),
        Yielding::MainPiece => in_main(v),
    };
    let painted = |v: IVec3| match colors.color_at(v) {
        BrickColor::Ldraw(code) => Some(code),
        BrickColor::Wildcard => None,
    };
    let mut cells: Vec<IVec3> = index
        .keys()
        .filter(|&k| labels[k as usize] != main)
        .flat_map(|k| index.brick(k).cells().collect::<Vec<_>>())
        .collect();
    cells.sort_unstable_by_key(|c| (c.y, c.z, c.x));
    // Across each boundary: the voxel that gives way and the one it meets.
    let across = |c: IVec3| {
        NEIGHBOURS_IN_LAYER.iter().filter_map(move |&d| {
            let n = c + d;
            match side {
                Yielding::LoosePart => in_main(n).then_some((c, n)),
                Yielding::MainPiece => in_main(n).then_some((n, c)),
            }
        })
    };
    let mut yields: HashMap<IVec3, Yield> = HashMap::new();
    let mut front: Vec<Yield> = Vec::new();
    for &c in &cells {
        for (cell, meets) in across(c) {
            let (Some(from), Some(to)) = (painted(cell), painted(meets)) else {
                continue;
            };
            if from != to && !front.iter().any(|y: &Yield| y.cell == cell) {
                front.push(Yield { cell, from, to });
                if side == Yielding::LoosePart {
                    break;
                }
            }
        }
    }
    for _ in 0..depth {
        let mut next = Vec::new();
        for y in front {
            if yields.contains_key(&y.cell) {
                continue;
            }
            yields.insert(y.cell, y);
            for d in NEIGHBOURS_IN_LAYER {
                let cell = y.cell + d;
                if gives_way(cell) && painted(cell) == Some(y.from) && !yields.contains_key(&cell) {
                    next.push(Yield { cell, ..y });
                }
            }
        }
        front = next;
    }
    let mut out: Vec<Yield> = yields.into_values().collect();
    out.sort_unstable_by_key(|y| (y.cell.y, y.cell.z, y.cell.x));
    out
}

/// Whether the brick at the yielded voxel kept the voxel's own colour:
/// then the yield joined nothing and is taken back.
pub(super) fn unused(index: &LayoutIndex, y: &Yield) -> bool {
    index
        .key_at(y.cell)
        .is_none_or(|k| index.brick(k).color == BrickColor::Ldraw(y.from))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::{Brick, Layout};
    use glam::UVec3;

    fn brick(pos: IVec3, dims: UVec3, code: u16) -> Brick {
        let mut b = Brick::unit(pos, BrickColor::Ldraw(code));
        b.dims = dims;
        b
    }

    #[test]
    fn only_the_loose_parts_voxels_beside_the_main_piece_yield() {
        // A red 2x2 tower two layers high; beside it in layer 1 a blue 1x2
        // arm that touches it only side by side, and a hidden (wildcard)
        // voxel of the arm's layer farther out.
        let mut colors = VoxelColors::default();
        for y in 0..2 {
            for z in 0..2 {
                for x in 0..2 {
                    colors.paint(IVec3::new(x, y, z), 4, [255, 0, 0]);
                }
            }
        }
        colors.paint(IVec3::new(2, 1, 0), 1, [0, 0, 255]);
        colors.paint(IVec3::new(3, 1, 0), 1, [0, 0, 255]);
        let layout = Layout {
            dims: UVec3::new(5, 2, 2),
            bricks: vec![
                brick(IVec3::ZERO, UVec3::new(2, 1, 2), 4),
                brick(IVec3::Y, UVec3::new(2, 1, 2), 4),
                brick(IVec3::new(2, 1, 0), UVec3::new(2, 1, 1), 1),
                Brick::unit(IVec3::new(4, 1, 0), BrickColor::Wildcard),
            ],
        };
        let index = LayoutIndex::new(layout.clone());
        // Only the arm's voxel at x 2 touches the tower; it takes red.
        let yielded = yielding_voxels(&index, &colors, 1, Yielding::LoosePart);
        let arm_end = Yield {
            cell: IVec3::new(2, 1, 0),
            from: 1,
            to: 4,
        };
        assert_eq!(yielded, vec![arm_end]);
        // The arm's brick is still blue there: the yield is unused; a red
        // brick across the boundary uses it.
        assert!(unused(&index, &arm_end));
        let mut joined = layout.clone();
        joined.bricks[2] = brick(IVec3::new(1, 1, 0), UVec3::new(2, 1, 1), 4);
        joined.bricks[1] = brick(IVec3::Y, UVec3::new(1, 1, 2), 4);
        joined
            .bricks
            .push(brick(IVec3::new(1, 1, 1), UVec3::ONE, 4));
        joined
            .bricks
            .push(brick(IVec3::new(3, 1, 0), UVec3::ONE, 1));
        assert!(!unused(&LayoutIndex::new(joined), &arm_end));
        // Two deep: the arm's next voxel too, in the tower's colour.
        let two = yielding_voxels(&index, &colors, 2, Yielding::LoosePart);
        let next = Yield {
            cell: IVec3::new(3, 1, 0),
            ..arm_end
        };
        assert_eq!(two, vec![arm_end, next]);
        // One piece: nothing yields.
        let one = Layout {
            dims: layout.dims,
            bricks: layout.bricks[..2].to_vec(),
        };
        assert!(
            yielding_voxels(&LayoutIndex::new(one), &colors, 2, Yielding::LoosePart).is_empty()
        );
        // The tower gives way instead: its voxel beside the arm's end takes
        // blue, and one deeper the voxel behind it too.
        let tower = |cell: [i32; 3]| Yield {
            cell: IVec3::from_array(cell),
            from: 4,
            to: 1,
        };
        assert_eq!(
            yielding_voxels(&index, &colors, 1, Yielding::MainPiece),
            vec![tower([1, 1, 0])]
        );
        assert_eq!(
            yielding_voxels(&index, &colors, 2, Yielding::MainPiece),
            vec![tower([0, 1, 0]), tower([1, 1, 0]), tower([1, 1, 1])]
        );
    }
}
