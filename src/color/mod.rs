//! Colour: the LEGO palette a model's colours are matched to (nearest by
//! CIEDE2000 in CIELAB), error diffusion over the surface, and painting the
//! visible voxels of a model with real LEGO colours.

mod dither;
mod lab;
mod lego_palette;
mod paint;

pub use lab::{delta_e, to_lab};
pub use lego_palette::{DEFAULT_PALETTE_NAME, LegoPalette, PaletteFile};
pub use paint::{PaintStats, SurfaceSample, paint_surface};
