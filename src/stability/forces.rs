//! The linear program: forces at every contact that hold every body in
//! equilibrium of force and torque while using the least share of the
//! clutch of a contact point, solved by Clarabel's interior-point method.
//!
//! Forces are in units of a contact point's clutch capacity `T`
//! (`Physics::capacity_grams`) and lengths in stud pitches, so a brick's
//! weight is its mass over `T`.
//!
//! Every contact point carries a vertical force `v_p` that may pull down
//! to `−u` (in `T`), `u` the largest share the program minimizes. Written
//! as `v_p = w_p − u` with `w_p ≥ 0`, a joint's force and moments are
//! `−u Σ a_p + Σ w_p a_p` with `a_p = (1, z_p, x_p)`, and the cone the
//! `w_p a_p` span is the one the corners of the points' convex hull span:
//! so one variable per hull corner says exactly what one per point would.
//! Horizontal knob presses of a joint all act in one plane, so one free
//! pair per joint says what one per knob would. That keeps the program a
//! few variables a joint, however many knobs it has.
//!
//! `u` enters every joint's equations itself, not through a share per
//! joint bounded by it: the interior-point method then takes fewer
//! iterations (19 instead of 27 on the bunny at 64, 25 instead of 27 on
//! Spot at 64) and reaches the optimum rather than stopping short of it.
//! Each joint's own share is read off the solution afterwards
//! (`JointPresses::share`): the least pull its points need to carry the
//! force and moments the solution gives the joint.

use super::body::Body;
use super::contact::{Below, Contacts, KnobJoint, Side};
use super::tipping::convex_hull;
use crate::config::{Physics, Support};
use bevy::platform::collections::HashMap;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};
use glam::{DVec2, DVec3};

/// Where a knob's vertical forces act, from its centre (x, z), after
/// StableLego: a stud in the cavity of a 1-wide brick touches its walls at
/// four points, one of a wider brick touches the walls and a tube at three.
const FOUR_POINTS: [(f64, f64); 4] = [(0.0, -0.25), (-0.25, 0.0), (0.0, 0.25), (0.25, 0.0)];
const THREE_POINTS: [(f64, f64); 3] = [(0.125, -0.125), (-0.25, 0.0), (0.125, 0.125)];

/// Rows per body: force along x, y, z and torque about x and z. Torque
/// about the vertical axis involves only horizontal forces, which nothing
/// but the contacts themselves exert.
const ROWS_PER_BODY: usize = 5;

/// The solver's tolerances (relative): a share of capacity to a millionth
/// is all a verdict needs, and each tenfold costs about a third more time.
const TOLERANCE: f64 = 1e-6;

/// The solved forces.
#[derive(Debug, Clone, PartialEq)]
pub enum Solution {
    /// Every body balances. `shares` is, for each joint of
    /// `Contacts::joints`, the share of a contact point's capacity its
    /// most pulled point needs (0 on a table's ground).
    Held { shares: Vec<f64> },
    /// No forces balance every body: these bodies (indices) still need
    /// force or torque that no contact can give.
    Unheld { bodies: Vec<usize> },
}

/// The solver stopped without an answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the force solver stopped without an answer ({0})")]
pub struct SolverFailed(pub String);

/// Builds the program as triplets.
#[derive(Default)]
struct Program {
    rows: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
    vars: usize,
    /// Variables that must not be negative.
    nonneg: Vec<usize>,
    objective: Vec<(usize, f64)>,
}

impl Program {
    fn var(&mut self, nonneg: bool) -> usize {
        self.vars += 1;
        if nonneg {
            self.nonneg.push(self.vars - 1);
        }
        self.vars - 1
    }

    fn coef(&mut self, row: usize, var: usize, val: f64) {
        if val != 0.0 {
            self.rows.push(row);
            self.cols.push(var);
            self.vals.push(val);
        }
    }
}

/// The equilibrium rows of the bodies and what a force does to them.
struct Bodies<'a> {
    bodies: &'a [Body],
    plate_height: f64,
}

impl Bodies<'_> {
    /// Adds `var` as a force along `dir` at `point` on body `i`.
    fn push(&self, p: &mut Program, i: usize, var: usize, point: DVec3, dir: DVec3) {
        let r = point - self.bodies[i].centre(self.plate_height);
        let row = i * ROWS_PER_BODY;
        p.coef(row, var, dir.x);
        p.coef(row + 1, var, dir.y);
        p.coef(row + 2, var, dir.z);
        p.coef(row + 3, var, r.y * dir.z - r.z * dir.y);
        p.coef(row + 4, var, r.x * dir.y - r.y * dir.x);
    }

    /// A force on `upper` and its opposite on what is below.
    fn pair(&self, p: &mut Program, below: Below, upper: usize, var: usize, at: DVec3, dir: DVec3) {
        self.push(p, upper, var, at, dir);
        if let Below::Body(j) = below {
            self.push(p, j, var, at, -dir);
        }
    }
}

/// A knob joint's presses: the corners of its contact points' hull, each
/// with its press variable, and the points' count and centre.
struct JointPresses {
    corners: Vec<(DVec2, usize)>,
    points: f64,
    centre: DVec2,
}

impl JointPresses {
    /// The least share `t` of the joint's points' capacity that carries the
    /// force and moments the solution `x` (largest share `largest`) gives
    /// the joint: `t = largest` does, as the solution's own pulls, and the
    /// presses allow less by how far their resultant lies inside the hull.
    /// With `P` the presses' sum, `N` the points and `g_e` an edge's
    /// distance function (positive inside), the joint's resultant with
    /// pulls `t` at every point lies in the presses' cone while
    /// `t ≥ largest − P / N` and
    /// `t ≥ largest − Σ_c w_c g_e(c) / (N g_e(centre))` for every edge.
    fn share(&self, x: &[f64], largest: f64) -> f64 {
        let press = |v: usize| x[v].max(0.0);
        let total: f64 = self.corners.iter().map(|&(_, v)| press(v)).sum();
        let mut slack = total / self.points;
        let k = self.corners.len();
        for e in 0..k {
            let (a, b) = (self.corners[e].0, self.corners[(e + 1) % k].0);
            let inside = |q: DVec2| (b - a).perp_dot(q - a);
            let depth = inside(self.centre);
            if depth <= 0.0 {
                continue;
            }
            let moment: f64 = self
                .corners
                .iter()
                .map(|&(c, v)| press(v) * inside(c))
                .sum();
            slack = slack.min(moment / (self.points * depth));
        }
        (largest - slack).max(0.0)
    }
}

/// The forces of one knob joint, per the module's note: every point may
/// pull `largest`.
fn joint_forces(p: &mut Program, b: &Bodies, joint: &KnobJoint, largest: usize) -> JointPresses {
    let offsets: &[(f64, f64)] = if b.bodies[joint.upper].one_wide() {
        &FOUR_POINTS
    } else {
        &THREE_POINTS
    };
    let points: Vec<DVec2> = joint
        .knobs
        .iter()
        .flat_map(|k| {
            offsets
                .iter()
                .map(move |&(dx, dz)| DVec2::new(k.x as f64 + 0.5 + dx, k.z as f64 + 0.5 + dz))
        })
        .collect();
    let y = joint.knobs[0].y as f64 * b.plate_height;
    let at = |q: DVec2| DVec3::new(q.x, y, q.y);
    let corners = convex_hull(points.clone())
        .into_iter()
        .map(|corner| {
            let press = p.var(true);
            b.pair(p, joint.below, joint.upper, press, at(corner), DVec3::Y);
            (corner, press)
        })
        .collect();
    // Every point pulling `u` at once: a force of N u at their centre.
    let n = points.len() as f64;
    let centre = points.iter().sum::<DVec2>() / n;
    let r = at(centre);
    b.pair(p, joint.below, joint.upper, largest, r, -DVec3::Y * n);
    for dir in [DVec3::X, DVec3::Z] {
        let v = p.var(false);
        b.pair(p, joint.below, joint.upper, v, r, dir);
    }
    JointPresses {
        corners,
        points: n,
        centre,
    }
}

/// A body on a table: the table presses up anywhere under its footprint
/// (the corners span it) and holds it from sliding.
fn table_forces(p: &mut Program, b: &Bodies, i: usize) {
    let body = b.bodies[i];
    let (lo, hi) = (body.min.as_dvec3(), body.max().as_dvec3());
    for (x, z) in [(lo.x, lo.z), (hi.x, lo.z), (lo.x, hi.z), (hi.x, hi.z)] {
        let press = p.var(true);
        b.push(p, i, press, DVec3::new(x, 0.0, z), DVec3::Y);
    }
    let centre = DVec3::new((lo.x + hi.x) / 2.0, 0.0, (lo.z + hi.z) / 2.0);
    for dir in [DVec3::X, DVec3::Z] {
        let v = p.var(false);
        b.push(p, i, v, centre, dir);
    }
}

/// Side faces press, never pull, anywhere in the hull of the middles of
/// the columns two bodies share.
fn side_forces(p: &mut Program, b: &Bodies, contacts: &Contacts) {
    // Each pair of faces, in the order its first column comes, with the
    // middles of its columns in (across, y).
    let mut faces: Vec<(&Side, Vec<DVec2>)> = Vec::new();
    let mut index: HashMap<(usize, usize, usize), usize> = HashMap::new();
    for s in &contacts.sides {
        let point = DVec2::new(
            s.at[2 - s.axis] as f64 + 0.5,
            (s.ys.0 + s.ys.1) as f64 / 2.0 * b.plate_height,
        );
        let i = *index.entry((s.low, s.high, s.axis)).or_insert_with(|| {
            faces.push((s, Vec::new()));
            faces.len() - 1
        });
        faces[i].1.push(point);
    }
    for (s, points) in faces {
        let mut dir = DVec3::ZERO;
        dir[s.axis] = 1.0;
        for corner in convex_hull(points) {
            let mut at = DVec3::ZERO;
            at[s.axis] = s.at[s.axis] as f64;
            at[2 - s.axis] = corner.x;
            at.y = corner.y;
            let press = p.var(true);
            b.push(p, s.high, press, at, dir);
            b.push(p, s.low, press, at, -dir);
        }
    }
}

/// Solves for the forces that hold `bodies` with the least largest share
/// of a contact point's capacity; where none hold them, finds the bodies
/// that no contact can hold.
pub fn solve(
    bodies: &[Body],
    contacts: &Contacts,
    support: Support,
    physics: &Physics,
) -> Result<Solution, SolverFailed> {
    match solve_with(bodies, contacts, support, physics, false)? {
        Some(solution) => Ok(solution),
        None => solve_with(bodies, contacts, support, physics, true)?
            .ok_or_else(|| SolverFailed("the relaxed program has no solution".into())),
    }
}

/// One program: `relaxed` lets every vertical and rotational equilibrium
/// row miss by a slack the objective minimizes instead (and lifts the
/// capacity: `largest` costs nothing), which names the bodies that cannot
/// be held. `None`: the exact program is infeasible.
fn solve_with(
    bodies: &[Body],
    contacts: &Contacts,
    support: Support,
    physics: &Physics,
    relaxed: bool,
) -> Result<Option<Solution>, SolverFailed> {
    let capacity = physics.capacity_grams();
    let b = Bodies {
        bodies,
        plate_height: physics.plate_height(),
    };
    let mut p = Program::default();
    let largest = p.var(true);
    if !relaxed {
        p.objective.push((largest, 1.0));
    }
    let mut presses: Vec<Option<JointPresses>> = Vec::with_capacity(contacts.joints.len());
    let mut on_table = vec![false; bodies.len()];
    for joint in &contacts.joints {
        if joint.below == Below::Ground && support == Support::Table {
            if !on_table[joint.upper] {
                on_table[joint.upper] = true;
                table_forces(&mut p, &b, joint.upper);
            }
            presses.push(None);
            continue;
        }
        presses.push(Some(joint_forces(&mut p, &b, joint, largest)));
    }
    side_forces(&mut p, &b, contacts);
    let eq_rows = bodies.len() * ROWS_PER_BODY;
    let mut slacks = Vec::new();
    if relaxed {
        for i in 0..bodies.len() {
            for k in [1, 3, 4] {
                let row = i * ROWS_PER_BODY + k;
                for sign in [1.0, -1.0] {
                    let v = p.var(true);
                    p.coef(row, v, sign);
                    p.objective.push((v, 1.0));
                    slacks.push((i, v));
                }
            }
        }
    }
    // Rows: equilibrium (= weight), then −x ≤ 0 for each non-negative
    // variable.
    let mut rhs = vec![0.0; eq_rows];
    for (i, body) in bodies.iter().enumerate() {
        rhs[i * ROWS_PER_BODY + 1] = body.grams / capacity;
    }
    let mut row = eq_rows;
    for v in std::mem::take(&mut p.nonneg) {
        p.coef(row, v, -1.0);
        row += 1;
    }
    rhs.resize(row, 0.0);
    let n = p.vars;
    let mut q = vec![0.0; n];
    for &(v, c) in &p.objective {
        q[v] += c;
    }
    let a = CscMatrix::new_from_triplets(row, n, p.rows, p.cols, p.vals);
    let zero_p = CscMatrix::<f64>::zeros((n, n));
    let cones = [ZeroConeT(eq_rows), NonnegativeConeT(row - eq_rows)];
    // Iterative refinement costs more than it gives at these tolerances.
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(200)
        .tol_gap_abs(TOLERANCE)
        .tol_gap_rel(TOLERANCE)
        .tol_feas(TOLERANCE)
        .iterative_refinement_enable(false)
        .build()
        .map_err(|e| SolverFailed(e.to_string()))?;
    let mut solver = DefaultSolver::new(&zero_p, &q, &a, &rhs, &cones, settings)
        .map_err(|e| SolverFailed(format!("{e:?}")))?;
    solver.solve();
    let x = &solver.solution.x;
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved if relaxed => {
            // A body is unheld when it needs more than a thousandth of its
            // own weight (or its weight times a stud of torque).
            let mut missing = vec![0.0; bodies.len()];
            for &(i, v) in &slacks {
                missing[i] += x[v].max(0.0);
            }
            Ok(Some(Solution::Unheld {
                bodies: (0..bodies.len())
                    .filter(|&i| missing[i] > 1e-3 * bodies[i].grams / capacity)
                    .collect(),
            }))
        }
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let u = x[largest].max(0.0);
            Ok(Some(Solution::Held {
                shares: presses
                    .iter()
                    .map(|j| j.as_ref().map_or(0.0, |j| j.share(x, u)))
                    .collect(),
            }))
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible if !relaxed => {
            Ok(None)
        }
        status => Err(SolverFailed(format!("{status:?}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One knob under a 1-wide brick: its four contact points, the hull's
    /// corners in hull order, press `k` in `x[k]`.
    fn one_knob() -> JointPresses {
        let points: Vec<DVec2> = FOUR_POINTS
            .iter()
            .map(|&(dx, dz)| DVec2::new(0.5 + dx, 0.5 + dz))
            .collect();
        let corners = convex_hull(points).into_iter().zip(0..).collect();
        JointPresses {
            corners,
            points: 4.0,
            centre: DVec2::splat(0.5),
        }
    }

    fn presses_at(joint: &JointPresses, at: &[(DVec2, f64)]) -> Vec<f64> {
        let mut x = vec![0.0; joint.corners.len()];
        for &(q, w) in at {
            let (_, v) = joint
                .corners
                .iter()
                .find(|(c, _)| *c == q)
                .expect("a corner");
            x[*v] = w;
        }
        x
    }

    #[test]
    fn a_joints_share_is_the_least_pull_its_force_and_moment_need() {
        let joint = one_knob();
        let u = 0.4;
        // Presses of u at every point balance the pulls of u: nothing is
        // carried, no share is needed.
        let even: Vec<(DVec2, f64)> = joint.corners.iter().map(|&(c, _)| (c, u)).collect();
        assert!(joint.share(&presses_at(&joint, &even), u).abs() < 1e-12);
        // No press: a pull of 4u at the centre, u at each point.
        assert!((joint.share(&[0.0; 4], u) - u).abs() < 1e-12);
        // Presses of 0.3 at two opposite points: the resultant is a pull of
        // 4u − 0.6 = 1.0 at the centre, shared by four points: 0.25 each.
        let (a, c) = (DVec2::new(0.5, 0.25), DVec2::new(0.5, 0.75));
        let x = presses_at(&joint, &[(a, 0.3), (c, 0.3)]);
        assert!((joint.share(&x, u) - 0.25).abs() < 1e-12);
        // A press of 2u at one point: it presses u there and pulls u at
        // the others, and the opposite point's pull cannot be moved onto
        // the pressed one, so the share stays u.
        let x = presses_at(&joint, &[(DVec2::new(0.75, 0.5), 2.0 * u)]);
        assert!((joint.share(&x, u) - u).abs() < 1e-12);
    }
}
