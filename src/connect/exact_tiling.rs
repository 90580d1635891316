//! Exact search in a small window: tile a set of cells with library
//! bricks so that the layout around it ends in as few components as
//! possible. Backtracking over the first uncovered cell (layer, z, x order),
//! largest bricks first, within a node budget; each complete tiling is
//! scored on a small union-find over the outside components it touches.
//!
//! A branch is cut when even its best completion cannot beat the best
//! tiling found: every brick still to come adds one component and can take
//! one away per vertical contact it has, so the count can fall by at most
//! the contacts left open, less the bricks still needed to cover the rest.
//! That is what finds the rare layouts of two 1x2 layers that are one
//! piece: almost every brick must join two pieces, and a branch with a
//! wasted contact too many is dropped at once.

use super::window::{Tiling, flat_footprints};
use crate::brick::{Brick, BrickColor};
use crate::config::BrickLibrary;
use crate::refine::TypeCounts;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};

struct Search<'a> {
    cells: Vec<IVec3>,
    inside: HashSet<IVec3>,
    covered: HashSet<IVec3>,
    /// Outside component label of the brick at each outside voxel touching the region.
    outside: &'a HashMap<IVec3, u32>,
    footprints: Vec<(UVec3, u8)>,
    /// Vertically adjacent voxel pairs with the first in the window and
    /// the second in it too or outside, each pair once.
    contacts: Vec<(IVec3, IVec3)>,
    /// The largest footprint's area.
    largest: usize,
    counts: TypeCounts,
    placed: Vec<Brick>,
    best: Option<Tiling>,
    nodes: usize,
    budget: usize,
    color: BrickColor,
}

/// Searches tilings of `cells` (the voxels of removed bricks). `outside`
/// gives the component label of outside bricks at voxels vertically next to
/// the cells. Only types with bricks to spare in `counts` are used.
pub fn best_tiling(
    cells: &[IVec3],
    outside: &HashMap<IVec3, u32>,
    library: &BrickLibrary,
    counts: TypeCounts,
    budget: usize,
    color: BrickColor,
) -> Option<Tiling> {
    let footprints = flat_footprints(library);
    let mut sorted = cells.to_vec();
    sorted.sort_by_key(|c| (c.y, c.z, c.x));
    let inside: HashSet<IVec3> = sorted.iter().copied().collect();
    let contacts = sorted
        .iter()
        .flat_map(|&c| [(c, c + IVec3::Y), (c, c - IVec3::Y)])
        .filter(|&(c, v)| outside.contains_key(&v) || v.y > c.y && inside.contains(&v))
        .collect();
    let largest = footprints.first().map_or(1, |(d, _)| (d.x * d.z) as usize);
    let mut s = Search {
        inside,
        cells: sorted,
        covered: HashSet::new(),
        outside,
        footprints,
        contacts,
        largest,
        counts,
        placed: Vec::new(),
        best: None,
        nodes: 0,
        budget,
        color,
    };
    s.recurse(0);
    s.best
}

impl Search<'_> {
    fn recurse(&mut self, from: usize) {
        self.nodes += 1;
        if self.nodes > self.budget || self.best.as_ref().is_some_and(|b| b.local_components == 1) {
            return;
        }
        if let Some(best) = &self.best
            && self.fewest_possible() >= best.local_components
        {
            return;
        }
        let Some(i) = (from..self.cells.len()).find(|&i| !self.covered.contains(&self.cells[i]))
        else {
            let n = self.score();
            if self.best.as_ref().is_none_or(|b| n < b.local_components) {
                self.best = Some(Tiling {
                    bricks: self.placed.clone(),
                    local_components: n,
                });
            }
            return;
        };
        let c = self.cells[i];
        for k in 0..self.footprints.len() {
            let (dims, ty) = self.footprints[k];
            let brick = Brick {
                pos: c,
                dims,
                color: self.color,
            };
            if !brick
                .cells()
                .all(|v| self.inside.contains(&v) && !self.covered.contains(&v))
            {
                continue;
            }
            if !self.counts.has_room(ty) {
                continue;
            }
            for v in brick.cells() {
                self.covered.insert(v);
            }
            self.counts.replace(&[], &[dims]);
            self.placed.push(brick);
            self.recurse(i + 1);
            self.placed.pop();
            self.counts.replace(&[dims], &[]);
            for v in brick.cells() {
                self.covered.remove(&v);
            }
        }
    }

    /// A lower bound on the components of any completion of this branch.
    fn fewest_possible(&self) -> usize {
        let left = self.cells.len() - self.covered.len();
        let open = self
            .contacts
            .iter()
            .filter(|(c, v)| !self.covered.contains(c) || self.inside.contains(v) && !self.covered.contains(v))
            .count();
        (self.score() + left.div_ceil(self.largest)).saturating_sub(open)
    }

    /// Components among the placed bricks and the outside parts they touch.
    fn score(&self) -> usize {
        let mut label_index: HashMap<u32, usize> = HashMap::new();
        for l in self.outside.values() {
            let n = label_index.len();
            label_index.entry(*l).or_insert(n);
        }
        let base = label_index.len();
        let mut uf = UnionFind::new(base + self.placed.len());
        let at: HashMap<IVec3, usize> = self
            .placed
            .iter()
            .enumerate()
            .flat_map(|(i, b)| b.cells().map(move |c| (c, i)))
            .collect();
        for (i, b) in self.placed.iter().enumerate() {
            for y in [b.pos.y - 1, b.end().y] {
                for c in b.footprint_at(y) {
                    if let Some(&j) = at.get(&c) {
                        uf.union((base + i) as u32, (base + j) as u32);
                    } else if let Some(l) = self.outside.get(&c) {
                        uf.union((base + i) as u32, label_index[l] as u32);
                    }
                }
            }
        }
        let (labels, _) = uf.labels();
        let mut distinct: Vec<u32> = labels.clone();
        distinct.sort_unstable();
        distinct.dedup();
        distinct.len()
    }
}
