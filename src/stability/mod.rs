//! The stability stage, beyond the seed: whether the sculpture stands on
//! the table under its own weight and whether its knobs hold, by
//! StableLego's force model (docs/stability.md) solved as a linear
//! program. `legolizer analyze` runs the same analysis on any LDraw model
//! of basic bricks and plates.

mod analysis;
mod body;
mod certificate;
mod contact;
mod forces;
pub mod ldraw_model;
mod repair;
mod size_guard;
mod stage;
mod tipping;
mod verdict;

pub use analysis::{Analysis, Joint, Unheld, analyze, describe_place};
pub use body::{Body, PLATES_PER_BRICK, bodies_of};
pub use forces::{Exactness, SolverFailed, over_capacity};
pub use size_guard::{NotAnalysed, not_analysed};
pub use tipping::Balance;
pub use verdict::StabilityVerdict;

pub use repair::{Repair, RepairInput, RoundOutcome, analyze_index, repair_round};
pub(crate) use stage::plugin;
pub use stage::{BeforeRepair, StabilityReport};
