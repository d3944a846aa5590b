//! `mien experiment`: every trial of a design (stimuli × factor levels) written as a
//! tagged per-frame log (and, when asked, a render and a glTF bake) into one folder,
//! resumably and in shards for cluster job arrays.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use mien_core::{RuleSet, names_builtin_rule_set};
use mien_files::{FileAccess, shown};
use mien_render::{RenderOptions, Renderer, View};
use mien_timeline::{Curve, Ease, Envelope, Gaze, GazeModel, SplitMix64, Timeline};

use crate::batch_items::{Batch, ItemFile, sha256_hex};
use crate::error::CliError;
use crate::experiment_design::{Design, Factor, Level, Output, Trial};
use crate::play::{self, ExtraColumns, csv_field};
use crate::shard::{Shard, ShardSource};
use crate::{face_arg, input_file, output_folder, render, rules_arg, timeline_arg, write_stdout};

/// The top-level files of an experiment folder.
const TOP_FILES: [&str; 3] = ["design.json", "conditions.csv", "manifest.csv"];

/// Arguments of `mien experiment`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Run an experiment design: every stimulus under every condition, as tagged per-frame logs (and renders)",
    long_about = "Run an experiment design (RON version 1, or JSON for .json; see experiments/mouth-dampening.ron): \
every trial, the full factorial of stimuli × each factor's levels (or stimuli × explicit conditions), numbered in \
design order with the last factor fastest and named stimulus__level__level.\n\n\
DIR gets trials/<id>/channels.csv (every frame tagged with trial, stimulus and each factor's level, then the \
channels, LipAperture, visemes, each track's point and rule strengths, the speech: and expression: layers before \
mixing and dampening, gaze:direct and gaze:target), animation.glb with `outputs: [glb]`, manifest.csv (every \
trial's files with their SHA-256, the mien version, the rule set and the seeds: written once every trial is \
done), conditions.csv (the trials in a seeded random order, with their log and movie paths, for PsychoPy or \
jsPsych) and design.json (the resolved design).\n\n\
Each trial is written whole or not at all: a rerun skips complete trials and redoes the rest, with the same \
bytes as one uninterrupted run; a folder holding a different design is refused without --force. --shard K/N \
(or Slurm's SLURM_ARRAY_TASK_ID/MIN/COUNT, or a Kubernetes Indexed Job's JOB_COMPLETION_INDEX with \
MIEN_SHARDS) runs the trials whose index i has i mod N = K - 1, so N processes can share one folder.",
    after_help = "Examples:\n  mien experiment experiments/mouth-dampening.ron --out out/dampening\n  \
mien experiment experiments/mouth-dampening.ron --dry-run\n  \
mien experiment design.ron --out /shared/run1 --shard 3/8   # one of 8 machines\n  \
sbatch --array=1-8 docs/experiment.sbatch                  # see docs/cluster.md"
)]
pub struct ExperimentArgs {
    /// The design (RON, or JSON for .json).
    #[arg(value_name = "DESIGN")]
    design: PathBuf,

    /// The output folder (default: out/<design stem>/).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Redo every trial of a folder that holds another design, or add mien's files to a folder mien did not write (nothing else in it is touched).
    #[arg(long)]
    force: bool,

    /// Run only the trials with index i mod N = K - 1 (K from 1 to N).
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    shard: Option<Shard>,

    /// Print the trials (and, for an existing folder, which are done) and write nothing.
    #[arg(long)]
    dry_run: bool,
}

/// A stimulus's timeline as loaded for one rule set.
struct Stimulus {
    timeline: Timeline,
    character: usize,
}

/// Everything a run needs, resolved from the design.
struct Resolved {
    design: Design,
    factors: Vec<Factor>,
    trials: Vec<Trial>,
    /// Stimulus timelines by (stimulus, rule-set key).
    stimuli: BTreeMap<(usize, String), Stimulus>,
    /// The design's fingerprint: design.json and each stimulus file's SHA-256.
    fingerprint: String,
    design_json: String,
}

/// Runs `mien experiment`.
pub fn run(args: ExperimentArgs, access: &FileAccess) -> Result<(), CliError> {
    let resolved = resolve(&args.design, access)?;
    let out_path = args
        .out
        .clone()
        .unwrap_or_else(|| output_folder::default_for(&args.design));
    if args.dry_run {
        return dry_run(&resolved, &out_path, args.shard);
    }
    let (shard, source) = Shard::resolve(args.shard)?;
    if resolved.design.outputs.contains(&Output::Render) && !render::have_ffmpeg() {
        return Err(CliError::internal(
            "the design asks for `render` (frames and movie.mp4), and movie.mp4 needs ffmpeg, which is not on the PATH: \
             install ffmpeg, or ask for `frames` (the PNG frames alone) instead",
        ));
    }
    let batch = Batch::open(
        &out_path,
        "experiment",
        &resolved.fingerprint,
        args.force,
        access,
        &TOP_FILES,
    )?;
    batch.write_file("design.json", resolved.design_json.as_bytes())?;
    batch.write_file_with("conditions.csv", |w| write_conditions(w, &resolved))?;
    let mine: Vec<&Trial> = resolved
        .trials
        .iter()
        .filter(|t| shard.contains(t.index))
        .collect();
    let progress = ProgressBar::new(mine.len() as u64);
    progress.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} trials ({eta})")
            .map_err(CliError::internal)?
            .progress_chars("=> "),
    );
    progress.set_message(format!("experiment {}", resolved.design.name));
    let renders = resolved
        .design
        .outputs
        .iter()
        .any(|o| matches!(o, Output::Frames | Output::Render));
    let mut renderer: Option<Renderer> = None;
    let (mut written, mut skipped) = (0, 0);
    for trial in &mine {
        let rel = trial_folder(trial);
        if batch.complete(&rel).is_some() {
            skipped += 1;
        } else {
            if renderer.is_none() && renders {
                renderer = Some(
                    Renderer::new(&RenderOptions::default())
                        .map_err(|e| CliError::internal(e.to_string()))?,
                );
            }
            write_trial(&batch, &resolved, trial, renderer.as_ref(), access)?;
            written += 1;
        }
        progress.inc(1);
    }
    progress.finish_and_clear();
    let shard_text = match source {
        ShardSource::Whole => String::new(),
        ShardSource::Argument => format!(" (shard {shard})"),
        ShardSource::Slurm => format!(" (shard {shard} from the Slurm array task)"),
        ShardSource::Kubernetes => format!(" (shard {shard} from the Indexed Job)"),
    };
    let records: Vec<Option<Vec<ItemFile>>> = resolved
        .trials
        .iter()
        .map(|t| batch.complete(&trial_folder(t)))
        .collect();
    let done = records.iter().filter(|r| r.is_some()).count();
    eprintln!(
        "mien: experiment {}{shard_text}: {} of {} trials here, {written} written, {skipped} already complete",
        resolved.design.name,
        mine.len(),
        resolved.trials.len(),
    );
    if done == resolved.trials.len() {
        let records: Vec<Vec<ItemFile>> = records.into_iter().flatten().collect();
        batch.write_file_with("manifest.csv", |w| write_manifest(w, &resolved, &records))?;
        eprintln!(
            "mien: all {done} trials are complete; wrote {}",
            shown(&out_path.join("manifest.csv"))
        );
    } else if shard.is_whole() {
        eprintln!(
            "mien: {done} of {} trials are complete; rerun to finish the rest",
            resolved.trials.len()
        );
    } else {
        eprintln!(
            "mien: {done} of {} trials are complete; manifest.csv is written by the run that finds them all (run the same command without --shard once the shards are done)",
            resolved.trials.len()
        );
    }
    Ok(())
}

/// The folder of a trial, relative to the experiment's.
fn trial_folder(trial: &Trial) -> String {
    format!("trials/{}", trial.id)
}

/// The levels of `trial`, one per factor.
fn levels<'a>(resolved: &'a Resolved, trial: &Trial) -> Vec<&'a Level> {
    trial
        .levels
        .iter()
        .zip(&resolved.factors)
        .map(|(&l, f)| &f.levels[l])
        .collect()
}

/// The rule set a trial's levels ask for (the last factor's that sets one), if any.
fn rules_of<'a>(levels: &[&'a Level]) -> Option<&'a str> {
    levels.iter().rev().find_map(|l| l.rules.as_deref())
}

/// Reads the design and every stimulus, with each rule set a level asks for.
fn resolve(path: &Path, access: &FileAccess) -> Result<Resolved, CliError> {
    let text = input_file::read_text(access, path, "the design")?;
    let json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let design = Design::parse(&shown(path), &text, json)?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let factors = design.factor_list();
    let trials = design.trials();
    let mut rule_sets: BTreeMap<String, RuleSet> = BTreeMap::new();
    for f in &factors {
        for l in &f.levels {
            if let Some(r) = &l.rules
                && !rule_sets.contains_key(r)
            {
                let at = if names_builtin_rule_set(r) {
                    PathBuf::from(r)
                } else {
                    base.join(r)
                };
                let set = rules_arg::load(Some(&at), access).map_err(|e| {
                    CliError::input(format!(
                        "{}: level `{}` of `{}`: {e}",
                        shown(path),
                        l.name.0,
                        f.name.0
                    ))
                })?;
                rule_sets.insert(r.clone(), set);
            }
        }
    }
    let mut stimuli = BTreeMap::new();
    let mut fingerprint_text = String::new();
    for (s, stimulus) in design.stimuli.iter().enumerate() {
        let file = base.join(&stimulus.timeline);
        let bytes = input_file::read_bytes(
            access,
            &file,
            mien_core::limits::MAX_TEXT_BYTES,
            "a timeline",
        )?;
        let _ = writeln!(
            fingerprint_text,
            "{} {}",
            stimulus.timeline,
            sha256_hex(&bytes)
        );
        let mut keys: Vec<Option<&str>> = trials
            .iter()
            .filter(|t| t.stimulus == s)
            .map(|t| rules_of(&levels_of(&factors, t)))
            .collect();
        keys.sort_unstable();
        keys.dedup();
        for key in keys {
            let timeline =
                timeline_arg::load_with_rules(&file, access, key.map(|k| rule_sets[k].clone()))?;
            let character = timeline_arg::character_index(&timeline, stimulus.character.as_deref())
                .map_err(|e| {
                    CliError::input(format!(
                        "{}: stimulus `{}`: {e}",
                        shown(path),
                        stimulus.name.0
                    ))
                })?;
            stimuli.insert(
                (s, key.unwrap_or_default().to_owned()),
                Stimulus {
                    timeline,
                    character,
                },
            );
        }
    }
    #[derive(serde::Serialize)]
    struct DesignJson<'a> {
        version: u32,
        mien: String,
        design: &'a Design,
        factors: Vec<&'a str>,
        trials: &'a [Trial],
    }
    let mut design_json = serde_json::to_string_pretty(&DesignJson {
        version: 1,
        mien: mien_version(),
        design: &design,
        factors: factors.iter().map(|f| f.name.0.as_str()).collect(),
        trials: &trials,
    })
    .map_err(CliError::internal)?;
    design_json.push('\n');
    let fingerprint = sha256_hex(format!("{design_json}{fingerprint_text}").as_bytes());
    Ok(Resolved {
        design,
        factors,
        trials,
        stimuli,
        fingerprint,
        design_json,
    })
}

fn levels_of<'a>(factors: &'a [Factor], trial: &Trial) -> Vec<&'a Level> {
    trial
        .levels
        .iter()
        .zip(factors)
        .map(|(&l, f)| &f.levels[l])
        .collect()
}

fn mien_version() -> String {
    format!("mien {}", env!("CARGO_PKG_VERSION"))
}

/// The stimulus of `trial` with its levels applied: their envelopes added, the gaze
/// replaced where a level sets `direct_gaze`. Returns the timeline and the character.
fn trial_timeline(resolved: &Resolved, trial: &Trial) -> (Timeline, usize) {
    let levels = levels(resolved, trial);
    let key = rules_of(&levels).unwrap_or_default().to_owned();
    let stimulus = &resolved.stimuli[&(trial.stimulus, key)];
    let mut timeline = stimulus.timeline.clone();
    let duration = timeline.duration_s;
    let seed = gaze_seed(resolved, stimulus);
    let character = &mut timeline.characters[stimulus.character];
    for level in &levels {
        for d in &level.dampen {
            let mut curve = Curve::new(1);
            curve.push(0.0, Ease::Hold, &[d.gain.0]);
            let regions = d
                .regions
                .iter()
                .fold(mien_core::RegionSet::EMPTY, |set, r| set.union(r.set()));
            character.envelopes.push(Envelope {
                layer: d.layer,
                regions,
                curve,
            });
        }
        if let Some(direct) = level.direct_gaze {
            let model = character
                .gaze
                .as_ref()
                .map_or_else(GazeModel::builtin, |g| g.model().clone());
            character.gaze = Some(Gaze::constant(&model, seed, direct.0, duration));
        }
    }
    (timeline, stimulus.character)
}

/// The render style of a trial: the last factor's level that sets one, else the design's.
fn style_of(resolved: &Resolved, trial: &Trial) -> mien_render::Style {
    levels(resolved, trial)
        .iter()
        .rev()
        .find_map(|l| l.style)
        .unwrap_or(resolved.design.render.style)
        .style()
}

/// The gaze seed of a stimulus: its character's gaze track's, else the design's.
fn gaze_seed(resolved: &Resolved, stimulus: &Stimulus) -> u64 {
    stimulus.timeline.characters[stimulus.character]
        .gaze
        .as_ref()
        .map_or(resolved.design.seed, |g| g.seed)
}

/// The tag columns of a trial: trial, stimulus, each factor's level.
fn tags(resolved: &Resolved, trial: &Trial) -> Vec<(String, String)> {
    let mut tags = vec![
        ("trial".to_owned(), trial.id.clone()),
        (
            "stimulus".to_owned(),
            resolved.design.stimuli[trial.stimulus].name.0.clone(),
        ),
    ];
    for (f, level) in resolved.factors.iter().zip(levels(resolved, trial)) {
        tags.push((f.name.0.clone(), level.name.0.clone()));
    }
    tags
}

/// Writes one trial's files.
fn write_trial(
    batch: &Batch,
    resolved: &Resolved,
    trial: &Trial,
    renderer: Option<&Renderer>,
    access: &FileAccess,
) -> Result<(), CliError> {
    let (timeline, index) = trial_timeline(resolved, trial);
    let extra = ExtraColumns {
        tags: tags(resolved, trial),
        layers: true,
        gaze: true,
    };
    let outputs = &resolved.design.outputs;
    let renderer = renderer.filter(|_| {
        outputs
            .iter()
            .any(|o| matches!(o, Output::Frames | Output::Render))
    });
    batch.write_item(&trial_folder(trial), |out| {
        out.write_with("channels.csv", |w| {
            play::write_csv_with(w, &timeline, index, timeline.fps, &extra)
        })?;
        if outputs.contains(&Output::Glb) {
            let character = &timeline.characters[index];
            let face = face_arg::load_for(character, None, &[], access)?;
            let frames = crate::bake::frames(&timeline, index);
            let glb = mien_rig::bake_with_eyes(
                &face.face,
                &face.binding,
                &frames,
                timeline.fps,
                &character.name,
                face.eye_turns(),
            )
            .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
            out.write("animation.glb", &glb)?;
        }
        if let Some(renderer) = renderer {
            let character = &timeline.characters[index];
            let face = face_arg::load_for(character, None, &[], access)?;
            let scene = render::load_scene(renderer, &face)?;
            let view = View::square(style_of(resolved, trial), resolved.design.render.size);
            render::render_frames(&timeline, &[index], renderer, &[scene], &view, out, &[])?;
            if outputs.contains(&Output::Render)
                && !render::encode_movie(&timeline, out, "movie.mp4")?
            {
                return Err(CliError::internal("ffmpeg is needed for movie.mp4"));
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// The trials in a random order fixed by the design's seed (Fisher–Yates).
fn shuffled(resolved: &Resolved) -> Vec<&Trial> {
    let mut order: Vec<&Trial> = resolved.trials.iter().collect();
    let mut rng = SplitMix64::new(resolved.design.seed, 3);
    for i in (1..order.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
    order
}

/// `conditions.csv`: one row per trial in a seeded random order, for PsychoPy's loops
/// and jsPsych's timeline variables.
fn write_conditions(w: &mut dyn Write, resolved: &Resolved) -> std::io::Result<()> {
    let mut header = String::from("trial,stimulus");
    for f in &resolved.factors {
        let _ = write!(header, ",{}", csv_field(&f.name.0));
    }
    header.push_str(",movie,log\n");
    w.write_all(header.as_bytes())?;
    let movie = resolved.design.outputs.contains(&Output::Render);
    for trial in shuffled(resolved) {
        let mut row = String::new();
        for (k, (_, v)) in tags(resolved, trial).iter().enumerate() {
            if k > 0 {
                row.push(',');
            }
            row.push_str(&csv_field(v));
        }
        let folder = trial_folder(trial);
        if movie {
            let _ = write!(row, ",{folder}/movie.mp4");
        } else {
            row.push(',');
        }
        let _ = writeln!(row, ",{folder}/channels.csv");
        w.write_all(row.as_bytes())?;
    }
    Ok(())
}

/// `manifest.csv`: one row per trial in design order with its files and their SHA-256.
fn write_manifest(
    w: &mut dyn Write,
    resolved: &Resolved,
    records: &[Vec<ItemFile>],
) -> std::io::Result<()> {
    let mut header = String::from("index,trial,stimulus");
    for f in &resolved.factors {
        let _ = write!(header, ",{}", csv_field(&f.name.0));
    }
    header.push_str(",log,log_sha256,glb,glb_sha256,movie,movie_sha256,frames,frames_sha256,mien_version,rule_set,design_seed,gaze_seed\n");
    w.write_all(header.as_bytes())?;
    for (trial, files) in resolved.trials.iter().zip(records) {
        let mut row = format!("{}", trial.index);
        for (_, v) in tags(resolved, trial) {
            let _ = write!(row, ",{}", csv_field(&v));
        }
        let folder = trial_folder(trial);
        for name in ["channels.csv", "animation.glb", "movie.mp4"] {
            match files.iter().find(|f| f.path == name) {
                Some(f) => {
                    let _ = write!(row, ",{folder}/{name},{}", f.sha256);
                }
                None => row.push_str(",,"),
            }
        }
        let frames: Vec<&ItemFile> = files
            .iter()
            .filter(|f| f.path.starts_with("frames/"))
            .collect();
        if frames.is_empty() {
            row.push_str(",,");
        } else {
            let list: String = frames
                .iter()
                .map(|f| format!("{} {}\n", f.sha256, f.path))
                .collect();
            let _ = write!(row, ",{folder}/frames/,{}", sha256_hex(list.as_bytes()));
        }
        let levels = levels(resolved, trial);
        let key = rules_of(&levels).unwrap_or_default().to_owned();
        let stimulus = &resolved.stimuli[&(trial.stimulus, key)];
        let _ = writeln!(
            row,
            ",{},{},{},{}",
            csv_field(&mien_version()),
            csv_field(stimulus.timeline.rules.name()),
            resolved.design.seed,
            gaze_seed(resolved, stimulus)
        );
        w.write_all(row.as_bytes())?;
    }
    Ok(())
}

/// `--dry-run`: the trials as CSV on standard output, with their shard and state.
fn dry_run(resolved: &Resolved, out: &Path, shard: Option<Shard>) -> Result<(), CliError> {
    let (shard, _) = Shard::resolve(shard)?;
    let mut text = String::from("index,trial,stimulus");
    for f in &resolved.factors {
        let _ = write!(text, ",{}", csv_field(&f.name.0));
    }
    text.push_str(",in_this_shard,done\n");
    let batch = Batch::existing(out, "experiment", &resolved.fingerprint);
    for trial in &resolved.trials {
        let _ = write!(text, "{}", trial.index);
        for (_, v) in tags(resolved, trial) {
            let _ = write!(text, ",{}", csv_field(&v));
        }
        let done = batch
            .as_ref()
            .is_some_and(|b| b.complete(&trial_folder(trial)).is_some());
        let _ = writeln!(
            text,
            ",{},{}",
            u8::from(shard.contains(trial.index)),
            u8::from(done)
        );
    }
    write_stdout(&text)?;
    eprintln!(
        "mien: experiment {}: {} trials; nothing written (--dry-run)",
        resolved.design.name,
        resolved.trials.len()
    );
    Ok(())
}
