//! The lines of `mien lines`: LINES.csv read into one spec per line, every problem of
//! the file as a whole (its header, an id that is not a safe file name or is used twice)
//! placed at its line and column before anything is written.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use mien_core::{LocatedError, quote_token};

/// The columns LINES.csv may have; `id` and `audio` are required.
pub const COLUMNS: [&str; 6] = ["id", "audio", "cues", "arc", "text", "face"];

/// The longest id, in bytes (a file name's limit on common file systems).
const MAX_ID_BYTES: usize = 200;

/// Where a field is in LINES.csv, for messages about it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct At {
    /// The 1-based line.
    pub line: usize,
    /// The 1-based column, in characters.
    pub column: usize,
}

/// One line of LINES.csv, its paths resolved against the CSV's folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LineSpec {
    /// Its index in the file (0-based, in file order): the order of shards and summaries.
    pub index: usize,
    /// The id: the name of its output folder.
    pub id: String,
    /// The recording, as written, and resolved; `None` when the field is empty.
    pub audio: Option<(String, PathBuf)>,
    /// The cue file, as written and resolved; `None` for the audio-only analyser.
    pub cues: Option<(String, PathBuf)>,
    /// The template track to use alone; `None` for every track.
    pub arc: Option<String>,
    /// The line's text (for people and tools; mien does not read it).
    pub text: String,
    /// The face, as written and resolved; `None` for the template's.
    pub face: Option<(String, PathBuf)>,
    /// Where each column's field is, by column name.
    pub at: [At; 6],
}

impl LineSpec {
    /// Where the field of `column` is.
    pub fn at(&self, column: &str) -> At {
        let i = COLUMNS.iter().position(|c| *c == column).unwrap_or(0);
        self.at[i]
    }
}

/// Why `id` is not safe as a folder name, if it is not.
fn id_problem(id: &str) -> Option<String> {
    if id.is_empty() {
        return Some("the id is empty; every line needs one (it names the line's folder)".into());
    }
    if id.len() > MAX_ID_BYTES {
        return Some(format!(
            "the id is {} bytes long, over the limit of {MAX_ID_BYTES} for a folder name",
            id.len()
        ));
    }
    if id == "." || id == ".." || id.starts_with('.') {
        return Some(format!(
            "the id `{}` starts with a dot; ids name folders, and mien keeps names with a leading dot for itself",
            quote_token(id)
        ));
    }
    if let Some(c) = id.chars().find(|c| {
        c.is_control() || matches!(c, '/' | '\\' | ':' | '*' | '?' | '"' | '<' | '>' | '|')
    }) {
        return Some(format!(
            "the id `{}` has the character {c:?}, which is not safe in a file name on every system (ids name folders)",
            quote_token(id)
        ));
    }
    if id.trim() != id || id.ends_with('.') {
        return Some(format!(
            "the id `{}` starts or ends with a space or ends with a dot, which not every system keeps in a file name",
            quote_token(id)
        ));
    }
    let stem = id.split('.').next().unwrap_or(id).to_ascii_uppercase();
    let reserved = ["CON", "PRN", "AUX", "NUL"].contains(&stem.as_str())
        || ((stem.starts_with("COM") || stem.starts_with("LPT"))
            && stem.len() == 4
            && stem.as_bytes()[3].is_ascii_digit());
    if reserved {
        return Some(format!(
            "the id `{}` is a device name on Windows, not a file name",
            quote_token(id)
        ));
    }
    if id == "lines.csv" {
        return Some("the id `lines.csv` is the summary's name".into());
    }
    None
}

/// The 1-based column (in characters) of each field of the record that starts at byte
/// `start` of `text`: fields split at commas outside quotes.
fn field_columns(text: &str, start: usize) -> Vec<usize> {
    let mut columns = vec![1];
    let mut quoted = false;
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let mut column = text[line_start..start].chars().count() + 1;
    let first = column;
    columns[0] = first;
    for c in text[start..].chars() {
        column += 1;
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => columns.push(column),
            '\n' if quoted => column = 1,
            '\n' | '\r' if !quoted => break,
            _ => {}
        }
    }
    columns
}

/// Reads LINES.csv (`text`, named `name` in messages); paths are relative to `base`.
pub fn parse(name: &str, text: &str, base: &Path) -> Result<Vec<LineSpec>, LocatedError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(false)
        .from_reader(text.as_bytes());
    let located = |at: At, message: String| LocatedError::new(name, at.line, at.column, &message);
    let csv_error = |e: csv::Error| {
        let (line, byte) = e
            .position()
            .map_or((1, 0), |p| (p.line() as usize, p.byte() as usize));
        let message = match e.kind() {
            csv::ErrorKind::UnequalLengths {
                expected_len, len, ..
            } => format!(
                "this row has {len} field(s) and the header {expected_len}; quote a field that holds a comma"
            ),
            csv::ErrorKind::Utf8 { .. } => "LINES.csv is not UTF-8".to_owned(),
            _ => e.to_string(),
        };
        let column = field_columns(text, byte.min(text.len()))[0];
        LocatedError::new(name, line, column, &message)
    };
    let header = reader.headers().map_err(csv_error)?.clone();
    let header_columns = field_columns(text, 0);
    let mut index_of = [None; 6];
    for (i, field) in header.iter().enumerate() {
        let at = At {
            line: 1,
            column: header_columns.get(i).copied().unwrap_or(1),
        };
        let field = field.trim();
        match COLUMNS.iter().position(|c| *c == field) {
            Some(k) if index_of[k].is_some() => {
                return Err(located(at, format!("the column `{field}` is named twice")));
            }
            Some(k) => index_of[k] = Some(i),
            None => {
                return Err(located(
                    at,
                    format!(
                        "unknown column `{}` (LINES.csv has the columns {}; id and audio are required)",
                        quote_token(field),
                        COLUMNS.join(", ")
                    ),
                ));
            }
        }
    }
    for required in ["id", "audio"] {
        let k = COLUMNS.iter().position(|c| *c == required).unwrap_or(0);
        if index_of[k].is_none() {
            return Err(located(
                At { line: 1, column: 1 },
                format!(
                    "the header has no `{required}` column (LINES.csv has the columns {}; id and audio are required)",
                    COLUMNS.join(", ")
                ),
            ));
        }
    }
    let mut specs = Vec::new();
    let mut ids = BTreeSet::new();
    for record in reader.records() {
        let record = record.map_err(csv_error)?;
        let (line, byte) = record
            .position()
            .map_or((1, 0), |p| (p.line() as usize, p.byte() as usize));
        let columns = field_columns(text, byte.min(text.len()));
        let mut at = [At { line, column: 1 }; 6];
        let mut fields: [String; 6] = Default::default();
        for (k, index) in index_of.iter().enumerate() {
            if let Some(i) = index {
                at[k].column = columns.get(*i).copied().unwrap_or(1);
                fields[k] = record.get(*i).unwrap_or("").to_owned();
            }
        }
        if record.iter().all(|f| f.trim().is_empty()) {
            continue;
        }
        let [id, audio, cues, arc, line_text, face] = fields;
        if let Some(message) = id_problem(&id) {
            return Err(located(at[0], message));
        }
        if !ids.insert(id.to_lowercase()) {
            return Err(located(
                at[0],
                format!(
                    "the id `{}` is used twice (ids name folders, and some systems do not tell upper from lower case)",
                    quote_token(&id)
                ),
            ));
        }
        let path = |field: String| {
            let trimmed = field.trim().to_owned();
            (!trimmed.is_empty()).then(|| {
                let resolved = base.join(&trimmed);
                (trimmed, resolved)
            })
        };
        let arc = Some(arc.trim().to_owned()).filter(|a| !a.is_empty());
        specs.push(LineSpec {
            index: specs.len(),
            id,
            audio: path(audio),
            cues: path(cues),
            arc,
            text: line_text,
            face: path(face),
            at,
        });
    }
    Ok(specs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(text: &str) -> Result<Vec<LineSpec>, String> {
        parse("lines.csv", text, Path::new("voices")).map_err(|e| e.to_string())
    }

    #[test]
    fn reads_quoted_fields_and_resolves_paths() {
        let text = "id,audio,cues,arc,text\nhello,a.wav,a.TextGrid,warm,\"Hello, world\"\n\"ça_va\",b.ogg,,,\"She said \"\"hi\"\"\"\n";
        let specs = lines(text).unwrap();
        assert_eq!(specs.len(), 2);
        assert_eq!(
            specs[0].audio,
            Some(("a.wav".into(), PathBuf::from("voices/a.wav")))
        );
        assert_eq!(specs[0].arc.as_deref(), Some("warm"));
        assert_eq!(specs[0].text, "Hello, world");
        assert_eq!(specs[1].id, "ça_va");
        assert_eq!(specs[1].cues, None);
        assert_eq!(specs[1].text, "She said \"hi\"");
        assert_eq!(specs[1].at("audio"), At { line: 3, column: 9 });
        assert_eq!(specs[1].index, 1);
    }

    #[test]
    fn problems_of_the_file_are_placed() {
        let bad = [
            ("id,sound\n", "lines.csv:1:4: unknown column `sound`"),
            (
                "id,cues\n",
                "lines.csv:1:1: the header has no `audio` column",
            ),
            (
                "id,audio\na,a.wav\nA,b.wav\n",
                "lines.csv:3:1: the id `A` is used twice",
            ),
            (
                "id,audio\nx/y,a.wav\n",
                "lines.csv:2:1: the id `x/y` has the character '/'",
            ),
            (
                "id,audio\n..,a.wav\n",
                "lines.csv:2:1: the id `..` starts with a dot",
            ),
            ("id,audio\n,a.wav\n", "lines.csv:2:1: the id is empty"),
            (
                "id,audio\nok,a.wav,extra\n",
                "lines.csv:2:1: this row has 3 field(s) and the header 2",
            ),
            (
                "audio,id\na.wav,NUL\n",
                "lines.csv:2:7: the id `NUL` is a device name",
            ),
        ];
        for (text, expected) in bad {
            let e = lines(text).unwrap_err();
            assert!(e.starts_with(expected), "{text:?}: {e}");
        }
    }

    #[test]
    fn blank_rows_are_skipped() {
        let specs = lines("id,audio\na,a.wav\n,\nb,b.wav\n").unwrap();
        assert_eq!(
            specs.iter().map(|s| s.id.as_str()).collect::<Vec<_>>(),
            ["a", "b"]
        );
    }
}
