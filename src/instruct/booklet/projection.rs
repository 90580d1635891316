//! The isometric projection of the booklet's pictures.
//!
//! A view turns the model a quarter turn at a time about the vertical
//! axis, then looks down at it from the (+x, +y, +z) corner: the top, the
//! +x side and the +z side of each brick face the reader. A stud is one
//! unit across and a layer 1.2 units high where it is a brick, 0.4 where
//! it is a plate, as real bricks are 8 mm by 9.6 mm and plates 3.2 mm.

use glam::{IVec3, UVec3, Vec2, Vec3};
use serde::Serialize;

/// A layer's height over a stud's width: a plate is 3.2 mm over 8 mm, and
/// a layer `plates_per_layer` plates.
pub fn layer_height(plates_per_layer: u32) -> f32 {
    0.4 * plates_per_layer as f32
}

/// Where a picture's points come from: the turn, the pixels per stud and
/// the pixel the turned grid's origin lands on.
///
/// A point (x, y, z) of the grid (in studs and layers) is first turned:
/// view 1 takes it to (d.z − z, y, x), view 2 to (d.x − x, y, d.z − z),
/// view 3 to (z, y, d.x − x), where d is the grid's size. Then, with
/// Y = `layer` · y (1.2 for bricks), the pixel is
/// `origin + scale · ((X − Z) cos 30°, (X + Z) sin 30° − Y · √(2/3))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Projection {
    /// Quarter turns about the vertical axis, 0 to 3.
    pub view: u8,
    /// The grid's size in studs and layers.
    pub dims: UVec3,
    /// A layer's height over a stud's width (`layer_height`).
    pub layer: f32,
    /// Pixels a stud.
    pub scale: f32,
    /// The pixel the turned grid's origin lands on.
    pub origin: Vec2,
}

const COS30: f32 = 0.866_025_4;
const SIN30: f32 = 0.5;
/// How much of a vertical length an isometric view shows: √(2/3).
const RISE: f32 = 0.816_496_6;

impl Projection {
    /// The grid's size after the turn.
    pub fn turned_dims(view: u8, dims: UVec3) -> UVec3 {
        if view % 2 == 1 {
            UVec3::new(dims.z, dims.y, dims.x)
        } else {
            dims
        }
    }

    /// A grid point after the turn (studs and layers).
    pub fn turn(&self, p: Vec3) -> Vec3 {
        let d = self.dims.as_vec3();
        match self.view % 4 {
            0 => p,
            1 => Vec3::new(d.z - p.z, p.y, p.x),
            2 => Vec3::new(d.x - p.x, p.y, d.z - p.z),
            _ => Vec3::new(p.z, p.y, d.x - p.x),
        }
    }

    /// The box of grid cells `[pos, pos + size)` after the turn, as its
    /// lowest cell and size.
    pub fn turn_box(&self, pos: IVec3, size: UVec3) -> (IVec3, UVec3) {
        let a = self.turn(pos.as_vec3());
        let b = self.turn((pos + size.as_ivec3()).as_vec3());
        let lo = a.min(b).round().as_ivec3();
        let hi = a.max(b).round().as_ivec3();
        (lo, (hi - lo).as_uvec3())
    }

    /// The pixel of a point already turned.
    pub fn screen(&self, t: Vec3) -> Vec2 {
        self.origin
            + self.scale
                * Vec2::new(
                    (t.x - t.z) * COS30,
                    (t.x + t.z) * SIN30 - t.y * self.layer * RISE,
                )
    }

    /// The pixel of a grid point.
    pub fn project(&self, p: Vec3) -> Vec2 {
        self.screen(self.turn(p))
    }

    /// The unscaled extent of the grid box `[lo, hi)` in view `view` with
    /// layers `layer` high: its
    /// least and greatest pixel at scale 1 and origin 0.
    pub fn extent(view: u8, dims: UVec3, layer: f32, lo: IVec3, hi: IVec3) -> (Vec2, Vec2) {
        let unit = Projection {
            view,
            dims,
            layer,
            scale: 1.0,
            origin: Vec2::ZERO,
        };
        let mut min = Vec2::splat(f32::MAX);
        let mut max = Vec2::splat(f32::MIN);
        for corner in 0..8 {
            let pick = |bit: i32, a: i32, b: i32| if corner & bit == 0 { a } else { b };
            let c = IVec3::new(
                pick(1, lo.x, hi.x),
                pick(2, lo.y, hi.y),
                pick(4, lo.z, hi.z),
            );
            let s = unit.project(c.as_vec3());
            min = min.min(s);
            max = max.max(s);
        }
        (min, max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_turn_is_a_rotation_and_four_are_none() {
        let dims = UVec3::new(4, 2, 3);
        let p = Vec3::new(1.0, 1.0, 0.5);
        let mut q = p;
        let mut d = dims;
        for _ in 0..4 {
            let proj = Projection {
                view: 1,
                dims: d,
                layer: 1.2,
                scale: 1.0,
                origin: Vec2::ZERO,
            };
            q = proj.turn(q);
            d = Projection::turned_dims(1, d);
        }
        assert_eq!(q, p);
        // View 1 is a turn, not a mirror: x goes to z and z to −x.
        let v1 = Projection {
            view: 1,
            dims,
            layer: 1.2,
            scale: 1.0,
            origin: Vec2::ZERO,
        };
        let o = v1.turn(Vec3::ZERO);
        let ex = v1.turn(Vec3::X) - o;
        let ez = v1.turn(Vec3::Z) - o;
        assert_eq!(ex.cross(ez), Vec3::X.cross(Vec3::Z));
    }

    #[test]
    fn the_top_of_a_unit_cell_is_a_rhombus() {
        let p = Projection {
            view: 0,
            dims: UVec3::ONE,
            layer: 1.2,
            scale: 10.0,
            origin: Vec2::ZERO,
        };
        let a = p.project(Vec3::new(0.0, 1.0, 0.0));
        let b = p.project(Vec3::new(1.0, 1.0, 0.0));
        let c = p.project(Vec3::new(0.0, 1.0, 1.0));
        // Both edges are 10 px long, 30° off the horizontal, down-right and
        // down-left.
        assert!(((b - a).length() - 10.0).abs() < 1e-4);
        assert!(((c - a).length() - 10.0).abs() < 1e-4);
        assert!((b - a).y > 0.0 && (b - a).x > 0.0);
        assert!((c - a).y > 0.0 && (c - a).x < 0.0);
        // One layer up is 1.2 √(2/3) · 10 px up.
        let up = p.project(Vec3::new(0.0, 2.0, 0.0)) - a;
        assert!((up.y + 12.0 * 0.816_496_6).abs() < 1e-3 && up.x == 0.0);
    }
}
