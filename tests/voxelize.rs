//! Voxelization and preprocessing on meshes the tests build themselves.

use glam::{DVec3, UVec3};
use legolizer::config::{
    Isolated, PreprocessConfig, ShellThickness, Vertical, VoxelAspect, VoxelMethod,
};
use legolizer::mesh::{TriangleMesh, shapes};
use legolizer::voxel::components::components;
use legolizer::voxel::{self, GridSpec, VoxelGrid, hollow};

const METHODS: [VoxelMethod; 3] = [VoxelMethod::Ray, VoxelMethod::Box, VoxelMethod::Hybrid];

fn spec_for(mesh: &TriangleMesh, resolution: u32) -> GridSpec {
    let (lo, hi) = mesh.bounds().unwrap();
    GridSpec::fit(
        lo,
        hi,
        resolution,
        VoxelAspect::Cube,
        Vertical::Bricks,
        1 << 26,
    )
    .unwrap()
}

fn solid(mesh: &TriangleMesh, resolution: u32, method: VoxelMethod) -> VoxelGrid {
    voxel::voxelize_mesh(mesh, spec_for(mesh, resolution), method).solid
}

/// Ray parity and the hybrid classify voxels by their centres, so their
/// volume is the sphere's. The box method keeps every voxel the surface
/// touches, so its solid is thicker by about half a voxel all round (the
/// seed's "VM_box is thicker"): bounded above, never below the sphere.
#[test]
fn sphere_volume_is_within_two_percent_for_every_method_that_classifies_centres() {
    let r = 20.0;
    let mesh = shapes::sphere(DVec3::ZERO, r, 96);
    let exact = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
    for method in [VoxelMethod::Ray, VoxelMethod::Hybrid] {
        let count = solid(&mesh, 40, method).count() as f64;
        let err = (count - exact).abs() / exact;
        assert!(
            err < 0.02,
            "{method:?}: {count} voxels vs {exact:.0} ({:.2}%)",
            err * 100.0
        );
    }
    let boxed = solid(&mesh, 40, VoxelMethod::Box).count() as f64;
    let shell = 4.0 * std::f64::consts::PI * r * r;
    assert!(
        boxed > exact && boxed < exact + shell,
        "Box: {boxed} voxels"
    );
    let hybrid = solid(&mesh, 40, VoxelMethod::Hybrid);
    let boxed = solid(&mesh, 40, VoxelMethod::Box);
    assert!(
        hybrid.occupied().all(|c| boxed.get(c)),
        "the box solid contains the hybrid one"
    );
}

#[test]
fn grid_aligned_cube_is_exact() {
    let mesh = shapes::cuboid(DVec3::ZERO, DVec3::splat(10.0), false);
    for method in METHODS {
        let grid = solid(&mesh, 10, method);
        assert_eq!(grid.dims(), UVec3::splat(10));
        assert_eq!(grid.count(), 1000, "{method:?}");
    }
    // At brick aspect the same cube is 10 wide and 10 / 1.2 → 9 layers tall.
    let mesh = shapes::cuboid(DVec3::ZERO, DVec3::new(12.0, 12.0, 12.0), false);
    let (lo, hi) = mesh.bounds().unwrap();
    let spec = GridSpec::fit(lo, hi, 12, VoxelAspect::Brick, Vertical::Bricks, 1 << 20).unwrap();
    assert_eq!(spec.dims, UVec3::new(12, 10, 12));
    let grid = voxel::voxelize_mesh(&mesh, spec, VoxelMethod::Hybrid).solid;
    assert_eq!(grid.count(), 12 * 10 * 12);
}

#[test]
fn torus_hole_stays_empty() {
    let mesh = shapes::torus(DVec3::ZERO, 12.0, 4.0, 96);
    for method in METHODS {
        let grid = solid(&mesh, 32, method);
        let d = grid.dims();
        let (cx, cz) = (d.x / 2, d.z / 2);
        // The hole has radius 8 voxels; its middle must be empty on every layer.
        for y in 0..d.y {
            for (x, z) in [(cx, cz), (cx - 1, cz), (cx, cz - 1), (cx - 1, cz - 1)] {
                assert!(
                    !grid.get(UVec3::new(x, y, z)),
                    "{method:?} filled the hole at ({x}, {y}, {z})"
                );
            }
        }
        // The ring itself is there: a voxel in the middle of the tube.
        assert!(grid.get(UVec3::new(cx + 12, d.y / 2, cz)), "{method:?}");
        assert_eq!(components(&grid).sizes.len(), 1, "{method:?}");
    }
}

#[test]
fn two_disjoint_spheres_make_two_components_and_the_smaller_is_removed() {
    let mut mesh = shapes::sphere(DVec3::new(-10.0, 0.0, 0.0), 8.0, 48);
    mesh.append(&shapes::sphere(DVec3::new(12.0, 0.0, 0.0), 4.0, 48));
    let v = voxel::voxelize_mesh(&mesh, spec_for(&mesh, 32), VoxelMethod::Hybrid);
    let config = PreprocessConfig {
        isolated: Isolated::Remove,
        remove_isolated: None,
        hollow: false,
        shell: ShellThickness::uniform(2),
    };
    let pre = voxel::preprocess(&v.solid, &config);
    assert_eq!(pre.component_sizes.len(), 2);
    assert!(pre.component_sizes[0] > pre.component_sizes[1] * 4);
    assert_eq!(pre.cleaning.parts_removed, 1);
    assert_eq!(pre.cleaning.voxels_removed, pre.component_sizes[1]);
    assert_eq!(pre.clean.count(), pre.component_sizes[0]);
    // What is left is the big sphere: nothing right of the gap.
    assert!(pre.clean.occupied().all(|c| c.x < 18));
}

/// Two blocks joined by a thin diagonal rod: the ray method sees the rod
/// only where pixel centres fall inside it, a staircase of voxels touching
/// by edges; the hybrid repair adds the corners from the box result.
#[test]
fn thin_rod_broken_by_rays_is_reconnected_by_the_hybrid_repair() {
    let mut mesh = shapes::cuboid(DVec3::ZERO, DVec3::splat(4.0), false);
    mesh.append(&shapes::cuboid(
        DVec3::new(12.0, 0.0, 12.0),
        DVec3::new(16.0, 4.0, 16.0),
        false,
    ));
    mesh.append(&shapes::cylinder(
        DVec3::new(4.0, 2.5, 4.0),
        DVec3::new(12.0, 2.5, 12.0),
        0.3,
        12,
    ));
    let v = voxel::voxelize_mesh(&mesh, spec_for(&mesh, 16), VoxelMethod::Hybrid);
    let ray_parts = components(v.ray.as_ref().unwrap()).sizes.len();
    assert!(
        ray_parts > 1,
        "the ray result should be broken, got {ray_parts} component"
    );
    assert!(v.connectivity_added > 0);
    assert_eq!(
        components(&v.solid).sizes.len(),
        1,
        "hybrid must reconnect the rod"
    );
}

/// A box missing its top face. Ray parity: the X and Z rays still see it
/// closed, so two of three axes vote it solid. Box: the shell cannot be
/// solidified (rays escape through the open top), so it stays a shell.
#[test]
fn box_missing_a_face_is_documented_not_a_panic() {
    let mesh = shapes::cuboid(DVec3::ZERO, DVec3::splat(10.0), true);
    assert_eq!(solid(&mesh, 10, VoxelMethod::Ray).count(), 1000);
    assert_eq!(solid(&mesh, 10, VoxelMethod::Hybrid).count(), 1000);
    let boxed = solid(&mesh, 10, VoxelMethod::Box);
    // Walls and floor are one voxel thick; the top layer is the rim only.
    assert_eq!(boxed.count(), 1000 - 8 * 8 * 9);
}

#[test]
fn hollow_cube_has_exact_thickness_on_every_side() {
    let n = 12;
    let grid = VoxelGrid::from_cells(
        UVec3::splat(n),
        (0..n * n * n).map(|i| UVec3::new(i % n, i / (n * n), (i / n) % n)),
    );
    let shell = ShellThickness {
        neg_x: 1,
        pos_x: 2,
        bottom: 3,
        top: 1,
        neg_z: 2,
        pos_z: 4,
    };
    let out = hollow::hollow(&grid, &shell);
    for x in 0..n {
        for y in 0..n {
            for z in 0..n {
                let expected = x < 1 || x >= n - 2 || y < 3 || y >= n - 1 || z < 2 || z >= n - 4;
                assert_eq!(out.get(UVec3::new(x, y, z)), expected, "({x}, {y}, {z})");
            }
        }
    }
}

#[test]
fn hollowing_keeps_the_model_connected_and_inside_the_solid() {
    let mesh = shapes::sphere(DVec3::ZERO, 12.0, 64);
    let solid = solid(&mesh, 24, VoxelMethod::Hybrid);
    let config = PreprocessConfig {
        isolated: Isolated::Remove,
        remove_isolated: None,
        hollow: true,
        shell: ShellThickness::uniform(2),
    };
    let pre = voxel::preprocess(&solid, &config);
    assert!(pre.hollow.count() < solid.count() / 2);
    assert!(pre.hollow.occupied().all(|c| solid.get(c)));
    assert_eq!(components(&pre.hollow).sizes.len(), 1);
}
