//! Triangle meshes: loading OBJ files and placing them on the voxel grid.

mod closest_point;
mod error;
mod file_writers;
mod gltf;
mod mtl;
mod obj;
mod obj_writer;
mod ply;
mod references;
pub mod shapes;
mod stl;
mod surface;
mod texture;
mod up_axis;

pub use closest_point::{SurfaceLookup, closest_point_on_triangle};
pub use error::MeshError;
pub use file_writers::{ascii_ply, ascii_stl, binary_ply, binary_stl, glb, gltf_buffer, gltf_json};
pub use gltf::load_gltf;
pub use obj::load_obj;
pub use obj_writer::{ObjFiles, to_obj, to_obj_with_materials};
pub use ply::load_ply;
pub use references::{OutsideFolder, References};
pub use stl::load_stl;
pub use surface::{Material, Rgb8, Texture, to_rgb8};
pub use texture::{TextureError, load_texture};
pub use up_axis::to_y_up;

use glam::DVec3;

/// The largest mesh file (or glTF buffer) read.
pub(crate) const MAX_FILE_BYTES: u64 = 2 << 30;

/// A triangle soup with what its surface looks like (materials, texture
/// coordinates, vertex colours), kept for painting the voxels.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Each triangle's index into `materials`.
    pub material: Vec<Option<u32>>,
    /// The materials triangles name.
    pub materials: Vec<Material>,
    /// Texture coordinates per position; empty when the mesh has none.
    pub texcoords: Vec<Option<[f32; 2]>>,
    /// Colours (0..1) per position; empty when the mesh has none.
    pub vertex_colors: Vec<Option<[f32; 3]>>,
    /// Triangles dropped on load because they were degenerate or not finite.
    pub skipped: usize,
    /// Warnings of the load that lost colour but not shape (a missing
    /// texture, a broken material file), for the user to see.
    pub warnings: Vec<String>,
}

impl TriangleMesh {
    /// Builds a mesh from positions and triangles, dropping (and counting)
    /// triangles with non-finite corners or no area.
    pub fn from_triangles(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Self {
        let materials = vec![None; triangles.len()];
        Self::from_painted_triangles(positions, triangles, materials)
    }

    /// As `from_triangles`, with each triangle's material index; the caller
    /// sets `materials`, `texcoords` and `vertex_colors`.
    pub fn from_painted_triangles(
        positions: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        materials: Vec<Option<u32>>,
    ) -> Self {
        let mut mesh = TriangleMesh {
            positions,
            ..Default::default()
        };
        for (tri, material) in triangles.into_iter().zip(materials) {
            let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
            let finite = a.is_finite() && b.is_finite() && c.is_finite();
            if finite && (b - a).cross(c - a).length_squared() > 0.0 {
                mesh.triangles.push(tri);
                mesh.material.push(material);
            } else {
                mesh.skipped += 1;
            }
        }
        mesh
    }

    /// Gives every triangle `material`, replacing any materials it had: a
    /// shape painted one colour.
    pub fn painted(mut self, material: Material) -> Self {
        self.materials = vec![material];
        self.material = vec![Some(0); self.triangles.len()];
        self
    }

    /// The corners of triangle `i`.
    pub fn triangle(&self, i: usize) -> [DVec3; 3] {
        self.triangles[i].map(|v| self.positions[v as usize])
    }

    /// Axis-aligned bounds of the vertices that triangles use.
    pub fn bounds(&self) -> Option<(DVec3, DVec3)> {
        let mut used = self
            .triangles
            .iter()
            .flatten()
            .map(|&v| self.positions[v as usize]);
        let first = used.next()?;
        Some(used.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
    }

    /// Appends another mesh, as when combining test shapes; per-vertex data
    /// one of the two lacks is padded with `None`.
    pub fn append(&mut self, other: &TriangleMesh) {
        fn pad<T: Clone>(
            own: &mut Vec<Option<T>>,
            own_len: usize,
            theirs: &[Option<T>],
            len: usize,
        ) {
            if own.is_empty() && theirs.is_empty() {
                return;
            }
            own.resize(own_len, None);
            if theirs.is_empty() {
                own.resize(own_len + len, None);
            } else {
                own.extend_from_slice(theirs);
            }
        }
        let base = self.positions.len() as u32;
        let (own_len, len) = (self.positions.len(), other.positions.len());
        pad(&mut self.texcoords, own_len, &other.texcoords, len);
        pad(&mut self.vertex_colors, own_len, &other.vertex_colors, len);
        self.positions.extend_from_slice(&other.positions);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|v| v + base)));
        let material_base = self.materials.len() as u32;
        self.materials.extend_from_slice(&other.materials);
        self.material
            .extend(other.material.iter().map(|m| m.map(|m| m + material_base)));
        self.skipped += other.skipped;
        self.warnings.extend_from_slice(&other.warnings);
    }
}
