//! Problems found in a timeline, each with the file, line and column it concerns.

use std::fmt;

/// The most problems one timeline reports; past it, a last problem counts the rest.
/// (Placing each costs a reading pass, so a file with a million bad keys stays quick.)
pub const MAX_PROBLEMS: usize = 100;

/// One problem: where, and what was expected.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The file the problem is in (the timeline, or a file it names).
    pub file: String,
    /// The 1-based line and column, where they are known.
    pub position: Option<(usize, usize)>,
    /// What is wrong and what was expected.
    pub message: String,
}

impl Problem {
    /// The problem with its file and message escaped as [`mien_core::escape_control`]
    /// does: whatever a file or a reader said, a problem prints no control character.
    pub(crate) fn escaped(self) -> Problem {
        Problem {
            file: mien_core::escape_control(&self.file),
            position: self.position,
            message: mien_core::escape_control(&self.message),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, column)) => write!(f, "{}:{line}:{column}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

/// Every problem of a timeline that could not be loaded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct TimelineError {
    /// The problems, in the order of the document.
    pub problems: Vec<Problem>,
}

impl fmt::Display for TimelineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaped_problems_print_no_control_characters() {
        let p = Problem {
            file: "a\u{1b}[2J.ron".into(),
            position: Some((1, 2)),
            message: "bad `\u{7}`\nnext".into(),
        }
        .escaped();
        assert_eq!(p.to_string(), "a\\u{1b}[2J.ron:1:2: bad `\\u{7}`\\nnext");
        assert_eq!(p.clone().escaped(), p);
    }
}
