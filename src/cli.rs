//! The command line: `voxelize`, `build` and `check-config`.

use crate::atomic_write::write_atomic;
use crate::config::{Settings, UpAxis, VoxelMethod};
use crate::prepare::{Prepared, prepare};
use crate::voxel::io::{self, VoxelFormat, VoxelModel};
use clap::{Args, Parser, Subcommand, ValueEnum};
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

/// The one-line account of the voxel stages.
pub fn summary(input: &Path, p: &Prepared) -> String {
    let d = p.voxelized.spec.dims;
    let source = if p.from_voxels {
        "voxel input".to_string()
    } else {
        format!(
            "{} triangles ({} skipped)",
            p.triangles, p.skipped_triangles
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
