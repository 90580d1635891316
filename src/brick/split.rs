//! What a brick falls apart into, and what the automaton starts from: 1x1
//! cells, as tall as the library lets them be.
//!
//! On a grid of brick layers every cell is one voxel. On plate layers with
//! bricks (`vertical: Mixed`) a brick is three plate cells of one footprint
//! stacked: the start stacks every column that three plate layers (from
//! the table up, as brick layers lie) fill alike into a 1x1 brick, and a
//! brick that splits leaves 1x1 bricks, not nine plates a brick, so the
//! automaton tiles bricks where the shape allows and plates where it
//! changes within a brick's height.

use super::{Brick, VoxelColors};
use crate::config::BrickLibrary;
use bevy::platform::collections::HashSet;
use glam::{IVec3, UVec3};

/// The pieces `brick` splits into: 1x1 columns of its height where the
/// library has a 1x1 that tall, else its voxels; each in the colour its
/// voxels must keep.
pub fn split_pieces(brick: &Brick, library: &BrickLibrary, colors: &VoxelColors) -> Vec<Brick> {
    let column = UVec3::new(1, brick.dims.y, 1);
    if brick.dims.y > 1 && library.find(column).is_some() {
        return brick
            .footprint_at(brick.pos.y)
            .map(|pos| {
                let piece = Brick {
                    pos,
                    dims: column,
                    color: brick.color,
                };
                // The voxels agree (they were one brick); the merge keeps a
                // visible colour over the wildcard.
                let color = colors.merged(piece.cells()).unwrap_or(brick.color);
                Brick { color, ..piece }
            })
            .collect();
    }
    brick
        .cells()
        .map(|c| Brick::unit(c, colors.color_at(c)))
        .collect()
}

/// The automaton's start over the occupied voxels `cells` (sorted by
/// layer, then z, then x): one 1x1 per voxel, or, where the library has a
/// 1x1 three layers high on plate layers, that brick in every column that
/// three layers from the table up (3k to 3k + 2, as a brick layer would
/// lie) fill with one colour, unless a column beside it fills those layers
/// only in part with plates that hold on to nothing above or below them:
/// those need plates beside them to stagger with (a plate slab between
/// bricks touches them only side by side, and nothing joins it).
pub fn start_cells(cells: &[IVec3], library: &BrickLibrary, colors: &VoxelColors) -> Vec<Brick> {
    let column = UVec3::new(1, 3, 1);
    let units = || cells.iter().map(|&c| Brick::unit(c, colors.color_at(c)));
    if library.plates_per_layer() != 1 || library.find(column).is_none() {
        return units().collect();
    }
    let occupied: HashSet<IVec3> = cells.iter().copied().collect();
    let at = |c: IVec3, k: i32| occupied.contains(&(c + IVec3::Y * k));
    let filled = |c: IVec3| (0..3).filter(|&k| at(c, k)).count();
    // Whether each filled layer of the three from `c` reaches, through
    // filled layers, one filled below or above them: its plates then hold
    // on to the column itself.
    let anchored = |c: IVec3| {
        (0..3).filter(|&k| at(c, k)).all(|k| {
            let down = (0..=k).all(|j| at(c, j)) && at(c, -1);
            let up = (k..3).all(|j| at(c, j)) && at(c, 3);
            down || up
        })
    };
    // The 1x1 brick of the three layers from `c`, if it stacks.
    let stack = |c: IVec3| {
        let brick = Brick {
            pos: c,
            dims: column,
            color: colors.color_at(c),
        };
        let alike = SIDES
            .iter()
            .all(|&d| matches!(filled(c + d), 0 | 3) || anchored(c + d));
        (filled(c) == 3 && alike)
            .then(|| colors.merged(brick.cells()))
            .flatten()
            .map(|color| Brick { color, ..brick })
    };
    let mut out: Vec<Brick> = cells
        .iter()
        .filter(|c| c.y.rem_euclid(3) == 0)
        .filter_map(|&c| stack(c))
        .collect();
    let stacked: HashSet<IVec3> = out.iter().flat_map(|b| b.cells()).collect();
    out.extend(units().filter(|b| !stacked.contains(&b.pos)));
    out.sort_unstable_by_key(|b| (b.pos.y, b.pos.z, b.pos.x));
    out
}

/// The four columns beside a column.
const SIDES: [IVec3; 4] = [IVec3::X, IVec3::NEG_X, IVec3::Z, IVec3::NEG_Z];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Vertical;

    fn library(vertical: Vertical) -> BrickLibrary {
        let source = include_str!("../../config/bricks/basic.ron");
        crate::config::parse_library(std::path::Path::new("basic.ron"), source, vertical)
            .expect("the shipped library")
    }

    fn block(x: i32, y: i32, z: i32) -> Vec<IVec3> {
        let mut cells: Vec<IVec3> = (0..y)
            .flat_map(|y| (0..z).flat_map(move |z| (0..x).map(move |x| IVec3::new(x, y, z))))
            .collect();
        cells.sort_unstable_by_key(|c| (c.y, c.z, c.x));
        cells
    }

    #[test]
    fn three_plate_layers_filled_alike_start_as_bricks_and_the_rest_as_plates() {
        let colors = VoxelColors::default();
        // Seven plate layers of a 2x2 column: two bricks from the table up
        // (layers 0-2 and 3-5) and one plate layer on top.
        let start = start_cells(&block(2, 7, 2), &library(Vertical::Mixed), &colors);
        let bricks = start.iter().filter(|b| b.dims.y == 3).count();
        let plates = start.iter().filter(|b| b.dims.y == 1).count();
        assert_eq!((bricks, plates), (8, 4));
        assert!(start.iter().filter(|b| b.dims.y == 1).all(|b| b.pos.y == 6));
        // Every voxel once.
        let mut covered: Vec<IVec3> = start.iter().flat_map(|b| b.cells()).collect();
        covered.sort_unstable_by_key(|c| (c.y, c.z, c.x));
        assert_eq!(covered, block(2, 7, 2));
        // On brick layers, or with plates only, every voxel is its own cell.
        for vertical in [Vertical::Bricks, Vertical::Plates] {
            let start = start_cells(&block(2, 7, 2), &library(vertical), &colors);
            assert_eq!(start.len(), 28);
        }
    }

    #[test]
    fn a_column_beside_a_partial_one_stays_plates() {
        let colors = VoxelColors::default();
        // A 2x1 block three plates high with a third column beside it
        // filled one plate high: the column next to the partial one stays
        // plates, the far one stacks.
        let mut cells = block(2, 3, 1);
        cells.push(IVec3::new(2, 0, 0));
        cells.sort_unstable_by_key(|c| (c.y, c.z, c.x));
        let start = start_cells(&cells, &library(Vertical::Mixed), &colors);
        let bricks: Vec<IVec3> = start
            .iter()
            .filter(|b| b.dims.y == 3)
            .map(|b| b.pos)
            .collect();
        assert_eq!(bricks, vec![IVec3::ZERO]);
        assert_eq!(start.len(), 1 + 3 + 1);
    }

    #[test]
    fn a_brick_on_plate_layers_splits_into_1x1_bricks() {
        let colors = VoxelColors::default();
        let brick = Brick::wildcard([0, 3, 0], [2, 3, 4]);
        let pieces = split_pieces(&brick, &library(Vertical::Mixed), &colors);
        assert_eq!(pieces.len(), 8);
        assert!(
            pieces
                .iter()
                .all(|p| p.dims == UVec3::new(1, 3, 1) && p.pos.y == 3)
        );
        let plate = Brick::wildcard([0, 3, 0], [2, 1, 4]);
        assert_eq!(
            split_pieces(&plate, &library(Vertical::Mixed), &colors).len(),
            8
        );
        // A tall brick of a brick-layer library without 1x1 columns: voxels.
        let tall = Brick::wildcard([0, 0, 0], [1, 3, 2]);
        assert_eq!(
            split_pieces(&tall, &library(Vertical::Bricks), &colors).len(),
            6
        );
    }
}
