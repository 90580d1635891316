//! The point of a mesh closest to a query point, for painting voxels with
//! the colour of the surface they stand for.

use super::TriangleMesh;
use glam::{DVec3, IVec3};

/// The point of triangle `abc` closest to `p`, as barycentric weights of
/// a, b and c (Ericson, *Real-Time Collision Detection*, 5.1.5: the Voronoi
/// regions of the corners, then the edges, then the face).
pub fn closest_point_on_triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return DVec3::X;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return DVec3::Y;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return DVec3::new(1.0 - v, v, 0.0);
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return DVec3::Z;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return DVec3::new(1.0 - w, 0.0, w);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return DVec3::new(0.0, 1.0 - w, w);
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    DVec3::new(1.0 - v - w, v, w)
}

/// Triangles bucketed on a uniform grid, for closest-point queries near
/// the surface: the buckets around the query point are searched ring by
/// ring until no nearer triangle can lie further out.
pub struct SurfaceLookup<'a> {
    mesh: &'a TriangleMesh,
    origin: DVec3,
    cell: f64,
    dims: IVec3,
    /// Triangles per bucket, as ranges into `entries`.
    starts: Vec<u32>,
    entries: Vec<u32>,
}

/// Buckets searched in each direction before giving up: a query further
/// than this from the surface has no colour to take.
const MAX_RINGS: i32 = 3;

impl<'a> SurfaceLookup<'a> {
    /// Buckets `mesh` with cubes of side `cell` (model units).
    pub fn new(mesh: &'a TriangleMesh, cell: f64) -> Self {
        let (lo, hi) = mesh.bounds().unwrap_or((DVec3::ZERO, DVec3::ZERO));
        let cell = if cell.is_finite() && cell > 0.0 {
            cell
        } else {
            1.0
        };
        let dims = (((hi - lo) / cell).floor().as_ivec3() + IVec3::ONE).max(IVec3::ONE);
        let mut lookup = Self {
            mesh,
            origin: lo,
            cell,
            dims,
            starts: Vec::new(),
            entries: Vec::new(),
        };
        let buckets = (dims.x * dims.y * dims.z) as usize;
        let mut counts = vec![0u32; buckets + 1];
        let ranges: Vec<(IVec3, IVec3)> = (0..mesh.triangles.len())
            .map(|t| {
                let [a, b, c] = mesh.triangle(t);
                (
                    lookup.bucket_of(a.min(b).min(c)),
                    lookup.bucket_of(a.max(b).max(c)),
                )
            })
            .collect();
        for (l, h) in &ranges {
            lookup.each_bucket(*l, *h, |i| counts[i] += 1);
        }
        let mut acc = 0;
        for c in counts.iter_mut() {
            let n = *c;
            *c = acc;
            acc += n;
        }
        let mut fill = counts.clone();
        let mut entries = vec![0u32; acc as usize];
        for (t, (l, h)) in ranges.iter().enumerate() {
            lookup.each_bucket(*l, *h, |i| {
                entries[fill[i] as usize] = t as u32;
                fill[i] += 1;
            });
        }
        lookup.starts = counts;
        lookup.entries = entries;
        lookup
    }

    fn bucket_of(&self, p: DVec3) -> IVec3 {
        ((p - self.origin) / self.cell)
            .floor()
            .as_ivec3()
            .clamp(IVec3::ZERO, self.dims - IVec3::ONE)
    }

    fn each_bucket(&self, lo: IVec3, hi: IVec3, mut f: impl FnMut(usize)) {
        for z in lo.z..=hi.z {
            for y in lo.y..=hi.y {
                for x in lo.x..=hi.x {
                    f(((z * self.dims.y + y) * self.dims.x + x) as usize);
                }
            }
        }
    }

    /// The triangle nearest to `p` and the barycentric weights of its
    /// nearest point, if a triangle lies within a few buckets of `p`. Ties
    /// go to the lowest triangle index, so the answer is reproducible.
    pub fn nearest(&self, p: DVec3) -> Option<(usize, DVec3)> {
        let home = ((p - self.origin) / self.cell).floor().as_ivec3();
        let mut best: Option<(f64, usize, DVec3)> = None;
        for ring in 0..=MAX_RINGS {
            let lo = (home - IVec3::splat(ring)).max(IVec3::ZERO);
            let hi = (home + IVec3::splat(ring)).min(self.dims - IVec3::ONE);
            if lo.cmpgt(hi).any() {
                continue;
            }
            for z in lo.z..=hi.z {
                for y in lo.y..=hi.y {
                    for x in lo.x..=hi.x {
                        let on_ring = (IVec3::new(x, y, z) - home).abs().max_element() == ring;
                        if !on_ring {
                            continue;
                        }
                        let i = ((z * self.dims.y + y) * self.dims.x + x) as usize;
                        let range = self.starts[i] as usize..self.starts[i + 1] as usize;
                        for &t in &self.entries[range] {
                            let [a, b, c] = self.mesh.triangle(t as usize);
                            let w = closest_point_on_triangle(p, a, b, c);
                            let q = a * w.x + b * w.y + c * w.z;
                            let d = q.distance_squared(p);
                            let better = best
                                .is_none_or(|(bd, bt, _)| d < bd || d == bd && (t as usize) < bt);
                            if better {
                                best = Some((d, t as usize, w));
                            }
                        }
                    }
                }
            }
            // Every triangle reaching into the searched buckets has been
            // seen, so one closer than the searched block's walls is the
            // nearest.
            let walls_lo = self.origin + (home - IVec3::splat(ring)).as_dvec3() * self.cell;
            let walls_hi = self.origin + (home + IVec3::splat(ring + 1)).as_dvec3() * self.cell;
            let clearance = (p - walls_lo).min(walls_hi - p).min_element();
            if let Some((d, _, _)) = best
                && d.sqrt() <= clearance
            {
                break;
            }
        }
        best.map(|(_, t, w)| (t, w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_points_by_region() {
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        let at = |p: DVec3| {
            let w = closest_point_on_triangle(p, a, b, c);
            a * w.x + b * w.y + c * w.z
        };
        assert_eq!(at(DVec3::new(-1.0, -1.0, 0.0)), a);
        assert_eq!(at(DVec3::new(2.0, -0.5, 0.0)), b);
        assert_eq!(at(DVec3::new(0.5, -1.0, 3.0)), DVec3::new(0.5, 0.0, 0.0));
        assert!(at(DVec3::new(1.0, 1.0, 0.0)).abs_diff_eq(DVec3::new(0.5, 0.5, 0.0), 1e-12));
        assert!(at(DVec3::new(0.25, 0.25, 5.0)).abs_diff_eq(DVec3::new(0.25, 0.25, 0.0), 1e-12));
    }

    #[test]
    fn the_lookup_finds_the_nearest_face_of_a_box() {
        let mesh = super::super::shapes::cuboid(DVec3::ZERO, DVec3::splat(4.0), false);
        let lookup = SurfaceLookup::new(&mesh, 1.0);
        // Just inside the +x face, near its middle.
        let (t, w) = lookup.nearest(DVec3::new(3.8, 2.1, 1.9)).expect("near");
        let [a, b, c] = mesh.triangle(t);
        let q = a * w.x + b * w.y + c * w.z;
        assert!((q.x - 4.0).abs() < 1e-12, "{q}");
        assert!(lookup.nearest(DVec3::splat(40.0)).is_none(), "far away");
    }
}
