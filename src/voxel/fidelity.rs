//! How faithfully a voxel solid keeps a mesh's shape: the share of its
//! surface kept, the voxels standing outside it, the intersection over
//! union with a finer reference, and the feet the model stands on.

use super::components::NEIGHBOURS_IN_LAYER;
use super::grid::{GridSpec, VoxelGrid};
use super::ray_parity;
use crate::automaton::rules::cell_rng::splitmix;
use crate::mesh::{SurfaceLookup, TriangleMesh};
use glam::{DVec3, IVec3, UVec3};
use serde::Serialize;

/// The shape metrics of one solid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ShapeFidelity {
    /// Points sampled uniformly on the surface with a solid voxel within
    /// one voxel (the distance from the point to the voxel's box, in voxels).
    pub surface_kept: f64,
    /// Solid voxels whose centre lies outside the mesh and farther than one
    /// voxel from its surface.
    pub excess: f64,
    /// Intersection over union with the reference solid: each voxel's share
    /// of its 4 × 4 × 4 sub-samples inside the mesh.
    pub iou: f64,
}

/// Surface samples per model: enough that a missing antenna shows.
const SAMPLES: usize = 20_000;

/// The metrics of `solid` (on `spec`) against `mesh`, placed on the same
/// grid. The inside tests are ray parity with a 2-of-3 vote, exact on
/// watertight meshes.
pub fn shape_fidelity(mesh: &TriangleMesh, spec: &GridSpec, solid: &VoxelGrid) -> ShapeFidelity {
    ShapeFidelity {
        surface_kept: surface_kept(mesh, spec, solid),
        excess: excess(mesh, spec, solid),
        iou: iou(mesh, spec, solid),
    }
}

/// A reproducible uniform number in [0, 1) from a counter.
fn unit(seed: u64, n: u64) -> f64 {
    (splitmix(seed ^ splitmix(n)) >> 11) as f64 / (1u64 << 53) as f64
}

/// `SAMPLES` points uniformly on the surface (by area, a fixed seed),
/// each with its triangle: the same points for every solid measured.
pub(crate) fn surface_samples(mesh: &TriangleMesh) -> Vec<(DVec3, usize)> {
    let areas: Vec<f64> = (0..mesh.triangles.len())
        .map(|t| {
            let [a, b, c] = mesh.triangle(t);
            (b - a).cross(c - a).length() / 2.0
        })
        .collect();
    let total: f64 = areas.iter().sum();
    if total <= 0.0 || !total.is_finite() {
        return Vec::new();
    }
    let mut cumulative = Vec::with_capacity(areas.len());
    let mut acc = 0.0;
    for a in &areas {
        acc += a / total;
        cumulative.push(acc);
    }
    (0..SAMPLES as u64)
        .map(|n| {
            let pick = unit(1, 3 * n);
            let t = cumulative
                .partition_point(|&c| c < pick)
                .min(areas.len() - 1);
            let (mut u, mut v) = (unit(2, 3 * n + 1), unit(3, 3 * n + 2));
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            let [a, b, c] = mesh.triangle(t);
            (a + (b - a) * u + (c - a) * v, t)
        })
        .collect()
}

/// The share of surface samples with a solid voxel within one voxel.
pub fn surface_kept(mesh: &TriangleMesh, spec: &GridSpec, solid: &VoxelGrid) -> f64 {
    let samples = surface_samples(mesh);
    if samples.is_empty() {
        return 0.0;
    }
    let kept = samples
        .iter()
        .filter(|(p, _)| within_one_voxel(solid, spec.to_grid(*p)))
        .count();
    kept as f64 / samples.len() as f64
}

/// Whether a solid voxel's box lies within one voxel (grid units) of `p`.
fn within_one_voxel(solid: &VoxelGrid, p: DVec3) -> bool {
    nearest_voxel(solid, p, 2, DVec3::ONE) <= 1.0
}

/// The least distance from `g` to a voxel box of `cells` within `reach`
/// cells (ring by ring, stopping once no farther ring can be nearer),
/// each axis scaled by `scale`.
pub(crate) fn nearest_voxel(cells: &VoxelGrid, g: DVec3, reach: i32, scale: DVec3) -> f64 {
    let home = g.floor().as_ivec3();
    let mut best = f64::INFINITY;
    for ring in 0..=reach {
        for z in -ring..=ring {
            for y in -ring..=ring {
                for x in -ring..=ring {
                    let o = IVec3::new(x, y, z);
                    if o.abs().max_element() != ring || !cells.get_signed(home + o) {
                        continue;
                    }
                    let centre = (home + o).as_dvec3() + 0.5;
                    let gap = ((g - centre).abs() - 0.5).max(DVec3::ZERO) * scale;
                    best = best.min(gap.length());
                }
            }
        }
        // A voxel of the next ring lies at least `ring` whole voxels away.
        if best <= ring as f64 * scale.min_element() {
            break;
        }
    }
    best
}

/// The share of solid voxels outside the mesh by more than one voxel.
pub fn excess(mesh: &TriangleMesh, spec: &GridSpec, solid: &VoxelGrid) -> f64 {
    let count = solid.count();
    if count == 0 {
        return 0.0;
    }
    let inside = ray_parity::voxelize(mesh, spec);
    let lookup = SurfaceLookup::new(mesh, spec.voxel_size.max_element());
    let outside_far = solid
        .occupied()
        .filter(|c| !inside.get(*c))
        .filter(|c| {
            let centre = spec.origin + (c.as_dvec3() + 0.5) * spec.voxel_size;
            // Farther than one voxel (in grid units), or beyond the search.
            lookup.nearest(centre).is_none_or(|(t, w)| {
                let [a, b, cc] = mesh.triangle(t);
                let q = a * w.x + b * w.y + cc * w.z;
                ((centre - q) / spec.voxel_size).length() > 1.0
            })
        })
        .count();
    outside_far as f64 / count as f64
}

/// Intersection over union with a finer reference solid.
pub fn iou(mesh: &TriangleMesh, spec: &GridSpec, solid: &VoxelGrid) -> f64 {
    let fine_spec = GridSpec {
        dims: spec.dims * 4,
        origin: spec.origin,
        voxel_size: spec.voxel_size / 4.0,
    };
    let fine = ray_parity::voxelize(mesh, &fine_spec);
    let mut share = vec![0u32; solid.len()];
    for c in fine.occupied() {
        share[solid.index(c / 4)] += 1;
    }
    let (mut inter, mut union) = (0.0, 0.0);
    for (i, &n) in share.iter().enumerate() {
        let f = n as f64 / 64.0;
        if solid.get_index(i) {
            inter += f;
            union += 1.0;
        } else {
            union += f;
        }
    }
    if union == 0.0 { 1.0 } else { inter / union }
}

/// Separate footprints (4-connected in the layer) of `grid`'s lowest
/// occupied layer, and that layer's number.
pub fn feet(grid: &VoxelGrid) -> (usize, Option<u32>) {
    let Some(y) = grid.lowest_layer() else {
        return (0, None);
    };
    let d = grid.dims();
    let mut seen = vec![false; (d.x * d.z) as usize];
    let mut feet = 0;
    for start in 0..d.x * d.z {
        let c = UVec3::new(start % d.x, y, start / d.x);
        if seen[start as usize] || !grid.get(c) {
            continue;
        }
        feet += 1;
        let mut stack = vec![c];
        seen[start as usize] = true;
        while let Some(c) = stack.pop() {
            for dd in NEIGHBOURS_IN_LAYER {
                let n = c.as_ivec3() + dd;
                if grid.get_signed(n) {
                    let i = (n.z as u32 * d.x + n.x as u32) as usize;
                    if !seen[i] {
                        seen[i] = true;
                        stack.push(n.as_uvec3());
                    }
                }
            }
        }
    }
    (feet, Some(y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn a_box_on_the_grid_is_kept_exactly() {
        let mesh = shapes::cuboid(DVec3::ZERO, DVec3::new(6.0, 4.0, 5.0), false);
        let spec = GridSpec::unit(UVec3::new(6, 4, 5));
        let full = VoxelGrid::from_cells(
            spec.dims,
            (0..120).map(|i| UVec3::new(i % 6, i / 30, (i / 6) % 5)),
        );
        let f = shape_fidelity(&mesh, &spec, &full);
        assert_eq!(
            f,
            ShapeFidelity {
                surface_kept: 1.0,
                excess: 0.0,
                iou: 1.0
            }
        );
        assert_eq!(feet(&full), (1, Some(0)));
        // Without its top layer: 1/4 of the volume gone, the top face's
        // points still within one voxel of the layer below.
        let mut lower = full.clone();
        for c in full.occupied().filter(|c| c.y == 3) {
            lower.set(c, false);
        }
        let f = shape_fidelity(&mesh, &spec, &lower);
        assert_eq!((f.surface_kept, f.excess, f.iou), (1.0, 0.0, 0.75));
        // A voxel two voxels outside the box is excess: 1 of 121.
        let dims = UVec3::new(9, 4, 5);
        let mut wide = VoxelGrid::new(dims);
        for c in full.occupied() {
            wide.set(c, true);
        }
        wide.set(UVec3::new(8, 0, 0), true);
        let spec = GridSpec::unit(dims);
        assert_eq!(excess(&mesh, &spec, &wide), 1.0 / 121.0);
        assert_eq!(feet(&wide), (2, Some(0)));
    }

    #[test]
    fn a_sphere_is_kept_whole_with_no_excess() {
        let mesh = shapes::sphere(DVec3::splat(8.0), 6.0, 64);
        let spec = GridSpec::unit(UVec3::splat(16));
        let solid = ray_parity::voxelize(&mesh, &spec);
        let f = shape_fidelity(&mesh, &spec, &solid);
        // Every surface point is within a voxel of one whose centre is
        // inside; no voxel centre is outside at all.
        assert_eq!((f.surface_kept, f.excess), (1.0, 0.0));
        // The centres-inside solid against a 4× finer one: a sphere of
        // radius 6 voxels loses and gains part of a voxel-thick shell.
        assert!(f.iou > 0.85 && f.iou < 1.0, "{}", f.iou);
        // Half the sphere gone: surface points on the far half are lost.
        let mut half = solid.clone();
        for c in solid.occupied().filter(|c| c.x >= 9) {
            half.set(c, false);
        }
        let kept = surface_kept(&mesh, &spec, &half);
        // The points with x ≤ 10 (2 to 10 of 2 to 14): two thirds of the
        // sphere's area.
        assert!((kept - 2.0 / 3.0).abs() < 0.02, "{kept}");
    }
}
