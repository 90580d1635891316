//! The window a re-tiling takes out of the layout: its bricks are removed,
//! a search is offered its cells (each with the colour it must keep), and
//! the old bricks go back unless a tiling is kept. Joining components,
//! reinforcing weak points and strengthening joints all work through it.

use crate::brick::{Brick, BrickGrid, LayoutIndex, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};

/// A tiling of a window: its bricks and the component count it leads to
/// among the window and the outside parts it touches.
pub(crate) struct Tiling {
    pub bricks: Vec<Brick>,
    pub local_components: usize,
}

/// A region taken out of a layout.
pub(crate) struct Window {
    saved: Vec<Brick>,
    /// The voxels to re-tile.
    pub cells: Vec<IVec3>,
}

impl Window {
    /// Removes the bricks `keys` from `index`.
    pub fn take_out(index: &mut LayoutIndex, keys: &[u32]) -> Self {
        let saved: Vec<Brick> = keys.iter().map(|&k| index.remove(k)).collect();
        let cells = saved
            .iter()
            .flat_map(|b| b.cells().collect::<Vec<_>>())
            .collect();
        Self { saved, cells }
    }

    /// `counts` with the window's old bricks taken away: what a tiling of
    /// it may draw on.
    pub fn counts_without(&self, counts: &TypeCounts) -> TypeCounts {
        let mut out = counts.clone();
        out.replace(&self.saved, &[]);
        out
    }

    /// Puts a tiling into the hole; returns its keys, to withdraw it again.
    pub fn place(&self, index: &mut LayoutIndex, bricks: &[Brick]) -> Vec<u32> {
        bricks.iter().map(|b| index.insert(*b)).collect()
    }

    /// Takes a placed tiling out again.
    pub fn withdraw(&self, index: &mut LayoutIndex, keys: Vec<u32>) {
        for k in keys {
            index.remove(k);
        }
    }

    /// Puts the old bricks back; returns their new keys.
    pub fn restore(self, index: &mut LayoutIndex) -> Vec<u32> {
        self.saved.into_iter().map(|b| index.insert(b)).collect()
    }
}

/// The library's one-layer footprints in both orientations, with their
/// type, largest first: a re-tiled window keeps to single layers.
pub(crate) fn flat_footprints(library: &BrickLibrary) -> Vec<(UVec3, u8)> {
    let mut footprints: Vec<(UVec3, u8)> = library
        .types
        .iter()
        .enumerate()
        .filter(|(_, t)| t.height == 1)
        .flat_map(|(i, t)| {
            let a = UVec3::new(t.width, 1, t.length);
            let b = UVec3::new(t.length, 1, t.width);
            if a == b {
                vec![(a, i as u8)]
            } else {
                vec![(a, i as u8), (b, i as u8)]
            }
        })
        .collect();
    footprints.sort_by_key(|(d, _)| std::cmp::Reverse(d.x * d.z));
    footprints
}

/// The brick of footprint `dims` at `pos` in the colour its voxels must
/// keep, if they agree on one.
pub(crate) fn painted(pos: IVec3, dims: UVec3, colors: &VoxelColors) -> Option<Brick> {
    let mut brick = Brick::unit(pos, colors.color_at(pos));
    brick.dims = dims;
    brick.color = colors.merged(brick.cells())?;
    Some(brick)
}

/// The labels (indexed by brick key) of the outside bricks at the voxels
/// directly above and below `cells`.
pub(crate) fn outside_labels(
    index: &LayoutIndex,
    cells: &[IVec3],
    labels: &[u32],
) -> HashMap<IVec3, u32> {
    let inside: HashSet<IVec3> = cells.iter().copied().collect();
    let mut out = HashMap::new();
    for c in cells {
        for d in [IVec3::Y, -IVec3::Y] {
            let v = *c + d;
            if inside.contains(&v) {
                continue;
            }
            if let Some(k) = index.key_at(v) {
                out.insert(v, labels[k as usize]);
            }
        }
    }
    out
}
