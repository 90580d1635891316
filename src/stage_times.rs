//! Wall-clock time per pipeline stage, for the summary and the report.

use serde::Serialize;
use std::fmt;
use std::time::{Duration, Instant};

#[derive(Debug, Clone, Default, Serialize)]
pub struct StageTimes {
    pub stages: Vec<(String, f64)>,
}

impl StageTimes {
    /// Runs `f`, recording its time under `name`.
    pub fn time<T>(&mut self, name: &str, f: impl FnOnce() -> T) -> T {
        let start = Instant::now();
        let out = f();
        self.record(name, start.elapsed());
        out
    }

    pub fn record(&mut self, name: &str, elapsed: Duration) {
        self.stages.push((name.to_string(), elapsed.as_secs_f64()));
    }

    /// Adds `elapsed` to the time of `name`, recording it first if need
    /// be: for stages that run a pass per frame.
    pub fn add(&mut self, name: &str, elapsed: Duration) {
        match self.stages.iter_mut().find(|(n, _)| n == name) {
            Some((_, t)) => *t += elapsed.as_secs_f64(),
            None => self.record(name, elapsed),
        }
    }

    pub fn get(&self, name: &str) -> Option<f64> {
        self.stages.iter().find(|(n, _)| n == name).map(|(_, t)| *t)
    }

    pub fn total(&self) -> f64 {
        self.stages.iter().map(|(_, t)| t).sum()
    }
}

impl fmt::Display for StageTimes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self
            .stages
            .iter()
            .map(|(n, t)| format!("{n} {:.1} ms", t * 1e3))
            .collect();
        write!(f, "{}", parts.join(", "))
    }
}
