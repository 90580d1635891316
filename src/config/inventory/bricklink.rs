//! BrickLink's XML inventory (a wanted list or a store inventory):
//! `<INVENTORY><ITEM>` with `ITEMTYPE` P, `ITEMID`, `COLOR` (BrickLink id)
//! and `MINQTY` or `QTY`. Items of other types (minifigures, sets) are
//! skipped.

use super::rebrickable::parse_quantity;
use super::{InventoryLine, ParsedInventory, position};
use crate::color::LegoPalette;
use crate::config::error::ConfigError;
use std::path::Path;

pub(super) fn parse(
    path: &Path,
    text: &str,
    palette: &LegoPalette,
) -> Result<ParsedInventory, ConfigError> {
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        let p = e.pos();
        ConfigError::new(
            path,
            (p.row as usize, p.col as usize),
            format!("not valid XML: {e}"),
            "export the inventory from BrickLink again",
        )
    })?;
    let root = doc.root_element();
    if !root.has_tag_name("INVENTORY") {
        return Err(ConfigError::new(
            path,
            position(text, root.range().start),
            format!(
                "the root element is <{}>, not <INVENTORY>",
                root.tag_name().name()
            ),
            "give a BrickLink XML inventory",
        ));
    }
    let mut lines = Vec::new();
    for item in root.children().filter(|n| n.has_tag_name("ITEM")) {
        let at = position(text, item.range().start);
        let child = |name: &str| {
            item.children().find(|c| c.has_tag_name(name)).map(|c| {
                (
                    c.text().unwrap_or("").trim(),
                    position(text, c.range().start),
                )
            })
        };
        if child("ITEMTYPE").is_some_and(|(t, _)| t != "P") {
            continue;
        }
        let Some((part, _)) = child("ITEMID").filter(|(p, _)| !p.is_empty()) else {
            return Err(ConfigError::new(
                path,
                at,
                "the item has no <ITEMID>",
                "every <ITEM> needs an <ITEMID> with the part number",
            ));
        };
        let color = match child("COLOR") {
            None | Some(("0", _)) => None,
            Some((id, pos)) => {
                let id: u32 = id.parse().map_err(|_| {
                    ConfigError::new(
                        path,
                        pos,
                        format!("colour `{id}` is not a BrickLink colour id"),
                        "use BrickLink's numeric colour ids, e.g. 5 for red",
                    )
                })?;
                let code = palette
                    .colors
                    .iter()
                    .find(|c| c.bricklink == id)
                    .map(|c| c.code)
                    .ok_or_else(|| {
                        ConfigError::new(
                            path,
                            pos,
                            format!("BrickLink colour {id} is not in the palette"),
                            "use a colour of config/colors/lego-solid.ron, or add it with its bricklink id",
                        )
                    })?;
                Some(code)
            }
        };
        let Some((qty, pos)) = child("MINQTY").or_else(|| child("QTY")) else {
            return Err(ConfigError::new(
                path,
                at,
                "the item has no <MINQTY> or <QTY>",
                "give each item a quantity",
            ));
        };
        let quantity = parse_quantity(qty)
            .map_err(|m| ConfigError::new(path, pos, m, "give a whole number of 0 or more"))?;
        lines.push(InventoryLine {
            part: part.to_string(),
            color,
            quantity,
            at,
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
