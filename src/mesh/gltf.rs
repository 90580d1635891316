//! glTF 2.0 (`.gltf` with external or embedded buffers, and `.glb`)
//! through the `gltf` crate: every triangle primitive of the default
//! scene, placed by its node's transform; `baseColorFactor`,
//! `baseColorTexture` (decoded by our own texture path, within its limits)
//! and `COLOR_0`. glTF colours are linear; they become sRGB here, as the
//! rest of the pipeline reads colours. Other primitive modes are skipped
//! and counted.

use super::texture::decode_texture;
use super::{Material, MeshError, Texture, TriangleMesh, load_texture};
use glam::{DMat4, DVec3};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What a glTF load skipped without failing.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GltfSkipped {
    /// Primitives that are not triangles (points, lines, strips, fans).
    pub primitives: usize,
}

/// Loads the default scene (or the nodes named `object` in it).
pub fn load_gltf(
    path: &Path,
    bytes: &[u8],
    object: Option<&str>,
) -> Result<TriangleMesh, MeshError> {
    let bad = |reason: String| MeshError::parse(path, "glTF", reason);
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| bad(e.to_string()))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let buffers = gltf::import_buffers(&gltf.document, Some(&base), gltf.blob.clone())
        .map_err(|e| bad(format!("a buffer cannot be read: {e}")))?;
    let document = &gltf.document;
    let scene = document
        .default_scene()
        .or_else(|| document.scenes().next())
        .ok_or_else(|| bad("the file has no scene".into()))?;
    let mut out = Builder {
        path,
        base,
        buffers: &buffers,
        mesh: TriangleMesh::default(),
        textures: Vec::new(),
        skipped: GltfSkipped::default(),
        names: Vec::new(),
    };
    for node in scene.nodes() {
        out.node(&node, DMat4::IDENTITY, object, 0)?;
    }
    if let Some(name) = object
        && out.mesh.triangles.is_empty()
    {
        return Err(MeshError::NoSuchObject {
            path: path.into(),
            name: name.into(),
            known: format!("the nodes {}", out.names.join(", ")),
        });
    }
    if out.skipped.primitives > 0 {
        out.mesh.warnings.push(format!(
            "{}: skipped {} primitives that are not triangles (points, lines or strips)",
            path.display(),
            out.skipped.primitives
        ));
    }
    Ok(out.mesh)
}

struct Builder<'a> {
    path: &'a Path,
    base: PathBuf,
    buffers: &'a [gltf::buffer::Data],
    mesh: TriangleMesh,
    /// Decoded textures by glTF texture index.
    textures: Vec<(usize, Option<Arc<Texture>>)>,
    skipped: GltfSkipped,
    names: Vec<String>,
}

/// The deepest node hierarchy followed (a cycle is not valid glTF, but a
/// hostile file may try).
const MAX_DEPTH: usize = 64;

impl Builder<'_> {
    fn node(
        &mut self,
        node: &gltf::Node,
        parent: DMat4,
        object: Option<&str>,
        depth: usize,
    ) -> Result<(), MeshError> {
        if depth > MAX_DEPTH {
            return Err(MeshError::parse(
                self.path,
                "glTF",
                format!(
                    "nodes nest deeper than {MAX_DEPTH} (a cycle?) at node {}",
                    node.index()
                ),
            ));
        }
        let local =
            DMat4::from_cols_array_2d(&node.transform().matrix().map(|c| c.map(|v| v as f64)));
        let world = parent * local;
        let name = node.name().unwrap_or("").to_string();
        if !name.is_empty() {
            self.names.push(name.clone());
        }
        // A named node takes its subtree with it.
        let wanted = object.is_none_or(|o| o == name);
        if let Some(mesh) = node.mesh()
            && wanted
        {
            for primitive in mesh.primitives() {
                self.primitive(&primitive, &world, node.index())?;
            }
        }
        let below = if wanted { None } else { object };
        for child in node.children() {
            self.node(&child, world, below, depth + 1)?;
        }
        Ok(())
    }

    fn primitive(
        &mut self,
        p: &gltf::Primitive,
        world: &DMat4,
        node: usize,
    ) -> Result<(), MeshError> {
        if p.mode() != gltf::mesh::Mode::Triangles {
            self.skipped.primitives += 1;
            return Ok(());
        }
        let bad = |what: &str| MeshError::parse(self.path, "glTF", format!("node {node}: {what}"));
        let reader = p.reader(|b| self.buffers.get(b.index()).map(|d| d.0.as_slice()));
        // An accessor that does not fit its buffer view reads as nothing, or
        // as too little: either is an error, never a silent guess.
        let misfit = |accessor: gltf::Accessor, read: usize| {
            bad(&format!(
                "accessor {} holds {} items but only {read} fit in its buffer",
                accessor.index(),
                accessor.count()
            ))
        };
        let position_accessor = p
            .get(&gltf::Semantic::Positions)
            .ok_or_else(|| bad("a primitive has no POSITION attribute"))?;
        let positions: Vec<DVec3> = reader
            .read_positions()
            .map(|it| {
                it.map(|v| {
                    world.transform_point3(DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
                })
                .collect()
            })
            .unwrap_or_default();
        if positions.len() != position_accessor.count() {
            return Err(misfit(position_accessor, positions.len()));
        }
        let indices: Vec<u32> = match p.indices() {
            Some(accessor) => {
                let read: Vec<u32> = reader
                    .read_indices()
                    .map(|i| i.into_u32().collect())
                    .unwrap_or_default();
                if read.len() != accessor.count() {
                    return Err(misfit(accessor, read.len()));
                }
                read
            }
            None => (0..positions.len() as u32).collect(),
        };
        if let Some(&i) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(bad(&format!(
                "index {i} is out of range: the primitive has {} vertices",
                positions.len()
            )));
        }
        let colors: Option<Vec<[f32; 3]>> = reader
            .read_colors(0)
            .map(|c| c.into_rgb_f32().map(|c| c.map(linear_to_srgb)).collect());
        let material = self.material(&p.material());
        let coords: Option<Vec<[f32; 2]>> =
            reader.read_tex_coords(0).map(|t| t.into_f32().collect());
        let n = positions.len();
        let mut part = TriangleMesh::from_painted_triangles(
            positions,
            indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
            vec![Some(0); indices.len() / 3],
        );
        part.materials = vec![material];
        if let Some(c) = colors.filter(|c| c.len() == n) {
            part.vertex_colors = c.into_iter().map(Some).collect();
        }
        if let Some(t) = coords.filter(|t| t.len() == n) {
            part.texcoords = t.into_iter().map(Some).collect();
        }
        self.mesh.append(&part);
        Ok(())
    }

    fn material(&mut self, m: &gltf::Material) -> Material {
        let pbr = m.pbr_metallic_roughness();
        let [r, g, b, _] = pbr.base_color_factor();
        let texture = pbr
            .base_color_texture()
            .and_then(|info| self.texture(&info.texture()));
        Material {
            name: m.name().unwrap_or("glTF material").to_string(),
            diffuse: [r, g, b].map(linear_to_srgb),
            texture,
        }
    }

    /// A texture, decoded once; one that cannot be read is a warning.
    fn texture(&mut self, t: &gltf::Texture) -> Option<Arc<Texture>> {
        if let Some((_, known)) = self.textures.iter().find(|(i, _)| *i == t.index()) {
            return known.clone();
        }
        let decoded = match t.source().source() {
            gltf::image::Source::View { view, .. } => {
                let data = self
                    .buffers
                    .get(view.buffer().index())
                    .map(|d| d.0.as_slice());
                let bytes = data.and_then(|d| d.get(view.offset()..view.offset() + view.length()));
                match bytes {
                    Some(b) => {
                        decode_texture(b).map_err(|e| format!("image {}: {e}", t.source().index()))
                    }
                    None => Err(format!(
                        "image {}: its buffer view is out of range",
                        t.source().index()
                    )),
                }
            }
            gltf::image::Source::Uri { uri, .. } => match uri.strip_prefix("data:") {
                Some(data) => data
                    .split_once(";base64,")
                    .and_then(|(_, b64)| base64_decode(b64))
                    .ok_or_else(|| "an embedded image is not base64 data".to_string())
                    .and_then(|b| decode_texture(&b)),
                None => load_texture(&self.base.join(uri.replace("%20", " ")))
                    .map_err(|e| e.to_string()),
            },
        };
        let texture = match decoded {
            Ok(t) => Some(Arc::new(t)),
            Err(e) => {
                self.mesh.warnings.push(format!(
                    "{}: {e}; the material keeps its base colour",
                    self.path.display()
                ));
                None
            }
        };
        self.textures.push((t.index(), texture.clone()));
        texture
    }
}

/// The sRGB encoding of a linear channel (0..1).
fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Standard base64 (RFC 4648), padding optional; `None` on a bad symbol.
fn base64_decode(text: &str) -> Option<Vec<u8>> {
    let value = |c: u8| -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        } as u32)
    };
    let symbols: Vec<u8> = text
        .bytes()
        .filter(|c| !c.is_ascii_whitespace() && *c != b'=')
        .collect();
    let mut out = Vec::with_capacity(symbols.len() * 3 / 4);
    for chunk in symbols.chunks(4) {
        let mut acc = 0u32;
        for (k, &c) in chunk.iter().enumerate() {
            acc |= value(c)? << (18 - 6 * k);
        }
        let bytes = [(acc >> 16) as u8, (acc >> 8) as u8, acc as u8];
        out.extend_from_slice(&bytes[..chunk.len().saturating_sub(1)]);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_and_srgb() {
        assert_eq!(base64_decode("TGVnbw==").unwrap(), b"Lego");
        assert_eq!(base64_decode("TGVnbyE").unwrap(), b"Lego!");
        assert!(base64_decode("T*==").is_none());
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        assert!((linear_to_srgb(0.214) - 0.5).abs() < 0.01);
    }
}
