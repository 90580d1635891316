//! What a user gets: every model of the folders the suite is given, in any
//! format the tool reads, built with the default config at resolutions
//! 16–48 and three seeds, each run ending in one verdict: it builds (one
//! piece that stands), or it tips, tears, is proven impossible or keeps a
//! loose part, with the orientation and the base used.

use super::measure::{Run, measure};
use super::{BenchError, suite_runs, with_stability};
use crate::input::Orientation;
use serde_json::json;
use std::fmt::Write;
use std::path::PathBuf;

/// Resolutions and seeds of the full table; `--quick` takes the first of
/// each.
const RESOLUTIONS: [u32; 4] = [16, 24, 32, 48];
const SEEDS: u64 = 3;

/// How one run ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Builds,
    Tips,
    Tears,
    Proven,
    Loose,
}

impl Verdict {
    fn of(run: &Run) -> Self {
        if run.components > 1 {
            return if run.obstacles > 0 {
                Verdict::Proven
            } else {
                Verdict::Loose
            };
        }
        match (run.stands, run.utilisation) {
            (Some(false), Some(u)) if u > 1.0 => Verdict::Tears,
            (Some(false), _) => Verdict::Tips,
            _ => Verdict::Builds,
        }
    }
}

/// The table: a row per model and resolution (voxel models have their own
/// grid, so one row), the runs of each verdict over the seeds.
pub(super) fn buildability_table(
    md: &mut String,
    samples: &[PathBuf],
    dirs: &[PathBuf],
    quick: bool,
) -> Result<serde_json::Value, BenchError> {
    let (resolutions, seeds) = if quick {
        (&RESOLUTIONS[..1], 1)
    } else {
        (&RESOLUTIONS[..], SEEDS)
    };
    let _ = writeln!(
        md,
        "\n## Buildability, default config\n\nEvery run is built with the default config and ends in one verdict: it builds (one piece that stands on the table), it tips, it tears (a knob over its clutch), it is proven impossible, or a part stays loose. `up` is the direction taken (turned: the format's convention would tip); `base`: runs on a plinth.\n"
    );
    let _ = writeln!(
        md,
        "| model | res | runs | builds | tips | tears | proven | loose | up | base |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|---:|---|---:|");
    let (mut all, mut built) = (0u32, 0u32);
    let mut out = Vec::new();
    for row in suite_runs(samples, dirs, resolutions) {
        let (model, r) = (&row.model, row.resolution);
        let mut counts = [0u32; 5];
        let (mut name, mut up, mut plinths) = (String::new(), String::new(), 0);
        for seed in 1..=seeds {
            let run = measure(model, &with_stability(r, seed))?;
            counts[Verdict::of(&run) as usize] += 1;
            plinths += run.plinth as u32;
            up = run.up.map_or("—".into(), |u| match run.orientation {
                Orientation::Turned { .. } => format!("{} (turned)", u.name()),
                _ => u.name().to_string(),
            });
            name = run.model;
        }
        all += seeds as u32;
        built += counts[0];
        let res = row.res();
        let [b, t, te, p, l] = counts;
        let _ = writeln!(
            md,
            "| {name} | {res} | {seeds} | {b} | {t} | {te} | {p} | {l} | {up} | {plinths} |"
        );
        out.push(json!({
            "model": name, "resolution": r, "runs": seeds, "builds": b, "tips": t,
            "tears": te, "proven": p, "loose": l, "up": up, "plinths": plinths,
        }));
    }
    let _ = writeln!(
        md,
        "\n{built} of {all} runs build ({:.0}%).",
        100.0 * built as f64 / all.max(1) as f64
    );
    Ok(json!({"rows": out, "runs": all, "builds": built}))
}
