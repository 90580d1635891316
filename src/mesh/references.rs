//! Which files a model may name: its material file, textures and glTF
//! buffers. A local tool reads what its user points at, `../` and absolute
//! paths too; a service that converts uploads confines them to the
//! model's own folder (`--confine`).

use std::path::{Path, PathBuf};

/// Where files a model names may be: anywhere (a local tool reads what
/// its user points at, `../` and absolute paths too), or only inside the
/// model's own folder (`--confine`, for a service converting uploads).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum References {
    /// Any path the model names is read.
    #[default]
    Anywhere,
    /// Only files inside the model's folder (after links are resolved).
    Confined,
}

/// A file a model names that `--confine` does not let it read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{} lies outside the model's folder, and --confine reads only files inside it", .0.display())]
pub struct OutsideFolder(pub PathBuf);

impl References {
    /// The file `relative` names, seen from the folder `base`, or why it
    /// may not be read.
    pub fn resolve(self, base: &Path, relative: &Path) -> Result<PathBuf, OutsideFolder> {
        self.check(base, base.join(relative))
    }

    /// `path` itself where it may be read from a model in `folder`, or why
    /// not.
    pub fn check(self, folder: &Path, path: PathBuf) -> Result<PathBuf, OutsideFolder> {
        if self == References::Anywhere {
            return Ok(path);
        }
        // The folder of a model named without one is the current folder.
        let dir = if folder.as_os_str().is_empty() {
            Path::new(".")
        } else {
            folder
        };
        let inside = match (dir.canonicalize(), path.canonicalize()) {
            (Ok(dir), Ok(file)) => file.starts_with(&dir),
            // A file that does not exist is reported as missing by its
            // reader, where its path stays inside the folder.
            (Ok(_), Err(_)) => path.strip_prefix(folder).is_ok_and(|rest| {
                rest.components()
                    .all(|c| matches!(c, std::path::Component::Normal(_)))
            }),
            (Err(_), _) => false,
        };
        if inside {
            Ok(path)
        } else {
            Err(OutsideFolder(path))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confined_references_stay_in_the_folder() {
        let dir = std::env::temp_dir().join("legolizer-confine/model");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("t.png"), b"x").unwrap();
        std::fs::write(dir.join("../secret.bin"), b"x").unwrap();
        let c = References::Confined;
        assert!(c.resolve(&dir, Path::new("t.png")).is_ok());
        assert!(c.resolve(&dir, Path::new("../secret.bin")).is_err());
        assert!(c.resolve(&dir, Path::new("/etc/hostname")).is_err());
        assert!(c.resolve(&dir, Path::new("missing.png")).is_ok());
        assert!(c.resolve(&dir, Path::new("../missing.png")).is_err());
        assert!(
            References::Anywhere
                .resolve(&dir, Path::new("../secret.bin"))
                .is_ok()
        );
    }
}
