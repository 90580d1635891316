//! Why a command failed. Every variant names the file or flag it is about
//! and ends with a `fix:` line; `run` prints it and exits with status 1.

use crate::atomic_write::WriteError;
use crate::bench::BenchError;
use crate::config::ConfigError;
use crate::instruct::booklet::BookletError;
use crate::prepare::PrepareError;
use crate::run_state::StageError;
use crate::stability::SolverFailed;
use crate::stability::ldraw_model::ModelError;
use crate::voxel::io::VoxelIoError;
use std::path::PathBuf;

/// A command's failure.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The config file, a palette or an inventory.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A command-line flag's value.
    #[error("{flag}: {problem}\n  fix: {fix}")]
    Flag {
        /// The flag, e.g. `--bricks`.
        flag: &'static str,
        /// What is wrong with its value.
        problem: String,
        /// What to pass instead.
        fix: String,
    },
    /// A file named on the command line: missing, or of the wrong type.
    #[error("{}: {problem}\n  fix: {fix}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        problem: String,
        /// What to do.
        fix: String,
    },
    /// An output file could not be written, or must not be.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The input could not be read or gave no voxels.
    #[error(transparent)]
    Prepare(#[from] PrepareError),
    /// A stage of the pipeline failed.
    #[error(transparent)]
    Run(StageError),
    /// `analyze`'s model could not be read.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The force solver gave no answer for `analyze`'s model.
    #[error("{}: {source}", path.display())]
    Solver {
        /// The model.
        path: PathBuf,
        /// The solver's failure.
        source: SolverFailed,
    },
    /// The instructions booklet could not be drawn.
    #[error("{}: {source}", path.display())]
    Booklet {
        /// The booklet's file.
        path: PathBuf,
        /// Why.
        source: BookletError,
    },
    /// A voxel model could not be encoded in the output's format.
    #[error(transparent)]
    VoxelFile(#[from] VoxelIoError),
    /// The benchmark suite stopped.
    #[error(transparent)]
    Bench(#[from] BenchError),
    /// The viewer stopped with an error it has already printed.
    #[error("the viewer failed")]
    Viewer,
}

impl CliError {
    /// A problem with a flag's value.
    pub(crate) fn flag(
        flag: &'static str,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self::Flag {
            flag,
            problem: problem.into(),
            fix: fix.into(),
        }
    }

    /// A problem with a file named on the command line.
    pub(crate) fn file(
        path: impl Into<PathBuf>,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self::File {
            path: path.into(),
            problem: problem.into(),
            fix: fix.into(),
        }
    }
}
