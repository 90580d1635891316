//! The brick library: which sizes exist, how eagerly each splits, what
//! LDraw part each one is, and what stock of them the user owns (unlimited
//! unless an inventory says otherwise).

use glam::UVec3;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The library file as written in RON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LibraryFile {
    /// The library's name, as the reports show it.
    pub name: String,
    /// The brick types a layout may use.
    pub bricks: Vec<LibraryEntry>,
    /// The plates (a third of a brick high) a layout in plate layers may
    /// use; a library without them builds only in bricks.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plates: Vec<LibraryEntry>,
}

/// One brick type of a library file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LibraryEntry {
    /// width × height × length in studs and brick heights (a plate's height
    /// is 1); 1x2 and 2x1 are the same type.
    pub size: (u32, u32, u32),
    /// How many the user owns, in any colour: what libraries held before
    /// inventories. Read as an inventory, with a warning to move it to one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<u32>,
    /// The chance the automaton splits a brick of this type once it has
    /// failed too many merges (the seed's split probability).
    pub split_probability: f64,
    /// LDraw part number, e.g. "3005".
    pub part: String,
    /// The part's name, e.g. "Brick 1 x 2".
    pub name: String,
}

/// Index of a type in its library.
pub type BrickTypeId = u8;

/// One brick type, its footprint normalised so that `width <= length`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BrickType {
    /// The shorter side, in studs.
    pub width: u32,
    /// Voxel layers: brick heights on a brick grid, plates on a plate grid.
    pub height: u32,
    /// Its height in plates (3 a brick), what the force model and LDraw
    /// measure it in.
    pub plates: u32,
    /// The longer side, in studs.
    pub length: u32,
    /// The chance a brick of this type splits once it has failed too many
    /// merges.
    pub split_probability: f64,
    /// LDraw part number.
    pub part: String,
    /// The part's name.
    pub name: String,
}

impl BrickType {
    /// The seed's notation: `1x2`, `1x2x3` for a brick 3 heights tall, and
    /// `1x2 plate` for a plate.
    pub fn label(&self) -> String {
        match self.plates {
            1 => format!("{}x{} plate", self.width, self.length),
            3 => format!("{}x{}", self.width, self.length),
            p => format!("{}x{}x{}", self.width, self.length, p / 3),
        }
    }

    /// A plate, a third of a brick high.
    pub fn is_plate(&self) -> bool {
        self.plates == 1
    }

    /// Studs on top: width times length.
    pub fn area(&self) -> u32 {
        self.width * self.length
    }
}

/// How many bricks of one type (in one colour, or in any colour) the user
/// owns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Owned {
    /// The brick type.
    pub ty: BrickTypeId,
    /// An LDraw colour, or `None` for bricks of any colour.
    pub color: Option<u16>,
    /// Bricks of it the user owns.
    pub quantity: u32,
}

/// What the user owns: everything (the default, so a layout is never
/// short and the outputs say what to buy), or the bricks of an inventory.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub enum Stock {
    /// Every brick in every colour: nothing is ever short.
    #[default]
    Unlimited,
    /// The inventory's name and its bricks, at most one entry per (type,
    /// colour); a type without an entry is not owned at all. `colors` are
    /// the palette's codes, so a shortfall can name any colour.
    Owned {
        /// The inventory's name.
        name: String,
        /// Its bricks.
        items: Vec<Owned>,
        /// The palette's colour codes.
        colors: Vec<u16>,
    },
}

/// A validated library with a constant-time lookup from brick dimensions
/// (in either orientation) to type, which the automaton asks millions of
/// times per run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BrickLibrary {
    /// The library's name.
    pub name: String,
    /// The brick types, indexed by `BrickTypeId`.
    pub types: Vec<BrickType>,
    /// Shared, since every count of bricks against the stock holds it.
    #[serde(skip)]
    pub stock: Arc<Stock>,
    #[serde(skip)]
    lookup: Vec<Option<BrickTypeId>>,
    #[serde(skip)]
    extent: UVec3,
    /// Whether some height is the sum of two (`merges_vertically`), worked
    /// out once: the probe asks for every cell of every time step.
    #[serde(skip)]
    vertical_merges: bool,
}

impl BrickLibrary {
    /// Builds the lookup table, with an unlimited stock; the caller has
    /// validated the entries (non-zero sizes, no duplicates, at most 255
    /// types).
    pub fn from_types(name: String, types: Vec<BrickType>) -> Self {
        let max_side = types.iter().map(|t| t.length).max().unwrap_or(1);
        let max_height = types.iter().map(|t| t.height).max().unwrap_or(1);
        let extent = UVec3::new(max_side + 1, max_height + 1, max_side + 1);
        let mut lookup = vec![None; (extent.x * extent.y * extent.z) as usize];
        for (id, t) in types.iter().enumerate() {
            for (x, z) in [(t.width, t.length), (t.length, t.width)] {
                let idx = ((x * extent.y + t.height) * extent.z + z) as usize;
                lookup[idx] = Some(id as BrickTypeId);
            }
        }
        let heights: Vec<u32> = types.iter().map(|t| t.height).collect();
        let vertical_merges = heights
            .iter()
            .any(|a| heights.iter().any(|b| heights.contains(&(a + b))));
        Self {
            name,
            types,
            stock: Arc::new(Stock::Unlimited),
            lookup,
            extent,
            vertical_merges,
        }
    }

    /// This library with `stock` as what the user owns.
    pub fn with_stock(mut self, stock: Stock) -> Self {
        self.stock = Arc::new(stock);
        self
    }

    /// The type whose LDraw part number is `part`.
    pub fn by_part(&self, part: &str) -> Option<BrickTypeId> {
        self.types
            .iter()
            .position(|t| t.part == part)
            .map(|i| i as BrickTypeId)
    }

    /// How many of type `ty` the user owns in all colours together, or
    /// `None` when the stock is unlimited.
    pub fn owned_total(&self, ty: BrickTypeId) -> Option<u32> {
        match &*self.stock {
            Stock::Unlimited => None,
            Stock::Owned { items, .. } => Some(
                items
                    .iter()
                    .filter(|o| o.ty == ty)
                    .map(|o| o.quantity)
                    .sum(),
            ),
        }
    }

    /// The type of a brick with extent `dims` (x, y, z), if the library has it.
    #[inline]
    pub fn find(&self, dims: UVec3) -> Option<BrickTypeId> {
        if dims.x >= self.extent.x || dims.y >= self.extent.y || dims.z >= self.extent.z {
            return None;
        }
        self.lookup[((dims.x * self.extent.y + dims.y) * self.extent.z + dims.z) as usize]
    }

    /// The type `id` names.
    pub fn get(&self, id: BrickTypeId) -> &BrickType {
        &self.types[id as usize]
    }

    /// The tallest brick, which bounds how far a vertical merge can reach.
    pub fn max_height(&self) -> u32 {
        // The lookup table reaches one past the tallest (the probe asks for
        // every cell of every time step).
        self.extent.y.saturating_sub(1).max(1)
    }

    /// Plates in the height of one voxel layer: 3 on a grid of brick layers,
    /// 1 on a grid of plate layers (a library with plates).
    pub fn plates_per_layer(&self) -> u32 {
        self.types.first().map_or(3, |t| t.plates / t.height)
    }

    /// Whether two stacked bricks of one footprint can ever merge: some
    /// height is the sum of two. Plates and bricks on plate layers
    /// (heights 1 and 3) never do, so the automaton need not look down, and
    /// no cell counts a failure for a merge no library size allows.
    pub fn merges_vertically(&self) -> bool {
        self.vertical_merges
    }

    /// The largest footprint area in the library.
    pub fn max_area(&self) -> u32 {
        self.types.iter().map(BrickType::area).max().unwrap_or(1)
    }

    /// Keeps only the named types (labels such as `1x2`) and their stock;
    /// the caller checks the names exist.
    pub fn restricted_to(&self, labels: &[String]) -> Self {
        let kept: Vec<usize> = (0..self.types.len())
            .filter(|&i| labels.contains(&self.types[i].label()))
            .collect();
        let types = kept.iter().map(|&i| self.types[i].clone()).collect();
        let stock = match &*self.stock {
            Stock::Unlimited => Stock::Unlimited,
            Stock::Owned {
                name,
                items,
                colors,
            } => Stock::Owned {
                name: name.clone(),
                colors: colors.clone(),
                items: items
                    .iter()
                    .filter_map(|o| {
                        let new = kept.iter().position(|&i| i == o.ty as usize)?;
                        Some(Owned {
                            ty: new as BrickTypeId,
                            ..*o
                        })
                    })
                    .collect(),
            },
        };
        Self::from_types(self.name.clone(), types).with_stock(stock)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(width: u32, height: u32, length: u32) -> BrickType {
        BrickType {
            width,
            height,
            plates: 3 * height,
            length,
            split_probability: 0.5,
            part: String::new(),
            name: String::new(),
        }
    }

    #[test]
    fn lookup_accepts_both_orientations_and_nothing_else() {
        let lib = BrickLibrary::from_types("t".into(), vec![t(1, 1, 1), t(1, 1, 2), t(2, 1, 4)]);
        assert_eq!(lib.find(UVec3::new(1, 1, 1)), Some(0));
        assert_eq!(lib.find(UVec3::new(1, 1, 2)), Some(1));
        assert_eq!(lib.find(UVec3::new(2, 1, 1)), Some(1));
        assert_eq!(lib.find(UVec3::new(4, 1, 2)), Some(2));
        assert_eq!(lib.find(UVec3::new(2, 1, 4)), Some(2));
        assert_eq!(lib.find(UVec3::new(2, 1, 2)), None);
        assert_eq!(lib.find(UVec3::new(1, 2, 1)), None);
        assert_eq!(lib.find(UVec3::new(9, 1, 1)), None);
        assert_eq!(lib.max_area(), 8);
    }
}
