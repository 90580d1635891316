//! Refinement 2: L-shaped conflicts. Three voxels in an L around an empty
//! one, held by bricks of different components, can never be joined by a
//! rectangular brick; a 1x1 in the empty corner makes the L a square that
//! the re-merge can cover (the seed's second procedure). This adds voxels.

use crate::brick::{Brick, BrickColor, BrickGrid, LayoutIndex, VoxelColors};
use crate::connectivity::brick_components;
use glam::IVec3;

/// Fills the empty corners of L conflicts for which `allowed` holds;
/// returns the voxels added. On a painted model a new voxel is on the
/// surface: it takes the colour of a painted voxel beside it, so no grey
/// spot shows.
pub fn fill_l_conflicts(
    index: &mut LayoutIndex,
    allowed: impl Fn(IVec3) -> bool,
    colors: &mut VoxelColors,
) -> Vec<IVec3> {
    let layout = index.layout();
    let components = brick_components(&layout);
    if components.count() <= 1 {
        return Vec::new();
    }
    let component_at = |c: IVec3| {
        index.key_at(c).map(|k| {
            let pivot = index.brick(k).pos;
            let i = layout
                .bricks
                .binary_search_by_key(&sort_key(pivot), |b| sort_key(b.pos))
                .expect("indexed brick");
            components.component_of[i]
        })
    };
    // Only an empty voxel beside a brick can be an L's corner: the grid
    // holds millions of empty voxels at high resolution, the shell far fewer.
    let mut corners: Vec<IVec3> = layout
        .bricks
        .iter()
        .flat_map(|b| b.cells().collect::<Vec<_>>())
        .flat_map(|c| [c + IVec3::X, c - IVec3::X, c + IVec3::Z, c - IVec3::Z])
        .filter(|&e| index.in_grid(e) && index.key_at(e).is_none())
        .collect();
    corners.sort_unstable_by_key(|&e| sort_key(e));
    corners.dedup();
    let mut added = Vec::new();
    for e in corners {
        if !allowed(e) {
            continue;
        }
        let conflict = [(-1, -1), (-1, 1), (1, -1), (1, 1)]
            .iter()
            .any(|&(sx, sz)| {
                let a = component_at(e + IVec3::new(sx, 0, 0));
                let b = component_at(e + IVec3::new(0, 0, sz));
                let corner = component_at(e + IVec3::new(sx, 0, sz));
                match (a, b, corner) {
                    (Some(a), Some(b), Some(c)) => a != b || a != c,
                    _ => false,
                }
            });
        if conflict {
            added.push(e);
        }
    }
    for &e in &added {
        let beside = [
            IVec3::X,
            IVec3::NEG_X,
            IVec3::Z,
            IVec3::NEG_Z,
            IVec3::Y,
            IVec3::NEG_Y,
        ]
        .into_iter()
        .find_map(|d| match colors.color_at(e + d) {
            BrickColor::Ldraw(code) => Some((code, colors.source_at(e + d)?)),
            BrickColor::Wildcard => None,
        });
        if let Some((code, source)) = beside {
            colors.paint(e, code, source);
        }
        index.insert(Brick::unit(e, colors.color_at(e)));
    }
    added
}

fn sort_key(p: IVec3) -> (i32, i32, i32) {
    (p.y, p.z, p.x)
}
