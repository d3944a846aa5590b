//! The experiment design file (RON `version: 1`, or JSON for `.json`): stimuli, factors
//! with levels (or an explicit list of conditions), outputs; and the trials it makes.
//! `experiments/mouth-dampening.ron` is the commented example.

use mien_core::{LocatedError, RegionSet, ron_text};
use mien_timeline::Layer;
use serde::de::{self, Deserializer};
use serde::{Deserialize, Serialize};

use crate::error::CliError;

/// The design format's version.
pub const DESIGN_VERSION: u32 = 1;

/// The most trials one design may make.
pub const MAX_TRIALS: usize = 100_000;

/// A name that becomes part of a trial id and a folder name: letters, digits, `-`, `_`
/// and `.`, not starting with `.`, without `__` (which joins the parts of an id).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(transparent)]
pub struct Name(pub String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Name, D::Error> {
        let text = String::deserialize(d)?;
        let ok = !text.is_empty()
            && text.len() <= 64
            && !text.starts_with('.')
            && !text.contains("__")
            && text
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if ok {
            Ok(Name(text))
        } else {
            Err(de::Error::custom(format!(
                "`{}` is not a usable name: names are 1 to 64 letters, digits, `-`, `_` or `.`, \
                 not starting with `.` and without `__` (they become trial ids and folder names)",
                mien_core::quote_token(&text)
            )))
        }
    }
}

/// A gain, 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Gain(pub f64);

impl<'de> Deserialize<'de> for Gain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Gain, D::Error> {
        let g = f64::deserialize(d)?;
        if (0.0..=1.0).contains(&g) {
            Ok(Gain(g))
        } else {
            Err(de::Error::custom(format!("gain {g} is outside 0..1")))
        }
    }
}

/// A percentage, 0..100.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Percent(pub f64);

impl<'de> Deserialize<'de> for Percent {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Percent, D::Error> {
        let p = f64::deserialize(d)?;
        if (0.0..=100.0).contains(&p) {
            Ok(Percent(p))
        } else {
            Err(de::Error::custom(format!(
                "direct_gaze {p} is outside 0..100 (percent of time at the viewer)"
            )))
        }
    }
}

/// A region or region group's name.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(transparent)]
pub struct RegionName(pub String);

impl RegionName {
    /// The regions it names.
    pub fn set(&self) -> RegionSet {
        self.0.parse().unwrap_or(RegionSet::EMPTY)
    }
}

impl<'de> Deserialize<'de> for RegionName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<RegionName, D::Error> {
        let text = String::deserialize(d)?;
        match text.parse::<RegionSet>() {
            Ok(_) => Ok(RegionName(text)),
            Err(_) => Err(de::Error::custom(format!(
                "unknown region `{}` (expected one of: {})",
                mien_core::quote_token(&text),
                RegionSet::NAMES.join(", ")
            ))),
        }
    }
}

/// A render style's name: `realistic` or `drawing`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", rename = "style")]
pub enum StyleName {
    /// Lit and skin-toned.
    #[default]
    Realistic,
    /// Outlines, the expression's creases and flat tones.
    Drawing,
}

impl StyleName {
    /// The renderer's style.
    pub fn style(self) -> mien_render::Style {
        match self {
            StyleName::Realistic => mien_render::Style::Realistic,
            StyleName::Drawing => mien_render::Style::Drawing,
        }
    }
}

/// What each trial writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", rename = "output")]
pub enum Output {
    /// `channels.csv`, the tagged per-frame log (always written).
    Channels,
    /// `frames/`, the trial rendered as PNG images.
    Frames,
    /// `frames/` and `movie.mp4` with the voice (needs ffmpeg).
    Render,
    /// `animation.glb`, the face with the trial baked onto it.
    Glb,
}

/// One stimulus: a timeline and the character whose face is the stimulus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "stimulus")]
pub struct Stimulus {
    /// Its name (the first part of its trial ids).
    pub name: Name,
    /// The timeline, relative to the design file.
    pub timeline: String,
    /// The character (default: the timeline's first).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub character: Option<String>,
}

/// A constant dampening envelope a level adds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "dampen")]
pub struct Dampen {
    /// The layer it scales.
    pub layer: Layer,
    /// The regions it scales.
    pub regions: Vec<RegionName>,
    /// The gain, 0..1.
    pub gain: Gain,
}

/// One level of a factor (or one explicit condition).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "level")]
pub struct Level {
    /// Its name (a part of trial ids, the value of its factor's column).
    pub name: Name,
    /// Constant envelopes on top of the timeline's own.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub dampen: Vec<Dampen>,
    /// The percent of time at the viewer, replacing the character's gaze track.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direct_gaze: Option<Percent>,
    /// The render style.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub style: Option<StyleName>,
    /// A rule set: a built-in name or a file relative to the design.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rules: Option<String>,
}

/// A factor: a name and its levels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "factor")]
pub struct Factor {
    /// Its name (a column of every log).
    pub name: Name,
    /// Its levels, at least one.
    pub levels: Vec<Level>,
}

/// How trials are rendered.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "render")]
pub struct RenderSettings {
    /// The image's size in pixels (square).
    #[serde(default = "default_size")]
    pub size: u32,
    /// The style, unless a level sets one.
    #[serde(default)]
    pub style: StyleName,
}

fn default_size() -> u32 {
    256
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            size: default_size(),
            style: StyleName::default(),
        }
    }
}

fn default_outputs() -> Vec<Output> {
    vec![Output::Channels]
}

/// A design file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "design")]
pub struct Design {
    /// The format's version, 1.
    pub version: u32,
    /// The experiment's name.
    pub name: String,
    /// The seed of the conditions file's order and of gaze where a character has none.
    #[serde(default)]
    pub seed: u64,
    /// The stimuli, in order.
    pub stimuli: Vec<Stimulus>,
    /// The factors (a full factorial design).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub factors: Vec<Factor>,
    /// Explicit conditions instead of factors (one column, `condition`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub conditions: Option<Vec<Level>>,
    /// What each trial writes.
    #[serde(default = "default_outputs")]
    pub outputs: Vec<Output>,
    /// How trials are rendered.
    #[serde(default)]
    pub render: RenderSettings,
}

/// One trial: a stimulus and one level of each factor.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Trial {
    /// Its 0-based number in design order.
    pub index: usize,
    /// `stimulus__level__level`.
    pub id: String,
    /// The stimulus' index.
    pub stimulus: usize,
    /// Each factor's level index.
    pub levels: Vec<usize>,
}

impl Design {
    /// Reads a design from `text` (RON, or JSON when `json`); `name` names it in errors.
    pub fn parse(name: &str, text: &str, json: bool) -> Result<Design, CliError> {
        let design: Design = if json {
            serde_json::from_str(text).map_err(|e| {
                let message = e.to_string();
                let message = message
                    .rsplit_once(" at line ")
                    .map_or(message.as_str(), |(m, _)| m);
                CliError::input(LocatedError::new(
                    name,
                    e.line().max(1),
                    e.column().max(1),
                    message,
                ))
            })?
        } else {
            ron_text::parse(name, text).map_err(CliError::input)?
        };
        design.check(name)?;
        Ok(design)
    }

    /// The checks serde cannot make value by value.
    fn check(&self, name: &str) -> Result<(), CliError> {
        let fail = |m: String| Err(CliError::input(format!("{name}: {m}")));
        if self.version != DESIGN_VERSION {
            return fail(format!(
                "unsupported design version {}; this build reads version 1",
                self.version
            ));
        }
        if self.stimuli.is_empty() {
            return fail("a design has at least one stimulus".to_owned());
        }
        if self.conditions.is_some() && !self.factors.is_empty() {
            return fail(
                "a design has either `factors` (full factorial) or `conditions` (explicit), not both"
                    .to_owned(),
            );
        }
        if let Some(twice) = duplicate(self.stimuli.iter().map(|s| &s.name.0)) {
            return fail(format!("stimulus `{twice}` is listed twice"));
        }
        if let Some(twice) = duplicate(self.factors.iter().map(|f| &f.name.0)) {
            return fail(format!("factor `{twice}` is listed twice"));
        }
        for f in self.factor_list() {
            if f.levels.is_empty() {
                return fail(format!("factor `{}` has no levels", f.name.0));
            }
            if let Some(twice) = duplicate(f.levels.iter().map(|l| &l.name.0)) {
                return fail(format!("`{}` has level `{twice}` twice", f.name.0));
            }
            if is_reserved_column(&f.name.0) {
                return fail(format!(
                    "a factor may not be called `{}` (a column of its own in the logs, the manifest or the conditions file)",
                    f.name.0
                ));
            }
            for l in &f.levels {
                if l.dampen.iter().any(|d| d.regions.is_empty()) {
                    return fail(format!(
                        "level `{}` of `{}` dampens no region (give `regions: [...]`)",
                        l.name.0, f.name.0
                    ));
                }
            }
        }
        let count = self
            .factor_list()
            .iter()
            .try_fold(self.stimuli.len(), |n, f| n.checked_mul(f.levels.len()));
        match count {
            Some(n) if n <= MAX_TRIALS => Ok(()),
            _ => fail(format!(
                "the design makes more than {MAX_TRIALS} trials; split it"
            )),
        }
    }

    /// The factors, with explicit conditions as one factor called `condition`.
    pub fn factor_list(&self) -> Vec<Factor> {
        match &self.conditions {
            Some(levels) => vec![Factor {
                name: Name("condition".to_owned()),
                levels: levels.clone(),
            }],
            None => self.factors.clone(),
        }
    }

    /// Every trial in design order: stimuli outermost, then each factor, the last fastest.
    pub fn trials(&self) -> Vec<Trial> {
        let factors = self.factor_list();
        let per_stimulus: usize = factors.iter().map(|f| f.levels.len()).product();
        let mut trials = Vec::new();
        for (s, stimulus) in self.stimuli.iter().enumerate() {
            for k in 0..per_stimulus {
                let mut rest = k;
                let mut levels = vec![0; factors.len()];
                for (f, factor) in factors.iter().enumerate().rev() {
                    levels[f] = rest % factor.levels.len();
                    rest /= factor.levels.len();
                }
                let mut id = stimulus.name.0.clone();
                for (f, &l) in levels.iter().enumerate() {
                    id.push_str("__");
                    id.push_str(&factors[f].levels[l].name.0);
                }
                trials.push(Trial {
                    index: trials.len(),
                    id,
                    stimulus: s,
                    levels,
                });
            }
        }
        trials
    }
}

/// Whether `name` is a column the logs, `manifest.csv` or `conditions.csv` have anyway.
fn is_reserved_column(name: &str) -> bool {
    const FIXED: [&str; 14] = [
        "trial",
        "stimulus",
        "time",
        "index",
        "log",
        "glb",
        "movie",
        "frames",
        "mien_version",
        "rule_set",
        "design_seed",
        "gaze_seed",
        "in_this_shard",
        "done",
    ];
    FIXED.contains(&name)
        || name.ends_with("_sha256")
        || name == "LipAperture"
        || name.starts_with("viseme.")
        || name.starts_with("track.")
        || name.parse::<mien_core::Channel>().is_ok()
}

fn duplicate<'a>(names: impl Iterator<Item = &'a String>) -> Option<&'a String> {
    let mut seen = std::collections::BTreeSet::new();
    names.into_iter().find(|n| !seen.insert(*n))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DESIGN: &str = r#"(version: 1, name: "d", seed: 7,
        stimuli: [(name: "greeting", timeline: "g.ron", character: "Mia"), (name: "line2", timeline: "l.ron")],
        factors: [
          (name: "mouth", levels: [(name: "full"), (name: "half", dampen: [(layer: speech, regions: ["mouth"], gain: 0.5)])]),
          (name: "gaze", levels: [(name: "g100", direct_gaze: 100), (name: "g50", direct_gaze: 50), (name: "g0", direct_gaze: 0)]),
        ],
        outputs: [channels],
        render: (size: 256, style: realistic))"#;

    #[test]
    fn trials_are_numbered_stimuli_first_and_the_last_factor_fastest() {
        let design = Design::parse("d.ron", DESIGN, false).unwrap();
        let ids: Vec<String> = design.trials().into_iter().map(|t| t.id).collect();
        assert_eq!(ids.len(), 12);
        assert_eq!(ids[0], "greeting__full__g100");
        assert_eq!(ids[1], "greeting__full__g50");
        assert_eq!(ids[3], "greeting__half__g100");
        assert_eq!(ids[11], "line2__half__g0");
        let json = serde_json::to_string(&design).unwrap();
        assert_eq!(Design::parse("d.json", &json, true).unwrap(), design);
    }

    #[test]
    fn faults_are_placed_in_the_file() {
        for (bad, expected, line) in [
            (
                DESIGN.replace("gain: 0.5", "gain: 1.5"),
                "gain 1.5 is outside 0..1",
                4,
            ),
            (
                DESIGN.replace("\"mouth\"]", "\"mouht\"]"),
                "unknown region `mouht`",
                4,
            ),
            (
                DESIGN.replace("g100\", direct", "g 100\", direct"),
                "not a usable name",
                5,
            ),
            (
                DESIGN.replace("outputs: [channels]", "outputs: [video]"),
                "video",
                7,
            ),
            (
                DESIGN.replace("seed: 7,", "seed: 7, colour: 1,"),
                "colour",
                1,
            ),
        ] {
            let e = Design::parse("d.ron", &bad, false).unwrap_err().to_string();
            assert!(e.starts_with(&format!("d.ron:{line}:")), "{e}");
            assert!(e.contains(expected), "{e}");
        }
        let reserved = DESIGN.replace("name: \"gaze\"", "name: \"OpenCloseJaw\"");
        let e = Design::parse("d.ron", &reserved, false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("may not be called `OpenCloseJaw`"), "{e}");
        let twice = DESIGN.replace("name: \"line2\"", "name: \"greeting\"");
        let e = Design::parse("d.ron", &twice, false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`greeting` is listed twice"), "{e}");
        let e = Design::parse("d.json", "{\"version\": 1,\n \"name\": 3}", true)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("d.json:2:"), "{e}");
    }

    #[test]
    fn explicit_conditions_are_one_factor() {
        let text = r#"(version: 1, name: "c", stimuli: [(name: "s", timeline: "t.ron")],
            conditions: [(name: "a", direct_gaze: 30), (name: "b", rules: "arya2009")])"#;
        let design = Design::parse("c.ron", text, false).unwrap();
        let ids: Vec<String> = design.trials().into_iter().map(|t| t.id).collect();
        assert_eq!(ids, ["s__a", "s__b"]);
        assert_eq!(design.factor_list()[0].name.0, "condition");
    }
}
