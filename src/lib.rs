//! Legolizer turns a triangle mesh or a voxel model into a LEGO sculpture a
//! person can build: voxelize, preprocess, paint, optimize the brick layout
//! with a cellular automaton, refine, connect it into one piece, check that
//! it stands (and repair it), and write building instructions.
//!
//! Each stage is a plain function over plain data; the ECS plugins schedule
//! them (see `docs/architecture.md`).

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod atomic_write;
pub mod automaton;
pub(crate) mod bench;
pub(crate) mod bounded_file;
pub mod brick;
pub(crate) mod cell_index;
pub mod cli;
pub(crate) mod color;
pub mod config;
pub mod connect;
pub mod connectivity;
pub(crate) mod convex_hull;
pub(crate) mod hidden_column;
pub mod input;
pub mod instruct;
pub mod layout_stats;
pub(crate) mod ldraw_format;
pub mod mesh;
pub mod paint;
pub mod pipeline;
pub(crate) mod prepare;
pub mod refine;
pub(crate) mod retile;
pub(crate) mod run_state;
pub mod stability;
pub(crate) mod stage_times;
pub(crate) mod union_find;
#[cfg(feature = "viewer")]
pub(crate) mod viewer;
pub mod voxel;

pub use pipeline::LegolizerPlugin;
