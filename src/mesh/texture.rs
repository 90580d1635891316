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

/// Reads and decodes the texture at `path`; its format comes from the
/// extension first (TGA has no magic number to guess it by), then from
/// the content.
pub fn load_texture(path: &Path) -> Result<Texture, TextureError> {
    use crate::bounded_file::{BoundedReadError, read_bounded};
    let bytes = read_bounded(path, MAX_FILE_BYTES).map_err(|e| match e {
        BoundedReadError::Directory | BoundedReadError::NotRegular => {
            TextureError::NotAFile { path: path.into() }
        }
        BoundedReadError::TooLarge { bytes, limit } => TextureError::TooLarge {
            path: path.into(),
            bytes,
            limit,
        },
        BoundedReadError::Io(e) => TextureError::Read {
            path: path.into(),
            reason: e.to_string(),
        },
    })?;
    let named = image::ImageFormat::from_path(path).ok();
    decode_texture(&bytes, named).map_err(|reason| TextureError::Decode {
        path: path.into(),
        reason,
    })
}

/// The most pixels a texture may decode to (4096 x 4096): colours are
/// sampled per voxel, so a larger map adds time and memory, not colour.
const MAX_PIXELS: u64 = 1 << 24;

/// Decodes an image held in memory: as `named` where that format reads
/// it, else as the content says (any format `image` was built with). The
/// size is checked from the header before any pixel is decoded.
pub(crate) fn decode_texture(
    bytes: &[u8],
    named: Option<image::ImageFormat>,
) -> Result<Texture, String> {
    let reader = |format: Option<image::ImageFormat>| -> Result<_, String> {
        let mut reader = image::ImageReader::new(Cursor::new(bytes));
        match format {
            Some(f) => reader.set_format(f),
            None => reader = reader.with_guessed_format().map_err(|e| e.to_string())?,
        }
        let mut limits = image::Limits::default();
        limits.max_image_width = Some(MAX_SIDE);
        limits.max_image_height = Some(MAX_SIDE);
        limits.max_alloc = Some(MAX_DECODE_BYTES);
        reader.limits(limits);
        Ok(reader)
    };
    let decode = |format: Option<image::ImageFormat>| -> Result<Texture, String> {
        let (width, height) = reader(format)?
            .into_dimensions()
            .map_err(|e| e.to_string())?;
        if width as u64 * height as u64 > MAX_PIXELS {
            return Err(format!(
                "the image is {width} x {height} pixels, over the limit of {MAX_PIXELS} pixels (4096 x 4096); scale it down"
            ));
        }
        let image = reader(format)?
            .decode()
            .map_err(|e| e.to_string())?
            .to_rgb8();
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
    };
    match named {
        Some(format) => decode(Some(format))
            .or_else(|by_name| decode(None).map_err(|_| format!("as {format:?}: {by_name}"))),
        None => decode(None),
    }
}
