//! `legolizer voxelize`: write one of the voxel stages.

use super::{CliError, Overrides, VoxelStage, say};
use crate::atomic_write::write_atomic;
use crate::input::Orientation;
use crate::prepare::{Prepared, prepare};
use crate::voxel::io::{self, VoxelFormat, VoxelModel};
use std::path::Path;

pub(super) fn voxelize(
    input: &Path,
    output: &Path,
    stage: VoxelStage,
    overrides: &Overrides,
) -> Result<(), CliError> {
    // Check everything about the output before the work, so a bad name
    // fails fast and nothing is written on failure.
    let format = VoxelFormat::from_path(output).ok_or_else(|| {
        CliError::file(
            output,
            "unsupported output type",
            "name the output .json, .vox or .binvox",
        )
    })?;
    crate::atomic_write::check_output(output, &[input])?;
    let settings = overrides.settings()?;
    let mut prepared = prepare(input, &settings)?;
    for w in &prepared.paint.warnings {
        super::warn_line!("warning: {w}");
    }
    let grid = match stage {
        VoxelStage::Raw => &prepared.voxelized.raw,
        VoxelStage::Solid => &prepared.voxelized.solid,
        VoxelStage::Clean => &prepared.preprocessed.clean,
        VoxelStage::Hollow => &prepared.preprocessed.hollow,
    };
    // The model's own colours of the painted (visible) voxels in this grid.
    let colors = prepared
        .colors
        .iter()
        .filter(|(c, _)| grid.get_signed(*c))
        .filter_map(|(c, _)| Some((c.as_uvec3(), prepared.colors.source_at(c)?)))
        .collect();
    let model = VoxelModel {
        spec: prepared.voxelized.spec,
        grid: grid.clone(),
        colors,
    };
    let bytes = io::encode(&model, format, output)?;
    prepared
        .times
        .time("write", || write_atomic(output, &bytes))?;
    say!("{}", summary(input, &prepared));
    say!(
        "wrote {} ({:?} stage, {} voxels)",
        output.display(),
        stage,
        model.grid.count()
    );
    Ok(())
}

/// The one-line account of the voxel stages.
pub fn summary(input: &Path, p: &Prepared) -> String {
    let d = p.voxelized.spec.dims;
    let source = if p.stats.from_voxels {
        "voxel input".to_string()
    } else {
        let [x, y, z] = p.stats.size;
        format!(
            "{} triangles ({} skipped), {x:.4} × {y:.4} × {z:.4} in its own units, {} up",
            p.stats.triangles,
            p.stats.skipped_triangles,
            p.stats.up.unwrap_or(crate::config::UpAxis::Y).name()
        )
    };
    let source = match (p.stats.orientation, p.stats.up) {
        (
            Orientation::Turned { .. } | Orientation::NoSideStands | Orientation::Authored,
            Some(up),
        ) => {
            format!("{source}; {}", p.stats.orientation.describe(up))
        }
        _ => source,
    };
    let source = match &p.preprocessed.plinth {
        Some(plinth) => format!(
            "{source}; a base under it: a plinth {}x{} studs, {} bricks high{}",
            plinth.size().x,
            plinth.size().y,
            crate::voxel::PLINTH_BRICKS,
            match plinth.posts.len() {
                0 => String::new(),
                n => format!(", with posts under {n} columns of feet that end above it"),
            }
        ),
        None => source,
    };
    let pre = &p.preprocessed;
    let paint = &p.paint;
    let colour = if paint.stats.painted == 0 {
        "no colour".to_string()
    } else {
        format!(
            "{} of {} visible voxels painted from {}{}",
            paint.stats.painted,
            paint.visible,
            paint.source,
            if paint.stats.substitutions > 0 {
                format!(
                    " ({} in a substitute colour you own)",
                    paint.stats.substitutions
                )
            } else {
                String::new()
            }
        )
    };
    format!(
        "{}: {source}; grid {}x{}x{}; voxels raw {}, solid {} (+{} connectivity, +{} holes), clean {} ({} components; {} joined with +{} voxels; {} removed with {} voxels; +{} in enclosed cavities), hollow {} (+{} over walls under overhangs, +{} joining parts hollowing cut off, {} of cut-off shards dropped); {colour}; {}",
        input.display(),
        d.x,
        d.y,
        d.z,
        p.voxelized.raw.count(),
        p.voxelized.solid.count(),
        p.voxelized.connectivity_added,
        p.voxelized.holes_filled,
        pre.clean.count(),
        pre.component_sizes.len(),
        pre.cleaning.parts_joined,
        pre.cleaning.voxels_added,
        pre.cleaning.parts_removed,
        pre.cleaning.voxels_removed,
        pre.cavities_filled,
        pre.hollow.count(),
        pre.hollow_collars,
        pre.hollow_rejoined,
        pre.hollow_cut_off,
        p.times
    )
}
