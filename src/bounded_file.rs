//! Reading a file the user (or a file the user named) points at: only a
//! regular file, and only up to a limit, so a path to `/dev/zero`, a FIFO
//! or a file that grows while it is read can never exhaust memory or hang
//! a run. Every front end reads its files through here.

use std::io::Read;
use std::path::Path;

/// Why a file was not read, as a predicate ("is a folder, not a file")
/// the caller puts after the file's name, with the fix.
#[derive(Debug, thiserror::Error)]
pub(crate) enum BoundedReadError {
    /// The system could not open or read it (missing, no permission).
    #[error("cannot be read: {0}")]
    Io(#[from] std::io::Error),
    /// The path names a folder.
    #[error("is a folder, not a file")]
    Directory,
    /// The path names a device, a FIFO or a socket.
    #[error("is not a regular file (a device, a pipe or a socket)")]
    NotRegular,
    /// The file is larger than what is read of its kind.
    #[error("is {bytes} bytes, over the limit of {limit} bytes")]
    TooLarge {
        /// The file's size (or what was read of it before the limit).
        bytes: u64,
        /// The most that is read.
        limit: u64,
    },
}

/// The bytes of the regular file at `path` (links followed), at most
/// `limit` of them: a larger file, or one that grows past the limit while
/// it is read, is refused.
pub(crate) fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, BoundedReadError> {
    let meta = std::fs::metadata(path)?;
    if meta.is_dir() {
        return Err(BoundedReadError::Directory);
    }
    if !meta.is_file() {
        return Err(BoundedReadError::NotRegular);
    }
    if meta.len() > limit {
        return Err(BoundedReadError::TooLarge {
            bytes: meta.len(),
            limit,
        });
    }
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(BoundedReadError::TooLarge {
            bytes: bytes.len() as u64,
            limit,
        });
    }
    Ok(bytes)
}

/// Text as LDraw and OBJ clients read it: UTF-8, or Latin-1 (each byte
/// its own character) where the bytes are not UTF-8, as older tools write.
pub(crate) fn text_or_latin1(bytes: Vec<u8>) -> String {
    match String::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) => e.into_bytes().iter().map(|&b| b as char).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_regular_files_within_the_limit_are_read() {
        let dir = std::env::temp_dir().join("legolizer-bounded-read");
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("five.txt");
        std::fs::write(&file, b"12345").unwrap();
        assert_eq!(read_bounded(&file, 5).unwrap(), b"12345");
        assert!(matches!(
            read_bounded(&file, 4),
            Err(BoundedReadError::TooLarge { bytes: 5, limit: 4 })
        ));
        assert!(matches!(
            read_bounded(&dir, 100),
            Err(BoundedReadError::Directory)
        ));
        assert!(matches!(
            read_bounded(Path::new("/dev/zero"), 100),
            Err(BoundedReadError::NotRegular)
        ));
        assert!(matches!(
            read_bounded(&dir.join("missing"), 100),
            Err(BoundedReadError::Io(_))
        ));
    }

    #[test]
    fn latin1_text_reads_byte_for_character() {
        assert_eq!(text_or_latin1(b"caf\xe9".to_vec()), "café");
        assert_eq!(text_or_latin1("café".as_bytes().to_vec()), "café");
    }
}
