//! Triangle meshes: loading OBJ files and placing them on the voxel grid.

mod obj;
mod obj_writer;
pub mod shapes;
mod up_axis;

pub use obj::{MeshError, load_obj};
pub use obj_writer::to_obj;
pub use up_axis::to_y_up;

use glam::DVec3;

/// A triangle soup with one optional diffuse colour per triangle, kept for
/// the colour stage of the pipeline.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    pub colors: Vec<Option<[f32; 3]>>,
    /// Triangles dropped on load because they were degenerate or not finite.
    pub skipped: usize,
}

impl TriangleMesh {
    /// Builds a mesh from positions and triangles, dropping (and counting)
    /// triangles with non-finite corners or no area.
    pub fn from_triangles(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Self {
        let colors = vec![None; triangles.len()];
        Self::from_colored_triangles(positions, triangles, colors)
    }

    pub fn from_colored_triangles(
        positions: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        colors: Vec<Option<[f32; 3]>>,
    ) -> Self {
        let mut mesh = TriangleMesh {
            positions,
            ..Default::default()
        };
        for (tri, color) in triangles.into_iter().zip(colors) {
            let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
            let finite = a.is_finite() && b.is_finite() && c.is_finite();
            if finite && (b - a).cross(c - a).length_squared() > 0.0 {
                mesh.triangles.push(tri);
                mesh.colors.push(color);
            } else {
                mesh.skipped += 1;
            }
        }
        mesh
    }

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

    /// Appends another mesh, as when combining test shapes.
    pub fn append(&mut self, other: &TriangleMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|v| v + base)));
        self.colors.extend_from_slice(&other.colors);
        self.skipped += other.skipped;
    }
}
