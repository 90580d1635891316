//! Refinement 1: a brick that is a component on its own hangs free; split
//! it and its horizontal neighbours back to 1x1 so the re-merge can tie it
//! in (the seed's first post-optimization procedure).

use crate::brick::{BrickGrid, BrickStore, LayoutIndex, VoxelColors, split_pieces};
use crate::config::BrickLibrary;
use crate::connectivity::brick_components;

/// Returns how many bricks were split; the pieces take their voxels'
/// colours.
pub fn split_hanging(
    index: &mut LayoutIndex,
    colors: &VoxelColors,
    library: &BrickLibrary,
) -> usize {
    let layout = index.layout();
    let components = brick_components(&layout);
    if components.count() <= 1 {
        return 0;
    }
    let mut to_split = Vec::new();
    for (c, &size) in components.sizes.iter().enumerate() {
        if size != 1 {
            continue;
        }
        for i in components.bricks_of(c as u32) {
            let brick = layout.bricks[i];
            let key = index.key_at(brick.pos).expect("layout brick is indexed");
            to_split.push(key);
            to_split.extend(index.horizontal_neighbours(&brick));
        }
    }
    to_split.sort_unstable();
    to_split.dedup();
    let mut split = 0;
    for key in to_split {
        let brick = index.brick(key);
        if split_pieces(&brick, library, colors).len() > 1 {
            index.split(key, colors, library);
            split += 1;
        }
    }
    split
}
