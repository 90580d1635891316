use std::fmt;
use std::path::{Path, PathBuf};

/// A configuration problem, positioned in its file so the user can go
/// straight to the line that needs changing (line 0: the file as a whole,
/// e.g. when it cannot be read).
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    /// The config, library, palette or inventory file at fault.
    pub file: PathBuf,
    /// Its line, from 1 (0 when the fault is the whole file).
    pub line: usize,
    /// Its column, from 1.
    pub col: usize,
    /// What is wrong there.
    pub message: String,
    /// What to change.
    pub fix: String,
}

impl ConfigError {
    /// An error at `line`, `col` of `file` with what to change.
    pub fn new(
        file: &Path,
        (line, col): (usize, usize),
        message: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self {
            file: file.to_path_buf(),
            line,
            col,
            message: message.into(),
            fix: fix.into(),
        }
    }

    /// This error, about a file the config names, moved to the config field
    /// `key` that names it: the place the user has to change.
    pub fn at_field(self, config: &Path, source: &str, key: &str) -> Self {
        Self {
            file: config.to_path_buf(),
            line: 0,
            col: 0,
            message: format!("{}: {}", self.file.display(), self.message),
            fix: self.fix,
        }
        .positioned(locate(source, key, 0))
    }

    fn positioned(mut self, (line, col): (usize, usize)) -> Self {
        self.line = line;
        self.col = col;
        self
    }

    /// A RON syntax or schema error, with the position RON reports.
    pub fn from_ron(file: &Path, err: &ron::error::SpannedError) -> Self {
        let fix = match &err.code {
            ron::Error::NoSuchStructField { expected, .. } => {
                format!(
                    "remove or rename the field; the fields allowed here are: {}",
                    expected.join(", ")
                )
            }
            ron::Error::MissingStructField { field, .. } => format!("add the field `{field}`"),
            ron::Error::NoSuchEnumVariant { expected, .. } => {
                format!("use one of: {}", expected.join(", "))
            }
            _ => "compare with config/default.ron, which documents every field".to_string(),
        };
        Self::new(
            file,
            (err.span.start.line, err.span.start.col),
            err.code.to_string(),
            fix,
        )
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file.display(), self.message)?;
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file.display(),
                self.line,
                self.col,
                self.message
            )?;
        }
        write!(f, "\n  fix: {}", self.fix)
    }
}

impl std::error::Error for ConfigError {}

/// Line and column (both 1-based) of the `nth` occurrence of `key` followed by
/// a colon in `source` (outside `//` comments), so semantic errors point at
/// the offending field even though RON only positions syntax errors. Falls
/// back to the file start.
pub fn locate(source: &str, key: &str, nth: usize) -> (usize, usize) {
    let mut seen = 0;
    let mut search_from = 0;
    while let Some(offset) = source[search_from..].find(key) {
        let start = search_from + offset;
        let after = source[start + key.len()..].trim_start();
        let before_ok = start == 0
            || !source[..start]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || c == '_');
        let line_start = source[..start].rfind('\n').map_or(0, |i| i + 1);
        let in_comment = source[line_start..start].contains("//");
        if before_ok && !in_comment && after.starts_with(':') {
            if seen == nth {
                return position_of(source, start);
            }
            seen += 1;
        }
        search_from = start + key.len();
    }
    (1, 1)
}

fn position_of(source: &str, byte: usize) -> (usize, usize) {
    let before = &source[..byte];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_finds_the_nth_field() {
        let src = "// size: in a comment\n(\n  a: 1,\n  bricks: [\n    (size: (1,1,1)),\n    (size: (1,1,2)),\n  ],\n)";
        assert_eq!(locate(src, "size", 0), (5, 6));
        assert_eq!(locate(src, "size", 1), (6, 6));
        assert_eq!(locate(src, "a", 0), (3, 3));
        assert_eq!(locate(src, "missing", 0), (1, 1));
    }
}
