//! Box–triangle overlap by the separating-axis theorem (Akenine-Möller),
//! and the surface voxelizer built on it.
//!
//! The thirteen axes are tested in the order the seed gives: the nine edge
//! cross products first (empirically the fastest to reject), then the three
//! box normals, then the triangle's plane.

use super::grid::{GridSpec, VoxelGrid};
use crate::mesh::TriangleMesh;
use glam::{DVec3, UVec3};

/// Whether the triangle overlaps (or touches) the box `center ± half`.
pub fn triangle_box_overlap(center: DVec3, half: DVec3, tri: &[DVec3; 3]) -> bool {
    let v = tri.map(|p| p - center);
    let t = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];

    // 1. The nine axes e_i × t_j.
    for edge in t {
        for i in 0..3 {
            let a = match i {
                0 => DVec3::new(0.0, -edge.z, edge.y),
                1 => DVec3::new(edge.z, 0.0, -edge.x),
                _ => DVec3::new(-edge.y, edge.x, 0.0),
            };
            let p = [a.dot(v[0]), a.dot(v[1]), a.dot(v[2])];
            let r = half.x * a.x.abs() + half.y * a.y.abs() + half.z * a.z.abs();
            let (lo, hi) = (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]));
            if lo > r || hi < -r {
                return false;
            }
        }
    }

    // 2. The box normals: the triangle's bounding box against the box.
    for a in 0..3 {
        let lo = v[0][a].min(v[1][a]).min(v[2][a]);
        let hi = v[0][a].max(v[1][a]).max(v[2][a]);
        if lo > half[a] || hi < -half[a] {
            return false;
        }
    }

    // 3. The triangle's plane against the box.
    let n = t[0].cross(t[1]);
    plane_box_overlap(n, v[0], half)
}

fn plane_box_overlap(normal: DVec3, vert: DVec3, half: DVec3) -> bool {
    let mut vmin = DVec3::ZERO;
    let mut vmax = DVec3::ZERO;
    for a in 0..3 {
        if normal[a] > 0.0 {
            vmin[a] = -half[a] - vert[a];
            vmax[a] = half[a] - vert[a];
        } else {
            vmin[a] = half[a] - vert[a];
            vmax[a] = -half[a] - vert[a];
        }
    }
    if normal.dot(vmin) > 0.0 {
        return false;
    }
    normal.dot(vmax) >= 0.0
}

/// Marks every voxel a triangle overlaps: the shell of the model. Each
/// triangle scans only its own voxel range grown by two voxels (the seed's
/// margin for where the grid starts), and within it skips the voxels whose
/// box cannot reach the triangle's bounds, which the box-normal axes would
/// reject anyway: the result is the same, at a third of the tests.
pub fn voxelize(mesh: &TriangleMesh, spec: &GridSpec) -> VoxelGrid {
    let mut out = VoxelGrid::new(spec.dims);
    let max = spec.dims.as_ivec3() - 1;
    let half = DVec3::splat(0.5);
    for i in 0..mesh.triangles.len() {
        // In grid units every voxel is a unit cube; the affine map from model
        // space preserves overlap.
        let tri = mesh.triangle(i).map(|p| spec.to_grid(p));
        let (tri_lo, tri_hi) = (
            tri[0].min(tri[1]).min(tri[2]),
            tri[0].max(tri[1]).max(tri[2]),
        );
        let grown_lo = tri_lo.floor().as_ivec3() - 2;
        let grown_hi = tri_hi.floor().as_ivec3() + 2;
        // Voxel k spans [k, k + 1]: it can touch the bounds only from
        // ceil(lo) - 1 to floor(hi).
        let reach_lo = tri_lo.ceil().as_ivec3() - 1;
        let reach_hi = tri_hi.floor().as_ivec3();
        let lo = grown_lo.max(reach_lo).max(glam::IVec3::ZERO);
        let hi = grown_hi.min(reach_hi).min(max);
        for y in lo.y..=hi.y {
            for z in lo.z..=hi.z {
                for x in lo.x..=hi.x {
                    let c = UVec3::new(x as u32, y as u32, z as u32);
                    if out.get(c) {
                        continue;
                    }
                    if triangle_box_overlap(c.as_dvec3() + half, half, &tri) {
                        out.set(c, true);
                    }
                }
            }
        }
    }
    out
}
