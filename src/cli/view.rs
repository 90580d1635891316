//! `legolizer view`: the live viewer.

use super::brick_sizes::restrict_library;
use super::{CliError, Outcome, Overrides};
use crate::viewer::{ViewerOptions, run};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Default)]
pub struct ViewArgs {
    /// A mesh (.obj) or voxel model; the shipped red heart when omitted.
    pub model: Option<PathBuf>,
    /// Save a screenshot to this PNG after `--frames` frames, then exit.
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// Start with the source mesh drawn over the bricks.
    #[arg(long)]
    pub overlay: bool,
    /// Start paused, before the optimizer's first step, to step through it
    /// phase by phase (a class sees step 0). Without it the run plays at
    /// once, so a model dropped in shows its progress without a click.
    #[arg(long)]
    pub paused: bool,
    /// With --paused: run this many time steps once the optimizer starts,
    /// then stay paused (for a screenshot of what a step did).
    #[arg(long, default_value_t = 0, requires = "paused")]
    pub steps: u32,
    /// Frames to run before the screenshot.
    #[arg(long, default_value_t = 120)]
    pub frames: u32,
    /// Use only these brick sizes of the library, e.g. `1x1,1x2`, as
    /// `build --bricks` does.
    #[arg(long, value_delimiter = ',')]
    pub bricks: Option<Vec<String>>,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// The red heart in the shipped samples.
fn default_model() -> PathBuf {
    crate::viewer::samples_dir().join("heart-red.obj")
}

pub(super) fn view(args: &ViewArgs) -> Result<Outcome, CliError> {
    let input = args.model.clone().unwrap_or_else(default_model);
    if !input.exists() {
        return Err(CliError::file(
            &input,
            "no such file",
            "check the path; the sample models are in assets/models/",
        ));
    }
    if let Some(shot) = &args.screenshot
        && !shot
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        return Err(CliError::file(
            shot,
            "--screenshot writes PNG",
            "name it something.png",
        ));
    }
    let mut settings = args.overrides.settings()?;
    if let Some(labels) = &args.bricks {
        restrict_library(&mut settings, labels)?;
    }
    let code = run(ViewerOptions {
        input,
        settings,
        config_path: args.overrides.config.clone(),
        screenshot: args.screenshot.clone().map(|p| (p, args.frames.max(1))),
        overlay: args.overlay,
        paused: args.paused,
        steps: args.steps,
    });
    if code == std::process::ExitCode::SUCCESS {
        Ok(Outcome::Success)
    } else {
        Err(CliError::Viewer)
    }
}
