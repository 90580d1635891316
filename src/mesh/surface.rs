//! What a mesh's surface looks like: its materials (a diffuse colour and
//! optionally a texture map), texture coordinates and vertex colours, and
//! the colour at any point of a triangle.

use super::TriangleMesh;
use glam::DVec3;
use std::sync::Arc;

/// An sRGB colour, 8 bits a channel.
pub type Rgb8 = [u8; 3];

/// A surface's paint: the MTL `Kd` (or glTF base colour) and the texture
/// map that replaces it where the mesh has texture coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The material's name.
    pub name: String,
    /// Diffuse colour, linear 0..1 per channel as MTL writes it.
    pub diffuse: [f32; 3],
    /// Its diffuse texture, when it has one that could be read.
    pub texture: Option<Arc<Texture>>,
}

/// A decoded texture map, rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// Pixels, row by row from the top.
    pub pixels: Vec<Rgb8>,
}

impl Texture {
    /// The texel at `uv`, nearest neighbour. UVs wrap (repeat), and v runs
    /// up from the bottom row as OBJ and most tools write it, so the image's
    /// first row is v = 1.
    pub fn sample(&self, uv: [f32; 2]) -> Rgb8 {
        let wrap = |t: f32| {
            let t = t.rem_euclid(1.0);
            if t.is_finite() { t } else { 0.0 }
        };
        let (u, v) = (wrap(uv[0]), 1.0 - wrap(uv[1]));
        let x = ((u * self.width as f32) as u32).min(self.width - 1);
        let y = ((v * self.height as f32) as u32).min(self.height - 1);
        self.pixels[(y * self.width + x) as usize]
    }
}

/// Converts a 0..1 colour to 8 bits, clamping what lies outside.
pub fn to_rgb8(c: [f32; 3]) -> Rgb8 {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

impl TriangleMesh {
    /// Whether any triangle has a colour of its own.
    pub fn has_color(&self) -> bool {
        !self.vertex_colors.is_empty() || self.material.iter().any(Option::is_some)
    }

    /// The colour of triangle `t` at barycentric coordinates `bary` (weights
    /// of its three corners): the texture where its material has one and
    /// the corners have texture coordinates, else the interpolated vertex
    /// colours where all three corners have one, else the material's
    /// diffuse colour; `None` for a triangle without any.
    pub fn color_at(&self, t: usize, bary: DVec3) -> Option<Rgb8> {
        let corners = self.triangles[t];
        let material = self.material[t].map(|m| &self.materials[m as usize]);
        let weights = [bary.x as f32, bary.y as f32, bary.z as f32];
        if let Some(texture) = material.and_then(|m| m.texture.as_ref())
            && let Some(uvs) = self.corner_values(&self.texcoords, corners)
        {
            let mut uv = [0.0f32; 2];
            for (c, w) in uvs.iter().zip(weights) {
                uv[0] += c[0] * w;
                uv[1] += c[1] * w;
            }
            return Some(texture.sample(uv));
        }
        if let Some(colors) = self.corner_values(&self.vertex_colors, corners) {
            let mut rgb = [0.0f32; 3];
            for (c, w) in colors.iter().zip(weights) {
                for (o, v) in rgb.iter_mut().zip(c) {
                    *o += v * w;
                }
            }
            return Some(to_rgb8(rgb));
        }
        material.map(|m| to_rgb8(m.diffuse))
    }

    fn corner_values<T: Copy>(&self, values: &[Option<T>], corners: [u32; 3]) -> Option<[T; 3]> {
        if values.is_empty() {
            return None;
        }
        let [a, b, c] = corners.map(|i| values[i as usize]);
        Some([a?, b?, c?])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quadrants() -> Texture {
        // Top-left red, top-right green, bottom-left blue, bottom-right white.
        let (r, g, b, w) = ([255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]);
        Texture {
            width: 2,
            height: 2,
            pixels: vec![r, g, b, w],
        }
    }

    #[test]
    fn texture_v_runs_up_and_uvs_wrap() {
        let t = quadrants();
        assert_eq!(t.sample([0.25, 0.75]), [255, 0, 0], "top left is v near 1");
        assert_eq!(t.sample([0.75, 0.75]), [0, 255, 0]);
        assert_eq!(
            t.sample([0.25, 0.25]),
            [0, 0, 255],
            "bottom left is v near 0"
        );
        assert_eq!(t.sample([0.75, 0.25]), [255, 255, 255]);
        assert_eq!(t.sample([1.25, -0.75]), [0, 0, 255], "repeats both ways");
        assert_eq!(t.sample([f32::NAN, 0.75]), [255, 0, 0]);
    }

    #[test]
    fn vertex_colours_interpolate_barycentrically() {
        let mut mesh =
            TriangleMesh::from_triangles(vec![DVec3::ZERO, DVec3::X, DVec3::Y], vec![[0, 1, 2]]);
        assert_eq!(mesh.color_at(0, DVec3::splat(1.0 / 3.0)), None);
        mesh.vertex_colors = vec![
            Some([1.0, 0.0, 0.0]),
            Some([0.0, 1.0, 0.0]),
            Some([0.0, 0.0, 1.0]),
        ];
        assert_eq!(
            mesh.color_at(0, DVec3::new(1.0, 0.0, 0.0)),
            Some([255, 0, 0])
        );
        assert_eq!(
            mesh.color_at(0, DVec3::new(0.5, 0.5, 0.0)),
            Some([128, 128, 0])
        );
    }
}
