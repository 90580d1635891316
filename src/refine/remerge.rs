//! Refinement 3: re-merge by risk of disconnection (the seed's third
//! procedure, Figure 3.25). Bricks merge strictly from higher to lower risk,
//! highest first, through a priority queue; a merge never disconnects
//! anything (the merged brick touches everything its parts touched), so the
//! pass only ever joins components and saves bricks.

use crate::automaton::rules::merge_rule::try_merge;
use crate::automaton::rules::probe::probe_voxels;
use crate::brick::TypeCounts;
use crate::brick::{Brick, BrickGrid, BrickStore, LayoutIndex};
use crate::config::BrickLibrary;
use bevy::platform::collections::HashMap;
use glam::{IVec3, UVec3};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The risk of disconnection of a brick: R per empty voxel directly above
/// or below it, 2R per 1x1 brick directly above or below, and 1 per
/// horizontal direction in which it cannot merge, with R = (largest area in
/// the library) / (this brick's area). Below the ground is not empty.
pub fn risk(
    index: &LayoutIndex,
    library: &BrickLibrary,
    counts: Option<&TypeCounts>,
    brick: &Brick,
) -> f64 {
    let r = library.max_area() as f64 / brick.area() as f64;
    let mut empty = 0u32;
    let mut units: Vec<u32> = Vec::new();
    for y in [brick.pos.y - 1, brick.end().y] {
        for c in brick.footprint_at(y) {
            if !index.in_grid(c) {
                continue;
            }
            match index.key_at(c) {
                None => empty += 1,
                Some(k) => {
                    if index.brick(k).volume() == 1 && !units.contains(&k) {
                        units.push(k);
                    }
                }
            }
        }
    }
    let key = index.key_at(brick.pos);
    let blocked = probe_voxels(brick, false)
        .filter(|&p| merge_with(index, library, counts, brick, key, p).is_none())
        .count();
    r * empty as f64 + 2.0 * r * units.len() as f64 + blocked as f64
}

/// The merge of `brick` with the brick at probe voxel `p`, if allowed (and
/// within the quantities, when they are enforced).
fn merge_with(
    index: &LayoutIndex,
    library: &BrickLibrary,
    counts: Option<&TypeCounts>,
    brick: &Brick,
    key: Option<u32>,
    p: IVec3,
) -> Option<(u32, Brick)> {
    let (k, other) = index.brick_at(p)?;
    if Some(k) == key {
        return None;
    }
    let merged = try_merge(brick, &other, library).ok()?;
    if let Some(counts) = counts
        && !counts.has_room(&merged)
    {
        return None;
    }
    Some((k, merged))
}

#[derive(Debug, PartialEq)]
struct Entry {
    risk: f64,
    pivot: IVec3,
    key: u32,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        // Highest risk first; ties by the lowest pivot (layer, z, x).
        self.risk
            .total_cmp(&o.risk)
            .then_with(|| {
                (o.pivot.y, o.pivot.z, o.pivot.x).cmp(&(self.pivot.y, self.pivot.z, self.pivot.x))
            })
            .then_with(|| o.key.cmp(&self.key))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// One pass over all bricks; returns the merges made. With `counts`, a
/// merge may only make a type the user still has room for.
pub fn remerge_pass(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    counts: Option<&mut TypeCounts>,
) -> usize {
    let keys: Vec<u32> = index.keys().collect();
    remerge_keys(index, library, counts, keys)
}

/// A pass whose queue starts with `keys` only, so bricks elsewhere merge
/// only when one of these reaches them.
pub fn remerge_keys(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    mut counts: Option<&mut TypeCounts>,
    keys: Vec<u32>,
) -> usize {
    let mut current: HashMap<u32, f64> = HashMap::new();
    let mut heap = BinaryHeap::new();
    for key in keys {
        enqueue(
            index,
            library,
            counts.as_deref(),
            &mut current,
            &mut heap,
            key,
        );
    }
    let mut merges = 0;
    while let Some(Entry { risk: r, key, .. }) = heap.pop() {
        if current.get(&key) != Some(&r) {
            continue; // stale entry, or a brick merged away
        }
        current.remove(&key);
        let brick = index.brick(key);
        // Among lower-risk partners, the merge that leaves the least risk.
        let mut best: Option<(f64, u32, Brick)> = None;
        for p in probe_voxels(&brick, library.merges_vertically()) {
            let Some((other, merged)) =
                merge_with(index, library, counts.as_deref(), &brick, Some(key), p)
            else {
                continue;
            };
            let other_risk = current
                .get(&other)
                .copied()
                .unwrap_or_else(|| risk(index, library, counts.as_deref(), &index.brick(other)));
            if other_risk >= r {
                continue;
            }
            let merged_risk = risk(index, library, counts.as_deref(), &merged);
            if best.as_ref().is_none_or(|(br, _, _)| merged_risk < *br) {
                best = Some((merged_risk, other, merged));
            }
        }
        let Some((_, other, merged)) = best else {
            continue; // no merge: the brick leaves the queue
        };
        if let Some(c) = counts.as_deref_mut() {
            c.replace(&[brick, index.brick(other)], &[merged]);
        }
        current.remove(&other);
        let new_key = index.merge(key, other, merged);
        merges += 1;
        // The new brick and everything around it get fresh risks.
        let mut touched = vec![new_key];
        touched.extend(index.vertical_neighbours(&merged));
        touched.extend(index.horizontal_neighbours(&merged));
        for k in touched {
            if k != new_key && !current.contains_key(&k) {
                continue; // already left the queue
            }
            enqueue(
                index,
                library,
                counts.as_deref(),
                &mut current,
                &mut heap,
                k,
            );
        }
    }
    merges
}

/// Queues `key` at its present risk; an older entry for it goes stale.
fn enqueue(
    index: &LayoutIndex,
    library: &BrickLibrary,
    counts: Option<&TypeCounts>,
    current: &mut HashMap<u32, f64>,
    heap: &mut BinaryHeap<Entry>,
    key: u32,
) {
    let b = index.brick(key);
    let r = risk(index, library, counts, &b);
    current.insert(key, r);
    heap.push(Entry {
        risk: r,
        pivot: b.pos,
        key,
    });
}

/// How many rounds of pairwise merges it takes to build every size of the
/// library from 1x1 bricks (the seed's merge closure, Figure 3.26): enough
/// passes for small bricks to grow into the largest.
pub fn merge_closure_rounds(library: &BrickLibrary) -> usize {
    let mut sizes: Vec<UVec3> = vec![UVec3::ONE];
    let mut rounds = 0;
    loop {
        let mut next = sizes.clone();
        for a in &sizes {
            for b in &sizes {
                for axis in 0..3 {
                    let (o1, o2) = ((axis + 1) % 3, (axis + 2) % 3);
                    if a[o1] == b[o1] && a[o2] == b[o2] {
                        let mut m = *a;
                        m[axis] += b[axis];
                        if library.find(m).is_some() && !next.contains(&m) {
                            next.push(m);
                        }
                    }
                }
            }
        }
        if next.len() == sizes.len() {
            return rounds;
        }
        sizes = next;
        rounds += 1;
    }
}

/// Re-merges to the merge closure: as many passes as it has rounds, or
/// until a pass merges nothing.
pub fn remerge(
    index: &mut LayoutIndex,
    library: &BrickLibrary,
    mut counts: Option<&mut TypeCounts>,
) -> usize {
    let mut total = 0;
    for _ in 0..merge_closure_rounds(library).max(1) {
        let n = remerge_pass(index, library, counts.as_deref_mut());
        total += n;
        if n == 0 {
            break;
        }
    }
    total
}
