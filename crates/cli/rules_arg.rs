//! The `--rules FILE` option: the embedded default rule set or a user's file.

use std::path::Path;

use mien_core::RuleSet;

use crate::error::CliError;

/// The rule set at `path`, or the embedded default when there is none.
pub fn load(path: Option<&Path>) -> Result<RuleSet, CliError> {
    let Some(path) = path else {
        return Ok(RuleSet::arya2009());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("cannot read rule file {}: {e}", path.display())))?;
    RuleSet::from_ron(&path.display().to_string(), &text).map_err(CliError::input)
}
