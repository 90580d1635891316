//! One benchmark run: the full pipeline on one model at one resolution,
//! with everything the tables report, and the invariants checked.

use super::{BenchError, memory};
use crate::brick::{Layout, VoxelColors, world_layout};
use crate::color::to_lab;
use crate::config::Settings;
use crate::connect::ConnectReport;
use crate::connectivity::brick_components;
use crate::instruct::BuildPlan;
use crate::layout_stats::{LayoutStats, layout_stats};
use crate::pipeline::{PipelineRequest, RunTimes, VoxelData, headless_app, run_to_end};
use crate::refine::RefineReport;
use crate::stage_times::StageTimes;
use bevy::prelude::World;
use glam::UVec3;
use serde::Serialize;
use std::collections::HashMap;
use std::path::Path;
use std::time::Instant;

#[derive(Debug, Clone, Serialize)]
pub struct Run {
    pub model: String,
    pub resolution: u32,
    pub seed: u64,
    pub grid: [u32; 3],
    pub voxels: u32,
    pub bricks: usize,
    /// Of the bricks, those that are plates.
    pub plates: usize,
    pub components_after_optimize: usize,
    pub components_after_refine: usize,
    pub components: usize,
    pub weak_points: usize,
    /// Weak points the seed's passes alone left (before the connect stage).
    pub weak_points_before: usize,
    /// Proofs that no layout of these voxels is one piece.
    pub obstacles: usize,
    pub missing_bricks: u32,
    /// Cells the automaton probed, over all steps.
    pub cell_updates: u64,
    pub seconds: Vec<(String, f64)>,
    pub total_seconds: f64,
    pub peak_mib: Option<f64>,
    /// Visible voxels painted with a colour.
    pub painted: usize,
    /// Mean CIEDE2000 from the model's colour to the brick's, over the
    /// painted voxels of the finished sculpture...
    pub delta_e: f64,
    /// ...and what matching each voxel to its nearest palette colour alone
    /// gives.
    pub nearest_delta_e: f64,
    /// Distinct LDraw colours of the bricks.
    pub colors_used: usize,
    /// The largest share of clutch before and after repair (`None`: no
    /// equilibrium, or not analysed).
    pub utilisation_before: Option<f64>,
    pub utilisation: Option<f64>,
    /// Standing before and after repair (`None`: not analysed).
    pub stands_before: Option<bool>,
    pub stands: Option<bool>,
    pub repairs: usize,
    /// The input's direction taken as up, and why.
    pub up: Option<crate::config::UpAxis>,
    #[serde(skip)]
    pub orientation: crate::input::Orientation,
    /// Whether a plinth was laid under it.
    pub plinth: bool,
    #[serde(skip)]
    pub stats: LayoutStats,
    /// The finished layout.
    #[serde(skip)]
    pub layout: Layout,
}

/// Runs the pipeline and checks that the layout covers the model's voxels
/// (plus those refinement, bridging and repairs added) exactly with
/// library sizes.
pub fn measure(input: &Path, settings: &Settings) -> Result<Run, BenchError> {
    measure_with(input, settings, |_, _, _| ()).map(|(run, ())| run)
}

/// [`measure`], and what `extra` reads off the finished world, the
/// settings the run built with and the layout, for a table that needs more
/// than a `Run`.
pub fn measure_with<T>(
    input: &Path,
    settings: &Settings,
    extra: impl FnOnce(&World, &Settings, &Layout) -> T,
) -> Result<(Run, T), BenchError> {
    memory::reset_peak();
    let start = Instant::now();
    let mut app = headless_app(PipelineRequest {
        input: input.to_path_buf(),
        settings: settings.clone(),
    });
    run_to_end(&mut app, |_| {}).map_err(|source| BenchError::Run {
        model: input.to_path_buf(),
        source,
    })?;
    let total = start.elapsed().as_secs_f64();
    let peak = memory::peak_bytes().map(|b| b as f64 / (1 << 20) as f64);
    let world = app.world_mut();
    // What the run built with: a voxel model in `Mixed` builds in bricks.
    let settings = &world.resource::<PipelineRequest>().settings.clone();
    let layout = world_layout(world).layout();
    let data = world.resource::<VoxelData>().clone();
    let refine = world.resource::<RefineReport>().clone();
    let connect = world.resource::<ConnectReport>().clone();
    let stability = world
        .resource::<crate::stability::StabilityReport>()
        .clone();
    let plan = world.resource::<BuildPlan>().clone();
    let times: StageTimes = world.resource::<RunTimes>().0.clone();
    let cell_updates = world.resource::<crate::automaton::CaClock>().cell_updates;
    let colors = world.resource::<VoxelColors>().clone();
    let default_color = settings.config.instruct.default_color;
    let fidelity =
        crate::paint::color_fidelity(&layout, &colors, &settings.full_palette, default_color);
    let nearest: Vec<f64> = colors
        .iter()
        .filter_map(|(c, _)| colors.source_at(c))
        .map(|rgb| settings.palette.nearest(to_lab(rgb)).1 as f64)
        .collect();
    let expected = crate::pipeline::covered_voxels(world).ok_or_else(|| BenchError::Cover {
        model: input.to_path_buf(),
        problem: "the run finished without voxels".into(),
    })?;
    check_cover(&layout, &expected, settings).map_err(|problem| BenchError::Cover {
        model: input.to_path_buf(),
        problem,
    })?;
    let stats = layout_stats(
        &layout,
        &settings.library,
        &settings.config.optimizer.weights,
    );
    let d: UVec3 = data
        .preprocessed
        .as_ref()
        .map_or(UVec3::ZERO, |p| p.hollow.dims());
    let plates = layout
        .bricks
        .iter()
        .filter(|b| {
            let library = &settings.library;
            library
                .find(b.dims)
                .is_some_and(|t| library.get(t).is_plate())
        })
        .count();
    let extra = extra(world, settings, &layout);
    let run = Run {
        model: input
            .file_stem()
            .map_or("?".into(), |s| s.to_string_lossy().to_string()),
        resolution: settings.config.grid.resolution,
        seed: settings.config.optimizer.seed,
        grid: d.to_array(),
        voxels: stats.voxels,
        bricks: stats.bricks,
        plates,
        components_after_optimize: refine.components_before,
        components_after_refine: connect.components_before,
        components: brick_components(&layout).count(),
        weak_points: plan.diagnosis.weak_points.len(),
        weak_points_before: connect.weak_points_before,
        obstacles: plan.diagnosis.obstacles.len(),
        missing_bricks: plan.diagnosis.shortfalls.iter().map(|s| s.missing).sum(),
        cell_updates,
        seconds: times.stages.clone(),
        total_seconds: total,
        peak_mib: peak,
        painted: colors.len(),
        delta_e: fidelity.mean_delta_e,
        nearest_delta_e: nearest.iter().sum::<f64>() / nearest.len().max(1) as f64,
        colors_used: fidelity.bricks_per_color.len(),
        utilisation_before: stability.before.and_then(|b| b.max_utilisation),
        utilisation: stability.analysis.as_ref().and_then(|a| a.max_utilisation),
        stands_before: stability.before.map(|b| b.stands),
        stands: stability.analysis.as_ref().map(|a| a.stands),
        repairs: stability.repairs.len(),
        up: data.stats.up,
        orientation: data.stats.orientation,
        plinth: data
            .preprocessed
            .as_ref()
            .is_some_and(|p| p.plinth.is_some()),
        stats,
        layout,
    };
    Ok((run, extra))
}

fn check_cover(
    layout: &Layout,
    expected: &[glam::IVec3],
    settings: &Settings,
) -> Result<(), String> {
    let mut seen: HashMap<glam::IVec3, usize> = HashMap::new();
    for (i, b) in layout.bricks.iter().enumerate() {
        if settings.library.find(b.dims).is_none() {
            return Err(format!("brick {b:?} is not a library size"));
        }
        for c in b.cells() {
            if seen.insert(c, i).is_some() {
                return Err(format!("bricks overlap at {c}"));
            }
        }
    }
    if seen.len() != expected.len() || expected.iter().any(|v| !seen.contains_key(v)) {
        return Err(format!(
            "bricks cover {} voxels, the model has {}",
            seen.len(),
            expected.len()
        ));
    }
    Ok(())
}

impl Run {
    pub fn stage(&self, name: &str) -> f64 {
        self.seconds
            .iter()
            .find(|(n, _)| n == name)
            .map_or(0.0, |(_, t)| *t)
    }
}
