//! The library's one error type. Every variant names the thing that is wrong and, where it
//! helps, what to do about it, so the CLI can print it as a one-line message.

use std::path::PathBuf;

use crate::t;

/// What can go wrong while loading inputs or writing outputs.
#[derive(Debug)]
pub enum TutorError {
    /// A file could not be read. The message quotes the I/O error (it is not also `source()`,
    /// so an error chain shows it once).
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        cause: std::io::Error,
    },
    /// A file or folder could not be written.
    Write {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        cause: std::io::Error,
    },
    /// A model file is malformed; `line` is 1-based when known.
    Obj {
        /// The OBJ file.
        path: PathBuf,
        /// The offending line, if known.
        line: Option<usize>,
        /// What is wrong.
        what: String,
    },
    /// An image file could not be decoded.
    Image {
        /// The image file.
        path: PathBuf,
        /// What the decoder said.
        what: String,
    },
    /// A clip-space scene file is malformed.
    Scene {
        /// The JSON file.
        path: PathBuf,
        /// What is wrong, naming the triangle where there is one.
        what: String,
    },
    /// A lesson needs something the model does not have.
    Missing {
        /// The model file.
        path: PathBuf,
        /// What is missing ("texture coordinates (vt)", say).
        what: String,
        /// What to do.
        hint: String,
    },
    /// An input would need more memory than the budget of [`crate::budget`].
    Budget {
        /// The input and its size.
        what: String,
        /// The budget it exceeds.
        budget: String,
        /// What to do.
        advice: String,
    },
    /// An argument is out of range.
    Invalid(String),
}

impl std::fmt::Display for TutorError {
    /// The message in the chosen language ([`crate::i18n::current`]).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let text = match self {
            TutorError::Read { path, cause } => t!("error-read", path = path.display(), cause = cause),
            TutorError::Write { path, cause } => t!("error-write", path = path.display(), cause = cause),
            TutorError::Obj { path, line, what } => {
                let line = line.map(|l| format!(":{l}")).unwrap_or_default();
                t!("error-obj", path = path.display(), line = line, what = what)
            }
            TutorError::Image { path, what } => t!("error-image", path = path.display(), what = what),
            TutorError::Scene { path, what } => t!("error-scene", path = path.display(), what = what),
            TutorError::Missing { path, what, hint } => {
                t!("error-missing", path = path.display(), what = what, hint = hint)
            }
            TutorError::Budget { what, budget, advice } => {
                t!("error-budget", what = what, budget = budget, advice = advice)
            }
            TutorError::Invalid(text) => text.clone(),
        };
        f.write_str(&text)
    }
}

impl std::error::Error for TutorError {}

/// Shorthand for results with [`TutorError`].
pub type Result<T, E = TutorError> = std::result::Result<T, E>;
