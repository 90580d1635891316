//! Editing the config in the UI: every weight and parameter as a field,
//! "rerun" with them, "save" them back to RON. A broken edit (here or in
//! the file) shows its error and keeps the last good config running.

use crate::config::{ConfigError, Settings};
use std::path::Path;

/// The config the UI edits and the last error to show.
#[derive(bevy::prelude::Resource, Debug, Clone)]
pub struct ConfigEditor {
    pub draft: Settings,
    pub error: Option<String>,
    pub saved_note: Option<String>,
}

impl ConfigEditor {
    pub fn new(settings: Settings) -> Self {
        Self {
            draft: settings,
            error: None,
            saved_note: None,
        }
    }

    /// The draft if it passes every check, else the error (kept for display).
    pub fn validated(&mut self) -> Option<Settings> {
        match self.draft.revalidate("the config panel") {
            Ok(()) => {
                self.error = None;
                Some(self.draft.clone())
            }
            Err(e) => {
                self.error = Some(e.to_string());
                None
            }
        }
    }

    /// Applies the config file's new text: the new settings when valid,
    /// else the error, leaving the draft as it was.
    pub fn reload(&mut self, path: &Path) -> Option<Settings> {
        match Settings::load(path) {
            Ok(s) => {
                self.error = None;
                self.draft = s.clone();
                Some(s)
            }
            Err(e) => {
                self.error = Some(e.to_string());
                None
            }
        }
    }
}

/// The config as RON the loader reads back, with a header.
pub fn to_ron_file(settings: &Settings) -> String {
    let pretty = ron::ser::PrettyConfig::new().depth_limit(3);
    let body = ron::ser::to_string_pretty(&settings.config, pretty).expect("config serializes");
    format!("// Saved by the Legolizer viewer. config/default.ron documents every field.\n{body}\n")
}

/// Writes the draft to `path` (atomically) after checking it.
pub fn save(settings: &Settings, path: &Path) -> Result<(), String> {
    settings
        .revalidate("the config panel")
        .map_err(|e: ConfigError| e.to_string())?;
    crate::atomic_write::write_atomic(path, to_ron_file(settings).as_bytes())
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_broken_edit_shows_its_error_and_keeps_the_last_good_config() {
        let mut editor = ConfigEditor::new(Settings::embedded_default());
        editor.draft.config.optimizer.max_iterations = 0;
        assert!(editor.validated().is_none());
        assert!(
            editor
                .error
                .as_ref()
                .unwrap()
                .contains("max_iterations is 0")
        );
        editor.draft.config.optimizer.max_iterations = 50;
        let good = editor.validated().expect("valid again");
        assert_eq!(good.config.optimizer.max_iterations, 50);
        assert!(editor.error.is_none());
    }

    #[test]
    fn saved_configs_load_back_and_bad_files_keep_the_draft() {
        let dir = std::env::temp_dir().join("legolizer-viewer-config");
        std::fs::create_dir_all(dir.join("bricks")).unwrap();
        std::fs::write(
            dir.join("bricks/basic.ron"),
            include_str!("../../config/bricks/basic.ron"),
        )
        .unwrap();
        let path = dir.join("edited.ron");
        let mut s = Settings::embedded_default();
        s.config.optimizer.weights.dir_altern = -3.5;
        save(&s, &path).unwrap();
        let mut editor = ConfigEditor::new(Settings::embedded_default());
        let loaded = editor.reload(&path).expect("loads back");
        assert_eq!(loaded.config, s.config);
        std::fs::write(&path, "(grid: oops").unwrap();
        assert!(editor.reload(&path).is_none());
        assert!(
            editor.error.as_ref().unwrap().contains("edited.ron:1:"),
            "{:?}",
            editor.error
        );
        assert_eq!(
            editor.draft.config.optimizer.weights.dir_altern, -3.5,
            "the last good config stays"
        );
    }
}
