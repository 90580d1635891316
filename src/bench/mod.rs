//! `legolizer bench`: the seed's evaluation with our numbers beside its,
//! speed and scaling, as Markdown, JSON and a plot.

mod buildability;
mod error;
mod measure;
mod memory;
mod plot;
mod vertical;

pub use error::BenchError;
pub use measure::{Run, measure};

use crate::config::{Settings, VoxelAspect};
use serde_json::json;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// What to run.
#[derive(Debug, Clone)]
pub struct BenchOptions {
    /// Folders whose `.obj` meshes join the suite.
    pub model_dirs: Vec<PathBuf>,
    pub resolutions: Vec<u32>,
    pub scaling: Vec<u32>,
    pub seeds: u64,
    /// CI's smoke run: the smallest size, two seeds, no scaling.
    pub quick: bool,
    pub command_line: String,
}

/// The suite's results.
pub struct BenchReport {
    pub markdown: String,
    pub json: serde_json::Value,
    pub plot_svg: Option<String>,
}

fn sample_models() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    [
        "heart.obj",
        "stick-figure.obj",
        "sphere.obj",
        "block-6x2x6.vox",
        "block-6x3x6.vox",
    ]
    .iter()
    .map(|m| dir.join(m))
    .collect()
}

fn meshes_in(dirs: &[PathBuf]) -> Vec<PathBuf> {
    files_in(dirs, &["obj"])
}

/// The mesh formats, by extension.
const MESH_FILES: [&str; 5] = ["obj", "stl", "ply", "gltf", "glb"];

/// The voxel formats, by extension; with `MESH_FILES`, what `input`
/// reads.
const VOXEL_FILES: [&str; 2] = ["vox", "binvox"];

/// One row of a table of what a user gets: a model at a resolution.
struct SuiteRun {
    model: PathBuf,
    resolution: u32,
    /// A voxel model, whose grid is its own: one row, at the first
    /// resolution.
    voxels: bool,
}

impl SuiteRun {
    /// The resolution column: a dash for a voxel model.
    fn res(&self) -> String {
        if self.voxels {
            "—".to_string()
        } else {
            self.resolution.to_string()
        }
    }
}

/// What the tables of what a user gets build: the samples, then every
/// mesh and voxel model of `dirs`, each mesh at every one of `resolutions`.
fn suite_runs(samples: &[PathBuf], dirs: &[PathBuf], resolutions: &[u32]) -> Vec<SuiteRun> {
    let mut models = samples.to_vec();
    models.extend(files_in(dirs, &[&MESH_FILES[..], &VOXEL_FILES].concat()));
    let mut runs = Vec::new();
    for model in models {
        let voxels = crate::voxel::io::VoxelFormat::from_path(&model).is_some();
        let sizes = if voxels {
            &resolutions[..1]
        } else {
            resolutions
        };
        for &resolution in sizes {
            runs.push(SuiteRun {
                model: model.clone(),
                resolution,
                voxels,
            });
        }
    }
    runs
}

/// The files in `dirs` whose extension is one of `extensions` (any case),
/// sorted.
fn files_in(dirs: &[PathBuf], extensions: &[&str]) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = dirs
        .iter()
        .filter_map(|d| std::fs::read_dir(d).ok())
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| has_extension(p, extensions))
        .collect();
    out.sort();
    out
}

/// Whether `path`'s extension is one of `extensions` (any case).
fn has_extension(path: &std::path::Path, extensions: &[&str]) -> bool {
    path.extension()
        .is_some_and(|e| extensions.iter().any(|x| e.eq_ignore_ascii_case(x)))
}

/// The default settings at `resolution` and `seed`, without the
/// stability stage: its program takes seconds where the rest takes
/// milliseconds, so the tables about the other stages leave it out, and
/// the suite's main table and the stability table measure it.
fn settings(resolution: u32, seed: u64) -> Settings {
    let mut s = with_stability(resolution, seed);
    s.config.stability.enabled = false;
    s
}

/// The default settings at `resolution` and `seed`, all stages on.
fn with_stability(resolution: u32, seed: u64) -> Settings {
    let mut s = Settings::embedded_default();
    s.config.grid.resolution = resolution;
    s.config.optimizer.seed = seed;
    s
}

/// The inventory of the seed's evaluation: two boxes of set 5623.
const SEED_INVENTORY: &str = "config/inventories/lego-5623x2.ron";

/// The default settings limited to the seed's inventory, for the tables
/// that reproduce the seed's.
fn seed_settings(resolution: u32, seed: u64) -> Result<Settings, BenchError> {
    let mut s = settings(resolution, seed);
    s.use_inventory(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(SEED_INVENTORY))?;
    Ok(s)
}

/// The coloured samples `make-samples` writes.
fn colored_models() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    [
        "heart-red.obj",
        "figure.obj",
        "color-cube.obj",
        "rainbow-sphere.obj",
        "head.obj",
        "toadstool.vox",
    ]
    .iter()
    .map(|m| dir.join(m))
    .collect()
}

fn ms(t: f64) -> String {
    if t < 10.0 {
        format!("{:.1}", t * 1e3)
    } else {
        format!("{:.0}", t * 1e3)
    }
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} cores")
}

fn today() -> String {
    std::process::Command::new("date")
        .args(["-u", "+%Y-%m-%d %H:%M UTC"])
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default()
}

pub fn run(options: &BenchOptions) -> Result<BenchReport, BenchError> {
    let mut md = String::new();
    let mut runs_json = Vec::new();
    let mut runs = Vec::new();
    let _ = writeln!(md, "# Legolizer benchmarks\n");
    let _ = writeln!(
        md,
        "- machine: {}\n- date: {}\n- command: `{}`",
        machine(),
        today(),
        options.command_line
    );
    let _ = writeln!(
        md,
        "- release build; times are wall clock for one run (the fastest of three for the scaling curve up to 64); peak memory is the process's high-water mark for that run.\n"
    );

    // The suite: every model at every resolution.
    let mut models = sample_models();
    models.extend(meshes_in(&options.model_dirs));
    let resolutions: Vec<u32> = if options.quick {
        vec![*options.resolutions.iter().min().unwrap_or(&16)]
    } else {
        options.resolutions.clone()
    };
    let _ = writeln!(md, "## Every model, seed 1\n");
    let _ = writeln!(
        md,
        "| model | res | grid | voxels | bricks | voxels/brick | components | weak points | missing bricks | load | voxelize | preprocess | optimize | refine | connect | stability | order | total (ms) | peak MiB |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for model in &models {
        let is_block = model.extension().is_some_and(|e| e == "vox");
        for &r in &resolutions {
            if is_block && r != resolutions[0] {
                continue; // voxel input ignores the resolution
            }
            let run = measure(model, &with_stability(r, 1))?;
            let g = run.grid;
            let _ = writeln!(
                md,
                "| {} | {} | {}x{}x{} | {} | {} | {:.2} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                run.model,
                if is_block {
                    "—".to_string()
                } else {
                    r.to_string()
                },
                g[0],
                g[1],
                g[2],
                run.voxels,
                run.bricks,
                run.voxels as f64 / run.bricks.max(1) as f64,
                run.components,
                run.weak_points,
                run.missing_bricks,
                ms(run.stage("load")),
                ms(run.stage("voxelize")),
                ms(run.stage("preprocess")),
                ms(run.stage("optimize")),
                ms(run.stage("refine")),
                ms(run.stage("connect")),
                ms(run.stage("stability")),
                ms(run.stage("order")),
                ms(run.total_seconds),
                run.peak_mib.map_or("—".into(), |m| format!("{m:.0}")),
            );
            runs_json.push(serde_json::to_value(&run).expect("run serializes"));
            runs.push(run);
        }
    }

    let seeds = if options.quick { 2 } else { options.seeds };
    let connectivity = connectivity_table(&mut md, &models, seeds)?;
    let one_piece = one_piece_table(&mut md, &models, seeds, options.quick)?;
    let pressure = pressure_table(&mut md, seeds)?;
    let color = color_table(&mut md, seeds, options.quick)?;
    let fidelity = fidelity_table(
        &mut md,
        &[sample_models(), files_in(&options.model_dirs, &MESH_FILES)].concat(),
        options.quick,
    )?;
    let formats = formats_table(&mut md, &options.model_dirs)?;
    let instructions = instructions_table(&mut md, &models, options.quick)?;
    let stability = stability_table(&mut md, &runs)?;
    let buildability = buildability::buildability_table(
        &mut md,
        &sample_models(),
        &options.model_dirs,
        options.quick,
    )?;
    let vertical = vertical::vertical_table(
        &mut md,
        &sample_models(),
        &options.model_dirs,
        options.quick,
    )?;
    if !options.quick {
        seed_tables(&mut md, &options.model_dirs)?;
    }
    let (scaling, plot_svg) = if options.quick {
        (json!(null), None)
    } else {
        scaling_section(&mut md, &options.model_dirs, &options.scaling)?
    };
    let json = json!({
        "machine": machine(),
        "date": today(),
        "command": options.command_line,
        "runs": runs_json,
        "connectivity": connectivity,
        "one_piece": one_piece,
        "pressure": pressure,
        "color": color,
        "fidelity": fidelity,
        "formats": formats,
        "instructions": instructions,
        "stability": stability,
        "buildability": buildability,
        "vertical": vertical,
        "scaling": scaling,
    });
    Ok(BenchReport {
        markdown: md,
        json,
        plot_svg,
    })
}

/// The seed's Table 4.5, extended: N seeds per model at resolution 16 with
/// cubic voxels (near the seed's 15×15×12 bunny).
fn connectivity_table(
    md: &mut String,
    models: &[PathBuf],
    seeds: u64,
) -> Result<serde_json::Value, BenchError> {
    let _ = writeln!(
        md,
        "\n## Connectivity over {seeds} seeds (the seed's Table 4.5), resolution 16, cubic voxels, inventory `{SEED_INVENTORY}`\n"
    );
    let _ = writeln!(
        md,
        "Runs that end in more than one piece after the automaton alone, after the seed's refinement, and after our connect stage; weak points are the mean number of articulation bricks (bricks whose loss splits the sculpture) after the seed's refinement and after the connect stage.\n"
    );
    let _ = writeln!(
        md,
        "| model | disconnected: automaton | + seed's refinement | + connect | runs refinement improved | mean weak points: seed's passes | + connect | seed's numbers (automaton / refinement / improved) |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|---|");
    let seed_numbers = |name: &str| match name {
        "heart" => "Heart 5 / 0 / 5",
        "stanford-bunny" => "Bunny 20 / 14 / 20",
        "stick-figure" => "Child 20 / 7 / 20 (a humanoid)",
        _ => "—",
    };
    let mut out = Vec::new();
    for model in models.iter().filter(|m| has_extension(m, &["obj"])) {
        let (mut a, mut b, mut c, mut improved, mut weak) = (0, 0, 0, 0, 0usize);
        let mut weak_before = 0usize;
        let mut name = String::new();
        for seed in 1..=seeds {
            let mut s = seed_settings(16, seed)?;
            s.config.grid.voxel_aspect = VoxelAspect::Cube;
            let run = measure(model, &s)?;
            a += (run.components_after_optimize > 1) as u32;
            b += (run.components_after_refine > 1) as u32;
            c += (run.components > 1) as u32;
            improved += (run.components_after_refine < run.components_after_optimize) as u32;
            weak += run.weak_points;
            weak_before += run.weak_points_before;
            name = run.model;
        }
        let mean_weak = weak as f64 / seeds as f64;
        let mean_before = weak_before as f64 / seeds as f64;
        let _ = writeln!(
            md,
            "| {name} | {a} | {b} | {c} | {improved} | {mean_before:.1} | {mean_weak:.1} | {} |",
            seed_numbers(&name)
        );
        out.push(json!({"model": name, "seeds": seeds, "automaton": a, "refinement": b, "connect": c, "improved": improved, "mean_weak_points_before": mean_before, "mean_weak_points": mean_weak}));
    }
    Ok(json!(out))
}

/// Issue 7's target: one piece on every seed at resolutions 16, 32 and 64
/// with the default config, unless a proof shows no layout can be one.
fn one_piece_table(
    md: &mut String,
    models: &[PathBuf],
    seeds: u64,
    quick: bool,
) -> Result<serde_json::Value, BenchError> {
    let resolutions: &[u32] = if quick { &[16] } else { &[16, 32, 64] };
    let _ = writeln!(
        md,
        "\n## One piece over {seeds} seeds, default config\n\nRuns that end in one piece; runs whose voxels are proven unconnectable (the report names where); the mean number of weak points (bricks whose loss splits the sculpture) after the seed's passes alone and after the connect stage; mean optimize and connect times.\n"
    );
    let _ = writeln!(
        md,
        "| model | res | one piece | proven impossible | neither | weak points: seed's passes | weak points: + connect | optimize (ms) | connect (ms) |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut out = Vec::new();
    for model in models.iter().filter(|m| has_extension(m, &["obj"])) {
        for &r in resolutions {
            let (mut one, mut proven, mut optimize, mut connect) = (0, 0, 0.0, 0.0);
            let (mut weak_before, mut weak) = (0.0, 0.0);
            let mut name = String::new();
            for seed in 1..=seeds {
                let run = measure(model, &settings(r, seed))?;
                one += (run.components == 1) as u32;
                proven += (run.components > 1 && run.obstacles > 0) as u32;
                optimize += run.stage("optimize") / seeds as f64;
                weak_before += run.weak_points_before as f64 / seeds as f64;
                weak += run.weak_points as f64 / seeds as f64;
                connect += run.stage("connect") / seeds as f64;
                name = run.model;
            }
            let neither = seeds as u32 - one - proven;
            let _ = writeln!(
                md,
                "| {name} | {r} | {one} | {proven} | {neither} | {weak_before:.1} | {weak:.1} | {} | {} |",
                ms(optimize),
                ms(connect)
            );
            out.push(json!({"model": name, "resolution": r, "seeds": seeds, "one_piece": one, "proven_impossible": proven, "weak_points_before": weak_before, "weak_points": weak, "optimize_s": optimize, "connect_s": connect}));
        }
    }
    Ok(json!(out))
}

/// One model (the bunny when the model folders have it, else the heart) in
/// every mesh format: load time, and the voxels, which must agree.
fn formats_table(md: &mut String, dirs: &[PathBuf]) -> Result<serde_json::Value, BenchError> {
    use crate::mesh;
    let source = meshes_in(dirs)
        .into_iter()
        .find(|p| p.file_stem().is_some_and(|s| s == "stanford-bunny"))
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/models/heart.obj")
        });
    let name = source
        .file_stem()
        .map_or("?".into(), |s| s.to_string_lossy().to_string());
    let m = mesh::load_obj(&source, None, mesh::References::Anywhere)?;
    let dir = std::env::temp_dir().join(format!("legolizer-bench-formats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(BenchError::scratch(&dir))?;
    let files: [(&str, Vec<u8>); 7] = [
        (
            "obj",
            std::fs::read(&source).map_err(BenchError::scratch(&source))?,
        ),
        ("stl (binary)", mesh::binary_stl(&m)),
        ("stl (ascii)", mesh::ascii_stl(&m).into_bytes()),
        ("ply (binary)", mesh::binary_ply(&m)),
        ("ply (ascii)", mesh::ascii_ply(&m, None).into_bytes()),
        (
            "gltf",
            mesh::gltf_json(&m, Some("model.bin"), [1.0; 4], None).into_bytes(),
        ),
        ("glb", mesh::glb(&m)),
    ];
    let buffer = dir.join("model.bin");
    std::fs::write(&buffer, mesh::gltf_buffer(&m)).map_err(BenchError::scratch(&buffer))?;
    let _ = writeln!(
        md,
        "\n## Formats: {name} ({} triangles) in every mesh format, resolution 32\n\nLoad is the median of 5 reads; the voxels must be the same in every format (`--up y` for all).\n",
        m.triangles.len()
    );
    let _ = writeln!(
        md,
        "| format | file (KiB) | load (ms) | voxels | same as OBJ |\n|---|---:|---:|---:|---|"
    );
    let mut out = Vec::new();
    let mut reference = None;
    for (label, bytes) in files {
        let ext = label.split(' ').next().unwrap_or(label);
        let path = dir.join(format!("model.{ext}"));
        std::fs::write(&path, &bytes).map_err(BenchError::scratch(&path))?;
        let mut s = settings(32, 1);
        s.config.grid.up = crate::config::UpAxis::Y;
        let mut loads = Vec::new();
        for _ in 0..5 {
            let start = std::time::Instant::now();
            crate::input::load(&path, crate::input::LoadOptions::of(&s))?;
            loads.push(start.elapsed().as_secs_f64());
        }
        loads.sort_by(f64::total_cmp);
        let prepared = crate::prepare::prepare(&path, &s)?;
        let solid = prepared.voxelized.solid;
        let same = match &reference {
            None => {
                reference = Some(solid.clone());
                true
            }
            Some(r) => *r == solid,
        };
        let _ = writeln!(
            md,
            "| {label} | {} | {} | {} | {} |",
            bytes.len() / 1024,
            ms(loads[2]),
            solid.count(),
            if same { "yes" } else { "NO" }
        );
        out.push(json!({"format": label, "bytes": bytes.len(), "load_s": loads[2], "voxels": solid.count(), "same": same}));
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(json!({"model": name, "rows": out}))
}

/// Issue 14's table: the build order's steps and the booklet, per model at
/// resolution 32 (16 when quick), seed 1.
fn instructions_table(
    md: &mut String,
    models: &[PathBuf],
    quick: bool,
) -> Result<serde_json::Value, BenchError> {
    use crate::instruct::BuildPlan;
    use crate::instruct::booklet::{make_booklet, to_html};
    use crate::pipeline::{PipelineRequest, headless_app, run_to_end};
    let resolution = if quick { 16 } else { 32 };
    let _ = writeln!(
        md,
        "\n## Building instructions, resolution {resolution}, seed 1, {} bricks a step\n\nSteps and their bricks (median, fewest–most); subassemblies built apart and attached in one step; bricks placed under a brick already there, and how many of those have no brick beneath them at all (nothing else could hold them; an order without them does not exist). Booklet: drawing its pictures and writing the HTML. Targets: the bunny at 32 in under 10 s with a median of at least 4.\n",
        Settings::embedded_default().config.instruct.bricks_per_step
    );
    let _ = writeln!(
        md,
        "| model | bricks | steps | bricks/step | subassemblies | placed below | with nothing beneath | booklet (s) | booklet (MiB) |\n|---|---:|---:|---|---:|---:|---:|---:|---:|"
    );
    let mut out = Vec::new();
    for model in models {
        let name = model
            .file_stem()
            .map_or("?".into(), |s| s.to_string_lossy().to_string());
        let s = settings(resolution, 1);
        let mut app = headless_app(PipelineRequest {
            input: model.clone(),
            settings: s.clone(),
        });
        run_to_end(&mut app, |_| {}).map_err(|source| BenchError::Run {
            model: model.clone(),
            source,
        })?;
        let plan = app.world().resource::<BuildPlan>().clone();
        let start = std::time::Instant::now();
        let booklet = make_booklet(
            &plan,
            &s.library,
            &s.full_palette,
            s.config.instruct.default_color,
            &name,
        )
        .map_err(|source| BenchError::Booklet {
            model: model.clone(),
            source,
        })?;
        let html = to_html(&booklet);
        let seconds = start.elapsed().as_secs_f64();
        let layout = &plan.layout;
        let index = layout.index();
        let unsupported: Vec<[i32; 3]> = plan
            .order
            .placed_below
            .iter()
            .map(|&i| &layout.bricks[i])
            .filter(|b| {
                b.footprint_at(b.pos.y - 1)
                    .all(|c| crate::brick::BrickGrid::key_at(&index, c).is_none())
            })
            .map(|b| b.pos.to_array())
            .collect();
        let sizes = plan.order.step_sizes();
        let _ = writeln!(
            md,
            "| {name} | {} | {} | {} ({}–{}) | {} | {} | {} | {seconds:.2} | {:.1} |",
            layout.bricks.len(),
            sizes.steps,
            sizes.median,
            sizes.min,
            sizes.max,
            plan.order.subassemblies(),
            plan.order.placed_below.len(),
            unsupported.len(),
            html.len() as f64 / (1 << 20) as f64
        );
        out.push(json!({"model": name, "resolution": resolution, "bricks": layout.bricks.len(), "steps": sizes, "subassemblies": plan.order.subassemblies(), "placed_below": plan.order.placed_below.len(), "with_nothing_beneath": unsupported, "booklet_s": seconds, "booklet_bytes": html.len()}));
    }
    Ok(json!(out))
}

/// Issue 13's table, from the suite's runs (every stage on): whether each
/// model stands on a table, the largest share of a contact point's clutch
/// before and after repair, the repairs and the stage's time; and
/// `analyze` alone on the finished layout.
fn stability_table(md: &mut String, runs: &[Run]) -> Result<serde_json::Value, BenchError> {
    use crate::stability::{Exactness, analyze, bodies_of};
    let s = Settings::embedded_default();
    let _ = writeln!(
        md,
        "\n## Stability on a table, seed 1\n\nThe suite's runs above. Largest share of a contact point's clutch (StableLego's force model, docs/stability.md) on the layout the connect stage hands over and after the stage's repairs (—: no part can be held; \"at most\": a certificate's bound); stands after (not analysed: more than {} bricks); repairs kept; the stage's time (analysis and repairs); `analyze` alone on the final layout: the certificate's bound and its time, and `analyze --exact`'s optimum and its time. Targets: `analyze` of the bunny at 64 under 0.5 s, every model at 128 under 5 s.\n",
        s.config.stability.max_bricks
    );
    let _ = writeln!(
        md,
        "| model | res | bricks | share before | share after | stands | repairs | stage (s) | bound | analyze (s) | optimum | exact (s) |\n|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|"
    );
    let share = |u: Option<f64>| u.map_or("—".to_string(), |u| format!("{:.0}%", u * 100.0));
    let mut out = Vec::new();
    for run in runs {
        // Layouts the stage did not analyse are not timed alone either.
        let alone = |exactness: Exactness| -> Result<Option<Alone>, BenchError> {
            if run.stands.is_none() {
                return Ok(None);
            }
            let start = std::time::Instant::now();
            let bodies = bodies_of(&run.layout, &s.library, &s.physics);
            let a = analyze(&bodies, s.config.stability.support, &s.physics, exactness).map_err(
                |source| BenchError::Solver {
                    model: run.model.clone().into(),
                    source,
                },
            )?;
            Ok(Some(Alone {
                share: a.max_utilisation,
                exactness: a.exactness,
                seconds: start.elapsed().as_secs_f64(),
            }))
        };
        let bound = alone(Exactness::Bound)?;
        let optimum = alone(Exactness::Optimum)?;
        let cells = |r: &Option<Alone>| match r {
            None => ("—".to_string(), "—".to_string()),
            Some(a) => (
                a.share.map_or("—".to_string(), |u| a.exactness.percent(u)),
                format!("{:.2}", a.seconds),
            ),
        };
        let (bound_share, bound_s) = cells(&bound);
        let (optimum_share, optimum_s) = cells(&optimum);
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {bound_share} | {bound_s} | {optimum_share} | {optimum_s} |",
            run.model,
            run.resolution,
            run.bricks,
            share(run.utilisation_before),
            share(run.utilisation),
            run.stands
                .map_or("not analysed", |s| if s { "yes" } else { "no" }),
            run.repairs,
            run.stage("stability"),
        );
        out.push(json!({"model": run.model, "resolution": run.resolution, "bricks": run.bricks, "utilisation_before": run.utilisation_before, "utilisation": run.utilisation, "stands": run.stands, "repairs": run.repairs, "stage_s": run.stage("stability"), "bound": bound.as_ref().and_then(|a| a.share), "analyze_s": bound.as_ref().map(|a| a.seconds), "optimum": optimum.as_ref().and_then(|a| a.share), "exact_s": optimum.as_ref().map(|a| a.seconds)}));
    }
    Ok(json!(out))
}

/// `analyze` alone on a run's final layout.
struct Alone {
    share: Option<f64>,
    exactness: crate::stability::Exactness,
    seconds: f64,
}

/// Issue 12's table: how each voxelization method keeps each mesh's shape.
fn fidelity_table(
    md: &mut String,
    models: &[PathBuf],
    quick: bool,
) -> Result<serde_json::Value, BenchError> {
    use crate::config::VoxelMethod;
    use crate::paint::SurfaceSource;
    use crate::voxel::fidelity::{feet, shape_fidelity};
    use crate::voxel::lost_features::feature_fidelity;
    let resolutions: &[u32] = if quick { &[16] } else { &[16, 32, 64] };
    let _ = writeln!(
        md,
        "\n## Shape fidelity per voxelization method\n\nSurface kept: points sampled uniformly on the triangles (20,000, fixed seed) with a solid voxel within one voxel. Excess: solid voxels whose centre lies outside the mesh and more than one voxel from it. IoU: against each voxel's share of 4 × 4 × 4 sub-samples inside the mesh. Feet: separate footprints in the lowest layer, and that layer's number. Thin points: surface points where the model is less than two voxels thick along its normal; thin kept: the share of them with a voxel within half a voxel. Lost: features lost (`voxel/lost_features.rs`), each a part of the mesh none of whose points touches a voxel, or a group of surface points farther than a voxel from every voxel, a stud long or more. Hausdorff: the largest distance from a surface point to a voxel, in mm of the built model. Faces inside the solid count for none of these. All on the cleaned solid the sculpture is built from. Targets for the default (`Hybrid`): surface kept ≥ 0.995, excess ≤ 2%.\n"
    );
    let _ = writeln!(
        md,
        "| model | res | method | voxels | surface kept | excess | IoU | thin points | thin kept | lost | Hausdorff (mm) | feet | lowest layer | voxelize (ms) |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let methods = [
        VoxelMethod::Ray,
        VoxelMethod::Box,
        VoxelMethod::SeedHybrid,
        VoxelMethod::Hybrid,
    ];
    let mut out = Vec::new();
    for model in models.iter().filter(|m| has_extension(m, &MESH_FILES)) {
        let name = model
            .file_stem()
            .map_or("?".into(), |s| s.to_string_lossy().to_string());
        for &r in resolutions {
            for method in methods {
                let mut s = settings(r, 1);
                s.config.voxelize.method = method;
                let input = crate::input::load(model, crate::input::LoadOptions::of(&s))?;
                let start = std::time::Instant::now();
                let up = crate::prepare::orient::first_up(&input, &s);
                let (mut voxelized, _, source) =
                    crate::prepare::voxelize_input(model, input, &s, up)?;
                let seconds = start.elapsed().as_secs_f64();
                let pre = crate::prepare::preprocess_grounded(&mut voxelized, &s);
                let SurfaceSource::Mesh(mesh) = source else {
                    continue;
                };
                let f = shape_fidelity(&mesh, &voxelized.spec, &pre.clean);
                let per_layer = s.library.plates_per_layer();
                let features = feature_fidelity(&mesh, &voxelized.spec, &pre.clean, per_layer);
                let (n_feet, lowest) = feet(&pre.clean);
                let _ = writeln!(
                    md,
                    "| {name} | {r} | {method:?} | {} | {:.4} | {:.2}% | {:.3} | {} | {:.3} | {} | {:.0} | {n_feet} | {} | {} |",
                    pre.clean.count(),
                    f.surface_kept,
                    f.excess * 100.0,
                    f.iou,
                    features.thin_samples,
                    features.thin_kept,
                    features.lost.len(),
                    features.hausdorff_mm,
                    lowest.map_or("—".into(), |l| l.to_string()),
                    ms(seconds)
                );
                out.push(json!({"model": name, "resolution": r, "method": format!("{method:?}"), "voxels": pre.clean.count(), "fidelity": f, "features": features, "feet": n_feet, "lowest_layer": lowest, "voxelize_s": seconds}));
            }
        }
    }
    Ok(json!(out))
}

/// Issue 11's targets: the coloured samples with colour on and off.
fn color_table(md: &mut String, seeds: u64, quick: bool) -> Result<serde_json::Value, BenchError> {
    let resolution = if quick { 16 } else { 32 };
    let _ = writeln!(
        md,
        "\n## Colour: the coloured samples with colour on and off, resolution {resolution}, {seeds} seeds\n\nBricks and time are seed 1's. ΔE is the mean CIEDE2000 from the model's colour to the brick's over the painted voxels of the finished sculpture, beside what matching each voxel to its nearest palette colour alone gives (the target: at most 3 above it). One piece counts the seeds that end in one piece.\n"
    );
    let _ = writeln!(
        md,
        "| model | painted voxels | colours | bricks: colour | bricks: none | one piece: colour | one piece: none | ΔE | ΔE nearest only | ΔE dithered | total ms: colour | total ms: none | time added |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let mut out = Vec::new();
    for model in colored_models() {
        let measure_with = |seed: u64, source: crate::config::ColorSource, dither: bool| {
            let mut s = settings(resolution, seed);
            s.config.color.source = source;
            s.config.color.dither = dither;
            measure(&model, &s)
        };
        use crate::config::ColorSource::{Auto, None as NoColor};
        let on = measure_with(1, Auto, false)?;
        let off = measure_with(1, NoColor, false)?;
        let dithered = measure_with(1, Auto, true)?;
        let (mut one_on, mut one_off) = ((on.components == 1) as u32, (off.components == 1) as u32);
        for seed in 2..=seeds {
            one_on += (measure_with(seed, Auto, false)?.components == 1) as u32;
            one_off += (measure_with(seed, NoColor, false)?.components == 1) as u32;
        }
        let added = on.total_seconds / off.total_seconds.max(1e-9) - 1.0;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {one_on} | {one_off} | {:.2} | {:.2} | {:.2} | {} | {} | {:+.0}% |",
            on.model,
            on.painted,
            on.colors_used,
            on.bricks,
            off.bricks,
            on.delta_e,
            on.nearest_delta_e,
            dithered.delta_e,
            ms(on.total_seconds),
            ms(off.total_seconds),
            added * 100.0
        );
        out.push(json!({
            "model": on.model, "resolution": resolution, "seeds": seeds,
            "painted": on.painted, "colors": on.colors_used,
            "bricks_color": on.bricks, "bricks_none": off.bricks,
            "one_piece_color": one_on, "one_piece_none": one_off,
            "delta_e": on.delta_e, "delta_e_nearest": on.nearest_delta_e, "delta_e_dithered": dithered.delta_e,
            "seconds_color": on.total_seconds, "seconds_none": off.total_seconds,
        }));
    }
    Ok(json!(out))
}

/// The seed's Table 5.1.
fn pressure_table(md: &mut String, seeds: u64) -> Result<serde_json::Value, BenchError> {
    let _ = writeln!(
        md,
        "\n## Pressure test (the seed's Table 5.1), inventory `{SEED_INVENTORY}`\n"
    );
    let _ = writeln!(
        md,
        "| block | bricks | iterations | components, seed 1: automaton (ours) | seed's automaton | after refinement and connect | one piece over {seeds} seeds |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|");
    let seed_counts = [9, 6, 1, 2, 4, 8, 1, 1];
    let mut out = Vec::new();
    let mut i = 0;
    for block in ["6x2x6", "6x3x6"] {
        for bricks in [&["1x1", "1x2"][..], &["1x1", "1x2", "2x2"][..]] {
            for iterations in [98, 198] {
                let mut s = seed_settings(16, 1)?;
                let labels: Vec<String> = bricks.iter().map(|b| b.to_string()).collect();
                s.library = s.library.restricted_to(&labels);
                s.config.optimizer.max_iterations = iterations;
                let input = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                    .join(format!("assets/models/block-{block}.vox"));
                let run = measure(&input, &s)?;
                let mut one = (run.components == 1) as u32;
                for seed in 2..=seeds {
                    s.config.optimizer.seed = seed;
                    one += (measure(&input, &s)?.components == 1) as u32;
                }
                let _ = writeln!(
                    md,
                    "| {block} | {} | {iterations} | {} | {} | {} | {one} |",
                    bricks.join(", "),
                    run.components_after_optimize,
                    seed_counts[i],
                    run.components
                );
                out.push(json!({"block": block, "bricks": bricks, "iterations": iterations, "automaton": run.components_after_optimize, "seed": seed_counts[i], "final": run.components, "seeds": seeds, "one_piece": one}));
                i += 1;
            }
        }
    }
    Ok(json!(out))
}

/// Tables 4.2–4.4 and the seed's runtimes, at the seed's resolutions.
fn seed_tables(md: &mut String, dirs: &[PathBuf]) -> Result<(), BenchError> {
    let Some(bunny) = meshes_in(dirs)
        .into_iter()
        .find(|p| p.file_stem().is_some_and(|s| s == "stanford-bunny"))
    else {
        return Ok(());
    };
    let mut s = seed_settings(15, 1)?;
    s.config.grid.voxel_aspect = VoxelAspect::Cube;
    let run = measure(&bunny, &s)?;
    let _ = writeln!(
        md,
        "\n## Bunny at the seed's resolution (Table 4.4), cubic voxels, resolution 15, seed 1, inventory `{SEED_INVENTORY}`\n"
    );
    let g = run.grid;
    let _ = writeln!(
        md,
        "Grid {}x{}x{} (the seed: 15x15x12), {} bricks, total {:.0} ms (the seed: 2 s).\n",
        g[0],
        g[1],
        g[2],
        run.bricks,
        run.total_seconds * 1e3
    );
    let seed_counts: [(&str, u32); 11] = [
        ("1x1", 42),
        ("1x2", 108),
        ("1x3", 0),
        ("1x4", 0),
        ("1x6", 0),
        ("1x8", 0),
        ("2x2", 38),
        ("2x3", 17),
        ("2x4", 12),
        ("2x6", 0),
        ("2x8", 0),
    ];
    let _ = writeln!(md, "| type | ours | seed |\n|---|---:|---:|");
    for t in &run.stats.per_type {
        let seed = seed_counts
            .iter()
            .find(|(l, _)| *l == t.label)
            .map_or("—".into(), |(_, n)| n.to_string());
        let _ = writeln!(md, "| {} | {} | {seed} |", t.label, t.used);
    }
    let w = s.config.optimizer.weights;
    let _ = writeln!(md, "\n| energy term | ours | seed |\n|---|---:|---:|");
    // The seed's Table 4.4 costs, in Definition 6's order.
    let seed_costs = [1519, -284, 0, -2201, -2400, -538];
    for ((name, n, weight), seed) in run.stats.energy.weighted(&w).into_iter().zip(seed_costs) {
        let _ = writeln!(md, "| E_{name} | {} | {seed} |", n as f64 * weight);
    }
    let _ = writeln!(md, "| total | {} | -3904 |", run.stats.total_energy);
    Ok(())
}

/// Runs of the scaling curve's small sizes, the fastest kept...
const FASTEST_OF: usize = 3;
/// ...up to this resolution (larger runs take seconds, and vary less).
const FASTEST_OF_UP_TO: u32 = 64;

/// Time against voxel count on the bunny.
fn scaling_section(
    md: &mut String,
    dirs: &[PathBuf],
    resolutions: &[u32],
) -> Result<(serde_json::Value, Option<String>), BenchError> {
    let Some(bunny) = meshes_in(dirs)
        .into_iter()
        .find(|p| p.file_stem().is_some_and(|s| s == "stanford-bunny"))
    else {
        let _ = writeln!(
            md,
            "\n(no stanford-bunny.obj in the model folders: no scaling section)"
        );
        return Ok((json!(null), None));
    };
    let _ = writeln!(
        md,
        "\n## Scaling: the Stanford bunny, full pipeline without the stability stage\n\nUp to resolution {FASTEST_OF_UP_TO}, the fastest of {FASTEST_OF} runs: a run of a third of a second moves by a fifth from run to run on a shared machine, and the fastest is the one least disturbed.\n"
    );
    let _ = writeln!(
        md,
        "| resolution | voxels | voxelize | optimize | cell updates/s | refine | connect | total (ms) | µs per voxel | peak MiB |"
    );
    let _ = writeln!(md, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut runs = Vec::new();
    for &r in resolutions {
        let mut run = measure(&bunny, &settings(r, 1))?;
        if r <= FASTEST_OF_UP_TO {
            for _ in 1..FASTEST_OF {
                let again = measure(&bunny, &settings(r, 1))?;
                if again.total_seconds < run.total_seconds {
                    run = again;
                }
            }
        }
        let _ = writeln!(
            md,
            "| {r} | {} | {} | {} | {:.2e} | {} | {} | {} | {:.1} | {} |",
            run.voxels,
            ms(run.stage("voxelize")),
            ms(run.stage("optimize")),
            run.cell_updates as f64 / run.stage("optimize").max(1e-9),
            ms(run.stage("refine")),
            ms(run.stage("connect")),
            ms(run.total_seconds),
            run.total_seconds * 1e6 / run.voxels.max(1) as f64,
            run.peak_mib.map_or("—".into(), |m| format!("{m:.0}"))
        );
        runs.push(run);
    }
    // The targets of the benchmark issue.
    let _ = writeln!(md, "\n### Targets\n");
    let target = |res: u32, limit: f64| {
        runs.iter().find(|r| r.resolution == res).map(|r| {
            let ok = r.total_seconds < limit;
            format!(
                "- bunny at {res}: {} ms, target under {} ms: {}",
                ms(r.total_seconds),
                limit * 1e3,
                if ok { "met" } else { "missed" }
            )
        })
    };
    for (res, limit) in [(16, 0.02), (64, 0.35), (128, 5.0), (256, 30.0)] {
        if let Some(line) = target(res, limit) {
            let _ = writeln!(md, "{line}");
        }
    }
    if let Some(r) = runs.iter().find(|r| r.resolution == 64) {
        let rate = r.cell_updates as f64 / r.stage("optimize").max(1e-9);
        let _ = writeln!(
            md,
            "- bunny at 64: {rate:.2e} cell updates per second, target at least 4.00e6: {}",
            if rate >= 4e6 { "met" } else { "missed" }
        );
    }
    if let Some(r) = runs.iter().find(|r| r.resolution == 256)
        && let Some(m) = r.peak_mib
    {
        let _ = writeln!(
            md,
            "- bunny at 256: peak memory {m:.0} MiB, target under 1024 MiB: {}",
            if m < 1024.0 { "met" } else { "missed" }
        );
    }
    if let (Some(a), Some(b)) = (
        runs.iter().find(|r| r.resolution == 64),
        runs.iter().find(|r| r.resolution == 256),
    ) {
        let per = |r: &Run| r.total_seconds / r.voxels as f64;
        let _ = writeln!(
            md,
            "- time per voxel from 64 to 256: {:.2}× ({}; linear or better is ≤ 1)",
            per(b) / per(a),
            if per(b) <= per(a) * 1.05 {
                "met"
            } else {
                "missed"
            }
        );
    }
    let colors = ["#222222", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"];
    let stage_series = |name: &str, color: &'static str, f: &dyn Fn(&Run) -> f64| plot::Series {
        name: name.into(),
        color,
        points: runs.iter().map(|r| (r.voxels as f64, f(r))).collect(),
    };
    let series = vec![
        stage_series("total", colors[0], &|r| r.total_seconds),
        stage_series("voxelize", colors[1], &|r| r.stage("voxelize")),
        stage_series("optimize", colors[2], &|r| r.stage("optimize")),
        stage_series("refine", colors[3], &|r| r.stage("refine")),
        stage_series("connect", colors[4], &|r| r.stage("connect")),
    ];
    let svg = plot::svg("Stanford bunny: time per stage against voxels", &series);
    let _ = writeln!(md, "\n![scaling](scaling.png)");
    let json = json!(runs.iter().map(|r| json!({"resolution": r.resolution, "voxels": r.voxels, "seconds": r.seconds, "total": r.total_seconds, "peak_mib": r.peak_mib})).collect::<Vec<_>>());
    Ok((json, Some(svg)))
}

/// Writes the report's files (atomically).
pub fn write(
    report: &BenchReport,
    markdown: &Path,
    json_path: Option<&Path>,
    plot_path: Option<&Path>,
) -> Result<Vec<PathBuf>, BenchError> {
    use crate::atomic_write::write_atomic;
    let mut written = vec![markdown.to_path_buf()];
    write_atomic(markdown, report.markdown.as_bytes())?;
    if let Some(p) = json_path {
        write_atomic(
            p,
            serde_json::to_string_pretty(&report.json)
                .expect("json")
                .as_bytes(),
        )?;
        written.push(p.to_path_buf());
    }
    if let (Some(p), Some(svg)) = (plot_path, &report.plot_svg) {
        write_atomic(p, &plot::png(svg).map_err(BenchError::Plot)?)?;
        written.push(p.to_path_buf());
        let svg_path = p.with_extension("svg");
        write_atomic(&svg_path, svg.as_bytes())?;
        written.push(svg_path);
    }
    Ok(written)
}
