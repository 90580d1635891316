//! Re-tiling a window of a layout: take bricks out, search new tilings of
//! their voxels (exactly in small windows, greedily in big ones), try them
//! in place and keep one or put the old bricks back. The connect stage
//! joins pieces and reinforces weak points with it; the stability stage
//! strengthens joints over capacity with it.

mod around;
mod exact_tiling;
mod greedy_tiling;
mod window;

pub(crate) use around::{AroundSearch, contact_pairs, retile_around, shared_studs};
pub(crate) use exact_tiling::best_tilings;
pub(crate) use greedy_tiling::greedy_tiling;
pub(crate) use window::{Tiling, Window, flat_footprints, outside_labels, painted};

/// The largest window the exact search takes on.
pub(crate) const MAX_EXACT_CELLS: usize = 48;
