//! Semantic checks that RON's type checking cannot make, each pointing at
//! the field it rejects.

use super::error::{ConfigError, locate};
use super::library::{BrickLibrary, BrickType, BrickTypeId, LibraryFile, Owned, Stock};
use super::schema::{PipelineConfig, Vertical};
use crate::color::{LegoPalette, PaletteFile};
use std::path::Path;

/// The largest resolution accepted; beyond this the automaton alone would
/// run for hours, whatever the memory guard says.
pub const MAX_RESOLUTION: u32 = 2048;
/// The most time steps per layer (and failed merges before a split).
const MAX_ITERATIONS: u32 = 10_000;
/// The most connect rounds, window searches, reinforcements and bricks
/// per step.
const MAX_CONNECT_WORK: u32 = 100_000;

/// What is wrong with a resolution, and how to fix it, worded to follow
/// the name of the field or flag that gave it: the config and the command
/// line check it alike.
pub(crate) fn resolution_problem(resolution: u32) -> Option<(String, &'static str)> {
    if resolution == 0 {
        Some((
            "0 gives no voxel: the grid needs at least one".into(),
            "to the number of voxels along the longest axis, e.g. 32",
        ))
    } else if resolution > MAX_RESOLUTION {
        Some((
            format!("{resolution} is absurd (the limit is {MAX_RESOLUTION})"),
            "to at most 256 for a sculpture a person can build",
        ))
    } else {
        None
    }
}

pub fn check_pipeline(
    config: &PipelineConfig,
    file: &Path,
    source: &str,
    palette: &LegoPalette,
) -> Result<(), ConfigError> {
    let at = |key: &str| locate(source, key, 0);
    let grid = &config.grid;
    if let Some((problem, fix)) = resolution_problem(grid.resolution) {
        return Err(ConfigError::new(
            file,
            at("resolution"),
            format!("resolution {problem}"),
            format!("set grid.resolution {fix}"),
        ));
    }
    if grid.max_cells == 0 {
        return Err(ConfigError::new(
            file,
            at("max_cells"),
            "max_cells is 0: no grid would fit",
            "set grid.max_cells to a cell budget such as 134217728 (512³)",
        ));
    }
    // `isolated` as a key of its own (not the end of `remove_isolated`).
    if config.preprocess.remove_isolated.is_some() && locate(source, "isolated", 0) != (1, 1) {
        return Err(ConfigError::new(
            file,
            at("remove_isolated"),
            "both isolated and remove_isolated are given",
            "keep only `isolated: Join`, `Remove` or `Keep` (remove_isolated: true is Remove, false is Keep)",
        ));
    }
    for (name, thickness) in config.preprocess.shell.named() {
        if thickness < 0 {
            return Err(ConfigError::new(
                file,
                at(name),
                format!(
                    "shell thickness {name} is {thickness}, but a thickness cannot be negative"
                ),
                "use 0 or more voxels; the seed uses 2 on every side",
            ));
        }
    }
    let opt = &config.optimizer;
    if opt.max_iterations == 0 {
        return Err(ConfigError::new(
            file,
            at("max_iterations"),
            "max_iterations is 0: no layer would be optimized",
            "use the seed's 98",
        ));
    }
    // Every count that bounds a loop has a ceiling, so no config runs for
    // days: far past anything that changes a result.
    let counts = [
        (
            "max_iterations",
            opt.max_iterations,
            MAX_ITERATIONS,
            "the seed's 98",
        ),
        (
            "merge_fail_limit",
            opt.merge_fail_limit,
            MAX_ITERATIONS,
            "the seed's 11",
        ),
        (
            "max_rounds",
            config.connect.max_rounds,
            MAX_CONNECT_WORK,
            "500",
        ),
        (
            "max_searches",
            config.connect.max_searches,
            MAX_CONNECT_WORK,
            "300",
        ),
        (
            "max_reinforcements",
            config.connect.max_reinforcements,
            MAX_CONNECT_WORK,
            "100",
        ),
        (
            "bricks_per_step",
            config.instruct.bricks_per_step,
            MAX_CONNECT_WORK,
            "8",
        ),
    ];
    for (name, value, most, usual) in counts {
        if value > most {
            return Err(ConfigError::new(
                file,
                at(name),
                format!("{name} is {value}, over the limit of {most}"),
                format!("use at most {most}; the default is {usual}"),
            ));
        }
    }
    let weights = [
        ("num_bricks", opt.weights.num_bricks),
        ("dir_altern", opt.weights.dir_altern),
        ("same_vedge", opt.weights.same_vedge),
        ("num_conn_bricks", opt.weights.num_conn_bricks),
        ("area_conn_bricks", opt.weights.area_conn_bricks),
        ("num_distinct_color", opt.weights.num_distinct_color),
    ];
    for (name, w) in weights {
        if !w.is_finite() {
            return Err(ConfigError::new(
                file,
                at(name),
                format!("weight {name} is {w}, not a finite number"),
                "use a finite weight such as the seed's",
            ));
        }
    }
    let instruct = &config.instruct;
    if instruct.bricks_per_step == 0 {
        return Err(ConfigError::new(
            file,
            at("bricks_per_step"),
            "bricks_per_step is 0: no step could hold a brick",
            "use a handful, e.g. 8",
        ));
    }
    let known = || {
        let codes: Vec<String> = palette.colors.iter().map(|c| c.code.to_string()).collect();
        format!("use one of the palette's LDraw codes: {}", codes.join(", "))
    };
    if palette.get(instruct.default_color).is_none() {
        return Err(ConfigError::new(
            file,
            at("default_color"),
            format!(
                "default_color {} is not a colour of the palette {}",
                instruct.default_color, palette.name
            ),
            known(),
        ));
    }
    let base_color = config.stability.base_color;
    if palette.get(base_color).is_none() {
        return Err(ConfigError::new(
            file,
            at("base_color"),
            format!(
                "base_color {base_color} is not a colour of the palette {}",
                palette.name
            ),
            known(),
        ));
    }
    let color = &config.color;
    if let Some(code) = color.single
        && palette.get(code).is_none()
    {
        return Err(ConfigError::new(
            file,
            at("single"),
            format!(
                "colour {code} is not a colour of the palette {}",
                palette.name
            ),
            known(),
        ));
    }
    for code in &color.use_only {
        if palette.get(*code).is_none() {
            return Err(ConfigError::new(
                file,
                at("use_only"),
                format!(
                    "use_only names colour {code}, which the palette {} lacks",
                    palette.name
                ),
                known(),
            ));
        }
    }
    if !(color.max_substitution.is_finite() && color.max_substitution >= 0.0) {
        return Err(ConfigError::new(
            file,
            at("max_substitution"),
            format!(
                "max_substitution is {}, not a difference of 0 or more",
                color.max_substitution
            ),
            "use a CIEDE2000 bound such as 10 (about what a person notices side by side)",
        ));
    }
    Ok(())
}

/// An LDraw part number as written in a library (`3001`, or `3001.dat`)
/// without its `.dat`; `None` where it holds anything but letters, digits,
/// `-` and `_` (a newline would write lines of its own into the model).
fn ldraw_part_number(text: &str) -> Option<String> {
    let number = text
        .strip_suffix(".dat")
        .or_else(|| text.strip_suffix(".DAT"))
        .unwrap_or(text);
    let fine = !number.is_empty()
        && number.len() <= 32
        && number
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    fine.then(|| number.to_string())
}

/// The library's semantic checks, over the parts `vertical` builds with:
/// its bricks a layer high (`Bricks`), its plates (`Plates`), or both on
/// plate layers, a brick three of them (`Mixed`).
pub fn check_library(
    lib: LibraryFile,
    file: &Path,
    source: &str,
    vertical: Vertical,
) -> Result<BrickLibrary, ConfigError> {
    let at = |key: &str, nth: usize| locate(source, key, nth);
    let wants_bricks = vertical != Vertical::Plates;
    if wants_bricks && lib.bricks.is_empty() {
        return Err(ConfigError::new(
            file,
            at("bricks", 0),
            "the library has no bricks",
            "list at least a 1x1x1 brick",
        ));
    }
    if vertical != Vertical::Bricks && lib.plates.is_empty() {
        return Err(ConfigError::new(
            file,
            at("bricks", 0),
            format!("the library lists no plates, which `vertical: {vertical:?}` builds with"),
            "add a `plates:` list (see config/bricks/basic.ron), or set `vertical: Bricks` in the config's `grid`",
        ));
    }
    // The parts `vertical` builds with: (what the file calls it, its
    // number in its list, its place among the file's entries, the entry).
    let bricks_in_file = lib.bricks.len();
    let mut chosen = Vec::new();
    if wants_bricks {
        chosen.extend(
            lib.bricks
                .into_iter()
                .enumerate()
                .map(|(i, e)| ("brick", i, i, e)),
        );
    }
    if vertical != Vertical::Bricks {
        chosen.extend(
            lib.plates
                .into_iter()
                .enumerate()
                .map(|(i, e)| ("plate", i, bricks_in_file + i, e)),
        );
    }
    if chosen.len() > usize::from(u8::MAX) {
        return Err(ConfigError::new(
            file,
            at("bricks", 0),
            format!(
                "the library has {} types; at most 255 are supported",
                chosen.len()
            ),
            "remove the types you do not own",
        ));
    }
    let mut types: Vec<BrickType> = Vec::with_capacity(chosen.len());
    // What each type was called in the file, and its number in its list.
    let named: Vec<(&str, usize)> = chosen.iter().map(|&(what, nth, ..)| (what, nth)).collect();
    let mut quantities: Option<Vec<Owned>> = None;
    for (n, (what, nth, i, entry)) in chosen.into_iter().enumerate() {
        let (w, h, l) = entry.size;
        if w == 0 || h == 0 || l == 0 {
            return Err(ConfigError::new(
                file,
                at("size", i),
                format!(
                    "{what} {} has size ({w}, {h}, {l}), but no side can be 0",
                    nth + 1
                ),
                "give width, height and length of at least 1",
            ));
        }
        if w > 64 || h > 64 || l > 64 {
            return Err(ConfigError::new(
                file,
                at("size", i),
                format!(
                    "{what} {} has size ({w}, {h}, {l}); sides over 64 are not supported",
                    nth + 1
                ),
                "use real LEGO sizes",
            ));
        }
        if what == "plate" && h != 1 {
            return Err(ConfigError::new(
                file,
                at("size", i),
                format!(
                    "plate {} has size ({w}, {h}, {l}), but a plate is one high",
                    nth + 1
                ),
                "give plates a height of 1, or list a taller part under `bricks:`",
            ));
        }
        // Voxel layers and plates of its height.
        let (layers, plates) = match (what, vertical) {
            ("plate", _) => (1, 1),
            (_, Vertical::Bricks) => (h, 3 * h),
            _ => (3 * h, 3 * h),
        };
        if !(0.0..=1.0).contains(&entry.split_probability) {
            return Err(ConfigError::new(
                file,
                at("split_probability", i),
                format!(
                    "{what} {} has split_probability {}, outside [0, 1]",
                    nth + 1,
                    entry.split_probability
                ),
                "use a probability between 0 and 1",
            ));
        }
        // A library from before inventories holds quantities: all of its
        // bricks or none.
        if entry.quantity.is_some() != quantities.is_some() && n > 0 {
            return Err(ConfigError::new(
                file,
                at("size", i),
                format!(
                    "{what} {} {} but {} 1 {}",
                    nth + 1,
                    if entry.quantity.is_some() {
                        "has a quantity"
                    } else {
                        "has no quantity"
                    },
                    named[0].0,
                    if quantities.is_some() {
                        "has one"
                    } else {
                        "has none"
                    }
                ),
                "list what you own in an inventory (see config/inventories/lego-5623x2.ron) and remove the quantities from the library",
            ));
        }
        if n == 0 && entry.quantity.is_some() {
            quantities = Some(Vec::new());
        }
        if let (Some(q), Some(list)) = (entry.quantity, quantities.as_mut()) {
            list.push(Owned {
                ty: n as BrickTypeId,
                color: None,
                quantity: q,
            });
        }
        let (width, length) = (w.min(l), w.max(l));
        if let Some(prev) = types
            .iter()
            .position(|t| t.width == width && t.length == length && t.height == layers)
        {
            return Err(ConfigError::new(
                file,
                at("size", i),
                format!(
                    "{what} {} ({w}x{h}x{l}) duplicates {} {} (1x2 and 2x1 are the same type)",
                    nth + 1,
                    named[prev].0,
                    named[prev].1 + 1
                ),
                "merge the two entries and add their quantities",
            ));
        }
        let part = ldraw_part_number(&entry.part).ok_or_else(|| {
            ConfigError::new(
                file,
                at("part", i),
                format!(
                    "{what} {} has the part number {:?}, which is not an LDraw part number",
                    nth + 1,
                    entry.part
                ),
                "write the part's number as LDraw names its file, e.g. \"3001\" (letters, digits, - and _, at most 32)",
            )
        })?;
        if entry.name.chars().any(char::is_control) {
            return Err(ConfigError::new(
                file,
                at("name", i),
                format!(
                    "{what} {}'s name {:?} holds a control character",
                    nth + 1,
                    entry.name
                ),
                "write the name on one line, without tabs or other control characters",
            ));
        }
        types.push(BrickType {
            width,
            height: layers,
            plates,
            length,
            split_probability: entry.split_probability,
            part,
            name: entry.name,
        });
    }
    if !types
        .iter()
        .any(|t| t.width == 1 && t.height == 1 && t.length == 1)
    {
        return Err(ConfigError::new(
            file,
            at("bricks", 0),
            if vertical == Vertical::Bricks {
                "the library has no 1x1x1 brick, so not every voxel can be filled"
            } else {
                "the library has no 1x1 plate, so not every plate layer can be filled"
            },
            "add (size: (1, 1, 1), ...) to the library's bricks and plates",
        ));
    }
    let library = BrickLibrary::from_types(lib.name.clone(), types);
    Ok(match quantities {
        None => library,
        Some(items) => library.with_stock(Stock::Owned {
            name: lib.name,
            items,
            colors: Vec::new(),
        }),
    })
}

/// The palette's semantic checks: at least one colour, no code twice, and
/// no LDraw meta colour (16 is "the parent's colour", 24 "edge colour").
pub fn check_palette(
    file_data: PaletteFile,
    file: &Path,
    source: &str,
) -> Result<LegoPalette, ConfigError> {
    if file_data.colors.is_empty() {
        return Err(ConfigError::new(
            file,
            locate(source, "colors", 0),
            "the palette has no colours",
            "list at least one colour, e.g. (code: 15, name: \"White\", rgb: (244, 244, 244), bricklink: 1, rebrickable: 15)",
        ));
    }
    for (i, c) in file_data.colors.iter().enumerate() {
        if let Some(j) = file_data.colors[..i].iter().position(|o| o.code == c.code) {
            return Err(ConfigError::new(
                file,
                locate(source, "code", i),
                format!(
                    "colour {} ({}) has LDraw code {}, like colour {} ({})",
                    i + 1,
                    c.name,
                    c.code,
                    j + 1,
                    file_data.colors[j].name
                ),
                "give every colour its own LDraw code",
            ));
        }
        if matches!(c.code, 16 | 24) {
            return Err(ConfigError::new(
                file,
                locate(source, "code", i),
                format!(
                    "LDraw code {} is a meta colour (16: the parent's colour, 24: edge colour), not a brick colour",
                    c.code
                ),
                "use the code of a real colour from the LDraw colour table",
            ));
        }
    }
    Ok(LegoPalette::from_entries(file_data.name, file_data.colors))
}
