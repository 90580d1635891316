//! The project's own inventory format:
//!
//! ```ron
//! (
//!     name: "My bricks",
//!     bricks: [
//!         (part: "3005", quantity: 128),           // any colour
//!         (part: "3004", color: 4, quantity: 20),  // LDraw colour 4, red
//!     ],
//! )
//! ```

use super::rebrickable::parse_quantity;
use super::{InventoryLine, ParsedInventory};
use crate::config::error::{ConfigError, locate};
use serde::Deserialize;
use std::path::Path;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InventoryFile {
    name: String,
    bricks: Vec<Entry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    part: String,
    #[serde(default)]
    color: Option<u16>,
    /// Signed, so a negative count gets its own message.
    quantity: i64,
}

pub(super) fn parse(path: &Path, text: &str) -> Result<ParsedInventory, ConfigError> {
    let file: InventoryFile = crate::config::load::implicit_some()
        .from_str(text)
        .map_err(|e| ConfigError::from_ron(path, &e))?;
    let lines = file
        .bricks
        .into_iter()
        .enumerate()
        .map(|(i, e)| {
            let quantity = parse_quantity(&e.quantity.to_string()).map_err(|m| {
                ConfigError::new(
                    path,
                    locate(text, "quantity", i),
                    m,
                    "give a whole number of 0 or more",
                )
            })?;
            Ok(InventoryLine {
                part: e.part,
                color: e.color,
                quantity,
                at: locate(text, "part", i),
            })
        })
        .collect::<Result<_, ConfigError>>()?;
    Ok(ParsedInventory {
        name: file.name,
        lines,
        strict_parts: true,
    })
}
