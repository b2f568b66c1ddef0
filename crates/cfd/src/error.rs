//! What can go wrong, each variant naming the field or the step.

use std::path::PathBuf;

/// Errors of the CFD crate.
#[derive(Debug, thiserror::Error)]
pub enum CfdError {
    /// A value outside what is allowed.
    #[error("{field} = {value}: {allowed}")]
    Invalid {
        /// The field (flag or manifest key).
        field: String,
        /// The value given.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A surface unfit for meshing.
    #[error("surface {path}: {what}")]
    Surface {
        /// The file.
        path: String,
        /// What is wrong with it.
        what: String,
    },
    /// A template and its values disagree (a bug, reported rather than hidden).
    #[error("template {template}: {what}")]
    Template {
        /// The template's name.
        template: String,
        /// What is wrong.
        what: String,
    },
    /// File trouble.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// OpenFOAM is not installed (or not found).
    #[error("OpenFOAM not found: {0} (Debian: apt-get install openfoam)")]
    NoOpenFoam(String),
    /// An OpenFOAM step failed.
    #[error("{step} failed (log {log}): {fatal}")]
    Step {
        /// The application.
        step: String,
        /// Its log.
        log: PathBuf,
        /// OpenFOAM's own FATAL line, or the exit status.
        fatal: String,
    },
    /// Output that could not be parsed.
    #[error("{path}: {what}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// What was wrong.
        what: String,
    },
    /// A manifest that cannot be read.
    #[error("manifest {path}: {what}")]
    Manifest {
        /// The file.
        path: PathBuf,
        /// What was wrong (names the key).
        what: String,
    },
}

impl CfdError {
    /// An I/O error at `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        CfdError::Io {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn invalid(field: &str, value: impl ToString, allowed: &str) -> Self {
        CfdError::Invalid {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}
