//! Proving that no layout can connect a voxel set, and saying where.
//!
//! Bricks connect only through the layers above and below (Definition 2),
//! so two necessary conditions hold for every connected layout:
//! - the voxels are one 6-connected set: parts that touch only along an
//!   edge or at a corner can never join;
//! - every voxel's brick must touch, from above or below, a brick that
//!   leads on to the main body: a part whose only contacts with the body are
//!   side by side, out of reach of any brick that also has a vertical
//!   contact on the body's side, touches it only side by side in a layer.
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
    let (mut out, main) = disconnected_parts(voxels);
    if main.len() > 1 && !is_one_brick(&main, library) {
        let set: HashSet<IVec3> = main.iter().copied().collect();
        out.extend(unreachable_voxels(&main, &set, library));
    }
    out
}

/// The parts 6-disconnected from the largest one, and the largest one's voxels.
fn disconnected_parts(voxels: &[IVec3]) -> (Vec<Obstacle>, Vec<IVec3>) {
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
        return (Vec::new(), voxels.to_vec());
    }
    let mut sizes = vec![0usize; n];
    for &l in &labels {
        sizes[l as usize] += 1;
    }
    let main = (0..n)
        .max_by_key(|&l| (sizes[l], std::cmp::Reverse(l)))
        .expect("parts") as u32;
    let main_voxels = voxels
        .iter()
        .zip(&labels)
        .filter(|(_, l)| **l == main)
        .map(|(v, _)| *v)
        .collect();
    let parts = (0..n as u32)
        .filter(|&l| l != main)
        .map(|part| {
            // The closest contact of this part with the main part.
            let mut best: Option<(i32, IVec3)> = None;
            for (_, v) in voxels
                .iter()
                .enumerate()
                .filter(|(i, _)| labels[*i] == part)
            {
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
        .collect();
    (parts, main_voxels)
}

/// Whether the whole set is exactly one library brick (which is connected).
fn is_one_brick(voxels: &[IVec3], library: &BrickLibrary) -> bool {
    let lo = voxels.iter().fold(IVec3::MAX, |a, v| a.min(*v));
    let hi = voxels.iter().fold(IVec3::MIN, |a, v| a.max(*v));
    let dims = (hi - lo + 1).as_uvec3();
    (dims.x * dims.y * dims.z) as usize == voxels.len() && library.find(dims).is_some()
}

/// Voxels no chain of bricks can tie to the main body. In any connected
/// layout, the brick of a voxel touches, from above or below, a brick that
/// leads to the root, so the voxels that can belong to the root's piece are
/// found by alternating two moves from the root: any library footprint
/// through a voxel reached vertically (its brick), then one layer up or down
/// (the next brick). Whatever this never reaches is stuck, whichever layout
/// is chosen; the stuck voxels are grouped by 4-connected layer region.
fn unreachable_voxels(
    voxels: &[IVec3],
    set: &HashSet<IVec3>,
    library: &BrickLibrary,
) -> Vec<Obstacle> {
    let footprints: Vec<(i32, i32)> = {
        let mut f: Vec<(i32, i32)> = library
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
        f.sort_unstable();
        f.dedup();
        f
    };
    // The root: the bottom of the tallest column, which lies in the body of
    // the model rather than in an appendix; a second root is tried when the
    // first one's piece is not most of the model.
    let mut best: Option<HashSet<IVec3>> = None;
    let mut tried: HashSet<IVec3> = HashSet::new();
    for _ in 0..3 {
        let root = voxels
            .iter()
            .copied()
            .filter(|v| !tried.contains(v) && best.as_ref().is_none_or(|b| !b.contains(v)))
            .max_by_key(|v| (column_height(set, *v), std::cmp::Reverse((v.y, v.z, v.x))));
        let Some(root) = root else { break };
        tried.insert(root);
        let reached = reach(root, set, &footprints);
        let done = reached.len() * 2 > voxels.len();
        if best.as_ref().is_none_or(|b| reached.len() > b.len()) {
            best = Some(reached);
        }
        if done {
            break;
        }
    }
    let reached = best.unwrap_or_default();
    let stuck: Vec<IVec3> = voxels
        .iter()
        .copied()
        .filter(|v| !reached.contains(v))
        .collect();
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

/// Voxels in the vertical run through `v` (above and below it).
fn column_height(set: &HashSet<IVec3>, v: IVec3) -> i32 {
    let mut n = 1;
    let mut up = v + IVec3::Y;
    while set.contains(&up) {
        n += 1;
        up += IVec3::Y;
    }
    let mut down = v - IVec3::Y;
    while set.contains(&down) {
        n += 1;
        down -= IVec3::Y;
    }
    n
}

/// The voxels that can share a piece with `root` (see `unreachable_voxels`).
fn reach(root: IVec3, set: &HashSet<IVec3>, footprints: &[(i32, i32)]) -> HashSet<IVec3> {
    // `entered`: reached by a vertical contact (or the root): its brick may
    // be any footprint through it. `in_brick`: covered by such a brick.
    let mut entered: HashSet<IVec3> = HashSet::from_iter([root]);
    let mut in_brick: HashSet<IVec3> = HashSet::new();
    let mut queue = vec![root];
    while let Some(v) = queue.pop() {
        for &(w, l) in footprints {
            for ox in 0..w {
                for oz in 0..l {
                    let origin = v - IVec3::new(ox, 0, oz);
                    let fits = (0..w)
                        .all(|x| (0..l).all(|z| set.contains(&(origin + IVec3::new(x, 0, z)))));
                    if !fits {
                        continue;
                    }
                    for x in 0..w {
                        for z in 0..l {
                            let c = origin + IVec3::new(x, 0, z);
                            if in_brick.insert(c) {
                                for n in [c + IVec3::Y, c - IVec3::Y] {
                                    if set.contains(&n) && entered.insert(n) {
                                        queue.push(n);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    in_brick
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
        // A ledge one layer thick beside a tower, with a post on its far
        // end: the post has vertical contact, but only with the ledge, and
        // the ledge is out of every brick's reach of the tower.
        let mut v = block([0, 0, 0], [1, 3, 1]);
        v.extend(block([1, 1, 0], [11, 2, 1]));
        v.extend(block([10, 2, 0], [11, 3, 1]));
        let o = obstacles(&v, &lib);
        assert_eq!(o.iter().map(|o| o.voxels).sum::<usize>(), 3 + 1, "{o:?}");
        // Stacked blocks are fine.
        assert!(obstacles(&block([0, 0, 0], [3, 3, 3]), &lib).is_empty());
    }
}
