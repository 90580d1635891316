//! Bricks against plates: every model built in `Bricks`, `Mixed` and
//! `Plates` at 15, 24 and 32 studs, with its parts, the plates' share, how
//! close the sculpture is to the mesh (IoU against its solid, the mean
//! distance from its surface to the bricks) and whether it builds.

use super::measure::measure_with;
use super::{BenchError, suite_runs, with_stability};
use crate::config::Vertical;
use crate::instruct::report::{covered_grid, shape_of};
use crate::paint::{PaintSource, SurfaceSource};
use crate::pipeline::VoxelData;
use crate::voxel::fidelity::shape_fidelity;
use crate::voxel::solidify::solidify;
use serde_json::json;
use std::fmt::Write;
use std::path::PathBuf;

/// Studs along the longest axis; `--quick` takes the first.
const RESOLUTIONS: [u32; 3] = [15, 24, 32];
const MODES: [Vertical; 3] = [Vertical::Bricks, Vertical::Mixed, Vertical::Plates];

/// The table: a row per model, resolution and mode (voxel models, whose
/// grid is their own, at one size).
pub(super) fn vertical_table(
    md: &mut String,
    samples: &[PathBuf],
    dirs: &[PathBuf],
    quick: bool,
) -> Result<serde_json::Value, BenchError> {
    let resolutions = if quick {
        &RESOLUTIONS[..1]
    } else {
        &RESOLUTIONS[..]
    };
    let _ = writeln!(
        md,
        "\n## Bricks and plates (`grid.vertical`), default config, seed 1\n\nParts and the share that are plates; IoU of the sculpture (its shell filled) against the mesh's solid (4 × 4 × 4 samples a voxel) and the mean distance in mm from the mesh's visible surface to the bricks; one piece that stands; the whole build's time. A voxel model in `Mixed` builds in bricks (its voxels are three plate layers that stack alike).\n"
    );
    let _ = writeln!(
        md,
        "| model | res | vertical | parts | plates | IoU | surface (mm) | builds | time (s) |"
    );
    let _ = writeln!(md, "|---|---:|---|---:|---:|---:|---:|---|---:|");
    let mut out = Vec::new();
    for row in suite_runs(samples, dirs, resolutions) {
        let (model, r) = (&row.model, row.resolution);
        for mode in MODES {
            let mut s = with_stability(r, 1);
            s.use_vertical(mode)?;
            let (run, shape) = measure_with(model, &s, |world, settings, layout| {
                let source = world.get_resource::<PaintSource>()?;
                let SurfaceSource::Mesh(mesh) = &source.0 else {
                    return None;
                };
                let spec = world.resource::<VoxelData>().voxelized.as_ref()?.spec;
                // The sculpture as a solid: a hollow shell's inside counts.
                let solid = solidify(&covered_grid(layout, &spec));
                let iou = shape_fidelity(mesh, &spec, &solid).iou;
                let per_layer = settings.library.plates_per_layer();
                let surface = shape_of(&source.0, &spec, layout, per_layer)?;
                Some((iou, surface.mean_distance_mm))
            })?;
            let builds = run.components == 1 && run.stands != Some(false);
            let share = run.plates as f64 / run.bricks.max(1) as f64;
            let (iou, surface) = shape.map_or(("—".into(), "—".into()), |(i, d)| {
                (format!("{i:.3}"), format!("{d:.2}"))
            });
            let res = row.res();
            let _ = writeln!(
                md,
                "| {} | {res} | {mode:?} | {} | {:.0}% | {iou} | {surface} | {} | {:.2} |",
                run.model,
                run.bricks,
                share * 100.0,
                if builds { "yes" } else { "no" },
                run.total_seconds
            );
            out.push(json!({
                "model": run.model, "resolution": r, "vertical": format!("{mode:?}"),
                "parts": run.bricks, "plates": run.plates, "iou": shape.map(|s| s.0),
                "surface_mm": shape.map(|s| s.1), "builds": builds,
                "seconds": run.total_seconds,
            }));
        }
    }
    Ok(json!(out))
}
