//! `cargo bench --bench pipeline [-- MODELS_DIR]`: voxelization and
//! optimizer speed on the Stanford bunny, and the seed's pressure test.
//!
//! Prints Markdown tables. The bunny comes from `../shared/models` (or the
//! folder given); without it those rows are skipped.

use legolizer::automaton::CaClock;
use legolizer::config::Settings;
use legolizer::connectivity::brick_components;
use legolizer::input;
use legolizer::pipeline::{
    PipelineRequest, RunTimes, VoxelData, headless_app, layout_of, run_to_end,
};
use legolizer::prepare::voxelize_input;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn settings(resolution: u32) -> Settings {
    let mut s = Settings::embedded_default();
    s.config.grid.resolution = resolution;
    s
}

fn voxelize_table(bunny: &Path) {
    println!("\n## Hybrid voxelization, Stanford bunny (median of 5, load excluded)\n");
    println!("| resolution | grid | solid voxels | time (ms) |");
    println!("|---:|---|---:|---:|");
    for r in [64, 128, 256] {
        let s = settings(r);
        let mesh = input::load(bunny).expect("bunny loads");
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..5 {
            let start = Instant::now();
            let (v, _) = voxelize_input(bunny, mesh.clone(), &s).expect("voxelizes");
            times.push(start.elapsed().as_secs_f64() * 1e3);
            last = Some(v);
        }
        let v = last.unwrap();
        let d = v.spec.dims;
        println!(
            "| {r} | {}x{}x{} | {} | {:.1} |",
            d.x,
            d.y,
            d.z,
            v.solid.count(),
            median(times)
        );
    }
}

fn optimize_table(bunny: &Path) {
    println!("\n## Optimize stage, Stanford bunny, hollow (median of 3)\n");
    println!(
        "| resolution | voxels | bricks | layers | optimize (ms) | cell updates | updates/s |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|");
    for r in [32, 64, 128] {
        let mut times = Vec::new();
        let mut row = None;
        for _ in 0..3 {
            let mut app = headless_app(PipelineRequest {
                input: bunny.to_path_buf(),
                settings: settings(r),
            });
            run_to_end(&mut app, |_| {}).expect("runs");
            let world = app.world_mut();
            let t = world.resource::<RunTimes>().0.get("optimize").unwrap();
            let clock = world.resource::<CaClock>().clone();
            let voxels = world
                .resource::<VoxelData>()
                .preprocessed
                .as_ref()
                .unwrap()
                .hollow
                .count();
            let bricks = layout_of(world).bricks.len();
            times.push(t);
            row = Some((voxels, bricks, clock.layers, clock.cell_updates));
        }
        let (voxels, bricks, layers, updates) = row.unwrap();
        let t = median(times);
        println!(
            "| {r} | {voxels} | {bricks} | {layers} | {:.0} | {updates} | {:.2e} |",
            t * 1e3,
            updates as f64 / t
        );
    }
}

fn pressure_table() {
    println!("\n## Pressure test (the seed's Table 5.1), seed 1, no refinement\n");
    println!("| block | bricks | iterations | components (ours) | components (seed) |");
    println!("|---|---|---:|---:|---:|");
    let seed_counts = [9, 6, 1, 2, 4, 8, 1, 1];
    let mut i = 0;
    for block in ["6x2x6", "6x3x6"] {
        for bricks in [&["1x1", "1x2"][..], &["1x1", "1x2", "2x2"][..]] {
            for iterations in [98, 198] {
                let mut s = Settings::embedded_default();
                let labels: Vec<String> = bricks.iter().map(|b| b.to_string()).collect();
                s.library = s.library.restricted_to(&labels);
                s.config.optimizer.max_iterations = iterations;
                let input = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                    .join(format!("assets/models/block-{block}.vox"));
                let mut app = headless_app(PipelineRequest { input, settings: s });
                run_to_end(&mut app, |_| {}).expect("runs");
                let layout = layout_of(app.world_mut());
                let n = brick_components(&layout).count();
                println!(
                    "| {block} | {} | {iterations} | {n} | {} |",
                    bricks.join(", "),
                    seed_counts[i]
                );
                i += 1;
            }
        }
    }
}

/// The seed's Table 4.5: 20 runs with 20 seeds per model, how many end
/// disconnected before and after refinement, and how many runs refinement
/// improved. Cubic voxels at resolution 16, near the seed's 15×15×12 bunny.
fn connectivity_table(models: &Path) {
    println!(
        "\n## Connectivity over 20 seeds (the seed's Table 4.5), resolution 16, cubic voxels\n"
    );
    println!(
        "| model | disconnected without refinement | disconnected with refinement | runs improved | seed's numbers |"
    );
    println!("|---|---:|---:|---:|---|");
    let own = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/models"));
    let cases = [
        (own.join("heart.obj"), "Heart 5 / 0 / 5"),
        (own.join("stick-figure.obj"), "Child 20 / 7 / 20"),
        (own.join("sphere.obj"), "—"),
        (models.join("stanford-bunny.obj"), "Bunny 20 / 14 / 20"),
        (models.join("spot.obj"), "—"),
        (models.join("teapot.obj"), "—"),
    ];
    for (path, seed_numbers) in cases {
        if !path.exists() {
            continue;
        }
        let (mut before, mut after, mut improved) = (0, 0, 0);
        for seed in 1..=20 {
            let mut s = settings(16);
            s.config.grid.voxel_aspect = legolizer::config::VoxelAspect::Cube;
            s.config.optimizer.seed = seed;
            let mut app = headless_app(PipelineRequest {
                input: path.clone(),
                settings: s,
            });
            run_to_end(&mut app, |_| {}).expect("runs");
            let world = app.world_mut();
            let b = world
                .resource::<legolizer::refine::RefineReport>()
                .components_before;
            let a = brick_components(&layout_of(world)).count();
            before += (b > 1) as u32;
            after += (a > 1) as u32;
            improved += (a < b) as u32;
        }
        let name = path.file_stem().unwrap().to_string_lossy();
        println!("| {name} | {before} | {after} | {improved} | {seed_numbers} |");
    }
}

fn main() {
    let models = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .map_or_else(
            || PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/models")),
            PathBuf::from,
        );
    let bunny = models.join("stanford-bunny.obj");
    println!(
        "# Legolizer benchmarks\n\nmachine: {} cores",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    if bunny.exists() {
        voxelize_table(&bunny);
        optimize_table(&bunny);
    } else {
        println!("\n({} not found: bunny rows skipped)", bunny.display());
    }
    pressure_table();
    connectivity_table(&models);
}
