//! glTF 2.0 (`.gltf` with external or embedded buffers, and `.glb`): every
//! triangle primitive of the default scene, placed by its node's
//! transform; `baseColorFactor`, `baseColorTexture` (decoded by our own
//! texture path, within its limits) and `COLOR_0`. glTF colours are
//! linear; they become sRGB here, as the rest of the pipeline reads
//! colours. Other primitive modes are skipped and counted.
//!
//! The `gltf` crate gives the document's schema; the buffers and
//! accessors are read here, each index, type, stride and range checked
//! before use (the crate's own readers assume a valid file and panic on a
//! hostile one), and the node graph is counted before it is walked, so a
//! small file that instances a node exponentially often is refused.

mod accessor;
mod buffers;

use super::texture::decode_texture;
use super::{Material, MeshError, References, Texture, TriangleMesh, load_texture};
use accessor::{Allowed, Elements};
use bevy::platform::collections::HashMap;
use glam::{DMat4, DQuat, DVec3};
use gltf::json::accessor::{ComponentType, Type};
use gltf::json::mesh::{Mode, Semantic};
use gltf::json::validation::Checked;
use gltf::json::{self, Root};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What a glTF load skipped without failing.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GltfSkipped {
    /// Primitives that are not triangles (points, lines, strips, fans).
    pub primitives: usize,
}

/// The deepest node hierarchy followed (a cycle is not valid glTF, but a
/// hostile file may try).
const MAX_DEPTH: usize = 64;
/// The most node instances a scene may place.
const MAX_INSTANCES: u64 = 1 << 20;
/// The most triangles the instanced scene may hold: as many as a binary
/// STL of 500 MB.
const MAX_TRIANGLES: u64 = 10_000_000;

const POSITION: Allowed = Allowed {
    name: "POSITION",
    types: &[Type::Vec3],
    // Floats, and the integers of KHR_mesh_quantization.
    components: &[
        ComponentType::F32,
        ComponentType::I8,
        ComponentType::U8,
        ComponentType::I16,
        ComponentType::U16,
    ],
};
const INDICES: Allowed = Allowed {
    name: "indices",
    types: &[Type::Scalar],
    components: &[ComponentType::U8, ComponentType::U16, ComponentType::U32],
};
const COLOR: Allowed = Allowed {
    name: "COLOR_0",
    types: &[Type::Vec3, Type::Vec4],
    components: &[ComponentType::F32, ComponentType::U8, ComponentType::U16],
};
const TEXCOORD: Allowed = Allowed {
    name: "TEXCOORD_0",
    types: &[Type::Vec2],
    components: &[ComponentType::F32, ComponentType::U8, ComponentType::U16],
};

/// Loads the default scene (or the nodes named `object` in it).
pub fn load_gltf(
    path: &Path,
    bytes: &[u8],
    object: Option<&str>,
    references: References,
) -> Result<TriangleMesh, MeshError> {
    let bad = |reason: String| MeshError::parse(path, "glTF", reason);
    let container = buffers::split(bytes).map_err(bad)?;
    let root: Root = json::deserialize::from_slice(container.json)
        .map_err(|e| bad(format!("the JSON does not describe a glTF document: {e}")))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let buffers = buffers::load(&root, container.bin, &base, references).map_err(bad)?;
    let scene = match root.scene {
        Some(i) => root
            .get(i)
            .ok_or_else(|| bad(format!("the default scene {} does not exist", i.value())))?,
        None => root
            .scenes
            .first()
            .ok_or_else(|| bad("the file has no scene".into()))?,
    };
    let mut out = Builder {
        path,
        root: &root,
        base,
        references,
        buffers: &buffers,
        mesh: TriangleMesh::default(),
        textures: HashMap::default(),
        skipped: GltfSkipped::default(),
        names: Vec::new(),
    };
    let mut counts = HashMap::default();
    let (mut instances, mut triangles) = (0u64, 0u64);
    for &node in &scene.nodes {
        let (i, t) = out.count(node, 0, &mut counts)?;
        instances = instances.saturating_add(i);
        triangles = triangles.saturating_add(t);
    }
    if instances > MAX_INSTANCES || triangles > MAX_TRIANGLES {
        return Err(bad(format!(
            "the scene places {} node instances holding {} triangles, over the limit of {MAX_INSTANCES} instances and {MAX_TRIANGLES} triangles (nodes listed as children over and over?)",
            shown(instances),
            shown(triangles)
        )));
    }
    for &node in &scene.nodes {
        out.node(node, DMat4::IDENTITY, object)?;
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

/// A saturated count as words.
fn shown(n: u64) -> String {
    if n == u64::MAX {
        "more than 10^19".into()
    } else {
        n.to_string()
    }
}

struct Builder<'a> {
    path: &'a Path,
    root: &'a Root,
    base: PathBuf,
    references: References,
    buffers: &'a [Vec<u8>],
    mesh: TriangleMesh,
    /// Decoded textures by glTF texture index.
    textures: HashMap<usize, Option<Arc<Texture>>>,
    skipped: GltfSkipped,
    names: Vec<String>,
}

impl<'a> Builder<'a> {
    fn bad(&self, reason: String) -> MeshError {
        MeshError::parse(self.path, "glTF", reason)
    }

    fn node_at(&self, index: json::Index<json::Node>) -> Result<&'a json::Node, MeshError> {
        let root: &'a Root = self.root;
        root.get(index).ok_or_else(|| {
            self.bad(format!(
                "node {} does not exist: the file has {}",
                index.value(),
                self.root.nodes.len()
            ))
        })
    }

    /// The node instances and triangles node `index`'s subtree places,
    /// each child counted as often as it is listed (saturating), without
    /// reading any geometry; `counts` remembers each node's.
    fn count(
        &self,
        index: json::Index<json::Node>,
        depth: usize,
        counts: &mut HashMap<usize, (u64, u64)>,
    ) -> Result<(u64, u64), MeshError> {
        if let Some(&known) = counts.get(&index.value()) {
            return Ok(known);
        }
        if depth > MAX_DEPTH {
            return Err(self.bad(format!(
                "nodes nest deeper than {MAX_DEPTH} (a cycle?) at node {}",
                index.value()
            )));
        }
        let node = self.node_at(index)?;
        let mut triangles = 0u64;
        if let Some(m) = node.mesh {
            let mesh = self.root.get(m).ok_or_else(|| {
                self.bad(format!(
                    "node {} names mesh {}, which does not exist",
                    index.value(),
                    m.value()
                ))
            })?;
            for p in &mesh.primitives {
                let n = match p.indices.or_else(|| {
                    p.attributes
                        .get(&Checked::Valid(Semantic::Positions))
                        .copied()
                }) {
                    Some(a) => self.root.get(a).map_or(0, |a| a.count.0),
                    None => 0,
                };
                triangles = triangles.saturating_add(n / 3);
            }
        }
        let mut instances = 1u64;
        for &child in node.children.iter().flatten() {
            let (i, t) = self.count(child, depth + 1, counts)?;
            instances = instances.saturating_add(i);
            triangles = triangles.saturating_add(t);
        }
        counts.insert(index.value(), (instances, triangles));
        Ok((instances, triangles))
    }

    fn node(
        &mut self,
        index: json::Index<json::Node>,
        parent: DMat4,
        object: Option<&str>,
    ) -> Result<(), MeshError> {
        let node = self.node_at(index)?;
        let world = parent * local_transform(node);
        let name = node.name.clone().unwrap_or_default();
        if !name.is_empty() {
            self.names.push(name.clone());
        }
        // A named node takes its subtree with it.
        let wanted = object.is_none_or(|o| o == name);
        let root: &'a Root = self.root;
        if let Some(m) = node.mesh
            && wanted
            && let Some(mesh) = root.get(m)
        {
            for primitive in &mesh.primitives {
                self.primitive(primitive, &world, index.value())?;
            }
        }
        let below = if wanted { None } else { object };
        for &child in node.children.iter().flatten() {
            self.node(child, world, below)?;
        }
        Ok(())
    }

    fn read(
        &self,
        node: usize,
        index: json::Index<json::Accessor>,
        allowed: &Allowed,
    ) -> Result<Elements, MeshError> {
        accessor::read(self.root, self.buffers, index, allowed)
            .map_err(|e| self.bad(format!("node {node}: {e}")))
    }

    fn primitive(
        &mut self,
        p: &json::mesh::Primitive,
        world: &DMat4,
        node: usize,
    ) -> Result<(), MeshError> {
        if p.mode != Checked::Valid(Mode::Triangles) {
            self.skipped.primitives += 1;
            return Ok(());
        }
        let attribute = |s: Semantic| p.attributes.get(&Checked::Valid(s)).copied();
        let Some(position_accessor) = attribute(Semantic::Positions) else {
            return Err(self.bad(format!(
                "node {node}: a primitive has no POSITION attribute"
            )));
        };
        let read = self.read(node, position_accessor, &POSITION)?;
        let positions: Vec<DVec3> = (0..read.len())
            .map(|i| {
                let v = read.get(i);
                world.transform_point3(DVec3::new(v[0], v[1], v[2]))
            })
            .collect();
        let indices: Vec<u32> = match p.indices {
            Some(a) => {
                let read = self.read(node, a, &INDICES)?;
                read.values.iter().map(|&i| i as u32).collect()
            }
            None => (0..positions.len() as u32).collect(),
        };
        if let Some(&i) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(self.bad(format!(
                "node {node}: index {i} is out of range: the primitive has {} vertices",
                positions.len()
            )));
        }
        let n = positions.len();
        let per_vertex = |e: Elements, what: &str| -> Result<Elements, MeshError> {
            if e.len() == n {
                Ok(e)
            } else {
                Err(self.bad(format!(
                    "node {node}: {what} has {} elements for {n} positions",
                    e.len()
                )))
            }
        };
        let colors = match attribute(Semantic::Colors(0)) {
            Some(a) => Some(per_vertex(self.read(node, a, &COLOR)?, "COLOR_0")?),
            None => None,
        };
        let coords = match attribute(Semantic::TexCoords(0)) {
            Some(a) => Some(per_vertex(self.read(node, a, &TEXCOORD)?, "TEXCOORD_0")?),
            None => None,
        };
        let material = self.material(p.material);
        let mut part = TriangleMesh::from_painted_triangles(
            positions,
            indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
            vec![Some(0); indices.len() / 3],
        );
        part.materials = vec![material];
        if let Some(c) = colors {
            part.vertex_colors = (0..n)
                .map(|i| {
                    let c = c.get(i);
                    Some([c[0], c[1], c[2]].map(|v| linear_to_srgb(v as f32)))
                })
                .collect();
        }
        if let Some(t) = coords {
            part.texcoords = (0..n)
                .map(|i| Some([t.get(i)[0] as f32, t.get(i)[1] as f32]))
                .collect();
        }
        self.mesh.append(&part);
        Ok(())
    }

    fn material(&mut self, index: Option<json::Index<json::Material>>) -> Material {
        let default = json::Material::default();
        let m = index.and_then(|i| self.root.get(i)).unwrap_or(&default);
        let pbr = &m.pbr_metallic_roughness;
        let [r, g, b, _] = pbr.base_color_factor.0;
        let texture = pbr
            .base_color_texture
            .as_ref()
            .and_then(|info| self.texture(info.index.value()));
        Material {
            name: m.name.clone().unwrap_or_else(|| "glTF material".into()),
            diffuse: [r, g, b].map(linear_to_srgb),
            texture,
        }
    }

    /// A texture, decoded once; one that cannot be read is a warning.
    fn texture(&mut self, index: usize) -> Option<Arc<Texture>> {
        if let Some(known) = self.textures.get(&index) {
            return known.clone();
        }
        let decoded = self.decode(index);
        let texture = match decoded {
            Ok(t) => Some(Arc::new(t)),
            Err(e) => {
                self.mesh.warnings.push(format!(
                    "{}: texture {index}: {e}; the material keeps its base colour",
                    self.path.display()
                ));
                None
            }
        };
        self.textures.insert(index, texture.clone());
        texture
    }

    fn decode(&self, index: usize) -> Result<Texture, String> {
        let texture = self
            .root
            .textures
            .get(index)
            .ok_or_else(|| format!("the file has {} textures", self.root.textures.len()))?;
        let image = self
            .root
            .get(texture.source)
            .ok_or_else(|| format!("image {} does not exist", texture.source.value()))?;
        let named = image
            .mime_type
            .as_ref()
            .and_then(|m| image::ImageFormat::from_mime_type(&m.0));
        match (&image.buffer_view, &image.uri) {
            (Some(view), _) => {
                let view = self
                    .root
                    .get(*view)
                    .ok_or_else(|| format!("buffer view {} does not exist", view.value()))?;
                let start = view.byte_offset.map_or(0, |o| o.0);
                let bytes = self
                    .buffers
                    .get(view.buffer.value())
                    .and_then(|d| {
                        let end = start.checked_add(view.byte_length.0)?;
                        d.get(usize::try_from(start).ok()?..usize::try_from(end).ok()?)
                    })
                    .ok_or("the image's buffer view is out of range")?;
                decode_texture(bytes, named)
            }
            (None, Some(uri)) => match buffers::data_uri(uri) {
                Some(data) => decode_texture(&data?, named),
                None => {
                    let path = buffers::uri_path(uri).and_then(|p| {
                        self.references
                            .resolve(&self.base, &p)
                            .map_err(|e| e.to_string())
                    })?;
                    load_texture(&path).map_err(|e| e.to_string())
                }
            },
            (None, None) => Err("the image has neither a buffer view nor a URI".into()),
        }
    }
}

/// A node's own transform: its matrix, or its translation, rotation and
/// scale.
fn local_transform(node: &json::Node) -> DMat4 {
    if let Some(m) = node.matrix {
        return DMat4::from_cols_array(&m.map(|v| v as f64));
    }
    let t = node.translation.unwrap_or([0.0; 3]).map(|v| v as f64);
    let [x, y, z, w] = node
        .rotation
        .map_or([0.0, 0.0, 0.0, 1.0], |q| q.0)
        .map(|v| v as f64);
    let s = node.scale.unwrap_or([1.0; 3]).map(|v| v as f64);
    let rotation = DQuat::from_xyzw(x, y, z, w);
    // A zero or non-finite quaternion is no rotation at all.
    let rotation = if rotation.length_squared() > 0.0 && rotation.is_finite() {
        rotation.normalize()
    } else {
        DQuat::IDENTITY
    };
    DMat4::from_scale_rotation_translation(DVec3::from(s), rotation, DVec3::from(t))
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

#[cfg(test)]
mod tests {
    use super::*;
    use base64::Engine as _;

    /// One triangle (0,0,0), (1,0,0), (0,1,0) with COLOR_0 as normalized
    /// bytes (red, green, blue, alpha 255), under a node translated by
    /// (10, 0, 0) whose child is scaled by 2 and holds the mesh; listed
    /// twice as a child, so placed twice.
    fn document(extra_accessor: &str) -> String {
        let mut bin = Vec::new();
        for v in [[0f32, 0., 0.], [1., 0., 0.], [0., 1., 0.]] {
            for c in v {
                bin.extend(c.to_le_bytes());
            }
        }
        bin.extend([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255]);
        let data = base64::engine::general_purpose::STANDARD.encode(&bin);
        format!(
            r#"{{"asset": {{"version": "2.0"}}, "scenes": [{{"nodes": [0]}}],
            "nodes": [{{"translation": [10, 0, 0], "children": [1, 1]}}, {{"scale": [2, 2, 2], "mesh": 0, "name": "tri"}}],
            "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "COLOR_0": 1}}}}]}}],
            "buffers": [{{"byteLength": 48, "uri": "data:application/octet-stream;base64,{data}"}}],
            "bufferViews": [{{"buffer": 0, "byteLength": 36}}, {{"buffer": 0, "byteOffset": 36, "byteLength": 12}}],
            "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}},
                          {{"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4"}}{extra_accessor}]}}"#
        )
    }

    #[test]
    fn nodes_place_their_meshes_with_their_colours() {
        let text = document("");
        let m = load_gltf(
            Path::new("t.gltf"),
            text.as_bytes(),
            None,
            References::Anywhere,
        )
        .unwrap();
        assert_eq!(m.triangles.len(), 2);
        assert_eq!(m.positions[1], DVec3::new(12.0, 0.0, 0.0));
        assert_eq!(m.positions[2], DVec3::new(10.0, 2.0, 0.0));
        let near = |c: Option<[f32; 3]>, want: [f32; 3]| {
            c.unwrap()
                .iter()
                .zip(want)
                .all(|(a, b)| (a - b).abs() < 1e-6)
        };
        assert!(near(m.vertex_colors[0], [1.0, 0.0, 0.0]));
        assert!(near(m.vertex_colors[5], [0.0, 0.0, 1.0]));
        let one = load_gltf(
            Path::new("t.gltf"),
            text.as_bytes(),
            Some("tri"),
            References::Anywhere,
        );
        assert_eq!(one.unwrap().triangles.len(), 2);
    }

    #[test]
    fn a_hostile_accessor_is_an_error_naming_it() {
        let error = |doc: String| {
            load_gltf(
                Path::new("t.gltf"),
                doc.as_bytes(),
                None,
                References::Anywhere,
            )
            .unwrap_err()
            .to_string()
        };
        let text = document("");
        // COLOR_0 as a VEC2.
        let e = error(text.replace(
            r#""normalized": true, "count": 3, "type": "VEC4""#,
            r#""count": 3, "type": "VEC2""#,
        ));
        assert!(
            e.contains("COLOR_0 (accessor 1) is VEC2 of UNSIGNED_BYTE"),
            "{e}"
        );
        // POSITION past the accessors.
        let e = error(text.replace(r#""POSITION": 0"#, r#""POSITION": 99"#));
        assert!(
            e.contains("POSITION names accessor 99, but the file has 2"),
            "{e}"
        );
        // A stride shorter than an element.
        let e = error(text.replace(
            r#"{"buffer": 0, "byteLength": 36}"#,
            r#"{"buffer": 0, "byteLength": 36, "byteStride": 4}"#,
        ));
        assert!(e.contains("byteStride of 4"), "{e}");
        // More elements than the view holds.
        let e = error(text.replace(
            r#""count": 3, "type": "VEC3""#,
            r#""count": 4, "type": "VEC3""#,
        ));
        assert!(e.contains("holds 4 elements"), "{e}");
        // A child that is not there.
        let e = error(text.replace(r#""children": [1, 1]"#, r#""children": [7]"#));
        assert!(e.contains("node 7 does not exist"), "{e}");
    }

    #[test]
    fn a_node_graph_that_instances_exponentially_is_refused_before_it_is_walked() {
        // 40 nodes, each listing the next twice: 2^40 instances.
        let nodes: Vec<String> = (0..40)
            .map(|i| format!(r#"{{"children": [{0}, {0}]}}"#, i + 1))
            .chain([r#"{"mesh": 0}"#.to_string()])
            .collect();
        let text = document("").replace(
            r#"[{"translation": [10, 0, 0], "children": [1, 1]}, {"scale": [2, 2, 2], "mesh": 0, "name": "tri"}]"#,
            &format!("[{}]", nodes.join(", ")),
        );
        let e = load_gltf(
            Path::new("t.gltf"),
            text.as_bytes(),
            None,
            References::Anywhere,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("node instances"), "{e}");
    }

    #[test]
    fn srgb_of_linear() {
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        assert!((linear_to_srgb(0.214) - 0.5).abs() < 0.01);
    }
}
