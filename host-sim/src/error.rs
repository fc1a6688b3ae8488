//! Error type of the host simulator.

use thiserror::Error;

/// Errors of the host simulator. Each names the input key or the context (bearing, time,
/// speed) so the CLI can print one clear line.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimError {
    /// A configuration value is invalid. `key` is the dotted key path, `reason` says what is
    /// wrong and gives the unit.
    #[error("invalid input `{key}`: {reason}")]
    Config {
        /// Dotted key path in the case file, e.g. `geometry.clearance`.
        key: String,
        /// What is wrong, with the expected unit.
        reason: String,
    },
    /// The case file could not be read or parsed.
    #[error("cannot read case file {path}: {reason}")]
    Parse {
        /// Path of the file.
        path: String,
        /// Parser message (names the offending key and line).
        reason: String,
    },
    /// A film solve failed.
    #[error("film solve failed ({context}): {source}")]
    Film {
        /// Which film and at which state.
        context: String,
        /// Kernel error.
        #[source]
        source: whirl_kernel::SolveError,
    },
    /// A numerical procedure of the host failed (eigen-solution, equilibrium).
    #[error("{0}")]
    Numerics(String),
    /// The run-up's step size fell below its floor: the motion cannot be integrated on.
    #[error(
        "step size collapsed below 1e-10 s (to {step:.1e} s) at t = {time:.6} s ({speed_rpm:.0} rpm); last rejection: {reason}"
    )]
    StepTooSmall {
        /// Time of the last accepted step, s.
        time: f64,
        /// Speed there, rev/min.
        speed_rpm: f64,
        /// The step size that was left, s.
        step: f64,
        /// Why the last steps were rejected (a film failure, the corrector, the local error).
        reason: String,
    },
    /// A run-up's checkpoint cannot be used (another case or build, a corrupt or truncated
    /// file): the message says which file and why.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// A run-up stopped on SIGINT or SIGTERM after finishing its step and writing its
    /// checkpoint.
    #[error(
        "interrupted at t = {time:.6} s ({speed_rpm:.0} rpm); checkpoint and recording written; resume with `whirl runup --resume {dir}`"
    )]
    Interrupted {
        /// Time of the last accepted step, s.
        time: f64,
        /// Speed there, rev/min.
        speed_rpm: f64,
        /// The run folder.
        dir: String,
    },
    /// A data file (e.g. a run's `timeseries.csv` or `run.json`) is missing, malformed or
    /// lacks a column that is needed. `reason` names the line or column; regenerate or fix
    /// the file.
    #[error("bad data in {path}: {reason}")]
    Data {
        /// Path of the file.
        path: String,
        /// What is wrong (line, column, value).
        reason: String,
    },
    /// Writing an output file (or the JSON on stdout) failed.
    #[error("cannot write {path}: {reason}")]
    Output {
        /// Path of the file.
        path: String,
        /// OS message.
        reason: String,
    },
}

impl SimError {
    /// Shorthand for a [`SimError::Output`]: writing `path` failed with `reason`.
    pub fn output(path: impl std::fmt::Display, reason: impl std::fmt::Display) -> Self {
        Self::Output {
            path: path.to_string(),
            reason: reason.to_string(),
        }
    }

    /// Shorthand for a [`SimError::Config`].
    pub fn config(key: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Config {
            key: key.into(),
            reason: reason.into(),
        }
    }
}
