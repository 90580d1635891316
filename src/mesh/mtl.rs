//! A defensive reader of Wavefront MTL material files: only what painting
//! needs (`newmtl`, `Kd`, `map_Kd`), from a regular file of bounded size.
//! A broken line loses that one value with a warning; it never panics or
//! loses the shape.

use std::path::{Path, PathBuf};

/// The largest material file read, in bytes.
const MAX_MTL_BYTES: u64 = 16 << 20;

/// One `newmtl` block.
#[derive(Debug, Clone, PartialEq)]
pub struct MtlMaterial {
    pub name: String,
    /// `Kd`; white when the block has none, as MTL readers assume.
    pub diffuse: [f32; 3],
    /// `map_Kd`, resolved against the MTL file's folder.
    pub texture: Option<PathBuf>,
}

/// Reads `path`; the error is a warning's text naming the file.
pub fn read_mtl(path: &Path) -> Result<(Vec<MtlMaterial>, Vec<String>), String> {
    let bytes = crate::bounded_file::read_bounded(path, MAX_MTL_BYTES)
        .map_err(|e| format!("{}: the material file {e}", path.display()))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    Ok(parse_mtl(&String::from_utf8_lossy(&bytes), dir, path))
}

/// Parses MTL text; texture paths resolve against `dir`. Returns the
/// materials and a warning per line that could not be used.
pub fn parse_mtl(text: &str, dir: &Path, file: &Path) -> (Vec<MtlMaterial>, Vec<String>) {
    let mut materials: Vec<MtlMaterial> = Vec::new();
    let mut warnings = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        let mut words = line.split_whitespace();
        let (Some(keyword), rest) = (words.next(), words) else {
            continue;
        };
        let mut warn = |what: &str| {
            warnings.push(format!(
                "{}:{}: {what}; the line is ignored",
                file.display(),
                n + 1
            ))
        };
        match keyword {
            "newmtl" => {
                let name = line["newmtl".len()..].trim();
                materials.push(MtlMaterial {
                    name: name.to_string(),
                    diffuse: [1.0; 3],
                    texture: None,
                });
            }
            "Kd" => {
                let values: Vec<Option<f32>> = rest
                    .map(|w| w.parse::<f32>().ok().filter(|v| v.is_finite()))
                    .collect();
                // `Kd r` means grey r, as the MTL specification allows.
                let rgb = match values[..] {
                    [Some(r)] => Some([r; 3]),
                    [Some(r), Some(g), Some(b)] => Some([r, g, b]),
                    _ => None,
                };
                match (rgb, materials.last_mut()) {
                    (Some(rgb), Some(m)) => m.diffuse = rgb.map(|v| v.clamp(0.0, 1.0)),
                    (None, _) => warn("Kd needs one or three numbers"),
                    (_, None) => warn("Kd before any newmtl"),
                }
            }
            "map_Kd" => {
                // Options (`-s 1 1 1`, `-clamp on`, ...) come first; the file
                // name is the last word.
                let Some(name) = rest.last() else {
                    warn("map_Kd names no file");
                    continue;
                };
                match materials.last_mut() {
                    Some(m) => m.texture = Some(dir.join(name.replace('\\', "/"))),
                    None => warn("map_Kd before any newmtl"),
                }
            }
            _ => {}
        }
    }
    (materials, warnings)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broken_lines_lose_one_value_only() {
        let text = "Kd 1 0 0\nnewmtl a\nKd 1\nnewmtl b\nKd 0.5 0.5\nmap_Kd -s 1 1 1 tex\\wood.png\nnewmtl c\nKd 0 0.5 nan\nKd 0.2 0.4 0.6\n";
        let (m, w) = parse_mtl(text, Path::new("dir"), Path::new("x.mtl"));
        assert_eq!(m.len(), 3);
        assert_eq!(m[0].diffuse, [1.0, 1.0, 1.0], "Kd 1 is white");
        assert_eq!(m[1].diffuse, [1.0, 1.0, 1.0], "two numbers are ignored");
        assert_eq!(m[1].texture, Some(PathBuf::from("dir/tex/wood.png")));
        assert_eq!(m[2].diffuse, [0.2, 0.4, 0.6]);
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w[0].starts_with("x.mtl:1:"), "{w:?}");
        assert!(w[1].starts_with("x.mtl:5:"), "{w:?}");
    }
}
