//! CIELAB and CIEDE2000 through the `palette` crate: the colour space and
//! difference in which "nearest colour" matches what a person sees.

use palette::color_difference::Ciede2000;
use palette::{FromColor, Srgb};

/// A colour in CIELAB (D65).
pub type Lab = palette::Lab;

/// The CIELAB value of an sRGB colour.
pub fn to_lab(rgb: [u8; 3]) -> Lab {
    Lab::from_color(Srgb::new(rgb[0], rgb[1], rgb[2]).into_format::<f32>())
}

/// The CIEDE2000 difference of two colours.
pub fn delta_e(a: Lab, b: Lab) -> f32 {
    a.difference(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ciede2000_matches_sharmas_test_data() {
        // Pairs 1, 7 and 17 of Sharma, Wu & Dalal (2005), Table 1.
        let pairs = [
            ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
            ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
            ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
        ];
        for ((l1, a1, b1), (l2, a2, b2), expected) in pairs {
            let d = delta_e(Lab::new(l1, a1, b1), Lab::new(l2, a2, b2));
            assert!((d - expected).abs() < 1e-3, "{d} vs {expected}");
        }
        assert!(delta_e(to_lab([255, 255, 255]), Lab::new(100.0, 0.0, 0.0)) < 0.1);
    }
}
