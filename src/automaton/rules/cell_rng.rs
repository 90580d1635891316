//! Per-cell random streams. Each random choice draws from a stream derived
//! from (seed, layer, step, pivot, purpose) alone, so the layout does not
//! depend on thread scheduling or iteration order.

use glam::IVec3;
use rand::SeedableRng;
use rand::rngs::Xoshiro256PlusPlus;

/// What a stream is for, so two choices of one cell never share one.
#[derive(Debug, Clone, Copy)]
pub enum Purpose {
    /// Choosing among merges of equal energy in the probe.
    TieBreak = 1,
    /// Choosing whether a brick past its fail limit splits.
    Split = 2,
}

/// The random stream of one cell at one step for one purpose: the same
/// seed, cell and step give the same numbers in any order of evaluation,
/// so a parallel probe decides what a serial one does.
pub fn cell_rng(
    seed: u64,
    layer: i32,
    step: u32,
    pivot: IVec3,
    purpose: Purpose,
) -> Xoshiro256PlusPlus {
    let mut h = splitmix(seed ^ 0x4C45_474F);
    for word in [
        layer as u32 as u64,
        step as u64,
        pivot.x as u32 as u64,
        pivot.y as u32 as u64,
        pivot.z as u32 as u64,
        purpose as u64,
    ] {
        h = splitmix(h ^ word);
    }
    Xoshiro256PlusPlus::seed_from_u64(h)
}

/// SplitMix64's finaliser: a well-spread hash of one word.
pub fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
