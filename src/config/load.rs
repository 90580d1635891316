//! Reading and validating a config file and the brick library it names.

use super::error::ConfigError;
use super::library::{BrickLibrary, LibraryFile};
use super::schema::PipelineConfig;
use super::validate::{check_library, check_pipeline};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The name the built-in default config reports as its file.
pub const DEFAULT_CONFIG_NAME: &str = "config/default.ron";
const DEFAULT_CONFIG: &str = include_str!("../../config/default.ron");
const DEFAULT_LIBRARY_NAME: &str = "bricks/lego-5623x2.ron";
const DEFAULT_LIBRARY: &str = include_str!("../../config/bricks/lego-5623x2.ron");

/// A validated pipeline config together with its brick library.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Settings {
    pub config: PipelineConfig,
    pub library: BrickLibrary,
    pub config_path: PathBuf,
    pub library_path: PathBuf,
}

impl Settings {
    /// The config shipped in `config/default.ron`, compiled into the binary
    /// so the tool runs from any directory.
    pub fn embedded_default() -> Self {
        let path = Path::new(DEFAULT_CONFIG_NAME);
        Self::from_source(path, DEFAULT_CONFIG, |lib| {
            if lib == Path::new(DEFAULT_LIBRARY_NAME) {
                Ok((
                    PathBuf::from("config").join(DEFAULT_LIBRARY_NAME),
                    DEFAULT_LIBRARY.to_string(),
                ))
            } else {
                read_library(&PathBuf::from("config").join(lib))
            }
        })
        .expect("the embedded default config is valid")
    }

    /// Loads `path` and the library it names (relative to the config file).
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let source = read_text(path)?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_source(path, &source, |lib| read_library(&dir.join(lib)))
    }

    /// Parses config text; `library` resolves the library path it names to
    /// its location and text.
    pub fn from_source(
        path: &Path,
        source: &str,
        library: impl FnOnce(&Path) -> Result<(PathBuf, String), ConfigError>,
    ) -> Result<Self, ConfigError> {
        let config: PipelineConfig =
            ron::from_str(source).map_err(|e| ConfigError::from_ron(path, &e))?;
        check_pipeline(&config, path, source)?;
        let (library_path, library_source) = library(&config.bricks)?;
        let library = parse_library(&library_path, &library_source)?;
        Ok(Self {
            config,
            library,
            config_path: path.to_path_buf(),
            library_path,
        })
    }

    /// Re-checks the config after command-line overrides, naming the flag
    /// instead of a file position.
    pub fn revalidate(&self, what: &str) -> Result<(), ConfigError> {
        let text = ron::ser::to_string_pretty(&self.config, Default::default())
            .expect("a config always serializes");
        check_pipeline(&self.config, Path::new(what), &text).map_err(|mut e| {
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
            .map(|t| {
                format!(
                    "//   {:<6} part {:<5} quantity {:>4}  split probability {}",
                    t.label(),
                    t.part,
                    t.quantity,
                    t.split_probability
                )
            })
            .collect();
        format!(
            "// config: {}\n// library: {} ({}), {} types\n{}\n{}\n",
            self.config_path.display(),
            self.library_path.display(),
            self.library.name,
            self.library.types.len(),
            types.join("\n"),
            config
        )
    }
}

/// Parses and validates a brick library.
pub fn parse_library(path: &Path, source: &str) -> Result<BrickLibrary, ConfigError> {
    let file: LibraryFile = ron::from_str(source).map_err(|e| ConfigError::from_ron(path, &e))?;
    check_library(file, path, source)
}

fn read_library(path: &Path) -> Result<(PathBuf, String), ConfigError> {
    Ok((path.to_path_buf(), read_text(path)?))
}

fn read_text(path: &Path) -> Result<String, ConfigError> {
    if path.is_dir() {
        return Err(ConfigError::new(
            path,
            (0, 0),
            "is a directory, not a config file",
            "pass the path of a .ron file",
        ));
    }
    std::fs::read_to_string(path).map_err(|e| {
        ConfigError::new(
            path,
            (0, 0),
            format!("cannot read: {e}"),
            "check the path; config/default.ron is a complete example",
        )
    })
}
