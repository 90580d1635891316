//! The command line: `voxelize`, `build` and `check-config`.

use crate::atomic_write::write_atomic;
use crate::automaton::CaClock;
use crate::brick::{BrickColor, Layout};
use crate::config::{Settings, UpAxis, VoxelMethod};
use crate::layout_stats::{LayoutStats, layout_stats};
use crate::pipeline::{PipelineRequest, RunTimes, VoxelData, headless_app, layout_of, run_to_end};
use crate::prepare::{Prepared, prepare};
use crate::voxel::GridSpec;
use crate::voxel::io::{self, VoxelFormat, VoxelModel};
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "legolizer",
    version,
    about = "Turn a 3D mesh or voxel model into a buildable LEGO sculpture"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Voxelize a mesh (or repair a voxel model) and write one of its grids.
    Voxelize {
        /// A mesh (.obj) or voxel model (.vox, .binvox, .json).
        input: PathBuf,
        /// Output file: .json, .vox or .binvox.
        #[arg(short, long)]
        output: PathBuf,
        /// Which grid to write.
        #[arg(long, value_enum, default_value_t = VoxelStage::Hollow)]
        stage: VoxelStage,
        #[command(flatten)]
        overrides: Overrides,
    },
    /// Voxelize, then optimize the brick layout, and write it as JSON.
    Build {
        /// A mesh (.obj) or voxel model (.vox, .binvox, .json).
        input: PathBuf,
        /// The layout as JSON.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        overrides: Overrides,
    },
    /// Validate a config file and print the effective config.
    CheckConfig {
        /// A pipeline config such as config/default.ron.
        file: PathBuf,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VoxelStage {
    /// What the voxelizer produced before any repair.
    Raw,
    /// Solidified and repaired.
    Solid,
    /// Isolated components removed.
    Clean,
    /// Hollowed to the configured shell.
    Hollow,
}

/// Flags that override the config for the common knobs.
#[derive(Args, Debug, Clone, Default)]
pub struct Overrides {
    /// Pipeline config (RON); the built-in config/default.ron when omitted.
    #[arg(short, long)]
    pub config: Option<PathBuf>,
    /// Voxels along the longest axis.
    #[arg(short, long)]
    pub resolution: Option<u32>,
    /// Random seed of the optimizer.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Which axis of the input points up.
    #[arg(long, value_enum, ignore_case = true)]
    pub up: Option<UpAxis>,
    /// Voxelization method.
    #[arg(long, value_enum, ignore_case = true)]
    pub method: Option<VoxelMethod>,
}

impl Overrides {
    /// The config file (or the built-in one) with these flags applied.
    pub fn settings(&self) -> Result<Settings, String> {
        let mut settings = match &self.config {
            Some(path) => Settings::load(path).map_err(|e| e.to_string())?,
            None => Settings::embedded_default(),
        };
        let grid = &mut settings.config.grid;
        if let Some(r) = self.resolution {
            grid.resolution = r;
        }
        if let Some(up) = self.up {
            grid.up = up;
        }
        if let Some(method) = self.method {
            settings.config.voxelize.method = method;
        }
        if let Some(seed) = self.seed {
            settings.config.optimizer.seed = seed;
        }
        settings
            .revalidate("the command line")
            .map_err(|e| e.to_string().replace("resolution", "--resolution"))?;
        Ok(settings)
    }
}

/// Prints a line to stdout; a closed pipe (`| head`) is not an error worth
/// a panic, so write failures are ignored.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

macro_rules! say_raw {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let _ = write!(std::io::stdout().lock(), $($arg)*);
    }};
}

/// Parses the arguments, runs the command and maps failure to exit code 1
/// with the message on stderr (clap itself exits 2 on bad usage).
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn execute(command: Command) -> Result<(), String> {
    match command {
        Command::Voxelize {
            input,
            output,
            stage,
            overrides,
        } => voxelize(&input, &output, stage, &overrides),
        Command::Build {
            input,
            output,
            overrides,
        } => build(&input, &output, &overrides),
        Command::CheckConfig { file } => {
            let settings = Settings::load(&file).map_err(|e| e.to_string())?;
            say_raw!("{}", settings.to_ron());
            say!("// {} is valid", file.display());
            Ok(())
        }
    }
}

fn output_format(output: &Path) -> Result<VoxelFormat, String> {
    VoxelFormat::from_path(output).ok_or_else(|| {
        format!(
            "{}: unsupported output type\n  fix: name the output .json, .vox or .binvox",
            output.display()
        )
    })
}

fn voxelize(
    input: &Path,
    output: &Path,
    stage: VoxelStage,
    overrides: &Overrides,
) -> Result<(), String> {
    // Check everything about the output before the work, so a bad name
    // fails fast and nothing is written on failure.
    let format = output_format(output)?;
    let settings = overrides.settings()?;
    let mut prepared = prepare(input, &settings).map_err(|e| e.to_string())?;
    let grid = match stage {
        VoxelStage::Raw => &prepared.voxelized.raw,
        VoxelStage::Solid => &prepared.voxelized.solid,
        VoxelStage::Clean => &prepared.preprocessed.clean,
        VoxelStage::Hollow => &prepared.preprocessed.hollow,
    };
    let model = VoxelModel {
        spec: prepared.voxelized.spec,
        grid: grid.clone(),
    };
    let bytes = io::encode(&model, format, output).map_err(|e| e.to_string())?;
    prepared
        .times
        .time("write", || write_atomic(output, &bytes))
        .map_err(|e| e.to_string())?;
    say!("{}", summary(input, &prepared));
    say!(
        "wrote {} ({:?} stage, {} voxels)",
        output.display(),
        stage,
        model.grid.count()
    );
    Ok(())
}

fn build(input: &Path, output: &Path, overrides: &Overrides) -> Result<(), String> {
    let is_json = output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if !is_json {
        return Err(format!(
            "{}: unsupported output type\n  fix: name the layout output .json",
            output.display()
        ));
    }
    let settings = overrides.settings()?;
    let request = PipelineRequest {
        input: input.to_path_buf(),
        settings: settings.clone(),
    };
    let mut app = headless_app(request);
    let bar = ProgressBar::new(0).with_style(
        ProgressStyle::with_template("{msg:>10} [{bar:30}] layer {pos}/{len} {elapsed}")
            .expect("valid template"),
    );
    run_to_end(&mut app, |world| {
        if let Some(clock) = world.get_resource::<CaClock>() {
            bar.set_length(clock.layers.max(0) as u64);
            bar.set_position(clock.layer.clamp(0, clock.layers) as u64);
            bar.set_message("optimize");
        }
    })?;
    bar.finish_and_clear();
    let world = app.world_mut();
    let layout = layout_of(world);
    let data = world.resource::<VoxelData>().clone();
    let mut times = world.resource::<RunTimes>().0.clone();
    let weights = settings.config.optimizer.weights;
    let stats = layout_stats(&layout, &settings.library, &weights);
    let voxelized = data.voxelized.expect("voxelized");
    let spec = voxelized.spec;
    let prepared = Prepared {
        voxelized,
        preprocessed: data.preprocessed.expect("preprocessed"),
        stats: data.stats,
        times: times.clone(),
    };
    let doc = layout_json(&layout, &spec, &settings, &stats);
    times
        .time("write", || write_atomic(output, doc.as_bytes()))
        .map_err(|e| e.to_string())?;
    say!("{}", summary(input, &prepared));
    say!("{}", stats.table(&weights));
    say!(
        "{} bricks for {} voxels ({:.2} voxels per brick), {} connected component{}",
        stats.bricks,
        stats.voxels,
        stats.voxels as f64 / stats.bricks.max(1) as f64,
        stats.components.count(),
        if stats.components.count() == 1 {
            ""
        } else {
            "s"
        }
    );
    say!("time: {} (total {:.1} ms)", times, times.total() * 1e3);
    say!("wrote {}", output.display());
    Ok(())
}

/// The layout document `build -o OUT.json` writes.
fn layout_json(
    layout: &Layout,
    spec: &GridSpec,
    settings: &Settings,
    stats: &LayoutStats,
) -> String {
    let bricks: Vec<serde_json::Value> = layout
        .bricks
        .iter()
        .map(|b| {
            let ty = settings
                .library
                .get(settings.library.find(b.dims).expect("library size"));
            serde_json::json!({
                "type": ty.label(),
                "part": ty.part,
                "pos": b.pos.to_array(),
                "dims": b.dims.to_array(),
                "color": match b.color {
                    BrickColor::Wildcard => serde_json::Value::from("wildcard"),
                    BrickColor::Ldraw(code) => serde_json::Value::from(code),
                },
            })
        })
        .collect();
    let doc = serde_json::json!({
        "grid": { "dims": spec.dims.to_array(), "origin": spec.origin.to_array(), "voxel_size": spec.voxel_size.to_array() },
        "library": settings.library.name,
        "seed": settings.config.optimizer.seed,
        "components": stats.components.count(),
        "energy": stats.energy,
        "total_energy": stats.total_energy,
        "bricks": bricks,
    });
    serde_json::to_string_pretty(&doc).expect("layout serializes")
}

/// The one-line account of the voxel stages.
pub fn summary(input: &Path, p: &Prepared) -> String {
    let d = p.voxelized.spec.dims;
    let source = if p.stats.from_voxels {
        "voxel input".to_string()
    } else {
        format!(
            "{} triangles ({} skipped)",
            p.stats.triangles, p.stats.skipped_triangles
        )
    };
    let pre = &p.preprocessed;
    format!(
        "{}: {source}; grid {}x{}x{}; voxels raw {}, solid {} (+{} connectivity, +{} holes), clean {} ({} components, {} removed with {} voxels), hollow {}; {}",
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
        pre.components_removed,
        pre.voxels_removed,
        pre.hollow.count(),
        p.times
    )
}
