//! Rebrickable's parts list export: a CSV with the columns `Part`, `Color`
//! and `Quantity` (others, such as `Is Spare`, are ignored), colours by
//! Rebrickable id.

use super::{InventoryLine, ParsedInventory};
use crate::color::LegoPalette;
use crate::config::error::ConfigError;
use std::path::Path;

pub(super) fn parse(
    path: &Path,
    text: &str,
    palette: &LegoPalette,
) -> Result<ParsedInventory, ConfigError> {
    let mut rows = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = rows.next() else {
        return Err(ConfigError::new(
            path,
            (1, 1),
            "the inventory is empty",
            "export the parts list from Rebrickable as CSV (Part,Color,Quantity)",
        ));
    };
    let names: Vec<String> = header
        .trim_start_matches('\u{feff}')
        .split(',')
        .map(|h| h.trim().trim_matches('"').to_ascii_lowercase())
        .collect();
    let column = |name: &str| {
        names.iter().position(|n| n == name).ok_or_else(|| {
            ConfigError::new(
                path,
                (1, 1),
                format!("the header has no `{name}` column"),
                "the first line must name the columns Part,Color,Quantity",
            )
        })
    };
    let (part_col, color_col, qty_col) = (column("part")?, column("color")?, column("quantity")?);
    let mut lines = Vec::new();
    for (n, row) in rows {
        let fields: Vec<&str> = row.split(',').map(|f| f.trim().trim_matches('"')).collect();
        // 1-based column of field `i`.
        let col_of = |i: usize| {
            row.split(',')
                .take(i)
                .map(|f| f.chars().count() + 1)
                .sum::<usize>()
                + 1
        };
        let field = |i: usize, what: &str| {
            fields
                .get(i)
                .copied()
                .filter(|f| !f.is_empty())
                .ok_or_else(|| {
                    ConfigError::new(
                        path,
                        (n + 1, col_of(i)),
                        format!("the row has no {what}"),
                        "every row needs Part,Color,Quantity",
                    )
                })
        };
        let part = field(part_col, "part")?;
        let color_text = field(color_col, "colour")?;
        let qty_text = field(qty_col, "quantity")?;
        let rebrickable: u32 = color_text.parse().map_err(|_| {
            ConfigError::new(
                path,
                (n + 1, col_of(color_col)),
                format!("colour `{color_text}` is not a Rebrickable colour id"),
                "use Rebrickable's numeric colour ids, e.g. 4 for red",
            )
        })?;
        let color = palette
            .colors
            .iter()
            .find(|c| c.rebrickable == rebrickable)
            .map(|c| c.code)
            .ok_or_else(|| {
                ConfigError::new(
                    path,
                    (n + 1, col_of(color_col)),
                    format!("Rebrickable colour {rebrickable} is not in the palette"),
                    "use a colour of config/colors/lego-solid.ron, or add it with its rebrickable id",
                )
            })?;
        let quantity = parse_quantity(qty_text).map_err(|m| {
            ConfigError::new(
                path,
                (n + 1, col_of(qty_col)),
                m,
                "give a whole number of 0 or more",
            )
        })?;
        lines.push(InventoryLine {
            part: part.to_string(),
            color: Some(color),
            quantity,
            at: (n + 1, col_of(part_col)),
        });
    }
    Ok(ParsedInventory {
        name: path
            .file_stem()
            .map_or("inventory".into(), |s| s.to_string_lossy().to_string()),
        lines,
        strict_parts: false,
    })
}

/// A count of bricks; negative and non-numbers are errors.
pub(super) fn parse_quantity(text: &str) -> Result<u32, String> {
    match text.parse::<i64>() {
        Ok(q) if q < 0 => Err(format!("quantity {q} is negative")),
        Ok(q) => u32::try_from(q).map_err(|_| format!("quantity {q} is absurdly large")),
        Err(_) => Err(format!("quantity `{text}` is not a whole number")),
    }
}
