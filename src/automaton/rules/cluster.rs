//! Phase 2: the potential mergeable clusters, i.e. the weakly connected
//! components of the graph whose edges are the cells' best merges.

use crate::union_find::UnionFind;
use glam::IVec3;

/// One cell as phase 2 sees it: its key, pivot and best merge (the pivot
/// of the brick it wants and the voxel it probed there).
#[derive(Debug, Clone, Copy)]
pub struct CellChoice<K> {
    /// The brick the cell belongs to.
    pub key: K,
    /// The brick's pivot voxel, which names it in the seed's Algorithm 7.
    pub pivot: IVec3,
    /// The neighbour brick it wants to merge with, as (that brick's pivot,
    /// the voxel probed in it); `None` when no merge is possible. A pivot
    /// names one brick, since the brick covering a voxel is one.
    pub target: Option<(IVec3, IVec3)>,
}

/// A potential mergeable cluster: its cells in pivot order and the best-
/// merge edges among them, as (source pivot, probed voxel) so that they stay
/// meaningful while phase 3 merges the cells they started from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cluster<'a, K> {
    /// The bricks of the cluster, each once.
    pub cells: &'a [K],
    /// The wanted merges between them, pivot to pivot.
    pub edges: &'a [(IVec3, IVec3)],
    /// Cells with no possible merge, with their pivots.
    pub loners: &'a [(K, IVec3)],
}

/// The clusters of one time step, in order of their first cell's pivot
/// (layer, z, x), and the cells alone: those with no best merge that no
/// cell wants to merge with, each a cluster of its own without edges. Most
/// cells of a settled layer are alone, and they need neither the pivot
/// order nor the union-find, nor anything from phase 3 but a failure
/// count; they are listed apart, in the order of the choices.
///
/// The clusters lie one after another in three flat lists, and every list
/// and scratch buffer is kept from step to step: phase 2 runs every step,
/// and one allocation per cluster cost more than finding them.
#[derive(Debug, Clone)]
pub struct ClusterSet<K> {
    cells: Vec<K>,
    edges: Vec<(IVec3, IVec3)>,
    loners: Vec<(K, IVec3)>,
    /// Where each cluster's cells, edges and loners end in the lists.
    ends: Vec<[u32; 3]>,
    /// The cells alone, with their pivots.
    alone: Vec<(K, IVec3)>,
    scratch: Scratch,
}

/// The buffers [`ClusterSet::rebuild`] works in.
#[derive(Debug, Clone, Default)]
struct Scratch {
    /// The cells' places in the choices, in pivot order: the clusters'
    /// order.
    order: Vec<u32>,
    /// Where each cell's pivot lies in `order`, by place in the choices.
    rank: Vec<u32>,
    /// The pivots' box, one bit per voxel in (layer, z, x) order: reading
    /// the set bits gives the pivot order without a sort.
    marks: Vec<u64>,
    /// The place in the choices of the cell whose pivot each voxel of the
    /// box is, [`NO_CELL`] elsewhere: a target's pivot is found in one
    /// look-up.
    cell_at: Vec<u32>,
    /// The pivots some cell wants to merge with, one bit per voxel of the
    /// box: a cell with no merge whose bit is clear is alone.
    wanted: Vec<u64>,
    sets: UnionFind,
    labels: Vec<u32>,
    root_ids: Vec<u32>,
    /// The next free slot of each cluster in cells, edges and loners.
    fill: Vec<[u32; 3]>,
}

/// The numbers of the set bits of `marks`, in increasing order.
fn marked(marks: &[u64]) -> Marked<'_> {
    Marked {
        words: marks.iter(),
        passed: 0,
        bits: 0,
    }
}

/// The iterator of [`marked`]: one word in hand, its bits taken lowest
/// first (phase 2 reads the marks twice a step, and a flat map of a
/// closure per word cost more).
struct Marked<'a> {
    words: std::slice::Iter<'a, u64>,
    /// Bits in the words taken so far, the one in hand included.
    passed: usize,
    /// The bits of the word in hand not yet taken.
    bits: u64,
}

impl Iterator for Marked<'_> {
    type Item = usize;

    #[inline]
    fn next(&mut self) -> Option<usize> {
        while self.bits == 0 {
            self.bits = *self.words.next()?;
            self.passed += 64;
        }
        let v = self.passed - 64 + self.bits.trailing_zeros() as usize;
        self.bits &= self.bits - 1;
        Some(v)
    }
}

/// [`Scratch::cell_at`] where no cell's pivot is.
const NO_CELL: u32 = u32::MAX;

/// The smallest box around a step's pivots, numbering its voxels in
/// (layer, z, x) order.
#[derive(Debug, Clone, Copy)]
struct PivotBox {
    lo: IVec3,
    size: IVec3,
}

impl PivotBox {
    fn around(pivots: impl Iterator<Item = IVec3>) -> Self {
        let (lo, hi) = pivots.fold((IVec3::MAX, IVec3::MIN), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
        Self {
            lo,
            size: hi - lo + IVec3::ONE,
        }
    }

    fn volume(&self) -> usize {
        (self.size.x as usize) * (self.size.y as usize) * (self.size.z as usize)
    }

    /// The voxel's number, or `None` outside the box.
    fn index(&self, p: IVec3) -> Option<usize> {
        let d = p - self.lo;
        if d.cmplt(IVec3::ZERO).any() || d.cmpge(self.size).any() {
            return None;
        }
        Some(
            ((d.y as usize * self.size.z as usize) + d.z as usize) * self.size.x as usize
                + d.x as usize,
        )
    }
}

impl<K> Default for ClusterSet<K> {
    fn default() -> Self {
        Self {
            cells: Vec::new(),
            edges: Vec::new(),
            loners: Vec::new(),
            ends: Vec::new(),
            alone: Vec::new(),
            scratch: Scratch::default(),
        }
    }
}

impl<K: Copy> ClusterSet<K> {
    /// The clusters of `choices`, replacing those of the last step.
    pub fn rebuild(&mut self, choices: &[CellChoice<K>]) {
        self.alone.clear();
        let Some(first) = choices.first() else {
            self.cells.clear();
            self.edges.clear();
            self.loners.clear();
            self.ends.clear();
            return;
        };
        let s = &mut self.scratch;
        // Pivots are distinct, so each marks one voxel of their box, and the
        // marks read in order are the pivot order.
        let bounds = PivotBox::around(choices.iter().map(|c| c.pivot));
        let volume = bounds.volume();
        let bit = |v: usize| (v / 64, 1u64 << (v % 64));
        s.wanted.clear();
        s.wanted.resize(volume.div_ceil(64), 0);
        for (target, _) in choices.iter().filter_map(|c| c.target) {
            if let Some((w, b)) = bounds.index(target).map(bit) {
                s.wanted[w] |= b;
            }
        }
        s.marks.clear();
        s.marks.resize(volume.div_ceil(64), 0);
        if s.cell_at.len() < volume {
            s.cell_at.resize(volume, NO_CELL);
        }
        for (i, c) in choices.iter().enumerate() {
            let v = bounds.index(c.pivot).expect("a pivot lies in their box");
            let (w, b) = bit(v);
            if c.target.is_none() && s.wanted[w] & b == 0 {
                self.alone.push((c.key, c.pivot));
                continue;
            }
            s.marks[w] |= b;
            s.cell_at[v] = i as u32;
        }
        s.order.clear();
        s.order.extend(marked(&s.marks).map(|v| s.cell_at[v]));
        s.rank.clear();
        s.rank.resize(choices.len(), 0);
        for (n, &i) in s.order.iter().enumerate() {
            s.rank[i as usize] = n as u32;
        }
        s.sets.reset(s.order.len());
        for (n, &i) in s.order.iter().enumerate() {
            if let Some((target, _)) = choices[i as usize].target {
                // A target outside the listed cells (a brick below, for a
                // vertical merge) joins nothing else this step.
                if let Some(v) = bounds.index(target)
                    && s.cell_at[v] != NO_CELL
                {
                    s.sets.union(n as u32, s.rank[s.cell_at[v] as usize]);
                }
            }
        }
        // Unmarked for the next step, which may box its pivots otherwise.
        for v in marked(&s.marks) {
            s.cell_at[v] = NO_CELL;
        }
        let count = s.sets.labels_into(&mut s.labels, &mut s.root_ids);
        // Count each cluster's cells, edges and loners, then place them in
        // pivot order at their cluster's place in the flat lists.
        self.ends.clear();
        self.ends.resize(count, [0; 3]);
        for (n, &i) in s.order.iter().enumerate() {
            let end = &mut self.ends[s.labels[n] as usize];
            end[0] += 1;
            end[if choices[i as usize].target.is_some() {
                1
            } else {
                2
            }] += 1;
        }
        s.fill.clear();
        let mut total = [0; 3];
        for end in &mut self.ends {
            s.fill.push(total);
            for (t, e) in total.iter_mut().zip(end.iter_mut()) {
                *t += *e;
                *e = *t;
            }
        }
        // Every slot is written below; the fillers only size the lists.
        self.cells.resize(total[0] as usize, first.key);
        self.edges
            .resize(total[1] as usize, (IVec3::ZERO, IVec3::ZERO));
        self.loners
            .resize(total[2] as usize, (first.key, IVec3::ZERO));
        for (n, &i) in s.order.iter().enumerate() {
            let c = &choices[i as usize];
            let fill = &mut s.fill[s.labels[n] as usize];
            self.cells[fill[0] as usize] = c.key;
            fill[0] += 1;
            match c.target {
                Some((_, voxel)) => {
                    self.edges[fill[1] as usize] = (c.pivot, voxel);
                    fill[1] += 1;
                }
                None => {
                    self.loners[fill[2] as usize] = (c.key, c.pivot);
                    fill[2] += 1;
                }
            }
        }
    }

    /// The clusters in pivot order, without the cells alone.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = Cluster<'_, K>> + '_ {
        (0..self.ends.len()).map(move |i| {
            let start = if i == 0 { [0; 3] } else { self.ends[i - 1] };
            let [c, e, l] = self.ends[i].map(|x| x as usize);
            let [cs, es, ls] = start.map(|x| x as usize);
            Cluster {
                cells: &self.cells[cs..c],
                edges: &self.edges[es..e],
                loners: &self.loners[ls..l],
            }
        })
    }

    /// The cells alone (clusters of one without edges), with their pivots.
    pub fn alone(&self) -> &[(K, IVec3)] {
        &self.alone
    }

    /// Every cell with the number of its cluster: the clusters in order,
    /// then each cell alone (what the viewer colours by).
    pub fn numbered(&self) -> impl Iterator<Item = (K, usize)> + '_ {
        let clustered = self
            .iter()
            .enumerate()
            .flat_map(|(i, c)| c.cells.iter().map(move |&k| (k, i)));
        let first_alone = self.ends.len();
        clustered.chain(
            self.alone
                .iter()
                .enumerate()
                .map(move |(i, &(k, _))| (k, first_alone + i)),
        )
    }

    /// The number of clusters, the cells alone included.
    pub fn len(&self) -> usize {
        self.ends.len() + self.alone.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The most cells in one cluster (0 when there are none).
    pub fn largest(&self) -> usize {
        let alone = usize::from(!self.alone.is_empty());
        self.iter()
            .map(|c| c.cells.len())
            .max()
            .unwrap_or(0)
            .max(alone)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marked_reads_set_bits_in_order_across_empty_words() {
        // Bits 0, 5 and 63 of the first word, none in the next two, 0 and 63
        // of the fourth: 192 + 0 and 192 + 63.
        let marks = [1 | 1 << 5 | 1 << 63, 0, 0, 1 | 1 << 63];
        let bits: Vec<usize> = marked(&marks).collect();
        assert_eq!(bits, vec![0, 5, 63, 192, 255]);
        assert_eq!(marked(&[0, 0]).next(), None);
        assert_eq!(marked(&[]).next(), None);
    }

    #[test]
    fn clusters_come_in_layer_then_z_then_x_order() {
        // Loners at every pair of a few coordinates, negative ones too, over
        // two layers, listed in a shuffled order: one cluster each, ordered
        // as the (y, z, x) tuples are.
        let values = [-40, -3, -1, 0, 1, 2, 63, 200];
        let mut pivots = Vec::new();
        for y in [-1, 0] {
            for &z in &values {
                for &x in &values {
                    pivots.push(IVec3::new(x, y, z));
                }
            }
        }
        let mut listed = pivots.clone();
        let n = listed.len();
        for i in 0..n {
            listed.swap(i, (i * 37 + 11) % n);
        }
        // Each wants the brick at its own pivot: a cluster of one with an
        // edge, so none is alone.
        let choices: Vec<CellChoice<IVec3>> = listed
            .iter()
            .map(|&p| CellChoice {
                key: p,
                pivot: p,
                target: Some((p, p)),
            })
            .collect();
        let mut set = ClusterSet::default();
        set.rebuild(&choices);
        let found: Vec<IVec3> = set.iter().map(|c| c.cells[0]).collect();
        pivots.sort_by_key(|p| (p.y, p.z, p.x));
        assert_eq!(found, pivots);
        assert!(set.alone().is_empty());
        // A wanted brick's pivot is found wherever it lies in the box, and a
        // target no listed cell's pivot is (a brick below) joins nothing.
        let wants = |key: IVec3, target: IVec3| CellChoice {
            key,
            pivot: key,
            target: Some((target, target)),
        };
        let (a, b, c) = (
            IVec3::new(200, 0, 63),
            IVec3::new(-40, -1, -40),
            IVec3::new(5, 0, 5),
        );
        set.rebuild(&[wants(a, b), wants(c, IVec3::new(5, -1, 5)), wants(b, a)]);
        let found: Vec<Vec<IVec3>> = set.iter().map(|c| c.cells.to_vec()).collect();
        assert_eq!(found, [vec![b, a], vec![c]]);
    }

    #[test]
    fn chains_and_loners_form_clusters() {
        let c = |key: u32, x: i32, target: Option<u32>| CellChoice {
            key,
            pivot: IVec3::new(x, 0, 0),
            target: target.map(|t| (IVec3::new(t as i32, 0, 0), IVec3::new(t as i32, 0, 0))),
        };
        // 0 → 1 ← 2, 3 alone, 4 → 5, listed out of pivot order.
        let mut set = ClusterSet::default();
        set.rebuild(&[
            c(5, 5, Some(4)),
            c(0, 0, Some(1)),
            c(1, 1, None),
            c(3, 3, None),
            c(2, 2, Some(1)),
            c(4, 4, Some(5)),
        ]);
        let found: Vec<Cluster<u32>> = set.iter().collect();
        assert_eq!(found.len(), 2);
        assert_eq!(found[0].cells, [0, 1, 2]);
        assert_eq!(
            found[0].edges,
            [
                (IVec3::new(0, 0, 0), IVec3::new(1, 0, 0)),
                (IVec3::new(2, 0, 0), IVec3::new(1, 0, 0))
            ]
        );
        // 1 wants nothing but is wanted: a loner of its cluster. 3 wants
        // nothing and nobody wants it: alone.
        assert_eq!(found[0].loners, [(1, IVec3::new(1, 0, 0))]);
        assert_eq!(found[1].cells, [4, 5]);
        assert_eq!(found[1].edges.len(), 2);
        assert!(found[1].loners.is_empty());
        assert_eq!(set.alone(), [(3, IVec3::new(3, 0, 0))]);
        assert_eq!((set.len(), set.largest()), (3, 3));
        let numbered: Vec<(u32, usize)> = set.numbered().collect();
        assert_eq!(numbered, [(0, 0), (1, 0), (2, 0), (4, 1), (5, 1), (3, 2)]);
        // A second step reuses the set: nothing of the first is left.
        set.rebuild(&[c(7, 1, None), c(8, 2, None)]);
        assert_eq!(set.iter().len(), 0);
        assert_eq!(
            set.alone(),
            [(7, IVec3::new(1, 0, 0)), (8, IVec3::new(2, 0, 0))]
        );
        assert_eq!((set.len(), set.largest()), (2, 1));
        set.rebuild(&[]);
        assert!(set.is_empty());
        assert_eq!(set.largest(), 0);
    }
}
