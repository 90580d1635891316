//! Proving that no layout can connect a voxel set, and saying where.
//!
//! Bricks connect only through the layers above and below (Definition 2),
//! so two necessary conditions hold for every connected layout:
//! - the voxels are one 6-connected set: parts that touch only along an
//!   edge or at a corner can never join;
//! - the brick of every voxel leads, brick by brick through vertical
//!   contacts, to the rest of the model. `Prover` follows every such chain
//!   of disjoint library bricks from a voxel; when all of them stay inside
//!   a small closed set of voxels, that voxel's piece stays inside it in
//!   every layout. This is where a part touches the rest only side by side
//!   in a single layer, out of reach of any brick with a vertical contact
//!   on the far side.
//!
//! Following chains of disjoint bricks one by one grows with the number of
//! chains, so past its limits the prover forgets that a chain's bricks are
//! disjoint: every library brick through a voxel above or below a brick
//! reached is reached too, breadth first, each voxel's bricks once. That
//! reaches every voxel a chain of disjoint bricks reaches and more, so a
//! closed set it finds is closed for chains too, and it grows with the
//! voxels reached, not the chains: a thin leg under a one-layer seat is
//! proven where the chains gave up.
//!
//! A part that no chain closes may still sit in a hook of voxels with
//! nothing above or below them, which no set of disjoint bricks can all
//! tie to a contact (`bare_cover`).
//!
//! When any of these fails, every layout falls apart there.

use super::bare_cover::uncoverable;
use super::relayout::{labels, largest_piece};
use crate::brick::{BrickGrid, LayoutIndex};
use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};
use serde::Serialize;
use std::collections::VecDeque;
use std::sync::OnceLock;

/// Where part of the model can never join the rest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Obstacle {
    /// The voxel where it fails (grid coordinates).
    pub at: [i32; 3],
    /// How it touches the rest.
    pub kind: ObstacleKind,
    /// Voxels of the part that cannot join: for `SideBySide`, the voxels
    /// its piece is confined to, whatever the layout.
    pub voxels: usize,
}

/// How a part that cannot join touches the rest of the model.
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
    /// The kind as a phrase for a sentence about the part.
    pub fn describe(self) -> &'static str {
        match self {
            Self::SideBySide => "touches the rest only side by side in a single layer",
            Self::Edge => "touches the rest only along an edge",
            Self::Corner => "touches the rest only at a corner",
            Self::Apart => "does not touch the rest",
        }
    }
}

/// The parts of the voxels that are not 6-connected to the largest one.
pub fn obstacles(voxels: &[IVec3]) -> Vec<Obstacle> {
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
        .collect()
}

/// A proof that a part cannot join: where, and the voxels its piece is
/// confined to.
#[derive(Debug, Clone, PartialEq)]
pub struct Proof {
    /// Where and how it fails.
    pub obstacle: Obstacle,
    /// Nearest the stuck voxel first.
    pub part: Vec<IVec3>,
}

/// Proofs over one voxel set, kept between calls: the voxels shown to be
/// stuck and those whose chains could not be closed.
pub struct Prover {
    space: BrickSpace,
    stuck: HashSet<IVec3>,
    open: HashSet<IVec3>,
    /// Parts the hook proof was tried on.
    hooks_tried: HashSet<Vec<IVec3>>,
    /// The model's hanging columns (`bare_cover`), found when a hook
    /// proof first needs them.
    hanging: OnceLock<HashSet<IVec3>>,
}

/// A chain search gives up (and the breadth-first reach takes over) past
/// this many voxels reached...
const MAX_CLOSED_VOXELS: usize = 96;
/// ...or this many bricks placed.
const MAX_CHAIN_NODES: usize = 4_000;
/// The breadth-first reach gives up (proves nothing) past this many
/// voxels: three times what the chains may reach, so a leg with the part
/// of a seat a brick on it covers is proven, and what it costs where
/// nothing is proven stays small (0.1 s more connect on the bunny at 128,
/// with 32 loose parts tried every round).
const MAX_REACH_VOXELS: usize = 300;

/// The voxels and every library brick that fits in them, found per voxel
/// once and kept.
struct BrickSpace {
    set: HashSet<IVec3>,
    /// Every library size in both orientations.
    boxes: Vec<UVec3>,
    through: HashMap<IVec3, Vec<(IVec3, UVec3)>>,
}

impl BrickSpace {
    /// `limit`, or half the voxels if that is fewer: past half the model no
    /// proof can come (see `Prover::prove`).
    fn at_most_half(&self, limit: usize) -> usize {
        limit.min(self.set.len() / 2)
    }

    /// Library bricks (pivot, size) that cover `c` and lie inside the set.
    fn bricks_through(&mut self, c: IVec3) -> Vec<(IVec3, UVec3)> {
        if let Some(list) = self.through.get(&c) {
            return list.clone();
        }
        let mut out = Vec::new();
        for &d in &self.boxes {
            let di = d.as_ivec3();
            for oy in 0..di.y {
                for oz in 0..di.z {
                    for ox in 0..di.x {
                        let pos = c - IVec3::new(ox, oy, oz);
                        if cells_of(pos, d).all(|v| self.set.contains(&v)) {
                            out.push((pos, d));
                        }
                    }
                }
            }
        }
        self.through.insert(c, out.clone());
        out
    }
}

impl Prover {
    /// A prover over `voxels` with the library's brick sizes.
    pub fn new(voxels: &[IVec3], library: &BrickLibrary) -> Self {
        let mut boxes: Vec<UVec3> = library
            .types
            .iter()
            .flat_map(|t| {
                [
                    UVec3::new(t.width, t.height, t.length),
                    UVec3::new(t.length, t.height, t.width),
                ]
            })
            .collect();
        boxes.sort_unstable_by_key(|d| d.to_array());
        boxes.dedup();
        Self {
            space: BrickSpace {
                set: voxels.iter().copied().collect(),
                boxes,
                through: HashMap::new(),
            },
            stuck: HashSet::new(),
            open: HashSet::new(),
            hooks_tried: HashSet::new(),
            hanging: OnceLock::new(),
        }
    }

    /// Whether `c` was shown to be stuck in a part that cannot join the rest.
    pub fn is_stuck(&self, c: IVec3) -> bool {
        self.stuck.contains(&c)
    }

    /// Proofs for the components of `index` other than the largest one
    /// that hold no voxel shown stuck before.
    pub fn prove_loose(&mut self, index: &LayoutIndex) -> Vec<Proof> {
        let (labels, count) = labels(index);
        let mut parts: Vec<Vec<IVec3>> = vec![Vec::new(); count];
        for k in index.keys() {
            parts[labels[k as usize] as usize].extend(index.brick(k).cells());
        }
        for p in &mut parts {
            p.sort_unstable_by_key(|c| (c.y, c.z, c.x));
        }
        // The largest part stays; the others are tried from the lowest up.
        if count > 0 {
            parts.swap_remove(largest_piece(index, &labels, count) as usize);
        }
        parts.sort_unstable_by_key(|p| p.first().map(|c| (c.y, c.z, c.x)));
        // A part's own voxels are in reach of its chains, so a part too big
        // to be closed is not tried.
        let most = self.space.at_most_half(MAX_REACH_VOXELS);
        let mut out = Vec::new();
        // A part whose bricks reach into a proof's voxels is still tried:
        // what that proof reached is not proof that this part cannot join.
        for part in &parts {
            if part.len() <= most && !part.iter().all(|c| self.is_stuck(*c)) {
                out.extend(self.prove(part));
            }
        }
        out
    }

    /// Tries each of `cells` in turn; the first whose every brick chain
    /// stays in a closed set of at most half the model gives the obstacle
    /// (the half keeps the obstacle on the small side of the split).
    /// So does one whose brick can never touch another brick, unless the
    /// whole model is one brick.
    ///
    /// The breadth-first reach is tried once: from any of the cells it
    /// covers about the same voxels.
    pub fn prove(&mut self, cells: &[IVec3]) -> Option<Proof> {
        let mut may_reach = true;
        for &c in cells {
            if self.stuck.contains(&c) || self.open.contains(&c) {
                continue;
            }
            match self.closure(c, &mut may_reach) {
                Some(Closure {
                    reached: part,
                    linked,
                    exact,
                }) if part.len() * 2 <= self.space.set.len() || !linked && !self.is_one_brick() => {
                    // Nearest the stuck voxel first.
                    let mut part: Vec<IVec3> = part.into_iter().collect();
                    part.sort_unstable_by_key(|v| ((*v - c).length_squared(), v.y, v.z, v.x));
                    // What chains reach is stuck with `c`; what the wider
                    // breadth-first reach adds may belong to a piece that
                    // leaves it, so only the cells tried are.
                    if exact {
                        self.stuck.extend(part.iter().copied());
                    } else {
                        let tried: HashSet<IVec3> = cells.iter().copied().collect();
                        self.stuck
                            .extend(part.iter().copied().filter(|v| tried.contains(v)));
                    }
                    return Some(Proof {
                        obstacle: Obstacle {
                            at: c.to_array(),
                            kind: ObstacleKind::SideBySide,
                            voxels: part.len(),
                        },
                        part,
                    });
                }
                _ => {
                    self.open.insert(c);
                }
            }
        }
        // A part no chain closes may still be caught in a hook of bare
        // voxels (`bare_cover`), tried once per part; the hook's argument
        // needs more than one brick.
        if !self.hooks_tried.insert(cells.to_vec()) || self.is_one_brick() {
            return None;
        }
        let region = uncoverable(cells, &self.space.set, &self.space.boxes, &self.hanging)?;
        self.stuck.extend(cells.iter().copied());
        Some(Proof {
            obstacle: Obstacle {
                at: cells.first()?.to_array(),
                kind: ObstacleKind::SideBySide,
                voxels: region.len(),
            },
            part: region,
        })
    }

    /// Every voxel some chain of disjoint bricks from `c`'s brick reaches,
    /// or, past the chains' limits, the breadth-first reach; `None` when
    /// that gives up too. `may_reach` says whether the breadth-first reach
    /// may still be tried, and is cleared when it is.
    fn closure(&mut self, c: IVec3, may_reach: &mut bool) -> Option<Closure> {
        let first = self.space.bricks_through(c);
        let most = self.space.at_most_half(MAX_CLOSED_VOXELS);
        let mut chains = Chains {
            space: &mut self.space,
            occupied: HashSet::new(),
            reached: HashSet::new(),
            nodes: 0,
            most,
        };
        let followed = first
            .iter()
            .try_for_each(|&(pos, dims)| chains.follow(pos, dims, true));
        if followed.is_err() {
            return std::mem::take(may_reach)
                .then(|| self.reach(first))
                .flatten();
        }
        Some(Closure {
            linked: chains.nodes > first.len(),
            reached: chains.reached,
            exact: true,
        })
    }

    /// Every voxel reached breadth first from the `first` bricks (those
    /// through `c`), bricks taken to overlap freely (see the module's
    /// note); `None` past its limit.
    fn reach(&mut self, first: Vec<(IVec3, UVec3)>) -> Option<Closure> {
        let most = self.space.at_most_half(MAX_REACH_VOXELS);
        let mut reached: HashSet<IVec3> = first
            .iter()
            .flat_map(|&(pos, dims)| cells_of(pos, dims))
            .collect();
        let mut touched: HashSet<IVec3> = HashSet::new();
        let mut placed: HashSet<(IVec3, UVec3)> = first.iter().copied().collect();
        let mut queue: VecDeque<(IVec3, UVec3)> = first.into();
        let mut linked = false;
        while let Some((pos, dims)) = queue.pop_front() {
            let top = pos.y + dims.y as i32;
            for contact in cells_of(pos, dims.with_y(1)).flat_map(|v| [v - IVec3::Y, v.with_y(top)])
            {
                if !self.space.set.contains(&contact) || !touched.insert(contact) {
                    continue;
                }
                for brick in self.space.bricks_through(contact) {
                    if placed.insert(brick) {
                        linked = true;
                        reached.extend(cells_of(brick.0, brick.1));
                        queue.push_back(brick);
                    }
                }
                if reached.len() > most {
                    return None;
                }
            }
        }
        Some(Closure {
            reached,
            linked,
            exact: false,
        })
    }

    /// Whether the whole set is exactly one library brick.
    fn is_one_brick(&self) -> bool {
        let set = &self.space.set;
        let lo = set.iter().fold(IVec3::MAX, |a, v| a.min(*v));
        let hi = set.iter().fold(IVec3::MIN, |a, v| a.max(*v));
        let dims = (hi - lo + 1).as_uvec3();
        (dims.x * dims.y * dims.z) as usize == set.len() && self.space.boxes.contains(&dims)
    }
}

/// The voxels a piece through one voxel is confined to in every layout.
struct Closure {
    reached: HashSet<IVec3>,
    /// Some brick beyond those through the voxel is reached.
    linked: bool,
    /// Reached by chains of disjoint bricks, not the wider breadth-first
    /// reach.
    exact: bool,
}

/// A depth-first walk over chains of disjoint bricks.
struct Chains<'a> {
    space: &'a mut BrickSpace,
    occupied: HashSet<IVec3>,
    reached: HashSet<IVec3>,
    nodes: usize,
    /// Voxels reached past which the walk gives up.
    most: usize,
}

/// The walk gave up: it went past its limits.
struct GaveUp;

impl Chains<'_> {
    /// Places the brick, then every brick that can follow it in a chain.
    /// The first bricks (those through the start voxel) are all placed
    /// before the size limit applies: a voxel whose brick can touch no
    /// other is proven stuck whatever their size.
    fn follow(&mut self, pos: IVec3, dims: UVec3, first: bool) -> Result<(), GaveUp> {
        self.nodes += 1;
        if self.nodes > MAX_CHAIN_NODES {
            return Err(GaveUp);
        }
        self.occupied.extend(cells_of(pos, dims));
        self.reached.extend(cells_of(pos, dims));
        if !first && self.reached.len() > self.most {
            return Err(GaveUp);
        }
        let top = pos.y + dims.y as i32;
        let contacts: Vec<IVec3> = cells_of(pos, dims.with_y(1))
            .flat_map(|c| [c - IVec3::Y, c.with_y(top)])
            .filter(|v| self.space.set.contains(v) && !self.occupied.contains(v))
            .collect();
        for v in contacts {
            for (p, d) in self.space.bricks_through(v) {
                if cells_of(p, d).all(|c| !self.occupied.contains(&c)) {
                    self.follow(p, d, false)?;
                }
            }
        }
        for c in cells_of(pos, dims) {
            self.occupied.remove(&c);
        }
        Ok(())
    }
}

/// The voxels of a box.
fn cells_of(pos: IVec3, dims: UVec3) -> impl Iterator<Item = IVec3> {
    let d = dims.as_ivec3();
    (0..d.y).flat_map(move |y| {
        (0..d.z).flat_map(move |z| (0..d.x).map(move |x| pos + IVec3::new(x, y, z)))
    })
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

    fn prove_any(v: &[IVec3]) -> Option<Obstacle> {
        Prover::new(v, &Settings::embedded_default().library)
            .prove(v)
            .map(|p| p.obstacle)
    }

    #[test]
    fn parts_that_cannot_connect_are_found_and_named() {
        // Two 2x2x2 blocks along one edge.
        let mut v = block([0, 0, 0], [2, 2, 2]);
        v.extend(block([2, 2, 0], [4, 4, 2]));
        let o = obstacles(&v);
        assert_eq!(o.len(), 1);
        assert_eq!((o[0].kind, o[0].voxels), (ObstacleKind::Edge, 8));
        // Touching at one corner only.
        let mut v = block([0, 0, 0], [1, 1, 1]);
        v.extend(block([1, 1, 1], [2, 2, 2]));
        assert_eq!(obstacles(&v)[0].kind, ObstacleKind::Corner);
        assert!(obstacles(&block([0, 0, 0], [3, 3, 3])).is_empty());
    }

    #[test]
    fn chains_that_stay_in_a_closed_part_prove_it_stuck() {
        let lib = Settings::embedded_default().library;
        // A flat row sticking out ten studs from a tower: every brick
        // through the tip lies within the 8 voxels beyond the tower's
        // reach, and none of them has a vertical contact.
        let mut v = block([-5, 0, -2], [1, 3, 3]);
        v.extend(block([1, 1, 0], [11, 2, 1]));
        let mut p = Prover::new(&v, &lib);
        assert_eq!(
            p.prove(&[IVec3::new(1, 1, 0)]),
            None,
            "a 1x2 joins it to the tower"
        );
        let o = p
            .prove(&[IVec3::new(10, 1, 0)])
            .expect("the tip is stuck")
            .obstacle;
        assert_eq!(
            (o.kind, o.voxels, o.at),
            (ObstacleKind::SideBySide, 8, [10, 1, 0])
        );
        assert!(p.is_stuck(IVec3::new(3, 1, 0)) && !p.is_stuck(IVec3::new(2, 1, 0)));
        // A post on the far end of the ledge leads back only to the ledge.
        v.extend(block([10, 2, 0], [11, 3, 1]));
        let o = Prover::new(&v, &lib)
            .prove(&[IVec3::new(10, 2, 0)])
            .expect("stuck");
        assert_eq!((o.obstacle.voxels, o.part.len()), (8 + 1, 8 + 1));
        // A flat 3x3 layer can only be several bricks, none touching
        // another; a flat 2x4 layer can be one brick.
        assert!(prove_any(&block([0, 0, 0], [3, 1, 3])).is_some());
        assert_eq!(prove_any(&block([0, 0, 0], [4, 1, 2])), None);
        assert_eq!(prove_any(&block([0, 0, 0], [3, 3, 3])), None);
    }

    #[test]
    fn a_thin_leg_under_a_one_layer_seat_is_proven_where_chains_give_up() {
        // A chair: a seat one layer thick (24 x 24 at y 12) on a front leg
        // two voxels wide, a back along its far edge on two back legs.
        let mut v = block([0, 12, 0], [24, 13, 24]);
        v.extend(block([12, 0, 0], [14, 12, 1]));
        v.extend(block([0, 13, 23], [24, 25, 24]));
        v.extend(block([0, 0, 23], [1, 12, 24]));
        v.extend(block([23, 0, 23], [24, 12, 24]));
        let mut p = Prover::new(&v, &Settings::embedded_default().library);
        let foot = IVec3::new(12, 0, 0);
        let proof = p.prove(&[foot]).expect("the front leg is stuck");
        // Chains of 1x1s and 1x2s wind up and down the leg past any limit;
        // reached breadth first: the leg's 24 voxels, and in the seat what
        // a brick through the leg's top covers: rows z 0 and 1 from x 5
        // to 20 (2x8s along x) and x 11 to 14 from z 2 to 7 (2x8s along z).
        assert_eq!(proof.obstacle.voxels, 24 + 2 * 16 + 4 * 6);
        assert_eq!(proof.obstacle.at, foot.to_array());
        // Only the voxels tried are stuck: a seat voxel reached may be in
        // a piece that leaves the leg.
        assert!(p.is_stuck(foot) && !p.is_stuck(IVec3::new(12, 12, 0)));
    }

    #[test]
    fn loose_parts_are_proven_whatever_the_order_of_their_bricks() {
        use crate::brick::{Brick, Layout};
        // A tower of three 2x2 bricks listed first, so its piece gets the
        // first label, and a lone 1x1 below its lowest layer.
        let mut bricks: Vec<Brick> = (1..4)
            .map(|y| Brick::wildcard([0, y, 0], [2, 1, 2]))
            .collect();
        bricks.push(Brick::wildcard([5, 0, 0], [1, 1, 1]));
        let layout = Layout {
            dims: glam::UVec3::new(6, 4, 2),
            bricks,
        };
        let voxels: Vec<IVec3> = layout
            .bricks
            .iter()
            .flat_map(|b| b.cells().collect::<Vec<_>>())
            .collect();
        let proofs = Prover::new(&voxels, &Settings::embedded_default().library)
            .prove_loose(&layout.index());
        assert_eq!(proofs.len(), 1);
        assert_eq!(proofs[0].obstacle.at, [5, 0, 0]);
    }

    #[test]
    fn a_brick_that_comes_back_to_its_own_layer_is_no_way_out() {
        // The bunny's ear at resolution 16: a 2x3 overhang in layer 1 beside
        // a 2x2 on three supports, with two single voxels above it. Voxel by voxel,
        // (7, 1, 4) reaches the 1x1 at (6, 2, 5) through a 2x3, and that one
        // leads down to (6, 1, 5), from where a 1x3 reaches the support: but
        // (6, 1, 5) belongs to the 2x3 already. Chains of disjoint bricks
        // see that the overhang's corner can never join.
        let mut v = block([4, 0, 5], [6, 1, 7]);
        v.retain(|c| *c != IVec3::new(5, 0, 5));
        v.extend(block([4, 1, 5], [6, 2, 7]));
        v.extend(block([6, 1, 4], [8, 2, 7]));
        v.extend([IVec3::new(7, 2, 4), IVec3::new(6, 2, 5)]);
        v.extend(block([0, -3, 0], [10, 0, 10])); // the head below
        let mut p = Prover::new(&v, &Settings::embedded_default().library);
        let o = p
            .prove(&[IVec3::new(7, 1, 4)])
            .expect("the corner is stuck")
            .obstacle;
        assert_eq!(o.voxels, 6 + 2);
        assert_eq!(
            p.prove(&[IVec3::new(6, 1, 6)]),
            None,
            "a 1x2 onto (5, 0, 6)"
        );
    }
}
