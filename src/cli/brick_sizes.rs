//! `--bricks 1x1,1x2`: the library cut down to the sizes named, for `build`
//! and `view` alike.

use super::CliError;
use crate::config::Settings;

/// Restricts the library to the sizes named on the command line.
pub(super) fn restrict_library(settings: &mut Settings, labels: &[String]) -> Result<(), CliError> {
    let known: Vec<String> = settings.library.types.iter().map(|t| t.label()).collect();
    let mut wanted = Vec::new();
    for label in labels {
        let normal = normalize_label(label).ok_or_else(|| {
            CliError::flag(
                "--bricks",
                format!("`{label}` is not a size like 1x2"),
                "use sizes such as 1x1,1x2,2x2",
            )
        })?;
        if !known.contains(&normal) {
            return Err(CliError::flag(
                "--bricks",
                format!("the library has no {label} brick"),
                format!("use sizes of the library: {}", known.join(", ")),
            ));
        }
        wanted.push(normal);
    }
    if !wanted.iter().any(|l| l == "1x1") {
        return Err(CliError::flag(
            "--bricks",
            "the sizes must include 1x1, or some voxels could not be filled",
            "add 1x1",
        ));
    }
    settings.library = settings.library.restricted_to(&wanted);
    Ok(())
}

/// `2x1` → `1x2`: the same type in either orientation.
fn normalize_label(label: &str) -> Option<String> {
    let parts: Vec<u32> = label
        .trim()
        .split('x')
        .map(|p| p.parse().ok())
        .collect::<Option<_>>()?;
    match parts[..] {
        [a, b] if a > 0 && b > 0 => Some(format!("{}x{}", a.min(b), a.max(b))),
        [a, b, h] if a > 0 && b > 0 && h > 0 => Some(if h == 1 {
            format!("{}x{}", a.min(b), a.max(b))
        } else {
            format!("{}x{}x{h}", a.min(b), a.max(b))
        }),
        _ => None,
    }
}
