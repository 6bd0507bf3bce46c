//! Why a scenario is refused: a value that breaks a rule ([`FieldError`], named by its key) and
//! the refusal of a file or text ([`ScenarioError`], with the file's name and the key's line).

use super::limits::MAX_SCENARIO_BYTES;
use std::fmt;

/// A value that breaks a rule, before any file line is attached.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldError {
    /// Dotted path of the key, e.g. `scheme.steps[1].rate_deg_s`.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

/// Why a scenario was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {reason}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The file is larger than [`MAX_SCENARIO_BYTES`].
    #[error("{source_name}: {bytes} bytes is too large for a scenario (at most {MAX_SCENARIO_BYTES} bytes)")]
    TooLarge {
        /// File name or other label.
        source_name: String,
        /// Its size (or a lower bound of it), bytes.
        bytes: u64,
    },
    /// The file is not UTF-8 text.
    #[error("{source_name}: not a text file (invalid UTF-8 at byte {byte})")]
    NotText {
        /// File name or other label.
        source_name: String,
        /// Offset of the first bad byte.
        byte: usize,
    },
    /// TOML syntax error, unknown key or wrong type.
    #[error("{source_name}:{line}: {key}{message}")]
    Parse {
        /// File name or other label.
        source_name: String,
        /// 1-based line, 0 if unknown.
        line: usize,
        /// The key path followed by ": ", or empty when the error is not at a key.
        key: String,
        /// The parser's message.
        message: String,
    },
    /// A value out of range, not finite, or inconsistent.
    #[error("{source_name}:{line}: {field}")]
    Invalid {
        /// File name or other label.
        source_name: String,
        /// 1-based line of the key, 0 if it is not in the file.
        line: usize,
        /// The key and what is wrong with it.
        field: FieldError,
    },
}
