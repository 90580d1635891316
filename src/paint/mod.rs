//! The paint stage: every visible voxel takes the colour of the model where
//! it stands, matched to the nearest LEGO colour; hidden voxels stay the
//! wildcard so the inside merges freely. It runs between preprocessing and
//! the automaton, so every brick starts with its voxel's colour.
//!
//! "Visible" is decided on the solid model after cleaning (before
//! hollowing): a voxel is visible when one of its six neighbours is empty
//! or outside the grid, i.e. when one of its faces is on the outside of
//! the sculpture. The voxels hollowing removes are never visible.

mod fidelity;
mod sample;

pub use fidelity::{ColorFidelity, color_fidelity};
pub use sample::{SurfaceSource, sample_surface, visible_cells};

use crate::brick::VoxelColors;
use crate::color::{PaintStats, SurfaceSample, paint_surface};
use crate::config::{ColorSource, Settings, Stock};
use crate::run_state::{PipelineState, RunTimes, VoxelData, reset};
use crate::voxel::{Preprocessed, Voxelized};
use bevy::prelude::*;
use std::time::Instant;

/// What painting did, for the report and the viewer.
#[derive(Resource, Debug, Clone, Default, PartialEq)]
pub struct PaintReport {
    /// Where the colours came from, in words ("texture", "none", ...).
    pub source: &'static str,
    /// Visible voxels of the solid model.
    pub visible: usize,
    /// How the voxels were painted.
    pub stats: PaintStats,
    /// What loading the model's colours lost (a missing texture, a broken
    /// material file), each naming the file.
    pub warnings: Vec<String>,
}

/// The colour each sample gets: its own colour matched to the palette, or
/// the one colour the settings name. With an inventory, only colours the
/// user owns (within `color.max_substitution`) replace the matches.
pub fn paint_samples(samples: &[SurfaceSample], settings: &Settings) -> (VoxelColors, PaintStats) {
    let color = &settings.config.color;
    let mut colors = VoxelColors::default();
    if let Some(code) = color.single {
        for s in samples {
            colors.paint(s.cell, code, s.rgb);
        }
        let stats = PaintStats {
            painted: samples.len(),
            substitutions: 0,
        };
        return (colors, stats);
    }
    let owned: Option<Vec<u16>> = match &*settings.library.stock {
        Stock::Unlimited => None,
        Stock::Owned { items, .. } => {
            // Bricks owned in any colour make every colour owned.
            if items.iter().any(|o| o.color.is_none() && o.quantity > 0) {
                None
            } else {
                Some(
                    items
                        .iter()
                        .filter(|o| o.quantity > 0)
                        .filter_map(|o| o.color)
                        .collect(),
                )
            }
        }
    };
    let (codes, stats) = paint_surface(
        samples,
        &settings.palette,
        color.dither,
        owned.as_deref(),
        color.max_substitution as f32,
    );
    for (s, code) in samples.iter().zip(codes) {
        colors.paint(s.cell, code, s.rgb);
    }
    (colors, stats)
}

/// Samples and paints the model: the whole of the stage as a plain
/// function, for the pipeline and the `voxelize` command alike.
pub fn paint_model(
    source: &SurfaceSource,
    voxelized: &Voxelized,
    pre: &Preprocessed,
    settings: &Settings,
) -> (VoxelColors, PaintReport) {
    let (base, visible): (Vec<UVec3>, Vec<UVec3>) = visible_cells(&pre.clean)
        .into_iter()
        .partition(|&c| pre.plinth.as_ref().is_some_and(|p| p.contains(c)));
    let wants_color =
        settings.config.color.source == ColorSource::Auto || settings.config.color.single.is_some();
    let (samples, what) = if !wants_color {
        (Vec::new(), "none")
    } else if let Some(code) = settings.config.color.single {
        let rgb = settings.full_palette.get(code).map_or([0; 3], |c| c.rgb);
        let all = visible
            .iter()
            .map(|&cell| SurfaceSample {
                cell: cell.as_ivec3(),
                rgb,
            })
            .collect();
        (all, "one colour (--color)")
    } else {
        (
            sample_surface(source, &voxelized.spec, &visible),
            source.describe(),
        )
    };
    let (mut colors, stats) = paint_samples(&samples, settings);
    // The base is the colour the config gives it, whatever the model has.
    let code = settings.config.stability.base_color;
    let rgb = settings.full_palette.get(code).map_or([0; 3], |c| c.rgb);
    for cell in base {
        colors.paint(cell.as_ivec3(), code, rgb);
    }
    let warnings = match source {
        SurfaceSource::Mesh(m) => m.warnings.clone(),
        _ => Vec::new(),
    };
    let report = PaintReport {
        source: what,
        visible: visible.len(),
        stats,
        warnings,
    };
    (colors, report)
}

pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<VoxelColors>()
        .init_resource::<PaintReport>()
        .add_systems(
            OnEnter(PipelineState::Load),
            (reset::<VoxelColors>, reset::<PaintReport>),
        )
        .add_systems(Update, paint.run_if(in_state(PipelineState::Paint)));
}

/// The surface the stage paints from, left by the voxelize stage; the
/// model's own surface, which the finished sculpture is measured against.
#[derive(Resource, Debug, Clone, Default)]
pub struct PaintSource(pub SurfaceSource);

fn paint(world: &mut World) {
    let start = Instant::now();
    let source = world
        .remove_resource::<PaintSource>()
        .map(|s| s.0)
        .unwrap_or_default();
    let settings = &world
        .resource::<crate::run_state::PipelineRequest>()
        .settings;
    let data = world.resource::<VoxelData>();
    let (colors, report) = match (&data.voxelized, &data.preprocessed) {
        (Some(voxelized), Some(pre)) => paint_model(&source, voxelized, pre, settings),
        _ => (VoxelColors::default(), PaintReport::default()),
    };
    world.insert_resource(colors);
    world.insert_resource(report);
    // Kept for what the finished sculpture is measured against.
    world.insert_resource(PaintSource(source));
    world
        .resource_mut::<RunTimes>()
        .0
        .record("paint", start.elapsed());
    world
        .resource_mut::<NextState<PipelineState>>()
        .set(PipelineState::Optimize);
}
