//! Every config error names the file, the line and column, and a fix.

use legolizer::config::{ConfigError, Settings};
use std::path::{Path, PathBuf};

const DEFAULT: &str = include_str!("../config/default.ron");
const LIBRARY: &str = include_str!("../config/bricks/basic.ron");
const PALETTE: &str = include_str!("../config/colors/lego-solid.ron");

/// Loads `config` text with `library` text standing in for the brick file
/// (and the shipped palette for a palette file).
fn load(config: &str, library: &str) -> Result<Settings, ConfigError> {
    load_with(config, library, PALETTE)
}

fn load_with(config: &str, library: &str, palette: &str) -> Result<Settings, ConfigError> {
    Settings::from_source(Path::new("test.ron"), config, &|name: &Path| {
        if name.to_string_lossy().contains("palette") {
            Ok((PathBuf::from("palette.ron"), palette.to_string()))
        } else {
            Ok((PathBuf::from("lib.ron"), library.to_string()))
        }
    })
}

fn config_error(config: &str) -> ConfigError {
    load(config, LIBRARY).expect_err("config should be rejected")
}

fn library_error(library: &str) -> ConfigError {
    load(DEFAULT, library).expect_err("library should be rejected")
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle in text")
        + 1
}

#[test]
fn the_shipped_config_and_library_are_valid() {
    let settings = load(DEFAULT, LIBRARY).unwrap();
    assert_eq!(settings.config.optimizer.max_iterations, 98);
    assert_eq!(settings.config.optimizer.merge_fail_limit, 11);
    assert_eq!(settings.config.optimizer.weights.num_conn_bricks, -4.0);
    assert_eq!(settings.library.types.len(), 11);
    // Without an inventory nothing is limited.
    assert_eq!(settings.library.owned_total(0), None);
    assert!(settings.palette.colors.len() >= 30);
    assert_eq!(Settings::embedded_default().config, settings.config);
}

#[test]
fn the_seed_inventory_holds_table_3_1() {
    let mut settings = Settings::embedded_default();
    let inventory =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/inventories/lego-5623x2.ron");
    settings.use_inventory(&inventory).unwrap();
    let quantities: Vec<u32> = (0..11)
        .map(|t| settings.library.owned_total(t).unwrap())
        .collect();
    assert_eq!(quantities, [128, 280, 40, 32, 20, 14, 212, 76, 76, 14, 8]);
}

#[test]
fn a_library_with_quantities_still_limits_the_bricks_and_says_where_they_go_now() {
    let sizes = ["(1, 1, 1)", "(1, 1, 2)", "(1, 1, 3)"];
    let mut old = LIBRARY.to_string();
    for (n, size) in sizes.iter().enumerate() {
        old = old.replace(
            &format!("(size: {size}, split"),
            &format!("(size: {size}, quantity: {}, split", 10 * (n + 1)),
        );
    }
    // Only three of the eleven have one: positioned at the first without.
    let e = library_error(&old);
    assert_eq!(e.line, line_of(&old, "size: (1, 1, 4)"));
    assert!(
        e.message
            .contains("brick 4 has no quantity but brick 1 has one"),
        "{e}"
    );
    assert!(e.fix.contains("inventory"), "{e}");
    // All of them: read as what the user owns, in any colour, with a warning.
    let all = old
        .lines()
        .map(|l| {
            if l.contains("(size:") && !l.contains("quantity") {
                l.replace(", split", ", quantity: 1, split")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let s = load(DEFAULT, &all).unwrap();
    assert_eq!(s.library.owned_total(1), Some(20));
    assert_eq!(s.library.owned_total(10), Some(1));
    assert!(
        s.warnings.iter().any(|w| w.contains("inventory")),
        "{:?}",
        s.warnings
    );
}

#[test]
fn a_config_without_colour_or_inventory_fields_still_loads() {
    let start = DEFAULT.find("    color: (").unwrap();
    let end = DEFAULT.find("    // The brick family").unwrap();
    let old =
        format!("{}{}", &DEFAULT[..start], &DEFAULT[end..]).replace("    inventory: None,\n", "");
    assert!(!old.contains("inventory:") && !old.contains("dither"));
    let s = load(&old, LIBRARY).unwrap();
    assert_eq!(s.config.color, legolizer::config::ColorConfig::default());
    assert_eq!(s.config.inventory, None);
}

#[test]
fn palettes_with_duplicate_or_meta_codes_are_rejected() {
    let config = DEFAULT.replace("palette: None,", "palette: Some(\"my-palette.ron\"),");
    let dup = PALETTE.replace("(code: 2, name: \"Green\"", "(code: 1, name: \"Green\"");
    let e = load_with(&config, LIBRARY, &dup).unwrap_err();
    assert_eq!(e.file, PathBuf::from("palette.ron"));
    assert_eq!(e.line, line_of(&dup, "(code: 1, name: \"Green\""));
    assert!(e.message.contains("like colour 2 (Blue)"), "{e}");
    let meta = PALETTE.replace("(code: 2, name: \"Green\"", "(code: 16, name: \"Green\"");
    let e = load_with(&config, LIBRARY, &meta).unwrap_err();
    assert!(e.message.contains("meta colour"), "{e}");
    let empty = "(name: \"none\", colors: [])";
    let e = load_with(&config, LIBRARY, empty).unwrap_err();
    assert!(e.message.contains("no colours"), "{e}");
}

#[test]
fn colour_fields_are_checked_against_the_palette() {
    let bad = DEFAULT.replace("use_only: [],", "use_only: [4, 9999],");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "use_only: [4, 9999]"));
    assert!(e.message.contains("9999"), "{e}");
    let bad = DEFAULT.replace("single: None,", "single: Some(9999),");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "single: Some(9999)"));
    let bad = DEFAULT.replace("max_substitution: 10.0,", "max_substitution: -1.0,");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "max_substitution: -1.0"));
    let subset = DEFAULT.replace("use_only: [],", "use_only: [0, 4, 15],");
    let s = load(&subset, LIBRARY).unwrap();
    let codes: Vec<u16> = s.palette.colors.iter().map(|c| c.code).collect();
    assert_eq!(codes, [0, 4, 15]);
}

#[test]
fn syntax_errors_carry_ron_positions() {
    let broken = DEFAULT.replace("resolution: 32,", "resolution: 32,,");
    let e = config_error(&broken);
    assert_eq!(e.file, PathBuf::from("test.ron"));
    assert_eq!(e.line, line_of(&broken, "resolution: 32,,"));
    assert!(
        e.to_string().starts_with(&format!("test.ron:{}:", e.line)),
        "{e}"
    );
}

#[test]
fn unknown_fields_are_rejected_with_the_allowed_names() {
    let typo = DEFAULT.replace("resolution: 32,", "resolutoin: 32,");
    let e = config_error(&typo);
    assert_eq!(e.line, line_of(&typo, "resolutoin"));
    assert!(e.message.contains("resolutoin"), "{e}");
    assert!(e.fix.contains("resolution"), "{e}");
}

#[test]
fn a_wrong_type_is_positioned() {
    let bad = DEFAULT.replace("resolution: 32,", "resolution: -3,");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "resolution: -3"));
}

#[test]
fn zero_and_absurd_resolutions_are_rejected() {
    let zero = DEFAULT.replace("resolution: 32,", "resolution: 0,");
    let e = config_error(&zero);
    assert_eq!((e.line, e.col), (line_of(&zero, "resolution: 0"), 9));
    assert!(e.message.contains("resolution 0 gives no voxel"), "{e}");
    let huge = DEFAULT.replace("resolution: 32,", "resolution: 100000,");
    let e = config_error(&huge);
    assert!(e.message.contains("absurd"), "{e}");
    assert_eq!(e.line, line_of(&huge, "resolution: 100000"));
}

#[test]
fn negative_thickness_is_rejected() {
    let bad = DEFAULT.replace("top: 2,", "top: -1,");
    let e = config_error(&bad);
    assert!(e.message.contains("top is -1"), "{e}");
    assert_eq!(e.line, line_of(&bad, "top: -1"));
}

#[test]
fn unknown_enum_variants_list_the_choices() {
    let bad = DEFAULT.replace("method: Hybrid", "method: Magic");
    let e = config_error(&bad);
    assert!(e.fix.contains("Hybrid"), "{e}");
}

#[test]
fn zero_size_bricks_are_rejected() {
    let bad = LIBRARY.replace("size: (1, 1, 3)", "size: (1, 0, 3)");
    let e = library_error(&bad);
    assert_eq!(e.file, PathBuf::from("lib.ron"));
    assert_eq!(e.line, line_of(&bad, "size: (1, 0, 3)"));
    assert!(e.message.contains("no side can be 0"), "{e}");
}

#[test]
fn duplicate_types_are_rejected_even_when_rotated() {
    let bad = LIBRARY.replace("size: (1, 1, 3)", "size: (2, 1, 1)");
    let e = library_error(&bad);
    assert_eq!(e.line, line_of(&bad, "size: (2, 1, 1)"));
    assert!(e.message.contains("duplicates brick 2"), "{e}");
}

#[test]
fn a_library_without_1x1_is_rejected() {
    let bad = LIBRARY.replace("size: (1, 1, 1)", "size: (1, 1, 10)");
    let e = library_error(&bad);
    assert!(e.message.contains("no 1x1x1 brick"), "{e}");
}

#[test]
fn probabilities_outside_the_unit_interval_are_rejected() {
    let bad = LIBRARY.replace(
        "split_probability: 0.6, part: \"3010\"",
        "split_probability: 1.5, part: \"3010\"",
    );
    let e = library_error(&bad);
    assert_eq!(e.line, line_of(&bad, "1.5"));
    assert!(e.message.contains("outside [0, 1]"), "{e}");
}

#[test]
fn missing_files_name_the_path() {
    let e = Settings::load(Path::new("no/such/config.ron")).unwrap_err();
    assert!(
        e.to_string().starts_with("no/such/config.ron: cannot read"),
        "{e}"
    );
    let dir = std::env::temp_dir().join("legolizer-config-test");
    std::fs::create_dir_all(&dir).unwrap();
    let config = DEFAULT.replace("bricks/basic.ron", "bricks/none.ron");
    std::fs::write(dir.join("c.ron"), &config).unwrap();
    let e = Settings::load(&dir.join("c.ron")).unwrap_err();
    assert!(e.to_string().contains("none.ron: cannot read"), "{e}");
    // The error points at the field that names the file.
    assert_eq!(e.line, line_of(&config, "bricks/none.ron"));
    assert!(e.fix.contains("bricks/basic.ron"), "{e}");
}

#[test]
fn instruct_fields_are_checked() {
    let bad = DEFAULT.replace("bricks_per_step: 6,", "bricks_per_step: 0,");
    let e = config_error(&bad);
    assert!(e.message.contains("bricks_per_step is 0"), "{e}");
    assert_eq!(e.line, line_of(&bad, "bricks_per_step: 0"));
    let bad = DEFAULT.replace("default_color: 71,", "default_color: 9999,");
    let e = config_error(&bad);
    assert!(e.message.contains("default_color 9999"), "{e}");
    assert!(e.fix.contains("71"), "{e}");
    assert_eq!(e.line, line_of(&bad, "default_color: 9999"));
    let bad = DEFAULT.replace("base_color: 0,", "base_color: 9999,");
    let e = config_error(&bad);
    assert!(e.message.contains("base_color 9999"), "{e}");
    assert_eq!(e.line, line_of(&bad, "base_color: 9999"));
    let bad = DEFAULT.replace("base: Auto,", "base: Pedestal,");
    let e = config_error(&bad);
    assert!(e.fix.contains("Plinth"), "{e}");
    assert_eq!(e.line, line_of(&bad, "Pedestal"));
}

#[test]
fn refine_and_connect_fields_are_typed() {
    let bad = DEFAULT.replace("l_conflicts: Anywhere,", "l_conflicts: Somewhere,");
    let e = config_error(&bad);
    assert!(e.fix.contains("Inside"), "{e}");
    assert_eq!(e.line, line_of(&bad, "Somewhere"));
    let bad = DEFAULT.replace("max_searches: 300,", "max_searches: -1,");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "max_searches: -1"));
    let bad = DEFAULT.replace("max_reinforcements: 100,", "max_reinforcements: -1,");
    let e = config_error(&bad);
    assert_eq!(e.line, line_of(&bad, "max_reinforcements: -1"));
    let bad = DEFAULT.replace("bridging: true,", "bridging: maybe,");
    let e = config_error(&bad);
    assert!(e.message.contains("boolean"), "{e}");
    assert_eq!(e.line, line_of(&bad, "bridging: maybe"));
    // A config written before the field existed names it and says to add it.
    let old = DEFAULT.replace("        bridging: true,\n", "");
    let e = config_error(&old);
    assert!(e.message.contains("bridging"), "{e}");
    assert!(e.fix.contains("add the field `bridging`"), "{e}");
}

#[test]
fn stability_fields_and_the_force_constants_file_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let lib_dir = dir.path().join("bricks");
    std::fs::create_dir_all(&lib_dir).unwrap();
    std::fs::write(lib_dir.join("basic.ron"), LIBRARY).unwrap();
    let config = dir.path().join("c.ron");
    // The shipped config with one of its stability fields changed.
    let with = |field: &str, value: &str| {
        let text = DEFAULT.replacen(
            &format!("        {field}: "),
            &format!("        {field}: {value}, // was: "),
            1,
        );
        std::fs::write(&config, text).unwrap();
        Settings::load(&config).expect_err("config should be rejected")
    };
    // A constants file that is not there: the config's field is named.
    let err = with("physics", "Some(\"phys.ron\")");
    assert!(err.file.ends_with("c.ron"), "{err}");
    assert!(err.message.contains("phys.ron"), "{err}");
    assert_eq!(
        err.line,
        line_of(&std::fs::read_to_string(&config).unwrap(), "phys.ron")
    );
    // One with a typo: its own file and line.
    let shipped = include_str!("../config/stability/stablelego.ron");
    std::fs::write(
        dir.path().join("phys.ron"),
        shipped.replace("gravity:", "gravty:"),
    )
    .unwrap();
    let err = with("physics", "Some(\"phys.ron\")");
    assert!(err.file.ends_with("phys.ron"), "{err}");
    assert_eq!(err.line, line_of(shipped, "gravity:"));
    assert!(err.fix.contains("gravity"), "{err}");
    // One whose gravity is not positive.
    std::fs::write(
        dir.path().join("phys.ron"),
        shipped.replace("gravity: 9.8", "gravity: -9.8"),
    )
    .unwrap();
    let err = with("physics", "Some(\"phys.ron\")");
    assert!(
        err.message.contains("`gravity` must be a positive number"),
        "{err}"
    );
    // A support the model does not know lists the choices.
    let err = with("support", "Floor");
    assert!(
        err.fix.contains("Table") && err.fix.contains("Baseplate"),
        "{err}"
    );
}
