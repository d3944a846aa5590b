//! The `--format` option every command that prints data shares.

/// The format of a command's output on standard output (or in `--out`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum OutputFormat {
    /// Aligned columns for people; values rounded.
    #[default]
    Table,
    /// JSON with full-precision values.
    Json,
    /// One header row and numeric rows, full precision.
    Csv,
}
