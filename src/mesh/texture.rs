//! Decoding texture maps (PNG, JPEG, TGA, BMP) with the `image` crate,
//! within limits so a hostile file cannot exhaust memory.

use super::Texture;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// The largest texture file read, in bytes.
const MAX_FILE_BYTES: u64 = 64 << 20;
/// The largest side of a decoded texture, in pixels.
const MAX_SIDE: u32 = 16_384;
/// The most memory the decoder may take.
const MAX_DECODE_BYTES: u64 = 512 << 20;

/// Why a texture could not be used; the mesh keeps its shape and falls back
/// to the material's diffuse colour.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextureError {
    /// The texture cannot be read.
    #[error("{path}: cannot read the texture: {reason}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What went wrong, as the system or the parser said it.
        reason: String,
    },
    /// The texture's path names no regular file.
    #[error("{path}: not a regular file")]
    NotAFile {
        /// The file.
        path: PathBuf,
    },
    /// The texture file is too large to read.
    #[error("{path}: the texture is {bytes} bytes, over the limit of {limit}")]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// The file's size in bytes.
        bytes: u64,
        /// The largest size read, in bytes.
        limit: u64,
    },
    /// The texture's pixels cannot be decoded.
    #[error("{path}: cannot decode the texture: {reason}")]
    Decode {
        /// The file.
        path: PathBuf,
        /// What went wrong, as the system or the parser said it.
        reason: String,
    },
}

/// Reads and decodes the texture at `path`.
pub fn load_texture(path: &Path) -> Result<Texture, TextureError> {
    let meta = std::fs::metadata(path).map_err(|e| TextureError::Read {
        path: path.into(),
        reason: e.to_string(),
    })?;
    if !meta.is_file() {
        return Err(TextureError::NotAFile { path: path.into() });
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(TextureError::TooLarge {
            path: path.into(),
            bytes: meta.len(),
            limit: MAX_FILE_BYTES,
        });
    }
    let bytes = std::fs::read(path).map_err(|e| TextureError::Read {
        path: path.into(),
        reason: e.to_string(),
    })?;
    decode_texture(&bytes).map_err(|reason| TextureError::Decode {
        path: path.into(),
        reason,
    })
}

/// Decodes an image held in memory (any format `image` was built with).
pub(crate) fn decode_texture(bytes: &[u8]) -> Result<Texture, String> {
    let mut reader = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| e.to_string())?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(MAX_DECODE_BYTES);
    reader.limits(limits);
    let image = reader.decode().map_err(|e| e.to_string())?.to_rgb8();
    let (width, height) = image.dimensions();
    if width == 0 || height == 0 {
        return Err("the image has no pixels".into());
    }
    let pixels = image.pixels().map(|p| p.0).collect();
    Ok(Texture {
        width,
        height,
        pixels,
    })
}
