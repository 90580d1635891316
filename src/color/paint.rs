//! Painting the visible voxels: each one's source colour matched to the
//! nearest palette colour by CIEDE2000, optionally with error diffusion,
//! and, when the user says which colours they own, the nearest owned
//! colour within a bound.

use super::dither::dither;
use super::lab::to_lab;
use super::lego_palette::LegoPalette;
use bevy::platform::collections::HashMap;
use glam::IVec3;

/// A visible voxel and the colour of the model where it stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SurfaceSample {
    pub cell: IVec3,
    pub rgb: [u8; 3],
}

/// What painting did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PaintStats {
    /// Visible voxels that took a colour.
    pub painted: usize,
    /// Voxels whose matched colour the user does not own, painted in the
    /// nearest owned colour instead.
    pub substitutions: usize,
}

/// The LDraw code of each sample, in order. `owned`, when given, is the
/// set of colours the user owns: a matched colour outside it becomes the
/// nearest owned one if that is within `max_substitution` (CIEDE2000) of
/// the source colour.
pub fn paint_surface(
    samples: &[SurfaceSample],
    palette: &LegoPalette,
    use_dither: bool,
    owned: Option<&[u16]>,
    max_substitution: f32,
) -> (Vec<u16>, PaintStats) {
    let mut codes = if use_dither {
        dither(samples, palette)
    } else {
        // Models have few distinct colours and many voxels: match each once.
        let mut cache: HashMap<[u8; 3], u16> = HashMap::new();
        samples
            .iter()
            .map(|s| {
                *cache
                    .entry(s.rgb)
                    .or_insert_with(|| palette.nearest(to_lab(s.rgb)).0.code)
            })
            .collect()
    };
    let mut stats = PaintStats {
        painted: samples.len(),
        ..Default::default()
    };
    if let Some(owned) = owned {
        for (code, s) in codes.iter_mut().zip(samples) {
            if owned.contains(code) {
                continue;
            }
            let source = to_lab(s.rgb);
            if let Some((c, d)) = palette.nearest_among(source, |c| owned.contains(&c.code))
                && d <= max_substitution
            {
                *code = c.code;
                stats.substitutions += 1;
            }
        }
    }
    (codes, stats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::delta_e;
    use crate::config::Settings;

    /// CIEDE2000 between each source colour and the colour it was painted.
    fn paint_errors(samples: &[SurfaceSample], codes: &[u16], palette: &LegoPalette) -> Vec<f32> {
        samples
            .iter()
            .zip(codes)
            .map(|(s, &c)| {
                palette
                    .get(c)
                    .map_or(f32::NAN, |c| delta_e(to_lab(s.rgb), c.lab))
            })
            .collect()
    }

    fn sample(x: i32, rgb: [u8; 3]) -> SurfaceSample {
        SurfaceSample {
            cell: IVec3::new(x, 0, 0),
            rgb,
        }
    }

    #[test]
    fn nearest_colours_by_ciede2000() {
        let palette = Settings::embedded_default().palette;
        let samples = [
            sample(0, [255, 0, 0]),     // pure red: LEGO Red
            sample(1, [0, 0, 0]),       // black
            sample(2, [255, 255, 255]), // white
            sample(3, [150, 150, 150]), // exactly Light Bluish Gray
            sample(4, [250, 200, 10]),  // exactly Yellow
        ];
        let (codes, stats) = paint_surface(&samples, &palette, false, None, 10.0);
        assert_eq!(codes, vec![4, 0, 15, 71, 14]);
        assert_eq!(stats.painted, 5);
        assert_eq!(stats.substitutions, 0);
        let errors = paint_errors(&samples, &codes, &palette);
        assert!(errors[3] < 1e-3 && errors[4] < 1e-3, "{errors:?}");
    }

    #[test]
    fn unowned_colours_are_substituted_within_the_bound() {
        let palette = Settings::embedded_default().palette;
        // Dark Red's own sRGB; the user owns only Red and Black.
        let samples = [sample(0, [114, 0, 18]), sample(1, [244, 244, 244])];
        let (codes, stats) = paint_surface(&samples, &palette, false, Some(&[4, 0]), 30.0);
        assert_eq!(codes[0], 4, "dark red becomes red");
        assert_eq!(codes[1], 15, "white is too far from red and black: kept");
        assert_eq!(stats.substitutions, 1);
    }
}
