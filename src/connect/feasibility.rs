//! Proving that no layout can connect a voxel set, and saying where.
//!
//! Bricks connect only through the layers above and below (Definition 2),
//! so two necessary conditions hold for every connected layout:
//! - the voxels are one 6-connected set: parts that touch only along an
//!   edge or at a corner can never join;
//! - a voxel with nothing directly above or below it (a "flat" voxel) must
//!   share its brick with a voxel that has: some library footprint through
//!   it, inside its layer, must reach such a voxel. Otherwise it touches the
//!   rest only side by side in a single layer.
//!
//! When either fails, every layout falls apart there.

use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::IVec3;
use serde::Serialize;

/// Where part of the model can never join the rest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Obstacle {
    pub at: [i32; 3],
    pub kind: ObstacleKind,
    /// Voxels of the part that cannot join.
    pub voxels: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum ObstacleKind {
    /// Face to face within one layer only, beyond the reach of any brick.
    SideBySide,
    /// Along an edge only.
    Edge,
    /// At a corner only.
    Corner,
    /// Not touching at all.
    Apart,
}

impl ObstacleKind {
    pub fn describe(self) -> &'static str {
        match self {
            Self::SideBySide => "touches the rest only side by side in a single layer",
            Self::Edge => "touches the rest only along an edge",
            Self::Corner => "touches the rest only at a corner",
            Self::Apart => "does not touch the rest",
        }
    }
}

/// Every obstacle; empty when neither condition rules a connected layout
/// out (which does not promise one exists).
pub fn obstacles(voxels: &[IVec3], library: &BrickLibrary) -> Vec<Obstacle> {
    let set: HashSet<IVec3> = voxels.iter().copied().collect();
    let mut out = disconnected_parts(voxels);
    if voxels.len() > 1 && !is_one_brick(voxels, library) {
        out.extend(unreachable_flat_voxels(voxels, &set, library));
    }
    out
}

fn disconnected_parts(voxels: &[IVec3]) -> Vec<Obstacle> {
    let index: HashMap<IVec3, usize> = voxels.iter().enumerate().map(|(i, &v)| (v, i)).collect();
    let mut uf = UnionFind::new(voxels.len());
    for (i, v) in voxels.iter().enumerate() {
        for d in [IVec3::X, IVec3::Y, IVec3::Z] {
            if let Some(&j) = index.get(&(*v + d)) {
                uf.union(i as u32, j as u32);
            }
        }
    }
    let (labels, n) = uf.labels();
    if n <= 1 {
        return Vec::new();
    }
    let mut sizes = vec![0usize; n];
    for &l in &labels {
        sizes[l as usize] += 1;
    }
    let main = (0..n)
        .max_by_key(|&l| (sizes[l], std::cmp::Reverse(l)))
        .expect("parts") as u32;
    (0..n as u32)
        .filter(|&l| l != main)
        .map(|part| {
            // The closest contact of this part with the main part.
            let mut best: Option<(i32, IVec3)> = None;
            for (i, v) in voxels
                .iter()
                .enumerate()
                .filter(|(i, _)| labels[*i] == part)
            {
                let _ = i;
                for d in (0..27).map(|k| IVec3::new(k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1)) {
                    if let Some(&j) = index.get(&(*v + d))
                        && labels[j] == main
                    {
                        let rank = d.abs().element_sum();
                        if best.is_none_or(|(r, _)| rank < r) {
                            best = Some((rank, *v));
                        }
                    }
                }
            }
            let first = voxels
                .iter()
                .zip(&labels)
                .find(|(_, l)| **l == part)
                .map(|(v, _)| *v);
            let (kind, at) = match best {
                Some((2, at)) => (ObstacleKind::Edge, at),
                Some((_, at)) => (ObstacleKind::Corner, at),
                None => (ObstacleKind::Apart, first.unwrap_or_default()),
            };
            Obstacle {
                at: at.to_array(),
                kind,
                voxels: sizes[part as usize],
            }
        })
        .collect()
}

/// Whether the whole set is exactly one library brick (which is connected).
fn is_one_brick(voxels: &[IVec3], library: &BrickLibrary) -> bool {
    let lo = voxels.iter().fold(IVec3::MAX, |a, v| a.min(*v));
    let hi = voxels.iter().fold(IVec3::MIN, |a, v| a.max(*v));
    let dims = (hi - lo + 1).as_uvec3();
    (dims.x * dims.y * dims.z) as usize == voxels.len() && library.find(dims).is_some()
}

/// Flat voxels no brick footprint can tie to a voxel with vertical contact,
/// grouped by layer region.
fn unreachable_flat_voxels(
    voxels: &[IVec3],
    set: &HashSet<IVec3>,
    library: &BrickLibrary,
) -> Vec<Obstacle> {
    let supported = |v: IVec3| set.contains(&(v + IVec3::Y)) || set.contains(&(v - IVec3::Y));
    let footprints: Vec<(i32, i32)> = library
        .types
        .iter()
        .filter(|t| t.height == 1)
        .flat_map(|t| {
            [
                (t.width as i32, t.length as i32),
                (t.length as i32, t.width as i32),
            ]
        })
        .collect();
    let reachable = |v: IVec3| {
        footprints.iter().any(|&(w, l)| {
            (0..w).any(|ox| {
                (0..l).any(|oz| {
                    let origin = v - IVec3::new(ox, 0, oz);
                    let cells =
                        (0..w).flat_map(|x| (0..l).map(move |z| origin + IVec3::new(x, 0, z)));
                    let mut any_support = false;
                    for c in cells {
                        if !set.contains(&c) {
                            return false;
                        }
                        any_support |= supported(c);
                    }
                    any_support
                })
            })
        })
    };
    let stuck: Vec<IVec3> = voxels
        .iter()
        .copied()
        .filter(|&v| !supported(v) && !reachable(v))
        .collect();
    // One obstacle per 4-connected group of stuck voxels.
    let index: HashMap<IVec3, usize> = stuck.iter().enumerate().map(|(i, &v)| (v, i)).collect();
    let mut uf = UnionFind::new(stuck.len());
    for (i, v) in stuck.iter().enumerate() {
        for d in [IVec3::X, IVec3::Z] {
            if let Some(&j) = index.get(&(*v + d)) {
                uf.union(i as u32, j as u32);
            }
        }
    }
    let (labels, n) = uf.labels();
    (0..n as u32)
        .map(|g| {
            let members: Vec<IVec3> = stuck
                .iter()
                .zip(&labels)
                .filter(|(_, l)| **l == g)
                .map(|(v, _)| *v)
                .collect();
            Obstacle {
                at: members[0].to_array(),
                kind: ObstacleKind::SideBySide,
                voxels: members.len(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;

    fn block(lo: [i32; 3], hi: [i32; 3]) -> Vec<IVec3> {
        let mut out = Vec::new();
        for y in lo[1]..hi[1] {
            for z in lo[2]..hi[2] {
                for x in lo[0]..hi[0] {
                    out.push(IVec3::new(x, y, z));
                }
            }
        }
        out
    }

    #[test]
    fn parts_that_cannot_connect_are_found_and_named() {
        let lib = Settings::embedded_default().library;
        // Two 2x2x2 blocks along one edge.
        let mut v = block([0, 0, 0], [2, 2, 2]);
        v.extend(block([2, 2, 0], [4, 4, 2]));
        let o = obstacles(&v, &lib);
        assert_eq!(o.len(), 1);
        assert_eq!((o[0].kind, o[0].voxels), (ObstacleKind::Edge, 8));
        // Touching at one corner only.
        let mut v = block([0, 0, 0], [1, 1, 1]);
        v.extend(block([1, 1, 1], [2, 2, 2]));
        assert_eq!(obstacles(&v, &lib)[0].kind, ObstacleKind::Corner);
        // A flat row sticking out ten studs from a tower: the tip is beyond
        // the longest brick (1x8) from any supported voxel.
        let mut v = block([0, 0, 0], [1, 3, 1]);
        v.extend(block([1, 1, 0], [11, 2, 1]));
        let o = obstacles(&v, &lib);
        assert_eq!(o.len(), 1);
        assert_eq!(
            (o[0].kind, o[0].voxels, o[0].at),
            (ObstacleKind::SideBySide, 3, [8, 1, 0])
        );
        // A single flat layer of two 2x2 squares cannot be one brick... but a
        // 2x4 can: so it is not proven impossible.
        assert!(obstacles(&block([0, 0, 0], [4, 1, 2]), &lib).is_empty());
        // A flat 3x3 layer can only be several bricks, none touching another.
        let o = obstacles(&block([0, 0, 0], [3, 1, 3]), &lib);
        assert_eq!(o[0].kind, ObstacleKind::SideBySide);
        // Stacked blocks are fine.
        assert!(obstacles(&block([0, 0, 0], [3, 3, 3]), &lib).is_empty());
    }
}
