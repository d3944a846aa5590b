//! What the studio shows, loaded from disk: the face, the timeline's character and the
//! rule sets to pick from (the built-in ones and the rule files beside the timeline),
//! reloaded when one of those files changes.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use mien_core::{BUILTIN_RULE_SETS, BlendMode, RuleSet};
use mien_files::{FileAccess, shown};
use mien_rig::RigBinding;
use mien_timeline::Timeline;

use crate::error::CliError;
use crate::face_arg;
use crate::{rules_arg, timeline_arg};

/// What `mien studio` was asked to show.
#[derive(Debug, Clone)]
pub struct Sources {
    /// The timeline, if any.
    pub timeline: Option<PathBuf>,
    /// The character of the timeline to show (default: the first).
    pub character: Option<String>,
    /// The face (else the character's, else the shipped head).
    pub face: Option<PathBuf>,
    /// Rig maps that replace the shipped ones and the character's.
    pub maps: Vec<PathBuf>,
    /// A rule set to pick first (a built-in name or a file).
    pub rules: Option<PathBuf>,
    /// How files are read.
    pub access: FileAccess,
}

/// The face the page draws: its glTF bytes (served as `/face`) and its binding.
pub struct StudioFace {
    /// The face's name in messages.
    pub label: String,
    /// The binary glTF the page loads: the face as mien draws it ([`mien_render::plain_glb`]).
    pub glb: Vec<u8>,
    /// Channels to morph weights.
    pub binding: RigBinding,
}

/// One rule set the page can pick.
#[derive(Debug, Clone)]
pub struct RuleChoice {
    /// How the picker shows it.
    pub label: String,
    /// The rule set.
    pub rules: RuleSet,
    /// Why the file behind it no longer reads, when it does not (the last good set stays).
    pub error: Option<String>,
}

/// The timeline, its character and the rule sets, as last read from disk.
pub struct Content {
    /// The timeline, with only the shown character left in it.
    pub timeline: Option<Timeline>,
    /// The rule sets to pick from; the first is picked at the start.
    pub rule_sets: Vec<RuleChoice>,
    /// Files whose change reloads the content, with their modification times.
    watched: Vec<(PathBuf, Option<SystemTime>)>,
}

/// Loads the face of `sources` (the character's own when the timeline names one).
pub fn load_face(sources: &Sources, timeline: Option<&Timeline>) -> Result<StudioFace, CliError> {
    let bound = match timeline.and_then(|t| t.characters.first()) {
        Some(character) => face_arg::load_for(
            character,
            sources.face.as_deref(),
            &sources.maps,
            &sources.access,
        )?,
        None => face_arg::load(
            sources.face.as_deref(),
            None,
            &sources.maps,
            &sources.access,
        )?,
    };
    // The page shows the face as mien draws it (upright, decoded, textured), so it
    // needs no glTF extension of its own and a file beside a .gltf is read here.
    let glb = mien_render::plain_glb(&bound.face, &bound.binding)
        .map_err(|e| CliError::input(format!("{}: {e}", bound.source.label())))?;
    Ok(StudioFace {
        label: bound.source.label(),
        glb,
        binding: bound.binding,
    })
}

impl Content {
    /// Reads the timeline (keeping only the chosen character) and lists the rule sets.
    pub fn load(sources: &Sources) -> Result<Content, CliError> {
        let mut watched = Vec::new();
        let timeline = match &sources.timeline {
            None => None,
            Some(path) => {
                // `--rules` replaces the timeline's rule set, as in `mien play --rules`.
                let mut timeline =
                    timeline_arg::load(path, sources.rules.as_deref(), &sources.access)?;
                let index = timeline_arg::character_index(&timeline, sources.character.as_deref())?;
                let character = timeline.characters.swap_remove(index);
                timeline.characters = vec![character];
                watched.push(path.clone());
                let rules_file = PathBuf::from(timeline.rules.name());
                if rules_file.is_file() {
                    watched.push(rules_file);
                }
                Some(timeline)
            }
        };
        let mut rule_sets = Vec::new();
        if let Some(t) = &timeline {
            rule_sets.push(RuleChoice {
                label: format!("the timeline's ({})", short_name(t.rules.name())),
                rules: t.rules.clone(),
                error: None,
            });
        }
        if let Some(value) = sources.rules.as_ref().filter(|_| timeline.is_none()) {
            rule_sets.push(RuleChoice {
                label: format!("--rules {}", short_name(&value.to_string_lossy())),
                rules: rules_arg::load(Some(value), &sources.access)?,
                error: None,
            });
            if value.is_file() {
                watched.push(value.clone());
            }
        }
        for (name, _, _) in BUILTIN_RULE_SETS {
            rule_sets.push(RuleChoice {
                label: name.to_owned(),
                rules: RuleSet::builtin(name).expect("a built-in set"),
                error: None,
            });
        }
        for file in rule_files_beside(sources) {
            watched.push(file.clone());
            // Other RON files (timelines, maps) are not rule sets; they are left out.
            if let Ok(text) = sources.access.read_text(&file, "the rule file")
                && let Ok(rules) = RuleSet::from_ron(&shown(&file), &text)
            {
                rule_sets.push(RuleChoice {
                    label: short_name(&shown(&file)),
                    rules,
                    error: None,
                });
            }
        }
        if let Some(dir) = folder_of(sources) {
            watched.push(dir);
        }
        watched.sort();
        watched.dedup();
        let watched = watched
            .into_iter()
            .map(|p| (p.clone(), modified(&p)))
            .collect();
        Ok(Content {
            timeline,
            rule_sets,
            watched,
        })
    }

    /// The files (and the folder) whose change reloads this, with their times as read.
    pub fn watched(&self) -> Watched {
        Watched(self.watched.clone())
    }

    /// Takes over `previous`'s rule sets that are gone from this reading because their
    /// file no longer parses: the last good set stays, with the file's error.
    pub fn keep_broken_rule_files(&mut self, previous: &Content, sources: &Sources) {
        for old in &previous.rule_sets {
            if self.rule_sets.iter().any(|c| c.label == old.label) {
                continue;
            }
            let Some(file) = rule_files_beside(sources)
                .into_iter()
                .find(|f| short_name(&shown(f)) == old.label)
            else {
                continue;
            };
            let error = match sources.access.read_text(&file, "the rule file") {
                Err(e) => e.to_string(),
                Ok(text) => match RuleSet::from_ron(&shown(&file), &text) {
                    Err(e) => e.to_string(),
                    Ok(_) => continue,
                },
            };
            self.rule_sets.push(RuleChoice {
                label: old.label.clone(),
                rules: old.rules.clone(),
                error: Some(error),
            });
        }
    }

    /// The blend of the timeline's tracks (`eu` without a timeline).
    pub fn blend(&self) -> BlendMode {
        self.timeline.as_ref().map_or(BlendMode::Eu, |t| t.blend)
    }
}

/// Files and their modification times as last seen.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Watched(Vec<(PathBuf, Option<SystemTime>)>);

impl Watched {
    /// Whether a file (or the folder's list of files) changed since it was seen.
    pub fn changed(&self) -> bool {
        self.0.iter().any(|(p, when)| modified(p) != *when)
    }

    /// Takes the files' modification times as seen now (after a reload that failed, so
    /// the same broken files are not read again until they change once more).
    pub fn mark_seen(&mut self) {
        for (path, when) in &mut self.0 {
            *when = modified(path);
        }
    }
}

/// The folder whose rule files the picker lists: the timeline's, else the `--rules` file's.
fn folder_of(sources: &Sources) -> Option<PathBuf> {
    let anchor = sources
        .timeline
        .as_ref()
        .or(sources.rules.as_ref().filter(|p| p.is_file()))?;
    let dir = anchor.parent().unwrap_or(Path::new("."));
    Some(if dir.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        dir.to_path_buf()
    })
}

/// The `.ron` files in the picker's folder other than the timeline, sorted by name.
fn rule_files_beside(sources: &Sources) -> Vec<PathBuf> {
    let Some(dir) = folder_of(sources) else {
        return Vec::new();
    };
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("ron")) && p.is_file())
        .filter(|p| Some(p) != sources.timeline.as_ref())
        .collect();
    files.sort();
    files
}

/// The last part of a path (the whole of a built-in set's name).
fn short_name(name: &str) -> String {
    Path::new(name)
        .file_name()
        .map_or_else(|| name.to_owned(), |n| n.to_string_lossy().into_owned())
}

/// When `path` was last modified, if it can be read.
fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}
