//! Greedy re-tiling of a window, for windows too big for the exact search:
//! the window's cells start as 1x1 pieces and are merged into library
//! footprints, always taking next the footprint that joins components best
//! (the boundary re-merge of Testuz, Schwartzburg & Pauly, 2013, whose
//! score rewards a brick for every component it joins). What "best" means
//! differs between restarts (see `priority`): joining the most, joining
//! onto the biggest piece, or the biggest loose piece first.
//!
//! Merging never loses a connection (the merged brick touches everything
//! its parts touched), so the component count only falls as the merges go
//! on. Every footprint that can ever be placed is a valid candidate at the
//! start, when all pieces are 1x1; the heap holds them all and re-scores a
//! candidate lazily when it comes out, putting it back if its score
//! changed. Ties are broken by area (fewer bricks), then by a seeded hash:
//! each seed is one reproducible restart.

use super::window::{Tiling, flat_footprints, painted};
use crate::automaton::rules::cell_rng::splitmix;
use crate::brick::{Brick, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};
use std::collections::BinaryHeap;

/// Tiles `cells` greedily with the library's one-layer footprints, each
/// brick in the colour its voxels keep (`colors`), the result scored like
/// `exact_tiling::best_tilings`'s. `outside` gives the component label of
/// the outside brick at voxels vertically next to the cells,
/// `outside_mass` the voxels of each component by label; only bricks with
/// room in `counts` are used. `None` when the pieces cannot all end as
/// library bricks within the counts.
pub(crate) fn greedy_tiling(
    cells: &[IVec3],
    outside: &HashMap<IVec3, u32>,
    outside_mass: &[u32],
    library: &BrickLibrary,
    mut counts: TypeCounts,
    colors: &VoxelColors,
    seed: u64,
) -> Option<Tiling> {
    let inside: HashSet<IVec3> = cells.iter().copied().collect();
    let footprints = flat_footprints(library);
    library.find(UVec3::ONE)?;
    // Union-find nodes: outside labels first, then one per piece ever made
    // (each merge makes one, and there are fewer merges than cells).
    let mut outside_node: HashMap<u32, u32> = HashMap::new();
    for l in outside.values() {
        let n = outside_node.len() as u32;
        outside_node.entry(*l).or_insert(n);
    }
    let base = outside_node.len();
    let mut sets = Sets::new(base + 2 * cells.len());
    for (l, &n) in &outside_node {
        sets.mass[n as usize] = outside_mass.get(*l as usize).copied().unwrap_or(1) as u64;
    }
    let mut pieces: Vec<Option<(Brick, Option<u8>)>> = Vec::with_capacity(2 * cells.len());
    let mut piece_at: HashMap<IVec3, usize> = HashMap::new();
    for &c in cells {
        piece_at.insert(c, pieces.len());
        pieces.push(Some((Brick::unit(c, colors.color_at(c)), None)));
    }
    for &c in cells {
        let node = (base + piece_at[&c]) as u32;
        for v in [c + IVec3::Y, c - IVec3::Y] {
            if let Some(&p) = piece_at.get(&v) {
                sets.join(node, (base + p) as u32);
            } else if let Some(l) = outside.get(&v) {
                sets.join(node, outside_node[l]);
            }
        }
    }
    let mut heap = BinaryHeap::new();
    for &c in cells {
        for &(dims, ty) in &footprints {
            if let Some(f) = painted(c, dims, colors)
                && f.area() > 1
                && f.cells().all(|v| inside.contains(&v))
            {
                heap.push(Candidate {
                    key: (u32::MAX, u32::MAX),
                    area: f.area(),
                    tie: mix(seed, c, dims),
                    brick: f,
                    ty,
                });
            }
        }
    }
    while let Some(cand) = heap.pop() {
        // The pieces under the footprint, which must all lie inside it.
        let mut under: Vec<usize> = cand.brick.cells().map(|v| piece_at[&v]).collect();
        under.sort_unstable();
        under.dedup();
        let lo = cand.brick.pos;
        let hi = cand.brick.end();
        let fits = under.len() > 1
            && under.iter().all(|&p| {
                let (b, _) = pieces[p].expect("live piece");
                b.pos.cmpge(lo).all() && b.end().cmple(hi).all()
            });
        if !fits || !counts.has_room(&cand.brick) {
            continue;
        }
        let mut roots: Vec<u32> = under
            .iter()
            .map(|&p| sets.root((base + p) as u32))
            .collect();
        roots.sort_unstable();
        roots.dedup();
        let gain = roots.len() - 1;
        let mut masses: Vec<u64> = roots.iter().map(|&r| sets.mass[r as usize]).collect();
        masses.sort_unstable_by(|a, b| b.cmp(a));
        let key = priority(seed, gain as u32, &masses, cand.brick.area(), cand.tie);
        if key != cand.key {
            heap.push(Candidate { key, ..cand });
            continue;
        }
        let id = pieces.len();
        for &p in &under {
            let (b, ty) = pieces[p].take().expect("live piece");
            sets.join((base + id) as u32, (base + p) as u32);
            if ty.is_some() {
                counts.replace(&[b], &[]);
            }
        }
        counts.replace(&[], &[cand.brick]);
        for v in cand.brick.cells() {
            piece_at.insert(v, id);
        }
        pieces.push(Some((cand.brick, Some(cand.ty))));
    }
    let bricks: Vec<Brick> = pieces.iter().flatten().map(|(b, _)| *b).collect();
    let units: Vec<Brick> = pieces
        .iter()
        .flatten()
        .filter(|(_, ty)| ty.is_none())
        .map(|(b, _)| *b)
        .collect();
    if !counts.fits(&units) {
        return None;
    }
    let nodes: Vec<u32> = (0..pieces.len())
        .filter(|&p| pieces[p].is_some())
        .map(|p| (base + p) as u32)
        .chain(outside_node.values().copied())
        .collect();
    let mut roots: Vec<u32> = nodes.into_iter().map(|n| sets.root(n)).collect();
    roots.sort_unstable();
    roots.dedup();
    Some(Tiling {
        bricks,
        local_components: roots.len(),
    })
}

/// The order in which a restart places footprints that join `gain + 1`
/// sets of the given cell counts (largest first). Merges that join nothing
/// come last, largest first, in every restart. The restarts differ in
/// what they join first:
/// - the biggest loose piece onto anything bigger;
/// - anything onto the biggest piece, most sets first;
/// - the most sets, whatever their size;
/// - anything onto the biggest piece with the smallest brick, so the body
///   grows out to the loose parts without using up the cells their
///   bridges need;
/// - at random.
fn priority(seed: u64, gain: u32, masses: &[u64], area: u32, tie: u64) -> (u32, u32) {
    let bucket = |m: u64| m.ilog2() + 1;
    match (gain, seed % 5) {
        (0, _) => (0, 0),
        (g, 0) => (bucket(masses[1]), g),
        (g, 1) => (bucket(masses[0]), g),
        (g, 2) => (1, g),
        (_, 3) => (bucket(masses[0]), u32::MAX - area),
        _ => (1 + (tie % 8) as u32, 0),
    }
}

/// Union-find over pieces and outside parts, with the cells of each set
/// kept at its root.
struct Sets {
    uf: UnionFind,
    mass: Vec<u64>,
}

impl Sets {
    fn new(n: usize) -> Self {
        Self {
            uf: UnionFind::new(n),
            mass: vec![1; n],
        }
    }

    fn root(&mut self, a: u32) -> u32 {
        self.uf.find(a)
    }

    fn join(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.root(a), self.root(b));
        if self.uf.union(ra, rb) {
            let m = self.mass[ra as usize] + self.mass[rb as usize];
            let r = self.root(ra);
            self.mass[r as usize] = m;
        }
    }
}

/// A footprint to place; the heap pops the highest `priority`, then the
/// largest area, then the seeded tie-break.
#[derive(PartialEq, Eq)]
struct Candidate {
    key: (u32, u32),
    area: u32,
    tie: u64,
    brick: Brick,
    ty: u8,
}

impl Ord for Candidate {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        (self.key, self.area, self.tie).cmp(&(other.key, other.area, other.tie))
    }
}

impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// A reproducible hash of a placement (SplitMix64 over its coordinates).
fn mix(seed: u64, pos: IVec3, dims: UVec3) -> u64 {
    [pos.x, pos.y, pos.z, dims.x as i32, dims.z as i32]
        .into_iter()
        .fold(seed, |z, v| splitmix(z ^ v as u32 as u64))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;

    fn none_used(library: &BrickLibrary) -> TypeCounts {
        TypeCounts::empty(library)
    }

    #[test]
    fn a_row_over_two_pieces_is_tiled_to_join_them() {
        // Three voxels in a row; below the ends, two different pieces.
        let cells: Vec<IVec3> = (0..3).map(|x| IVec3::new(x, 1, 0)).collect();
        let outside = HashMap::from_iter([(IVec3::new(0, 0, 0), 7), (IVec3::new(2, 0, 0), 9)]);
        let mut mass = vec![0; 10];
        (mass[7], mass[9]) = (10, 3);
        let lib = Settings::embedded_default().library;
        let counts = none_used(&lib);
        for seed in 0..5 {
            let t = greedy_tiling(
                &cells,
                &outside,
                &mass,
                &lib,
                counts.clone(),
                &VoxelColors::default(),
                seed,
            )
            .expect("a tiling");
            assert_eq!(t.local_components, 1, "seed {seed}");
            assert_eq!(t.bricks.len(), 1, "one 1x3 over both");
        }
        // Without 1x3 bricks no tiling joins them.
        let short = lib.restricted_to(&["1x1".to_string(), "1x2".to_string()]);
        let t = greedy_tiling(
            &cells,
            &outside,
            &mass,
            &short,
            none_used(&short),
            &VoxelColors::default(),
            0,
        )
        .expect("a tiling");
        assert_eq!(t.local_components, 2);
        // Without 1x1 bricks a row of three cannot be tiled by 1x2 alone.
        let pairs = lib.restricted_to(&["1x2".to_string()]);
        let none = greedy_tiling(
            &cells,
            &outside,
            &mass,
            &pairs,
            none_used(&pairs),
            &VoxelColors::default(),
            0,
        );
        assert!(none.is_none());
    }
}
