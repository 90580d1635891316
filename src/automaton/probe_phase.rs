//! Phase 1 as a system: every active cell stores its best merge. Cells are
//! independent here, so the probe of a large layer runs in parallel when
//! configured to; each cell draws its tie-breaks from its own random
//! stream, so the result is the same either way.

use super::ecs_grid::brick_of;
use super::rules::cell_rng::{Purpose, cell_rng};
use super::rules::probe::best_merge;
use super::{CaClock, CaConfig, CaPhase, CaStep, EnergyCache, StepStats};
use crate::brick::{ActiveLayer, BestMerge, BrickColor, BrickDims, GridPos, Occupancy};
use bevy::prelude::*;

/// The fewest active cells a layer's probe hands out to threads. Below
/// it the hand-out costs more than it saves, and each thread weighs its
/// own energies: on the bunny at 64 (a few hundred cells a step) the
/// whole automaton took a median of 136 ms probing serially and 189 ms in
/// parallel, six runs each on two cores.
const PARALLEL_MIN_CELLS: usize = 1024;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(CaStep, probe.in_set(CaPhase::Probe));
}

type Cells<'w, 's> = Query<
    'w,
    's,
    (
        &'static GridPos,
        &'static BrickDims,
        &'static BrickColor,
        &'static mut BestMerge,
    ),
    With<ActiveLayer>,
>;

fn probe(
    mut cells: Cells,
    occupancy: Res<Occupancy>,
    config: Res<CaConfig>,
    clock: Res<CaClock>,
    energies: Res<EnergyCache>,
    mut stats: ResMut<StepStats>,
) {
    let grid: &Occupancy = &occupancy;
    let opt = &config.optimizer;
    let remember = config.energies_stay();
    let choose =
        |(pos, dims, color, mut best): (&GridPos, &BrickDims, &BrickColor, Mut<BestMerge>)| {
            let cell = brick_of(pos, dims, color);
            let mut known = remember.then(|| energies.0.borrow_local_mut());
            let rng = || {
                cell_rng(
                    opt.seed,
                    clock.layer,
                    clock.step,
                    cell.pos,
                    Purpose::TieBreak,
                )
            };
            best.0 = best_merge(
                grid,
                &cell,
                &config.library,
                &opt.weights,
                known.as_deref_mut(),
                rng,
            );
        };
    if opt.parallel_probe && cells.iter().len() >= PARALLEL_MIN_CELLS {
        cells.par_iter_mut().for_each(choose);
    } else {
        cells.iter_mut().for_each(choose);
    }
    let picked = cells
        .iter()
        .filter(|(_, _, _, best)| best.0.is_some())
        .count();
    (stats.picked, stats.found_none) = (picked, cells.iter().len() - picked);
}
