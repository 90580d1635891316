//! Phase 1 as a system: every active cell stores its best merge. Cells are
//! independent here, so the probe runs in parallel when configured to;
//! each cell draws its tie-breaks from its own random stream, so the result
//! is the same either way.

use super::ecs_grid::brick_of;
use super::rules::cell_rng::{Purpose, cell_rng};
use super::rules::probe::best_merge;
use super::{CaClock, CaConfig, CaPhase, CaStep, EnergyCache, StepStats};
use crate::brick::{ActiveLayer, BestMerge, BrickColor, BrickDims, GridPos, Occupancy};
use bevy::prelude::*;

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
    if opt.parallel_probe {
        cells.par_iter_mut().for_each(choose);
    } else {
        cells.iter_mut().for_each(choose);
    }
    let (mut picked, mut found_none) = (0, 0);
    for (_, _, _, best) in &cells {
        if best.0.is_some() {
            picked += 1;
        } else {
            found_none += 1;
        }
    }
    (stats.picked, stats.found_none) = (picked, found_none);
}
