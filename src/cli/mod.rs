//! The command line: `voxelize`, `build`, `analyze`, `bench`, `view` and
//! `check-config`.
//!
//! Exit status: 0 on success, 1 on an error (bad input, bad config, a file
//! that cannot be written), 2 on bad usage (from clap), 3 when `build`
//! finished but the sculpture is not buildable (its files are written and
//! marked so) or `analyze` finds a model that is not one piece standing.

mod analyze;
mod bench;
mod brick_sizes;
mod build;
mod error;
#[cfg(feature = "viewer")]
mod view;
mod voxelize;

use crate::config::{
    Base, ColorSource, Settings, UpAxis, Vertical, VoxelMethod, resolution_problem,
};
use clap::{Args, Parser, Subcommand, ValueEnum};
pub use error::CliError;
use std::path::PathBuf;
use std::process::ExitCode;

/// Prints a line to stdout; a closed pipe (`| head`) is not worth a panic,
/// so write failures are ignored.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}
pub(crate) use say;

/// Prints a line to stderr, ignoring a failure to write (stderr on a full
/// disk must not turn an error into a panic).
macro_rules! warn_line {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stderr().lock(), $($arg)*);
    }};
}
pub(crate) use warn_line;

#[derive(Parser, Debug)]
#[command(
    name = "legolizer",
    version,
    about = "Turn a 3D mesh or voxel model into a buildable LEGO sculpture"
)]
/// The command line: a command, or none to open the viewer.
pub struct Cli {
    /// Without a command, the viewer opens on the shipped heart.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// What `legolizer` is asked to do.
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
        /// Settings given on the command line instead of in the config.
        #[command(flatten)]
        overrides: Overrides,
    },
    /// Turn a model into a brick layout with building instructions.
    Build(build::BuildArgs),
    /// Whether a model stands and its knobs hold: pieces, the largest share
    /// of clutch used, the weakest joints (exit 0: one piece that stands,
    /// 3: not).
    Analyze(analyze::AnalyzeArgs),
    /// Run the benchmark suite and write docs/benchmarks.md.
    Bench(bench::BenchArgs),
    /// Open the live viewer on a model.
    #[cfg(feature = "viewer")]
    View(view::ViewArgs),
    /// Validate a config file and print the effective config.
    CheckConfig {
        /// A pipeline config such as config/default.ron.
        file: PathBuf,
    },
}

/// Which grid `voxelize` writes.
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
    /// Which way of the input points up: `auto` is each format's own
    /// convention (+y for OBJ, PLY and glTF, +z for STL and .vox) where the
    /// model stands that way, and otherwise the side of a mesh that stands
    /// on the largest base; `x`, `-z`, ... force one.
    #[arg(long, value_enum, ignore_case = true, allow_hyphen_values = true)]
    pub up: Option<UpAxis>,
    /// What the sculpture is built of: `bricks` (a layer a brick high),
    /// `plates`, or `mixed` (plates where the surface changes within a
    /// brick's height, bricks where it does not).
    #[arg(long, value_enum, ignore_case = true)]
    pub vertical: Option<Vertical>,
    /// A base under the model: `auto`, a plinth only where it would tip;
    /// `none`; `plinth`, always.
    #[arg(long, value_enum, ignore_case = true)]
    pub base: Option<Base>,
    /// Only the object of this name: an OBJ object or group, a glTF node,
    /// a .vox scene transform.
    #[arg(long, value_name = "NAME")]
    pub object: Option<String>,
    /// Read only the files inside the model's folder that the model names
    /// (its material file, textures, glTF buffers): for a service that
    /// converts uploads. Without it `../` and absolute paths are read too.
    #[arg(long)]
    pub confine: bool,
    /// Voxelization method.
    #[arg(long, value_enum, ignore_case = true)]
    pub method: Option<VoxelMethod>,
    /// Paint the whole sculpture one LDraw colour, e.g. 4 for red.
    #[arg(long, value_name = "CODE")]
    pub color: Option<u16>,
    /// Where colours come from: `auto`, what the model has; `none`, no colour.
    #[arg(long, value_enum, ignore_case = true)]
    pub color_source: Option<ColorSource>,
    /// A palette file (RON) instead of config/colors/lego-solid.ron.
    #[arg(long, value_name = "FILE")]
    pub palette: Option<PathBuf>,
    /// Error diffusion over the surface (deterministic).
    #[arg(long)]
    pub dither: bool,
    /// The bricks you own: RON, a Rebrickable parts CSV or BrickLink XML.
    /// Without it quantities are unlimited.
    #[arg(long, value_name = "FILE")]
    pub inventory: Option<PathBuf>,
}

impl Overrides {
    /// The config file (or the built-in one) with these flags applied.
    pub fn settings(&self) -> Result<Settings, CliError> {
        let mut settings = match &self.config {
            Some(path) => Settings::load(path)?,
            None => Settings::embedded_default(),
        };
        let grid = &mut settings.config.grid;
        if let Some(r) = self.resolution {
            if let Some((problem, fix)) = resolution_problem(r) {
                return Err(CliError::flag(
                    "--resolution",
                    problem,
                    format!("set it {fix}"),
                ));
            }
            grid.resolution = r;
        }
        if let Some(up) = self.up {
            grid.up = up;
        }
        if let Some(base) = self.base {
            settings.config.stability.base = base;
        }
        if let Some(vertical) = self.vertical {
            settings.use_vertical(vertical)?;
        }
        if let Some(method) = self.method {
            settings.config.voxelize.method = method;
        }
        if let Some(seed) = self.seed {
            settings.config.optimizer.seed = seed;
        }
        settings.object = self.object.clone();
        settings.confine = self.confine;
        if let Some(path) = &self.palette {
            settings.use_palette(path)?;
        }
        let color = &mut settings.config.color;
        if let Some(code) = self.color {
            color.single = Some(code);
        }
        if let Some(source) = self.color_source {
            color.source = source;
        }
        color.dither |= self.dither;
        settings.revalidate("the command line")?;
        if let Some(path) = &self.inventory {
            settings.use_inventory(path)?;
        }
        for w in &settings.warnings {
            warn_line!("warning: {w}");
        }
        Ok(settings)
    }
}

/// What a successful command reports through the exit status.
enum Outcome {
    Success,
    NotBuildable,
}

/// Parses the arguments, runs the command and maps the outcome to the exit
/// status, with any error on stderr.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let command = match cli.command {
        Some(c) => c,
        #[cfg(feature = "viewer")]
        None => Command::View(view::ViewArgs::default()),
        #[cfg(not(feature = "viewer"))]
        None => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            return ExitCode::from(2);
        }
    };
    match execute(command) {
        Ok(Outcome::Success) => ExitCode::SUCCESS,
        Ok(Outcome::NotBuildable) => ExitCode::from(3),
        Err(message) => {
            warn_line!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn execute(command: Command) -> Result<Outcome, CliError> {
    match command {
        Command::Voxelize {
            input,
            output,
            stage,
            overrides,
        } => voxelize::voxelize(&input, &output, stage, &overrides).map(|()| Outcome::Success),
        Command::Build(args) => build::build(&args),
        Command::Bench(args) => bench::bench(&args),
        Command::Analyze(args) => analyze::analyze(&args),
        #[cfg(feature = "viewer")]
        Command::View(args) => view::view(&args),
        Command::CheckConfig { file } => {
            let settings = Settings::load(&file)?;
            say!("{}// {} is valid", settings.to_ron(), file.display());
            Ok(Outcome::Success)
        }
    }
}
