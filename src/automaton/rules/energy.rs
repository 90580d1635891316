//! The local heuristic energy of a brick (the seed's Definition 6).
//!
//! Every term looks at the distinct bricks directly above and below (the
//! connectivity of Definition 2): a neighbour covering several of the
//! brick's cells counts once.

use super::inline_set::InlineSet;
use crate::brick::{Brick, BrickColor, BrickGrid};
use crate::config::EnergyWeights;
use glam::IVec3;
use serde::Serialize;

/// The six energy terms of one brick (or, summed, of a layout).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct EnergyTerms {
    /// 1 per brick.
    pub num_bricks: u32,
    /// Vertical neighbours whose long axis differs from this brick's
    /// (0 for square bricks, and square neighbours never count).
    pub dir_altern: u32,
    /// Unit edges of this brick's outline that a vertical neighbour's
    /// outline also has (a vertical cut running through both).
    pub same_vedge: u32,
    /// Distinct vertical neighbours.
    pub num_conn_bricks: u32,
    /// Their footprint areas, summed.
    pub area_conn_bricks: u32,
    /// Distinct real colours among them (the wildcard, which any colour
    /// may merge with, is not one).
    pub num_distinct_color: u32,
}

impl EnergyTerms {
    /// One plain sentence per term, in `weighted`'s order: what the viewer's
    /// inspector says beside the numbers.
    pub const MEANINGS: [&'static str; 6] = [
        "1 for the brick: a positive weight makes fewer, larger bricks better",
        "bricks above or below whose long side crosses this one's: a negative weight rewards crossing, as in masonry",
        "units of outline shared with a brick above or below, a seam through both layers (weight 0 by default, as in the seed)",
        "distinct bricks above and below: a negative weight rewards tying the layers together",
        "studs of area of those bricks: a negative weight rewards large neighbours",
        "distinct colours among those bricks",
    ];

    /// Each term as (the seed's name, count, weight), in Definition 6's order:
    /// what every table and the inspector show.
    pub fn weighted(&self, w: &EnergyWeights) -> [(&'static str, u32, f64); 6] {
        [
            ("numBricks", self.num_bricks, w.num_bricks),
            ("dirAltern", self.dir_altern, w.dir_altern),
            ("sameVedge", self.same_vedge, w.same_vedge),
            ("numConnBricks", self.num_conn_bricks, w.num_conn_bricks),
            ("areaConnBricks", self.area_conn_bricks, w.area_conn_bricks),
            (
                "numDistinctColor",
                self.num_distinct_color,
                w.num_distinct_color,
            ),
        ]
    }

    /// The weighted sum of the terms: the energy of Definition 6.
    pub fn total(&self, w: &EnergyWeights) -> f64 {
        self.weighted(w)
            .iter()
            .map(|(_, n, weight)| weight * *n as f64)
            .sum()
    }

    /// Adds another brick's terms to these.
    pub fn add(&mut self, o: &EnergyTerms) {
        self.num_bricks += o.num_bricks;
        self.dir_altern += o.dir_altern;
        self.same_vedge += o.same_vedge;
        self.num_conn_bricks += o.num_conn_bricks;
        self.area_conn_bricks += o.area_conn_bricks;
        self.num_distinct_color += o.num_distinct_color;
    }
}

/// The terms of `brick` placed in `grid` (which need not contain it: phase
/// 1 evaluates merges before making them). It runs several times per cell
/// per time step, so it looks each neighbour up once and allocates nothing
/// for the usual few neighbours.
pub fn brick_terms<G: BrickGrid>(grid: &G, brick: &Brick) -> EnergyTerms {
    terms(grid, brick, true)
}

/// [`brick_terms`], counting shared outline edges only when `seams` (else
/// `same_vedge` is 0).
fn terms<G: BrickGrid>(grid: &G, brick: &Brick, seams: bool) -> EnergyTerms {
    let below = brick.pos.y - 1;
    let above = brick.end().y;
    let own_axis = brick.long_axis();
    let mut neighbours: InlineSet<G::Key, 16> = InlineSet::new();
    let mut colors: InlineSet<BrickColor, 8> = InlineSet::new();
    let (mut dir_altern, mut area_conn_bricks) = (0, 0);
    for y in [below, above] {
        grid.footprint_runs(brick, y, |k| {
            if !neighbours.insert(k) {
                return;
            }
            let n = grid.brick(k);
            area_conn_bricks += n.area();
            if own_axis.is_some_and(|axis| n.long_axis().is_some_and(|a| a != axis)) {
                dir_altern += 1;
            }
            if n.color != BrickColor::Wildcard {
                colors.insert(n.color);
            }
        });
    }
    EnergyTerms {
        num_bricks: 1,
        dir_altern,
        same_vedge: if seams {
            same_vedges(grid, brick, below) + same_vedges(grid, brick, above)
        } else {
            0
        },
        num_conn_bricks: neighbours.len() as u32,
        area_conn_bricks,
        num_distinct_color: colors.len() as u32,
    }
}

/// Unit edges of the brick's outline at layer `y` where the brick covering
/// the inside cell stops too (the outside cell is not the same brick).
fn same_vedges<G: BrickGrid>(grid: &G, brick: &Brick, y: i32) -> u32 {
    let (p, e) = (brick.pos, brick.end());
    let mut count = 0;
    let mut check = |inside: IVec3, outside: IVec3| {
        if let Some(k) = grid.key_at(inside)
            && grid.key_at(outside) != Some(k)
        {
            count += 1;
        }
    };
    for x in p.x..e.x {
        check(IVec3::new(x, y, p.z), IVec3::new(x, y, p.z - 1));
        check(IVec3::new(x, y, e.z - 1), IVec3::new(x, y, e.z));
    }
    for z in p.z..e.z {
        check(IVec3::new(p.x, y, z), IVec3::new(p.x - 1, y, z));
        check(IVec3::new(e.x - 1, y, z), IVec3::new(e.x, y, z));
    }
    count
}

/// The energy of one brick where it lies in `grid`. Shared outline edges
/// are not counted where their weight is 0 (the default, as in the seed):
/// they cost a third of the terms' time and add nothing then.
pub fn brick_energy<G: BrickGrid>(grid: &G, brick: &Brick, weights: &EnergyWeights) -> f64 {
    terms(grid, brick, weights.same_vedge != 0.0).total(weights)
}
