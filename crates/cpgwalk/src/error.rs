//! Errors of reading and validating a scenario.

use thiserror::Error;

/// Why a scenario was rejected. Every variant names the offending key; `line` is the 1-based
/// line in the TOML text when the scenario came from text.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ScenarioError {
    /// The text is not valid TOML, has an unknown key, a wrong type or a missing key.
    #[error("{}{}{message}", line_prefix(*line), key_prefix(key))]
    Parse {
        /// Line of the problem.
        line: Option<usize>,
        /// The key, when it could be found.
        key: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A value is out of range, non-finite, dangling, duplicated or inconsistent.
    #[error("{}`{key}` = {value}: {allowed}", line_prefix(*line))]
    Invalid {
        /// Dotted path of the key, e.g. `oscillator[1].T1`.
        key: String,
        /// The offending value as written.
        value: String,
        /// What is allowed.
        allowed: String,
        /// Line of the key.
        line: Option<usize>,
    },
}

impl ScenarioError {
    /// The offending key, if known.
    pub fn key(&self) -> Option<&str> {
        match self {
            ScenarioError::Parse { key, .. } => key.as_deref(),
            ScenarioError::Invalid { key, .. } => Some(key),
        }
    }

    /// The line, if known.
    pub fn line(&self) -> Option<usize> {
        match self {
            ScenarioError::Parse { line, .. } | ScenarioError::Invalid { line, .. } => *line,
        }
    }

    pub(crate) fn invalid(key: impl Into<String>, value: impl std::fmt::Display, allowed: impl Into<String>) -> Self {
        ScenarioError::Invalid { key: key.into(), value: value.to_string(), allowed: allowed.into(), line: None }
    }
}

fn line_prefix(line: Option<usize>) -> String {
    line.map(|l| format!("line {l}: ")).unwrap_or_default()
}

fn key_prefix(key: &Option<String>) -> String {
    key.as_ref().map(|k| format!("`{k}`: ")).unwrap_or_default()
}
