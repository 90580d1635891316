//! Why the benchmark suite stopped: each names the model or file it was
//! working on.

use crate::atomic_write::WriteError;
use crate::config::ConfigError;
use crate::input::InputError;
use crate::instruct::booklet::BookletError;
use crate::mesh::MeshError;
use crate::prepare::PrepareError;
use crate::run_state::StageError;
use crate::stability::SolverFailed;
use std::path::PathBuf;

/// A benchmark that could not run, or a layout that broke an invariant the
/// suite checks on every run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// The seed's inventory or another config file the suite reads.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A model's pipeline failed.
    #[error("{}: {source}", model.display())]
    Run {
        /// The model.
        model: PathBuf,
        /// The failing stage's error.
        source: StageError,
    },
    /// A finished layout does not cover its voxels exactly with library
    /// sizes: a bug, never a measurement.
    #[error("{}: {problem}", model.display())]
    Cover {
        /// The model.
        model: PathBuf,
        /// What is wrong with the layout.
        problem: String,
    },
    /// A model's instructions booklet could not be drawn.
    #[error("{}: {source}", model.display())]
    Booklet {
        /// The model.
        model: PathBuf,
        /// Why.
        source: BookletError,
    },
    /// The force solver gave no answer for a model's layout.
    #[error("{}: {source}", model.display())]
    Solver {
        /// The model.
        model: PathBuf,
        /// The solver's failure.
        source: SolverFailed,
    },
    /// A model could not be loaded.
    #[error(transparent)]
    Input(#[from] InputError),
    /// A model could not be voxelized.
    #[error(transparent)]
    Prepare(#[from] PrepareError),
    /// The formats table's source mesh could not be read.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// A scratch file of the formats table.
    #[error("{}: {source}", path.display())]
    Scratch {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The report or the plot could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The scaling plot could not be drawn.
    #[error("the scaling plot could not be drawn: {0}")]
    Plot(String),
}

impl BenchError {
    /// A scratch-file failure at `path`.
    pub(crate) fn scratch(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Scratch { path, source }
    }
}
