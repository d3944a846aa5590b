//! Loading the timeline a command names, with its warnings on standard error.

use std::path::Path;

use mien_files::FileAccess;
use mien_timeline::{LoadOptions, Timeline, TimelineError};

use crate::error::CliError;
use crate::rules_arg;

/// Loads the timeline at `path` and every file it names through `access` (so a sandbox
/// holds for all of them), printing its warnings; every problem becomes one error line.
/// `rules` (a command's `--rules NAME|FILE`) replaces the timeline's own rule set.
pub fn load(path: &Path, rules: Option<&Path>, access: &FileAccess) -> Result<Timeline, CliError> {
    let options = LoadOptions {
        access: access.clone(),
        rules: match rules {
            Some(value) => Some(rules_arg::load(Some(value), access)?),
            None => None,
        },
    };
    match Timeline::load_with(path, &options) {
        Ok(loaded) => {
            for w in &loaded.warnings {
                eprintln!("mien: warning: {w}");
            }
            Ok(loaded.timeline)
        }
        Err(TimelineError { problems }) => {
            let lines: Vec<String> = problems.iter().map(ToString::to_string).collect();
            Err(CliError::input(lines.join("\nmien: error: ")))
        }
    }
}

/// The index of the character `name`, or the first one.
pub fn character_index(timeline: &Timeline, name: Option<&str>) -> Result<usize, CliError> {
    match name {
        None => Ok(0),
        Some(name) => timeline.character(name).map(|(i, _)| i).ok_or_else(|| {
            let known: Vec<&str> = timeline
                .characters
                .iter()
                .map(|c| c.name.as_str())
                .collect();
            CliError::input(format!(
                "no character `{}` in the timeline (it has: {})",
                mien_core::quote_token(name),
                known.join(", ")
            ))
        }),
    }
}

/// The indices of the characters `names` (in the timeline's order), or of every
/// character when `names` is empty.
pub fn character_indices(timeline: &Timeline, names: &[String]) -> Result<Vec<usize>, CliError> {
    if names.is_empty() {
        return Ok((0..timeline.characters.len()).collect());
    }
    let mut picked = Vec::new();
    for name in names {
        let index = character_index(timeline, Some(name))?;
        if !picked.contains(&index) {
            picked.push(index);
        }
    }
    picked.sort_unstable();
    Ok(picked)
}

/// Where each picked character's files go in an output folder: the root for a single
/// character, else a subfolder named after the character (`Ana/`), made safe as a file
/// name and unique.
pub fn output_prefixes(timeline: &Timeline, picked: &[usize]) -> Vec<String> {
    if picked.len() == 1 {
        return vec![String::new()];
    }
    let mut used = std::collections::BTreeSet::new();
    picked
        .iter()
        .map(|&i| {
            let name = &timeline.characters[i].name;
            let mut slug: String = name
                .chars()
                .map(|c| {
                    if c.is_alphanumeric() || c == '-' || c == '_' {
                        c
                    } else {
                        '_'
                    }
                })
                .take(64)
                .collect();
            if slug.is_empty() || slug.starts_with('.') {
                slug = format!("character_{}", i + 1);
            }
            let mut unique = slug.clone();
            let mut k = 2;
            while !used.insert(unique.clone()) {
                unique = format!("{slug}_{k}");
                k += 1;
            }
            format!("{unique}/")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use mien_timeline::Character;

    #[test]
    fn several_characters_get_safe_unique_folders() {
        let mut timeline = Timeline::from_text(
            "t.ron",
            r#"(version: 1, duration_s: 1, characters: [(name: "A")])"#,
            std::path::Path::new("."),
            std::path::Path::new("t.ron"),
        )
        .unwrap()
        .timeline;
        for name in ["Ana", "../etc", "Ana", ""] {
            timeline.characters.push(Character::new(name));
        }
        assert_eq!(output_prefixes(&timeline, &[0]), vec![String::new()]);
        assert_eq!(
            output_prefixes(&timeline, &[0, 1, 2, 3, 4]),
            vec!["A/", "Ana/", "___etc/", "Ana_2/", "character_5/"]
        );
        assert_eq!(
            character_indices(&timeline, &[]).unwrap(),
            vec![0, 1, 2, 3, 4]
        );
        assert_eq!(
            character_indices(&timeline, &["Ana".to_owned(), "A".to_owned()]).unwrap(),
            vec![0, 1]
        );
        assert!(character_indices(&timeline, &["Zed".to_owned()]).is_err());
    }
}
