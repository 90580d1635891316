//! The energies one layer's time steps have weighed, kept for the layer.
//!
//! A brick's energy depends only on where it lies, its size and the bricks
//! directly above and below it (Definition 6); while every library brick
//! is one layer tall, no time step of a layer changes those. The same
//! merged brick is offered again and again in a layer: by both of the
//! cells that would make it, after a split gives back the cells it came
//! from, and by a cell whose neighbour merged elsewhere and split again. A
//! table of the energies weighed so far computes each once per layer.

use super::energy::brick_energy;
use crate::brick::{Brick, BrickGrid};
use crate::config::EnergyWeights;
use bevy::platform::collections::HashMap;
use glam::{IVec3, UVec3};

/// The energy of every brick weighed since the table was last cleared, by
/// its position and size (not its colour, which its energy does not
/// depend on). Valid only while the bricks above and below the layer stay
/// as they are: the caller clears it when a layer starts.
#[derive(Debug, Clone, Default)]
pub struct LayerEnergies {
    known: HashMap<(IVec3, UVec3), f64>,
}

impl LayerEnergies {
    /// The energy of `brick` in `grid`: the one weighed before for a brick
    /// of its position and size, or weighed now and kept.
    pub fn energy<G: BrickGrid>(
        &mut self,
        grid: &G,
        brick: &Brick,
        weights: &EnergyWeights,
    ) -> f64 {
        *self
            .known
            .entry((brick.pos, brick.dims))
            .or_insert_with(|| brick_energy(grid, brick, weights))
    }

    /// Forgets every energy (a new layer, whose neighbours differ).
    pub fn clear(&mut self) {
        self.known.clear();
    }

    /// How many bricks' energies are kept.
    pub fn len(&self) -> usize {
        self.known.len()
    }

    /// Whether none is.
    pub fn is_empty(&self) -> bool {
        self.known.is_empty()
    }
}
