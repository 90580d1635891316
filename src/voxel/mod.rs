//! Voxelization and voxel preprocessing (the seed's sections 3.2 and 3.3).
//!
//! Every stage is a plain function from grids to grids; `stages` chains them
//! the way the pipeline does and keeps each intermediate grid, so the CLI can
//! write any of them and the viewer can compare them.

pub mod box_sat;
pub mod budget;
mod cavities;
mod collar;
pub mod components;
pub mod fidelity;
pub mod grid;
pub mod hollow;
pub mod io;
pub mod isolated;
pub mod lost_features;
mod plate_layers;
mod plinth;
pub mod ray_parity;
pub mod repair;
pub mod solidify;
mod stages;

pub use grid::{GridError, GridSpec, VoxelGrid};
pub use plate_layers::{fill_hidden_triples, level_feet};
pub use plinth::{PLINTH_BRICKS, Plinth, lay_plinth};
pub use stages::{Preprocessed, Voxelized, ground, preprocess, repair_voxel_input, voxelize_mesh};
