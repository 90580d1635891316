//! Phase 1: every cell probes its horizontal neighbours through four pivot
//! probes and picks the merge of lowest energy.
//!
//! Why four voxels suffice (the seed's Figure 3.19a): a brick that can
//! merge with cell C shares a whole face with it, so it covers the voxel just
//! beyond C's pivot along −x or −z, or just beyond C's extent along +x or
//! +z from the pivot row. With bricks taller than one layer in the library a
//! fifth probe looks straight down, for the vertical merge of Definition 4.

use super::energy::brick_energy;
use super::energy_cache::LayerEnergies;
use super::merge_rule::{MergeFailure, try_merge};
use crate::brick::{Brick, BrickGrid};
use crate::config::{BrickLibrary, EnergyWeights};
use glam::IVec3;
use rand::{Rng, RngExt};

/// The voxels cell `c` probes: four, and a fifth below when `vertical`.
pub fn probe_voxels(c: &Brick, vertical: bool) -> impl Iterator<Item = IVec3> {
    let (p, d) = (c.pos, c.dims.as_ivec3());
    let probes = [
        p - IVec3::X,
        p - IVec3::Z,
        p + IVec3::new(d.x, 0, 0),
        p + IVec3::new(0, 0, d.z),
        p - IVec3::Y,
    ];
    probes.into_iter().take(if vertical { 5 } else { 4 })
}

/// What one probe found: the merge it offers with its energy, or why it
/// offers none. The probe phase takes the best; the viewer's inspector
/// lists them all, so a class sees why a merge was chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// The voxel probed.
    pub probe: IVec3,
    /// The merged brick and its energy, or why there is none.
    pub merge: Result<(Brick, f64), NoMerge>,
}

/// Why a probe offers no merge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoMerge {
    /// No brick there (outside the model, or empty).
    Empty,
    /// A brick the merge rule refuses.
    Refused(MergeFailure),
}

/// Every probe of `cell` and what it offers, in probe order, computed as
/// the iterator is walked (the probe phase allocates nothing for it).
pub fn candidates<'a, G: BrickGrid>(
    grid: &'a G,
    cell: &'a Brick,
    library: &'a BrickLibrary,
    weights: &'a EnergyWeights,
) -> impl Iterator<Item = Candidate> + 'a {
    offers(grid, cell, library, move |merged| {
        brick_energy(grid, merged, weights)
    })
}

/// [`candidates`] with the energy of each merged brick from `energy`.
fn offers<'a, G: BrickGrid>(
    grid: &'a G,
    cell: &'a Brick,
    library: &'a BrickLibrary,
    mut energy: impl FnMut(&Brick) -> f64 + 'a,
) -> impl Iterator<Item = Candidate> + 'a {
    let vertical = library.merges_vertically();
    probe_voxels(cell, vertical).map(move |probe| {
        // Every probe lies outside the cell, so the brick there is another.
        let merge = match grid.brick_at(probe) {
            None => Err(NoMerge::Empty),
            Some((_, other)) => try_merge(cell, &other, library)
                .map(|merged| (merged, energy(&merged)))
                .map_err(NoMerge::Refused),
        };
        Candidate { probe, merge }
    })
}

/// The probe voxel of the best merge for `cell`, or `None` when it cannot
/// merge with anything. Equal energies are broken at random, from the
/// stream `rng` makes: only then, since seeding one costs more than most
/// probes. With `known` energies, a merged brick weighed before in the
/// layer is not weighed again; the caller passes them only while energies
/// cannot change under it.
pub fn best_merge<G: BrickGrid, R: Rng>(
    grid: &G,
    cell: &Brick,
    library: &BrickLibrary,
    weights: &EnergyWeights,
    mut known: Option<&mut LayerEnergies>,
    rng: impl FnOnce() -> R,
) -> Option<IVec3> {
    let energy = |merged: &Brick| match known.as_deref_mut() {
        Some(known) => known.energy(grid, merged, weights),
        None => brick_energy(grid, merged, weights),
    };
    // At most five probes tie; kept on the stack (this runs for every cell
    // of every time step).
    let mut best = [IVec3::ZERO; 5];
    let mut ties = 0;
    let mut best_energy = f64::INFINITY;
    for c in offers(grid, cell, library, energy) {
        let Ok((_, e)) = c.merge else {
            continue;
        };
        if e < best_energy {
            best_energy = e;
            best[0] = c.probe;
            ties = 1;
        } else if e == best_energy {
            best[ties] = c.probe;
            ties += 1;
        }
    }
    match ties {
        0 => None,
        1 => Some(best[0]),
        n => Some(best[rng().random_range(0..n)]),
    }
}
