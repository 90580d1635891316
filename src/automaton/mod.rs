//! The cellular-automaton brick optimizer (the seed's section 3.4,
//! Algorithm 6) as Bevy systems.
//!
//! One time step of the active layer is its own schedule, [`CaStep`], whose
//! phases are chained system sets. The headless runner runs it in a tight
//! loop; a viewer runs it a few times per frame. Either way the layout is
//! the same for the same config and seed.

mod advance_phase;
mod cluster_phase;
pub mod ecs_grid;
mod layer_start;
mod merge_phase;
mod probe_phase;
pub mod rules;
mod score_phase;
mod step_stats;

pub use advance_phase::next_layer;
pub use step_stats::{LayerTrace, StepStats};

use crate::brick::{Brick, Occupancy};
use crate::config::{BrickLibrary, OptimizerConfig};
use bevy::ecs::schedule::{ScheduleLabel, SingleThreadedExecutor};
use bevy::prelude::*;
use bevy::utils::Parallel;
use rules::cluster::ClusterSet;
use rules::energy_cache::LayerEnergies;

/// One time step of the automaton on the active layer.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct CaStep;

/// The phases of a time step, in order.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CaPhase {
    /// First step of a layer: mark its bricks active and snapshot it.
    LayerStart,
    /// Phase 1: each cell picks its lowest-energy merge.
    Probe,
    /// Phase 2: clusters of cells joined by their best merges.
    Cluster,
    /// Phase 3: merge along the clusters; split bricks that keep failing.
    MergeSplit,
    /// The layer's cost; keep the best layer seen.
    Score,
    /// Next step, or restore the best layer and move up.
    Advance,
}

/// The library and parameters the automaton runs with.
#[derive(Resource, Debug, Clone)]
pub struct CaConfig {
    /// The brick sizes a merge may make, with their quantities.
    pub library: BrickLibrary,
    /// Steps per layer, the fail limit, the seed and the energy weights.
    pub optimizer: OptimizerConfig,
}

impl CaConfig {
    /// Whether a brick's energy stays as it is through its layer's time
    /// steps: only while every brick is one layer tall, since a tall
    /// brick's merge may change the bricks above or below another. The
    /// probe and score phases keep energies only then.
    pub fn energies_stay(&self) -> bool {
        self.library.max_height() == 1
    }
}

/// Where the automaton is: the active layer, the time step within it.
#[derive(Resource, Debug, Clone, Default)]
pub struct CaClock {
    /// The layer being optimized (voxel y).
    pub layer: i32,
    /// Time steps done in the active layer.
    pub step: u32,
    /// Number of layers in the grid.
    pub layers: i32,
    /// Steps run so far over all layers.
    pub total_steps: u64,
    /// Cells probed so far over all steps (for cell-updates per second).
    pub cell_updates: u64,
    /// Every layer is done: the stage may hand over.
    pub finished: bool,
}

/// The best state of the active layer seen so far (LM_bestLayer), over the
/// bricks reaching into the layers a merge of this layer can touch: with
/// bricks up to `h` tall, the `h − 1` layers below and above it.
#[derive(Resource, Debug, Clone, Default)]
pub struct LayerBest {
    /// The layer's cost when it was kept (lower is better).
    pub cost: f64,
    /// The bricks of the snapshot window, to put back when the layer ends.
    pub bricks: Vec<Brick>,
    /// Lowest and highest layer of the snapshot window.
    pub window: (i32, i32),
}

impl LayerBest {
    /// The layers a step of `layer` can change: it and, with bricks up to
    /// `max_height` tall, the `max_height − 1` layers below and above it,
    /// within the grid's `layers`.
    pub fn window_of(layer: i32, max_height: u32, layers: u32) -> (i32, i32) {
        let reach = max_height as i32 - 1;
        (
            (layer - reach).max(0),
            (layer + reach).min(layers as i32 - 1),
        )
    }

    /// The bricks reaching into the window, each once.
    pub fn window_bricks(&self, occupancy: &Occupancy) -> Vec<Entity> {
        bricks_in_window(self.window, occupancy)
    }
}

/// The bricks reaching into the layers `lo..=hi`, each once.
pub fn bricks_in_window((lo, hi): (i32, i32), occupancy: &Occupancy) -> Vec<Entity> {
    let mut found = Vec::new();
    for y in lo..=hi {
        found.extend(occupancy.bricks_in_layer(y));
    }
    found.sort_unstable();
    found.dedup();
    found
}

/// The energies the active layer's steps have weighed (valid while
/// [`CaConfig::energies_stay`]), one table per thread: the probe weighs its
/// cells in parallel, and a table of its own needs no lock. The layer
/// start clears them.
#[derive(Resource, Default)]
pub struct EnergyCache(pub Parallel<LayerEnergies>);

/// Phase 2's result, consumed by phase 3.
#[derive(Resource, Debug, Clone, Default)]
pub struct Clusters(pub ClusterSet<Entity>);

/// Runs only one phase of the next time step (a viewer stepping phase by
/// phase); `None`, the default, runs them all.
#[derive(Resource, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PhaseGate(pub Option<CaPhase>);

impl CaPhase {
    /// The phases in the order a time step runs them.
    pub const ORDER: [CaPhase; 6] = [
        CaPhase::LayerStart,
        CaPhase::Probe,
        CaPhase::Cluster,
        CaPhase::MergeSplit,
        CaPhase::Score,
        CaPhase::Advance,
    ];

    /// The phase after this one, wrapping to the next step's first.
    pub fn next(self) -> CaPhase {
        let i = Self::ORDER.iter().position(|p| *p == self).expect("listed");
        Self::ORDER[(i + 1) % Self::ORDER.len()]
    }
}

pub(crate) fn plugin(app: &mut App) {
    // The phases are a strict chain, so a multi-threaded executor would only
    // add hand-offs between threads; parallelism lives inside the probe.
    app.init_schedule(CaStep)
        .edit_schedule(CaStep, |s| {
            s.set_executor(SingleThreadedExecutor::new());
        })
        .init_resource::<CaClock>()
        .init_resource::<PhaseGate>()
        .init_resource::<LayerBest>()
        .init_resource::<Clusters>()
        .init_resource::<EnergyCache>()
        .init_resource::<StepStats>()
        .init_resource::<LayerTrace>();
    for pair in CaPhase::ORDER.windows(2) {
        app.configure_sets(CaStep, pair[1].after(pair[0]));
    }
    for phase in CaPhase::ORDER {
        app.configure_sets(
            CaStep,
            phase.run_if(move |gate: Res<PhaseGate>| gate.0.is_none_or(|p| p == phase)),
        );
    }
    app.add_plugins((
        layer_start::plugin,
        probe_phase::plugin,
        cluster_phase::plugin,
        merge_phase::plugin,
        score_phase::plugin,
        advance_phase::plugin,
    ));
}
