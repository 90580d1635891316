//! When two cells may merge (the seed's Definition 4 and Figure 3.18).

use crate::brick::Brick;
use crate::config::BrickLibrary;

/// Why a merge attempt fails, for the tests and the viewer's inspector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MergeFailure {
    /// The two do not share a whole face (Figure 3.18b).
    PositionMismatch,
    /// The merged size is not in the library (Figure 3.18c).
    NotInLibrary,
    /// Two different non-wildcard colours.
    ColorClash,
}

/// The brick `a` and `b` merge into: they must share a whole face along x,
/// y or z, the union must be a library size, and their colours must agree
/// (or one be the wildcard, which the other colour overrides).
// Always inlined: the probe asks four times per cell of every step, and
// the call cost about a third of the rule (callgrind, bunny at 64).
#[inline(always)]
pub fn try_merge(a: &Brick, b: &Brick, library: &BrickLibrary) -> Result<Brick, MergeFailure> {
    let (ae, be) = (a.end(), b.end());
    // A whole face: touching along one axis, the same span along the other
    // two. Spelled out per axis, as the probe asks four times per cell.
    let (same_x, same_y, same_z) = (
        a.pos.x == b.pos.x && a.dims.x == b.dims.x,
        a.pos.y == b.pos.y && a.dims.y == b.dims.y,
        a.pos.z == b.pos.z && a.dims.z == b.dims.z,
    );
    let face = (same_y && same_z && (ae.x == b.pos.x || be.x == a.pos.x))
        || (same_x && same_z && (ae.y == b.pos.y || be.y == a.pos.y))
        || (same_x && same_y && (ae.z == b.pos.z || be.z == a.pos.z));
    if !face {
        return Err(MergeFailure::PositionMismatch);
    }
    let pos = a.pos.min(b.pos);
    let dims = (ae.max(be) - pos).as_uvec3();
    if library.find(dims).is_none() {
        return Err(MergeFailure::NotInLibrary);
    }
    let color = a.color.merged(b.color).ok_or(MergeFailure::ColorClash)?;
    Ok(Brick { pos, dims, color })
}
