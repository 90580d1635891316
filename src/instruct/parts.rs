//! The parts list (CSV) and the BrickLink XML wanted list.

use crate::brick::{BrickColor, Layout};
use crate::color::LegoPalette;
use crate::config::BrickLibrary;
use std::collections::BTreeMap;
use std::fmt::Write;

/// One line of the parts list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PartCount {
    /// LDraw part number.
    pub part: String,
    /// The part's name.
    pub name: String,
    /// LDraw colour code.
    pub ldraw_color: u16,
    /// The colour's name.
    pub color_name: String,
    /// BrickLink's id of the colour (0, "not applicable", if unknown).
    pub bricklink_color: u32,
    /// How many.
    pub quantity: u32,
}

/// Bricks grouped by part and colour, in library order; hidden bricks
/// (the wildcard) count as `default_color`.
pub fn part_counts(
    layout: &Layout,
    library: &BrickLibrary,
    palette: &LegoPalette,
    default_color: u16,
) -> Vec<PartCount> {
    let mut counts: BTreeMap<(u8, u16), u32> = BTreeMap::new();
    for b in &layout.bricks {
        let ty = library.find(b.dims).expect("library size");
        let color = match b.color {
            BrickColor::Ldraw(c) => c,
            BrickColor::Wildcard => default_color,
        };
        *counts.entry((ty, color)).or_default() += 1;
    }
    counts
        .into_iter()
        .map(|((ty, color), quantity)| {
            let t = library.get(ty);
            let known = palette.get(color);
            PartCount {
                part: t.part.clone(),
                name: t.name.clone(),
                ldraw_color: color,
                color_name: known.map_or("Unknown".to_string(), |c| c.name.clone()),
                bricklink_color: known.map_or(0, |c| c.bricklink),
                quantity,
            }
        })
        .collect()
}

/// A CSV field, on one line (control characters become spaces), quoted
/// where it holds a comma or a quote.
fn csv_field(s: &str) -> String {
    let s = crate::ldraw_format::one_line(s);
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// The parts list as CSV, one row per part and colour.
pub fn to_csv(parts: &[PartCount]) -> String {
    let mut out = String::from("part,name,color,ldraw_color,bricklink_color,quantity\n");
    for p in parts {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{}",
            csv_field(&p.part),
            csv_field(&p.name),
            csv_field(&p.color_name),
            p.ldraw_color,
            p.bricklink_color,
            p.quantity
        );
    }
    out
}

/// XML character data: escaped, on one line (control characters, which
/// XML 1.0 forbids, become spaces).
fn xml_text(s: &str) -> String {
    crate::ldraw_format::one_line(s)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The parts list as a BrickLink wanted list (XML), for buying them.
pub fn to_bricklink_xml(parts: &[PartCount]) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<INVENTORY>\n");
    for p in parts {
        let color = p.bricklink_color;
        let _ = writeln!(
            out,
            "  <ITEM>\n    <ITEMTYPE>P</ITEMTYPE>\n    <ITEMID>{}</ITEMID>\n    <COLOR>{color}</COLOR>\n    <MINQTY>{}</MINQTY>\n  </ITEM>",
            xml_text(&p.part),
            p.quantity
        );
    }
    out.push_str("</INVENTORY>\n");
    out
}
