//! What a finished run came to, beside the run before it: a researcher who
//! changed a weight and pressed rerun sees what the change did.

use crate::instruct::BuildPlan;
use crate::layout_stats::layout_stats;
use crate::pipeline::{PipelineRequest, PipelineState};
use bevy::prelude::*;

/// The figures of one finished run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    pub bricks: usize,
    pub energy: f64,
    pub components: usize,
    pub weak_points: usize,
    /// Bricks short of the inventory, all types and colours together.
    pub missing: u32,
    /// The largest share of a knob's clutch, when the stability stage ran.
    pub largest_share: Option<f64>,
}

/// The last finished run and the one before it.
#[derive(Resource, Debug, Default)]
pub struct RunSummaries {
    pub last: Option<RunSummary>,
    pub previous: Option<RunSummary>,
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<RunSummaries>()
        .add_systems(OnEnter(PipelineState::Done), record);
}

fn record(
    plan: Option<Res<BuildPlan>>,
    request: Res<PipelineRequest>,
    mut runs: ResMut<RunSummaries>,
) {
    let Some(plan) = plan else { return };
    let s = &request.settings;
    let d = &plan.diagnosis;
    let summary = RunSummary {
        bricks: plan.layout.bricks.len(),
        energy: layout_stats(&plan.layout, &s.library, &s.config.optimizer.weights).total_energy,
        components: d.components,
        weak_points: d.weak_points.len(),
        missing: d.shortfalls.iter().map(|f| f.missing).sum(),
        largest_share: d.stability.as_ref().and_then(|v| v.max_utilisation),
    };
    runs.previous = runs.last.replace(summary);
}

impl RunSummaries {
    /// One line per figure, with the change since the run before.
    pub fn lines(&self) -> Vec<String> {
        let Some(last) = self.last else {
            return Vec::new();
        };
        let prev = self.previous;
        let change = |now: f64, before: Option<f64>, unit: &str| match before {
            Some(b) if (now - b).abs() > 1e-9 => {
                format!(" ({:+}{unit} since the last run)", now - b)
            }
            Some(_) => " (as the last run)".to_string(),
            None => String::new(),
        };
        let count = |name: &str, now: usize, before: Option<usize>| {
            format!(
                "{name}: {now}{}",
                change(now as f64, before.map(|b| b as f64), "")
            )
        };
        let mut out = vec![
            count("bricks", last.bricks, prev.map(|p| p.bricks)),
            format!(
                "energy: {:.0}{}",
                last.energy,
                change(last.energy.round(), prev.map(|p| p.energy.round()), "")
            ),
            count("pieces", last.components, prev.map(|p| p.components)),
            count("weak points", last.weak_points, prev.map(|p| p.weak_points)),
            count(
                "bricks short",
                last.missing as usize,
                prev.map(|p| p.missing as usize),
            ),
        ];
        if let Some(share) = last.largest_share {
            out.push(format!(
                "most loaded knob: {:.0}%{}",
                share * 100.0,
                change(
                    (share * 100.0).round(),
                    prev.and_then(|p| p.largest_share)
                        .map(|s| (s * 100.0).round()),
                    " points"
                )
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_figure_says_what_changed_since_the_last_run() {
        let first = RunSummary {
            bricks: 300,
            energy: -1200.4,
            components: 1,
            weak_points: 3,
            missing: 0,
            largest_share: Some(0.05),
        };
        let mut runs = RunSummaries {
            last: Some(first),
            previous: None,
        };
        assert_eq!(runs.lines()[0], "bricks: 300");
        runs.previous = Some(first);
        runs.last = Some(RunSummary {
            bricks: 290,
            energy: -1250.0,
            weak_points: 3,
            largest_share: Some(0.08),
            ..first
        });
        assert_eq!(
            runs.lines(),
            vec![
                "bricks: 290 (-10 since the last run)",
                "energy: -1250 (-50 since the last run)",
                "pieces: 1 (as the last run)",
                "weak points: 3 (as the last run)",
                "bricks short: 0 (as the last run)",
                "most loaded knob: 8% (+3 points since the last run)",
            ]
        );
    }
}
