//! Small features the sculpture loses: a horn, a tail, a hand. The share
//! of the surface kept within one voxel says 1.000 while a horn is gone,
//! so this names what is lost: each part of the mesh (triangles joined by
//! their corners: a horn or an eye modelled on its own) a stud long or
//! more none of whose points touches a brick, and each group of surface
//! points a stud long or more farther than a voxel from every brick (a
//! part that stands out and is gone), with its size and place. Beside
//! them: where the model is thin (less than two voxels thick along the
//! surface's normal), the share of its surface within half a voxel of a
//! brick, and the distance from the model's surface to the bricks (the
//! mean and the largest, the one-sided Hausdorff distance) in millimetres
//! of the built model.

use super::components::CUBE_OFFSETS;
use super::fidelity::{nearest_voxel, surface_samples};
use super::grid::{GridSpec, VoxelGrid};
use super::{box_sat, ray_parity, solidify};
use crate::ldraw_format::{LDU_PER_PLATE, LDU_PER_STUD};
use crate::mesh::TriangleMesh;
use crate::union_find::UnionFind;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{DVec3, IVec3};
use serde::Serialize;

/// Thinner than this (voxels, along the normal) is a small feature.
const THIN: f64 = 2.0;

/// A point is kept with a sculpture voxel this near (voxels): a part a
/// voxel thick set slantwise is a staircase of single voxels, and its
/// faces lie up to about a voxel from them.
const KEPT_WITHIN: f64 = 1.0;

/// A point this near a voxel (voxels) touches it: a part of the mesh none
/// of whose points does has no brick.
const TOUCHING: f64 = 1e-9;

/// A thin point is covered with a sculpture voxel this near (voxels).
const COVERED_WITHIN: f64 = 0.5;

/// Samples along the normal per voxel when measuring thickness.
const STEPS_PER_VOXEL: u32 = 4;

/// How much finer than the grid the inside test is: a part half a voxel
/// thick holds a fine voxel's centre.
const FINE_GRID: u32 = 2;

/// The most cells the fine inside test may have; a larger grid measures
/// thickness on a coarser one.
const MAX_FINE_CELLS: u64 = 1 << 25;

/// A lost feature is reported from this long (millimetres: a stud) and
/// this many surface points on.
const MIN_LOST_MM: f64 = 8.0;
const MIN_LOST_SAMPLES: usize = 4;

/// The farthest a sculpture voxel is searched for (voxels); farther
/// points count at this distance.
const MAX_SEARCH: i32 = 24;

/// Millimetres a voxel spans in the built model: a stud wide, `plates`
/// plates tall (an LDraw unit is 0.4 mm).
fn voxel_mm(plates: u32) -> DVec3 {
    let stud = LDU_PER_STUD as f64 * 0.4;
    DVec3::new(stud, (LDU_PER_PLATE as u32 * plates) as f64 * 0.4, stud)
}

/// A part of the model's surface with no brick.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LostFeature {
    /// Its longest side, in millimetres of the built model.
    pub size_mm: f64,
    /// The voxel at its middle: stud x, layer, stud z.
    pub at: [u32; 3],
    /// The surface points it holds.
    pub samples: usize,
}

impl LostFeature {
    /// In words, for the summary.
    pub fn describe(&self) -> String {
        format!(
            "a part of {:.0} mm at (x {}, layer {}, z {}) has no brick",
            self.size_mm, self.at[0], self.at[1], self.at[2]
        )
    }
}

/// What the sculpture keeps of the model's small features and how far
/// its voxels are from the model's surface.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FeatureFidelity {
    /// Surface points where the model is thinner than two voxels.
    pub thin_samples: usize,
    /// The share of those with a sculpture voxel within half a voxel
    /// (1 where there are none).
    pub thin_kept: f64,
    /// The mean distance from a surface point to the nearest sculpture
    /// voxel, in millimetres.
    pub mean_distance_mm: f64,
    /// The largest such distance: the one-sided Hausdorff distance.
    pub hausdorff_mm: f64,
    /// The features lost, largest first: parts of the mesh that touch no
    /// brick, and groups of surface points farther than a voxel from
    /// every brick.
    pub lost: Vec<LostFeature>,
}

impl FeatureFidelity {
    /// In a sentence, for the summary: the features lost (the five
    /// largest), or that none is.
    pub fn summary(&self) -> String {
        let distance = format!(
            "the model's surface lies {:.1} mm from the bricks on average, {:.0} mm at most",
            self.mean_distance_mm, self.hausdorff_mm
        );
        if self.lost.is_empty() {
            return format!(
                "shape: no small feature lost ({} surface points where the model is thinner than two voxels, {:.0}% within half a voxel of a brick); {distance}",
                self.thin_samples,
                self.thin_kept * 100.0
            );
        }
        let named: Vec<String> = self
            .lost
            .iter()
            .take(5)
            .map(LostFeature::describe)
            .collect();
        format!(
            "shape: {} small feature{} lost: {}{}; {distance}",
            self.lost.len(),
            if self.lost.len() == 1 { "" } else { "s" },
            named.join("; "),
            if self.lost.len() > 5 { "; …" } else { "" }
        )
    }
}

/// Measures `cells` (the sculpture's voxels on `spec`) against `mesh`,
/// placed on the same grid.
pub fn feature_fidelity(
    mesh: &TriangleMesh,
    spec: &GridSpec,
    cells: &VoxelGrid,
    plates_per_layer: u32,
) -> FeatureFidelity {
    let mm = voxel_mm(plates_per_layer);
    let samples = surface_samples(mesh);
    if samples.is_empty() {
        return FeatureFidelity {
            thin_kept: 1.0,
            ..Default::default()
        };
    }
    let thickness = Thickness::new(mesh, spec);
    // The points on the model's outside, in grid units, with their
    // triangles and normals: a face inside the solid (a leg's top inside
    // the body) shows nowhere and needs no brick.
    let visible: Vec<(DVec3, usize, DVec3)> = samples
        .iter()
        .map(|&(p, t)| {
            let [a, b, c] = mesh.triangle(t);
            // A normal scales the other way from a point.
            let normal = ((b - a).cross(c - a) * spec.voxel_size).normalize_or_zero();
            (spec.to_grid(p), t, normal)
        })
        .filter(|&(g, _, normal)| !thickness.hidden(g, normal))
        .collect();
    if visible.is_empty() {
        return FeatureFidelity {
            thin_kept: 1.0,
            ..Default::default()
        };
    }
    let (mut sum, mut largest) = (0.0, 0.0f64);
    let (mut thin, mut thin_kept) = (0, 0);
    for &(g, _, normal) in &visible {
        let d = distance_mm(cells, g, mm);
        sum += d;
        largest = largest.max(d);
        if normal != DVec3::ZERO && thickness.along(g, normal) < THIN {
            thin += 1;
            thin_kept += (voxel_distance(cells, g, 1) <= COVERED_WITHIN) as usize;
        }
    }
    // Parts of the mesh (a horn, an eye made on its own) none of whose
    // points lies in a brick, then what else lies more than a voxel from
    // every brick.
    let part = mesh_parts(mesh);
    let mut parts: HashMap<u32, Vec<usize>> = HashMap::default();
    for (i, &(_, t, _)) in visible.iter().enumerate() {
        parts.entry(part[t]).or_default().push(i);
    }
    let mut lost = Vec::new();
    let mut in_lost_part = vec![false; visible.len()];
    let mut keys: Vec<u32> = parts.keys().copied().collect();
    keys.sort_unstable();
    for key in keys {
        let members = &parts[&key];
        if members
            .iter()
            .all(|&i| voxel_distance(cells, visible[i].0, 1) > TOUCHING)
            && let Some(feature) = feature_of(members.iter().map(|&i| visible[i].0).collect(), mm)
        {
            lost.push(feature);
            members.iter().for_each(|&i| in_lost_part[i] = true);
        }
    }
    let far: Vec<DVec3> = (0..visible.len())
        .filter(|&i| !in_lost_part[i] && voxel_distance(cells, visible[i].0, 1) > KEPT_WITHIN)
        .map(|i| visible[i].0)
        .collect();
    lost.extend(group(&far, mm));
    lost.sort_by(|a, b| b.size_mm.total_cmp(&a.size_mm).then(a.at.cmp(&b.at)));
    FeatureFidelity {
        thin_samples: thin,
        thin_kept: if thin == 0 {
            1.0
        } else {
            thin_kept as f64 / thin as f64
        },
        mean_distance_mm: sum / visible.len() as f64,
        hausdorff_mm: largest,
        lost,
    }
}

/// Each triangle's part: triangles that share a corner (by position, as
/// a file may repeat a vertex for its texture seams) are one part.
fn mesh_parts(mesh: &TriangleMesh) -> Vec<u32> {
    let mut first: HashMap<[u64; 3], u32> = HashMap::default();
    let mut parts = UnionFind::new(mesh.triangles.len());
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for &v in tri {
            let p = mesh.positions[v as usize];
            let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
            let other = *first.entry(key).or_insert(t as u32);
            parts.union(other, t as u32);
        }
    }
    parts.labels().0
}

/// The inside test the thickness is measured on: the mesh voxelized
/// `scale` times finer than the grid, by parity and by its box surface
/// filled.
struct Thickness {
    fine: VoxelGrid,
    scale: f64,
}

impl Thickness {
    fn new(mesh: &TriangleMesh, spec: &GridSpec) -> Self {
        let cells = spec.dims.as_u64vec3().element_product();
        let mut scale = FINE_GRID;
        while scale > 1 && cells * u64::from(scale).pow(3) > MAX_FINE_CELLS {
            scale /= 2;
        }
        let fine_spec = GridSpec {
            dims: spec.dims * scale,
            origin: spec.origin,
            voxel_size: spec.voxel_size / scale as f64,
        };
        // Parity alone calls the overlap of two closed parts (a trunk
        // entering a crown) outside; the box surface filled from outside
        // calls it inside, and parity still fills a mesh with a hole.
        let mut fine = ray_parity::voxelize(mesh, &fine_spec);
        let filled = solidify::solidify(&box_sat::voxelize(mesh, &fine_spec));
        for i in 0..fine.len() {
            if filled.get_index(i) {
                fine.set_index(i, true);
            }
        }
        Self {
            fine,
            scale: scale as f64,
        }
    }

    /// Whether the surface at `g` lies inside the solid on both sides (half
    /// a voxel along `normal` each way): a face of one part inside another.
    fn hidden(&self, g: DVec3, normal: DVec3) -> bool {
        [0.5, -0.5].into_iter().all(|s| self.inside(g + normal * s))
    }

    /// Whether the point `g` (grid units) is inside the mesh.
    fn inside(&self, g: DVec3) -> bool {
        self.fine.get_signed((g * self.scale).floor().as_ivec3())
    }

    /// How much of the line through `g` (grid units) along `normal`, two
    /// voxels each way, lies inside the mesh, in voxels: a point of a
    /// thick body has two voxels of it on its inner side alone.
    fn along(&self, g: DVec3, normal: DVec3) -> f64 {
        let steps = (THIN * STEPS_PER_VOXEL as f64) as i32;
        let inside = (-steps..=steps)
            .filter(|&k| self.inside(g + normal * (k as f64 / STEPS_PER_VOXEL as f64)))
            .count();
        inside as f64 / STEPS_PER_VOXEL as f64
    }
}

/// The distance (grid units) from `g` to the nearest voxel of `cells`,
/// searched `reach` cells around `g`'s own; infinite where none is there.
fn voxel_distance(cells: &VoxelGrid, g: DVec3, reach: i32) -> f64 {
    nearest_voxel(cells, g, reach, DVec3::ONE)
}

/// The distance in millimetres from `g` to the nearest voxel of `cells`,
/// at most `MAX_SEARCH` voxels.
fn distance_mm(cells: &VoxelGrid, g: DVec3, mm: DVec3) -> f64 {
    let d = nearest_voxel(cells, g, MAX_SEARCH, mm);
    d.min(MAX_SEARCH as f64 * mm.min_element())
}

/// The lost points grouped where their voxels touch (of the 26 around),
/// each group large enough to name.
fn group(points: &[DVec3], mm: DVec3) -> Vec<LostFeature> {
    let mut by_cell: HashMap<IVec3, Vec<usize>> = HashMap::default();
    for (i, p) in points.iter().enumerate() {
        by_cell.entry(p.floor().as_ivec3()).or_default().push(i);
    }
    let mut cells: Vec<IVec3> = by_cell.keys().copied().collect();
    cells.sort_unstable_by_key(|c| (c.y, c.z, c.x));
    let mut seen: HashSet<IVec3> = HashSet::default();
    let mut lost = Vec::new();
    for &start in &cells {
        if !seen.insert(start) {
            continue;
        }
        let mut stack = vec![start];
        let mut members = Vec::new();
        while let Some(c) = stack.pop() {
            members.extend(by_cell[&c].iter().map(|&i| points[i]));
            for o in CUBE_OFFSETS {
                let n = c + o;
                if by_cell.contains_key(&n) && seen.insert(n) {
                    stack.push(n);
                }
            }
        }
        lost.extend(feature_of(members, mm));
    }
    lost
}

/// The feature `points` (grid units) make, where it is large enough to
/// name: a stud long and `MIN_LOST_SAMPLES` points.
fn feature_of(points: Vec<DVec3>, mm: DVec3) -> Option<LostFeature> {
    let lo = points.iter().copied().fold(DVec3::INFINITY, DVec3::min);
    let hi = points.iter().copied().fold(DVec3::NEG_INFINITY, DVec3::max);
    let size_mm = ((hi - lo) * mm).max_element();
    (size_mm >= MIN_LOST_MM && points.len() >= MIN_LOST_SAMPLES).then(|| {
        let middle = (points.iter().sum::<DVec3>() / points.len() as f64).max(DVec3::ZERO);
        LostFeature {
            size_mm,
            at: middle.floor().as_uvec3().to_array(),
            samples: points.len(),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;
    use crate::voxel::repair;
    use glam::UVec3;

    /// A sphere of radius 6 voxels with a horn on top, half a voxel
    /// thick, 5 voxels tall (y 13 to 18), that crosses no voxel centre.
    fn horned() -> (TriangleMesh, GridSpec) {
        let mut mesh = shapes::sphere(DVec3::splat(8.0), 6.0, 64);
        mesh.append(&shapes::cuboid(
            DVec3::new(7.6, 13.0, 7.6),
            DVec3::new(8.1, 18.0, 8.1),
            false,
        ));
        (mesh, GridSpec::unit(UVec3::new(16, 20, 16)))
    }

    #[test]
    fn a_smooth_body_has_no_thin_points_and_stays_within_a_voxel() {
        let mesh = shapes::sphere(DVec3::splat(8.0), 6.0, 64);
        let spec = GridSpec::unit(UVec3::splat(16));
        let f = feature_fidelity(&mesh, &spec, &ray_parity::voxelize(&mesh, &spec), 3);
        assert_eq!((f.thin_samples, f.thin_kept, f.lost.len()), (0, 1.0, 0));
        // Every point lies within half a voxel's diagonal of a voxel whose
        // centre is inside: under 8 mm (a stud) everywhere.
        assert!(
            f.hausdorff_mm > 0.0 && f.hausdorff_mm < 8.0,
            "{}",
            f.hausdorff_mm
        );
        assert!(f.mean_distance_mm < f.hausdorff_mm);
    }

    #[test]
    fn a_horn_no_voxel_centre_lies_in_is_named_lost_until_its_box_voxels_are_kept() {
        let (mesh, spec) = horned();
        let ray = ray_parity::voxelize(&mesh, &spec);
        let f = feature_fidelity(&mesh, &spec, &ray, 3);
        assert!(f.thin_samples > 200, "{}", f.thin_samples);
        // The horn is a part of its own; it shows from the sphere's top
        // (y 14, where the sphere's voxels end) to 18, and none of that
        // touches a voxel: the whole of it is lost, 4 voxels of 9.6 mm
        // (38.4 mm), its middle at y 16.
        assert_eq!(f.lost.len(), 1, "{:?}", f.lost);
        let horn = &f.lost[0];
        assert!(
            horn.size_mm > 37.0 && horn.size_mm < 38.4 + 1e-9,
            "{}",
            horn.size_mm
        );
        assert_eq!(horn.at, [7, 16, 7]);
        assert_eq!(
            horn.describe(),
            format!(
                "a part of {:.0} mm at (x 7, layer {}, z 7) has no brick",
                horn.size_mm, horn.at[1]
            )
        );
        // The horn is thin where it stands out of the sphere (y 14 to
        // 18), and covered (within half a voxel) from 14 to 14.5: an
        // eighth of it.
        assert!(f.thin_kept > 0.1 && f.thin_kept < 0.15, "{}", f.thin_kept);
        // Its tip is 4 voxels (38.4 mm) above the sphere's voxels.
        assert!(
            f.hausdorff_mm > 35.0 && f.hausdorff_mm < 38.4 + 1e-9,
            "{}",
            f.hausdorff_mm
        );
        // With the box voxels of the horn the hybrid method adds, nothing
        // is lost.
        let mut kept = ray.clone();
        assert!(repair::add_thin_parts(&mut kept, &ray, &box_sat::voxelize(&mesh, &spec)) > 0);
        let f = feature_fidelity(&mesh, &spec, &kept, 3);
        assert_eq!((f.thin_kept, f.lost.len()), (1.0, 0));
        assert!(f.hausdorff_mm < 8.0, "{}", f.hausdorff_mm);
    }

    #[test]
    fn a_part_of_its_own_lying_on_the_body_with_no_brick_is_named() {
        // A plate 4 voxels square and 0.4 thick just over the sphere's top
        // (y 14.05 to 14.45): within half a voxel of the sphere's voxels,
        // so kept by distance, but no point of it touches a voxel.
        let mut mesh = shapes::sphere(DVec3::splat(8.0), 6.0, 64);
        let plate = shapes::cuboid(
            DVec3::new(5.6, 14.05, 5.6),
            DVec3::new(9.6, 14.45, 9.6),
            false,
        );
        mesh.append(&plate);
        let spec = GridSpec::unit(UVec3::new(16, 20, 16));
        let ray = ray_parity::voxelize(&mesh, &spec);
        let f = feature_fidelity(&mesh, &spec, &ray, 3);
        assert_eq!(f.lost.len(), 1, "{:?}", f.lost);
        // 4 voxels of 8 mm, its samples short of the corners.
        assert!(
            f.lost[0].size_mm > 30.0 && f.lost[0].size_mm <= 32.0,
            "{:?}",
            f.lost
        );
        assert_eq!(f.lost[0].at, [7, 14, 7]);
        // With its layer of voxels, it touches them.
        let mut kept = ray.clone();
        for x in 5..10 {
            for z in 5..10 {
                kept.set(UVec3::new(x, 14, z), true);
            }
        }
        assert!(feature_fidelity(&mesh, &spec, &kept, 3).lost.is_empty());
    }
}
