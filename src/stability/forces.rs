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

use super::body::{Body, Wrench};
use super::certificate::{Certificate, Forces, JointLoad, SidePress, TableLoad, certify};
use super::contact::{Below, Contacts, KnobJoint, Side};
use crate::config::{Physics, Support};
use crate::convex_hull::convex_hull;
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

/// Rows per body: one per entry of its `Wrench`.
const ROWS_PER_BODY: usize = std::mem::size_of::<Wrench>() / std::mem::size_of::<f64>();

/// The solver's tolerances (relative): a share of capacity to a millionth
/// is all a verdict needs, and each tenfold costs about a third more time.
const TOLERANCE: f64 = 1e-6;

/// The most interior-point steps a full solve takes: far more than the
/// 19 to 27 the shared models need.
const MAX_STEPS: u32 = 200;

/// Whether a share of a contact point's clutch is more than it holds (past
/// the solver's tolerance, which is no margin): the one test the verdict,
/// the certificate, the repairs, the heat maps and the overlay share.
pub fn over_capacity(share: f64) -> bool {
    share > 1.0 + TOLERANCE
}

/// The solved forces.
#[derive(Debug, Clone, PartialEq)]
pub enum Solution {
    /// Every body balances. `shares` is, for each joint of
    /// `Contacts::joints`, the share of a contact point's capacity its
    /// most pulled point needs (0 on a table's ground): the optimum's, or
    /// a certificate's where `exactness` is `Bound`.
    Held {
        shares: Vec<f64>,
        exactness: Exactness,
    },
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
        let wrench = self.bodies[i].wrench(self.plate_height, point, dir);
        for (k, c) in wrench.into_iter().enumerate() {
            p.coef(i * ROWS_PER_BODY + k, var, c);
        }
    }

    /// A force on `upper` and its opposite on what is below.
    fn pair(&self, p: &mut Program, below: Below, upper: usize, var: usize, at: DVec3, dir: DVec3) {
        self.push(p, upper, var, at, dir);
        if let Below::Body(j) = below {
            self.push(p, j, var, at, -dir);
        }
    }
}

/// A knob joint's variables: the corners of its contact points' hull,
/// each with its press variable, the horizontal pair, and where it acts.
struct JointPresses {
    below: Below,
    upper: usize,
    corners: Vec<(DVec2, usize)>,
    horizontal: [usize; 2],
    points: f64,
    centre: DVec2,
    plane: f64,
}

impl JointPresses {
    /// What the solution `x` (largest share `largest`) has the joint carry:
    /// every point pulling `largest`, the presses at the corners.
    fn load(&self, x: &[f64], largest: f64) -> JointLoad {
        let vertical = presses(&self.corners, x)
            - largest * self.points * DVec3::new(1.0, self.centre.x, self.centre.y);
        JointLoad {
            below: self.below,
            upper: self.upper,
            plane: self.plane,
            points: self.points,
            centre: self.centre,
            hull: self.corners.iter().map(|&(c, _)| c).collect(),
            vertical,
            horizontal: DVec2::new(x[self.horizontal[0]], x[self.horizontal[1]]),
        }
    }
}

/// The sum and first moments (Σ f, Σ f x, Σ f z) of the presses at
/// `corners` (each with its variable) in the solution `x`.
fn presses(corners: &[(DVec2, usize)], x: &[f64]) -> DVec3 {
    corners
        .iter()
        .map(|&(c, v)| x[v].max(0.0) * DVec3::new(1.0, c.x, c.y))
        .sum()
}

/// A body on the table: its footprint, its four corner presses and its
/// hold from sliding.
struct TableVars {
    body: usize,
    lo: DVec2,
    hi: DVec2,
    corners: [(DVec2, usize); 4],
    hold: [usize; 2],
}

/// A side press variable: `high` pressed along `dir` at `at`, `low` the
/// other way.
struct SideVar {
    low: usize,
    high: usize,
    at: DVec3,
    dir: DVec3,
    var: usize,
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
    let horizontal = [DVec3::X, DVec3::Z].map(|dir| {
        let v = p.var(false);
        b.pair(p, joint.below, joint.upper, v, r, dir);
        v
    });
    JointPresses {
        below: joint.below,
        upper: joint.upper,
        corners,
        horizontal,
        points: n,
        centre,
        plane: y,
    }
}

/// A body on a table: the table presses up anywhere under its footprint
/// (the corners span it) and holds it from sliding.
fn table_forces(p: &mut Program, b: &Bodies, i: usize) -> TableVars {
    let body = b.bodies[i];
    let (lo, hi) = (body.min.as_dvec3(), body.max().as_dvec3());
    let corners = [(lo.x, lo.z), (hi.x, lo.z), (lo.x, hi.z), (hi.x, hi.z)].map(|(x, z)| {
        let press = p.var(true);
        b.push(p, i, press, DVec3::new(x, 0.0, z), DVec3::Y);
        (DVec2::new(x, z), press)
    });
    let centre = DVec3::new((lo.x + hi.x) / 2.0, 0.0, (lo.z + hi.z) / 2.0);
    let hold = [DVec3::X, DVec3::Z].map(|dir| {
        let v = p.var(false);
        b.push(p, i, v, centre, dir);
        v
    });
    TableVars {
        body: i,
        lo: DVec2::new(lo.x, lo.z),
        hi: DVec2::new(hi.x, hi.z),
        corners,
        hold,
    }
}

/// Side faces press, never pull, anywhere in the hull of the middles of
/// the columns two bodies share.
fn side_forces(p: &mut Program, b: &Bodies, contacts: &Contacts) -> Vec<SideVar> {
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
    let mut vars = Vec::new();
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
            vars.push(SideVar {
                low: s.low,
                high: s.high,
                at,
                dir,
                var: press,
            });
        }
    }
    vars
}

/// How far `solve` goes for a sculpture that stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Exactness {
    /// A certificate is enough: shares are those of forces that provably
    /// hold every body, at most the reported share of any knob's clutch,
    /// and the optimum is solved only where no certificate is found.
    #[default]
    Bound,
    /// The least largest share: the program solved to its optimum.
    Optimum,
}

impl Exactness {
    /// A share of a knob's clutch as a person reads it: "at most 53%" for
    /// a certificate's, "53%" for the optimum's.
    pub fn percent(self, share: f64) -> String {
        match self {
            Exactness::Bound => format!("at most {:.0}%", share * 100.0),
            Exactness::Optimum => format!("{:.0}%", share * 100.0),
        }
    }
}

/// Interior-point steps whose iterate the certificate repairs, tried in
/// turn while a certificate is over capacity, by the sculpture's size:
/// the method's start (ordering and factorizing its system) costs as much
/// as 7 steps at 18,000 bricks, so each try costs that again. 5 steps
/// certify every shared model at 32 and 64 (the bunny at 64 at most 20%,
/// its optimum 6.9%); larger sculptures need more: the dragon of the
/// corpus (15,554 bricks) is at most 143% after 5 steps, 39% after 8 and
/// 25% after 12, the bunny at 128 (18,354) 554% after 5, 129% after 10
/// and 71% after 15 (its optimum 44%).
fn certify_steps(bodies: usize) -> &'static [u32] {
    if bodies <= 8_000 { &[5, 14] } else { &[14] }
}

/// Solves for the forces that hold `bodies` with the least largest share
/// of a contact point's capacity (or, with `Exactness::Bound`, forces a
/// certificate proves hold them); where none hold them, finds the bodies
/// that no contact can hold. A sculpture is said not to stand only by the
/// program's optimum.
pub fn solve(
    bodies: &[Body],
    contacts: &Contacts,
    support: Support,
    physics: &Physics,
    exactness: Exactness,
) -> Result<Solution, SolverFailed> {
    let program = Built::new(bodies, contacts, support, physics, false);
    if exactness == Exactness::Bound {
        for &steps in certify_steps(bodies.len()) {
            let Some(c) = program.certificate(bodies, physics, steps)? else {
                break;
            };
            if !over_capacity(c.bound) {
                let mut certified = c.shares.into_iter();
                return Ok(Solution::Held {
                    shares: program
                        .joints
                        .iter()
                        .map(|j| j.as_ref().map_or(0.0, |_| certified.next().unwrap_or(0.0)))
                        .collect(),
                    exactness: Exactness::Bound,
                });
            }
        }
    }
    if let Some(solution) = program.optimum()? {
        return Ok(solution);
    }
    Built::new(bodies, contacts, support, physics, true)
        .optimum()?
        .ok_or_else(|| SolverFailed("the relaxed program has no solution".into()))
}

/// One program, ready for the solver, and where each force's variables
/// are: `relaxed` lets every vertical and rotational equilibrium row miss
/// by a slack the objective minimizes instead (and lifts the capacity:
/// `largest` costs nothing), which names the bodies that cannot be held.
struct Built {
    a: CscMatrix<f64>,
    q: Vec<f64>,
    rhs: Vec<f64>,
    eq_rows: usize,
    relaxed: bool,
    largest: usize,
    /// Per joint of `Contacts::joints`; `None` for a table's ground.
    joints: Vec<Option<JointPresses>>,
    tables: Vec<TableVars>,
    sides: Vec<SideVar>,
    /// Each slack's body and variable.
    slacks: Vec<(usize, usize)>,
    /// Each body's weight over a contact point's capacity.
    weights: Vec<f64>,
}

impl Built {
    fn new(
        bodies: &[Body],
        contacts: &Contacts,
        support: Support,
        physics: &Physics,
        relaxed: bool,
    ) -> Self {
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
        let mut joints = Vec::with_capacity(contacts.joints.len());
        let mut tables = Vec::new();
        let mut on_table = vec![false; bodies.len()];
        for joint in &contacts.joints {
            if joint.below == Below::Ground && support == Support::Table {
                if !on_table[joint.upper] {
                    on_table[joint.upper] = true;
                    tables.push(table_forces(&mut p, &b, joint.upper));
                }
                joints.push(None);
                continue;
            }
            joints.push(Some(joint_forces(&mut p, &b, joint, largest)));
        }
        let sides = side_forces(&mut p, &b, contacts);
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
        let weights: Vec<f64> = bodies.iter().map(|b| b.grams / capacity).collect();
        let mut rhs = vec![0.0; eq_rows];
        for (i, w) in weights.iter().enumerate() {
            rhs[i * ROWS_PER_BODY + 1] = *w;
        }
        let mut row = eq_rows;
        for v in std::mem::take(&mut p.nonneg) {
            p.coef(row, v, -1.0);
            row += 1;
        }
        rhs.resize(row, 0.0);
        let mut q = vec![0.0; p.vars];
        for &(v, c) in &p.objective {
            q[v] += c;
        }
        let a = CscMatrix::new_from_triplets(row, p.vars, p.rows, p.cols, p.vals);
        Built {
            a,
            q,
            rhs,
            eq_rows,
            relaxed,
            largest,
            joints,
            tables,
            sides,
            slacks,
            weights,
        }
    }

    /// Runs the interior-point method for at most `steps` iterations: its
    /// status and last iterate.
    fn run(&self, steps: u32) -> Result<(SolverStatus, Vec<f64>), SolverFailed> {
        let n = self.q.len();
        let rows = self.rhs.len();
        let zero_p = CscMatrix::<f64>::zeros((n, n));
        let cones = [
            ZeroConeT(self.eq_rows),
            NonnegativeConeT(rows - self.eq_rows),
        ];
        // Iterative refinement costs more than it gives at these tolerances.
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(steps)
            .tol_gap_abs(TOLERANCE)
            .tol_gap_rel(TOLERANCE)
            .tol_feas(TOLERANCE)
            .iterative_refinement_enable(false)
            .build()
            .map_err(|e| SolverFailed(e.to_string()))?;
        let mut solver = DefaultSolver::new(&zero_p, &self.q, &self.a, &self.rhs, &cones, settings)
            .map_err(|e| SolverFailed(format!("{e:?}")))?;
        solver.solve();
        Ok((
            solver.solution.status,
            std::mem::take(&mut solver.solution.x),
        ))
    }

    /// The iterate after `steps` steps, for a certificate; `None` where the
    /// method already found the program infeasible.
    fn iterate(&self, steps: u32) -> Result<Option<Vec<f64>>, SolverFailed> {
        let (status, x) = self.run(steps)?;
        Ok(match status {
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => None,
            _ if x.iter().all(|v| v.is_finite()) => Some(x),
            _ => None,
        })
    }

    /// The certificate repaired from the iterate after `steps` steps;
    /// `None` where the method found the program infeasible or the repair
    /// failed.
    fn certificate(
        &self,
        bodies: &[Body],
        physics: &Physics,
        steps: u32,
    ) -> Result<Option<Certificate>, SolverFailed> {
        Ok(self.iterate(steps)?.and_then(|x| {
            certify(
                bodies,
                &self.weights,
                self.forces(&x),
                physics.plate_height(),
            )
        }))
    }

    /// The program's optimum; `None`: the exact program is infeasible.
    fn optimum(&self) -> Result<Option<Solution>, SolverFailed> {
        let (status, x) = self.run(MAX_STEPS)?;
        match status {
            SolverStatus::Solved | SolverStatus::AlmostSolved if self.relaxed => {
                // A body is unheld when it needs more than a thousandth of
                // its own weight (or its weight times a stud of torque).
                let mut missing = vec![0.0; self.weights.len()];
                for &(i, v) in &self.slacks {
                    missing[i] += x[v].max(0.0);
                }
                Ok(Some(Solution::Unheld {
                    bodies: (0..self.weights.len())
                        .filter(|&i| missing[i] > 1e-3 * self.weights[i])
                        .collect(),
                }))
            }
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                let u = x[self.largest].max(0.0);
                Ok(Some(Solution::Held {
                    shares: self
                        .joints
                        .iter()
                        .map(|j| j.as_ref().map_or(0.0, |j| j.load(&x, u).share()))
                        .collect(),
                    exactness: Exactness::Optimum,
                }))
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible
                if !self.relaxed =>
            {
                Ok(None)
            }
            status => Err(SolverFailed(format!("{status:?}"))),
        }
    }

    /// The forces the solution `x` gives, for the certificate.
    fn forces(&self, x: &[f64]) -> Forces {
        let u = x[self.largest].max(0.0);
        Forces {
            joints: self.joints.iter().flatten().map(|j| j.load(x, u)).collect(),
            tables: self
                .tables
                .iter()
                .map(|t| TableLoad {
                    body: t.body,
                    lo: t.lo,
                    hi: t.hi,
                    vertical: presses(&t.corners, x),
                    horizontal: DVec2::new(x[t.hold[0]], x[t.hold[1]]),
                })
                .collect(),
            sides: self
                .sides
                .iter()
                .map(|s| SidePress {
                    low: s.low,
                    high: s.high,
                    at: s.at,
                    dir: s.dir,
                    press: x[s.var],
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One knob under a 1-wide brick, its four points pulling `u` and
    /// pressed by `w` at the given corners of their hull.
    fn one_knob(u: f64, presses: &[(DVec2, f64)]) -> JointLoad {
        let points: Vec<DVec2> = FOUR_POINTS
            .iter()
            .map(|&(dx, dz)| DVec2::new(0.5 + dx, 0.5 + dz))
            .collect();
        let hull = convex_hull(points);
        let mut vertical = -4.0 * u * DVec3::new(1.0, 0.5, 0.5);
        for &(q, w) in presses {
            assert!(hull.contains(&q), "a corner");
            vertical += w * DVec3::new(1.0, q.x, q.y);
        }
        JointLoad {
            below: Below::Ground,
            upper: 0,
            plane: 0.0,
            points: 4.0,
            centre: DVec2::splat(0.5),
            hull,
            vertical,
            horizontal: DVec2::ZERO,
        }
    }

    #[test]
    fn a_joints_share_is_the_least_pull_its_force_and_moment_need() {
        let u = 0.4;
        let corners = one_knob(0.0, &[]).hull;
        // Presses of u at every point balance the pulls of u: nothing is
        // carried, no share is needed.
        let even: Vec<(DVec2, f64)> = corners.iter().map(|&c| (c, u)).collect();
        assert!(one_knob(u, &even).share().abs() < 1e-12);
        // No press: a pull of 4u at the centre, u at each point.
        assert!((one_knob(u, &[]).share() - u).abs() < 1e-12);
        // Presses of 0.3 at two opposite points: the resultant is a pull of
        // 4u − 0.6 = 1.0 at the centre, shared by four points: 0.25 each.
        let (a, c) = (DVec2::new(0.5, 0.25), DVec2::new(0.5, 0.75));
        assert!((one_knob(u, &[(a, 0.3), (c, 0.3)]).share() - 0.25).abs() < 1e-12);
        // A press of 2u at one point: it presses u there and pulls u at
        // the others, and the opposite point's pull cannot be moved onto
        // the pressed one, so the share stays u.
        let x = one_knob(u, &[(DVec2::new(0.75, 0.5), 2.0 * u)]);
        assert!((x.share() - u).abs() < 1e-12);
        // The same joint's hull the other way round needs the same pull.
        let mut reversed = x.clone();
        reversed.hull.reverse();
        assert!((reversed.share() - u).abs() < 1e-12);
    }

    /// Random heaps of bricks on a few layers, each kept only where it
    /// overlaps nothing and stands on a brick below (or on the ground).
    fn random_heap(rng: &mut impl rand::RngExt, bricks: usize) -> Vec<Body> {
        const SIZES: [(i32, i32); 7] = [(1, 1), (1, 2), (2, 1), (2, 2), (2, 4), (4, 2), (1, 4)];
        let mut cells = std::collections::HashSet::new();
        let mut bodies = Vec::new();
        for _ in 0..bricks * 4 {
            if bodies.len() == bricks {
                break;
            }
            let (sx, sz) = SIZES[rng.random_range(0..SIZES.len())];
            let min = glam::IVec3::new(
                rng.random_range(0..6),
                rng.random_range(0..4) * 3,
                rng.random_range(0..6),
            );
            let body = Body {
                min,
                size: glam::IVec3::new(sx, 3, sz),
                grams: 0.4 * (sx * sz) as f64,
            };
            let own: Vec<(i32, i32, i32)> = body.footprint().map(|(x, z)| (x, min.y, z)).collect();
            let on_something =
                min.y == 0 || own.iter().any(|&(x, y, z)| cells.contains(&(x, y - 3, z)));
            if on_something && own.iter().all(|c| !cells.contains(c)) {
                cells.extend(own);
                bodies.push(body);
            }
        }
        bodies
    }

    /// StableLego's stair of `bricks` 2x4 bricks, each two studs further
    /// out than the one below.
    fn stair(bricks: i32) -> Vec<Body> {
        (0..bricks)
            .map(|k| Body {
                min: glam::IVec3::new(2 * k, 3 * k, 0),
                size: glam::IVec3::new(4, 3, 2),
                grams: 2.16,
            })
            .collect()
    }

    #[test]
    fn the_repair_balances_every_body_and_bounds_the_optimum() {
        use rand::SeedableRng;
        let physics = Physics::stablelego();
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(3);
        let mut cases: Vec<(Vec<Body>, Support)> = vec![
            (stair(19), Support::Baseplate),
            (stair(12), Support::Baseplate),
        ];
        for k in 0..60 {
            let support = if k % 2 == 0 {
                Support::Table
            } else {
                Support::Baseplate
            };
            cases.push((random_heap(&mut rng, 6 + k % 20), support));
        }
        let mut certified = 0;
        for (bodies, support) in &cases {
            let contacts = super::super::contact::contacts(bodies);
            let program = Built::new(bodies, &contacts, *support, &physics, false);
            for steps in [1, 3, 5, 12] {
                let Some(c) = program.certificate(bodies, &physics, steps).unwrap() else {
                    continue;
                };
                certified += 1;
                assert!(c.residual < 1e-9, "{steps} steps: residual {}", c.residual);
                // Forces that hold every body need at least the optimum.
                match program.optimum().unwrap() {
                    Some(Solution::Held { shares, .. }) => {
                        let optimum = shares.iter().copied().fold(0.0, f64::max);
                        assert!(c.bound >= optimum - 1e-5, "{} < {optimum}", c.bound);
                    }
                    other => panic!("certified at {} but the program says {other:?}", c.bound),
                }
            }
        }
        assert!(certified > cases.len(), "only {certified} certificates");
    }
}
