//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod mesh_files;

use bevy::prelude::*;
use legolizer::brick::{BrickColor, BrickDims, GridPos, Layout, Occupancy};
use legolizer::config::{BrickLibrary, Settings};
use legolizer::pipeline::{
    PipelineRequest, VoxelData, covered_voxels, headless_app, layout_of, run_to_end,
};
use legolizer::voxel::Preprocessed;
use std::collections::HashMap;
use std::path::PathBuf;

pub fn asset(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets/models")
        .join(name)
}

/// The default settings with a library cut down to `labels` (all when empty).
pub fn settings(resolution: u32, seed: u64, labels: &[&str]) -> Settings {
    let mut s = Settings::embedded_default();
    s.config.grid.resolution = resolution;
    s.config.optimizer.seed = seed;
    if !labels.is_empty() {
        let labels: Vec<String> = labels.iter().map(|l| l.to_string()).collect();
        s.library = s.library.restricted_to(&labels);
    }
    s
}

/// Runs the whole headless pipeline and returns the app at the end.
pub fn run(input: PathBuf, settings: Settings) -> App {
    let mut app = headless_app(PipelineRequest { input, settings });
    run_to_end(&mut app, |_| {}).expect("pipeline runs");
    app
}

/// What preprocessing made of the run's voxels.
pub fn preprocessed(world: &World) -> &Preprocessed {
    world
        .resource::<VoxelData>()
        .preprocessed
        .as_ref()
        .expect("the run preprocessed its voxels")
}

/// The voxels the optimizer had to cover.
pub fn target_voxels(world: &World) -> Vec<IVec3> {
    preprocessed(world)
        .hollow
        .occupied()
        .map(|c| c.as_ivec3())
        .collect()
}

/// Every voxel the final layout covers (`pipeline::covered_voxels`).
pub fn final_voxels(world: &World) -> Vec<IVec3> {
    covered_voxels(world).expect("the run made voxels")
}

/// The layout covers `voxels` exactly, without overlaps, with library sizes.
pub fn assert_exact_cover(layout: &Layout, voxels: &[IVec3], library: &BrickLibrary) {
    let mut covered: HashMap<IVec3, usize> = HashMap::new();
    for (i, b) in layout.bricks.iter().enumerate() {
        assert!(
            library.find(b.dims).is_some(),
            "brick {b:?} is not a library size"
        );
        for c in b.cells() {
            if let Some(j) = covered.insert(c, i) {
                panic!("bricks {j} and {i} overlap at {c}");
            }
        }
    }
    assert_eq!(
        covered.len(),
        voxels.len(),
        "bricks cover {} voxels, the model has {}",
        covered.len(),
        voxels.len()
    );
    for v in voxels {
        assert!(covered.contains_key(v), "voxel {v} is not covered");
    }
}

/// The pointer matrix points every covered voxel at the brick entity that
/// covers it, and nothing else.
pub fn assert_occupancy_agrees(world: &mut World) {
    let mut query = world.query::<(Entity, &GridPos, &BrickDims, &BrickColor)>();
    let mut expected: HashMap<IVec3, Entity> = HashMap::new();
    for (e, p, d, c) in query.iter(world) {
        let brick = legolizer::brick::Brick {
            pos: p.0,
            dims: d.0,
            color: *c,
        };
        for cell in brick.cells() {
            expected.insert(cell, e);
        }
    }
    let occupancy = world.resource::<Occupancy>();
    let actual: HashMap<IVec3, Entity> = occupancy.iter().collect();
    assert_eq!(actual, expected, "pointer matrix and bricks disagree");
}

pub fn layout(app: &mut App) -> Layout {
    layout_of(app.world_mut())
}
