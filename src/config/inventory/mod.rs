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
            if !skipped.contains(&line.part) {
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
        warnings.push(format!(
            "{}: skipped parts that are not bricks of the library: {}",
            path.display(),
            skipped.join(", ")
        ));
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

/// 1-based (line, column) of byte `offset` in `text`.
pub(crate) fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}
