//! What each phase of the last time step did, counted by the phase systems
//! themselves, and the words a viewer shows for it: a class stepping phase
//! by phase reads what happened and what comes next.

use super::CaPhase;
use super::rules::merge_split::MergeOutcome;
use bevy::prelude::*;

/// The counts of the last time step, phase by phase.
#[derive(Resource, Debug, Clone, Default)]
pub struct StepStats {
    /// Whether the last step was its layer's first, the only one whose
    /// layer start does anything.
    pub started_layer: bool,
    /// Layer start: the layer's bricks and their cost as the layer began.
    pub start_bricks: usize,
    /// The layer's cost as it began.
    pub start_cost: f64,
    /// Probe: cells that picked a merge, and cells that found none.
    pub picked: usize,
    /// Cells that found no merge.
    pub found_none: usize,
    /// Cluster: how many clusters, and the cells of the largest.
    pub clusters: usize,
    /// Cells of the largest cluster.
    pub largest_cluster: usize,
    /// Merge/split: merges made, merges that failed, bricks split.
    pub outcome: MergeOutcome,
    /// Score: the layer's cost after the step, and the best so far.
    pub layer_cost: f64,
    /// The lowest cost the layer has had so far.
    pub best_cost: f64,
    /// Bricks in the layer after the step.
    pub bricks_in_layer: usize,
    /// Advance: the layer the next step works on; a new one means the best
    /// layer was put back and the automaton moved up.
    pub next_layer: i32,
    /// Whether the automaton moved up a layer.
    pub moved_up: bool,
    /// Advance: that was the last layer.
    pub finished: bool,
}

/// The active layer's cost after each of its time steps, with the best so
/// far: one point a step, however many steps a frame runs, so a chart of it
/// shows the optimization of one layer and not the sizes of several.
#[derive(Resource, Debug, Clone, Default)]
pub struct LayerTrace {
    /// The layer traced.
    pub layer: i32,
    /// (cost, best cost so far), one a step of that layer.
    pub costs: Vec<[f64; 2]>,
}

impl StepStats {
    /// What `phase` did in the last time step, with its numbers. Layers are
    /// counted from 1, as the viewer shows them.
    pub fn did(&self, phase: CaPhase) -> String {
        let o = &self.outcome;
        match phase {
            CaPhase::LayerStart if !self.started_layer => {
                "layer start: nothing to do, not the layer's first step".into()
            }
            CaPhase::LayerStart => format!(
                "layer start: {} bricks active, layer cost {:.0}",
                self.start_bricks, self.start_cost
            ),
            CaPhase::Probe => format!(
                "probe: {} cells picked a merge, {} found none",
                self.picked, self.found_none
            ),
            CaPhase::Cluster => format!(
                "cluster: {} clusters, largest {}",
                self.clusters, self.largest_cluster
            ),
            CaPhase::MergeSplit => format!(
                "merge/split: {} merged, {} failed, {} split",
                o.merges, o.failures, o.splits
            ),
            CaPhase::Score => format!(
                "score: layer cost {:.0} (best {:.0})",
                self.layer_cost, self.best_cost
            ),
            CaPhase::Advance if self.finished => {
                "advance: keep best; that was the last layer".into()
            }
            CaPhase::Advance if self.moved_up => {
                format!("advance: keep best, next layer {}", self.next_layer + 1)
            }
            CaPhase::Advance => format!("advance: next step on layer {}", self.next_layer + 1),
        }
    }
}

impl CaPhase {
    /// The phase's name in plain words, as the viewer and the docs say it.
    pub fn name(self) -> &'static str {
        match self {
            CaPhase::LayerStart => "layer start",
            CaPhase::Probe => "probe",
            CaPhase::Cluster => "cluster",
            CaPhase::MergeSplit => "merge/split",
            CaPhase::Score => "score",
            CaPhase::Advance => "advance",
        }
    }

    /// What the phase does, in one sentence for someone new to the
    /// automaton (the seed's section 3.4).
    pub fn explanation(self) -> &'static str {
        match self {
            CaPhase::LayerStart => {
                "On a layer's first step, its bricks become active and the layer as it is becomes the best one so far."
            }
            CaPhase::Probe => {
                "Every active brick looks at its neighbours and picks the merge that gives the lowest energy."
            }
            CaPhase::Cluster => {
                "Bricks joined by their picked merges form clusters, merged together in the next phase."
            }
            CaPhase::MergeSplit => {
                "Each cluster merges where the library has the size; a brick that failed too often may split back into 1x1s."
            }
            CaPhase::Score => {
                "The layer's energy is added up; a lower one than ever before is kept as the best layer."
            }
            CaPhase::Advance => {
                "After the last step of a layer the best layer is put back and the automaton moves up a layer."
            }
        }
    }
}
