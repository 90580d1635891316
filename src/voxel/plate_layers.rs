//! The voxel model on plate layers (a third of a brick): what brick
//! layers round away by themselves and plate layers would keep.

use super::stages::{Preprocessed, Voxelized};
use glam::UVec3;

/// On plate layers a foot whose sole ends a plate or two above the table
/// stands on nothing there, where on brick layers it would round onto the
/// table with the others: every column of the cleaned model whose lowest
/// voxel is under `reach` layers up is filled down to layer 0, in the
/// solid, clean and hollow grids. Returns the voxels added.
pub fn level_feet(voxelized: &mut Voxelized, pre: &mut Preprocessed, reach: u32) -> usize {
    let d = pre.clean.dims();
    let mut added = 0;
    for z in 0..d.z {
        for x in 0..d.x {
            let lowest = (0..reach.min(d.y)).find(|&y| pre.clean.get(UVec3::new(x, y, z)));
            let Some(top) = lowest.filter(|&y| y > 0) else {
                continue;
            };
            for y in 0..top {
                let c = UVec3::new(x, y, z);
                for grid in [&mut voxelized.solid, &mut pre.clean, &mut pre.hollow] {
                    grid.set(c, true);
                }
                added += 1;
            }
        }
    }
    added
}

/// Where hollowing cut the inside of a shell in the middle of a brick's
/// three plate layers, fills those layers back from the clean model: an
/// inner surface nobody sees need not be stepped in plates, and whole
/// triples (layers 3k to 3k + 2) there are bricks. Returns the voxels
/// added.
pub fn fill_hidden_triples(pre: &mut Preprocessed) -> usize {
    let d = pre.clean.dims();
    let mut added = 0;
    for z in 0..d.z {
        for x in 0..d.x {
            for base in (0..d.y.saturating_sub(2)).step_by(3) {
                let cells = (base..base + 3).map(|y| UVec3::new(x, y, z));
                let solid = cells.clone().all(|c| pre.clean.get(c));
                let kept = cells.clone().filter(|&c| pre.hollow.get(c)).count();
                if solid && kept > 0 && kept < 3 {
                    for c in cells {
                        added += !pre.hollow.get(c) as usize;
                        pre.hollow.set(c, true);
                    }
                }
            }
        }
    }
    added
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;
    use crate::voxel::{VoxelGrid, preprocess};

    #[test]
    fn a_shell_cut_inside_a_triple_is_filled_to_whole_triples() {
        // A solid column 9 plate layers high, 5 x 5: hollowing with a shell
        // of 2 leaves the middle column's layers 0-1 and 7-8; the triples
        // 0-2 and 6-8 are filled whole, the middle one stays empty.
        let dims = UVec3::new(5, 9, 5);
        let all =
            (0..9).flat_map(|y| (0..5).flat_map(move |z| (0..5).map(move |x| UVec3::new(x, y, z))));
        let grid = VoxelGrid::from_cells(dims, all);
        let config = Settings::embedded_default().config.preprocess;
        let mut pre = preprocess(&grid, &config);
        let middle = |pre: &Preprocessed| {
            (0..9)
                .filter(|&y| pre.hollow.get(UVec3::new(2, y, 2)))
                .collect::<Vec<_>>()
        };
        assert_eq!(middle(&pre), [0, 1, 7, 8]);
        assert_eq!(fill_hidden_triples(&mut pre), 2);
        assert_eq!(middle(&pre), [0, 1, 2, 6, 7, 8]);
    }
}
