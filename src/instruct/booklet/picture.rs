//! A picture from an id image: each brick in its colour, shaded by face,
//! edged, the step's new bricks outlined and the rest dimmed; as PNG.

use super::painter::{IdImage, Surface, decode};
use super::projection::Projection;
use std::collections::HashMap;

/// The outline around a step's new bricks (a pink no shaded LEGO colour
/// gives: no red brick's green is this low at full red).
pub const OUTLINE: [u8; 3] = [255, 40, 160];

/// The outline's width inside the silhouette, in pixels either side of
/// the rim pixel.
const OUTLINE_WIDTH: i64 = 1;

/// Paper white, behind the model.
const PAPER: [u8; 3] = [255, 255, 255];

/// How a brick is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Look {
    /// In its colour: the finished model, a part's picture, a step's new
    /// bricks.
    Full,
    /// Placed in an earlier step: faded, so the new bricks stand out.
    Dimmed,
}

/// A finished picture and how its pixels map to the grid.
#[derive(Debug, Clone)]
pub struct Picture {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// PNG, RGBA.
    pub png: Vec<u8>,
    /// Where the model's points land in it.
    pub projection: Projection,
}

/// How much light each surface gets, the top brightest.
fn shade(surface: Surface) -> f32 {
    match surface {
        Surface::Top => 1.0,
        Surface::StudTop => 1.06,
        Surface::Right => 0.78,
        Surface::StudSide => 0.7,
        Surface::Left => 0.6,
    }
}

fn mix(a: [u8; 3], b: [u8; 3], t: f32) -> [u8; 3] {
    std::array::from_fn(|k| (a[k] as f32 + (b[k] as f32 - a[k] as f32) * t).round() as u8)
}

fn luma(c: [u8; 3]) -> f32 {
    0.299 * c[0] as f32 + 0.587 * c[1] as f32 + 0.114 * c[2] as f32
}

/// Colours the id image: `color` gives a brick's sRGB, `look` how it is
/// drawn. `new_bricks`, when given, is the id image of the step's new
/// bricks alone: its silhouette's rim is drawn over everything, so a new
/// brick behind others still shows where it goes.
pub(crate) fn compose(
    ids: &IdImage,
    new_bricks: Option<&IdImage>,
    projection: Projection,
    color: impl Fn(usize) -> [u8; 3],
    look: impl Fn(usize) -> Look,
) -> Picture {
    let (w, h) = (ids.width, ids.height);
    let raw = ids.raw();
    let mut pixels = vec![PAPER; (w * h) as usize];
    for y in 0..h {
        for x in 0..w {
            let k = (y * w + x) as usize;
            let Some((b, surface)) = ids.at(x, y) else {
                continue;
            };
            let base = color(b);
            let f = shade(surface);
            let mut c: [u8; 3] = std::array::from_fn(|i| (base[i] as f32 * f).min(255.0) as u8);
            // Edges where the pixel to the right or below shows another
            // brick (strong) or another face (light): dark lines on light
            // bricks, light ones on dark bricks.
            let edge = [(x + 1, y), (x, y + 1)]
                .into_iter()
                .filter(|&(u, v)| u < w && v < h)
                .map(|(u, v)| raw[(v * w + u) as usize])
                .filter(|&o| o != raw[k])
                .map(|o| match decode(o) {
                    Some((ob, _)) if ob == b => 0.22,
                    _ => 0.5,
                })
                .fold(0.0f32, f32::max);
            if edge > 0.0 {
                let ink = if luma(base) < 70.0 {
                    [200, 200, 200]
                } else {
                    [0, 0, 0]
                };
                c = mix(c, ink, edge * 0.6);
            }
            pixels[k] = match look(b) {
                Look::Dimmed => mix(c, [236, 236, 236], 0.62),
                Look::Full => c,
            };
        }
    }
    if let Some(mask) = new_bricks {
        let inside = |x: i64, y: i64| {
            x >= 0
                && y >= 0
                && x < w as i64
                && y < h as i64
                && mask.raw()[(y as u32 * w + x as u32) as usize] != 0
        };
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let rim = inside(x, y)
                    && (-OUTLINE_WIDTH..=OUTLINE_WIDTH).any(|dy| {
                        (-OUTLINE_WIDTH..=OUTLINE_WIDTH).any(|dx| !inside(x + dx, y + dy))
                    });
                if rim {
                    pixels[(y as u32 * w + x as u32) as usize] = OUTLINE;
                }
            }
        }
    }
    let png = encode_png(w, h, &pixels);
    Picture {
        width: w,
        height: h,
        png,
        projection,
    }
}

/// PNG of an RGB image: indexed when it has at most 256 colours (a
/// picture of flat faces nearly always has; a third of the size of RGB),
/// RGB otherwise. Best compression: a booklet holds hundreds of them.
fn encode_png(width: u32, height: u32, pixels: &[[u8; 3]]) -> Vec<u8> {
    let mut index: HashMap<[u8; 3], u8> = HashMap::new();
    let mut palette: Vec<u8> = Vec::new();
    let mut indexed: Vec<u8> = Vec::with_capacity(pixels.len());
    // Pictures are mostly runs of one colour: the run's index needs no
    // look-up.
    let mut last: Option<([u8; 3], u8)> = None;
    for p in pixels {
        if let Some((c, i)) = last
            && c == *p
        {
            indexed.push(i);
            continue;
        }
        let next = index.len();
        match index.get(p) {
            Some(&i) => {
                indexed.push(i);
                last = Some((*p, i));
            }
            None if next < 256 => {
                index.insert(*p, next as u8);
                palette.extend_from_slice(p);
                indexed.push(next as u8);
                last = Some((*p, next as u8));
            }
            None => break,
        }
    }
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    let data: Vec<u8> = if indexed.len() == pixels.len() {
        encoder.set_color(png::ColorType::Indexed);
        encoder.set_palette(palette);
        indexed
    } else {
        encoder.set_color(png::ColorType::Rgb);
        pixels.iter().flatten().copied().collect()
    };
    let mut writer = encoder.write_header().expect("PNG header to memory");
    writer.write_image_data(&data).expect("PNG data to memory");
    writer.finish().expect("PNG end to memory");
    out
}
