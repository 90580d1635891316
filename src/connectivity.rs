//! Brick connectivity (the seed's Definition 2, BRICK_CONN_COMP): a brick
//! connects to every brick covering a cell directly above or below it.

use crate::brick::{BrickGrid, Layout};
use crate::union_find::UnionFind;
use serde::Serialize;

/// The connected components of a layout.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct BrickComponents {
    /// Per brick (in layout order): its component, 0 being the largest.
    pub component_of: Vec<u32>,
    /// Bricks per component, largest first.
    pub sizes: Vec<usize>,
}

impl BrickComponents {
    /// How many pieces.
    pub fn count(&self) -> usize {
        self.sizes.len()
    }

    /// The layout indices of the bricks of component `c`.
    pub fn bricks_of(&self, c: u32) -> impl Iterator<Item = usize> + '_ {
        self.component_of
            .iter()
            .enumerate()
            .filter(move |(_, k)| **k == c)
            .map(|(i, _)| i)
    }
}

/// The pieces of `layout`: bricks joined through layers above and below.
pub fn brick_components(layout: &Layout) -> BrickComponents {
    let index = layout.index();
    let mut uf = UnionFind::new(layout.bricks.len());
    // Keys of a fresh index are the layout positions.
    for (i, b) in layout.bricks.iter().enumerate() {
        for c in b.footprint_at(b.end().y) {
            if let Some(k) = index.key_at(c) {
                uf.union(i as u32, k);
            }
        }
    }
    let (labels, n) = uf.labels();
    let mut sizes = vec![0usize; n];
    for &l in &labels {
        sizes[l as usize] += 1;
    }
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by_key(|&c| (std::cmp::Reverse(sizes[c as usize]), c));
    let mut rank = vec![0u32; n];
    for (r, &c) in order.iter().enumerate() {
        rank[c as usize] = r as u32;
    }
    BrickComponents {
        component_of: labels.iter().map(|&l| rank[l as usize]).collect(),
        sizes: order.iter().map(|&c| sizes[c as usize]).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::Brick;
    use glam::UVec3;

    #[test]
    fn only_vertical_contact_connects() {
        let layout = Layout {
            dims: UVec3::new(6, 3, 2),
            bricks: vec![
                Brick::wildcard([0, 0, 0], [2, 1, 1]), // 0: bottom left
                Brick::wildcard([2, 0, 0], [2, 1, 1]), // 1: beside it: not connected by itself
                Brick::wildcard([1, 1, 0], [2, 1, 1]), // 2: bridges 0 and 1 from above
                Brick::wildcard([5, 0, 0], [1, 1, 1]), // 3: alone
                Brick::wildcard([5, 2, 1], [1, 1, 1]), // 4: above 3 but a layer apart
            ],
        };
        let c = brick_components(&layout);
        assert_eq!(c.sizes, vec![3, 1, 1]);
        assert_eq!(c.component_of[0], 0);
        assert_eq!(c.component_of[1], 0);
        assert_eq!(c.component_of[2], 0);
        assert_ne!(c.component_of[3], c.component_of[4]);
        assert_eq!(c.bricks_of(0).collect::<Vec<_>>(), vec![0, 1, 2]);
    }
}
