//! The build order: bottom-up, every prefix one connected piece.
//!
//! A breadth-first search over brick connectivity whose frontier is a
//! priority queue keyed by layer: the next brick is always the lowest one
//! that touches what is built. Lower layers are finished as soon as
//! connectivity allows, so the order does not climb a tall leg, dive down
//! the next one from the top and climb back (the seed's Figure 5.3) any
//! more than the shape forces.

use crate::brick::{BrickGrid, Layout};
use crate::connectivity::BrickComponents;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// One building step: a few bricks of one layer, placed together.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Step {
    /// Indices into the layout's bricks, in placing order.
    pub bricks: Vec<usize>,
    /// The connected component the step belongs to (0 = the largest).
    pub component: u32,
    pub layer: i32,
}

/// The order of every brick: component by component (largest first), each
/// from its lowest brick.
pub fn build_order(layout: &Layout, components: &BrickComponents) -> Vec<usize> {
    let index = layout.index();
    let n = layout.bricks.len();
    let mut placed = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for c in 0..components.count() as u32 {
        let start = components
            .bricks_of(c)
            .min_by_key(|&i| {
                let p = layout.bricks[i].pos;
                (p.y, p.z, p.x)
            })
            .expect("components are not empty");
        // (layer, discovery number, brick): lowest layer first, then FIFO.
        let mut frontier = BinaryHeap::from([Reverse((layout.bricks[start].pos.y, 0usize, start))]);
        let mut queued = vec![false; n];
        queued[start] = true;
        let mut discovered = 1;
        while let Some(Reverse((_, _, i))) = frontier.pop() {
            placed[i] = true;
            order.push(i);
            // Keys of a fresh index are the layout positions.
            for k in index.vertical_neighbours(&layout.bricks[i]) {
                let k = k as usize;
                if !queued[k] {
                    queued[k] = true;
                    frontier.push(Reverse((layout.bricks[k].pos.y, discovered, k)));
                    discovered += 1;
                }
            }
        }
    }
    debug_assert!(placed.iter().all(|&p| p));
    order
}

/// Groups the order into steps: consecutive bricks of one component and one
/// layer, each touching the step's earlier bricks side by side, at most
/// `max` per step.
pub fn group_steps(
    layout: &Layout,
    components: &BrickComponents,
    order: &[usize],
    max: usize,
) -> Vec<Step> {
    let mut steps: Vec<Step> = Vec::new();
    for &i in order {
        let b = &layout.bricks[i];
        let component = components.component_of[i];
        let joins = steps.last().is_some_and(|s| {
            s.component == component
                && s.layer == b.pos.y
                && s.bricks.len() < max
                && s.bricks.iter().any(|&j| side_by_side(&layout.bricks[j], b))
        });
        if joins {
            steps.last_mut().expect("a step").bricks.push(i);
        } else {
            steps.push(Step {
                bricks: vec![i],
                component,
                layer: b.pos.y,
            });
        }
    }
    steps
}

/// Whether two bricks of a layer touch along a side.
fn side_by_side(a: &crate::brick::Brick, b: &crate::brick::Brick) -> bool {
    let (ae, be) = (a.end(), b.end());
    let overlap = |lo1: i32, hi1: i32, lo2: i32, hi2: i32| lo1 < hi2 && lo2 < hi1;
    (ae.x == b.pos.x || be.x == a.pos.x) && overlap(a.pos.z, ae.z, b.pos.z, be.z)
        || (ae.z == b.pos.z || be.z == a.pos.z) && overlap(a.pos.x, ae.x, b.pos.x, be.x)
}
