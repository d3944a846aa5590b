//! The one error every text-file reader returns: which file, where in it, and why.

use crate::quote::escape_control;

/// A fault in a text file, printed on one line as `file:line:column: message`.
///
/// Every reader of mien's RON files (rule sets, mixing rules, rig maps, viseme
/// maps, coarticulation and audio parameters) returns this, so every file error
/// reads the same. [`LocatedError::new`] escapes control characters in the name
/// and the message, so the printed error is always one line of plain text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{source_name}:{line}:{column}: {message}")]
pub struct LocatedError {
    /// The file's name as the caller gave it, control characters escaped.
    pub source_name: String,
    /// The 1-based line of the fault.
    pub line: usize,
    /// The 1-based column of the fault.
    pub column: usize,
    /// What was expected and what was found, control characters escaped.
    pub message: String,
}

impl LocatedError {
    /// The error at `line`:`column` of `source_name`, saying `message`.
    pub fn new(source_name: &str, line: usize, column: usize, message: &str) -> LocatedError {
        LocatedError {
            source_name: escape_control(source_name),
            line,
            column,
            message: escape_control(message),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_file_line_column_message_on_one_line() {
        let e = LocatedError::new("a\nb.ron", 3, 7, "bad \u{1b}[31m value\n");
        assert_eq!(e.to_string(), "a\\nb.ron:3:7: bad \\u{1b}[31m value\\n");
        assert_eq!((e.line, e.column), (3, 7));
    }
}
