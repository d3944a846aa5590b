//! The `--rules FILE` option: the embedded default rule set or a user's file.

use std::path::Path;

use mien_core::RuleSet;
use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::input_file;

/// The rule set at `path`, or the embedded default when there is none.
pub fn load(path: Option<&Path>, access: &FileAccess) -> Result<RuleSet, CliError> {
    let Some(path) = path else {
        return Ok(RuleSet::arya2009());
    };
    let text = input_file::read_text(access, path, "the rule file")?;
    RuleSet::from_ron(&shown(path), &text).map_err(CliError::input)
}
