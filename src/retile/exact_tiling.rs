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

use super::window::{Tiling, flat_footprints, painted};
use crate::brick::{Brick, TypeCounts, VoxelColors};
use crate::config::BrickLibrary;
use crate::union_find::UnionFind;
use bevy::platform::collections::HashMap;
use glam::{IVec3, UVec3};

/// The far end of a vertical contact of a window voxel.
#[derive(Clone, Copy)]
enum Contact {
    /// Another window voxel, by index.
    Inside(usize),
    /// An outside part, by dense label.
    Outside(usize),
}

/// Not yet covered.
const FREE: usize = usize::MAX;

struct Search {
    cells: Vec<IVec3>,
    /// Placed brick covering each window voxel, or `FREE`.
    owner: Vec<usize>,
    free: usize,
    /// For each voxel and footprint: the brick with that voxel as its pivot
    /// and the voxels it would cover, when it fits in the window and its
    /// voxels agree on a colour.
    fits: Vec<Vec<Option<(Brick, Vec<usize>)>>>,
    footprints: Vec<(UVec3, u8)>,
    /// Vertical contacts of window voxels, each pair of window voxels once.
    contacts: Vec<(usize, Contact)>,
    labels: usize,
    /// The largest footprint's area.
    largest: usize,
    counts: TypeCounts,
    placed: Vec<Brick>,
    /// Scratch space for scoring.
    uf: UnionFind,
    /// The tilings of the fewest components found, at most `keep`.
    found: Vec<Tiling>,
    keep: usize,
    nodes: usize,
    budget: usize,
}

/// Searches tilings of `cells` (the voxels of removed bricks), each brick
/// in the colour its voxels keep (`colors`; no brick spans two colours).
/// `outside` gives the component label of outside bricks at voxels
/// vertically next to the cells. Only bricks with room in `counts` are
/// used. Returns up to `keep` tilings, all of the fewest components found.
pub(crate) fn best_tilings(
    cells: &[IVec3],
    outside: &HashMap<IVec3, u32>,
    library: &BrickLibrary,
    counts: TypeCounts,
    budget: usize,
    colors: &VoxelColors,
    keep: usize,
) -> Vec<Tiling> {
    let footprints = flat_footprints(library);
    let mut sorted = cells.to_vec();
    sorted.sort_by_key(|c| (c.y, c.z, c.x));
    let index: HashMap<IVec3, usize> = sorted.iter().enumerate().map(|(i, &c)| (c, i)).collect();
    let mut label_index: HashMap<u32, usize> = HashMap::new();
    let mut contacts = Vec::new();
    for (i, &c) in sorted.iter().enumerate() {
        for v in [c + IVec3::Y, c - IVec3::Y] {
            if let Some(&j) = index.get(&v) {
                if v.y > c.y {
                    contacts.push((i, Contact::Inside(j)));
                }
            } else if let Some(l) = outside.get(&v) {
                let n = label_index.len();
                contacts.push((i, Contact::Outside(*label_index.entry(*l).or_insert(n))));
            }
        }
    }
    let fits = sorted
        .iter()
        .map(|&c| {
            footprints
                .iter()
                .map(|&(dims, _)| {
                    let brick = painted(c, dims, colors)?;
                    let covers: Option<Vec<usize>> =
                        brick.cells().map(|v| index.get(&v).copied()).collect();
                    Some((brick, covers?))
                })
                .collect()
        })
        .collect();
    let mut s = Search {
        owner: vec![FREE; sorted.len()],
        free: sorted.len(),
        cells: sorted,
        fits,
        largest: footprints.first().map_or(1, |(d, _)| (d.x * d.z) as usize),
        footprints,
        contacts,
        labels: label_index.len(),
        counts,
        placed: Vec::new(),
        uf: UnionFind::new(0),
        found: Vec::new(),
        keep,
        nodes: 0,
        budget,
    };
    s.recurse(0);
    s.found
}

impl Search {
    fn recurse(&mut self, from: usize) {
        self.nodes += 1;
        let best = self.found.first().map(|t| t.local_components);
        let full = self.found.len() >= self.keep;
        if self.nodes > self.budget || best == Some(1) && full {
            return;
        }
        if let Some(best) = best {
            let fewest = self.fewest_possible();
            if fewest > best || fewest == best && full {
                return;
            }
        }
        let Some(i) = (from..self.cells.len()).find(|&i| self.owner[i] == FREE) else {
            let n = self.score();
            let tiling = Tiling {
                bricks: self.placed.clone(),
                local_components: n,
            };
            match best {
                Some(b) if n > b || n == b && full => {}
                Some(b) if n == b => self.found.push(tiling),
                _ => self.found = vec![tiling],
            }
            return;
        };
        for k in 0..self.footprints.len() {
            let Some((brick, covers)) = &self.fits[i][k] else {
                continue;
            };
            if covers.iter().any(|&j| self.owner[j] != FREE) || !self.counts.has_room(brick) {
                continue;
            }
            let (brick, covers) = (*brick, covers.clone());
            let id = self.placed.len();
            for &j in &covers {
                self.owner[j] = id;
            }
            self.free -= covers.len();
            self.counts.replace(&[], &[brick]);
            self.placed.push(brick);
            self.recurse(i + 1);
            self.placed.pop();
            self.counts.replace(&[brick], &[]);
            self.free += covers.len();
            for &j in &covers {
                self.owner[j] = FREE;
            }
        }
    }

    /// A lower bound on the components of any completion of this branch.
    fn fewest_possible(&mut self) -> usize {
        let open = self
            .contacts
            .iter()
            .filter(|&&(i, to)| {
                self.owner[i] == FREE || matches!(to, Contact::Inside(j) if self.owner[j] == FREE)
            })
            .count();
        (self.score() + self.free.div_ceil(self.largest)).saturating_sub(open)
    }

    /// Components among the placed bricks and the outside parts they touch.
    fn score(&mut self) -> usize {
        let mut sets = self.labels + self.placed.len();
        self.uf.reset(sets);
        for &(i, to) in &self.contacts {
            let a = self.owner[i];
            let b = match to {
                Contact::Inside(j) if self.owner[j] != FREE => self.labels + self.owner[j],
                Contact::Outside(l) => l,
                Contact::Inside(_) => continue,
            };
            if a != FREE && self.uf.union((self.labels + a) as u32, b as u32) {
                sets -= 1;
            }
        }
        sets
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;

    #[test]
    fn the_fewest_pieces_win_and_only_they_are_kept() {
        // Four voxels in a row; below the first and the last, two pieces.
        let cells: Vec<IVec3> = (0..4).map(|x| IVec3::new(x, 1, 0)).collect();
        let outside = HashMap::from_iter([(IVec3::new(0, 0, 0), 7), (IVec3::new(3, 0, 0), 9)]);
        let lib = Settings::embedded_default().library;
        let counts = TypeCounts::empty(&lib);
        let none = VoxelColors::default();
        let found = best_tilings(&cells, &outside, &lib, counts.clone(), 5_000, &none, 3);
        // Only a 1x4 joins both pieces.
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].local_components, 1);
        assert_eq!(found[0].bricks[0].dims, UVec3::new(4, 1, 1));
        // Without it the best is two pieces, and there are several ways.
        let short = lib.restricted_to(&["1x1".to_string(), "1x2".to_string(), "1x3".to_string()]);
        let counts = TypeCounts::empty(&short);
        let found = best_tilings(&cells, &outside, &short, counts, 5_000, &none, 3);
        assert_eq!(found.len(), 3);
        assert!(found.iter().all(|t| t.local_components == 2));
    }

    #[test]
    fn no_brick_spans_two_colours_and_the_wildcard_joins_either() {
        // The same row of four, its left half red, its right half blue.
        let cells: Vec<IVec3> = (0..4).map(|x| IVec3::new(x, 1, 0)).collect();
        let outside = HashMap::from_iter([(IVec3::new(0, 0, 0), 7), (IVec3::new(3, 0, 0), 9)]);
        let lib = Settings::embedded_default().library;
        let mut colors = VoxelColors::default();
        for x in 0..2 {
            colors.paint(IVec3::new(x, 1, 0), 4, [200, 0, 0]);
            colors.paint(IVec3::new(x + 2, 1, 0), 1, [0, 0, 200]);
        }
        let found = best_tilings(
            &cells,
            &outside,
            &lib,
            TypeCounts::empty(&lib),
            5_000,
            &colors,
            8,
        );
        assert!(
            found.iter().all(|t| t.local_components == 2),
            "nothing can join both"
        );
        for t in &found {
            for b in &t.bricks {
                assert_eq!(Some(b.color), colors.merged(b.cells()), "{b:?}");
            }
        }
        // With the middle two hidden (wildcard), a 1x4 joins them in red.
        let mut colors = VoxelColors::default();
        colors.paint(IVec3::new(0, 1, 0), 4, [200, 0, 0]);
        let found = best_tilings(
            &cells,
            &outside,
            &lib,
            TypeCounts::empty(&lib),
            5_000,
            &colors,
            1,
        );
        assert_eq!(found[0].local_components, 1);
        assert_eq!(found[0].bricks[0].color, crate::brick::BrickColor::Ldraw(4));
    }
}
