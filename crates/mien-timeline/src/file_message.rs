//! The wording of a file that could not be read, for a problem that is already placed
//! (at the path's value in the timeline, or on the timeline file itself).

use std::path::Path;

use mien_files::{FileError, shown};

/// What went wrong with the `what` (e.g. "cue file") at `path`, named in the message
/// where the problem's own file is another one (`path` is `None` for the timeline
/// itself, whose problems already name it).
pub(crate) fn file_message(error: &FileError, what: &str, path: Option<&Path>) -> String {
    let named = match path {
        Some(p) => format!("the {what} `{}`", shown(p)),
        None => format!("the {what}"),
    };
    match error {
        FileError::NotFound { .. } => format!("cannot read {named}: no such file"),
        FileError::NotAFile { kind, .. } => format!(
            "cannot read {named}: it is {kind}, not a regular file (mien reads only regular files)"
        ),
        FileError::NotAFolder { .. } => format!("cannot read {named}: not a folder"),
        FileError::TooLarge { size, limit, .. } => {
            format!("{named} is {size} bytes, over the limit of {limit} bytes for a {what}")
        }
        FileError::OutsideSandbox {
            resolved, sandbox, ..
        } => format!("{named} leaves the sandbox {sandbox} (it resolves to {resolved})"),
        FileError::Io { message, .. } => format!("cannot read {named}: {message}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_file_once() {
        let e = FileError::OutsideSandbox {
            path: "x".into(),
            resolved: "/etc/passwd".into(),
            sandbox: "/sb".into(),
        };
        assert_eq!(
            file_message(&e, "cue file", Some(Path::new("../etc/passwd"))),
            "the cue file `../etc/passwd` leaves the sandbox /sb (it resolves to /etc/passwd)"
        );
        let e = FileError::NotAFile {
            path: "t".into(),
            what: "the timeline".into(),
            kind: "a FIFO (named pipe)",
        };
        assert_eq!(
            file_message(&e, "timeline", None),
            "cannot read the timeline: it is a FIFO (named pipe), not a regular file (mien reads only regular files)"
        );
        let e = FileError::NotFound {
            path: "a".into(),
            what: "the audio file".into(),
        };
        assert_eq!(
            file_message(&e, "audio file", Some(Path::new("a\u{1b}b.wav"))),
            "cannot read the audio file `a\\u{1b}b.wav`: no such file"
        );
    }
}
