//! The automaton's cell rules as plain functions over the `BrickGrid` and
//! `BrickStore` traits, testable without an `App` (the split `bevy_life`
//! makes between rules and scheduling).

pub mod cell_rng;
pub mod cluster;
pub mod energy;
pub mod energy_cache;
mod inline_set;
pub mod merge_rule;
pub mod merge_split;
pub mod probe;
