//! The convex hull of points in a plane, what lies inside it and how far:
//! the lever rule's footprint on the table, for the stability analysis and
//! for choosing the side a model stands on.

use glam::DVec2;

/// Andrew's monotone chain: the hull counter-clockwise, without collinear
/// points.
pub(crate) fn convex_hull(mut points: Vec<DVec2>) -> Vec<DVec2> {
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let mut hull: Vec<DVec2> = Vec::with_capacity(points.len() * 2);
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in ordered {
            while hull.len() >= start + 2
                && (hull[hull.len() - 1] - hull[hull.len() - 2]).perp_dot(p - hull[hull.len() - 2])
                    <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// The area of a counter-clockwise hull.
pub(crate) fn area(hull: &[DVec2]) -> f64 {
    (0..hull.len())
        .map(|i| hull[i].perp_dot(hull[(i + 1) % hull.len()]))
        .sum::<f64>()
        / 2.0
}

/// How far `p` lies inside the counter-clockwise hull: the distance to its
/// nearest edge line, negative outside; `-inf` for an empty hull. For a
/// hull of one point or two it is minus the distance to them.
pub(crate) fn depth_inside(hull: &[DVec2], p: DVec2) -> f64 {
    match hull {
        [] => f64::NEG_INFINITY,
        [a] => -(p - *a).length(),
        [a, b] => -segment_distance(*a, *b, p),
        _ => (0..hull.len())
            .map(|i| {
                let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
                (b - a).perp_dot(p - a) / (b - a).length()
            })
            .fold(f64::INFINITY, f64::min),
    }
}

/// The distance from `p` to the segment `a`–`b`.
fn segment_distance(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(xy: &[(f64, f64)]) -> Vec<DVec2> {
        xy.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
    }

    #[test]
    fn a_square_with_a_point_inside_is_its_four_corners() {
        let hull = convex_hull(points(&[
            (0., 0.),
            (2., 0.),
            (1., 1.),
            (2., 2.),
            (0., 2.),
            (1., 0.),
        ]));
        assert_eq!(hull, points(&[(0., 0.), (2., 0.), (2., 2.), (0., 2.)]));
        assert_eq!(area(&hull), 4.0);
        // The centre is 1 from every edge; a point past the right edge by
        // 0.5 is outside by 0.5.
        assert_eq!(depth_inside(&hull, DVec2::new(1.0, 1.0)), 1.0);
        assert_eq!(depth_inside(&hull, DVec2::new(2.5, 1.0)), -0.5);
        assert_eq!(depth_inside(&hull, DVec2::new(2.0, 1.0)), 0.0);
    }

    #[test]
    fn degenerate_hulls_measure_the_distance_to_them() {
        assert_eq!(depth_inside(&[], DVec2::ZERO), f64::NEG_INFINITY);
        assert_eq!(depth_inside(&points(&[(1., 0.)]), DVec2::new(1., 2.)), -2.0);
        let segment = points(&[(0., 0.), (4., 0.)]);
        assert_eq!(depth_inside(&segment, DVec2::new(2., 3.)), -3.0);
        assert_eq!(depth_inside(&segment, DVec2::new(7., 4.)), -5.0);
        assert_eq!(area(&segment), 0.0);
    }
}
