//! The bytes a glTF file refers to: the GLB container's chunks, and each
//! buffer's data from the GLB's binary chunk, a `data:` URI (base64) or a
//! file beside the model (percent-decoded, a regular file of bounded
//! size). Every failure names the buffer.

use crate::mesh::References;
use base64::Engine as _;
use std::path::{Path, PathBuf};

/// The JSON and binary chunks of a GLB file, or the whole file as JSON.
#[derive(Debug)]
pub(super) struct Container<'a> {
    pub json: &'a [u8],
    pub bin: Option<&'a [u8]>,
}

/// Splits a GLB (12-byte header `glTF`, version 2, then chunks of a
/// length, a type and the data) into its chunks; any other file is JSON.
pub(super) fn split(bytes: &[u8]) -> Result<Container<'_>, String> {
    if !bytes.starts_with(b"glTF") {
        return Ok(Container {
            json: bytes,
            bin: None,
        });
    }
    let word = |at: usize| -> Option<u32> {
        let b = bytes.get(at..at + 4)?;
        Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let version = word(4).ok_or("the GLB header is cut short")?;
    if version != 2 {
        return Err(format!("GLB version {version}; only version 2 is read"));
    }
    let total = (word(8).ok_or("the GLB header is cut short")? as usize).min(bytes.len());
    let (mut json, mut bin) = (None, None);
    let mut at = 12;
    while at + 8 <= total {
        let (length, kind) = (word(at).unwrap_or(0) as usize, word(at + 4).unwrap_or(0));
        let data = bytes
            .get(at + 8..(at + 8).saturating_add(length))
            .filter(|_| at + 8 + length <= total)
            .ok_or_else(|| format!("the GLB chunk at byte {at} runs past the end of the file"))?;
        match kind {
            0x4E4F_534A if json.is_none() => json = Some(data),
            0x004E_4942 if bin.is_none() => bin = Some(data),
            _ => {}
        }
        at += 8 + length;
    }
    Ok(Container {
        json: json.ok_or("the GLB has no JSON chunk")?,
        bin,
    })
}

/// Decodes a URI's percent-escapes (`%20` and the like) into a path.
pub(super) fn uri_path(uri: &str) -> Result<PathBuf, String> {
    let decoded = urlencoding::decode(uri)
        .map_err(|_| format!("the URI `{uri}` decodes to bytes that are not UTF-8"))?;
    Ok(PathBuf::from(decoded.as_ref()))
}

/// The bytes of a `data:` URI's base64 payload; `None` where it is not
/// base64 data.
pub(super) fn data_uri(uri: &str) -> Option<Result<Vec<u8>, String>> {
    let data = uri.strip_prefix("data:")?;
    let engine = base64::engine::GeneralPurpose::new(
        &base64::alphabet::STANDARD,
        base64::engine::GeneralPurposeConfig::new()
            .with_decode_padding_mode(base64::engine::DecodePaddingMode::Indifferent),
    );
    Some(match data.split_once(";base64,") {
        Some((_, payload)) => engine
            .decode(payload.trim())
            .map_err(|e| format!("the embedded data is not base64: {e}")),
        None => Err("an embedded URI that is not base64 data".into()),
    })
}

/// Every buffer of `root`, from the GLB's `bin` chunk, a `data:` URI or a
/// file seen from `base`; each must hold at least its `byteLength`.
pub(super) fn load(
    root: &gltf::json::Root,
    bin: Option<&[u8]>,
    base: &Path,
    references: References,
) -> Result<Vec<Vec<u8>>, String> {
    root.buffers
        .iter()
        .enumerate()
        .map(|(i, buffer)| {
            let bytes = match (&buffer.uri, i) {
                (None, 0) => bin
                    .map(<[u8]>::to_vec)
                    .ok_or_else(|| "buffer 0 has no URI and the file no binary chunk".to_string()),
                (None, _) => Err(format!("buffer {i} has no URI")),
                (Some(uri), _) => match data_uri(uri) {
                    Some(data) => data,
                    None => uri_path(uri)
                        .and_then(|p| references.resolve(base, &p).map_err(|e| e.to_string()))
                        .and_then(|path| {
                            crate::bounded_file::read_bounded(&path, super::super::MAX_FILE_BYTES)
                                .map_err(|e| format!("{}: the buffer file {e}", path.display()))
                        }),
                },
            }
            .map_err(|e| format!("buffer {i}: {e}"))?;
            if (bytes.len() as u64) < buffer.byte_length.0 {
                return Err(format!(
                    "buffer {i} holds {} bytes, but its byteLength says {}",
                    bytes.len(),
                    buffer.byte_length.0
                ));
            }
            Ok(bytes)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris_and_data() {
        assert_eq!(uri_path("a%20b.bin").unwrap(), PathBuf::from("a b.bin"));
        assert!(uri_path("%FF.bin").unwrap_err().contains("not UTF-8"));
        assert_eq!(
            data_uri("data:application/octet-stream;base64,TGVnbw")
                .unwrap()
                .unwrap(),
            b"Lego"
        );
        assert_eq!(
            data_uri("data:application/octet-stream;base64,TGVnbyE=")
                .unwrap()
                .unwrap(),
            b"Lego!"
        );
        assert!(data_uri("data:;base64,T*==").unwrap().is_err());
        assert!(data_uri("m.bin").is_none());
    }

    #[test]
    fn a_glb_is_split_and_a_cut_one_refused() {
        let mut glb = b"glTF".to_vec();
        glb.extend(2u32.to_le_bytes());
        glb.extend(24u32.to_le_bytes());
        glb.extend(4u32.to_le_bytes());
        glb.extend(0x4E4F_534Au32.to_le_bytes());
        glb.extend(b"{}  ");
        let c = split(&glb).unwrap();
        assert_eq!(c.json, b"{}  ");
        assert!(c.bin.is_none());
        glb[12] = 40;
        assert!(split(&glb).unwrap_err().contains("runs past"));
        assert_eq!(split(b"{}").unwrap().json, b"{}");
    }
}
