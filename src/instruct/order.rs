//! The build order: from the table up, layer by layer, a handful of
//! bricks a step, every prefix of every assembly one piece.
//!
//! Bricks are placed layer by layer. A brick that sits on what is built
//! joins that piece; one that sits on nothing starts a piece of its own
//! (a second leg on the table, the rim under a cap). When a brick sits on
//! two pieces (the hip on two legs) the smaller piece is attached there in
//! one step: a piece of two or more layers is a subassembly, built on its
//! own from the table up and attached whole. A piece of one layer is a
//! single brick. On the table (a foot of one brick) it is put down in a
//! step of its own just before the step whose brick joins it, so what
//! stands on the table always has its feet under it. Above the table it
//! has nothing under it (an overhang): it can only be held from above, so
//! it goes in under the brick that holds it once that brick's layer is
//! done, and is counted as placed below a brick already there. So a person
//! builds both legs up from the table, and only where the shape hangs does
//! a brick go in from below.
//!
//! Given what the bricks weigh, the bricks of a round that join no leg go
//! in so that what stands on the table keeps standing where some order of
//! them lets it.

use crate::brick::{Brick, BrickGrid, Layout, LayoutIndex};
use crate::stability::{Balance, Body};
use crate::union_find::UnionFind;
use serde::Serialize;

/// One building step: a few bricks of one layer (or two adjacent ones),
/// placed together, and the subassemblies this step attaches.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Step {
    /// Indices into the layout's bricks, in placing order.
    pub bricks: Vec<usize>,
    /// The assembly the step builds (0 is the main model).
    pub assembly: usize,
    /// The layer the step's bricks lie in (voxel y); the lower one where
    /// a small step takes in the next layer's first bricks.
    pub layer: i32,
    /// The highest layer the step's bricks lie in: `layer` or the one
    /// above it.
    pub top_layer: i32,
    /// Subassemblies put on in this step, with its bricks.
    pub attaches: Vec<usize>,
}

/// A piece built on its own: the main model (0), a subassembly attached
/// to its parent at one step, or a part that never attaches (a layout of
/// several pieces).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Assembly {
    /// Its steps, as indices into the plan's steps, in order.
    pub steps: Vec<usize>,
    /// The assembly it is attached to and the step (index into the plan's
    /// steps) that attaches it; `None` for the main model and loose parts.
    pub attached_to: Option<(usize, usize)>,
}

/// The whole order.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct BuildOrder {
    /// Every step, each subassembly's steps just before the step that
    /// attaches it: the order of a flat instruction file.
    pub steps: Vec<Step>,
    /// The main model (0), then the subassemblies.
    pub assemblies: Vec<Assembly>,
    /// Bricks placed under a brick already there, each hanging from it.
    pub placed_below: Vec<usize>,
}

impl BuildOrder {
    /// Every brick in placing order.
    pub fn bricks(&self) -> Vec<usize> {
        self.steps
            .iter()
            .flat_map(|s| s.bricks.iter().copied())
            .collect()
    }

    /// The steps' sizes: how many steps, and the median, fewest and most
    /// bricks a step (zeros without steps).
    pub fn step_sizes(&self) -> StepSizes {
        let mut sizes: Vec<usize> = self.steps.iter().map(|s| s.bricks.len()).collect();
        sizes.sort_unstable();
        let n = sizes.len();
        if n == 0 {
            return StepSizes::default();
        }
        StepSizes {
            steps: n,
            median: sizes[n / 2],
            min: sizes[0],
            max: sizes[n - 1],
        }
    }

    /// Subassemblies: the assemblies some step attaches.
    pub fn subassemblies(&self) -> usize {
        self.assemblies
            .iter()
            .filter(|a| a.attached_to.is_some())
            .count()
    }
}

/// How many bricks the steps hold, for the report and the bench.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct StepSizes {
    /// Steps in all.
    pub steps: usize,
    /// The median bricks in a step.
    pub median: usize,
    /// The fewest bricks in a step.
    pub min: usize,
    /// The most bricks in a step.
    pub max: usize,
}

/// A piece while the layers go up.
struct Piece {
    /// Its bricks in placing order, with the pieces each one takes in.
    bricks: Vec<(usize, Vec<usize>)>,
    layers: (i32, i32),
}

/// What the bricks weigh and where, for an order whose every prefix on
/// the table should stand.
#[derive(Debug, Clone, Copy)]
pub struct TableWeights<'a> {
    /// The layout's bricks as the force model sees them, in its order.
    pub bodies: &'a [Body],
    /// A plate's height in studs.
    pub plate_height: f64,
}

/// Plans the build of `layout` in steps of about `per_step` bricks. With
/// `weights`, the bricks of a layer that neither join a leg nor wait for
/// one go in so that what stands on the table keeps standing wherever
/// some order of them does: each is the first, in the sweep's order,
/// after which the assembly still stands (the first of all when none
/// does), so a brick that leans out waits for those that balance it.
pub fn build_order(layout: &Layout, per_step: usize, weights: Option<TableWeights>) -> BuildOrder {
    let n = layout.bricks.len();
    let index = layout.index();
    let mut uf = UnionFind::new(n);
    let mut piece_of_root: Vec<usize> = vec![usize::MAX; n];
    let mut pieces: Vec<Piece> = Vec::new();
    let mut placed = vec![false; n];
    let mut layers: Vec<i32> = layout.bricks.iter().map(|b| b.pos.y).collect();
    layers.sort_unstable();
    layers.dedup();
    for &y in &layers {
        let in_layer: Vec<usize> = (0..n).filter(|&i| layout.bricks[i].pos.y == y).collect();
        for i in sweep(layout, in_layer) {
            let b = &layout.bricks[i];
            // Keys of a fresh index are the layout positions.
            let mut below: Vec<usize> = b
                .footprint_at(b.pos.y - 1)
                .filter_map(|c| index.key_at(c))
                .map(|k| k as usize)
                .filter(|&k| placed[k])
                .map(|k| piece_of_root[uf.find(k as u32) as usize])
                .collect();
            below.sort_unstable();
            below.dedup();
            let top = b.end().y - 1;
            let target = match below
                .iter()
                .max_by_key(|&&p| (pieces[p].size(), std::cmp::Reverse(p)))
            {
                None => {
                    pieces.push(Piece {
                        bricks: Vec::new(),
                        layers: (y, top),
                    });
                    pieces.len() - 1
                }
                Some(&main) => main,
            };
            let others: Vec<usize> = below.iter().copied().filter(|&p| p != target).collect();
            pieces[target].bricks.push((i, others.clone()));
            pieces[target].layers.1 = pieces[target].layers.1.max(top);
            placed[i] = true;
            let mut root = uf.find(i as u32);
            for k in b.footprint_at(b.pos.y - 1).filter_map(|c| index.key_at(c)) {
                if placed[k as usize] && uf.union(root, k) {
                    root = uf.find(root);
                }
            }
            piece_of_root[uf.find(i as u32) as usize] = target;
        }
    }
    // The pieces nothing took in, largest first: the main model, then
    // loose parts.
    let taken: Vec<bool> = {
        let mut t = vec![false; pieces.len()];
        for p in &pieces {
            for (_, others) in &p.bricks {
                for &o in others {
                    t[o] = true;
                }
            }
        }
        t
    };
    let mut roots: Vec<usize> = (0..pieces.len()).filter(|&p| !taken[p]).collect();
    roots.sort_by_key(|&p| (std::cmp::Reverse(all_bricks(&pieces, p).len()), p));
    let mut out = BuildOrder::default();
    let mut built = Built {
        index,
        assembly: vec![usize::MAX; n],
        table: layers.first().copied().unwrap_or(0),
        weights,
        balances: Vec::new(),
    };
    for root in roots {
        emit(layout, &pieces, root, None, per_step, &mut built, &mut out);
    }
    merge_small_steps(&mut out, per_step, built.table);
    out
}

/// Joins each step with the next while both are of one assembly, follow
/// each other in the file, attach nothing between them and hold at most
/// `per_step` bricks together, within two adjacent layers: a layer of a
/// thin leg has a brick or two, and a person places a handful at once.
/// A step of bricks that go in under one already there stays on its own,
/// as the move it asks for is another; and feet (a step all on the `table`
/// layer, which may stand apart until the next step joins them) are not
/// added to a step above the table, whose model must be one piece.
/// Every step stays joined to what its assembly has built (the later
/// bricks touch the earlier ones or what was there), and the model after
/// a joined step is the model after the later one, so no step tips that
/// did not before.
fn merge_small_steps(order: &mut BuildOrder, per_step: usize, table: i32) {
    let mut merged: Vec<Step> = Vec::with_capacity(order.steps.len());
    // Each old step's new index.
    let mut new_index = Vec::with_capacity(order.steps.len());
    let below: std::collections::HashSet<usize> = order.placed_below.iter().copied().collect();
    let from_below = |s: &Step| s.bricks.iter().any(|i| below.contains(i));
    let feet_after_more =
        |last: &Step, step: &Step| step.top_layer == table && last.top_layer > table;
    for step in std::mem::take(&mut order.steps) {
        let joins = merged.last().is_some_and(|last: &Step| {
            last.assembly == step.assembly
                && !from_below(last)
                && !from_below(&step)
                && !feet_after_more(last, &step)
                && step.attaches.is_empty()
                && last.bricks.len() + step.bricks.len() <= per_step
                && step.top_layer.max(last.top_layer) - step.layer.min(last.layer) <= 1
        });
        if joins {
            let last = merged.last_mut().expect("a step to join");
            last.bricks.extend(step.bricks);
            last.layer = last.layer.min(step.layer);
            last.top_layer = last.top_layer.max(step.top_layer);
        } else {
            merged.push(step);
        }
        new_index.push(merged.len() - 1);
    }
    order.steps = merged;
    for a in &mut order.assemblies {
        for s in &mut a.steps {
            *s = new_index[*s];
        }
        a.steps.dedup();
        if let Some((_, s)) = &mut a.attached_to {
            *s = new_index[*s];
        }
    }
}

impl Piece {
    fn size(&self) -> usize {
        self.bricks.len()
    }

    /// A single brick of one layer that takes nothing in: on the table a
    /// foot, above it a brick held only from above.
    fn is_flat(&self) -> bool {
        self.layers.0 == self.layers.1 && self.bricks.iter().all(|(_, x)| x.is_empty())
    }
}

/// Where each brick is while the steps are written: `usize::MAX` until
/// placed, then the assembly it is part of.
struct Built<'a> {
    index: LayoutIndex,
    assembly: Vec<usize>,
    /// The lowest layer: what stands on the table.
    table: i32,
    weights: Option<TableWeights<'a>>,
    /// With `weights`, each assembly's balance: the bricks placed in it so
    /// far, those of the subassemblies it took in included.
    balances: Vec<Balance>,
}

impl Built<'_> {
    /// Marks brick `i` part of assembly `a`, and weighs it in.
    fn place(&mut self, i: usize, a: usize) {
        if self.assembly[i] == a {
            return;
        }
        self.assembly[i] = a;
        if let Some(w) = self.weights {
            if self.balances.len() <= a {
                self.balances.resize(a + 1, Balance::default());
            }
            self.balances[a].add(&w.bodies[i], w.plate_height);
        }
    }

    /// `chunk`'s steps of `run`, their bricks picked as `build_order` says
    /// while assembly `a` stands on the table.
    fn balanced_chunks(
        &self,
        layout: &Layout,
        run: &[usize],
        per_step: usize,
        a: usize,
    ) -> Vec<Vec<usize>> {
        let steps = chunk(layout, run, per_step);
        let Some(w) = self.weights else {
            return steps;
        };
        let mut balance = self.balances.get(a).cloned().unwrap_or_default();
        if balance.hull.is_empty() {
            return steps;
        }
        let with = |balance: &Balance, b: usize| balance.with(&w.bodies[b], w.plate_height);
        let mut left: Vec<usize> = steps.iter().flatten().copied().collect();
        let mut out = Vec::with_capacity(steps.len());
        for step in &steps {
            let mut picked = Vec::with_capacity(step.len());
            for _ in 0..step.len() {
                let (at, next) = (0..left.len())
                    .map(|k| (k, with(&balance, left[k])))
                    .find(|(_, next)| next.stands())
                    .unwrap_or_else(|| (0, with(&balance, left[0])));
                let b = left.remove(at);
                balance = next;
                picked.push(b);
            }
            out.push(picked);
        }
        out
    }

    /// Whether a brick of assembly `a` touches `b` at layer `y`.
    fn touches(&self, b: &Brick, y: i32, a: usize) -> bool {
        b.footprint_at(y)
            .filter_map(|c| self.index.key_at(c))
            .any(|k| self.assembly[k as usize] == a)
    }
}

/// Writes piece `p`'s steps (and, before each step that attaches one, the
/// steps of a subassembly it takes in) as assembly `out.assemblies.len()`.
///
/// Each layer of the piece goes in rounds: first its bricks that sit on
/// what the assembly has built, then the one-layer pieces they hold from
/// above, then the bricks that sit on those, until the layer is done; so
/// every step joins what is there.
fn emit(
    layout: &Layout,
    pieces: &[Piece],
    p: usize,
    parent: Option<usize>,
    per_step: usize,
    built: &mut Built,
    out: &mut BuildOrder,
) -> usize {
    let me = out.assemblies.len();
    out.assemblies.push(Assembly {
        steps: Vec::new(),
        attached_to: parent.map(|a| (a, usize::MAX)),
    });
    let bricks = &pieces[p].bricks;
    let mut k = 0;
    while k < bricks.len() {
        let layer = layout.bricks[bricks[k].0].pos.y;
        let end = k + bricks[k..]
            .iter()
            .take_while(|(i, _)| layout.bricks[*i].pos.y == layer)
            .count();
        let mut run: Vec<(usize, Vec<usize>)> = bricks[k..end].to_vec();
        let mut hanging: Vec<usize> = Vec::new();
        while !run.is_empty() || !hanging.is_empty() {
            let ready_run: Vec<usize> = run
                .iter()
                .map(|(i, _)| *i)
                .filter(|&i| built.touches(&layout.bricks[i], layer - 1, me))
                .collect();
            if !ready_run.is_empty() || hanging.is_empty() {
                // A piece is connected through bricks placed before, so
                // some brick is always ready; were none, the rest goes in
                // as it is rather than not at all.
                let ready: Vec<usize> = if ready_run.is_empty() {
                    run.iter().map(|(i, _)| *i).collect()
                } else {
                    ready_run
                };
                // Bricks that join another leg on the table go first: each
                // widens what the assembly stands on before the rest of
                // the layer leans out over it.
                let (joiners, rest): (Vec<usize>, Vec<usize>) = ready.iter().partition(|&&i| {
                    run.iter().find(|(r, _)| *r == i).is_some_and(|(_, taken)| {
                        taken.iter().any(|&o| reaches_table(pieces, o, built.table))
                    })
                });
                // The rest is ordered once the joiners, and the legs they
                // bring, stand.
                for (group, balanced) in [(joiners, false), (rest, true)] {
                    let steps = if balanced {
                        built.balanced_chunks(layout, &group, per_step, me)
                    } else {
                        chunk(layout, &group, per_step)
                    };
                    for step_bricks in steps {
                        let mut attaches = Vec::new();
                        let mut feet = Vec::new();
                        for &i in &step_bricks {
                            let at = run.iter().position(|(r, _)| *r == i).expect("in the run");
                            let (_, taken) = run.swap_remove(at);
                            for o in taken {
                                if pieces[o].is_flat() {
                                    let brick = pieces[o].bricks[0].0;
                                    if pieces[o].layers.0 == built.table {
                                        feet.push(brick);
                                    } else {
                                        hanging.push(brick);
                                    }
                                } else {
                                    let a = emit(layout, pieces, o, Some(me), per_step, built, out);
                                    for j in all_bricks(pieces, o) {
                                        built.place(j, me);
                                    }
                                    attaches.push(a);
                                }
                            }
                        }
                        // The feet this step's bricks stand on go down first.
                        for feet_step in chunk(layout, &feet, per_step) {
                            push_step(out, me, built.table, feet_step, Vec::new(), built);
                        }
                        push_step(out, me, layer, step_bricks, attaches, built);
                    }
                }
            } else {
                // One-layer pieces go in under the bricks that hold them.
                let ready: Vec<usize> = hanging
                    .iter()
                    .copied()
                    .filter(|&h| {
                        let b = &layout.bricks[h];
                        built.touches(b, b.end().y, me)
                    })
                    .collect();
                hanging.retain(|h| !ready.contains(h));
                out.placed_below.extend(&ready);
                for step_bricks in chunk(layout, &ready, per_step) {
                    push_step(out, me, layer - 1, step_bricks, Vec::new(), built);
                }
            }
        }
        k = end;
    }
    me
}

/// Adds a step of assembly `a` and marks its bricks built.
fn push_step(
    out: &mut BuildOrder,
    a: usize,
    layer: i32,
    bricks: Vec<usize>,
    attaches: Vec<usize>,
    built: &mut Built,
) {
    let s = out.steps.len();
    for &sub in &attaches {
        out.assemblies[sub].attached_to = Some((a, s));
    }
    for &i in &bricks {
        built.place(i, a);
    }
    out.steps.push(Step {
        bricks,
        assembly: a,
        layer,
        top_layer: layer,
        attaches,
    });
    out.assemblies[a].steps.push(s);
}

/// Whether piece `p`, or a piece it takes in, stands on the table.
fn reaches_table(pieces: &[Piece], p: usize, table: i32) -> bool {
    pieces[p].layers.0 == table
        || pieces[p]
            .bricks
            .iter()
            .any(|(_, taken)| taken.iter().any(|&o| reaches_table(pieces, o, table)))
}

/// Bricks of a piece and of every piece it takes in.
fn all_bricks(pieces: &[Piece], p: usize) -> Vec<usize> {
    pieces[p]
        .bricks
        .iter()
        .flat_map(|(i, others)| {
            std::iter::once(*i).chain(others.iter().flat_map(|&o| all_bricks(pieces, o)))
        })
        .collect()
}

/// Splits bricks of one layer into steps of at most `per_step`, as even
/// as they go (13 become 5, 4 and 4), each of bricks near each other.
fn chunk(layout: &Layout, run: &[usize], per_step: usize) -> Vec<Vec<usize>> {
    let ordered = sweep(layout, run.to_vec());
    let steps = ordered.len().div_ceil(per_step.max(1));
    let (base, extra) = (ordered.len() / steps.max(1), ordered.len() % steps.max(1));
    let mut out = Vec::with_capacity(steps);
    let mut at = 0;
    for s in 0..steps {
        let len = base + usize::from(s < extra);
        out.push(ordered[at..at + len].to_vec());
        at += len;
    }
    out
}

/// Orders bricks of a layer so that each is near the last: from the first
/// in row order, always the nearest brick not yet taken.
fn sweep(layout: &Layout, mut left: Vec<usize>) -> Vec<usize> {
    left.sort_by_key(|&i| {
        let p = layout.bricks[i].pos;
        (p.z, p.x)
    });
    let mut out = Vec::with_capacity(left.len());
    while !left.is_empty() {
        let next = match out.last() {
            None => 0,
            Some(&last) => {
                let from = &layout.bricks[last];
                (0..left.len())
                    .min_by_key(|&k| (gap(from, &layout.bricks[left[k]]), k))
                    .expect("bricks left")
            }
        };
        out.push(left.remove(next));
    }
    out
}

/// The gap between two bricks' footprints, in studs (0 when they touch).
fn gap(a: &Brick, b: &Brick) -> i32 {
    let axis = |lo1: i32, hi1: i32, lo2: i32, hi2: i32| (lo2 - hi1).max(lo1 - hi2).max(0);
    let (ae, be) = (a.end(), b.end());
    axis(a.pos.x, ae.x, b.pos.x, be.x) + axis(a.pos.z, ae.z, b.pos.z, be.z)
}
