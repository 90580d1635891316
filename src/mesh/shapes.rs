//! Closed, consistently oriented meshes built in code: the shapes of the
//! tests and of the sample models the project ships.

use super::TriangleMesh;
use glam::DVec3;
use std::f64::consts::TAU;

/// An axis-aligned box; `open_top` leaves out its +Y face.
pub fn cuboid(lo: DVec3, hi: DVec3, open_top: bool) -> TriangleMesh {
    let corner = |i: u32| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    let positions = (0..8).map(corner).collect();
    // Quads wound counter-clockwise seen from outside.
    let mut quads = vec![
        [0, 4, 6, 2], // -x
        [1, 3, 7, 5], // +x
        [0, 1, 5, 4], // -y
        [0, 2, 3, 1], // -z
        [4, 5, 7, 6], // +z
    ];
    if !open_top {
        quads.push([2, 6, 7, 3]); // +y
    }
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    TriangleMesh::from_triangles(positions, triangles)
}

/// An axis-aligned box whose six faces map to the six tiles of a 3 × 2
/// texture atlas: −x, +x, −y on the bottom row (v 0..½), −z, +z, +y on the
/// top row, each tile's u running along the face's first axis. Without a
/// material: the caller paints it.
pub fn textured_cuboid(lo: DVec3, hi: DVec3) -> TriangleMesh {
    let corner = |i: u32| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    // Quads wound counter-clockwise seen from outside, in tile order.
    let quads = [
        [0, 4, 6, 2], // -x
        [1, 3, 7, 5], // +x
        [0, 1, 5, 4], // -y
        [0, 2, 3, 1], // -z
        [4, 5, 7, 6], // +z
        [2, 6, 7, 3], // +y
    ];
    let mut positions = Vec::new();
    let mut texcoords = Vec::new();
    let mut triangles = Vec::new();
    for (tile, q) in quads.iter().enumerate() {
        let (tu, tv) = ((tile % 3) as f32 / 3.0, (tile / 3) as f32 / 2.0);
        let base = positions.len() as u32;
        for (k, &c) in q.iter().enumerate() {
            positions.push(corner(c));
            let (du, dv) = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][k];
            texcoords.push(Some([tu + du / 3.0, tv + dv / 2.0]));
        }
        triangles.push([base, base + 1, base + 2]);
        triangles.push([base, base + 2, base + 3]);
    }
    let mut mesh = TriangleMesh::from_triangles(positions, triangles);
    mesh.texcoords = texcoords;
    mesh
}

/// A UV sphere with `segments` around and `segments / 2` from pole to pole.
pub fn sphere(center: DVec3, radius: f64, segments: u32) -> TriangleMesh {
    let rings = (segments / 2).max(2);
    surface_of_revolution(segments, rings, |u, v| {
        let (theta, phi) = (u * TAU, v * std::f64::consts::PI);
        center + radius * DVec3::new(phi.sin() * theta.cos(), -phi.cos(), phi.sin() * theta.sin())
    })
}

/// A torus around the Y axis.
pub fn torus(center: DVec3, major: f64, minor: f64, segments: u32) -> TriangleMesh {
    let mut mesh = TriangleMesh::default();
    let tube = segments / 2;
    for i in 0..segments {
        for j in 0..tube {
            let (a, b) = (
                i as f64 / segments as f64 * TAU,
                j as f64 / tube as f64 * TAU,
            );
            let ring = DVec3::new(a.cos(), 0.0, a.sin());
            mesh.positions
                .push(center + ring * (major + minor * b.cos()) + DVec3::Y * minor * b.sin());
        }
    }
    let idx = |i: u32, j: u32| (i % segments) * tube + (j % tube);
    let mut triangles = Vec::new();
    for i in 0..segments {
        for j in 0..tube {
            let (p, q, r, s) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            triangles.push([p, r, q]);
            triangles.push([p, s, r]);
        }
    }
    TriangleMesh::from_triangles(mesh.positions, triangles)
}

/// A closed cylinder of `radius` from `a` to `b`.
pub fn cylinder(a: DVec3, b: DVec3, radius: f64, segments: u32) -> TriangleMesh {
    let axis = (b - a).normalize();
    let side = axis.any_orthonormal_vector();
    let up = axis.cross(side);
    let mut positions = vec![a, b];
    for end in [a, b] {
        for i in 0..segments {
            let t = i as f64 / segments as f64 * TAU;
            positions.push(end + radius * (side * t.cos() + up * t.sin()));
        }
    }
    let ring = |end: u32, i: u32| 2 + end * segments + i % segments;
    let mut triangles = Vec::new();
    for i in 0..segments {
        triangles.push([0, ring(0, i + 1), ring(0, i)]);
        triangles.push([1, ring(1, i), ring(1, i + 1)]);
        triangles.push([ring(0, i), ring(0, i + 1), ring(1, i + 1)]);
        triangles.push([ring(0, i), ring(1, i + 1), ring(1, i)]);
    }
    TriangleMesh::from_triangles(positions, triangles)
}

/// The classic heart surface (x² + 9/4·y² + z² − 1)³ − x²z³ − 9/80·y²z³ = 0,
/// turned so its point is down along −Y, scaled to `size`. Each vertex of a
/// UV sphere is pushed along its direction onto the surface by bisection,
/// which keeps the mesh closed and free of self-intersections.
pub fn heart(size: f64, segments: u32) -> TriangleMesh {
    let inside = |p: DVec3| {
        // Heart coordinates: z up, y depth.
        let (x, y, z) = (p.x, p.z, p.y);
        let a = x * x + 2.25 * y * y + z * z - 1.0;
        a * a * a - x * x * z * z * z - 0.1125 * y * y * z * z * z < 0.0
    };
    let rings = (segments / 2).max(2);
    surface_of_revolution(segments, rings, |u, v| {
        let (theta, phi) = (u * TAU, v * std::f64::consts::PI);
        let dir = DVec3::new(phi.sin() * theta.cos(), -phi.cos(), phi.sin() * theta.sin());
        let (mut lo, mut hi) = (0.0, 2.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if inside(dir * mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        dir * lo * size * 0.5
    })
}

/// A closed surface from a map of the unit square whose v = 0 and v = 1
/// edges collapse to poles.
fn surface_of_revolution(
    segments: u32,
    rings: u32,
    at: impl Fn(f64, f64) -> DVec3,
) -> TriangleMesh {
    let mut positions = vec![at(0.0, 0.0), at(0.0, 1.0)];
    for r in 1..rings {
        for s in 0..segments {
            positions.push(at(s as f64 / segments as f64, r as f64 / rings as f64));
        }
    }
    let idx = |r: u32, s: u32| 2 + (r - 1) * segments + s % segments;
    let mut triangles = Vec::new();
    for s in 0..segments {
        triangles.push([0, idx(1, s), idx(1, s + 1)]);
        triangles.push([1, idx(rings - 1, s + 1), idx(rings - 1, s)]);
        for r in 1..rings - 1 {
            let (p, q, u, w) = (idx(r, s), idx(r, s + 1), idx(r + 1, s + 1), idx(r + 1, s));
            triangles.push([p, w, u]);
            triangles.push([p, u, q]);
        }
    }
    TriangleMesh::from_triangles(positions, triangles)
}

/// Signed volume by the divergence theorem: positive for an outward-wound
/// closed mesh. Tests use it to check the shapes themselves.
pub fn volume(mesh: &TriangleMesh) -> f64 {
    (0..mesh.triangles.len())
        .map(|i| {
            let [a, b, c] = mesh.triangle(i);
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_closed_and_outward() {
        let cube = cuboid(DVec3::ZERO, DVec3::splat(2.0), false);
        assert!((volume(&cube) - 8.0).abs() < 1e-9);
        let s = sphere(DVec3::ONE, 1.0, 64);
        let exact = 4.0 / 3.0 * std::f64::consts::PI;
        assert!((volume(&s) - exact).abs() / exact < 0.01, "{}", volume(&s));
        let t = torus(DVec3::ZERO, 3.0, 1.0, 64);
        let exact = 2.0 * std::f64::consts::PI.powi(2) * 3.0;
        assert!((volume(&t) - exact).abs() / exact < 0.01, "{}", volume(&t));
        let c = cylinder(DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0), 1.0, 64);
        assert!(
            (volume(&c) - 2.0 * std::f64::consts::PI).abs() < 0.02,
            "{}",
            volume(&c)
        );
    }
}
