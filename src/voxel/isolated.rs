//! Small parts of the solid that are not face-connected to the main body:
//! a sword held only along an edge, trim touching at a corner. `Join`
//! adds the fewest voxels that give each such part a face contact,
//! preferring voxels hidden among solid neighbours; only parts farther
//! than one voxel from the body are removed.

use super::components::{NEIGHBOURS_6, components};
use super::grid::VoxelGrid;
use crate::config::Isolated;
use glam::IVec3;

/// What cleaning did to the parts apart from the main body.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Cleaning {
    /// Parts joined by added voxels, and the voxels added.
    pub parts_joined: usize,
    /// Voxels added to join them.
    pub voxels_added: usize,
    /// Parts removed, and their voxels.
    pub parts_removed: usize,
    /// Voxels removed with them.
    pub voxels_removed: usize,
}

/// Cleans `solid` as `mode` says.
pub fn clean(solid: &VoxelGrid, mode: Isolated) -> (VoxelGrid, Cleaning) {
    let mut grid = solid.clone();
    let mut report = Cleaning::default();
    if mode == Isolated::Keep {
        return (grid, report);
    }
    if mode == Isolated::Join {
        // Join parts one at a time, largest first, to the body as it grows.
        loop {
            let comps = components(&grid);
            let Some((added, _part)) = (1..comps.sizes.len() as u32)
                .find_map(|part| bridge(&grid, &comps.labels, part).map(|a| (a, part)))
            else {
                break;
            };
            for c in &added {
                grid.set(c.as_uvec3(), true);
            }
            report.parts_joined += 1;
            report.voxels_added += added.len();
        }
    }
    let comps = components(&grid);
    for (i, l) in comps.labels.iter().enumerate() {
        if l.is_some_and(|l| l > 0) {
            grid.set_index(i, false);
        }
    }
    report.parts_removed = comps.sizes.len().saturating_sub(1);
    report.voxels_removed = comps.sizes.iter().skip(1).sum();
    (grid, report)
}

/// The voxels to add so part `part` gets a face contact with the main body
/// (label 0), when one of its voxels touches the body along an edge (one
/// voxel added) or at a corner (two); `None` when the part is farther away.
/// Among the ways, the one whose voxels have the most solid neighbours (the
/// least visible) wins, then the first in grid order.
fn bridge(grid: &VoxelGrid, labels: &[Option<u32>], part: u32) -> Option<Vec<IVec3>> {
    let label_at = |c: IVec3| {
        grid.get_signed(c)
            .then(|| labels[grid.index(c.as_uvec3())])
            .flatten()
    };
    let hidden = |c: IVec3| {
        NEIGHBOURS_6
            .iter()
            .filter(|d| grid.get_signed(c + **d))
            .count()
    };
    let mut best: Option<(usize, usize, Vec<IVec3>)> = None;
    for (i, l) in labels.iter().enumerate() {
        if *l != Some(part) {
            continue;
        }
        let a = grid.coord(i).as_ivec3();
        for k in 0..27 {
            let d = IVec3::new(k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1);
            if d.abs().element_sum() < 2 || label_at(a + d) != Some(0) {
                continue;
            }
            // Every path of face steps from a to a + d through empty cells
            // inside the grid: one cell for an edge, two for a corner.
            let axes: Vec<IVec3> = [IVec3::X, IVec3::Y, IVec3::Z]
                .into_iter()
                .map(|e| e * d)
                .filter(|e| *e != IVec3::ZERO)
                .collect();
            let orders: Vec<Vec<IVec3>> = match axes.len() {
                2 => vec![vec![axes[0]], vec![axes[1]]],
                _ => vec![
                    vec![axes[0], axes[0] + axes[1]],
                    vec![axes[0], axes[0] + axes[2]],
                    vec![axes[1], axes[1] + axes[0]],
                    vec![axes[1], axes[1] + axes[2]],
                    vec![axes[2], axes[2] + axes[0]],
                    vec![axes[2], axes[2] + axes[1]],
                ],
            };
            for steps in orders {
                let cells: Vec<IVec3> = steps.iter().map(|s| a + *s).collect();
                if cells
                    .iter()
                    .any(|c| !grid.contains(*c) || grid.get_signed(*c))
                {
                    continue;
                }
                let score = cells.iter().map(|c| hidden(*c)).sum::<usize>();
                let better = best
                    .as_ref()
                    .is_none_or(|(n, s, _)| cells.len() < *n || cells.len() == *n && score > *s);
                if better {
                    best = Some((cells.len(), score, cells));
                }
            }
        }
    }
    best.map(|(_, _, cells)| cells)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

    fn blocks(dims: UVec3, boxes: &[([u32; 3], [u32; 3])]) -> VoxelGrid {
        let mut g = VoxelGrid::new(dims);
        for (lo, hi) in boxes {
            for x in lo[0]..hi[0] {
                for y in lo[1]..hi[1] {
                    for z in lo[2]..hi[2] {
                        g.set(UVec3::new(x, y, z), true);
                    }
                }
            }
        }
        g
    }

    #[test]
    fn an_edge_contact_is_joined_by_one_voxel_and_removed_under_remove() {
        // Two 2 × 2 × 2 blocks sharing only the edge x = 2, y = 2; a single
        // voxel far away.
        let g = blocks(
            UVec3::new(8, 4, 2),
            &[
                ([0, 0, 0], [2, 2, 2]),
                ([2, 2, 0], [4, 4, 2]),
                ([7, 0, 0], [8, 1, 1]),
            ],
        );
        let (joined, r) = clean(&g, Isolated::Join);
        assert_eq!(components(&joined).sizes.len(), 1);
        assert_eq!((r.parts_joined, r.voxels_added), (1, 1));
        assert_eq!(
            (r.parts_removed, r.voxels_removed),
            (1, 1),
            "the far voxel goes"
        );
        assert_eq!(joined.count(), 8 + 8 + 1);
        let (removed, r) = clean(&g, Isolated::Remove);
        assert_eq!(removed.count(), 8);
        assert_eq!((r.parts_removed, r.voxels_removed), (2, 9));
        let (kept, _) = clean(&g, Isolated::Keep);
        assert_eq!(kept, g);
    }

    #[test]
    fn a_corner_contact_takes_two_voxels() {
        let g = blocks(
            UVec3::new(2, 2, 2),
            &[([0, 0, 0], [1, 1, 1]), ([1, 1, 1], [2, 2, 2])],
        );
        let (joined, r) = clean(&g, Isolated::Join);
        assert_eq!(components(&joined).sizes.len(), 1);
        assert_eq!(r.voxels_added, 2);
    }
}
