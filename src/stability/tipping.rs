//! The lever rule for a piece on a table: it stands only if its centre of
//! mass lies over the convex hull of what touches the table.

use super::body::Body;
use crate::convex_hull::{convex_hull, depth_inside};
use glam::DVec2;

/// Where a piece's weight acts and the hull it must fall within.
///
/// It is kept as sums, so that bodies and whole pieces can be weighed in
/// one at a time as a build goes on, at the cost of the body added (and,
/// for one on the table, of a hull of the hull and its corners).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Balance {
    /// Its centre of mass in (x, z), studs.
    pub centre: DVec2,
    /// Its weight: its bodies' grams together.
    pub mass: f64,
    /// The hull of its footprint on the table, counter-clockwise; empty
    /// when nothing of it touches the table.
    pub hull: Vec<DVec2>,
    /// Σ grams × (x, z) of its bodies' centres.
    moment: DVec2,
}

impl Balance {
    /// The balance of the bodies `members`.
    pub fn of(bodies: &[Body], members: &[usize], plate_height: f64) -> Self {
        let mut balance = Self::default();
        for &i in members {
            balance.add(&bodies[i], plate_height);
        }
        balance
    }

    /// Weighs `body` in: off the table only the centre moves; on the table
    /// the hull grows to take in its footprint's corners.
    pub fn add(&mut self, body: &Body, plate_height: f64) {
        let c = body.centre(plate_height);
        let (lo, hi) = (body.min.as_dvec3(), body.max().as_dvec3());
        let corners =
            [(lo.x, lo.z), (hi.x, lo.z), (lo.x, hi.z), (hi.x, hi.z)].map(|(x, z)| DVec2::new(x, z));
        let footprint: &[DVec2] = if on_table(body) { &corners } else { &[] };
        self.weigh_in(body.grams, DVec2::new(c.x, c.z) * body.grams, footprint);
    }

    /// Weighs in a whole piece whose balance `other` is.
    pub fn absorb(&mut self, other: &Balance) {
        self.weigh_in(other.mass, other.moment, &other.hull);
    }

    /// The balance once `body` joins.
    pub fn with(&self, body: &Body, plate_height: f64) -> Self {
        let mut grown = self.clone();
        grown.add(body, plate_height);
        grown
    }

    /// Adds `mass` with its `moment`, and widens the hull by the points
    /// `footprint` puts on the table.
    fn weigh_in(&mut self, mass: f64, moment: DVec2, footprint: &[DVec2]) {
        self.mass += mass;
        self.moment += moment;
        if !footprint.is_empty() {
            let mut points = std::mem::take(&mut self.hull);
            points.extend_from_slice(footprint);
            self.hull = convex_hull(points);
        }
        self.centre = self.moment / self.mass.max(f64::MIN_POSITIVE);
    }

    /// Whether the centre lies inside the hull or on its edge.
    pub fn stands(&self) -> bool {
        depth_inside(&self.hull, self.centre) >= -1e-9
    }
}

/// Whether a body touches the table.
fn on_table(body: &Body) -> bool {
    body.min.y == 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::IVec3;

    fn body(min: [i32; 3], size: [i32; 3], grams: f64) -> Body {
        Body {
            min: IVec3::from_array(min),
            size: IVec3::from_array(size),
            grams,
        }
    }

    #[test]
    fn a_body_weighed_in_gives_the_balance_of_all_of_them() {
        // A 2x2 foot, a 1x4 above leaning out, and a second foot.
        let bodies = [
            body([0, 0, 0], [2, 3, 2], 1.15),
            body([-2, 3, 0], [4, 3, 1], 1.57),
            body([4, 0, 0], [1, 3, 1], 0.43),
        ];
        let foot = Balance::of(&bodies, &[0], 0.4);
        let arm = foot.with(&bodies[1], 0.4);
        let of_both = Balance::of(&bodies, &[0, 1], 0.4);
        assert!((arm.centre - of_both.centre).length() < 1e-12);
        assert_eq!((arm.mass, &arm.hull), (of_both.mass, &of_both.hull));
        // (1.15 × 1 + 1.57 × 0) / 2.72 in x: over the foot's edge at 0.
        assert!((arm.centre.x - 1.15 / 2.72).abs() < 1e-12);
        // A second foot widens the hull.
        let wide = arm.with(&bodies[2], 0.4);
        assert_eq!(wide, Balance::of(&bodies, &[0, 1, 2], 0.4));
        let right = |b: &Balance| b.hull.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        assert_eq!((right(&arm), right(&wide)), (2.0, 5.0));
    }

    #[test]
    fn a_piece_weighed_in_gives_the_balance_of_both() {
        // A 2x2 foot with a 1x4 arm reaching out to x = −2, and apart from
        // it a 1x1 foot at x = 4 with a 1x2 on it.
        let bodies = [
            body([0, 0, 0], [2, 3, 2], 1.15),
            body([-2, 3, 0], [4, 3, 1], 1.57),
            body([4, 0, 0], [1, 3, 1], 0.43),
            body([4, 3, 0], [2, 3, 1], 0.81),
        ];
        let mut left = Balance::of(&bodies, &[0, 1], 0.4);
        left.absorb(&Balance::of(&bodies, &[2, 3], 0.4));
        let all = Balance::of(&bodies, &[0, 1, 2, 3], 0.4);
        assert_eq!((left.mass, &left.hull), (all.mass, &all.hull));
        assert!((left.centre - all.centre).length() < 1e-12);
        // The hull spans both feet: x from 0 to 5, z from 0 to 2.
        assert_eq!(
            all.hull,
            [(0.0, 0.0), (5.0, 0.0), (5.0, 1.0), (2.0, 2.0), (0.0, 2.0)]
                .map(|(x, z)| DVec2::new(x, z))
        );
        // Centre in x: (1.15 · 1 + 1.57 · 0 + 0.43 · 4.5 + 0.81 · 5) / 3.96.
        let x = (1.15 + 0.43 * 4.5 + 0.81 * 5.0) / 3.96;
        assert!((all.centre.x - x).abs() < 1e-12);
    }

    #[test]
    fn the_hull_of_an_l_is_its_five_corners() {
        let bodies = [
            body([0, 0, 0], [4, 3, 1], 1.0),
            body([0, 0, 1], [1, 3, 3], 1.0),
        ];
        let b = Balance::of(&bodies, &[0, 1], 0.41);
        assert_eq!(b.hull.len(), 5, "{:?}", b.hull);
        // Equal masses at (2, 0.5) and (0.5, 2.5).
        assert_eq!(b.centre, DVec2::new(1.25, 1.5));
        assert!(b.stands());
    }

    #[test]
    fn a_centre_past_the_edge_tips() {
        // A 1x1 foot under a 1x4 arm of four times its mass, reaching out
        // along x: the centre is at (0.5 + 4 · 2) / 5 = 1.7, past x = 1.
        let bodies = [
            body([0, 0, 0], [1, 3, 1], 1.0),
            body([0, 3, 0], [4, 3, 1], 4.0),
        ];
        let b = Balance::of(&bodies, &[0, 1], 0.41);
        assert!((b.centre.x - 1.7).abs() < 1e-12);
        assert!(!b.stands());
    }
}
