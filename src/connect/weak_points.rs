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
///
/// The reinforcing pass counts them after every tiling it weighs, so the
/// graph is built without hashing or a list per brick: keys map to dense
/// numbers through a table, and the neighbours lie in one flat list.
pub fn weak_points_in(index: &LayoutIndex) -> Vec<Brick> {
    let keys: Vec<u32> = index.keys().collect();
    let mut dense = vec![u32::MAX; index.key_bound()];
    for (i, &k) in keys.iter().enumerate() {
        dense[k as usize] = i as u32;
    }
    let mut graph = Graph {
        starts: Vec::with_capacity(keys.len() + 1),
        neighbours: Vec::with_capacity(keys.len() * 4),
    };
    for &k in &keys {
        let first = graph.neighbours.len();
        graph.starts.push(first);
        index.vertical_neighbours_into(&index.brick(k), &mut graph.neighbours);
        for n in &mut graph.neighbours[first..] {
            *n = dense[*n as usize];
        }
    }
    graph.starts.push(graph.neighbours.len());
    cut_vertices(&graph)
        .into_iter()
        .map(|i| index.brick(keys[i]))
        .collect()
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

/// The cut vertices of a graph, in order.
fn cut_vertices(graph: &Graph) -> Vec<usize> {
    let n = graph.len();
    let mut order = vec![usize::MAX; n];
    let mut low = vec![0usize; n];
    let mut is_cut = vec![false; n];
    let mut time = 0;
    for root in 0..n {
        if order[root] != usize::MAX {
            continue;
        }
        order[root] = time;
        low[root] = time;
        time += 1;
        let mut root_children = 0;
        // (node, parent, next neighbour index)
        let mut stack = vec![(root, usize::MAX, 0usize)];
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
    (0..n).filter(|&i| is_cut[i]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::UVec3;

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
