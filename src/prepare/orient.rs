//! Which way up a model stands. A format's convention is often not how a
//! model was made (a bust scanned z-up read y-up lies on the back of its
//! head), and a model that tips is no sculpture. With `up: Auto` the
//! convention is kept when it stands; otherwise every one of the six
//! directions is voxelized and weighed by the lever rule on its shell
//! (`stance`), and the one that stands on the largest base, then with the
//! lowest centre of mass, is taken. A voxel model keeps its up: it was
//! built layer by layer in an editor whose floor is its base (a figure on
//! two small feet lies on its back when turned), so one that tips gets a
//! base instead (`voxel::plinth`).

use super::stance::Stance;
use super::{PrepareError, preprocess_grounded, voxelize_input};
use crate::config::{Settings, UpAxis};
use crate::input::{InputStats, ModelInput, Orientation};
use crate::paint::SurfaceSource;
use crate::voxel::{Preprocessed, Voxelized};
use std::path::Path;

/// The input stood one way, through preprocessing.
pub(crate) struct Upright {
    voxelized: Voxelized,
    preprocessed: Preprocessed,
    stats: InputStats,
    source: SurfaceSource,
}

impl Upright {
    /// Its grids, what the input held and where colours come from.
    pub fn into_parts(self) -> (Voxelized, Preprocessed, InputStats, SurfaceSource) {
        (self.voxelized, self.preprocessed, self.stats, self.source)
    }
}

/// The direction the model is voxelized with first: the one `grid.up`
/// names, or the format's convention.
pub(crate) fn first_up(input: &ModelInput, settings: &Settings) -> UpAxis {
    let native = match input {
        ModelInput::Mesh(_, native) | ModelInput::Voxels(_, native) => *native,
    };
    settings.config.grid.up.resolve(native)
}

/// With `up: Auto`, when the model as first stood (`first`, whose stats
/// `stats` are) would tip: the side that stands, voxelized and
/// preprocessed, or `None` to keep the first. Records why in
/// `stats.orientation` either way.
pub(crate) fn stand_up(
    path: &Path,
    input: &ModelInput,
    settings: &Settings,
    stats: &mut InputStats,
    first: &Preprocessed,
) -> Option<Upright> {
    if settings.config.grid.up != UpAxis::Auto {
        stats.orientation = Orientation::Given;
        return None;
    }
    let layer = settings.config.grid.layer_height();
    let convention = first_up(input, settings);
    let before = Stance::of(&first.hollow, layer);
    if before.stands() {
        stats.orientation = Orientation::Convention;
        return None;
    }
    if matches!(input, ModelInput::Voxels(..)) {
        stats.orientation = Orientation::Authored;
        return None;
    }
    let mut best: Option<(Upright, Stance, f64)> = None;
    for up in UpAxis::DIRECTIONS.into_iter().filter(|&d| d != convention) {
        // A side that gives no voxel (too flat to stand that way) is no
        // candidate.
        let Ok(upright) = upright(path, input.clone(), settings, up) else {
            continue;
        };
        let stance = Stance::of(&upright.preprocessed.hollow, layer);
        // Compare sides in the model's own units: the grid's scale follows
        // the longest axis in voxels, which a turn can change.
        let width = upright.voxelized.spec.voxel_size.x;
        let better = |(_, b, w): &(Upright, Stance, f64)| {
            let (area, best_area) = (stance.base * width * width, b.base * w * w);
            let (height, best_height) = (stance.height * width, b.height * w);
            area > best_area * (1.0 + 1e-9)
                || (area >= best_area * (1.0 - 1e-9) && height < best_height * (1.0 - 1e-9))
        };
        if stance.stands() && best.as_ref().is_none_or(better) {
            best = Some((upright, stance, width));
        }
    }
    match best {
        Some((mut upright, _, _)) => {
            upright.stats.orientation = Orientation::Turned {
                convention,
                margin: before.margin,
            };
            Some(upright)
        }
        None => {
            stats.orientation = Orientation::NoSideStands;
            None
        }
    }
}

/// The input voxelized with `up` pointing up, preprocessed and grounded.
fn upright(
    path: &Path,
    input: ModelInput,
    settings: &Settings,
    up: UpAxis,
) -> Result<Upright, PrepareError> {
    let (mut voxelized, stats, source) = voxelize_input(path, input, settings, up)?;
    let preprocessed = preprocess_grounded(&mut voxelized, settings);
    Ok(Upright {
        voxelized,
        preprocessed,
        stats,
        source,
    })
}
