//! BrickLink's XML inventory (a wanted list or a store inventory):
//! `<INVENTORY><ITEM>` with `ITEMTYPE` P, `ITEMID`, `COLOR` (BrickLink id)
//! and `MINQTY` or `QTY`. Items of other types (minifigures, sets) are
//! skipped.

use super::rebrickable::parse_quantity;
use super::{InventoryLine, LineStarts, ParsedInventory};
use crate::color::LegoPalette;
use crate::config::error::ConfigError;
use std::path::Path;

pub(super) fn parse(
    path: &Path,
    text: &str,
    palette: &LegoPalette,
) -> Result<ParsedInventory, ConfigError> {
    if let Some(offset) = nested_past(text, MAX_DEPTH) {
        return Err(ConfigError::new(
            path,
            LineStarts::new(text).position(offset),
            format!("the elements nest more than {MAX_DEPTH} deep"),
            "give a BrickLink XML inventory: <INVENTORY> holds <ITEM>s, each holding its fields",
        ));
    }
    let starts = LineStarts::new(text);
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
            starts.position(root.range().start),
            format!(
                "the root element is <{}>, not <INVENTORY>",
                root.tag_name().name()
            ),
            "give a BrickLink XML inventory",
        ));
    }
    let mut lines = Vec::new();
    for item in root.children().filter(|n| n.has_tag_name("ITEM")) {
        let at = starts.position(item.range().start);
        let child = |name: &str| {
            item.children().find(|c| c.has_tag_name(name)).map(|c| {
                (
                    c.text().unwrap_or("").trim(),
                    starts.position(c.range().start),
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

/// The deepest nesting of elements read: a BrickLink inventory nests 3
/// deep; the parser recurses, so a file nested 20,000 deep would
/// overflow the stack.
const MAX_DEPTH: usize = 64;

/// The byte offset of the first tag that opens an element deeper than
/// `limit`, found by a scan of the tags alone (comments, CDATA,
/// declarations and processing instructions skipped); `None` within it.
fn nested_past(text: &str, limit: usize) -> Option<usize> {
    let mut depth = 0usize;
    let mut at = 0;
    while let Some(found) = text[at..].find('<') {
        let start = at + found;
        let rest = &text[start..];
        let skip_to = |end: &str| rest.find(end).map_or(text.len(), |i| start + i + end.len());
        at = if rest.starts_with("<!--") {
            skip_to("-->")
        } else if rest.starts_with("<![CDATA[") {
            skip_to("]]>")
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            skip_to(">")
        } else {
            let end = skip_to(">");
            let tag = &text[start..end];
            if tag.starts_with("</") {
                depth = depth.saturating_sub(1);
            } else if !tag.ends_with("/>") {
                depth += 1;
                if depth > limit {
                    return Some(start);
                }
            }
            end
        };
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nesting_is_measured_by_tags_alone() {
        let deep = |n: usize| "<a>".repeat(n) + &"</a>".repeat(n);
        assert_eq!(nested_past(&deep(3), 3), None);
        assert_eq!(nested_past(&deep(4), 3), Some(9));
        let flat =
            "<?xml version=\"1.0\"?><!-- <a><a><a><a> --><I><![CDATA[<a><a><a>]]><B/><B/></I>";
        assert_eq!(nested_past(flat, 1), None);
    }
}
