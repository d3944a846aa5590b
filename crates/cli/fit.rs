//! `mien fit`: a rule set's nominal values fitted to target faces by least squares.

use std::fmt::Write as _;
use std::path::PathBuf;

use mien_core::{DEFAULT_RIDGE, Fit, RuleSet, fit, fit_header, targets_from_csv, targets_from_ron};
use mien_files::shown;
use serde::Serialize;

use crate::error::CliError;
use crate::{atomic_file, input_file, rules_arg, write_stdout};

/// Arguments of `mien fit`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Fit a rule set's nominal values to target faces (least squares) and write the new rule file",
    long_about = "Fit a rule set's nominal values to target faces and write the new rule file.\n\n\
Equation 2 (output = nominal value x MIN(memberships)), summed per channel, is linear in the nominal values once \
the memberships are known, so the fit is weighted least squares: it keeps the base's rules, memberships and \
emotions and solves each rule's nominal value so that the Expression Units reproduce the targets, regularised \
towards the base's value (ridge), clamped to -100..100 and rounded to 0.01. Rules no target reaches keep their value.\n\n\
TARGETS is RON (`.ron`) or CSV (`.csv`): rows of an emotion point or a mix, the wanted channel values and an \
optional weight (see the README). The table (or JSON) on standard output gives each channel's RMSE before and \
after the fit and its leave-one-out RMSE (each row predicted by a fit without it).",
    after_help = "Examples:\n  mien fit assets/rules/perceptual-targets.ron --rules assets/rules/perceptual-base.ron \
--out assets/rules/perceptual.ron --force\n  mien fit ratings.csv --rules perceptual --out my-study.ron --format json"
)]
pub struct FitArgs {
    /// The targets: RON or CSV rows of a state and the channel values wanted there.
    #[arg(value_name = "TARGETS")]
    targets: PathBuf,

    /// The base: a built-in rule set by name (`perceptual`, `arya2009`) or a rule file.
    /// Its rules, memberships and emotions are kept; only nominal values change.
    #[arg(long, value_name = "NAME|FILE")]
    rules: PathBuf,

    /// Where to write the fitted rule file.
    #[arg(long, value_name = "NEW.ron")]
    out: PathBuf,

    /// Replace the --out file if it exists.
    #[arg(long)]
    force: bool,

    /// The ridge λ (> 0): how strongly nominal values are held to the base's.
    #[arg(long, value_name = "LAMBDA", default_value_t = DEFAULT_RIDGE)]
    ridge: f64,

    /// Output format of the report.
    #[arg(long, value_enum, default_value_t)]
    format: FitFormat,
}

/// The report's formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum FitFormat {
    /// Aligned columns for people; values rounded.
    #[default]
    Table,
    /// JSON with full-precision values.
    Json,
}

/// Runs `mien fit`.
pub fn run(args: FitArgs, access: &mien_files::FileAccess) -> Result<(), CliError> {
    let base = rules_arg::load(Some(&args.rules), access)?;
    let text = input_file::read_text(access, &args.targets, "the targets file")?;
    let name = shown(&args.targets);
    let extension = args
        .targets
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let rows = match extension.as_deref() {
        Some("csv") => targets_from_csv(&name, &text, base.emotions()),
        Some("ron") => targets_from_ron(&name, &text, base.emotions()),
        _ => {
            return Err(CliError::input(format!(
                "{name}: a targets file is RON (.ron) or CSV (.csv), named so"
            )));
        }
    }
    .map_err(CliError::input)?;
    access.check_write(&args.out).map_err(CliError::input)?;
    if std::fs::symlink_metadata(&args.out).is_ok() && !args.force {
        return Err(CliError::input(format!(
            "{} exists; mien does not overwrite it without --force",
            shown(&args.out)
        )));
    }
    eprintln!(
        "mien: fitting {} rules of `{}` to {} rows of {name} (ridge {})",
        base.rules().len(),
        base.name(),
        rows.len(),
        args.ridge
    );
    let fitted = fit(&base, &rows, args.ridge, true).map_err(CliError::input)?;
    let header = fit_header(&name, &shown(&args.rules), args.ridge);
    let file = fitted.rules.to_ron(&header);
    // The written file must read back as the fitted set; anything else is a bug.
    let back = RuleSet::from_ron(&shown(&args.out), &file).map_err(CliError::internal)?;
    if back != fitted.rules {
        return Err(CliError::internal(
            "the fitted rule file does not read back as the fitted set",
        ));
    }
    atomic_file::replace(&args.out, file.as_bytes())?;
    eprintln!(
        "mien: wrote {} ({} rules fitted, {} at the -100..100 bound)",
        shown(&args.out),
        fitted.fitted_rules,
        fitted.clamped_rules
    );
    match args.format {
        FitFormat::Table => write_stdout(&table(&fitted)),
        FitFormat::Json => write_stdout(&json(&fitted, &base)),
    }
}

/// The report for people: one row per channel, then all together.
fn table(fit: &Fit) -> String {
    let mut out = format!(
        "{:<30} {:>5} {:>12} {:>12} {:>14}\n",
        "channel", "rows", "rmse before", "rmse after", "leave-one-out"
    );
    let loo = |v: Option<f64>| v.map_or_else(|| "-".to_owned(), |v| format!("{v:.2}"));
    for c in &fit.channels {
        let _ = writeln!(
            out,
            "{:<30} {:>5} {:>12.2} {:>12.2} {:>14}",
            c.channel.name(),
            c.rows,
            c.rmse_before,
            c.rmse_after,
            loo(c.rmse_leave_one_out)
        );
    }
    let _ = writeln!(
        out,
        "{:<30} {:>5} {:>12.2} {:>12.2} {:>14}",
        "all",
        "",
        fit.overall.rmse_before,
        fit.overall.rmse_after,
        loo(fit.overall.rmse_leave_one_out)
    );
    out
}

/// The report as JSON, full precision.
fn json(fit: &Fit, base: &RuleSet) -> String {
    #[derive(Serialize)]
    struct Row<'a> {
        channel: &'a str,
        rows: usize,
        rmse_before: f64,
        rmse_after: f64,
        rmse_leave_one_out: Option<f64>,
    }
    #[derive(Serialize)]
    struct Report<'a> {
        base: &'a str,
        rules: usize,
        fitted_rules: usize,
        clamped_rules: usize,
        channels: Vec<Row<'a>>,
        overall: Row<'a>,
    }
    let report = Report {
        base: base.name(),
        rules: base.rules().len(),
        fitted_rules: fit.fitted_rules,
        clamped_rules: fit.clamped_rules,
        channels: fit
            .channels
            .iter()
            .map(|c| Row {
                channel: c.channel.name(),
                rows: c.rows,
                rmse_before: c.rmse_before,
                rmse_after: c.rmse_after,
                rmse_leave_one_out: c.rmse_leave_one_out,
            })
            .collect(),
        overall: Row {
            channel: "all",
            rows: fit.channels.iter().map(|c| c.rows).sum(),
            rmse_before: fit.overall.rmse_before,
            rmse_after: fit.overall.rmse_after,
            rmse_leave_one_out: fit.overall.rmse_leave_one_out,
        },
    };
    let mut text = serde_json::to_string_pretty(&report).expect("the report serialises");
    text.push('\n');
    text
}
