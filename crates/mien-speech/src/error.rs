//! Import errors: what went wrong, in which file, at which line and column.

use std::fmt;

/// A place in an input file: 1-based line and, where it applies, 1-based column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Location {
    /// The 1-based line.
    pub line: usize,
    /// The 1-based column in characters, where it applies.
    pub column: Option<usize>,
}

impl Location {
    /// A whole line.
    pub fn line(line: usize) -> Location {
        Location { line, column: None }
    }

    /// A line and a column.
    pub fn at(line: usize, column: usize) -> Location {
        Location {
            line,
            column: Some(column),
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.column {
            Some(column) => write!(f, "line {}, column {}", self.line, column),
            None => write!(f, "line {}", self.line),
        }
    }
}

/// Why an input file could not be read into a cue track.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ImportErrorKind {
    /// The text does not follow the format: `0` says what was found and what was expected.
    #[error("{0}")]
    Syntax(String),
    /// The times are wrong: negative, backwards, overlapping or past the clip's end.
    #[error("{0}")]
    Timing(String),
    /// The file is in a variant of the format that mien does not read (and says which).
    #[error("{0}")]
    Refused(String),
    /// The bytes are not text in an encoding the format allows.
    #[error("{0}")]
    Encoding(String),
    /// No tier (or voice) of the requested name, or no phone tier to choose.
    #[error("{0}")]
    MissingTier(String),
    /// The format could not be told from the file's name and content.
    #[error("{0}")]
    UnknownFormat(String),
    /// A time, count, rate or nesting depth past one of [`mien_core::limits`].
    #[error("{0}")]
    Limit(String),
}

/// An error reading one input file: the file, where in it, and what was wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportError {
    /// The file's name as the caller gave it.
    pub file: String,
    /// Where in the file, when a place applies.
    pub location: Option<Location>,
    /// What was wrong.
    pub kind: ImportErrorKind,
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.location {
            Some(location) => write!(f, "{}: {}: {}", self.file, location, self.kind),
            None => write!(f, "{}: {}", self.file, self.kind),
        }
    }
}

impl std::error::Error for ImportError {}

/// An error inside a parser, before the file's name is attached.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct ParseError {
    pub location: Option<Location>,
    pub kind: ImportErrorKind,
}

impl ParseError {
    /// A syntax error at `location`.
    pub fn syntax(location: Location, message: impl Into<String>) -> ParseError {
        ParseError {
            location: Some(location),
            kind: ImportErrorKind::Syntax(message.into()),
        }
    }

    /// A syntax error at `location`, where one applies.
    pub fn syntax_or_whole(location: Option<Location>, message: impl Into<String>) -> ParseError {
        ParseError {
            location,
            kind: ImportErrorKind::Syntax(message.into()),
        }
    }

    /// A timing error at `location`.
    pub fn timing(location: Option<Location>, message: impl Into<String>) -> ParseError {
        ParseError {
            location,
            kind: ImportErrorKind::Timing(message.into()),
        }
    }

    /// An error of `kind` with no place in the file.
    pub fn whole(kind: ImportErrorKind) -> ParseError {
        ParseError {
            location: None,
            kind,
        }
    }

    /// Attaches the file's name.
    pub fn in_file(self, file: &str) -> ImportError {
        ImportError {
            file: file.to_owned(),
            location: self.location,
            kind: self.kind,
        }
    }
}

/// The result type of the parsers.
pub(crate) type ParseResult<T> = Result<T, ParseError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_file_line_and_column() {
        let err = ParseError::syntax(Location::at(3, 7), "expected a number").in_file("a.TextGrid");
        assert_eq!(
            err.to_string(),
            "a.TextGrid: line 3, column 7: expected a number"
        );
        let err = ParseError::timing(Some(Location::line(2)), "negative").in_file("b.phn");
        assert_eq!(err.to_string(), "b.phn: line 2: negative");
    }
}
