//! `mien lines`: one template character over a batch of voice lines, each written in
//! the formats engines import, in parallel, resumable and shardable.

use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use mien_files::{FileAccess, shown};
use mien_timeline::{LoadOptions, Template};

use crate::batch_items::Batch;
use crate::error::CliError;
use crate::lines_csv::{self, LineSpec};
use crate::lines_formats::Formats;
use crate::lines_render::Shared;
use crate::lines_summary::{self, LineRecord, Row};
use crate::output_folder;
use crate::rules_arg;
use crate::shard::Shard;

/// Arguments of `mien lines`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Make a batch of voice lines with one template character: per-frame weights for engines, in parallel",
    long_about = "Make a batch of voice lines with one template character.\n\n\
LINES.csv has a header row and the columns id (unique, a safe folder name), audio, and optionally cues (empty: the \
audio-only analyser times the recording), arc (a track of the template used alone; empty: every track), text and face; \
paths are relative to the CSV. Each line is the template spoken with that voice (its keys placed with `at` and \
`at_word` resolve against the line), written to DIR/<id>/ in each of --formats: arkit-csv (weights.csv, Live Link \
Face's CSV layout), a2f-json (weights.json, Audio2Face's blend-shape export), glb (animation.glb, as `mien bake` \
writes it), glb-anim (animation_only.glb: the animation on the face's node and mesh names, one triangle of geometry \
per mesh), channels (channels.csv, as `mien play` writes it) and vrma (animation.vrma: VRM Animation, the VRM \
presets' weights and the gaze, which three-vrm and UniVRM play on any VRM avatar).\n\n\
DIR/lines.csv lists every line: id, status (ok or failed), duration_s, frames, files (name=sha256;…) and the error. \
A line that fails (a missing recording, cues that do not fit it) fails alone; the exit code is then 2. Each line \
lands whole or not at all, and a rerun skips lines already complete for the same inputs. --shard K/N (or Slurm's \
job-array variables, or a Kubernetes Indexed Job's JOB_COMPLETION_INDEX with MIEN_SHARDS) runs every N-th line; \
shards may share DIR, and the run that finds every line done writes DIR/lines.csv.",
    after_help = "Examples:\n  mien lines lines.csv --template timelines/line_template.ron --out out/lines\n  \
mien lines lines.csv --template t.ron --formats arkit-csv,a2f-json,glb-anim --jobs 8\n  \
mien lines lines.csv --template t.ron --out /shared/lines --shard 3/16"
)]
pub struct LinesArgs {
    /// The lines (CSV with a header row).
    #[arg(value_name = "LINES.csv")]
    lines: PathBuf,

    /// The template: a timeline with one character and no voices.
    #[arg(long, value_name = "TEMPLATE")]
    template: PathBuf,

    /// The rule set, replacing the template's `rules`: a built-in set by name
    /// (`perceptual`, the default; `arya2009`, the paper's Table 6) or a rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

    /// The output folder (default: out/<LINES stem>/).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// The formats, comma-separated: arkit-csv, a2f-json, glb, glb-anim, channels.
    #[arg(long, value_name = "LIST", default_value = "arkit-csv,channels")]
    formats: Formats,

    /// Lines made at once (default: every core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    jobs: Option<u32>,

    /// Run shard K of N: the lines whose 0-based index i has i mod N = K - 1.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    shard: Option<Shard>,

    /// A rig map in RON (repeatable) for the glb formats, instead of the shipped maps.
    #[arg(long, value_name = "FILE")]
    map: Vec<PathBuf>,

    /// Audio analysis parameters (RON, like assets/speech/audio_fallback.ron) for the
    /// lines without a cue file, instead of the built-in ones (say, with the gate set
    /// for one speaker or room).
    #[arg(long, value_name = "FILE")]
    audio_fallback: Option<PathBuf>,

    /// Add the lines to an existing folder that mien did not write (nothing else in it is touched).
    #[arg(long)]
    force: bool,
}

/// The name `mien lines` gives its batches (in the folder's marker).
const COMMAND: &str = "lines";

/// The batch fingerprint of every lines folder: each line is keyed by its own inputs
/// (recording, cues, template, formats, mien), so a changed CSV redoes only the lines
/// it changed, and any lines folder resumes.
const FINGERPRINT: &str = "each line keyed by its own inputs";

/// The marker of an earlier mien's lines folder (each line kept whole with a
/// `.mien-line` record, before lines became batch items).
const EARLIER_MARKER: &str = ".mien-lines";

/// How one line went.
enum Outcome {
    Written(Row),
    Skipped(Row),
    Failed(Row),
}

/// Makes one line, or finds it complete.
fn one(shared: &Shared, batch: &Batch, spec: &LineSpec) -> Outcome {
    let failed = |error: String| {
        // Its old files no longer match the summary; a user's files in its folder stay.
        let error = match batch.remove_item(&spec.id) {
            Ok(()) => error,
            Err(e) => format!("{error}; and its earlier files could not be removed: {e}"),
        };
        Outcome::Failed(Row {
            id: spec.id.clone(),
            record: None,
            error,
        })
    };
    let inputs = match shared.read(spec) {
        Ok(inputs) => inputs,
        Err(e) => return failed(e),
    };
    if let Some(record) = batch
        .item(&spec.id, &inputs.key)
        .and_then(LineRecord::from_item)
    {
        return Outcome::Skipped(Row {
            id: spec.id.clone(),
            record: Some(record),
            error: String::new(),
        });
    }
    let rendered = match shared.render(spec, &inputs) {
        Ok(r) => r,
        Err(e) => return failed(e),
    };
    for w in &rendered.warnings {
        eprintln!(
            "mien: warning: line {}: {}",
            mien_core::escape_control(&spec.id),
            mien_core::escape_control(w)
        );
    }
    let written = batch.write_item_as(
        &spec.id,
        &inputs.key,
        LineRecord::details(rendered.duration_s, rendered.frames),
        |out| {
            for (name, bytes) in &rendered.files {
                out.write(name, bytes)?;
            }
            Ok(())
        },
    );
    match written {
        Ok(item) => Outcome::Written(Row {
            id: spec.id.clone(),
            record: Some(LineRecord {
                duration_s: rendered.duration_s,
                frames: rendered.frames,
                files: item.files,
            }),
            error: String::new(),
        }),
        Err(e) => failed(e.to_string()),
    }
}

/// Runs `mien lines`.
pub fn run(args: LinesArgs, access: &FileAccess) -> Result<(), CliError> {
    let csv_name = shown(&args.lines);
    let text = access
        .read_text(&args.lines, "the lines")
        .map_err(CliError::input)?;
    let base = args.lines.parent().map(PathBuf::from).unwrap_or_default();
    let specs = lines_csv::parse(&csv_name, &text, &base).map_err(CliError::input)?;
    let options = LoadOptions {
        access: access.clone(),
        rules: match &args.rules {
            Some(value) => Some(rules_arg::load(Some(value), access)?),
            None => None,
        },
    };
    let template = Template::load_with(&args.template, &options).map_err(CliError::input)?;
    for w in template.warnings() {
        eprintln!("mien: warning: {w}");
    }
    let template_text = access
        .read(
            &args.template,
            mien_core::limits::MAX_TEXT_BYTES,
            "the template",
        )
        .map_err(CliError::input)?;
    // Checked now, so that a bad file fails the batch before anything is written.
    let analysis = match &args.audio_fallback {
        None => None,
        Some(path) => {
            let (text, _) = crate::audio_fallback_arg::read(access, path)?;
            Some((path.clone(), text.into_bytes()))
        }
    };
    let shared = Shared::new(
        template,
        &template_text,
        args.formats.clone(),
        csv_name.clone(),
        args.map.clone(),
        analysis,
        access.clone(),
    )
    .map_err(CliError::input)?;
    let (shard, _) = Shard::resolve(args.shard)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| output_folder::default_for(&args.lines));
    if out.join(EARLIER_MARKER).is_file() && !out.join(crate::batch_items::BATCH_MARKER).exists() {
        return Err(CliError::input(format!(
            "{} holds lines of an earlier mien (its {EARLIER_MARKER} marker), which this one does not resume or add to; choose a new --out (the folder is left as it is)",
            shown(&out)
        )));
    }
    let batch = Batch::open(
        &out,
        COMMAND,
        FINGERPRINT,
        args.force,
        access,
        &[lines_summary::SUMMARY, lines_summary::PARTS],
    )?;
    let mine: Vec<&LineSpec> = specs.iter().filter(|s| shard.contains(s.index)).collect();
    let jobs = args.jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        |n| n as usize,
    );
    let next = AtomicUsize::new(0);
    let outcomes: Mutex<Vec<Option<Outcome>>> = Mutex::new((0..mine.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(mine.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(spec) = mine.get(i) else { break };
                    let outcome = one(&shared, &batch, spec);
                    if let Ok(mut all) = outcomes.lock() {
                        all[i] = Some(outcome);
                    }
                }
            });
        }
    });
    let outcomes = outcomes
        .into_inner()
        .map_err(|_| CliError::internal("a line's worker stopped"))?;
    let (mut written, mut skipped, mut failed) = (0, 0, 0);
    let mut rows = Vec::new();
    for outcome in outcomes {
        let row = match outcome {
            Some(Outcome::Written(row)) => {
                written += 1;
                row
            }
            Some(Outcome::Skipped(row)) => {
                skipped += 1;
                row
            }
            Some(Outcome::Failed(row)) => {
                failed += 1;
                eprintln!(
                    "mien: line {} failed: {}",
                    mien_core::escape_control(&row.id),
                    mien_core::escape_control(&row.error)
                );
                row
            }
            None => return Err(CliError::internal("a line was not made")),
        };
        rows.push(row);
    }
    lines_summary::write_part(&out, shard, &rows)?;
    let merged = lines_summary::merge(&out, &specs)?;
    let root = out;
    let share = if shard.is_whole() {
        String::new()
    } else {
        format!(" (shard {}/{})", shard.number, shard.count)
    };
    eprintln!(
        "mien: lines{share}: {written} written, {skipped} already complete, {failed} failed, of {} in {}",
        mine.len(),
        shown(&root)
    );
    if merged.missing == 0 {
        eprintln!(
            "mien: {} lists all {} lines ({} failed)",
            shown(&root.join(lines_summary::SUMMARY)),
            specs.len(),
            merged.failed
        );
    } else {
        eprintln!(
            "mien: {} waits for {} line(s) of other shards; the run that finds every line done writes it",
            shown(&root.join(lines_summary::SUMMARY)),
            merged.missing
        );
    }
    if failed > 0 {
        return Err(CliError::input(format!(
            "{failed} of {} line(s) failed; the others are written (see {})",
            mine.len(),
            shown(&root.join(lines_summary::SUMMARY))
        )));
    }
    Ok(())
}
