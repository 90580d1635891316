//! The palette of LEGO colours a model is painted with
//! (`config/colors/lego-solid.ron`): LDraw code, name, sRGB from the LDraw
//! colour table, and the BrickLink and Rebrickable ids of each colour.

use super::lab::{Lab, delta_e, to_lab};
use serde::{Deserialize, Serialize};

/// The name the built-in palette reports as its file.
pub const DEFAULT_PALETTE_NAME: &str = "config/colors/lego-solid.ron";

/// The palette file as written in RON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaletteFile {
    pub name: String,
    pub colors: Vec<PaletteEntry>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaletteEntry {
    /// LDraw colour code.
    pub code: u16,
    pub name: String,
    /// sRGB, 0..255 a channel.
    pub rgb: (u8, u8, u8),
    /// BrickLink colour id, for the wanted list.
    pub bricklink: u32,
    /// Rebrickable colour id, for reading Rebrickable inventories.
    pub rebrickable: u32,
}

/// One colour of a validated palette, with its CIELAB value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegoColor {
    pub code: u16,
    pub name: String,
    pub rgb: [u8; 3],
    pub bricklink: u32,
    pub rebrickable: u32,
    #[serde(skip)]
    pub lab: Lab,
}

/// The colours a sculpture may use, in file order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegoPalette {
    pub name: String,
    pub colors: Vec<LegoColor>,
}

impl LegoPalette {
    /// Builds the palette; the caller has validated the entries (at least
    /// one, no duplicate codes).
    pub fn from_entries(name: String, entries: Vec<PaletteEntry>) -> Self {
        let colors = entries
            .into_iter()
            .map(|e| {
                let rgb = [e.rgb.0, e.rgb.1, e.rgb.2];
                LegoColor {
                    code: e.code,
                    name: e.name,
                    rgb,
                    bricklink: e.bricklink,
                    rebrickable: e.rebrickable,
                    lab: to_lab(rgb),
                }
            })
            .collect();
        Self { name, colors }
    }

    pub fn get(&self, code: u16) -> Option<&LegoColor> {
        self.colors.iter().find(|c| c.code == code)
    }

    /// The palette's colour nearest to `lab` by CIEDE2000 (the first of
    /// equals), and the difference.
    pub fn nearest(&self, lab: Lab) -> (&LegoColor, f32) {
        self.nearest_among(lab, |_| true)
            .expect("a palette has at least one colour")
    }

    /// As `nearest`, among the colours `allowed` accepts.
    pub fn nearest_among(
        &self,
        lab: Lab,
        allowed: impl Fn(&LegoColor) -> bool,
    ) -> Option<(&LegoColor, f32)> {
        self.colors
            .iter()
            .filter(|c| allowed(c))
            .map(|c| (c, delta_e(lab, c.lab)))
            .fold(None, |best, (c, d)| match best {
                Some((_, bd)) if bd <= d => best,
                _ => Some((c, d)),
            })
    }

    /// Keeps only the colours with these codes, in palette order; the
    /// caller checks that every code exists.
    pub fn restricted_to(&self, codes: &[u16]) -> Self {
        Self {
            name: self.name.clone(),
            colors: self
                .colors
                .iter()
                .filter(|c| codes.contains(&c.code))
                .cloned()
                .collect(),
        }
    }

    /// The name of an LDraw code, for the outputs.
    pub fn name_of(&self, code: u16) -> &str {
        self.get(code).map_or("Unknown", |c| c.name.as_str())
    }
}
