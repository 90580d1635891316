//! Weak points: the bricks a sculpture hangs by. A brick whose removal
//! splits its component is an articulation point of the brick graph
//! (Hopcroft–Tarjan, iteratively so that tall models cannot overflow the
//! stack).

use crate::brick::{Brick, BrickGrid, Layout, LayoutIndex};

/// The articulation bricks of `layout`, in layout order.
pub fn weak_points(layout: &Layout) -> Vec<Brick> {
    // Keys of a fresh index follow the layout's order.
    weak_points_in(&layout.index())
}

/// The articulation bricks of an index, in key order.
pub fn weak_points_in(index: &LayoutIndex) -> Vec<Brick> {
    BrickGraph::of(index).weak_points_and_pieces(index).0
}

/// The brick graph of an index at one moment, kept so that the graph of
/// the index after a re-tiling costs a look at the bricks it changed only:
/// the reinforcing pass weighs a few dozen tilings, and finding every
/// brick's neighbours again cost most of counting the weak points.
pub(crate) struct BrickGraph {
    /// One past the largest key when the graph was taken: keys are never
    /// handed out twice, so a key from here on is a brick added since.
    bound: usize,
    /// Where each key's neighbours start in `neighbours` (empty for keys
    /// removed before), and the end.
    starts: Vec<usize>,
    neighbours: Vec<u32>,
}

impl BrickGraph {
    /// The graph of `index` as it is.
    pub(crate) fn of(index: &LayoutIndex) -> Self {
        let bound = index.key_bound();
        let mut starts = Vec::with_capacity(bound + 1);
        let mut neighbours = Vec::with_capacity(bound * 4);
        let mut live = index.keys().peekable();
        for k in 0..bound as u32 {
            starts.push(neighbours.len());
            if live.next_if_eq(&k).is_some() {
                index.vertical_neighbours_into(&index.brick(k), &mut neighbours);
            }
        }
        starts.push(neighbours.len());
        Self {
            bound,
            starts,
            neighbours,
        }
    }

    /// The graph of `index` now, which is the index this graph was taken of
    /// with bricks removed and added since, over its live bricks in key
    /// order; and those keys. The graph is built without hashing or a list
    /// per brick: keys map to dense numbers through a table, and the
    /// neighbours lie in one flat list.
    fn now(&self, index: &LayoutIndex) -> (Graph, Vec<u32>) {
        let keys: Vec<u32> = index.keys().collect();
        let mut dense = vec![u32::MAX; index.key_bound()];
        for (i, &k) in keys.iter().enumerate() {
            dense[k as usize] = i as u32;
        }
        // The bricks added since: their neighbours afresh, and each as a
        // neighbour of the older bricks it touches, by older key.
        let added = &keys[keys.partition_point(|&k| (k as usize) < self.bound)..];
        let mut fresh = Vec::new();
        let mut fresh_starts = Vec::with_capacity(added.len() + 1);
        let mut back: Vec<(u32, u32)> = Vec::new();
        for &k in added {
            let first = fresh.len();
            fresh_starts.push(first);
            index.vertical_neighbours_into(&index.brick(k), &mut fresh);
            back.extend(
                fresh[first..]
                    .iter()
                    .filter(|&&n| (n as usize) < self.bound)
                    .map(|&n| (n, k)),
            );
        }
        fresh_starts.push(fresh.len());
        back.sort_unstable();
        let mut graph = Graph {
            starts: Vec::with_capacity(keys.len() + 1),
            neighbours: Vec::with_capacity(self.neighbours.len() + 2 * back.len()),
        };
        let mut back = back.into_iter().peekable();
        for (i, &k) in keys.iter().enumerate() {
            graph.starts.push(graph.neighbours.len());
            let own = match (k as usize).checked_sub(self.bound) {
                None => &self.neighbours[self.starts[k as usize]..self.starts[k as usize + 1]],
                Some(_) => {
                    let a = i - (keys.len() - added.len());
                    &fresh[fresh_starts[a]..fresh_starts[a + 1]]
                }
            };
            // A neighbour removed since has no number.
            graph.neighbours.extend(
                own.iter()
                    .map(|&n| dense[n as usize])
                    .filter(|&d| d != u32::MAX),
            );
            while let Some((_, added)) = back.next_if(|&(older, _)| older == k) {
                graph.neighbours.push(dense[added as usize]);
            }
        }
        graph.starts.push(graph.neighbours.len());
        (graph, keys)
    }

    /// The weak points of `index` now, in key order, and its number of
    /// pieces.
    pub(crate) fn weak_points_and_pieces(&self, index: &LayoutIndex) -> (Vec<Brick>, usize) {
        let (graph, keys) = self.now(index);
        let found = cut_vertices(&graph);
        let weak = found.cut.into_iter().map(|i| index.brick(keys[i]));
        (weak.collect(), found.pieces)
    }
}

/// An undirected graph as one list of neighbours, node by node.
struct Graph {
    /// Where each node's neighbours start in `neighbours`, and the end.
    starts: Vec<usize>,
    neighbours: Vec<u32>,
}

impl Graph {
    fn len(&self) -> usize {
        self.starts.len() - 1
    }

    fn neighbours(&self, v: usize) -> &[u32] {
        &self.neighbours[self.starts[v]..self.starts[v + 1]]
    }
}

/// What one depth-first search of a graph finds.
struct CutVertices {
    /// The cut vertices, in order.
    cut: Vec<usize>,
    /// The connected components: one search tree each.
    pieces: usize,
}

/// The cut vertices of a graph, and its number of pieces.
fn cut_vertices(graph: &Graph) -> CutVertices {
    let n = graph.len();
    let mut order = vec![usize::MAX; n];
    let mut low = vec![0usize; n];
    let mut is_cut = vec![false; n];
    let mut time = 0;
    let mut pieces = 0;
    // (node, parent, next neighbour index)
    let mut stack = Vec::new();
    for root in 0..n {
        if order[root] != usize::MAX {
            continue;
        }
        pieces += 1;
        order[root] = time;
        low[root] = time;
        time += 1;
        let mut root_children = 0;
        stack.push((root, usize::MAX, 0usize));
        while let Some(&mut (v, parent, ref mut next)) = stack.last_mut() {
            if let Some(&w) = graph.neighbours(v).get(*next) {
                let w = w as usize;
                *next += 1;
                if order[w] == usize::MAX {
                    order[w] = time;
                    low[w] = time;
                    time += 1;
                    if v == root {
                        root_children += 1;
                    }
                    stack.push((w, v, 0));
                } else if w != parent {
                    low[v] = low[v].min(order[w]);
                }
            } else {
                stack.pop();
                if let Some(&(u, _, _)) = stack.last() {
                    low[u] = low[u].min(low[v]);
                    if u != root && low[v] >= order[u] {
                        is_cut[u] = true;
                    }
                }
            }
        }
        is_cut[root] = root_children > 1;
    }
    CutVertices {
        cut: (0..n).filter(|&i| is_cut[i]).collect(),
        pieces,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

    #[test]
    fn the_kept_graph_counts_what_a_fresh_one_does_after_bricks_change() {
        use crate::connect::relayout::labels;
        use rand::rngs::Xoshiro256PlusPlus;
        use rand::{RngExt, SeedableRng};
        for seed in 0..60 {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
            // Random voxels of a small grid, paired into 2x1 bricks along x
            // where two lie side by side.
            let dims = UVec3::new(6, 4, 5);
            let mut bricks = Vec::new();
            for y in 0..4 {
                for z in 0..5 {
                    let mut x = 0;
                    while x < 6 {
                        if rng.random_bool(0.35) {
                            x += 1;
                            continue;
                        }
                        let w = if x < 5 && rng.random_bool(0.5) { 2 } else { 1 };
                        bricks.push(Brick::wildcard([x, y, z], [w, 1, 1]));
                        x += w as i32;
                    }
                }
            }
            let mut index = Layout { dims, bricks }.index();
            let graph = BrickGraph::of(&index);
            // Take a few bricks out; put some of their voxels back as 1x1s.
            for _ in 0..rng.random_range(0..6) {
                let keys: Vec<u32> = index.keys().collect();
                if keys.is_empty() {
                    break;
                }
                let gone = index.remove(keys[rng.random_range(0..keys.len())]);
                for c in gone.cells().filter(|_| rng.random_bool(0.6)) {
                    index.insert(Brick::wildcard(c.to_array(), [1, 1, 1]));
                }
            }
            let (weak, pieces) = graph.weak_points_and_pieces(&index);
            let fresh = BrickGraph::of(&index).weak_points_and_pieces(&index).0;
            assert_eq!((weak, pieces), (fresh, labels(&index).1), "seed {seed}");
        }
    }

    #[test]
    fn a_column_hangs_by_its_middle_bricks_and_a_ring_by_none() {
        let column = Layout {
            dims: UVec3::new(1, 4, 1),
            bricks: (0..4)
                .map(|y| Brick::wildcard([0, y, 0], [1, 1, 1]))
                .collect(),
        };
        let cut: Vec<i32> = weak_points(&column).iter().map(|b| b.pos.y).collect();
        assert_eq!(cut, vec![1, 2]);
        // Two 1x2 on the bottom bridged twice above: every brick has a
        // second path.
        let ring = Layout {
            dims: UVec3::new(4, 2, 2),
            bricks: vec![
                Brick::wildcard([0, 0, 0], [2, 1, 2]),
                Brick::wildcard([2, 0, 0], [2, 1, 2]),
                Brick::wildcard([1, 1, 0], [2, 1, 1]),
                Brick::wildcard([1, 1, 1], [2, 1, 1]),
            ],
        };
        assert!(weak_points(&ring).is_empty());
    }
}
