//! Where bodies touch: a knob of one in the cavity of the one above (or a
//! body's cavity on the ground), and side faces pressed together in a row.

use super::body::Body;
use bevy::platform::collections::HashMap;
use glam::IVec3;

/// What holds a knob's upper body from below.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Below {
    Ground,
    Body(usize),
}

/// The studs of `upper` sitting on `below`: each knob's stud (x, z) and
/// the plane y (in plates) between them, in footprint order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KnobJoint {
    pub below: Below,
    pub upper: usize,
    pub knobs: Vec<IVec3>,
}

/// Side faces of two bodies in contact, one stud column wide: `low` lies on
/// the negative side of the face, `high` on the positive. `at` is the stud
/// (x or z) just past the face, `axis` 0 for x and 2 for z, and `ys` the
/// plates (lowest, one past the highest) the two share.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Side {
    pub low: usize,
    pub high: usize,
    pub axis: usize,
    pub at: IVec3,
    pub ys: (i32, i32),
}

/// Every contact among `bodies`, in a fixed order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Contacts {
    pub joints: Vec<KnobJoint>,
    pub sides: Vec<Side>,
}

/// Finds the contacts. The ground is the plane y = 0.
pub fn contacts(bodies: &[Body]) -> Contacts {
    let mut tops: HashMap<IVec3, usize> = HashMap::new();
    let mut cells: HashMap<IVec3, usize> = HashMap::new();
    for (i, b) in bodies.iter().enumerate() {
        for (x, z) in b.footprint() {
            tops.insert(IVec3::new(x, b.max().y, z), i);
            for y in b.min.y..b.max().y {
                cells.insert(IVec3::new(x, y, z), i);
            }
        }
    }
    let mut out = Contacts::default();
    for (i, b) in bodies.iter().enumerate() {
        let first = out.joints.len();
        for (x, z) in b.footprint() {
            let at = IVec3::new(x, b.min.y, z);
            let below = if b.min.y == 0 {
                Some(Below::Ground)
            } else {
                tops.get(&at).map(|&j| Below::Body(j))
            };
            let Some(below) = below else { continue };
            match out.joints[first..].iter_mut().find(|j| j.below == below) {
                Some(j) => j.knobs.push(at),
                None => out.joints.push(KnobJoint {
                    below,
                    upper: i,
                    knobs: vec![at],
                }),
            }
        }
        // Faces on the positive side of x and of z, one column of studs at
        // a time, over the run of plates this body shares with each
        // neighbour.
        for axis in [0, 2] {
            let across = 2 - axis;
            let (lo, hi) = (b.min[across], b.max()[across]);
            for s in lo..hi {
                let mut run: Option<(usize, i32)> = None;
                for y in b.min.y..=b.max().y {
                    let mut at = b.min;
                    at[axis] = b.max()[axis];
                    at[across] = s;
                    at.y = y;
                    let here = (y < b.max().y).then(|| cells.get(&at).copied()).flatten();
                    if run.map(|r| r.0) != here {
                        if let Some((j, start)) = run {
                            out.sides.push(Side {
                                low: i,
                                high: j,
                                axis,
                                at: at.with_y(start),
                                ys: (start, y),
                            });
                        }
                        run = here.map(|j| (j, y));
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(min: [i32; 3], size: [i32; 3]) -> Body {
        Body {
            min: IVec3::from_array(min),
            size: IVec3::from_array(size),
            grams: 1.0,
        }
    }

    #[test]
    fn a_2x2_on_a_2x4_has_four_knobs_and_the_2x4_four_on_the_ground() {
        let c = contacts(&[body([0, 0, 0], [4, 3, 2]), body([1, 3, 0], [2, 3, 2])]);
        assert_eq!(c.joints.len(), 2);
        assert_eq!(
            (c.joints[0].below, c.joints[0].knobs.len()),
            (Below::Ground, 8)
        );
        let joined: Vec<_> = c.joints[1].knobs.iter().map(|k| (k.x, k.y, k.z)).collect();
        assert_eq!((c.joints[1].below, c.joints[1].upper), (Below::Body(0), 1));
        assert_eq!(joined, [(1, 3, 0), (2, 3, 0), (1, 3, 1), (2, 3, 1)]);
        assert!(c.sides.is_empty());
    }

    #[test]
    fn side_faces_cover_the_plates_both_share() {
        // A brick and a plate beside it along x, and a brick in front
        // along z of only one of its two columns.
        let c = contacts(&[
            body([0, 0, 0], [1, 3, 2]),
            body([1, 0, 0], [1, 1, 1]),
            body([0, 0, 2], [1, 3, 1]),
        ]);
        assert_eq!(
            c.sides,
            [
                Side {
                    low: 0,
                    high: 1,
                    axis: 0,
                    at: IVec3::new(1, 0, 0),
                    ys: (0, 1)
                },
                Side {
                    low: 0,
                    high: 2,
                    axis: 2,
                    at: IVec3::new(0, 0, 2),
                    ys: (0, 3)
                },
            ]
        );
    }
}
