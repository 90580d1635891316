//! Bricks: the plain brick value, its colour and the colour each voxel must
//! keep, the ECS components that make a brick an entity, the voxel → brick
//! pointer matrix, plain layouts, and the 1x1 cells bricks start from and
//! split into.

mod color;
mod components;
mod cuboid;
mod grid_view;
mod layout;
mod occupancy;
mod split;
mod type_counts;
mod voxel_colors;
mod world_sync;

pub use color::BrickColor;
pub use components::{
    ActiveLayer, BestMerge, BrickBundle, BrickDims, BrickEnergy, GridPos, MergeFails, Placed,
};
pub use cuboid::{Axis, Brick};
pub use grid_view::{BrickGrid, BrickStore};
pub use layout::{Layout, LayoutIndex};
pub use occupancy::Occupancy;
pub use split::{split_pieces, start_cells};
pub use type_counts::{Shortfall, TypeCounts, name_colors};
pub use voxel_colors::VoxelColors;
pub use world_sync::{sync_world, world_layout};
