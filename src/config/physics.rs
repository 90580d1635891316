//! The force model's constants: gravity, the brick's size in millimetres,
//! the clutch capacity of a knob and what each part weighs. They live in
//! RON (`config/stability/stablelego.ron`) so a researcher can measure
//! their own bricks and rerun.

use super::error::ConfigError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The name the built-in constants report as their file.
pub const STABLELEGO_NAME: &str = "config/stability/stablelego.ron";
const STABLELEGO: &str = include_str!("../../config/stability/stablelego.ron");

/// A part's mass, by its LDraw number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartMass {
    /// LDraw part number.
    pub part: String,
    /// Its mass.
    pub grams: f64,
}

/// A plate `legolizer analyze` reads from LDraw: a third of a brick high.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlatePart {
    /// LDraw part number.
    pub part: String,
    /// Studs along x.
    pub width: u32,
    /// Studs along z.
    pub length: u32,
    /// Its mass.
    pub grams: f64,
}

/// The constants of the force model, in the units their sources give.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Physics {
    /// The constants' name, as the reports show it.
    pub name: String,
    /// m/s².
    pub gravity: f64,
    /// The distance between knobs (7.8 mm for LEGO).
    pub stud_pitch_mm: f64,
    /// A brick's height without its knob (9.6 mm for LEGO).
    pub brick_height_mm: f64,
    /// Newtons one knob's clutch holds.
    pub clutch_capacity_n: f64,
    /// The masses of the library's parts.
    pub masses: Vec<PartMass>,
    /// Grams per stud of footprint and brick of height, for parts the list
    /// does not name.
    pub fallback_grams_per_stud: f64,
    /// The plates `analyze` reads (a third of a brick tall).
    pub plates: Vec<PlatePart>,
}

impl Physics {
    /// StableLego's constants, compiled in.
    pub fn stablelego() -> Self {
        Self::parse(Path::new(STABLELEGO_NAME), STABLELEGO).expect("the shipped constants parse")
    }

    /// Parses constants from RON text read from `path`.
    pub(crate) fn parse(path: &Path, text: &str) -> Result<Self, ConfigError> {
        let physics: Self = ron::from_str(text).map_err(|e| ConfigError::from_ron(path, &e))?;
        let positive = [
            ("gravity", physics.gravity),
            ("stud_pitch_mm", physics.stud_pitch_mm),
            ("brick_height_mm", physics.brick_height_mm),
            ("clutch_capacity_n", physics.clutch_capacity_n),
            ("fallback_grams_per_stud", physics.fallback_grams_per_stud),
        ]
        .into_iter()
        .chain(physics.masses.iter().map(|m| ("masses", m.grams)))
        .chain(physics.plates.iter().map(|p| ("plates", p.grams)));
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ConfigError::new(
                    path,
                    (0, 0),
                    format!("`{field}` must be a positive number, not {value}"),
                    format!("compare with {STABLELEGO_NAME}"),
                ));
            }
        }
        Ok(physics)
    }

    /// The mass in grams of a part of LDraw number `part` (a brick or a
    /// plate) with `studs` of footprint and `plates` plates high.
    pub fn grams(&self, part: &str, studs: u32, plates: u32) -> f64 {
        let listed = self.masses.iter().find(|m| m.part == part).map(|m| m.grams);
        listed
            .or_else(|| self.plates.iter().find(|p| p.part == part).map(|p| p.grams))
            .unwrap_or(self.fallback_grams_per_stud * (studs * plates) as f64 / 3.0)
    }

    /// What one knob holds, as the mass in grams that weighs that much.
    pub fn capacity_grams(&self) -> f64 {
        self.clutch_capacity_n / self.gravity * 1000.0
    }

    /// A plate's height in stud pitches, the model's unit of length.
    pub fn plate_height(&self) -> f64 {
        self.brick_height_mm / 3.0 / self.stud_pitch_mm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_constants_are_stablelegos() {
        let p = Physics::stablelego();
        assert_eq!(p.grams("3001", 8, 3), 2.16);
        assert_eq!(p.grams("3004", 2, 3), 0.81);
        assert_eq!(p.grams("3024", 1, 1), 0.17);
        // 0.98 N at 9.8 m/s² is 100 g.
        assert!((p.capacity_grams() - 100.0).abs() < 1e-9);
        // 9.6 mm / 3 / 7.8 mm.
        assert!((p.plate_height() - 0.410_256).abs() < 1e-6);
        // Not listed: 0.36 g a stud and brick.
        assert!((p.grams("9999", 6, 6) - 4.32).abs() < 1e-9);
    }

    #[test]
    fn a_negative_mass_is_refused_with_the_field() {
        let text = STABLELEGO.replace("grams: 0.43", "grams: -0.43");
        let err = Physics::parse(Path::new("m.ron"), &text).unwrap_err();
        assert!(err.message.contains("`masses`"), "{err}");
    }
}
