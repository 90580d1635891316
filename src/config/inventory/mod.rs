//! What the user owns, read from the project's RON, a Rebrickable parts
//! CSV or a BrickLink XML inventory, and folded into the library's stock.
//! Each format names parts by number and colours by its own ids; every
//! problem is an error positioned in the file.

mod bricklink;
mod rebrickable;
mod ron_file;

use super::error::ConfigError;
use super::library::{BrickLibrary, Owned, Stock};
use crate::color::LegoPalette;
use std::path::Path;

/// One line of an inventory, before it is checked against the library.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct InventoryLine {
    pub part: String,
    /// An LDraw colour, or `None` for any colour.
    pub color: Option<u16>,
    pub quantity: u32,
    /// 1-based line and column in the file.
    pub at: (usize, usize),
}

/// A parsed inventory: its name, its lines, and parts it skipped.
pub(crate) struct ParsedInventory {
    pub name: String,
    pub lines: Vec<InventoryLine>,
    /// Whether a part the library does not have is an error (the project's
    /// own format) or skipped with a warning (exports of whole sets hold
    /// plates, tiles and the like).
    pub strict_parts: bool,
}

/// Reads the inventory at `path` (by extension: `.ron`, `.csv`, `.xml`)
/// and returns the stock it describes, with warnings for what it skipped.
pub fn load_inventory(
    path: &Path,
    library: &BrickLibrary,
    palette: &LegoPalette,
) -> Result<(Stock, Vec<String>), ConfigError> {
    let text = super::load::read_text(path)?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let parsed = match ext.as_deref() {
        Some("ron") => ron_file::parse(path, &text)?,
        Some("csv") => rebrickable::parse(path, &text, palette)?,
        Some("xml") => bricklink::parse(path, &text, palette)?,
        _ => {
            return Err(ConfigError::new(
                path,
                (0, 0),
                "unknown inventory format",
                "name the file .ron (Legolizer), .csv (Rebrickable parts list) or .xml (BrickLink)",
            ));
        }
    };
    resolve(path, parsed, library, palette)
}

/// Checks every line against the library and palette and sums the lines
/// of the same part and colour.
pub(crate) fn resolve(
    path: &Path,
    parsed: ParsedInventory,
    library: &BrickLibrary,
    palette: &LegoPalette,
) -> Result<(Stock, Vec<String>), ConfigError> {
    let mut items: Vec<Owned> = Vec::new();
    let mut skipped: Vec<String> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for line in parsed.lines {
        let Some(ty) = library.by_part(&line.part) else {
            if parsed.strict_parts {
                let known: Vec<&str> = library.types.iter().map(|t| t.part.as_str()).collect();
                return Err(ConfigError::new(
                    path,
                    line.at,
                    format!("part {} is not a brick of the library", line.part),
                    format!("use the library's parts: {}", known.join(", ")),
                ));
            }
            if seen.insert(line.part.clone()) {
                skipped.push(line.part);
            }
            continue;
        };
        if let Some(code) = line.color
            && palette.get(code).is_none()
        {
            return Err(ConfigError::new(
                path,
                line.at,
                format!("LDraw colour {code} is not in the palette {}", palette.name),
                "use a colour of config/colors/lego-solid.ron, or add it to your palette",
            ));
        }
        match items
            .iter_mut()
            .find(|o| o.ty == ty && o.color == line.color)
        {
            Some(o) => o.quantity = o.quantity.saturating_add(line.quantity),
            None => items.push(Owned {
                ty,
                color: line.color,
                quantity: line.quantity,
            }),
        }
    }
    let mut warnings = Vec::new();
    if !skipped.is_empty() {
        warnings.push(skipped_warning(path, &skipped));
    }
    let colors = palette.colors.iter().map(|c| c.code).collect();
    Ok((
        Stock::Owned {
            name: parsed.name,
            items,
            colors,
        },
        warnings,
    ))
}

/// Where each line of a text starts, to turn byte offsets into 1-based
/// (line, column) positions in logarithmic time, however many items a file
/// has.
pub(crate) struct LineStarts<'a> {
    text: &'a str,
    starts: Vec<usize>,
}

impl<'a> LineStarts<'a> {
    pub fn new(text: &'a str) -> Self {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Self { text, starts }
    }

    /// 1-based (line, column) of byte `offset`.
    pub fn position(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.starts.partition_point(|&s| s <= offset);
        let start = self.starts[line - 1];
        let col = self
            .text
            .get(start..offset)
            .map_or(0, |l| l.chars().count())
            + 1;
        (line, col)
    }
}

/// The most skipped parts a warning names; the rest are counted.
const SKIPPED_NAMED: usize = 20;

/// The warning for parts an inventory names that the library lacks: the
/// first few by name, then how many more.
fn skipped_warning(path: &Path, skipped: &[String]) -> String {
    let named = skipped[..skipped.len().min(SKIPPED_NAMED)].join(", ");
    let more = match skipped.len().saturating_sub(SKIPPED_NAMED) {
        0 => String::new(),
        n => format!(" and {n} more"),
    };
    format!(
        "{}: skipped {} parts that are not bricks of the library: {named}{more}",
        path.display(),
        skipped.len()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_lines_and_characters_from_1() {
        let lines = LineStarts::new("ab\nçd\n\nx");
        assert_eq!(lines.position(0), (1, 1));
        assert_eq!(lines.position(1), (1, 2));
        assert_eq!(lines.position(3), (2, 1));
        assert_eq!(lines.position(5), (2, 2));
        assert_eq!(lines.position(7), (3, 1));
        assert_eq!(lines.position(8), (4, 1));
        assert_eq!(lines.position(99), (4, 2));
    }

    #[test]
    fn a_long_list_of_skipped_parts_is_cut_with_a_count() {
        let parts: Vec<String> = (0..25).map(|i| format!("p{i}")).collect();
        let w = skipped_warning(Path::new("i.csv"), &parts);
        assert!(w.starts_with("i.csv: skipped 25 parts"), "{w}");
        assert!(w.ends_with("p19 and 5 more"), "{w}");
        assert!(!w.contains("p20"), "{w}");
    }
}
