//! Weak points: the bricks a sculpture hangs by. A brick whose removal
//! splits its component is an articulation point of the brick graph
//! (Hopcroft–Tarjan, iteratively so that tall models cannot overflow the
//! stack).

use crate::brick::{Brick, BrickGrid, Layout, LayoutIndex};
use bevy::platform::collections::HashMap;

/// The articulation bricks of `layout`, in layout order.
pub fn weak_points(layout: &Layout) -> Vec<Brick> {
    // Keys of a fresh index follow the layout's order.
    weak_points_in(&layout.index())
}

/// The articulation bricks of an index, in key order.
pub fn weak_points_in(index: &LayoutIndex) -> Vec<Brick> {
    let keys: Vec<u32> = index.keys().collect();
    let dense: HashMap<u32, usize> = keys.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    let adjacency: Vec<Vec<usize>> = keys
        .iter()
        .map(|&k| {
            index
                .vertical_neighbours(&index.brick(k))
                .into_iter()
                .map(|n| dense[&n])
                .collect()
        })
        .collect();
    cut_vertices(&adjacency)
        .into_iter()
        .map(|i| index.brick(keys[i]))
        .collect()
}

/// The cut vertices of a graph, in order.
fn cut_vertices(adjacency: &[Vec<usize>]) -> Vec<usize> {
    let n = adjacency.len();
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
            if let Some(&w) = adjacency[v].get(*next) {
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
