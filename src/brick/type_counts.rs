//! Bricks used per type and colour against what the user owns.
//!
//! Bricks of a visible colour need that colour: they draw on the stock of
//! their own colour first, then on bricks owned "in any colour". Wildcard
//! bricks (hidden inside) can be any colour, so they take whatever is left
//! of their type. Without an inventory the stock is unlimited and nothing
//! is ever short.

use super::{Brick, BrickColor, BrickGrid, LayoutIndex};
use crate::config::{BrickLibrary, Stock};
use serde::Serialize;
use std::sync::Arc;

/// The stock as a dense table: per (type, slot) how many are owned. Slot 0
/// is "any colour", slot i + 1 the stock's colour i, and the last slot any
/// colour the stock does not list (owned: none).
#[derive(Debug)]
struct StockTable {
    colors: Vec<u16>,
    owned: Vec<i64>,
}

impl StockTable {
    fn slots(&self) -> usize {
        self.colors.len() + 2
    }

    fn slot(&self, color: BrickColor) -> usize {
        match color {
            BrickColor::Wildcard => 0,
            BrickColor::Ldraw(c) => self
                .colors
                .binary_search(&c)
                .map_or(self.colors.len() + 1, |i| i + 1),
        }
    }
}

/// Counts of a layout's bricks against the stock. Cheap to copy: the
/// library and the stock table are shared.
#[derive(Debug, Clone)]
pub struct TypeCounts {
    library: Arc<BrickLibrary>,
    table: Option<Arc<StockTable>>,
    /// Bricks used per (type, slot); slot 0 holds the wildcard bricks.
    used: Vec<i64>,
    /// Per type, the excess allowed without counting it (see
    /// `allowing_current_use`).
    allowance: Vec<i64>,
}

/// What a layout needs beyond the stock: `missing` bricks of one type, in
/// one colour (`None` for hidden bricks, which may be any colour).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Shortfall {
    /// The brick type's label, as the library names it.
    pub label: String,
    /// Its LDraw part number.
    pub part: String,
    /// The LDraw colour; `None` for hidden bricks.
    pub color: Option<u16>,
    /// The colour's name, once `name_colors` has looked it up.
    pub color_name: Option<String>,
    /// Bricks of this type and colour the layout uses.
    pub used: u32,
    /// Bricks of it the inventory holds.
    pub owned: u32,
    /// Bricks to buy: used less owned.
    pub missing: u32,
}

impl Shortfall {
    /// The missing bricks in words: `14 × 1x2 Red`, or `3 × 2x4 (any colour)`.
    pub fn describe(&self) -> String {
        let color = match (&self.color_name, self.color) {
            (Some(name), _) => name.clone(),
            (None, Some(code)) => format!("colour {code}"),
            (None, None) => "(any colour)".to_string(),
        };
        format!("{} × {} {color}", self.missing, self.label)
    }
}

/// Looks up the colour names of `shortfalls` in `palette`.
pub fn name_colors(shortfalls: &mut [Shortfall], palette: &crate::color::LegoPalette) {
    for s in shortfalls {
        s.color_name = s.color.and_then(|c| palette.get(c)).map(|c| c.name.clone());
    }
}

impl TypeCounts {
    /// The counts of `index`'s bricks by type and colour.
    pub fn of(index: &LayoutIndex, library: &BrickLibrary) -> Self {
        let mut counts = Self::empty(library);
        for k in index.keys() {
            counts.add(&index.brick(k), 1);
        }
        counts
    }

    /// No bricks used yet.
    pub fn empty(library: &BrickLibrary) -> Self {
        let table = match &*library.stock {
            Stock::Unlimited => None,
            Stock::Owned { items, colors, .. } => {
                let mut colors = colors.clone();
                colors.extend(items.iter().filter_map(|o| o.color));
                colors.sort_unstable();
                colors.dedup();
                let mut table = StockTable {
                    owned: Vec::new(),
                    colors,
                };
                table.owned = vec![0; library.types.len() * table.slots()];
                for o in items {
                    let slot = o.color.map_or(0, |c| table.slot(BrickColor::Ldraw(c)));
                    let at = o.ty as usize * table.slots() + slot;
                    table.owned[at] += o.quantity as i64;
                }
                Some(Arc::new(table))
            }
        };
        let slots = table.as_ref().map_or(1, |t| t.slots());
        Self {
            used: vec![0; library.types.len() * slots],
            allowance: vec![0; library.types.len()],
            table,
            library: Arc::new(library.clone()),
        }
    }

    /// The (type, slot) cell of `brick` in `used`.
    fn cell(&self, brick: &Brick) -> (usize, usize) {
        let ty = self.library.find(brick.dims).expect("library sizes only") as usize;
        match &self.table {
            None => (ty, ty),
            Some(t) => (ty, ty * t.slots() + t.slot(brick.color)),
        }
    }

    fn add(&mut self, brick: &Brick, n: i64) {
        let (_, i) = self.cell(brick);
        self.used[i] += n;
    }

    /// Bricks of type `ty` beyond the stock, with `delta` more in cell
    /// `at` of `used` (to weigh a change without making it).
    fn type_excess(&self, ty: usize, at: usize, delta: i64) -> i64 {
        let Some(t) = &self.table else {
            return 0;
        };
        let base = ty * t.slots();
        let used = |s: usize| self.used[base + s] + if base + s == at { delta } else { 0 };
        let (mut over, mut spare) = (0, 0);
        for s in 1..t.slots() {
            let d = used(s) - t.owned[base + s];
            if d > 0 {
                over += d;
            } else {
                spare -= d;
            }
        }
        let any = t.owned[base];
        let unmet_visible = (over - any).max(0);
        let left = (any - over).max(0) + spare;
        unmet_visible + (used(0) - left).max(0)
    }

    /// Whether one more `brick` keeps its type within the stock, or within
    /// the excess it was allowed.
    pub fn has_room(&self, brick: &Brick) -> bool {
        if self.table.is_none() {
            return true;
        }
        let (ty, i) = self.cell(brick);
        self.type_excess(ty, i, 1) <= self.allowance[ty]
    }

    /// Whether `brick`'s type is beyond the stock and one brick fewer like
    /// it would bring it closer.
    pub fn over(&self, brick: &Brick) -> bool {
        if self.table.is_none() {
            return false;
        }
        let (ty, i) = self.cell(brick);
        let now = self.type_excess(ty, i, 0);
        now > 0 && self.type_excess(ty, i, -1) < now
    }

    /// Whether `bricks`, added all at once, keep each of their types
    /// within its stock or allowance.
    pub fn fits(&self, bricks: &[Brick]) -> bool {
        if self.table.is_none() {
            return true;
        }
        let mut after = self.clone();
        let mut types = Vec::new();
        for b in bricks {
            after.add(b, 1);
            types.push(self.cell(b).0);
        }
        types
            .into_iter()
            .all(|t| after.type_excess(t, usize::MAX, 0) <= self.allowance[t])
    }

    /// These counts, where every type may stay as far beyond the stock as
    /// it is now but go no further: a change may keep a shortfall, never
    /// deepen it.
    pub fn allowing_current_use(&self) -> Self {
        let mut out = self.clone();
        for t in 0..out.allowance.len() {
            out.allowance[t] = self.type_excess(t, usize::MAX, 0);
        }
        out
    }

    /// These counts with no limit on any type.
    pub fn unlimited(&self) -> Self {
        let mut out = self.clone();
        out.allowance.fill(i64::MAX / 2);
        out
    }

    /// Bricks beyond the stock (and the allowance), summed over all types.
    pub fn excess(&self) -> i64 {
        (0..self.allowance.len())
            .map(|t| (self.type_excess(t, usize::MAX, 0) - self.allowance[t]).max(0))
            .sum()
    }

    /// Records that the `removed` bricks became the `added` ones.
    pub fn replace(&mut self, removed: &[Brick], added: &[Brick]) {
        for b in removed {
            self.add(b, -1);
        }
        for b in added {
            self.add(b, 1);
        }
    }

    /// What is missing, per type and colour. Visible colours draw on the
    /// "any colour" stock in colour order; hidden bricks take what is left.
    pub fn shortfalls(&self) -> Vec<Shortfall> {
        let Some(t) = &self.table else {
            return Vec::new();
        };
        let slots = t.slots();
        let mut out = Vec::new();
        for (ty, kind) in self.library.types.iter().enumerate() {
            if self.type_excess(ty, usize::MAX, 0) <= 0 {
                continue;
            }
            let base = ty * slots;
            let row = |color, used: i64, owned: i64, missing: i64| Shortfall {
                label: kind.label(),
                part: kind.part.clone(),
                color,
                color_name: None,
                used: used as u32,
                owned: owned.max(0) as u32,
                missing: missing as u32,
            };
            let mut any = t.owned[base];
            let mut spare = 0;
            for s in 1..slots {
                let (used, owned) = (self.used[base + s], t.owned[base + s]);
                let over = used - owned;
                if over <= 0 {
                    spare -= over;
                    continue;
                }
                let take = over.min(any);
                any -= take;
                if over > take {
                    out.push(row(t.colors.get(s - 1).copied(), used, owned, over - take));
                }
            }
            let wild = self.used[base];
            let missing = wild - any - spare;
            if missing > 0 {
                out.push(row(None, wild, any + spare, missing));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Owned, Settings};

    fn brick(x: i32, dims: [u32; 3], color: BrickColor) -> Brick {
        Brick {
            color,
            ..Brick::wildcard([x, 0, 0], dims)
        }
    }

    #[test]
    fn visible_colours_need_their_own_stock_and_hidden_bricks_take_the_rest() {
        let lib = Settings::embedded_default().library;
        let one = lib.find(glam::UVec3::ONE).unwrap();
        // 2 red 1x1, 1 blue 1x1, 1 1x1 in any colour.
        let lib = lib.with_stock(Stock::Owned {
            name: "test".into(),
            colors: vec![1, 4],
            items: vec![
                Owned {
                    ty: one,
                    color: Some(4),
                    quantity: 2,
                },
                Owned {
                    ty: one,
                    color: Some(1),
                    quantity: 1,
                },
                Owned {
                    ty: one,
                    color: None,
                    quantity: 1,
                },
            ],
        });
        let (red, blue, wild) = (
            BrickColor::Ldraw(4),
            BrickColor::Ldraw(1),
            BrickColor::Wildcard,
        );
        let mut counts = TypeCounts::empty(&lib);
        let unit = |x, c| brick(x, [1, 1, 1], c);
        counts.replace(&[], &[unit(0, red), unit(1, red), unit(2, red)]);
        // The third red takes the any-colour brick.
        assert_eq!(counts.excess(), 0);
        assert!(counts.has_room(&unit(3, blue)), "one blue is owned");
        assert!(
            !counts.has_room(&unit(3, red)),
            "no red left, nor any-colour"
        );
        counts.replace(&[], &[unit(3, wild)]);
        // A hidden brick takes the spare blue.
        assert_eq!(counts.excess(), 0);
        counts.replace(&[], &[unit(4, red), unit(5, wild)]);
        assert_eq!(counts.excess(), 2);
        let short = counts.shortfalls();
        assert_eq!(short.len(), 2, "{short:?}");
        assert_eq!((short[0].color, short[0].missing), (Some(4), 1));
        assert_eq!((short[1].color, short[1].missing), (None, 1));
        // One red or one hidden brick fewer would each lower the excess.
        assert!(counts.over(&unit(0, red)) && counts.over(&unit(0, wild)));
        let allowed = counts.allowing_current_use();
        assert_eq!(allowed.excess(), 0);
        assert!(!allowed.has_room(&unit(6, red)));
        assert!(allowed.unlimited().has_room(&unit(6, red)));
    }

    #[test]
    fn the_default_stock_is_unlimited() {
        let lib = Settings::embedded_default().library;
        let mut counts = TypeCounts::empty(&lib);
        let many: Vec<Brick> = (0..10_000)
            .map(|x| brick(x, [2, 1, 4], BrickColor::Ldraw(4)))
            .collect();
        counts.replace(&[], &many);
        assert_eq!(counts.excess(), 0);
        assert!(counts.shortfalls().is_empty());
    }
}
