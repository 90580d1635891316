//! Output files appear whole or not at all. Each file's bytes go to a
//! temporary file beside it, created exclusively under a unique short name
//! (so no two runs share one, a planted symlink or FIFO is never opened,
//! and the temporary name fits wherever the final one does), written and
//! synced, then renamed over the target; the folder is synced after the
//! rename. A set of files is committed only once every one is ready.
//!
//! The file ends with the mode a plain write would give it: a replaced
//! file's own, a new one's as `File::create` makes it (0666 less the
//! umask), not the owner-only mode temporary files are created with.

use std::io::Write;
use std::path::{Path, PathBuf};

/// An output file that could not be written, with what to do about it.
#[derive(Debug, thiserror::Error)]
#[error("{path}: cannot write: {reason}\n  fix: {fix}")]
pub struct WriteError {
    /// The file that was to be written.
    pub path: PathBuf,
    /// What the system said.
    pub reason: String,
    /// What the user can do about it.
    pub fix: &'static str,
}

impl WriteError {
    fn io(path: &Path, e: std::io::Error) -> Self {
        Self {
            path: path.into(),
            reason: e.to_string(),
            fix: "check that the folder exists and is writable",
        }
    }
}

/// Writes one file whole or not at all.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut set = OutputSet::default();
    set.add(path, bytes.to_vec());
    set.commit()
}

/// Files to write together.
#[derive(Debug, Default)]
pub struct OutputSet {
    files: Vec<(PathBuf, Vec<u8>)>,
}

impl OutputSet {
    /// Adds a file to the set; nothing is written until the set is committed.
    pub fn add(&mut self, path: &Path, bytes: Vec<u8>) {
        self.files.push((path.to_path_buf(), bytes));
    }

    /// The files of the set, in the order they were added.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Every file to a temporary file first; only when all of them are
    /// written and synced, and every target can be replaced, is each
    /// renamed into place. On any failure before that, nothing is left
    /// behind; a rename that fails after others succeeded puts back what
    /// they replaced, so the set on disk stays the old one or the new one.
    pub fn commit(self) -> Result<(), WriteError> {
        let mut ready = Vec::with_capacity(self.files.len());
        for (path, bytes) in &self.files {
            let dir = folder_of(path);
            remove_stale_temporaries(path);
            let mut builder = tempfile::Builder::new();
            let prefix = temporary_prefix(path);
            builder.prefix(&prefix);
            if let Some(mode) = mode_for(path) {
                builder.permissions(mode);
            }
            let mut tmp = builder
                .tempfile_in(dir)
                .map_err(|e| WriteError::io(path, e))?;
            // Held while the run lives: a temporary nobody holds is stale.
            let _ = tmp.as_file().try_lock();
            tmp.write_all(bytes)
                .and_then(|()| tmp.as_file().sync_all())
                .map_err(|e| WriteError::io(path, e))?;
            ready.push((path, tmp));
        }
        for (path, tmp) in &ready {
            check_replaceable(path, tmp.as_file())?;
        }
        // What each rename replaces, kept under a temporary name until the
        // whole set is in place.
        let mut done: Vec<(&PathBuf, Option<tempfile::NamedTempFile<()>>)> = Vec::new();
        for (path, tmp) in ready {
            let backup = keep_old(path).map_err(|e| WriteError::io(path, e));
            let renamed = backup.and_then(|backup| {
                tmp.persist(path)
                    .map(|_| backup)
                    .map_err(|e| WriteError::io(path, e.error))
            });
            match renamed {
                Ok(backup) => done.push((path, backup)),
                Err(e) => {
                    put_back(done);
                    return Err(e);
                }
            }
            if let Ok(dir) = std::fs::File::open(folder_of(path)) {
                let _ = dir.sync_all();
            }
        }
        Ok(())
    }
}

/// The start of every temporary name of `path`'s: one tag per target
/// name, so stale ones of this output are found, short enough that the
/// temporary name fits wherever the final one does.
fn temporary_prefix(path: &Path) -> String {
    // FNV-1a of the file name: the same tag in every run.
    let name = path
        .file_name()
        .map(|n| n.as_encoded_bytes())
        .unwrap_or(b"");
    let hash = name.iter().fold(0x811c_9dc5u32, |h, &b| {
        (h ^ b as u32).wrapping_mul(0x0100_0193)
    });
    format!(".legolizer-{hash:08x}-")
}

/// Temporaries (and kept old files) of `path` that no running write holds
/// are what a killed run left behind: removed before the next write.
/// One less than a few seconds old is left alone, as it may be one a
/// run has just made and not yet locked.
fn remove_stale_temporaries(path: &Path) {
    let prefix = temporary_prefix(path);
    let Ok(entries) = std::fs::read_dir(folder_of(path)) else {
        return;
    };
    for entry in entries.flatten() {
        if !entry
            .file_name()
            .as_encoded_bytes()
            .starts_with(prefix.as_bytes())
        {
            continue;
        }
        let file = entry.path();
        let old = entry
            .metadata()
            .ok()
            .filter(std::fs::Metadata::is_file)
            .and_then(|m| m.modified().ok())
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age.as_secs() >= 5);
        if old
            && let Ok(f) = std::fs::File::open(&file)
            && f.try_lock().is_ok()
        {
            let _ = std::fs::remove_file(&file);
        }
    }
}

/// Fails where renaming onto `path` must fail: in a folder with the
/// sticky bit (a shared temporary folder), a file of another user can
/// be replaced only by its owner or the folder's. `ours` is a file this
/// run made, which says who the run is.
fn check_replaceable(path: &Path, ours: &std::fs::File) -> Result<(), WriteError> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let (Ok(target), Ok(dir), Ok(me)) = (
            std::fs::symlink_metadata(path),
            std::fs::metadata(folder_of(path)),
            ours.metadata(),
        ) else {
            return Ok(());
        };
        let sticky = dir.mode() & 0o1000 != 0;
        if sticky && me.uid() != 0 && target.uid() != me.uid() && dir.uid() != me.uid() {
            return Err(WriteError {
                path: path.into(),
                reason: "it belongs to another user, in a folder with the sticky bit set (a shared folder), so it cannot be replaced".into(),
                fix: "write to a file of your own, or ask its owner to remove it",
            });
        }
    }
    #[cfg(not(unix))]
    let _ = (path, ours);
    Ok(())
}

/// What is at `path` now, kept under a temporary name (a hard link, or a
/// copy where a link cannot be made); `None` where nothing is there.
fn keep_old(path: &Path) -> std::io::Result<Option<tempfile::NamedTempFile<()>>> {
    if !std::fs::symlink_metadata(path).is_ok_and(|m| m.is_file()) {
        return Ok(None);
    }
    let prefix = temporary_prefix(path);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    let dir = folder_of(path);
    builder
        .make_in(dir, |kept| std::fs::hard_link(path, kept))
        .or_else(|_| builder.make_in(dir, |kept| std::fs::copy(path, kept).map(|_| ())))
        .map(Some)
}

/// Undoes the renames of a set that could not be committed whole: each
/// target gets back what it held, or is removed where it was new.
fn put_back(done: Vec<(&PathBuf, Option<tempfile::NamedTempFile<()>>)>) {
    for (path, kept) in done.into_iter().rev() {
        match kept {
            Some(old) => {
                let _ = old.persist(path);
            }
            None => {
                let _ = std::fs::remove_file(path);
            }
        }
    }
}

/// The mode `path` is to end with (see the module's note); `None` where
/// the platform has no modes to give.
fn mode_for(path: &Path) -> Option<std::fs::Permissions> {
    if let Ok(meta) = std::fs::metadata(path)
        && meta.is_file()
    {
        return Some(meta.permissions());
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        Some(std::fs::Permissions::from_mode(0o666))
    }
    #[cfg(not(unix))]
    {
        None
    }
}

fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Checks an output path before any work is done: its folder exists, it is
/// not a folder itself, and it is none of `inputs` (a build never
/// overwrites what it reads).
pub fn check_output(path: &Path, inputs: &[&Path]) -> Result<(), WriteError> {
    let fail = |reason: String, fix: &'static str| WriteError {
        path: path.into(),
        reason,
        fix,
    };
    if path.is_dir() {
        return Err(fail(
            "is a folder".into(),
            "name a file, e.g. model.ldr, inside the folder",
        ));
    }
    let dir = folder_of(path);
    if !dir.is_dir() {
        return Err(fail(
            format!("the folder {} does not exist", dir.display()),
            "create the folder first, or write somewhere else",
        ));
    }
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if inputs.iter().any(|input| same(path, input)) {
        return Err(fail(
            "is the input: writing it would destroy the model".into(),
            "write the output to another file",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_is_written_whole_or_not_at_all() {
        let dir = std::env::temp_dir().join("legolizer-atomic-set");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let mut set = OutputSet::default();
        set.add(&dir.join("a.txt"), b"a".to_vec());
        set.add(&dir.join("missing/b.txt"), b"b".to_vec());
        assert!(set.commit().is_err());
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert!(
            left.is_empty(),
            "nothing written, no temporary left: {left:?}"
        );
        let mut set = OutputSet::default();
        set.add(&dir.join("a.txt"), b"a".to_vec());
        set.add(&dir.join("b.txt"), b"b".to_vec());
        set.commit().unwrap();
        assert_eq!(std::fs::read(dir.join("b.txt")).unwrap(), b"b");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    }

    #[test]
    fn a_rename_that_fails_puts_back_what_the_set_replaced() {
        let dir = std::env::temp_dir().join("legolizer-atomic-undo");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("b.txt")).unwrap();
        // A folder that is not empty: no file can be renamed over it.
        std::fs::write(dir.join("b.txt/inside"), b"x").unwrap();
        std::fs::write(dir.join("a.txt"), b"old a").unwrap();
        let mut set = OutputSet::default();
        set.add(&dir.join("new.txt"), b"new".to_vec());
        set.add(&dir.join("a.txt"), b"new a".to_vec());
        set.add(&dir.join("b.txt"), b"new b".to_vec());
        assert!(set.commit().is_err());
        assert_eq!(std::fs::read(dir.join("a.txt")).unwrap(), b"old a");
        let mut left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        left.sort();
        assert_eq!(
            left,
            ["a.txt", "b.txt"],
            "the new file is gone, no temporary left"
        );
    }

    #[test]
    fn temporaries_are_tagged_by_their_target() {
        let a = temporary_prefix(Path::new("x/m.ldr"));
        assert_eq!(a, temporary_prefix(Path::new("y/m.ldr")));
        assert_ne!(a, temporary_prefix(Path::new("x/m.xml")));
        assert!(a.starts_with(".legolizer-") && a.len() == 20, "{a}");
    }

    #[cfg(unix)]
    #[test]
    fn a_file_gets_the_mode_a_plain_write_gives_it() {
        use std::os::unix::fs::PermissionsExt;
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        let dir = std::env::temp_dir().join("legolizer-atomic-mode");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // A new file: as `File::create` makes one in the same process,
        // whatever the umask; not the temporary file's 0600.
        let plain = dir.join("plain.txt");
        std::fs::File::create(&plain).unwrap();
        let new = dir.join("new.txt");
        write_atomic(&new, b"new").unwrap();
        assert_eq!(mode(&new), mode(&plain));
        // A replaced file keeps its own mode.
        std::fs::set_permissions(&new, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&new, b"again").unwrap();
        assert_eq!(mode(&new), 0o640);
        assert_eq!(std::fs::read(&new).unwrap(), b"again");
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_planted_beside_the_target_is_never_followed() {
        let dir = std::env::temp_dir().join("legolizer-atomic-symlink");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let victim = dir.join("victim.txt");
        std::fs::write(&victim, b"keep").unwrap();
        // The old fixed temporary name, planted as a symlink.
        std::os::unix::fs::symlink(&victim, dir.join("out.ldr.tmp-legolizer")).unwrap();
        write_atomic(&dir.join("out.ldr"), b"model").unwrap();
        assert_eq!(std::fs::read(&victim).unwrap(), b"keep");
        assert_eq!(std::fs::read(dir.join("out.ldr")).unwrap(), b"model");
    }

    #[test]
    fn outputs_are_checked_before_the_work() {
        let dir = std::env::temp_dir().join("legolizer-atomic-check");
        std::fs::create_dir_all(&dir).unwrap();
        let input = dir.join("m.json");
        std::fs::write(&input, b"{}").unwrap();
        let e = check_output(&input, &[&input]).unwrap_err();
        assert!(e.to_string().contains("is the input"), "{e}");
        let e = check_output(&dir, &[]).unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
        let e = check_output(&dir.join("no/such/x.ldr"), &[]).unwrap_err();
        assert!(e.to_string().contains("does not exist"), "{e}");
        assert!(check_output(&dir.join("x.ldr"), &[&input]).is_ok());
    }
}
