//! Refinement 4: fit the quantities the user owns. The seed splits rare
//! types into rich ones in a fixed sequence for its one library; here any
//! over-used type is split into the fewest pieces of types with bricks to
//! spare, a split is kept only if the sculpture stays as connected as it
//! was, and a capacity-aware re-merge then joins pieces where that helps.

use super::remerge::remerge;
use crate::brick::{Brick, BrickColor, BrickGrid, LayoutIndex, Shortfall, TypeCounts};
use crate::config::{BrickLibrary, BrickTypeId};
use bevy::platform::collections::{HashMap, HashSet};
use glam::UVec3;
use std::collections::VecDeque;

/// What quantity fitting achieved.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct QuantityFit {
    /// Bricks split.
    pub splits: usize,
    /// Bricks merged.
    pub merges: usize,
    /// Types still short after fitting; empty when the limits are met.
    pub shortfalls: Vec<Shortfall>,
}

/// Splits and merges bricks of `index` until no type is used more often
/// than the inventory holds, where that can be done.
pub fn fit_quantities(index: &mut LayoutIndex, library: &BrickLibrary) -> QuantityFit {
    let mut counts = TypeCounts::of(index, library);
    let mut fit = QuantityFit::default();
    loop {
        if counts.excess() == 0 {
            break;
        }
        let before = counts.excess();
        let mut over: Vec<u32> = index
            .keys()
            .filter(|&k| counts.over(&index.brick(k)))
            .collect();
        over.sort_by_key(|&k| {
            let b = index.brick(k);
            (std::cmp::Reverse(b.volume()), b.pos.y, b.pos.z, b.pos.x)
        });
        for key in over {
            let brick = index.brick(key);
            let ty = library.find(brick.dims).expect("library size");
            if !counts.over(&brick) {
                continue;
            }
            let Some(pieces) = decompose(brick.dims, brick.color, library, &counts, ty) else {
                continue;
            };
            let parts: Vec<Brick> = pieces
                .iter()
                .map(|(offset, dims)| Brick {
                    pos: brick.pos + offset.as_ivec3(),
                    dims: *dims,
                    color: brick.color,
                })
                .collect();
            index.remove(key);
            let keys: Vec<u32> = parts.iter().map(|p| index.insert(*p)).collect();
            if stays_connected(index, &keys) {
                counts.replace(&[brick], &parts);
                fit.splits += 1;
            } else {
                for k in keys {
                    index.remove(k);
                }
                index.insert(brick);
            }
        }
        fit.merges += remerge(index, library, Some(&mut counts));
        if counts.excess() >= before {
            break;
        }
    }
    fit.shortfalls = counts.shortfalls();
    fit
}

type Pieces = Vec<(UVec3, UVec3)>;

/// The fewest pieces (offset, dims) that tile a box of `dims` in `color`
/// using only types other than `avoid` with bricks to spare, by guillotine
/// cuts.
fn decompose(
    dims: UVec3,
    color: BrickColor,
    library: &BrickLibrary,
    counts: &TypeCounts,
    avoid: BrickTypeId,
) -> Option<Pieces> {
    let cut = Cut {
        library,
        counts,
        avoid,
        color,
    };
    let any_room = library.types.iter().enumerate().any(|(t, ty)| {
        let dims = UVec3::new(ty.width, ty.height, ty.length);
        t as BrickTypeId != avoid && counts.has_room(&cut.brick(dims))
    });
    if !any_room {
        return None;
    }
    cut.split_box(dims, &mut HashMap::new())
}

/// What a decomposition may use.
struct Cut<'a> {
    library: &'a BrickLibrary,
    counts: &'a TypeCounts,
    avoid: BrickTypeId,
    color: BrickColor,
}

impl Cut<'_> {
    fn brick(&self, dims: UVec3) -> Brick {
        Brick {
            pos: glam::IVec3::ZERO,
            dims,
            color: self.color,
        }
    }

    fn split_box(&self, dims: UVec3, memo: &mut HashMap<UVec3, Option<Pieces>>) -> Option<Pieces> {
        if let Some(known) = memo.get(&dims) {
            return known.clone();
        }
        let mut best: Option<Pieces> = None;
        for axis in [0usize, 2, 1] {
            for cut in 1..dims[axis] {
                let mut a = dims;
                a[axis] = cut;
                let mut b = dims;
                b[axis] = dims[axis] - cut;
                let mut offset = UVec3::ZERO;
                offset[axis] = cut;
                let (Some(pa), Some(pb)) = (self.tile(a, memo), self.tile(b, memo)) else {
                    continue;
                };
                let mut pieces = pa;
                pieces.extend(pb.into_iter().map(|(o, d)| (o + offset, d)));
                let bricks: Vec<Brick> = pieces.iter().map(|&(_, d)| self.brick(d)).collect();
                if self.counts.fits(&bricks) && best.as_ref().is_none_or(|b| pieces.len() < b.len())
                {
                    best = Some(pieces);
                }
            }
        }
        memo.insert(dims, best.clone());
        best
    }

    /// A box as itself when its type has room, else split further.
    fn tile(&self, dims: UVec3, memo: &mut HashMap<UVec3, Option<Pieces>>) -> Option<Pieces> {
        if let Some(ty) = self.library.find(dims)
            && ty != self.avoid
            && self.counts.has_room(&self.brick(dims))
        {
            return Some(vec![(UVec3::ZERO, dims)]);
        }
        if dims == UVec3::ONE {
            return None;
        }
        self.split_box(dims, memo)
    }
}

/// Whether the pieces that replaced one brick are still in one component,
/// i.e. the split did not add a component. A breadth-first search from the
/// first piece stops as soon as it has reached them all.
fn stays_connected(index: &LayoutIndex, pieces: &[u32]) -> bool {
    let mut missing: HashSet<u32> = pieces[1..].iter().copied().collect();
    let mut seen: HashSet<u32> = HashSet::from([pieces[0]]);
    let mut queue = VecDeque::from([pieces[0]]);
    while let Some(k) = queue.pop_front() {
        if missing.is_empty() {
            return true;
        }
        for n in index.vertical_neighbours(&index.brick(k)) {
            if seen.insert(n) {
                missing.remove(&n);
                queue.push_back(n);
            }
        }
    }
    missing.is_empty()
}
