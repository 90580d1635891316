//! What a build keeps of the analysis: the verdict, the largest share of
//! capacity, the joints over it and the weakest ones, and the parts that
//! cannot be held, for the diagnosis, the report and the LDraw header.

use super::analysis::{Analysis, Joint, Unheld, describe_place};
use super::forces::{Exactness, over_capacity};
use crate::config::Support;
use serde::Serialize;

/// How many of the most used joints a verdict keeps.
const WEAKEST_KEPT: usize = 5;

/// What the diagnosis and the report say of stability.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityVerdict {
    /// What the sculpture stands on.
    pub support: Support,
    /// Whether it stands.
    pub stands: bool,
    /// The largest share of a knob's clutch used; `None`: nothing holds it.
    pub max_utilisation: Option<f64>,
    /// Whether the shares are a certificate's bound or the optimum.
    pub exactness: Exactness,
    /// Every joint that would need more than its knobs hold.
    pub over_capacity: Vec<Joint>,
    /// The most used joints.
    pub weakest: Vec<Joint>,
    /// The parts no contact can hold, with why.
    pub unheld: Vec<Unheld>,
}

impl StabilityVerdict {
    /// The verdict of `analysis`.
    pub fn of(analysis: &Analysis, support: Support) -> Self {
        Self {
            support,
            stands: analysis.stands,
            max_utilisation: analysis.max_utilisation,
            exactness: analysis.exactness,
            over_capacity: analysis
                .joints
                .iter()
                .take_while(|j| over_capacity(j.utilisation))
                .cloned()
                .collect(),
            weakest: analysis.weakest(WEAKEST_KEPT).to_vec(),
            unheld: analysis.unheld.clone(),
        }
    }

    /// One sentence per reason it does not stand.
    pub fn reasons(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .unheld
            .iter()
            .take(5)
            .map(|u| {
                format!(
                    "it does not stand: the part of {} brick{} from {} cannot be held, {}",
                    u.piece.len(),
                    if u.piece.len() == 1 { "" } else { "s" },
                    describe_place(u.at),
                    u.why
                )
            })
            .collect();
        if let Some(j) = self.over_capacity.first() {
            out.push(format!(
                "it would tear apart: {} joint{} need more than their knobs hold, the worst {:.0}% of a knob's clutch at {}",
                self.over_capacity.len(),
                if self.over_capacity.len() == 1 { "" } else { "s" },
                j.utilisation * 100.0,
                describe_place(j.at)
            ));
        }
        out
    }
}
