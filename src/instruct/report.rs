//! The machine-readable report of a build: what was used against what is
//! owned, the energy, connectivity, voxels, time per stage, seed and config.

use super::BuildPlan;
use crate::brick::Layout;
use crate::config::Settings;
use crate::connect::ConnectReport;
use crate::layout_stats::LayoutStats;
use crate::paint::{ColorFidelity, PaintReport, SurfaceSource};
use crate::refine::RefineReport;
use crate::stability::{Repair, StabilityReport};
use crate::stage_times::StageTimes;
use crate::voxel::GridSpec;
use crate::voxel::VoxelGrid;
use crate::voxel::lost_features::{FeatureFidelity, feature_fidelity};
use glam::IVec3;
use serde_json::{Value, json};
use std::path::Path;

/// Everything the report of a build says, borrowed from the stages.
pub struct ReportInput<'a> {
    /// The model file.
    pub input: &'a Path,
    /// What reading it found.
    pub input_stats: &'a crate::input::InputStats,
    /// The base laid under the model, if any.
    pub plinth: Option<&'a crate::voxel::Plinth>,
    /// The settings the build ran with.
    pub settings: &'a Settings,
    /// The finished layout, its order and its diagnosis.
    pub plan: &'a BuildPlan,
    /// Bricks, voxels, types and energy of the layout.
    pub stats: &'a LayoutStats,
    /// What refinement did.
    pub refine: &'a RefineReport,
    /// What the connect stage did.
    pub connect: &'a ConnectReport,
    /// What the stability stage found and repaired.
    pub stability: &'a StabilityReport,
    /// What painting did.
    pub paint: &'a PaintReport,
    /// How close the bricks' colours are to the model's.
    pub fidelity: &'a ColorFidelity,
    /// What the bricks keep of a mesh's small features (`None` for a
    /// voxel model, whose every voxel is a brick's).
    pub shape: Option<&'a FeatureFidelity>,
    /// Voxels of the hollow model before refinement.
    pub model_voxels: usize,
    /// Each stage's time.
    pub times: &'a StageTimes,
}

/// What the finished layout keeps of the mesh it was built from: the
/// small features it lost and how far its bricks are from the surface.
/// `None` where the model is voxels. A layer is `plates_per_layer` plates.
pub fn shape_of(
    source: &SurfaceSource,
    spec: &GridSpec,
    layout: &Layout,
    plates_per_layer: u32,
) -> Option<FeatureFidelity> {
    let SurfaceSource::Mesh(mesh) = source else {
        return None;
    };
    Some(feature_fidelity(
        mesh,
        spec,
        &covered_grid(layout, spec),
        plates_per_layer,
    ))
}

/// The voxels of `spec`'s grid that `layout`'s bricks cover.
pub fn covered_grid(layout: &Layout, spec: &GridSpec) -> VoxelGrid {
    let cells = layout
        .bricks
        .iter()
        .flat_map(|b| b.cells())
        .filter(|c| c.cmpge(IVec3::ZERO).all() && c.as_uvec3().cmplt(spec.dims).all())
        .map(|c| c.as_uvec3());
    VoxelGrid::from_cells(spec.dims, cells)
}

/// The report as JSON, as `build --report` writes it.
pub fn report_json(r: &ReportInput) -> Value {
    let sizes = r.plan.order.step_sizes();
    let per_type: Vec<Value> = r
        .stats
        .per_type
        .iter()
        .map(|t| {
            json!({
                "type": t.label,
                "part": t.part,
                "used": t.used,
                "owned": t.owned,
            })
        })
        .collect();
    let d = &r.plan.diagnosis;
    let palette = &r.settings.full_palette;
    let colors_used: Vec<Value> = r
        .fidelity
        .bricks_per_color
        .iter()
        .map(|&(code, bricks)| {
            json!({
                "ldraw": code,
                "name": palette.name_of(code),
                "bricklink": palette.get(code).map(|c| c.bricklink),
                "bricks": bricks,
            })
        })
        .collect();
    json!({
        "input": r.input.display().to_string(),
        "up_axis": r.input_stats.up.map(|u| u.name()),
        "orientation": r.input_stats.up.map(|u| r.input_stats.orientation.describe(u)),
        "model_size": r.input_stats.size,
        "base": r.plinth.map(|p| {
            let layers = p.layers;
            // Its slab and its posts: the bricks every voxel of which it holds.
            let bricks = r
                .plan
                .layout
                .bricks
                .iter()
                .filter(|b| b.cells().all(|c| p.contains(c.as_uvec3())))
                .count();
            json!({
                "kind": "plinth",
                "size": p.size().to_array(),
                "layers": layers,
                "posts": p.posts.len(),
                "bricks": bricks,
            })
        }),
        "buildable": d.buildable,
        "summary": d.summary(),
        "reasons": d.reasons(),
        "components": d.components,
        "component_sizes": r.plan.components.sizes,
        "loose_parts": d.loose_parts,
        "shortfalls": d.shortfalls,
        "bricks": r.stats.bricks,
        "voxels": r.stats.voxels,
        "model_voxels": r.model_voxels,
        "voxels_added_by_refinement": r.refine.voxels_added.len(),
        "voxels_added_for_bridging": r.connect.bridging_voxels.len(),
        "voxels_added_under_flaps": r.connect.anchor_voxels.len(),
        "voxels_recolored_to_join": r.connect.recolored.len(),
        "bricks_per_voxel": r.stats.bricks as f64 / r.stats.voxels.max(1) as f64,
        "per_type": per_type,
        "energy": r.stats.energy,
        "total_energy": r.stats.total_energy,
        "steps": r.plan.order.steps.len(),
        "instructions": {
            "steps": sizes.steps,
            "bricks_per_step": {
                "median": sizes.median,
                "min": sizes.min,
                "max": sizes.max,
            },
            "subassemblies": r.plan.order.subassemblies(),
            "placed_below": r.plan.order.placed_below.len(),
            "steps_that_tip": r.plan.tipping_steps.iter().map(|s| s + 1).collect::<Vec<_>>(),
            "placed_below_at": r.plan.order.placed_below.iter().map(|&i| r.plan.layout.bricks[i].pos.to_array()).collect::<Vec<_>>(),
        },
        "refinement": {
            "components_before": r.refine.components_before,
            "hanging_bricks_split": r.refine.hanging_split,
            "remerges": r.refine.remerges,
            "quantity_splits": r.refine.quantity.splits,
            "quantity_merges": r.refine.quantity.merges,
        },
        "connect": {
            "components_before": r.connect.components_before,
            "rounds": r.connect.rounds,
            "direct_merges": r.connect.outcome.direct_merges,
            "relayouts_tried": r.connect.outcome.relayouts_tried,
            "relayouts_kept": r.connect.outcome.relayouts_kept,
            "reinforcements": r.connect.outcome.reinforcements,
            "weak_points_before": r.connect.weak_points_before,
        },
        "colors": {
            "source": r.paint.source,
            "visible_voxels": r.paint.visible,
            "painted_voxels": r.paint.stats.painted,
            "substitutions": r.paint.stats.substitutions,
            "dither": r.settings.config.color.dither,
            "palette_file": r.settings.palette_path.display().to_string(),
            "used": colors_used,
            "delta_e_mean": r.fidelity.mean_delta_e,
            "delta_e_p95": r.fidelity.p95_delta_e,
        },
        "shape": r.shape,
        "stability": {
            "verdict": d.stability,
            "before_repair": r.stability.before,
            "not_analysed": r.stability.skipped,
            "repair_rounds": r.stability.rounds,
            "retilings": r.stability.repairs.iter().filter(|x| matches!(x, Repair::Retiled(_))).count(),
            "hidden_voxels_added": r.stability.added_voxels().0,
            "support_voxels_added": r.stability.added_voxels().1,
            "support_voxels_at": r.stability.repairs.iter().filter_map(|x| match x { Repair::Ground(v) => Some(v.iter().map(|v| v.to_array()).collect::<Vec<_>>()), _ => None }).flatten().collect::<Vec<_>>(),
        },
        "weak_points": d.weak_points,
        "obstacles": d.obstacles,
        "seconds_per_stage": r.times.stages.iter().map(|(n, t)| (n.clone(), json!(t))).collect::<serde_json::Map<_, _>>(),
        "seed": r.settings.config.optimizer.seed,
        "config_file": r.settings.config_path.display().to_string(),
        "library_file": r.settings.library_path.display().to_string(),
        "inventory_file": r.settings.inventory_path.as_ref().map(|p| p.display().to_string()),
        "config": r.settings.config,
    })
}
