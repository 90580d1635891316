//! Ray-parity voxelization (Nooruddin & Turk; the seed's Algorithm 1).
//!
//! For each principal axis, every triangle is scan-converted onto the pixel
//! centres of the perpendicular plane, so a ray is only ever tested against
//! the triangles that cover it. The hit depths of each pixel are sorted and
//! parity-filled; a voxel is inside when at least two of the three axes say
//! so, which bridges the holes a single axis sees in a mesh that is not
//! watertight.

use super::grid::{GridSpec, VoxelGrid};
use crate::mesh::TriangleMesh;
use glam::DVec3;

/// Tiny, unequal offsets of the sample points so that a ray never passes
/// exactly through a shared edge or vertex of a grid-aligned mesh (which
/// would count one crossing twice and flip the parity).
const JITTER: [f64; 2] = [1.234_567e-7, 2.718_281e-7];

/// The solid of `mesh` on `spec` by ray parity with a 2-of-3 vote.
pub fn voxelize(mesh: &TriangleMesh, spec: &GridSpec) -> VoxelGrid {
    let dims = spec.dims;
    let mut votes = vec![0u8; (dims.x * dims.y * dims.z) as usize];
    let grid_tris: Vec<[DVec3; 3]> = (0..mesh.triangles.len())
        .map(|i| mesh.triangle(i).map(|p| spec.to_grid(p)))
        .collect();
    let mut out = VoxelGrid::new(dims);
    for axis in 0..3 {
        let (u_axis, v_axis) = ((axis + 1) % 3, (axis + 2) % 3);
        let (nu, nv, nd) = (
            dims[u_axis] as usize,
            dims[v_axis] as usize,
            dims[axis] as usize,
        );
        let mut hits: Vec<(u32, f64)> = Vec::new();
        for tri in &grid_tris {
            scan_triangle(tri, axis, u_axis, v_axis, nu, nv, &mut hits);
        }
        hits.sort_unstable_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        for run in hits.chunk_by(|a, b| a.0 == b.0) {
            let pixel = run[0].0 as usize;
            let (iu, iv) = (pixel % nu, pixel / nu);
            for pair in run.chunks_exact(2) {
                // Voxels whose centre lies between an entry and its exit.
                let first = (pair[0].1 - 0.5).ceil().max(0.0) as usize;
                let last = ((pair[1].1 - 0.5).floor() as i64).min(nd as i64 - 1);
                for d in first as i64..=last {
                    let mut c = glam::UVec3::ZERO;
                    c[axis] = d as u32;
                    c[u_axis] = iu as u32;
                    c[v_axis] = iv as u32;
                    votes[out.index(c)] += 1;
                }
            }
        }
    }
    for (i, &v) in votes.iter().enumerate() {
        out.set_index(i, v >= 2);
    }
    out
}

/// Appends (pixel, depth) for every pixel centre of the (u, v) plane that
/// the triangle covers.
fn scan_triangle(
    tri: &[DVec3; 3],
    axis: usize,
    u: usize,
    v: usize,
    nu: usize,
    nv: usize,
    hits: &mut Vec<(u32, f64)>,
) {
    let p = tri.map(|q| (q[u], q[v], q[axis]));
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area.abs() < 1e-14 {
        return; // parallel to the rays: never crossed
    }
    let (min_u, max_u) = min_max(p[0].0, p[1].0, p[2].0);
    let (min_v, max_v) = min_max(p[0].1, p[1].1, p[2].1);
    let u0 = ((min_u - 0.5).ceil().max(0.0)) as usize;
    let u1 = ((max_u - 0.5).floor()).min(nu as f64 - 1.0);
    let v0 = ((min_v - 0.5).ceil().max(0.0)) as usize;
    let v1 = ((max_v - 0.5).floor()).min(nv as f64 - 1.0);
    if u1 < 0.0 || v1 < 0.0 {
        return;
    }
    for iv in v0..=v1 as usize {
        for iu in u0..=u1 as usize {
            let su = iu as f64 + 0.5 + JITTER[0];
            let sv = iv as f64 + 0.5 + JITTER[1];
            // Barycentric weights from signed sub-areas.
            let w0 = edge(p[1], p[2], su, sv) / area;
            let w1 = edge(p[2], p[0], su, sv) / area;
            let w2 = 1.0 - w0 - w1;
            if w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0 {
                let depth = w0 * p[0].2 + w1 * p[1].2 + w2 * p[2].2;
                hits.push(((iv * nu + iu) as u32, depth));
            }
        }
    }
}

fn edge(a: (f64, f64, f64), b: (f64, f64, f64), x: f64, y: f64) -> f64 {
    (b.0 - a.0) * (y - a.1) - (b.1 - a.1) * (x - a.0)
}

fn min_max(a: f64, b: f64, c: f64) -> (f64, f64) {
    (a.min(b).min(c), a.max(b).max(c))
}
