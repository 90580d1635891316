//! Reading and validating a config file and the files it names: the brick
//! library, the colour palette and the inventory.

use super::error::ConfigError;
use super::inventory::load_inventory;
use super::library::{BrickLibrary, LibraryFile, Stock};
use super::physics::Physics;
use super::schema::{PipelineConfig, Vertical};
use super::validate::{check_library, check_palette, check_pipeline};
use crate::color::{DEFAULT_PALETTE_NAME, LegoPalette, PaletteFile};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The name the built-in default config reports as its file.
pub const DEFAULT_CONFIG_NAME: &str = "config/default.ron";
const DEFAULT_CONFIG: &str = include_str!("../../config/default.ron");
const DEFAULT_LIBRARY_NAME: &str = "bricks/basic.ron";
const DEFAULT_LIBRARY: &str = include_str!("../../config/bricks/basic.ron");
const DEFAULT_PALETTE: &str = include_str!("../../config/colors/lego-solid.ron");

/// A validated pipeline config together with its brick library (and what
/// the user owns of it) and its colour palette.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Settings {
    /// The pipeline's parameters.
    pub config: PipelineConfig,
    /// The brick library, with the inventory's stock.
    pub library: BrickLibrary,
    /// The colours a sculpture may use (`color.use_only` applied).
    pub palette: LegoPalette,
    /// Every colour of the palette file, for naming any LDraw code.
    pub full_palette: LegoPalette,
    /// Where the config was read from (what relative paths start from).
    pub config_path: PathBuf,
    /// Where the library was read from.
    pub library_path: PathBuf,
    /// The library's text, to read it again for another `grid.vertical`.
    #[serde(skip)]
    library_source: Arc<str>,
    /// Where the palette was read from, or the built-in one's name.
    pub palette_path: PathBuf,
    /// Where the inventory was read from; `None`: unlimited.
    pub inventory_path: Option<PathBuf>,
    /// What loading skipped without failing, for the user to read.
    pub warnings: Vec<String>,
    /// Only the object (OBJ group, glTF node, `.vox` model) of this name,
    /// as `--object` says; `None` loads the whole model.
    pub object: Option<String>,
    /// Whether files the model names are read only inside its folder, as
    /// `--confine` says.
    pub confine: bool,
    /// The force model's constants (`stability.physics`).
    pub physics: Physics,
}

/// Reads a file a config names: its location and text.
type ReadNamed<'a> = dyn Fn(&Path) -> Result<(PathBuf, String), ConfigError> + 'a;

impl Settings {
    /// The config shipped in `config/default.ron`, compiled into the binary
    /// so the tool runs from any directory.
    pub fn embedded_default() -> Self {
        let path = Path::new(DEFAULT_CONFIG_NAME);
        Self::from_source(path, DEFAULT_CONFIG, &|name: &Path| {
            if name == Path::new(DEFAULT_LIBRARY_NAME) {
                Ok((
                    PathBuf::from("config").join(DEFAULT_LIBRARY_NAME),
                    DEFAULT_LIBRARY.to_string(),
                ))
            } else {
                read_named(&PathBuf::from("config").join(name))
            }
        })
        .expect("the embedded default config is valid")
    }

    /// Loads `path` and the files it names (relative to the config file).
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let source = read_text(path)?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_source(path, &source, &|name: &Path| read_named(&dir.join(name)))
    }

    /// Parses config text; `read` resolves the files it names to their
    /// location and text.
    pub fn from_source(path: &Path, source: &str, read: &ReadNamed) -> Result<Self, ConfigError> {
        // Implicit `Some`, so `remove_isolated: true` of an older config (and
        // `palette: "file.ron"`) read without `Some(…)`.
        let config: PipelineConfig = implicit_some()
            .from_str(source)
            .map_err(|e| ConfigError::from_ron(path, &e))?;
        let (library_path, library_source) = read(&config.bricks).map_err(|mut e| {
            e.fix = format!(
                "{}; the shipped library is bricks/basic.ron (what you own goes in an inventory, e.g. inventories/lego-5623x2.ron)",
                e.fix
            );
            e.at_field(path, source, "bricks")
        })?;
        let mut library = parse_library(&library_path, &library_source, config.grid.vertical)?;
        let mut warnings = Vec::new();
        let (palette_path, full_palette) = match &config.color.palette {
            None => (
                PathBuf::from(DEFAULT_PALETTE_NAME),
                parse_palette(Path::new(DEFAULT_PALETTE_NAME), DEFAULT_PALETTE)?,
            ),
            Some(p) => {
                let (at, text) = read(p).map_err(|e| e.at_field(path, source, "palette"))?;
                let palette = parse_palette(&at, &text)?;
                (at, palette)
            }
        };
        check_pipeline(&config, path, source, &full_palette)?;
        let physics = match &config.stability.physics {
            None => Physics::stablelego(),
            Some(p) => {
                let (at, text) = read(p).map_err(|e| e.at_field(path, source, "physics"))?;
                Physics::parse(&at, &text)?
            }
        };
        let mut config = config;
        // An older config's `remove_isolated` becomes the `isolated` it means.
        config.preprocess.isolated = config.preprocess.isolated();
        config.preprocess.remove_isolated = None;
        if matches!(&*library.stock, Stock::Owned { .. }) {
            warnings.push(format!(
                "{}: the library's quantities are read as an inventory of bricks in any colour; move them to an inventory file (see config/inventories/lego-5623x2.ron) and name it with `inventory:` or --inventory",
                library_path.display()
            ));
            library = with_palette_colors(library, &full_palette);
        }
        let palette = if config.color.use_only.is_empty() {
            full_palette.clone()
        } else {
            full_palette.restricted_to(&config.color.use_only)
        };
        let mut settings = Self {
            config,
            library,
            palette,
            full_palette,
            config_path: path.to_path_buf(),
            library_path,
            library_source: library_source.into(),
            palette_path,
            inventory_path: None,
            warnings,
            object: None,
            confine: false,
            physics,
        };
        if let Some(inventory) = settings.config.inventory.clone() {
            let (at, _) = read(&inventory).map_err(|e| e.at_field(path, source, "inventory"))?;
            settings.use_inventory(&at)?;
        }
        Ok(settings)
    }

    /// Builds in `vertical` (bricks, plates or both) instead: the library
    /// is read again for the parts it brings, and the inventory again for
    /// their stock.
    pub fn use_vertical(&mut self, vertical: Vertical) -> Result<(), ConfigError> {
        let mut library = parse_library(&self.library_path, &self.library_source, vertical)?;
        if matches!(&*library.stock, Stock::Owned { .. }) {
            library = with_palette_colors(library, &self.full_palette);
        }
        self.library = library;
        self.config.grid.vertical = vertical;
        match self.inventory_path.clone() {
            Some(path) => self.use_inventory(&path),
            None => Ok(()),
        }
    }

    /// Limits the layout to the bricks of the inventory at `path`.
    pub fn use_inventory(&mut self, path: &Path) -> Result<(), ConfigError> {
        let (stock, warnings) = load_inventory(path, &self.library, &self.full_palette)?;
        self.library = self.library.clone().with_stock(stock);
        self.inventory_path = Some(path.to_path_buf());
        self.warnings.extend(warnings);
        Ok(())
    }

    /// Replaces the palette with the one at `path`.
    pub fn use_palette(&mut self, path: &Path) -> Result<(), ConfigError> {
        let text = read_text(path)?;
        let palette = parse_palette(path, &text)?;
        // The config's colours must be the new palette's: where one is not,
        // the palette given is what to look at.
        let config_text = ron::ser::to_string_pretty(&self.config, Default::default())
            .expect("a config always serializes");
        check_pipeline(&self.config, &self.config_path, &config_text, &palette).map_err(|e| {
            ConfigError::new(
                path,
                (0, 0),
                format!(
                    "the palette lacks a colour the config {} names: {}",
                    self.config_path.display(),
                    e.message
                ),
                format!("add the colour to the palette, or {}", e.fix),
            )
        })?;
        self.full_palette = palette;
        self.palette = self.full_palette.clone();
        self.palette_path = path.to_path_buf();
        Ok(())
    }

    /// Re-checks the config after command-line overrides, naming the flag
    /// instead of a file position.
    pub fn revalidate(&self, what: &str) -> Result<(), ConfigError> {
        let text = ron::ser::to_string_pretty(&self.config, Default::default())
            .expect("a config always serializes");
        check_pipeline(&self.config, Path::new(what), &text, &self.full_palette).map_err(|mut e| {
            e.line = 0;
            e
        })
    }

    /// The effective config as RON, as `check-config` prints it.
    pub fn to_ron(&self) -> String {
        let pretty = ron::ser::PrettyConfig::new().depth_limit(4);
        let config =
            ron::ser::to_string_pretty(&self.config, pretty.clone()).expect("config serializes");
        let types: Vec<String> = self
            .library
            .types
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let owned = self
                    .library
                    .owned_total(i as u8)
                    .map_or("unlimited".to_string(), |n| n.to_string());
                format!(
                    "//   {:<6} part {:<5} owned {:>9}  split probability {}",
                    t.label(),
                    t.part,
                    owned,
                    t.split_probability
                )
            })
            .collect();
        let inventory = self
            .inventory_path
            .as_ref()
            .map_or("none (unlimited)".to_string(), |p| p.display().to_string());
        format!(
            "// config: {}\n// library: {} ({}), {} types\n{}\n// palette: {} ({}), {} colours\n// inventory: {}\n{}\n",
            self.config_path.display(),
            self.library_path.display(),
            self.library.name,
            self.library.types.len(),
            types.join("\n"),
            self.palette_path.display(),
            self.palette.name,
            self.palette.colors.len(),
            inventory,
            config
        )
    }
}

/// Parses and validates a brick library.
pub fn parse_library(
    path: &Path,
    source: &str,
    vertical: Vertical,
) -> Result<BrickLibrary, ConfigError> {
    // Implicit `Some`, so an old library's `quantity: 280` parses.
    let file: LibraryFile = implicit_some()
        .from_str(source)
        .map_err(|e| ConfigError::from_ron(path, &e))?;
    check_library(file, path, source, vertical)
}

/// An old library's quantities as a stock of bricks in any colour, where
/// every colour of the palette may be named in a shortfall.
fn with_palette_colors(library: BrickLibrary, palette: &LegoPalette) -> BrickLibrary {
    let Stock::Owned { name, items, .. } = &*library.stock else {
        return library;
    };
    let stock = Stock::Owned {
        name: name.clone(),
        items: items.clone(),
        colors: palette.colors.iter().map(|c| c.code).collect(),
    };
    library.with_stock(stock)
}

/// Parses and validates a colour palette.
pub fn parse_palette(path: &Path, source: &str) -> Result<LegoPalette, ConfigError> {
    let file: PaletteFile = ron::from_str(source).map_err(|e| ConfigError::from_ron(path, &e))?;
    check_palette(file, path, source)
}

/// The pipeline config in `text`, without the files it names or the
/// semantic checks: what an edit of a config file's text must still read as
/// (the viewer's config editor).
#[cfg(feature = "viewer")]
pub(crate) fn parse_pipeline(text: &str) -> Option<PipelineConfig> {
    implicit_some().from_str(text).ok()
}

/// RON that reads `x` where an `Option` is expected as `Some(x)`.
pub(crate) fn implicit_some() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

fn read_named(path: &Path) -> Result<(PathBuf, String), ConfigError> {
    Ok((path.to_path_buf(), read_text(path)?))
}

/// The largest config, library, palette or inventory file read.
const MAX_TEXT_BYTES: u64 = 64 << 20;

/// Reads a text file the user named: a regular file of bounded size.
pub(crate) fn read_text(path: &Path) -> Result<String, ConfigError> {
    use crate::bounded_file::{BoundedReadError, read_bounded};
    let bytes = read_bounded(path, MAX_TEXT_BYTES).map_err(|e| match e {
        BoundedReadError::Io(e) => ConfigError::new(
            path,
            (0, 0),
            format!("cannot read: {e}"),
            "check the path; config/default.ron is a complete example",
        ),
        BoundedReadError::Directory => {
            ConfigError::new(path, (0, 0), e.to_string(), "pass the path of a file")
        }
        BoundedReadError::NotRegular | BoundedReadError::TooLarge { .. } => ConfigError::new(
            path,
            (0, 0),
            e.to_string(),
            "pass the path of a text file of at most 64 MiB",
        ),
    })?;
    String::from_utf8(bytes).map_err(|e| {
        ConfigError::new(
            path,
            (0, 0),
            format!("is not UTF-8 text: {e}"),
            "save the file as UTF-8 text",
        )
    })
}
