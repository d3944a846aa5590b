//! `mien`: perceptually valid faces for game and research characters.

mod bake;
mod check;
mod error;
mod eval;
mod face_arg;
mod lipsync;
mod lipsync_frames;
mod ordered_json;
mod output_folder;
mod output_format;
mod play;
mod render;
mod rig;
mod rules_arg;
mod timeline_arg;

use std::io::Write as _;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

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
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    // Each command's help text lives on its argument struct; the main job comes first.
    Render(render::RenderArgs),
    Eval(eval::EvalArgs),
    Lipsync(lipsync::LipsyncArgs),
    Play(play::PlayArgs),
    Check(check::CheckArgs),
    Bake(bake::BakeArgs),
    Rig(rig::RigArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Eval(args) => eval::run(args),
        Command::Lipsync(args) => lipsync::run(args),
        Command::Play(args) => play::run(args),
        Command::Check(args) => check::run(args),
        Command::Bake(args) => bake::run(args),
        Command::Render(args) => render::run(args),
        Command::Rig(args) => rig::run(args),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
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
    use clap::CommandFactory;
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
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(CliError::internal(format!(
            "cannot write to standard output: {e}"
        ))),
    }
}
