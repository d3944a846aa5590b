//! The `--rules NAME|FILE` option: a built-in rule set by name, or a user's file.

use std::path::Path;

use mien_core::{DEFAULT_RULE_SET, RuleSet, names_builtin_rule_set};
use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::input_file;

/// The rule set `value` names (a built-in set or a file), or the default when there is none.
pub fn load(value: Option<&Path>, access: &FileAccess) -> Result<RuleSet, CliError> {
    let Some(path) = value else {
        return Ok(RuleSet::builtin(DEFAULT_RULE_SET).expect("the default set is built in"));
    };
    let text = path.to_string_lossy();
    if names_builtin_rule_set(&text) {
        return RuleSet::builtin(&text).ok_or_else(|| {
            CliError::input(format!(
                "--rules: no built-in rule set is called `{}` (built in: {}; a file needs a path \
                 separator or the .ron extension, e.g. ./{}.ron)",
                mien_core::quote_token(&text),
                RuleSet::builtin_names(),
                mien_core::quote_token(&text)
            ))
        });
    }
    let text = input_file::read_text(access, path, "the rule file")?;
    RuleSet::from_ron(&shown(path), &text).map_err(CliError::input)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_files() {
        let access = FileAccess::unrestricted();
        assert_eq!(load(None, &access).unwrap(), RuleSet::perceptual());
        assert_eq!(
            load(Some(Path::new("arya2009")), &access).unwrap(),
            RuleSet::arya2009()
        );
        let err = load(Some(Path::new("paper")), &access).unwrap_err();
        assert!(
            err.to_string().contains("built in: arya2009, perceptual"),
            "{err}"
        );
        assert_eq!(err.exit_code(), 2);
    }
}
