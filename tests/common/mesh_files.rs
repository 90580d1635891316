//! An L-shaped mesh for the format tests: chiral, so a mirror shows.

use glam::DVec3;
use legolizer::mesh::{TriangleMesh, shapes};

/// An L-shaped closed mesh (chiral enough to catch a mirror), z up when
/// `z_up`.
pub fn ell(z_up: bool) -> TriangleMesh {
    let mut m = shapes::cuboid(DVec3::ZERO, DVec3::new(4.0, 1.0, 1.0), false);
    m.append(&shapes::cuboid(
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(1.0, 1.0, 3.0),
        false,
    ));
    m.append(&shapes::cuboid(
        DVec3::new(0.0, 1.0, 2.0),
        DVec3::new(1.0, 3.0, 3.0),
        false,
    ));
    if z_up {
        // y up becomes z up: (x, y, z) → (x, −z, y), a rotation.
        for p in &mut m.positions {
            *p = DVec3::new(p.x, -p.z, p.y);
        }
    }
    m
}

pub fn triangles(m: &TriangleMesh) -> Vec<[DVec3; 3]> {
    (0..m.triangles.len()).map(|t| m.triangle(t)).collect()
}
