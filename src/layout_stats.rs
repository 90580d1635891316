//! What a layout is made of: bricks per type, the energy terms summed over
//! all bricks (the seed's Tables 4.2–4.4), and its connected components.

use crate::automaton::rules::energy::{EnergyTerms, brick_terms};
use crate::brick::Layout;
use crate::config::{BrickLibrary, EnergyWeights};
use crate::connectivity::{BrickComponents, brick_components};
use serde::Serialize;

/// Bricks of one type in a layout.
#[derive(Debug, Clone, Serialize)]
pub struct TypeCount {
    /// The type's label.
    pub label: String,
    /// Its LDraw part number.
    pub part: String,
    /// Bricks of it in the layout.
    pub used: u32,
    /// What the user owns, all colours together; `None`: unlimited.
    pub owned: Option<u32>,
}

/// What a layout is made of.
#[derive(Debug, Clone, Serialize)]
pub struct LayoutStats {
    /// Bricks.
    pub bricks: usize,
    /// Voxels they cover.
    pub voxels: u32,
    /// Bricks by type, in the library's order.
    pub per_type: Vec<TypeCount>,
    /// The energy's terms summed over the bricks.
    pub energy: EnergyTerms,
    /// Their weighted sum.
    pub total_energy: f64,
    /// Its pieces.
    pub components: BrickComponents,
}

/// What `layout` is made of, with its energy under `weights`.
pub fn layout_stats(
    layout: &Layout,
    library: &BrickLibrary,
    weights: &EnergyWeights,
) -> LayoutStats {
    let mut used = vec![0u32; library.types.len()];
    for b in &layout.bricks {
        let ty = library
            .find(b.dims)
            .expect("layout uses library sizes only");
        used[ty as usize] += 1;
    }
    let index = layout.index();
    let mut energy = EnergyTerms::default();
    for b in &layout.bricks {
        energy.add(&brick_terms(&index, b));
    }
    LayoutStats {
        bricks: layout.bricks.len(),
        voxels: layout.bricks.iter().map(|b| b.volume()).sum(),
        per_type: library
            .types
            .iter()
            .zip(used)
            .enumerate()
            .map(|(i, (t, used))| TypeCount {
                label: t.label(),
                part: t.part.clone(),
                used,
                owned: library.owned_total(i as u8),
            })
            .collect(),
        total_energy: energy.total(weights),
        energy,
        components: brick_components(layout),
    }
}

impl LayoutStats {
    /// The seed's table layout: types with counts, then each weighted term.
    pub fn table(&self, weights: &EnergyWeights) -> String {
        let mut out = String::from("type     used  owned\n");
        for t in &self.per_type {
            let owned = t.owned.map_or("-".to_string(), |o| o.to_string());
            out.push_str(&format!("{:<7} {:>5} {:>6}\n", t.label, t.used, owned));
        }
        out.push_str("energy term          count      cost\n");
        for (name, count, w) in self.energy.weighted(weights) {
            let name = format!("E_{name}");
            out.push_str(&format!("{name:<19} {count:>6} {:>9}\n", count as f64 * w));
        }
        out.push_str(&format!(
            "total energy                {:>9}\n",
            self.total_energy
        ));
        out
    }
}
