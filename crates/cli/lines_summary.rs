//! The summary of `mien lines`: `DIR/lines.csv`, one row per line of LINES.csv in its
//! order (`id,status,duration_s,frames,files,error`; `files` lists `name=sha256` pairs
//! separated by `;`).
//!
//! Each run writes the rows of its own lines to its part of the summary
//! (`DIR/.mien-lines-parts/part-K-of-N.csv`, so concurrent shards never write the same
//! file), then merges every part: where a line is in several parts (a rerun split
//! another way), the newest part's row counts. When every line of LINES.csv has a row,
//! the merge is written to `DIR/lines.csv`; the rows depend only on each line's inputs,
//! so the summary is the same however the work was split.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::SystemTime;

use mien_files::shown;

use crate::atomic_file;
use crate::batch_items::{Item, ItemFile};
use crate::error::CliError;
use crate::lines_csv::LineSpec;
use crate::shard::Shard;

/// The summary's columns.
pub const HEADER: [&str; 6] = ["id", "status", "duration_s", "frames", "files", "error"];
/// The summary's name in the output folder.
pub const SUMMARY: &str = "lines.csv";
/// The folder of the runs' parts.
pub const PARTS: &str = ".mien-lines-parts";

/// What the summary says of a line that was written, or found complete.
#[derive(Debug, Clone, PartialEq)]
pub struct LineRecord {
    /// The line's length (seconds).
    pub duration_s: f64,
    /// Its number of frames.
    pub frames: usize,
    /// Its files, in path order.
    pub files: Vec<ItemFile>,
}

/// A line's details in its item record, besides its files.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LineDetails {
    duration_s: f64,
    frames: usize,
}

impl LineRecord {
    /// The details of a line of `duration_s` seconds and `frames` frames, as its item
    /// record keeps them.
    pub fn details(duration_s: f64, frames: usize) -> serde_json::Value {
        serde_json::to_value(LineDetails { duration_s, frames }).unwrap_or_default()
    }

    /// The line's record from its complete item; `None` when the item has no line's
    /// details (then it is made again).
    pub fn from_item(item: Item) -> Option<LineRecord> {
        let details: LineDetails = serde_json::from_value(item.details).ok()?;
        Some(LineRecord {
            duration_s: details.duration_s,
            frames: details.frames,
            files: item.files,
        })
    }
}

/// One line's row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The line's id.
    pub id: String,
    /// Its record when it was written (or found complete); `None` when it failed.
    pub record: Option<LineRecord>,
    /// Why it failed (empty when it did not).
    pub error: String,
}

impl Row {
    /// The row's fields, as the summary writes them.
    fn fields(&self) -> [String; 6] {
        match &self.record {
            Some(r) => [
                self.id.clone(),
                "ok".into(),
                r.duration_s.to_string(),
                r.frames.to_string(),
                r.files
                    .iter()
                    .map(|f| format!("{}={}", f.path, f.sha256))
                    .collect::<Vec<_>>()
                    .join(";"),
                String::new(),
            ],
            None => [
                self.id.clone(),
                "failed".into(),
                String::new(),
                String::new(),
                String::new(),
                self.error.clone(),
            ],
        }
    }
}

/// `rows` (raw fields) as CSV with the summary's header.
fn to_csv(rows: &[Vec<String>]) -> Result<Vec<u8>, CliError> {
    let mut writer = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    writer.write_record(HEADER).map_err(CliError::internal)?;
    for row in rows {
        writer.write_record(row).map_err(CliError::internal)?;
    }
    writer.into_inner().map_err(CliError::internal)
}

/// The rows of a part (or of a summary), by id; rows that are not the summary's shape
/// are skipped.
fn read_rows(bytes: &[u8]) -> Vec<Vec<String>> {
    let mut reader = csv::ReaderBuilder::new().from_reader(bytes);
    let header_ok = reader
        .headers()
        .is_ok_and(|h| h.iter().eq(HEADER.iter().copied()));
    if !header_ok {
        return Vec::new();
    }
    reader
        .records()
        .filter_map(Result::ok)
        .filter(|r| r.len() == HEADER.len())
        .map(|r| r.iter().map(str::to_owned).collect())
        .collect()
}

/// What a merge found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Merged {
    /// The lines of LINES.csv with no row in any part yet (other shards' still to run).
    pub missing: usize,
    /// How many lines failed, among those with a row.
    pub failed: usize,
}

/// Writes this run's part of the summary (its `rows`, in LINES.csv order) for `shard`.
pub fn write_part(root: &Path, shard: Shard, rows: &[Row]) -> Result<(), CliError> {
    let folder = root.join(PARTS);
    std::fs::create_dir_all(&folder)
        .map_err(|e| CliError::internal(format!("cannot create {}: {e}", shown(&folder))))?;
    let fields: Vec<Vec<String>> = rows.iter().map(|r| r.fields().to_vec()).collect();
    let path = folder.join(format!("part-{}-of-{}.csv", shard.number, shard.count));
    atomic_file::replace(&path, &to_csv(&fields)?)
}

/// Merges every part into the rows of `specs`; writes `DIR/lines.csv` when every line
/// has one.
pub fn merge(root: &Path, specs: &[LineSpec]) -> Result<Merged, CliError> {
    let folder = root.join(PARTS);
    let mut parts: Vec<(SystemTime, String, Vec<u8>)> = Vec::new();
    if let Ok(entries) = std::fs::read_dir(&folder) {
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if !(name.starts_with("part-") && name.ends_with(".csv")) {
                continue;
            }
            let modified = entry
                .metadata()
                .and_then(|m| m.modified())
                .unwrap_or(SystemTime::UNIX_EPOCH);
            if let Ok(bytes) = std::fs::read(entry.path()) {
                parts.push((modified, name, bytes));
            }
        }
    }
    // Oldest first, so that a newer part's row replaces an older one's.
    parts.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
    let mut by_id: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (_, _, bytes) in &parts {
        for row in read_rows(bytes) {
            by_id.insert(row[0].clone(), row);
        }
    }
    let mut rows = Vec::new();
    let mut missing = 0;
    let mut failed = 0;
    for spec in specs {
        match by_id.get(&spec.id) {
            Some(row) => {
                failed += usize::from(row[1] != "ok");
                rows.push(row.clone());
            }
            None => missing += 1,
        }
    }
    if missing == 0 {
        let summary = root.join(SUMMARY);
        let bytes = to_csv(&rows)?;
        if std::fs::read(&summary).ok().as_deref() != Some(bytes.as_slice()) {
            atomic_file::replace(&summary, &bytes)?;
        }
    }
    Ok(Merged { missing, failed })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lines_csv;

    fn row(id: &str, ok: bool) -> Row {
        Row {
            id: id.into(),
            record: ok.then(|| LineRecord {
                duration_s: 1.25,
                frames: 76,
                files: vec![ItemFile {
                    path: "weights.csv".into(),
                    bytes: 3,
                    sha256: "ab".into(),
                }],
            }),
            error: if ok {
                String::new()
            } else {
                "lines.csv:3:4: no such file, \"x\"".into()
            },
        }
    }

    #[test]
    fn parts_merge_into_the_summary_once_every_line_has_a_row() {
        let dir = std::env::temp_dir().join(format!("mien-lines-summary-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let specs =
            lines_csv::parse("l.csv", "id,audio\na,a.wav\nb,b.wav\nc,c.wav\n", &dir).unwrap();
        let first = Shard {
            number: 1,
            count: 2,
        };
        write_part(&dir, first, &[row("a", true), row("c", false)]).unwrap();
        assert_eq!(
            merge(&dir, &specs).unwrap(),
            Merged {
                missing: 1,
                failed: 1
            }
        );
        assert!(!dir.join(SUMMARY).exists());
        write_part(
            &dir,
            Shard {
                number: 2,
                count: 2,
            },
            &[row("b", true)],
        )
        .unwrap();
        assert_eq!(
            merge(&dir, &specs).unwrap(),
            Merged {
                missing: 0,
                failed: 1
            }
        );
        let summary = std::fs::read_to_string(dir.join(SUMMARY)).unwrap();
        assert_eq!(
            summary,
            "id,status,duration_s,frames,files,error\n\
             a,ok,1.25,76,weights.csv=ab,\n\
             b,ok,1.25,76,weights.csv=ab,\n\
             c,failed,,,,\"lines.csv:3:4: no such file, \"\"x\"\"\"\n"
        );
        // A newer run over every line replaces the rows it has.
        std::thread::sleep(std::time::Duration::from_millis(20));
        write_part(
            &dir,
            Shard::WHOLE,
            &[row("a", true), row("b", true), row("c", true)],
        )
        .unwrap();
        assert_eq!(
            merge(&dir, &specs).unwrap(),
            Merged {
                missing: 0,
                failed: 0
            }
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
