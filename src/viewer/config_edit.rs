//! Editing the config in the UI: every weight and parameter as a field,
//! "rerun" with them, "save" them back to RON. A broken edit (here or in
//! the file) shows its error and keeps the last good config running. Saving
//! writes the changed values into the file's own text, so its comments
//! stay.

use crate::config::{ConfigError, PipelineConfig, Settings, parse_pipeline};
use std::ops::Range;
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

/// Writes the draft to `path` (atomically) after checking it: into the
/// file's own text where it has every field the panel changed, else (a new
/// file, or one without them) as a whole new file.
pub fn save(settings: &Settings, path: &Path) -> Result<(), SaveError> {
    settings.revalidate("the config panel")?;
    let text = std::fs::read_to_string(path)
        .ok()
        .and_then(|old| edit_in_place(&old, &settings.config))
        .unwrap_or_else(|| to_ron_file(settings));
    Ok(crate::atomic_write::write_atomic(path, text.as_bytes())?)
}

/// Why the panel's config was not saved.
#[derive(Debug, thiserror::Error)]
pub enum SaveError {
    /// The draft breaks a check: nothing is written.
    #[error(transparent)]
    Invalid(#[from] ConfigError),
    /// The file could not be written.
    #[error(transparent)]
    Write(#[from] crate::atomic_write::WriteError),
}

/// The fields the panel edits: their path of keys in the file and their
/// value as RON.
fn panel_fields(c: &PipelineConfig) -> [(&'static [&'static str], String); 13] {
    let w = &c.optimizer.weights;
    let f = |x: f64| format!("{x:?}");
    [
        (&["optimizer", "weights", "num_bricks"], f(w.num_bricks)),
        (&["optimizer", "weights", "dir_altern"], f(w.dir_altern)),
        (&["optimizer", "weights", "same_vedge"], f(w.same_vedge)),
        (
            &["optimizer", "weights", "num_conn_bricks"],
            f(w.num_conn_bricks),
        ),
        (
            &["optimizer", "weights", "area_conn_bricks"],
            f(w.area_conn_bricks),
        ),
        (
            &["optimizer", "weights", "num_distinct_color"],
            f(w.num_distinct_color),
        ),
        (
            &["optimizer", "max_iterations"],
            c.optimizer.max_iterations.to_string(),
        ),
        (
            &["optimizer", "merge_fail_limit"],
            c.optimizer.merge_fail_limit.to_string(),
        ),
        (&["optimizer", "seed"], c.optimizer.seed.to_string()),
        (&["grid", "resolution"], c.grid.resolution.to_string()),
        (&["preprocess", "hollow"], c.preprocess.hollow.to_string()),
        (&["refine", "enabled"], c.refine.enabled.to_string()),
        (&["connect", "enabled"], c.connect.enabled.to_string()),
    ]
}

/// `text` (a config file) with the values of `new` written where the
/// panel's fields differ from the file's, comments and layout untouched;
/// `None` when the file does not parse, lacks a changed field, or the edit
/// would not read back as exactly `new`.
pub fn edit_in_place(text: &str, new: &PipelineConfig) -> Option<String> {
    let old = parse_pipeline(text)?;
    let mut edits: Vec<(Range<usize>, String)> = Vec::new();
    for ((path, before), (_, after)) in panel_fields(&old).into_iter().zip(panel_fields(new)) {
        if before != after {
            edits.push((value_span(text, path)?, after));
        }
    }
    edits.sort_by_key(|(span, _)| std::cmp::Reverse(span.start));
    let mut out = text.to_string();
    for (span, value) in edits {
        out.replace_range(span, &value);
    }
    (parse_pipeline(&out).as_ref() == Some(new)).then_some(out)
}

/// Where the value of the field at `path` is written: each key is looked
/// for after the one before it, outside comments.
fn value_span(text: &str, path: &[&str]) -> Option<Range<usize>> {
    let mut at = 0;
    for key in path {
        at = key_end(text, key, at)?;
    }
    let start = at + (text[at..].len() - text[at..].trim_start().len());
    let len = text[start..]
        .find(|c: char| c == ',' || c == ')' || c.is_whitespace())
        .unwrap_or(text.len() - start);
    Some(start..start + len)
}

/// Just past the colon of the first `key:` at or after `from`, not inside a
/// `//` comment and not the tail of a longer name.
fn key_end(text: &str, key: &str, from: usize) -> Option<usize> {
    let mut search = from;
    while let Some(found) = text[search..].find(key) {
        let start = search + found;
        let end = start + key.len();
        search = end;
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let in_comment = text[line_start..start].contains("//");
        let whole = !text[..start]
            .chars()
            .next_back()
            .is_some_and(|c| c.is_alphanumeric() || c == '_');
        let rest = text[end..].trim_start();
        if !in_comment && whole && rest.starts_with(':') {
            return Some(text.len() - rest.len() + 1);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scratch folder beside which a config finds the shipped library.
    fn config_dir(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(name);
        std::fs::create_dir_all(dir.join("bricks")).unwrap();
        std::fs::write(
            dir.join("bricks/basic.ron"),
            include_str!("../../config/bricks/basic.ron"),
        )
        .unwrap();
        dir
    }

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
        let dir = config_dir("legolizer-viewer-config");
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

    #[test]
    fn saving_writes_the_changed_values_into_the_files_own_text() {
        let dir = config_dir("legolizer-viewer-config-in-place");
        let original = include_str!("../../config/default.ron");
        let path = dir.join("commented.ron");
        std::fs::write(&path, original).unwrap();
        let mut s = Settings::load(&path).unwrap();
        s.config.optimizer.weights.dir_altern = -3.5;
        s.config.optimizer.seed = 9;
        s.config.connect.enabled = false;
        save(&s, &path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        // Three values changed, on three lines; every other line, comments
        // included, is as it was.
        let changed: Vec<(&str, &str)> = original
            .lines()
            .zip(text.lines())
            .filter(|(a, b)| a != b)
            .collect();
        assert_eq!(text.lines().count(), original.lines().count());
        assert_eq!(changed.len(), 3, "{changed:?}");
        assert!(changed.iter().any(|(_, b)| b.trim() == "dir_altern: -3.5,"));
        assert_eq!(Settings::load(&path).unwrap().config, s.config);
    }
}
