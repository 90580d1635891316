//! How close the finished sculpture's colours are to the model's: CIEDE2000
//! between each painted voxel's source colour and the colour of the brick
//! that covers it.

use crate::brick::{BrickColor, Layout, VoxelColors};
use crate::color::{LegoPalette, delta_e, to_lab};
use bevy::platform::collections::HashMap;
use glam::IVec3;
use serde::Serialize;

/// Colour error over the painted voxels, and the colours used.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ColorFidelity {
    /// Painted voxels measured.
    pub voxels: usize,
    /// The mean CIEDE2000 from each voxel's colour to its brick's.
    pub mean_delta_e: f64,
    /// The 95th percentile of that.
    pub p95_delta_e: f64,
    /// Bricks per LDraw colour (hidden bricks as the default colour), by
    /// code.
    pub bricks_per_color: Vec<(u16, usize)>,
}

/// How close `layout`'s colours are to the model's painted voxels.
pub fn color_fidelity(
    layout: &Layout,
    colors: &VoxelColors,
    palette: &LegoPalette,
    default_color: u16,
) -> ColorFidelity {
    let code_of = |c: BrickColor| match c {
        BrickColor::Ldraw(code) => code,
        BrickColor::Wildcard => default_color,
    };
    let mut brick_at: HashMap<IVec3, u16> = HashMap::new();
    let mut per_color: HashMap<u16, usize> = HashMap::new();
    for b in &layout.bricks {
        let code = code_of(b.color);
        *per_color.entry(code).or_default() += 1;
        for c in b.cells() {
            brick_at.insert(c, code);
        }
    }
    let mut errors: Vec<f64> = colors
        .iter()
        .filter_map(|(cell, _)| {
            let source = colors.source_at(cell)?;
            let code = brick_at.get(&cell)?;
            let lab = palette.get(*code)?.lab;
            Some(delta_e(to_lab(source), lab) as f64)
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    let mut bricks_per_color: Vec<(u16, usize)> = per_color.into_iter().collect();
    bricks_per_color.sort_unstable();
    let n = errors.len();
    ColorFidelity {
        voxels: n,
        mean_delta_e: if n == 0 {
            0.0
        } else {
            errors.iter().sum::<f64>() / n as f64
        },
        p95_delta_e: if n == 0 {
            0.0
        } else {
            errors[((n as f64 * 0.95).ceil() as usize).clamp(1, n) - 1]
        },
        bricks_per_color,
    }
}
