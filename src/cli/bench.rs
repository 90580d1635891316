//! `legolizer bench`: the benchmark suite (see docs/benchmarks.md).

use super::{CliError, Outcome, say};
use crate::bench::{BenchOptions, run, write};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Folders whose .obj meshes join the suite (e.g. ../shared/models).
    pub model_dirs: Vec<PathBuf>,
    /// Resolutions of the per-model table.
    #[arg(long, value_delimiter = ',', default_value = "16,32,64,128")]
    pub resolutions: Vec<u32>,
    /// Resolutions of the bunny scaling curve.
    #[arg(long, value_delimiter = ',', default_value = "16,32,64,128,256")]
    pub scaling: Vec<u32>,
    /// Seeds per model in the connectivity table.
    #[arg(long, default_value_t = 20)]
    pub seeds: u64,
    /// The smallest size of each sample model only (seconds, for CI).
    #[arg(long)]
    pub quick: bool,
    /// Markdown report.
    #[arg(long, default_value = "docs/benchmarks.md")]
    pub out: PathBuf,
    /// JSON for machines.
    #[arg(long, default_value = "docs/benchmarks.json")]
    pub json: PathBuf,
    /// Scaling plot (PNG, with an SVG beside it).
    #[arg(long, default_value = "docs/scaling.png")]
    pub plot: PathBuf,
}

pub(super) fn bench(args: &BenchArgs) -> Result<Outcome, CliError> {
    if args.resolutions.is_empty() || args.resolutions.contains(&0) {
        return Err(CliError::flag(
            "--resolutions",
            "give sizes such as 16,32,64",
            "every resolution must be at least 1",
        ));
    }
    let options = BenchOptions {
        model_dirs: args.model_dirs.clone(),
        resolutions: args.resolutions.clone(),
        scaling: args.scaling.clone(),
        seeds: args.seeds.max(1),
        quick: args.quick,
        command_line: std::env::args().collect::<Vec<_>>().join(" "),
    };
    let report = run(&options)?;
    for path in write(&report, &args.out, Some(&args.json), Some(&args.plot))? {
        say!("wrote {}", path.display());
    }
    Ok(Outcome::Success)
}
