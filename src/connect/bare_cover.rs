//! A second proof that a model cannot be one piece, for hooks the chains
//! of disjoint bricks cannot close: a voxel with nothing above or below it
//! (bare) joins only through a brick that also covers a voxel with
//! something above or below (a contact); a brick of bare voxels alone is a
//! piece by itself. So in every one-piece layout of more than one brick,
//! the bare voxels around a loose part are covered by disjoint bricks each
//! holding a contact. Where an exact search shows no such bricks exist,
//! no layout is one piece. The bunny at 56 has such a place in its base:
//! three bare voxels on the table, each of which can reach a contact only
//! through a voxel one of the others needs.

use crate::voxel::components::NEIGHBOURS_IN_LAYER;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{IVec3, UVec3};
use std::sync::OnceLock;

/// Search nodes one region may take.
const BUDGET: usize = 20_000;

/// How far (in voxels, within the layer) around the part the bare voxels
/// are gathered, in turn: the near ones decide most hooks, the wider
/// regions catch a hook of several steps.
const REACH: [i32; 3] = [1, 3, 7];

/// What the search found for one region.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Cover {
    /// Bricks with contacts cover every bare voxel.
    Exists,
    /// None do: proof.
    Impossible,
    /// The budget ran out.
    Undecided,
}

/// The bare voxels of a region around `part` (one layer of bare voxels
/// of `voxels`) that no disjoint one-layer bricks of `boxes` (sizes in
/// both orientations), each holding a contact, cover, while the region's
/// other bare voxels alone can be covered so: the part is what the hook
/// strands. `None` when the bricks exist, when the hook does not need the
/// part (a row too long for any brick strands its far end whatever the
/// part does), or when the search gives up. Everything else in the
/// part's layer of `voxels` may be covered by anything.
///
/// `hanging` holds the hanging columns of `voxels` once a proof needed
/// them, so a prover finds them once for all its parts.
pub(super) fn uncoverable(
    part: &[IVec3],
    voxels: &HashSet<IVec3>,
    boxes: &[UVec3],
    hanging: &OnceLock<HashSet<IVec3>>,
) -> Option<Vec<IVec3>> {
    let y = part.first()?.y;
    let flat: Vec<UVec3> = boxes.iter().copied().filter(|d| d.y == 1).collect();
    if let Some(region) = hook(part, voxels, &flat, &HashSet::new()) {
        return Some(region);
    }
    // Again with the contacts of hanging columns not counted. A brick
    // whose only contacts they are is a piece with them, less than the
    // model only while some voxel off the part's layer holds on.
    let hanging = hanging.get_or_init(|| hanging_columns(voxels));
    let beside = hanging.iter().any(|c| (c.y - y).abs() == 1);
    let held_off_layer = voxels.iter().any(|&c| c.y != y && !hanging.contains(&c));
    if !beside || !held_off_layer {
        return None;
    }
    hook(part, voxels, &flat, hanging)
}

/// The hook proof for `part`, with the voxels `hanging` counted as no
/// contact.
fn hook(
    part: &[IVec3],
    voxels: &HashSet<IVec3>,
    flat: &[UVec3],
    hanging: &HashSet<IVec3>,
) -> Option<Vec<IVec3>> {
    let held = |c: IVec3| voxels.contains(&c) && !hanging.contains(&c);
    let bare = |c: IVec3| !held(c + IVec3::Y) && !held(c - IVec3::Y);
    let y = part.first()?.y;
    if part.iter().any(|&c| c.y != y || !bare(c)) {
        return None;
    }
    // Each voxel's bricks, found once for every region and search.
    let mut bricks: HashMap<IVec3, Vec<Vec<IVec3>>> = HashMap::new();
    let mut search = |cells: &[IVec3]| {
        let options = cells
            .iter()
            .map(|&c| {
                bricks
                    .entry(c)
                    .or_insert_with(|| bricks_with_contact(c, voxels, flat, &bare))
                    .clone()
            })
            .collect();
        Search {
            options,
            cells: cells.to_vec(),
            nodes: 0,
        }
        .cover(&mut HashSet::new())
    };
    for reach in REACH {
        let region = bare_around(part, voxels, reach, &bare);
        if search(&region) == Cover::Impossible && search(&region[part.len()..]) == Cover::Exists {
            return Some(region);
        }
    }
    None
}

/// The voxels of hanging columns: a voxel with no neighbour in its layer
/// is a 1x1 in every one-layer layout, and when it touches one voxel
/// above or below, it joins nothing to that voxel's brick but itself.
/// Its contact does not count, and the voxel it touches may hang in
/// turn. The bunny at 16 has a 1x1 standing on its base alone: the base
/// voxel under it is bare for a join.
fn hanging_columns(voxels: &HashSet<IVec3>) -> HashSet<IVec3> {
    let alone = |c: IVec3| {
        NEIGHBOURS_IN_LAYER
            .iter()
            .all(|&d| !voxels.contains(&(c + d)))
    };
    let mut hanging = HashSet::new();
    let mut stack: Vec<IVec3> = voxels.iter().copied().filter(|&c| alone(c)).collect();
    while let Some(c) = stack.pop() {
        if hanging.contains(&c) || !alone(c) {
            continue;
        }
        let touching: Vec<IVec3> = [c + IVec3::Y, c - IVec3::Y]
            .into_iter()
            .filter(|v| voxels.contains(v) && !hanging.contains(v))
            .collect();
        if let [next] = touching[..] {
            hanging.insert(c);
            stack.push(next);
        }
    }
    hanging
}

/// The bare voxels of the part's layer within `reach` (Chebyshev, in the
/// layer) of the part, the part's first; in layer order.
fn bare_around(
    part: &[IVec3],
    voxels: &HashSet<IVec3>,
    reach: i32,
    bare: &impl Fn(IVec3) -> bool,
) -> Vec<IVec3> {
    let mut out: Vec<IVec3> = part.to_vec();
    let mut seen: HashSet<IVec3> = part.iter().copied().collect();
    for &c in part {
        for dz in -reach..=reach {
            for dx in -reach..=reach {
                let v = c + IVec3::new(dx, 0, dz);
                if voxels.contains(&v) && bare(v) && seen.insert(v) {
                    out.push(v);
                }
            }
        }
    }
    out[part.len()..].sort_unstable_by_key(|c| (c.z, c.x));
    out
}

/// The exact search: each bare voxel's bricks with a contact, and the
/// nodes spent.
struct Search {
    /// For each bare voxel, the bricks (their cells) through it that lie
    /// in the layer's voxels and hold a contact.
    options: Vec<Vec<Vec<IVec3>>>,
    cells: Vec<IVec3>,
    nodes: usize,
}

impl Search {
    /// Covers the bare voxels not in `used`, the one with the fewest
    /// bricks left first.
    fn cover(&mut self, used: &mut HashSet<IVec3>) -> Cover {
        self.nodes += 1;
        if self.nodes > BUDGET {
            return Cover::Undecided;
        }
        let mut next: Option<(usize, usize)> = None;
        for (i, c) in self.cells.iter().enumerate() {
            if used.contains(c) {
                continue;
            }
            let free = self.options[i]
                .iter()
                .filter(|b| b.iter().all(|v| !used.contains(v)))
                .count();
            if next.is_none_or(|(_, n)| free < n) {
                next = Some((i, free));
            }
        }
        let Some((i, _)) = next else {
            return Cover::Exists;
        };
        let mut undecided = false;
        for b in self.options[i].clone() {
            if b.iter().any(|v| used.contains(v)) {
                continue;
            }
            used.extend(b.iter().copied());
            let found = self.cover(used);
            for v in &b {
                used.remove(v);
            }
            match found {
                Cover::Exists => return Cover::Exists,
                Cover::Undecided => undecided = true,
                Cover::Impossible => {}
            }
            if self.nodes > BUDGET {
                return Cover::Undecided;
            }
        }
        if undecided {
            Cover::Undecided
        } else {
            Cover::Impossible
        }
    }
}

/// The one-layer bricks through `c` within `voxels` that hold a voxel with
/// something above or below it, as their cells.
fn bricks_with_contact(
    c: IVec3,
    voxels: &HashSet<IVec3>,
    flat: &[UVec3],
    bare: &impl Fn(IVec3) -> bool,
) -> Vec<Vec<IVec3>> {
    let mut out = Vec::new();
    for d in flat {
        let d = d.as_ivec3();
        // A brick's cells are listed only once it fits: a long brick has
        // many places through `c`, and most leave the voxels at once.
        let cells = |pos: IVec3| {
            (0..d.z).flat_map(move |z| (0..d.x).map(move |x| pos + IVec3::new(x, 0, z)))
        };
        for oz in 0..d.z {
            for ox in 0..d.x {
                let pos = c - IVec3::new(ox, 0, oz);
                if cells(pos).all(|v| voxels.contains(&v)) && cells(pos).any(|v| !bare(v)) {
                    out.push(cells(pos).collect());
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxes() -> Vec<UVec3> {
        // 1x1, 1x2, 1x3, 1x4 and 2x2, both orientations.
        let mut out = Vec::new();
        for (w, l) in [(1, 1), (1, 2), (1, 3), (1, 4), (2, 2)] {
            out.push(UVec3::new(w, 1, l));
            out.push(UVec3::new(l, 1, w));
        }
        out
    }

    /// Layer 0 from rows (z down, x across): `#` a voxel, `^` one with a
    /// voxel above that holds on (layer 2 covers the rows over it), `h`
    /// one with a 1x1 above that hangs (nothing beside it, nothing over
    /// it).
    fn layers(rows: &[&str]) -> HashSet<IVec3> {
        let mut out = HashSet::new();
        for (z, row) in rows.iter().enumerate() {
            for (x, ch) in row.chars().enumerate() {
                let v = IVec3::new(x as i32, 0, z as i32);
                if ch != '.' {
                    out.insert(v);
                }
                if ch == '^' || ch == 'h' {
                    out.insert(v + IVec3::Y);
                }
                if ch != 'h' {
                    out.insert(v + 2 * IVec3::Y);
                }
            }
        }
        out
    }

    #[test]
    fn a_hook_of_three_bare_voxels_is_proven_and_a_joinable_one_is_not() {
        // The bunny's base at 56, by hand (x across, z down; # bare, ^ a
        // contact): the part is the column of three bare voxels at x 1.
        // Every brick with a contact through the voxel at (2, 0) covers
        // (2, 1); every one through (0, 4) covers (1, 4); and the part's
        // top (1, 1) reaches a contact only through (2, 1) or, down its
        // column, (1, 4). No disjoint bricks cover all three.
        let hook = [
            "..#.", //
            ".#^.", //
            ".#^.", //
            ".#^.", //
            "#^..",
        ];
        let part = [
            IVec3::new(1, 0, 1),
            IVec3::new(1, 0, 2),
            IVec3::new(1, 0, 3),
        ];
        let region =
            uncoverable(&part, &layers(&hook), &boxes(), &OnceLock::new()).expect("proven");
        assert!(region.contains(&IVec3::new(2, 0, 0)) && region.contains(&IVec3::new(0, 0, 4)));
        // A contact under (0, 4)'s other side frees (1, 4) for the part's
        // column: a cover exists, so nothing is proven.
        let mut open = hook.to_vec();
        open.push("^...");
        assert_eq!(
            uncoverable(&part, &layers(&open), &boxes(), &OnceLock::new()),
            None
        );
    }

    #[test]
    fn a_contact_to_a_hanging_1x1_does_not_count() {
        // The bunny's base at 16, seed 10 (x across, z down): the part is
        // the bare 1x2 at z 2. Only a 1x4 along x joins it, to (5, 2).
        // Then (4, 1) reaches a contact only by the 1x3 along x through
        // (5, 1) to (6, 1), and (5, 0), under a 1x1 with nothing beside it
        // or over it, joins through that 1x1 only itself: it too needs
        // (5, 1), by a 2x2.
        let base = [
            ".....h#", //
            "....##^", //
            "..###^^", //
            "...^^^.",
        ];
        let part = [IVec3::new(2, 0, 2), IVec3::new(3, 0, 2)];
        let region =
            uncoverable(&part, &layers(&base), &boxes(), &OnceLock::new()).expect("proven");
        assert!(region.contains(&IVec3::new(5, 0, 0)));
        // Where the voxel over (5, 0) holds on, a 1x2 from (6, 0) to it
        // frees (5, 1): a cover exists, so nothing is proven.
        let mut held = base.to_vec();
        held[0] = ".....^#";
        assert_eq!(
            uncoverable(&part, &layers(&held), &boxes(), &OnceLock::new()),
            None
        );
    }

    #[test]
    fn a_part_with_a_contact_of_its_own_is_not_tried() {
        let voxels = layers(&["^#"]);
        assert_eq!(
            uncoverable(&[IVec3::ZERO], &voxels, &boxes(), &OnceLock::new()),
            None
        );
    }

    /// Whether some tiling of `voxels` by one-layer bricks of `boxes` is
    /// one piece, by trying them all (a dozen voxels at most).
    fn some_tiling_is_one_piece(voxels: &HashSet<IVec3>, boxes: &[UVec3]) -> bool {
        let mut cells: Vec<IVec3> = voxels.iter().copied().collect();
        cells.sort_unstable_by_key(|c| (c.y, c.z, c.x));
        let mut owner: HashMap<IVec3, usize> = HashMap::new();
        let mut bricks: Vec<Vec<IVec3>> = Vec::new();
        fn walk(
            cells: &[IVec3],
            boxes: &[UVec3],
            owner: &mut HashMap<IVec3, usize>,
            bricks: &mut Vec<Vec<IVec3>>,
        ) -> bool {
            let Some(&c) = cells.iter().find(|c| !owner.contains_key(*c)) else {
                // Every brick joined to the first through vertical contacts.
                let mut seen = vec![false; bricks.len()];
                let mut stack = vec![0];
                seen[0] = true;
                while let Some(b) = stack.pop() {
                    for v in &bricks[b] {
                        for n in [*v + IVec3::Y, *v - IVec3::Y] {
                            if let Some(&o) = owner.get(&n)
                                && !seen[o]
                            {
                                seen[o] = true;
                                stack.push(o);
                            }
                        }
                    }
                }
                return seen.iter().all(|&s| s);
            };
            for d in boxes.iter().filter(|d| d.y == 1) {
                let brick: Vec<IVec3> = (0..d.z as i32)
                    .flat_map(|z| (0..d.x as i32).map(move |x| c + IVec3::new(x, 0, z)))
                    .collect();
                if brick
                    .iter()
                    .all(|v| cells.contains(v) && !owner.contains_key(v))
                {
                    for v in &brick {
                        owner.insert(*v, bricks.len());
                    }
                    bricks.push(brick);
                    if walk(cells, boxes, owner, bricks) {
                        return true;
                    }
                    for v in bricks.pop().expect("pushed") {
                        owner.remove(&v);
                    }
                }
            }
            false
        }
        walk(&cells, boxes, &mut owner, &mut bricks)
    }

    #[test]
    fn no_proof_is_given_where_some_tiling_is_one_piece() {
        // Random layers of up to 5 x 3 voxels with a few above (some of
        // them hanging): wherever a bare voxel's region is proven, every
        // tiling falls apart.
        use rand::{RngExt, SeedableRng, rngs::Xoshiro256PlusPlus};
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let (mut proven, mut tried, mut through_hanging) = (0, 0, 0);
        for _ in 0..1000 {
            let mut voxels = HashSet::new();
            for z in 0..3 {
                for x in 0..5 {
                    let v = IVec3::new(x, 0, z);
                    if rng.random_bool(0.7) {
                        voxels.insert(v);
                        if rng.random_bool(0.3) {
                            voxels.insert(v + IVec3::Y);
                        }
                    }
                }
            }
            if voxels.len() > 12 || voxels.len() < 2 {
                continue;
            }
            let mut bare: Vec<IVec3> = voxels
                .iter()
                .copied()
                .filter(|&c| {
                    c.y == 0
                        && !voxels.contains(&(c + IVec3::Y))
                        && !voxels.contains(&(c - IVec3::Y))
                })
                .collect();
            bare.sort_unstable_by_key(|c| (c.z, c.x));
            let Some(&first) = bare.first() else { continue };
            // Only where the voxel alone could reach a contact: the hooks.
            let is_bare =
                |c: IVec3| !voxels.contains(&(c + IVec3::Y)) && !voxels.contains(&(c - IVec3::Y));
            let flat: Vec<UVec3> = boxes().into_iter().filter(|d| d.y == 1).collect();
            if bricks_with_contact(first, &voxels, &flat, &is_bare).is_empty() {
                continue;
            }
            tried += 1;
            if uncoverable(&[first], &voxels, &boxes(), &OnceLock::new()).is_some() {
                proven += 1;
                if hook(&[first], &voxels, &flat, &HashSet::new()).is_none() {
                    through_hanging += 1;
                }
                assert!(
                    !some_tiling_is_one_piece(&voxels, &boxes()),
                    "proven, yet a tiling is one piece: {voxels:?}"
                );
            }
        }
        // The check means something: some cases are proven, not all.
        assert!(proven > 5 && proven < tried, "{proven} of {tried} proven");
        assert!(through_hanging > 0, "no proof needed a hanging column");
    }
}
