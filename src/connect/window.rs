//! The window a re-layout takes out and re-tiles: what lies around it and
//! what a tiling of it must be made of.

use crate::brick::{Brick, BrickGrid, LayoutIndex};
use crate::config::BrickLibrary;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};

/// A tiling of a window: its bricks and the component count it leads to
/// among the window and the outside parts it touches.
pub struct Tiling {
    pub bricks: Vec<Brick>,
    pub local_components: usize,
}

/// The library's one-layer footprints in both orientations, with their
/// type, largest first: a re-tiled window keeps to single layers.
pub fn flat_footprints(library: &BrickLibrary) -> Vec<(UVec3, u8)> {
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

/// The labels (indexed by brick key) of the outside bricks at the voxels
/// directly above and below `cells`.
pub fn outside_labels(index: &LayoutIndex, cells: &[IVec3], labels: &[u32]) -> HashMap<IVec3, u32> {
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
