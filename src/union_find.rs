//! Disjoint sets with path halving and union by size.

#[derive(Debug, Clone, Default)]
pub struct UnionFind {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl UnionFind {
    pub fn new(n: usize) -> Self {
        Self {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }

    /// Makes `n` singletons again, keeping the allocation.
    pub fn reset(&mut self, n: usize) {
        self.parent.clear();
        self.parent.extend(0..n as u32);
        self.size.clear();
        self.size.resize(n, 1);
    }

    pub fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let grand = self.parent[self.parent[x as usize] as usize];
            self.parent[x as usize] = grand;
            x = grand;
        }
        x
    }

    /// Joins the sets of `a` and `b`; true when they were apart.
    pub fn union(&mut self, a: u32, b: u32) -> bool {
        let (mut ra, mut rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        if self.size[ra as usize] < self.size[rb as usize] {
            std::mem::swap(&mut ra, &mut rb);
        }
        self.parent[rb as usize] = ra;
        self.size[ra as usize] += self.size[rb as usize];
        true
    }

    /// A dense set id per element, numbered in order of first appearance.
    pub fn labels(&mut self) -> (Vec<u32>, usize) {
        let (mut labels, mut root_ids) = (Vec::new(), Vec::new());
        let count = self.labels_into(&mut labels, &mut root_ids);
        (labels, count)
    }

    /// [`labels`](Self::labels) into `labels`, with `root_ids` as scratch:
    /// both keep their allocations, for a caller that labels every step.
    /// Returns the number of sets.
    pub fn labels_into(&mut self, labels: &mut Vec<u32>, root_ids: &mut Vec<u32>) -> usize {
        let n = self.parent.len();
        root_ids.clear();
        root_ids.resize(n, u32::MAX);
        labels.clear();
        let mut next = 0;
        for x in 0..n as u32 {
            let r = self.find(x) as usize;
            if root_ids[r] == u32::MAX {
                root_ids[r] = next;
                next += 1;
            }
            labels.push(root_ids[r]);
        }
        next as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unions_and_labels() {
        let mut uf = UnionFind::new(6);
        assert!(uf.union(0, 3));
        assert!(uf.union(3, 5));
        assert!(!uf.union(5, 0));
        assert!(uf.union(1, 2));
        let (labels, n) = uf.labels();
        assert_eq!(n, 3);
        assert_eq!(labels, vec![0, 1, 1, 0, 2, 0]);
    }
}
