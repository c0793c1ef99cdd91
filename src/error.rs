//! The library's one error type. Every variant names the thing that is wrong and, where it
//! helps, what to do about it, so the CLI can print it as a one-line message.

use std::path::PathBuf;

/// What can go wrong while loading inputs or writing outputs.
#[derive(Debug, thiserror::Error)]
pub enum TutorError {
    /// A file could not be read. The message quotes the I/O error (it is not also `source()`,
    /// so an error chain shows it once).
    #[error("cannot read {path}: {cause}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        cause: std::io::Error,
    },
    /// A file or folder could not be written.
    #[error("cannot write {path}: {cause} (check that the folder exists and can be written, or choose another with --out)")]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        cause: std::io::Error,
    },
    /// A model file is malformed; `line` is 1-based when known.
    #[error("{path}{}: {what}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Obj {
        /// The OBJ file.
        path: PathBuf,
        /// The offending line, if known.
        line: Option<usize>,
        /// What is wrong.
        what: String,
    },
    /// An image file could not be decoded.
    #[error("{path} is not a readable image: {what}")]
    Image {
        /// The image file.
        path: PathBuf,
        /// What the decoder said.
        what: String,
    },
    /// A clip-space scene file is malformed.
    #[error("{path}: {what}")]
    Scene {
        /// The JSON file.
        path: PathBuf,
        /// What is wrong, naming the triangle where there is one.
        what: String,
    },
    /// A lesson needs something the model does not have.
    #[error("{path} has no {what}; {hint}")]
    Missing {
        /// The model file.
        path: PathBuf,
        /// What is missing ("texture coordinates (vt)", say).
        what: String,
        /// What to do.
        hint: String,
    },
    /// An input would need more memory than the budget of [`crate::budget`].
    #[error("{what} is over the memory budget of {budget}; {advice}")]
    Budget {
        /// The input and its size.
        what: String,
        /// The budget it exceeds.
        budget: String,
        /// What to do.
        advice: String,
    },
    /// An argument is out of range.
    #[error("{0}")]
    Invalid(String),
}

/// Shorthand for results with [`TutorError`].
pub type Result<T, E = TutorError> = std::result::Result<T, E>;
