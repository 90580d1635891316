//! The RON configuration of the whole pipeline and the brick library it names.
//!
//! Everything a researcher may want to tweak lives here, so that a run is
//! fully described by one config file, one library file and a seed.

mod error;
mod inventory;
mod library;
mod load;
mod physics;
mod schema;
mod validate;
#[cfg(feature = "viewer")]
pub(crate) use load::parse_pipeline;
pub(crate) use validate::resolution_problem;

pub use error::ConfigError;
pub use inventory::load_inventory;
pub use library::{BrickLibrary, BrickType, BrickTypeId, LibraryEntry, LibraryFile, Owned, Stock};
#[cfg(test)]
pub(crate) use load::parse_library;
pub use load::{DEFAULT_CONFIG_NAME, Settings};
pub use physics::{PartMass, Physics, PlatePart};
pub use schema::{
    Base, ColorConfig, ColorSource, ConnectConfig, EnergyWeights, GridConfig, InstructConfig,
    Isolated, LConflictFill, OptimizerConfig, PipelineConfig, PreprocessConfig, RefineConfig,
    ShellThickness, StabilityConfig, Support, UpAxis, Vertical, VoxelAspect, VoxelMethod,
    VoxelizeConfig,
};
