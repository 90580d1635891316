//! `legolizer analyze`: whether a model stands and holds, by the force
//! model of the stability stage.

use super::{CliError, Outcome, Overrides, say};
use crate::atomic_write::{OutputSet, check_output};
use crate::config::Support;
use crate::stability::ldraw_model::{heatmap_ldraw, read_model};
use crate::stability::{
    Analysis, Exactness, analyze as analyze_bodies, describe_place, not_analysed,
};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

/// How many of the most used joints the summary names.
const WEAKEST_SHOWN: usize = 5;

#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    /// An LDraw model (.ldr, .mpd) of basic bricks and plates, or the
    /// layout .json of `build -o`.
    pub model: PathBuf,
    /// What it stands on; the config's `stability.support` (table) when
    /// omitted.
    #[arg(long, value_enum, ignore_case = true)]
    pub support: Option<Support>,
    /// Write the verdict, each brick's and each joint's share of capacity
    /// as JSON.
    #[arg(long, value_name = "OUT.json")]
    pub report: Option<PathBuf>,
    /// Write the model recoloured by share of capacity (black, red, white
    /// over capacity) as LDraw.
    #[arg(long, value_name = "OUT.ldr")]
    pub heatmap: Option<PathBuf>,
    /// Solve for the least share of a knob's clutch that holds it (the
    /// optimum) instead of stopping at forces that prove it stands.
    #[arg(long)]
    pub exact: bool,
    #[command(flatten)]
    pub overrides: Overrides,
}

pub(super) fn analyze(args: &AnalyzeArgs) -> Result<Outcome, CliError> {
    for p in [&args.report, &args.heatmap].into_iter().flatten() {
        check_output(p, &[&args.model])?;
    }
    if args.report.is_some() && args.report == args.heatmap {
        return Err(CliError::flag(
            "--heatmap",
            "--report and --heatmap name the same file",
            "give each its own",
        ));
    }
    let settings = args.overrides.settings()?;
    let support = args.support.unwrap_or(settings.config.stability.support);
    let start = Instant::now();
    let model = read_model(&args.model, &settings.library, &settings.physics)?;
    if let Some(why) = not_analysed(model.bodies.len(), settings.config.stability.max_bricks) {
        return Err(CliError::file(
            &args.model,
            why.to_string(),
            "analyze a smaller model, or raise stability.max_bricks in a config passed with --config",
        ));
    }
    let exactness = if args.exact {
        Exactness::Optimum
    } else {
        Exactness::Bound
    };
    let analysis =
        analyze_bodies(&model.bodies, support, &settings.physics, exactness).map_err(|source| {
            CliError::Solver {
                path: args.model.clone(),
                source,
            }
        })?;
    let seconds = start.elapsed().as_secs_f64();
    print_summary(&analysis, model.bodies.len(), support, seconds);
    let mut outputs = OutputSet::default();
    if let Some(path) = &args.report {
        let doc = serde_json::json!({
            "model": args.model.display().to_string(),
            "support": format!("{support:?}"),
            "bricks": model.bodies.len(),
            "seconds": seconds,
            "analysis": analysis,
            "parts": model.parts,
        });
        outputs.add(
            path,
            serde_json::to_string_pretty(&doc)
                .expect("report serializes")
                .into_bytes(),
        );
    }
    if let Some(path) = &args.heatmap {
        let shares = analysis.heat_shares();
        let title = format!(
            "{} — stress heat map",
            args.model.file_stem().unwrap_or_default().to_string_lossy()
        );
        let file_name = path.file_name().unwrap_or_default().to_string_lossy();
        outputs.add(
            path,
            heatmap_ldraw(&model, &shares, &title, &file_name).into_bytes(),
        );
    }
    outputs.commit()?;
    Ok(if analysis.pieces == 1 && analysis.stands {
        Outcome::Success
    } else {
        Outcome::NotBuildable
    })
}

fn print_summary(analysis: &Analysis, bricks: usize, support: Support, seconds: f64) {
    let on = match support {
        Support::Table => "on a table",
        Support::Baseplate => "on a baseplate",
    };
    say!(
        "{bricks} parts in {} piece{}, {on}",
        analysis.pieces,
        if analysis.pieces == 1 { "" } else { "s" }
    );
    match analysis.max_utilisation {
        Some(max) if analysis.stands => say!(
            "stands: the most loaded knob uses {} of its clutch",
            analysis.exactness.percent(max)
        ),
        Some(max) if analysis.unheld.is_empty() => say!(
            "does not stand: a knob would need {:.0}% of its clutch",
            max * 100.0
        ),
        Some(max) => say!(
            "does not stand: {} part{} cannot be held; the rest on its own uses {} of a knob's clutch",
            analysis.unheld.len(),
            if analysis.unheld.len() == 1 { "" } else { "s" },
            analysis.exactness.percent(max)
        ),
        None => say!("does not stand: no forces hold it"),
    }
    for u in &analysis.unheld {
        say!(
            "  cannot hold the part of {} brick{} from {}: {}",
            u.piece.len(),
            if u.piece.len() == 1 { "" } else { "s" },
            describe_place(u.at),
            u.why
        );
    }
    let weakest = analysis.weakest(WEAKEST_SHOWN);
    if !weakest.is_empty() {
        say!("weakest joints:");
        for j in weakest {
            say!(
                "  {:>4.0}%  {} knob{} at {}",
                j.utilisation * 100.0,
                j.knobs,
                if j.knobs == 1 { "" } else { "s" },
                describe_place(j.at)
            );
        }
    }
    say!("analysed in {seconds:.2} s");
}
