//! Bricks used per type against the quantities the user owns.

use crate::brick::BrickGrid;
use crate::brick::LayoutIndex;
use crate::config::{BrickLibrary, BrickTypeId};
use glam::UVec3;
use serde::Serialize;

#[derive(Debug, Clone)]
pub struct TypeCounts {
    used: Vec<i64>,
    owned: Vec<i64>,
    lookup: BrickLibrary,
}

/// A type the layout needs more of than the user owns.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Shortfall {
    pub label: String,
    pub used: u32,
    pub owned: u32,
}

impl Shortfall {
    pub fn missing(&self) -> u32 {
        self.used - self.owned
    }
}

impl TypeCounts {
    pub fn of(index: &LayoutIndex, library: &BrickLibrary) -> Self {
        let mut used = vec![0i64; library.types.len()];
        for k in index.keys() {
            let ty = library
                .find(index.brick(k).dims)
                .expect("library sizes only");
            used[ty as usize] += 1;
        }
        Self {
            used,
            owned: library.types.iter().map(|t| t.quantity as i64).collect(),
            lookup: library.clone(),
        }
    }

    pub fn has_room(&self, ty: BrickTypeId) -> bool {
        self.used[ty as usize] < self.owned[ty as usize]
    }

    pub fn spare(&self, ty: BrickTypeId) -> i64 {
        self.owned[ty as usize] - self.used[ty as usize]
    }

    pub fn over(&self, ty: BrickTypeId) -> bool {
        self.used[ty as usize] > self.owned[ty as usize]
    }

    /// These counts with every over-used type's quantity raised to its use,
    /// so that a change may keep a shortfall but never deepen it.
    pub fn allowing_current_use(&self) -> Self {
        let mut out = self.clone();
        for (o, u) in out.owned.iter_mut().zip(&self.used) {
            *o = (*o).max(*u);
        }
        out
    }

    /// These counts with no limit on any type.
    pub fn unlimited(&self) -> Self {
        let mut out = self.clone();
        out.owned.fill(i64::MAX / 2);
        out
    }

    /// Bricks beyond the quantities, summed over all types.
    pub fn excess(&self) -> i64 {
        self.used
            .iter()
            .zip(&self.owned)
            .map(|(u, o)| (u - o).max(0))
            .sum()
    }

    /// Records that bricks of `removed` sizes became bricks of `added` sizes.
    pub fn replace(&mut self, removed: &[UVec3], added: &[UVec3]) {
        for d in removed {
            self.used[self.lookup.find(*d).expect("library size") as usize] -= 1;
        }
        for d in added {
            self.used[self.lookup.find(*d).expect("library size") as usize] += 1;
        }
    }

    pub fn shortfalls(&self) -> Vec<Shortfall> {
        self.lookup
            .types
            .iter()
            .enumerate()
            .filter(|(i, _)| self.over(*i as BrickTypeId))
            .map(|(i, t)| Shortfall {
                label: t.label(),
                used: self.used[i] as u32,
                owned: t.quantity,
            })
            .collect()
    }
}
