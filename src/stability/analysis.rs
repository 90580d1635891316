//! The verdict: whether the sculpture stands, how much of each knob's
//! clutch it uses, its weakest joints and, where nothing can hold a part,
//! which part and why.

use super::body::{Body, PLATES_PER_BRICK};
use super::contact::{Below, Contacts, contacts};
use super::forces::{Exactness, Solution, SolverFailed, over_capacity, solve};
use super::tipping::Balance;
use crate::config::Physics;
use crate::config::Support;
use crate::union_find::UnionFind;
use glam::IVec3;
use serde::Serialize;

/// Where two bodies (or a body and the baseplate) hold each other by
/// their knobs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Joint {
    /// The body below, `None` for the baseplate.
    pub lower: Option<usize>,
    /// The body above.
    pub upper: usize,
    /// Knobs the two share.
    pub knobs: usize,
    /// The share of a contact point's clutch its most pulled point needs.
    pub utilisation: f64,
    /// Its first knob: the stud and the plane between the two, in plates.
    pub at: [i32; 3],
}

/// A part of the sculpture no contact can hold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Unheld {
    /// The bodies that lack force or torque.
    pub bodies: Vec<usize>,
    /// Every body of the piece they belong to.
    #[serde(skip)]
    pub piece: Vec<usize>,
    /// The lowest corner of the piece's lowest body (studs, plates).
    pub at: [i32; 3],
    /// Why, in a sentence: its centre of mass lies outside its support, or
    /// nothing is below it.
    pub why: String,
}

/// What the force model says of a sculpture.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// Pieces joined by knobs (the table does not join them).
    pub pieces: usize,
    /// Every body balances using at most all of every knob's capacity.
    pub stands: bool,
    /// The largest share of a contact point's clutch used; where some
    /// parts cannot be held, that of the rest on its own; `None` when no
    /// part can be held.
    pub max_utilisation: Option<f64>,
    /// Whether the shares are the optimum's or a certificate's (then each
    /// is at most what the forces that prove it stands need, and the
    /// optimum may be less).
    pub exactness: Exactness,
    /// Each body's largest share over its joints (0 for one that only
    /// rests), in the order of the bodies.
    pub utilisation: Vec<f64>,
    /// The joints, most used first.
    pub joints: Vec<Joint>,
    /// The parts no contact can hold, with why.
    pub unheld: Vec<Unheld>,
}

impl Analysis {
    /// Each body's share for a heat map: `None` where it cannot be held.
    pub fn heat_shares(&self) -> Vec<Option<f64>> {
        let mut shares: Vec<Option<f64>> = self.utilisation.iter().map(|&u| Some(u)).collect();
        for u in &self.unheld {
            for &b in &u.bodies {
                shares[b] = None;
            }
        }
        shares
    }

    /// The most used joints, at most `count`.
    pub fn weakest(&self, count: usize) -> &[Joint] {
        &self.joints[..count.min(self.joints.len())]
    }
}

/// Analyses `bodies` standing on `support`, to a certificate or to the
/// optimum (`exactness`); a verdict that it does not stand is always the
/// optimum's.
pub fn analyze(
    bodies: &[Body],
    support: Support,
    physics: &Physics,
    exactness: Exactness,
) -> Result<Analysis, SolverFailed> {
    let contacts = contacts(bodies);
    let (labels, pieces) = pieces(bodies.len(), &contacts);
    let solution = if bodies.is_empty() {
        Solution::Held {
            shares: Vec::new(),
            exactness: Exactness::Optimum,
        }
    } else {
        solve(bodies, &contacts, support, physics, exactness)?
    };
    Ok(match solution {
        Solution::Held { shares, exactness } => {
            let joints = joints(&contacts, &shares, support);
            let max = joints.first().map_or(0.0, |j| j.utilisation);
            Analysis {
                pieces,
                stands: !over_capacity(max),
                max_utilisation: Some(max),
                exactness,
                utilisation: body_shares(bodies.len(), &joints),
                joints,
                unheld: Vec::new(),
            }
        }
        Solution::Unheld { bodies: lacking } => {
            let unheld = unheld(bodies, &lacking, &labels, support, physics.plate_height());
            let (max_utilisation, joints, exactness) =
                rest_without(bodies, &unheld, support, physics, exactness)?;
            Analysis {
                pieces,
                stands: false,
                max_utilisation,
                exactness,
                utilisation: body_shares(bodies.len(), &joints),
                joints,
                unheld,
            }
        }
    })
}

/// Each body's largest share over its joints.
fn body_shares(n: usize, joints: &[Joint]) -> Vec<f64> {
    let mut utilisation = vec![0.0f64; n];
    for j in joints {
        for b in j.lower.into_iter().chain([j.upper]) {
            utilisation[b] = utilisation[b].max(j.utilisation);
        }
    }
    utilisation
}

/// The largest share and the joints of the pieces that can be held, on
/// their own, and how exact they are: what the rest of a sculpture needs
/// once the parts nothing holds are taken away. `None` when nothing is
/// left or the rest cannot be held either.
fn rest_without(
    bodies: &[Body],
    unheld: &[Unheld],
    support: Support,
    physics: &Physics,
    exactness: Exactness,
) -> Result<(Option<f64>, Vec<Joint>, Exactness), SolverFailed> {
    let mut dropped = vec![false; bodies.len()];
    for u in unheld {
        for &i in &u.piece {
            dropped[i] = true;
        }
    }
    let kept: Vec<usize> = (0..bodies.len()).filter(|&i| !dropped[i]).collect();
    if kept.is_empty() || kept.len() == bodies.len() {
        return Ok((None, Vec::new(), Exactness::Optimum));
    }
    let rest: Vec<Body> = kept.iter().map(|&i| bodies[i]).collect();
    let contacts = contacts(&rest);
    let Solution::Held { shares, exactness } =
        solve(&rest, &contacts, support, physics, exactness)?
    else {
        return Ok((None, Vec::new(), Exactness::Optimum));
    };
    let joints: Vec<Joint> = joints(&contacts, &shares, support)
        .into_iter()
        .map(|j| Joint {
            lower: j.lower.map(|l| kept[l]),
            upper: kept[j.upper],
            ..j
        })
        .collect();
    Ok((
        Some(joints.first().map_or(0.0, |j| j.utilisation)),
        joints,
        exactness,
    ))
}

/// Components over the knob joints between bodies.
fn pieces(n: usize, contacts: &Contacts) -> (Vec<u32>, usize) {
    let mut uf = UnionFind::new(n);
    for k in &contacts.joints {
        if let Below::Body(j) = k.below {
            uf.union(j as u32, k.upper as u32);
        }
    }
    uf.labels()
}

/// Joints with their shares, most used first (ties by place, so the
/// order is the same on every run). On a table the ground never pulls, so
/// it is no joint.
fn joints(contacts: &Contacts, shares: &[f64], support: Support) -> Vec<Joint> {
    let mut joints: Vec<Joint> = contacts
        .joints
        .iter()
        .zip(shares)
        .filter_map(|(j, &share)| {
            let lower = match j.below {
                Below::Body(b) => Some(b),
                Below::Ground if support == Support::Baseplate => None,
                Below::Ground => return None,
            };
            Some(Joint {
                lower,
                upper: j.upper,
                knobs: j.knobs.len(),
                utilisation: share,
                at: j.knobs[0].to_array(),
            })
        })
        .collect();
    joints.sort_by(|a, b| {
        b.utilisation
            .total_cmp(&a.utilisation)
            .then(a.at.cmp(&b.at))
            .then(a.upper.cmp(&b.upper))
    });
    joints
}

/// The unheld parts: the bodies that lack force, grouped by piece, each
/// with why.
fn unheld(
    bodies: &[Body],
    lacking: &[usize],
    labels: &[u32],
    support: Support,
    plate_height: f64,
) -> Vec<Unheld> {
    let mut groups: Vec<(u32, Vec<usize>)> = Vec::new();
    for &i in lacking {
        match groups.iter_mut().find(|(l, _)| *l == labels[i]) {
            Some((_, g)) => g.push(i),
            None => groups.push((labels[i], vec![i])),
        }
    }
    groups
        .into_iter()
        .map(|(label, group)| {
            let members: Vec<usize> = (0..bodies.len())
                .filter(|&i| labels[i] == label)
                .collect();
            let lowest = members
                .iter()
                .map(|&i| bodies[i].min)
                .min_by_key(|m| (m.y, m.z, m.x))
                .unwrap_or(IVec3::ZERO);
            let balance = Balance::of(bodies, &members, plate_height);
            let why = if balance.hull.is_empty() {
                "nothing is below it: it touches the rest only side by side".to_string()
            } else if support == Support::Table && !balance.stands() {
                let (lo, hi) = balance.hull.iter().fold(
                    (balance.hull[0], balance.hull[0]),
                    |(lo, hi), &p| (lo.min(p), hi.max(p)),
                );
                format!(
                    "it tips over: the centre of mass of its {} brick{} is at (x {:.1}, z {:.1}), outside what stands on the table (x {:.0} to {:.0}, z {:.0} to {:.0})",
                    members.len(),
                    if members.len() == 1 { "" } else { "s" },
                    balance.centre.x,
                    balance.centre.y,
                    lo.x,
                    hi.x,
                    lo.y,
                    hi.y
                )
            } else {
                "no contact can give it the force or torque its weight needs".to_string()
            };
            Unheld {
                bodies: group,
                piece: members,
                at: lowest.to_array(),
                why,
            }
        })
        .collect()
}

/// A place in studs and plates as a person reads it: layers where the
/// plates make whole bricks.
pub fn describe_place(at: [i32; 3]) -> String {
    if at[1] % PLATES_PER_BRICK == 0 {
        format!(
            "(x {}, layer {}, z {})",
            at[0],
            at[1] / PLATES_PER_BRICK,
            at[2]
        )
    } else {
        format!("(x {}, plate {}, z {})", at[0], at[1], at[2])
    }
}
