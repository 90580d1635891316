//! The viewer's export button: the same files `legolizer build` writes
//! (LDraw, parts list, wanted list, report and picture booklet), named
//! after the model, in the working directory.

use crate::atomic_write::write_atomic;
use crate::brick::VoxelColors;
use crate::connect::ConnectReport;
use crate::instruct::BuildPlan;
use crate::instruct::booklet::{make_booklet, to_html};
use crate::instruct::ldraw::plan_to_ldraw;
use crate::instruct::parts::{part_counts, to_bricklink_xml, to_csv};
use crate::instruct::report::{ReportInput, report_json, shape_of};
use crate::layout_stats::layout_stats;
use crate::paint::{PaintReport, PaintSource, color_fidelity};
use crate::pipeline::{PipelineRequest, RunTimes, VoxelData};
use crate::refine::RefineReport;
use bevy::prelude::*;
use std::path::PathBuf;

/// Writes the files and says what was written (or what failed).
pub fn export(world: &World, plan: &BuildPlan) -> String {
    let request = world.resource::<PipelineRequest>();
    let settings = &request.settings;
    let stem = request
        .input
        .file_stem()
        .map_or("model".into(), |s| s.to_string_lossy().to_string());
    let default_color = settings.config.instruct.default_color;
    let ldr_name = format!("{stem}.ldr");
    let parts = part_counts(
        &plan.layout,
        &settings.library,
        &settings.full_palette,
        default_color,
    );
    let colors = world.resource::<VoxelColors>();
    let fidelity = color_fidelity(&plan.layout, colors, &settings.full_palette, default_color);
    let stats = layout_stats(
        &plan.layout,
        &settings.library,
        &settings.config.optimizer.weights,
    );
    let model_voxels = world
        .resource::<VoxelData>()
        .preprocessed
        .as_ref()
        .map_or(0, |p| p.hollow.count());
    let shape = world
        .get_resource::<PaintSource>()
        .zip(world.resource::<VoxelData>().voxelized.as_ref())
        .and_then(|(source, v)| {
            let per_layer = settings.library.plates_per_layer();
            shape_of(&source.0, &v.spec, &plan.layout, per_layer)
        });
    let report = report_json(&ReportInput {
        input: &request.input,
        input_stats: &world.resource::<VoxelData>().stats,
        plinth: world
            .resource::<VoxelData>()
            .preprocessed
            .as_ref()
            .and_then(|p| p.plinth.as_ref()),
        settings,
        plan,
        stats: &stats,
        refine: world.resource::<RefineReport>(),
        connect: world.resource::<ConnectReport>(),
        stability: world.resource::<crate::stability::StabilityReport>(),
        paint: world.resource::<PaintReport>(),
        fidelity: &fidelity,
        shape: shape.as_ref(),
        model_voxels,
        times: &world.resource::<RunTimes>().0,
    });
    let booklet = match make_booklet(
        plan,
        &settings.library,
        &settings.full_palette,
        default_color,
        &stem,
    ) {
        Ok(b) => to_html(&b),
        Err(e) => return e.to_string(),
    };
    let files = [
        (
            PathBuf::from(&ldr_name),
            plan_to_ldraw(plan, settings, &stem, &ldr_name, false),
        ),
        (PathBuf::from(format!("{stem}-instructions.html")), booklet),
        (PathBuf::from(format!("{stem}-parts.csv")), to_csv(&parts)),
        (
            PathBuf::from(format!("{stem}-wanted.xml")),
            to_bricklink_xml(&parts),
        ),
        (
            PathBuf::from(format!("{stem}-report.json")),
            serde_json::to_string_pretty(&report).expect("report serializes"),
        ),
    ];
    for (path, text) in &files {
        if let Err(e) = write_atomic(path, text.as_bytes()) {
            return e.to_string();
        }
    }
    let names: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    format!("wrote {}", names.join(", "))
}
