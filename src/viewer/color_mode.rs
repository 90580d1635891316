//! How bricks are coloured: their own colour, the model's colour before
//! matching and how far the match is from it, or a view that teaches
//! something (connected components, failed merges, risk, layer, clusters).

use crate::brick::BrickColor;
use crate::color::LegoPalette;
use bevy::prelude::*;

#[derive(Resource, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum ColorMode {
    #[default]
    Brick,
    /// The model's own colour where each brick stands, before matching
    /// (the mean over its painted voxels).
    Source,
    /// CIEDE2000 from the model's colour to the brick's, blue (0) to red (20
    /// or more).
    ColorError,
    /// Largest component grey, the others by size on a jet map (the seed's figures).
    Component,
    /// Failed merges, blue (none) to red (at the split limit).
    Failures,
    /// Risk of disconnection, blue (low) to red (high).
    Risk,
    /// Layer, on a jet map from the bottom up.
    Layer,
    /// Phase 2's potential mergeable clusters.
    Clusters,
    /// The stability stage's share of clutch each brick's most used joint
    /// needs: black (none) to red (all), white over capacity or not held.
    Stress,
}

impl ColorMode {
    pub const ALL: [ColorMode; 9] = [
        ColorMode::Brick,
        ColorMode::Source,
        ColorMode::ColorError,
        ColorMode::Component,
        ColorMode::Failures,
        ColorMode::Risk,
        ColorMode::Layer,
        ColorMode::Clusters,
        ColorMode::Stress,
    ];

    pub fn label(self) -> &'static str {
        match self {
            ColorMode::Brick => "brick colour",
            ColorMode::Source => "model colour (before matching)",
            ColorMode::ColorError => "colour error (CIEDE2000)",
            ColorMode::Component => "connected component",
            ColorMode::Failures => "failed merges",
            ColorMode::Risk => "risk of disconnection",
            ColorMode::Layer => "layer",
            ColorMode::Clusters => "merge clusters",
            ColorMode::Stress => "stress (share of clutch)",
        }
    }

    /// What the colours mean, for the legend under the chooser.
    pub fn legend(self) -> &'static str {
        match self {
            ColorMode::Brick => {
                "each brick in its LEGO colour; hidden bricks, which may be any colour, in the default colour"
            }
            ColorMode::Source => "the model's own colour where each brick stands, before matching",
            ColorMode::ColorError => {
                "how far the LEGO colour is from the model's: blue exact, red 20 CIEDE2000 or more"
            }
            ColorMode::Component => {
                "the largest connected piece grey; every other piece its own colour, smaller toward red"
            }
            ColorMode::Failures => {
                "failed merges of each brick: blue none, red at the limit where it may split"
            }
            ColorMode::Risk => "risk of breaking apart: blue low, red high",
            ColorMode::Layer => "the layer, blue at the bottom to red at the top",
            ColorMode::Clusters => {
                "phase 2's clusters, each its own colour; dark grey: not in the active layer"
            }
            ColorMode::Stress => {
                "share of its clutch a brick's most loaded joint needs: black none, red all, white past it"
            }
        }
    }
}

/// The jet colour map on [0, 1]: blue, cyan, yellow, red.
pub fn jet(t: f32) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0);
    let channel =
        |offset: f32| ((1.5 - (4.0 * t - offset).abs()).clamp(0.0, 1.0) * 255.0).round() as u8;
    [channel(3.0), channel(2.0), channel(1.0)]
}

/// A brick's own colour from the palette; the wildcard shows as the default
/// colour.
pub fn brick_rgb(color: BrickColor, default_color: u16, palette: &LegoPalette) -> [u8; 3] {
    let code = match color {
        BrickColor::Ldraw(c) => c,
        BrickColor::Wildcard => default_color,
    };
    palette.get(code).map_or([160, 165, 169], |c| c.rgb)
}

/// Component `rank` of `count` (0 = largest): grey, else jet by size order,
/// smaller parts toward red.
pub fn component_rgb(rank: u32, count: usize) -> [u8; 3] {
    if rank == 0 {
        return [170, 170, 170];
    }
    jet(rank as f32 / (count.max(2) - 1) as f32)
}

/// A stable, distinct colour per index (clusters), kept off the map's dark
/// ends, so no cluster reads as "nothing".
pub fn index_rgb(i: usize) -> [u8; 3] {
    let golden = 0.618_034_f32;
    jet(0.15 + 0.75 * ((i as f32 + 1.0) * golden).fract())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jet_runs_blue_to_red() {
        assert_eq!(jet(0.0), [0, 0, 128]);
        assert_eq!(jet(1.0), [128, 0, 0]);
        let mid = jet(0.5);
        assert!(mid[1] == 255, "{mid:?}");
        assert_eq!(component_rgb(0, 5), [170, 170, 170]);
        assert_ne!(component_rgb(1, 5), component_rgb(4, 5));
        // No cluster is navy: every one has a bright channel.
        assert!((0..50).all(|i| index_rgb(i).iter().any(|&c| c >= 200)));
    }
}
