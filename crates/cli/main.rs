//! `mien`: perceptually valid faces for game and research characters.

mod atomic_file;
mod audio_fallback_arg;
mod bake;
mod batch_items;
mod check;
mod error;
mod eval;
mod experiment;
mod experiment_design;
mod face_arg;
mod fit;
mod fps_arg;
mod input_file;
mod lines;
mod lines_csv;
mod lines_formats;
mod lines_render;
mod lines_summary;
mod lipsync;
mod lipsync_frames;
mod ordered_json;
mod output_folder;
mod output_format;
mod play;
mod quiet_device_select;
mod render;
mod rig;
mod rules_arg;
mod shard;
mod studio;
mod timeline_arg;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use mien_files::{FileAccess, Sandbox};

use crate::error::CliError;

/// The command line.
#[derive(Debug, Parser)]
#[command(
    name = "mien",
    version,
    about = "Perceptually valid faces for game and research characters"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,

    /// Read and write nothing outside DIR (paths are resolved and links followed before
    /// the check): for timelines and files that come from someone else.
    #[arg(long, value_name = "DIR", global = true)]
    sandbox: Option<PathBuf>,
}

/// The exit codes, shown in every command's help.
const EXIT_CODES: &str = "Exit codes: 0 success (warnings allowed); 1 the run failed (mien itself or the machine: \
a full disk, no graphics adapter); 2 bad input or usage (a file, a value or an argument; the message names it).";

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    // Each command's help text lives on its argument struct; the main job comes first.
    Render(render::RenderArgs),
    Eval(eval::EvalArgs),
    Fit(fit::FitArgs),
    Lipsync(lipsync::LipsyncArgs),
    Play(play::PlayArgs),
    Check(check::CheckArgs),
    Bake(bake::BakeArgs),
    Lines(lines::LinesArgs),
    Rig(rig::RigArgs),
    Experiment(experiment::ExperimentArgs),
    Studio(studio::StudioArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    let access = match &cli.sandbox {
        None => FileAccess::unrestricted(),
        Some(dir) => FileAccess::sandboxed(
            Sandbox::new(dir).map_err(|e| CliError::input(format!("--sandbox: {e}")))?,
        ),
    };
    match cli.command {
        Command::Eval(args) => eval::run(args, &access),
        Command::Fit(args) => fit::run(args, &access),
        Command::Lipsync(args) => lipsync::run(args, &access),
        Command::Play(args) => play::run(args, &access),
        Command::Check(args) => check::run(args, &access),
        Command::Bake(args) => bake::run(args, &access),
        Command::Lines(args) => lines::run(args, &access),
        Command::Render(args) => render::run(args, &access),
        Command::Rig(args) => rig::run(args, &access),
        Command::Experiment(args) => experiment::run(args, &access),
        Command::Studio(args) => studio::run(args, &access),
    }
}

/// The command line's definition, with the exit codes in every command's help.
fn command() -> clap::Command {
    fn with_exit_codes(c: clap::Command) -> clap::Command {
        let text = match c.get_after_help() {
            Some(help) => format!("{help}\n\n{EXIT_CODES}"),
            None => EXIT_CODES.to_owned(),
        };
        c.after_help(text).mut_subcommands(with_exit_codes)
    }
    with_exit_codes(Cli::command())
}

fn main() -> ExitCode {
    quiet_device_select::apply();
    let cli = match command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m))
    {
        Ok(cli) => cli,
        Err(err) => return report_usage_error(err),
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("mien: error: {err}");
            ExitCode::from(err.exit_code() as u8)
        }
    }
}

/// Prints help and version as clap does; prints a usage error on one line, exit 2.
fn report_usage_error(err: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match err.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = err.print();
            if err.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            let rendered = err.render().to_string();
            let message: Vec<&str> = rendered
                .lines()
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect();
            let first = message.join(" ");
            let first = first.strip_prefix("error: ").unwrap_or(&first);
            eprintln!("mien: error: {first} (see `{}`)", help_command());
            ExitCode::from(2)
        }
    }
}

/// The help to point a usage error at: the subcommand's, when one was named.
fn help_command() -> String {
    let named = std::env::args()
        .nth(1)
        .filter(|a| Cli::command().find_subcommand(a).is_some());
    match named {
        Some(sub) => format!("mien {sub} --help"),
        None => "mien --help".to_owned(),
    }
}

/// Writes `text` to standard output; a closed pipe is not an error.
pub(crate) fn write_stdout(text: &str) -> Result<(), CliError> {
    write_stdout_with(|out| out.write_all(text.as_bytes()))
}

/// Streams to standard output through a buffer; a closed pipe is not an error.
pub(crate) fn write_stdout_with(
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    match fill(&mut out).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::internal(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}
