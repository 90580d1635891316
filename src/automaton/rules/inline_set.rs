//! A small set kept on the stack: the probe evaluates a few energies per
//! cell per time step, and a heap allocation for each neighbour list would
//! cost more than the energy itself.

/// A set of copyable items: the first `N` live on the stack, the rest spill
/// to the heap, so any size is correct and small ones cost no allocation.
pub struct InlineSet<T: Copy + PartialEq, const N: usize> {
    inline: [Option<T>; N],
    len: usize,
    spill: Vec<T>,
}

impl<T: Copy + PartialEq, const N: usize> InlineSet<T, N> {
    pub fn new() -> Self {
        Self {
            inline: [None; N],
            len: 0,
            spill: Vec::new(),
        }
    }

    /// Adds `item`; false when it was already there.
    pub fn insert(&mut self, item: T) -> bool {
        if self.contains(item) {
            return false;
        }
        if self.len < N {
            self.inline[self.len] = Some(item);
            self.len += 1;
        } else {
            self.spill.push(item);
        }
        true
    }

    pub fn contains(&self, item: T) -> bool {
        self.inline[..self.len].contains(&Some(item)) || self.spill.contains(&item)
    }

    pub fn len(&self) -> usize {
        self.len + self.spill.len()
    }
}

impl<T: Copy + PartialEq, const N: usize> Default for InlineSet<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_one_of_each_past_its_inline_size() {
        let mut set: InlineSet<u32, 2> = InlineSet::new();
        let fresh: Vec<bool> = [3, 1, 3, 4, 1, 5, 4].map(|x| set.insert(x)).to_vec();
        assert_eq!(fresh, [true, true, false, true, false, true, false]);
        assert_eq!(set.len(), 4);
        assert!(set.contains(5) && set.contains(3) && !set.contains(2));
    }
}
