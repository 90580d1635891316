//! The separating-axis box–triangle test against a brute-force reference:
//! clip the triangle by the six planes of the box (Sutherland–Hodgman); they
//! overlap exactly when something is left.

use glam::DVec3;
use legolizer::voxel::box_sat::triangle_box_overlap;
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};

fn clip_reference(center: DVec3, half: DVec3, tri: &[DVec3; 3]) -> bool {
    let mut poly: Vec<DVec3> = tri.to_vec();
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            // Keep the side where sign * (p - center)[axis] <= half[axis].
            let inside = |p: &DVec3| sign * (p[axis] - center[axis]) <= half[axis];
            let mut out = Vec::new();
            for i in 0..poly.len() {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                let (ia, ib) = (inside(&a), inside(&b));
                if ia {
                    out.push(a);
                }
                if ia != ib {
                    let da = sign * (a[axis] - center[axis]) - half[axis];
                    let db = sign * (b[axis] - center[axis]) - half[axis];
                    out.push(a + (b - a) * (da / (da - db)));
                }
            }
            poly = out;
            if poly.is_empty() {
                return false;
            }
        }
    }
    true
}

fn random_point(rng: &mut Xoshiro256PlusPlus, spread: f64) -> DVec3 {
    DVec3::new(
        rng.random_range(-spread..spread),
        rng.random_range(-spread..spread),
        rng.random_range(-spread..spread),
    )
}

#[test]
fn sat_agrees_with_clipping_on_random_pairs() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0x5A7);
    let (mut overlaps, mut borderline) = (0, 0);
    let n = 20_000;
    for _ in 0..n {
        let center = random_point(&mut rng, 1.0);
        let half = DVec3::new(
            rng.random_range(0.1..1.0),
            rng.random_range(0.1..1.0),
            rng.random_range(0.1..1.0),
        );
        // Triangles of every size: slivers, small ones, ones larger than the box.
        let scale = [0.2, 1.0, 3.0][rng.random_range(0..3)];
        let anchor = random_point(&mut rng, 1.5);
        let tri = [
            anchor,
            anchor + random_point(&mut rng, scale),
            anchor + random_point(&mut rng, scale),
        ];
        let sat = triangle_box_overlap(center, half, &tri);
        let reference = clip_reference(center, half, &tri);
        if sat != reference {
            // Only a pair that touches within rounding may disagree: the
            // reference must flip between a slightly smaller and larger box.
            let shrunk = clip_reference(center, half * (1.0 - 1e-9), &tri);
            let grown = clip_reference(center, half * (1.0 + 1e-9), &tri);
            assert_ne!(
                shrunk, grown,
                "SAT {sat} vs reference {reference}: {center:?} {half:?} {tri:?}"
            );
            borderline += 1;
        }
        overlaps += reference as usize;
    }
    // The sample exercises both answers.
    assert!(
        overlaps > n / 10 && overlaps < n * 9 / 10,
        "{overlaps} overlaps"
    );
    assert!(borderline < 5, "{borderline} borderline cases");
}

#[test]
fn sat_exact_cases() {
    let c = DVec3::ZERO;
    let h = DVec3::splat(0.5);
    // A triangle through the box centre.
    assert!(triangle_box_overlap(
        c,
        h,
        &[
            DVec3::new(-2.0, 0.0, -2.0),
            DVec3::new(2.0, 0.0, -2.0),
            DVec3::new(0.0, 0.0, 2.0)
        ]
    ));
    // Beside the box, its bounding box apart.
    assert!(!triangle_box_overlap(
        c,
        h,
        &[
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0)
        ]
    ));
    // Bounding boxes overlap, but the triangle passes the corner: only an
    // edge cross-product axis separates them.
    assert!(!triangle_box_overlap(
        c,
        h,
        &[
            DVec3::new(0.6, 0.6, -1.0),
            DVec3::new(0.6, 0.6, 1.0),
            DVec3::new(2.0, -0.9, 0.0)
        ]
    ));
    // A large triangle whose plane misses the box.
    assert!(!triangle_box_overlap(
        c,
        h,
        &[
            DVec3::new(-5.0, 0.8, -5.0),
            DVec3::new(5.0, 0.8, -5.0),
            DVec3::new(0.0, 0.8, 5.0)
        ]
    ));
    // Touching a face counts as overlap (the voxel shell is conservative).
    assert!(triangle_box_overlap(
        c,
        h,
        &[
            DVec3::new(0.5, -1.0, -1.0),
            DVec3::new(0.5, 1.0, -1.0),
            DVec3::new(0.5, 0.0, 1.0)
        ]
    ));
}
