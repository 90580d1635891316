//! A proof that a sculpture stands, without the optimum: any forces that
//! balance every body exactly, with every table press pushing and every
//! side press pressing, prove it stands at the largest pull they need. An
//! approximate solution (the interior-point method stopped after a few
//! steps) is turned into such forces in one pass over the bodies: ordered
//! breadth first over the knob joints from what stands on the ground, each
//! body hands what it still lacks to the joint it was reached by (its
//! horizontal pair takes the sideways force, its vertical wrench the rest,
//! and the body on its other side the opposite); a body on the table takes
//! its own from the table, pressing inside its footprint. Each joint's
//! share is then the least pull its points need for its wrench.
//!
//! Forces are in units of a contact point's clutch and lengths in stud
//! pitches, as in `forces`; a body's five rows are force along x, y, z
//! and torque about x and z, about its centre.

use super::body::{Body, Wrench};
use super::contact::Below;
use glam::{DVec2, DVec3};
use std::collections::VecDeque;

/// How many times the repair starts again after dropping the side presses
/// of a body on the table that could not take its lack.
const MAX_RETRIES: usize = 16;

/// What a knob joint carries, as forces on its upper body (the lower one
/// gets the opposite).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct JointLoad {
    pub below: Below,
    pub upper: usize,
    /// Its plane, in stud pitches from the ground.
    pub plane: f64,
    /// Its contact points' count and centre (x, z).
    pub points: f64,
    pub centre: DVec2,
    /// The corners of its points' hull (x, z), in hull order.
    pub hull: Vec<DVec2>,
    /// The vertical forces' sum and first moments about x = 0 and z = 0:
    /// (Σ f, Σ f x, Σ f z).
    pub vertical: DVec3,
    /// The horizontal presses (x, z), acting on the plane.
    pub horizontal: DVec2,
}

/// What the table gives a body resting on it: presses anywhere under its
/// footprint and a hold from sliding.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TableLoad {
    pub body: usize,
    /// The footprint's corners (x, z).
    pub lo: DVec2,
    pub hi: DVec2,
    /// As `JointLoad::vertical`.
    pub vertical: DVec3,
    /// The hold (x, z), on the ground.
    pub horizontal: DVec2,
}

/// A press of `high` on `low` (never a pull) along `dir`, at `at`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SidePress {
    pub low: usize,
    pub high: usize,
    pub at: DVec3,
    pub dir: DVec3,
    pub press: f64,
}

/// Every force of a sculpture: what a (perhaps approximate) solution of
/// the program says, and what the repair makes exact.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Forces {
    pub joints: Vec<JointLoad>,
    pub tables: Vec<TableLoad>,
    pub sides: Vec<SidePress>,
}

/// Forces that prove the sculpture stands at `bound`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Certificate {
    /// Each joint's share of a contact point's capacity, in `Forces::joints`
    /// order (0 for the ground on a table, which only presses).
    pub shares: Vec<f64>,
    /// The largest of them.
    pub bound: f64,
    /// The largest amount any body's rows miss by (rounding only).
    pub residual: f64,
}

/// The bodies' equations: centres and weights.
struct Rows<'a> {
    bodies: &'a [Body],
    plate_height: f64,
    /// Each body's weight over a contact point's capacity.
    weights: &'a [f64],
}

impl Rows<'_> {
    /// The wrench a force `force` at `at` exerts on body `i`.
    fn of_force(&self, i: usize, at: DVec3, force: DVec3) -> Wrench {
        self.bodies[i].wrench(self.plate_height, at, force)
    }

    /// The wrench on body `i` of vertical forces with sum and first moments
    /// `v` and horizontal ones `h` acting at height `y` (where across does
    /// not matter: it turns the body only about the vertical, which no
    /// row counts).
    fn of_load(&self, i: usize, v: DVec3, h: DVec2, y: f64) -> Wrench {
        let c = self.bodies[i].centre(self.plate_height);
        let dy = y - c.y;
        [
            h.x,
            v.x,
            h.y,
            -(v.z - c.z * v.x) + dy * h.y,
            (v.y - c.x * v.x) - dy * h.x,
        ]
    }

    /// The load at height `y` that gives body `i` the wrench `need`
    /// exactly: horizontal forces for the sideways rows, vertical ones for
    /// the rest.
    fn load_for(&self, i: usize, need: Wrench, y: f64) -> (DVec3, DVec2) {
        let c = self.bodies[i].centre(self.plate_height);
        let dy = y - c.y;
        let h = DVec2::new(need[0], need[2]);
        let mx = need[3] - dy * h.y;
        let mz = need[4] + dy * h.x;
        let f = need[1];
        (DVec3::new(f, mz + c.x * f, c.z * f - mx), h)
    }

    /// What body `i`'s weight asks of its contacts.
    fn weight(&self, i: usize) -> Wrench {
        [0.0, self.weights[i], 0.0, 0.0, 0.0]
    }
}

fn add(a: &mut Wrench, b: Wrench, sign: f64) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += sign * y;
    }
}

fn sub(a: Wrench, b: Wrench) -> Wrench {
    let mut d = a;
    add(&mut d, b, -1.0);
    d
}

impl JointLoad {
    /// The least share `t` of its points' capacity that carries its
    /// vertical wrench: pulls of `t` at every point, with presses at the
    /// hull's corners, sum to it while `t ≥ −F / N` and, for every edge
    /// with distance function `g` (positive inside),
    /// `t ≥ −g(F, moments) / (N g(centre))` (either turn of the hull: the
    /// signs of `g` and `g(centre)` flip together).
    pub fn share(&self) -> f64 {
        let [f, sx, sz] = self.vertical.to_array();
        let mut t = (-f / self.points).max(0.0);
        let k = self.hull.len();
        for e in 0..k {
            let (a, b) = (self.hull[e], self.hull[(e + 1) % k]);
            let edge = b - a;
            let depth = edge.perp_dot(self.centre - a);
            if depth.abs() < 1e-12 {
                continue;
            }
            // g applied to the forces: Σ f_p g(q_p), linear in (f, sx, sz).
            let g = edge.x * (sz - a.y * f) - edge.y * (sx - a.x * f);
            t = t.max(-g / (self.points * depth));
        }
        t
    }
}

impl TableLoad {
    /// Whether the table can give these forces: pressing, inside the
    /// footprint, to rounding.
    fn holds(&self) -> bool {
        let [f, sx, sz] = self.vertical.to_array();
        let slack = 1e-9 * (1.0 + f.abs());
        f >= -slack
            && sx >= self.lo.x * f - slack * (1.0 + self.lo.x.abs())
            && sx <= self.hi.x * f + slack * (1.0 + self.hi.x.abs())
            && sz >= self.lo.y * f - slack * (1.0 + self.lo.y.abs())
            && sz <= self.hi.y * f + slack * (1.0 + self.hi.y.abs())
    }
}

/// Every body's wrench from `forces`.
fn wrenches(rows: &Rows, forces: &Forces) -> Vec<Wrench> {
    let mut w = vec![[0.0; 5]; rows.bodies.len()];
    for j in &forces.joints {
        add(
            &mut w[j.upper],
            rows.of_load(j.upper, j.vertical, j.horizontal, j.plane),
            1.0,
        );
        if let Below::Body(l) = j.below {
            add(
                &mut w[l],
                rows.of_load(l, j.vertical, j.horizontal, j.plane),
                -1.0,
            );
        }
    }
    for t in &forces.tables {
        add(
            &mut w[t.body],
            rows.of_load(t.body, t.vertical, t.horizontal, 0.0),
            1.0,
        );
    }
    for s in &forces.sides {
        add(
            &mut w[s.high],
            rows.of_force(s.high, s.at, s.dir * s.press),
            1.0,
        );
        add(
            &mut w[s.low],
            rows.of_force(s.low, s.at, -s.dir * s.press),
            1.0,
        );
    }
    w
}

/// Turns `forces` on `bodies` (of `weights`, in units of a contact
/// point's capacity) into an exact certificate, or `None` where the repair
/// cannot: a body no chain of joints ties to the ground, or a body on the
/// table that would have to be pulled down or pressed outside its
/// footprint. Side presses are taken as they are (clamped to pressing);
/// joints and table loads are adjusted.
pub(crate) fn certify(
    bodies: &[Body],
    weights: &[f64],
    mut forces: Forces,
    plate_height: f64,
) -> Option<Certificate> {
    let rows = Rows {
        bodies,
        plate_height,
        weights,
    };
    for s in &mut forces.sides {
        s.press = s.press.max(0.0);
    }
    let n = bodies.len();
    // Each body's joints, and the roots: bodies the ground holds.
    let mut touching: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut root = vec![None; n];
    for (k, j) in forces.joints.iter().enumerate() {
        touching[j.upper].push(k);
        match j.below {
            Below::Body(l) => touching[l].push(k),
            Below::Ground => root[j.upper] = Some(Root::Baseplate(k)),
        }
    }
    for (k, t) in forces.tables.iter().enumerate() {
        root[t.body] = Some(Root::Table(k));
    }
    // Breadth first from the roots: each other body's joint to its parent.
    let mut parent: Vec<Option<usize>> = vec![None; n];
    let mut seen: Vec<bool> = root.iter().map(Option::is_some).collect();
    let mut order: Vec<usize> = (0..n).filter(|&i| seen[i]).collect();
    let mut queue: VecDeque<usize> = order.iter().copied().collect();
    while let Some(i) = queue.pop_front() {
        for &k in &touching[i] {
            let j = &forces.joints[k];
            let other = match j.below {
                Below::Body(l) if l == i => j.upper,
                Below::Body(l) => l,
                Below::Ground => continue,
            };
            if !seen[other] {
                seen[other] = true;
                parent[other] = Some(k);
                order.push(other);
                queue.push_back(other);
            }
        }
    }
    if order.len() < n {
        return None;
    }
    // A body on the table that cannot take what it lacks is often one the
    // iterate presses from the side too hard: its side presses go, and the
    // repair starts again.
    let mut tries = 0;
    let forces = loop {
        let mut trial = forces.clone();
        match repair(&rows, &mut trial, &order, &parent, &root) {
            Ok(()) => break trial,
            Err(i) if tries < MAX_RETRIES => {
                tries += 1;
                let mut dropped = false;
                for s in &mut forces.sides {
                    if (s.low == i || s.high == i) && s.press > 0.0 {
                        s.press = 0.0;
                        dropped = true;
                    }
                }
                if !dropped {
                    return None;
                }
            }
            Err(_) => return None,
        }
    };
    let residual = wrenches(&rows, &forces)
        .iter()
        .enumerate()
        .flat_map(|(i, w)| sub(rows.weight(i), *w))
        .fold(0.0f64, |m, d| m.max(d.abs()));
    let shares: Vec<f64> = forces.joints.iter().map(JointLoad::share).collect();
    let bound = shares.iter().copied().fold(0.0, f64::max);
    Some(Certificate {
        shares,
        bound,
        residual,
    })
}

/// Hands each body's lack to its parent joint, leaves first, or to the
/// table for a root on it. `Err(i)`: body `i` on the table would be
/// pulled down or pressed outside its footprint.
fn repair(
    rows: &Rows,
    forces: &mut Forces,
    order: &[usize],
    parent: &[Option<usize>],
    root: &[Option<Root>],
) -> Result<(), usize> {
    let mut have = wrenches(rows, forces);
    for &i in order.iter().rev() {
        let need = sub(rows.weight(i), have[i]);
        if need.iter().all(|&d| d == 0.0) {
            continue;
        }
        let (k, y) = match (parent[i], root[i]) {
            (Some(k), _) | (None, Some(Root::Baseplate(k))) => (k, forces.joints[k].plane),
            (None, Some(Root::Table(t))) => {
                let (v, h) = rows.load_for(i, need, 0.0);
                let table = &mut forces.tables[t];
                table.vertical += v;
                table.horizontal += h;
                if !table.holds() {
                    return Err(i);
                }
                add(&mut have[i], need, 1.0);
                continue;
            }
            (None, None) => unreachable!("every body in the order has a parent or is a root"),
        };
        let (v, h) = rows.load_for(i, need, y);
        let joint = &mut forces.joints[k];
        // A joint's load acts on its upper body; the lower gets the opposite.
        let sign = if joint.upper == i { 1.0 } else { -1.0 };
        joint.vertical += sign * v;
        joint.horizontal += sign * h;
        add(&mut have[i], need, 1.0);
        let other = if joint.upper == i {
            match joint.below {
                Below::Body(l) => Some(l),
                Below::Ground => None,
            }
        } else {
            Some(joint.upper)
        };
        if let Some(o) = other {
            let change = rows.of_load(o, sign * v, sign * h, y);
            add(
                &mut have[o],
                change,
                if joint.upper == o { 1.0 } else { -1.0 },
            );
        }
    }
    Ok(())
}

/// What holds a root body: the table (its load's index) or a baseplate
/// joint (its index).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Root {
    Table(usize),
    Baseplate(usize),
}
