//! Whether the sculpture stands on the table at every step of its build,
//! not only at the end: the lever rule on each assembly that touches the
//! table, as its bricks and the subassemblies attached so far add up.

use super::order::{BuildOrder, TableWeights};
use crate::brick::Layout;
use crate::config::{BrickLibrary, Physics};
use crate::stability::{Balance, bodies_of};

/// The steps (indices into `order.steps`) after which the assembly they
/// build stands on the table and would tip over: its centre of mass lies
/// outside what it stands on. Assemblies built off the table (held in the
/// hand until attached) are not judged.
pub fn tipping_steps(
    layout: &Layout,
    order: &BuildOrder,
    library: &BrickLibrary,
    physics: &Physics,
) -> Vec<usize> {
    let bodies = bodies_of(layout, library, physics);
    steps_that_tip(
        order,
        TableWeights {
            bodies: &bodies,
            plate_height: physics.plate_height(),
        },
    )
}

/// `tipping_steps` with the bodies already made.
pub(super) fn steps_that_tip(order: &BuildOrder, weights: TableWeights) -> Vec<usize> {
    // Each assembly's balance so far; an attached one is weighed into the
    // assembly it joins.
    let mut built: Vec<Balance> = vec![Balance::default(); order.assemblies.len()];
    let mut out = Vec::new();
    for (s, step) in order.steps.iter().enumerate() {
        let mut balance = std::mem::take(&mut built[step.assembly]);
        for &b in &step.bricks {
            balance.add(&weights.bodies[b], weights.plate_height);
        }
        for &a in &step.attaches {
            let attached = std::mem::take(&mut built[a]);
            balance.absorb(&attached);
        }
        if !balance.hull.is_empty() && !balance.stands() {
            out.push(s);
        }
        built[step.assembly] = balance;
    }
    out
}
