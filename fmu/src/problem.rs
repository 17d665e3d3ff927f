//! What an FMU call reports besides its result: a warning (the call did its work) or an error
//! (it did not), with the message the adapters pass to the importer's logger.

/// How bad a [`Problem`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The call did its work; the message says what the importer should know.
    Warning,
    /// The call did nothing, or the instance cannot go on.
    Error,
}

/// A warning or an error with a message that names the variable and the value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// Warning or error.
    pub severity: Severity,
    /// For the importer's logger.
    pub message: String,
}

impl Problem {
    /// An error.
    pub fn error(message: impl Into<String>) -> Self {
        Self { severity: Severity::Error, message: message.into() }
    }

    /// A warning.
    pub fn warning(message: impl Into<String>) -> Self {
        Self { severity: Severity::Warning, message: message.into() }
    }
}
