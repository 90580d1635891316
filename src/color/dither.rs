//! Error diffusion over the surface (Floyd–Steinberg carried to voxels):
//! visible voxels are visited in layer, row, column order, and the CIELAB
//! error of each one's match is passed on to its visible neighbours that
//! come later, two parts to each face neighbour and one to each edge
//! neighbour. No randomness: the same model gives the same colours.

use super::lab::{Lab, to_lab};
use super::lego_palette::LegoPalette;
use super::paint::SurfaceSample;
use bevy::platform::collections::HashMap;
use glam::IVec3;

/// The largest error a voxel carries, per CIELAB axis: beyond it,
/// diffusion would paint stripes of a far colour across a flat patch.
const MAX_CARRIED: f32 = 40.0;

/// The LDraw code of each sample, in order, with diffused error.
pub fn dither(samples: &[SurfaceSample], palette: &LegoPalette) -> Vec<u16> {
    let mut order: Vec<usize> = (0..samples.len()).collect();
    order.sort_by_key(|&i| {
        let c = samples[i].cell;
        (c.y, c.z, c.x)
    });
    let at: HashMap<IVec3, usize> = samples
        .iter()
        .enumerate()
        .map(|(i, s)| (s.cell, i))
        .collect();
    let mut carried = vec![[0.0f32; 3]; samples.len()];
    let mut codes = vec![0u16; samples.len()];
    let later = later_neighbours();
    for &i in &order {
        let source = to_lab(samples[i].rgb);
        let [dl, da, db] = carried[i].map(|v| v.clamp(-MAX_CARRIED, MAX_CARRIED));
        let wanted = Lab::new(source.l + dl, source.a + da, source.b + db);
        let (chosen, _) = palette.nearest(wanted);
        codes[i] = chosen.code;
        let error = [
            wanted.l - chosen.lab.l,
            wanted.a - chosen.lab.a,
            wanted.b - chosen.lab.b,
        ];
        let targets: Vec<(usize, f32)> = later
            .iter()
            .filter_map(|&(d, w)| at.get(&(samples[i].cell + d)).map(|&j| (j, w)))
            .collect();
        let total: f32 = targets.iter().map(|(_, w)| w).sum();
        for (j, w) in targets {
            for (c, e) in carried[j].iter_mut().zip(error) {
                *c += e * w / total;
            }
        }
    }
    codes
}

/// Offsets of the face and edge neighbours that come later in (y, z, x)
/// order, with their weights.
fn later_neighbours() -> Vec<(IVec3, f32)> {
    let mut out = Vec::new();
    for y in -1..=1 {
        for z in -1..=1 {
            for x in -1..=1 {
                let d = IVec3::new(x, y, z);
                let manhattan = x.abs() + y.abs() + z.abs();
                let later = (y, z, x) > (0, 0, 0);
                if later && (1..=2).contains(&manhattan) {
                    out.push((d, if manhattan == 1 { 2.0 } else { 1.0 }));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{delta_e, paint_surface};
    use crate::config::Settings;

    /// A 16 × 16 wall whose grey runs from dark bluish grey (100) to near
    /// white (235) along x.
    fn gradient() -> Vec<SurfaceSample> {
        (0..16 * 16)
            .map(|i| {
                let (x, y) = (i % 16, i / 16);
                let v = (100 + x * 9) as u8;
                SurfaceSample {
                    cell: IVec3::new(x, y, 0),
                    rgb: [v, v, v],
                }
            })
            .collect()
    }

    fn mean_lab(labs: impl Iterator<Item = Lab>) -> Lab {
        let (mut sum, mut n) = ([0.0f32; 3], 0.0);
        for l in labs {
            sum[0] += l.l;
            sum[1] += l.a;
            sum[2] += l.b;
            n += 1.0;
        }
        Lab::new(sum[0] / n, sum[1] / n, sum[2] / n)
    }

    #[test]
    fn dithering_is_deterministic_and_keeps_the_mean_colour() {
        // Only white and the two neutral greys, so matching alone bands.
        let palette = Settings::embedded_default()
            .palette
            .restricted_to(&[15, 71, 72]);
        let samples = gradient();
        let a = dither(&samples, &palette);
        let b = dither(&samples, &palette);
        assert_eq!(a, b);
        let (plain, _) = paint_surface(&samples, &palette, false, None, 0.0);
        let source = mean_lab(samples.iter().map(|s| to_lab(s.rgb)));
        let mean_of = |codes: &[u16]| mean_lab(codes.iter().map(|&c| palette.get(c).unwrap().lab));
        let dithered = delta_e(source, mean_of(&a));
        let matched = delta_e(source, mean_of(&plain));
        // The stated bound: the dithered mean within 2 of the source mean,
        // and nearer to it than matching alone.
        assert!(
            dithered < 2.0,
            "dithered mean is {dithered} away, matched {matched}"
        );
        assert!(dithered < matched, "{dithered} vs {matched}");
        // It does mix: some column of one grey level gets two colours.
        let mixed = (0..16).any(|x| {
            let column: Vec<u16> = (0..16).map(|y| a[(y * 16 + x) as usize]).collect();
            column.iter().any(|&c| c != column[0])
        });
        assert!(mixed);
    }
}
