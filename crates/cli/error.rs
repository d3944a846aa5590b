//! The command line's errors and the exit codes they map to.

use std::fmt;

/// Why a command failed; the variant decides the exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input or usage: a file, a value or an argument the user gave (exit 2).
    Input(String),
    /// A failure of mien itself or of the machine (exit 1).
    Internal(String),
}

impl CliError {
    /// A bad-input error with `message`.
    pub fn input(message: impl fmt::Display) -> CliError {
        CliError::Input(message.to_string())
    }

    /// An internal error with `message`.
    pub fn internal(message: impl fmt::Display) -> CliError {
        CliError::Internal(message.to_string())
    }

    /// The process exit code: 2 for bad input, 1 for internal failures.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Input(_) => 2,
            CliError::Internal(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(message) | CliError::Internal(message) => f.write_str(message),
        }
    }
}
