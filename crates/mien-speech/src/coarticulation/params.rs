//! The coarticulation data: viseme targets and dominance parameters, read from RON.

use std::collections::BTreeMap;

use mien_core::{
    Channel, FormatVersion, LocatedError, RegionSet, Target, Viseme, quote_token, ron_text,
};
use serde::Deserialize;
use serde::de::{self, Deserializer};

/// The text of the built-in viseme targets.
pub const VISEME_TARGETS_RON: &str = include_str!("../../../../assets/speech/viseme_targets.ron");
/// The text of the built-in dominance parameters and guarantees.
pub const COARTICULATION_RON: &str = include_str!("../../../../assets/speech/coarticulation.ron");

/// The channels the speech layer drives, in the order its arrays use.
pub const SPEECH_CHANNELS: [Channel; 8] = [
    Channel::OpenCloseJaw,
    Channel::LowerRaiseTopLip,
    Channel::LowerRaiseBottomLip,
    Channel::PressLips,
    Channel::PushPullTopLip,
    Channel::PushPullBottomLip,
    Channel::StretchMouthCornerLeft,
    Channel::StretchMouthCornerRight,
];

/// A group of speech channels sharing a dominance weight.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// `OpenCloseJaw`.
    Jaw,
    /// `LowerRaiseTopLip`, `LowerRaiseBottomLip`, `PressLips`.
    Lips,
    /// `PushPullTopLip`, `PushPullBottomLip`.
    Protrusion,
    /// `StretchMouthCornerLeft`, `StretchMouthCornerRight`.
    Corners,
}

impl Group {
    /// The group of each entry of [`SPEECH_CHANNELS`].
    pub const OF_CHANNEL: [Group; 8] = [
        Group::Jaw,
        Group::Lips,
        Group::Lips,
        Group::Lips,
        Group::Protrusion,
        Group::Protrusion,
        Group::Corners,
        Group::Corners,
    ];
}

/// How strongly and how far a viseme's segments pull the mouth.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisemeDominance {
    /// How long before the segment its pull starts (seconds, > 0).
    pub anticipation_s: f64,
    /// How long after the segment its pull lasts (seconds, > 0).
    pub carryover_s: f64,
    /// How long before the segment its pull on protrusion and corners (rounding)
    /// starts; the same as `anticipation_s` when not given.
    #[serde(default)]
    pub rounding_anticipation_s: Option<f64>,
    /// The weight on the jaw.
    pub jaw: f64,
    /// The weight on the lips' raise and press.
    pub lips: f64,
    /// The weight on lip protrusion.
    pub protrusion: f64,
    /// The weight on the mouth corners' stretch.
    pub corners: f64,
}

impl VisemeDominance {
    /// The weight of `group`.
    pub fn weight(&self, group: Group) -> f64 {
        match group {
            Group::Jaw => self.jaw,
            Group::Lips => self.lips,
            Group::Protrusion => self.protrusion,
            Group::Corners => self.corners,
        }
    }

    /// How long before the segment the pull on `group` starts.
    pub fn anticipation(&self, group: Group) -> f64 {
        match group {
            Group::Jaw | Group::Lips => self.anticipation_s,
            Group::Protrusion | Group::Corners => {
                self.rounding_anticipation_s.unwrap_or(self.anticipation_s)
            }
        }
    }

    /// The mean of the four group weights: the viseme's share in the frame's viseme weights.
    pub fn mean_weight(&self) -> f64 {
        (self.jaw + self.lips + self.protrusion + self.corners) / 4.0
    }
}

/// A contact the mouth must make within every segment of some visemes.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRule {
    /// The visemes whose segments make the contact.
    pub visemes: Vec<Viseme>,
    /// The shortest hold (seconds), widened around a segment's middle.
    pub min_hold_s: f64,
    /// How long the contact fades in before and out after the hold (seconds).
    pub ramp_s: f64,
    /// The most the jaw may open during the hold (percent).
    pub max_jaw_open_percent: f64,
    /// Closure: the least lip press (percent); labiodental: the least bottom-lip raise.
    pub amount_percent: f64,
    /// Closure: the margin by which the bottom lip overshoots contact;
    /// labiodental: the least bottom-lip pull-back (percent).
    pub second_percent: f64,
}

/// Everything coarticulation needs, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct CoarticulationParams {
    /// Per viseme, the target of each of [`SPEECH_CHANNELS`].
    pub targets: [[f64; SPEECH_CHANNELS.len()]; Viseme::COUNT],
    /// Per viseme, its dominance.
    pub dominance: [VisemeDominance; Viseme::COUNT],
    /// Bilabial closure.
    pub closure: ContactRule,
    /// Labiodental contact.
    pub labiodental: ContactRule,
}

impl CoarticulationParams {
    /// The built-in parameters (`assets/speech/viseme_targets.ron` and `coarticulation.ron`),
    /// read once per process (a batch of voice lines builds one clip per line).
    pub fn builtin() -> CoarticulationParams {
        static BUILTIN: std::sync::OnceLock<CoarticulationParams> = std::sync::OnceLock::new();
        BUILTIN
            .get_or_init(|| {
                // Both embedded files are checked by the tests.
                CoarticulationParams::from_ron(
                    ("assets/speech/viseme_targets.ron", VISEME_TARGETS_RON),
                    ("assets/speech/coarticulation.ron", COARTICULATION_RON),
                )
                .expect("the embedded coarticulation files are valid")
            })
            .clone()
    }

    /// Reads the targets file and the dominance file, each given as `(name, text)`.
    pub fn from_ron(
        targets: (&str, &str),
        dominance: (&str, &str),
    ) -> Result<CoarticulationParams, LocatedError> {
        let t: TargetsFile = ron_text::parse(targets.0, targets.1)?;
        let d: DominanceFile = ron_text::parse(dominance.0, dominance.1)?;
        let mut table = [[0.0; SPEECH_CHANNELS.len()]; Viseme::COUNT];
        for (viseme, values) in t.targets {
            table[viseme.0.index()] = values.0;
        }
        let mut dom = [d.default; Viseme::COUNT];
        for (viseme, value) in d.visemes {
            dom[viseme.0.index()] = value.0;
        }
        Ok(CoarticulationParams {
            targets: table,
            dominance: dom,
            closure: ContactRule {
                visemes: d.closure.visemes.into_iter().map(|v| v.0).collect(),
                min_hold_s: d.closure.min_hold_s.0,
                ramp_s: d.closure.ramp_s.0,
                max_jaw_open_percent: d.closure.max_jaw_open_percent.0,
                amount_percent: d.closure.press_percent.0,
                second_percent: d.closure.seal_margin_percent.0,
            },
            labiodental: ContactRule {
                visemes: d.labiodental.visemes.into_iter().map(|v| v.0).collect(),
                min_hold_s: d.labiodental.min_hold_s.0,
                ramp_s: d.labiodental.ramp_s.0,
                max_jaw_open_percent: d.labiodental.max_jaw_open_percent.0,
                amount_percent: d.labiodental.bottom_lip_raise_percent.0,
                second_percent: d.labiodental.bottom_lip_pull_percent.0,
            },
        })
    }

    /// The target of `viseme` for `channel`, or 0 when speech does not drive it.
    pub fn target(&self, viseme: Viseme, channel: Channel) -> f64 {
        SPEECH_CHANNELS
            .iter()
            .position(|c| *c == channel)
            .map_or(0.0, |i| self.targets[viseme.index()][i])
    }

    /// The longest anticipation and carry-over of any viseme.
    pub(crate) fn reach(&self) -> (f64, f64) {
        self.dominance.iter().fold((0.0, 0.0), |(a, c), d| {
            let anticipation = d
                .anticipation(Group::Jaw)
                .max(d.anticipation(Group::Protrusion));
            (f64::max(a, anticipation), f64::max(c, d.carryover_s))
        })
    }
}

/// A viseme spelled by its name.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
struct VisemeKey(Viseme);

impl<'de> Deserialize<'de> for VisemeKey {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        String::deserialize(d)?
            .parse()
            .map(VisemeKey)
            .map_err(de::Error::custom)
    }
}

/// A percentage in -100..100.
struct Percent(f64);

impl<'de> Deserialize<'de> for Percent {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = f64::deserialize(d)?;
        if (-100.0..=100.0).contains(&v) {
            Ok(Percent(v))
        } else {
            Err(de::Error::custom(format!("{v} is outside -100..100")))
        }
    }
}

/// A duration in seconds, above 0 and at most 1.
struct Seconds(f64);

impl<'de> Deserialize<'de> for Seconds {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = f64::deserialize(d)?;
        if v > 0.0 && v <= 1.0 {
            Ok(Seconds(v))
        } else {
            Err(de::Error::custom(format!(
                "{v} s is not a duration in (0, 1] seconds"
            )))
        }
    }
}

/// One viseme's target: mouth channels (or side-less actions) onto values.
struct TargetValues([f64; SPEECH_CHANNELS.len()]);

impl<'de> Deserialize<'de> for TargetValues {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let map = BTreeMap::<String, Percent>::deserialize(d)?;
        let mut values = [0.0; SPEECH_CHANNELS.len()];
        for (name, value) in map {
            let target = Target::from_name(&name).ok_or_else(|| {
                de::Error::custom(format!("unknown channel `{}`", quote_token(&name)))
            })?;
            for channel in target.channels() {
                let i = SPEECH_CHANNELS
                    .iter()
                    .position(|c| c == channel)
                    .ok_or_else(|| {
                        let region = channel.region();
                        let hint = if RegionSet::MOUTH.contains(region) {
                            "speech does not drive it"
                        } else {
                            "not a mouth channel"
                        };
                        de::Error::custom(format!(
                            "`{}` cannot be a viseme target ({hint}); the speech channels are {}",
                            quote_token(&name),
                            SPEECH_CHANNELS.map(|c| c.name()).join(", ")
                        ))
                    })?;
                values[i] = value.0;
            }
        }
        Ok(TargetValues(values))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TargetsFile {
    /// Checked while read; nothing else needs it.
    #[serde(rename = "version")]
    _version: FormatVersion,
    targets: BTreeMap<VisemeKey, TargetValues>,
}

/// A dominance entry, checked: reaches in (0, 1] s, weights above 0.
struct CheckedDominance(VisemeDominance);

impl<'de> Deserialize<'de> for CheckedDominance {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = VisemeDominance::deserialize(d)?;
        let rounding = v.rounding_anticipation_s.unwrap_or(v.anticipation_s);
        for (what, s) in [
            ("anticipation_s", v.anticipation_s),
            ("carryover_s", v.carryover_s),
            ("rounding_anticipation_s", rounding),
        ] {
            if !(s > 0.0 && s <= 1.0) {
                return Err(de::Error::custom(format!(
                    "{what} {s} is not in (0, 1] seconds"
                )));
            }
        }
        for (what, w) in [
            ("jaw", v.jaw),
            ("lips", v.lips),
            ("protrusion", v.protrusion),
            ("corners", v.corners),
        ] {
            if !(w > 0.0 && w.is_finite()) {
                return Err(de::Error::custom(format!(
                    "the {what} weight {w} must be a finite number above 0"
                )));
            }
        }
        Ok(CheckedDominance(v))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ClosureEntry {
    visemes: Vec<VisemeKey>,
    min_hold_s: Seconds,
    ramp_s: Seconds,
    max_jaw_open_percent: Percent,
    press_percent: Percent,
    seal_margin_percent: Percent,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LabiodentalEntry {
    visemes: Vec<VisemeKey>,
    min_hold_s: Seconds,
    ramp_s: Seconds,
    max_jaw_open_percent: Percent,
    bottom_lip_raise_percent: Percent,
    bottom_lip_pull_percent: Percent,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DominanceFile {
    /// Checked while read; nothing else needs it.
    #[serde(rename = "version")]
    _version: FormatVersion,
    #[serde(deserialize_with = "checked")]
    default: VisemeDominance,
    visemes: BTreeMap<VisemeKey, CheckedDominance>,
    closure: ClosureEntry,
    labiodental: LabiodentalEntry,
}

fn checked<'de, D: Deserializer<'de>>(d: D) -> Result<VisemeDominance, D::Error> {
    CheckedDominance::deserialize(d).map(|c| c.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_files_load() {
        let p = CoarticulationParams::builtin();
        assert_eq!(p.target(Viseme::Aa, Channel::OpenCloseJaw), -60.0);
        assert_eq!(
            p.target(Viseme::Ou, Channel::StretchMouthCornerRight),
            -60.0
        );
        assert_eq!(p.target(Viseme::Sil, Channel::PressLips), 0.0);
        assert_eq!(p.closure.visemes, [Viseme::PP]);
        assert_eq!(p.labiodental.visemes, [Viseme::FF]);
        assert!(
            p.dominance[Viseme::Ou.index()].anticipation(Group::Protrusion)
                > p.dominance[Viseme::DD.index()].anticipation(Group::Protrusion)
        );
    }

    #[test]
    fn bad_files_name_line_and_column() {
        let bad_target = VISEME_TARGETS_RON.replace("\"PressLips\": 40", "\"PressLips\": 400");
        let err =
            CoarticulationParams::from_ron(("t.ron", &bad_target), ("c.ron", COARTICULATION_RON))
                .unwrap_err();
        assert_eq!(err.source_name, "t.ron");
        assert!(err.message.contains("outside -100..100"), "{err}");
        let line = VISEME_TARGETS_RON
            .lines()
            .position(|l| l.contains("\"PressLips\": 40"))
            .unwrap()
            + 1;
        assert_eq!(err.line, line);

        let brows = VISEME_TARGETS_RON.replace("\"sil\": {}", "\"sil\": {\"SqueezeEyebrow\": 5}");
        let err = CoarticulationParams::from_ron(("t.ron", &brows), ("c.ron", COARTICULATION_RON))
            .unwrap_err();
        assert!(err.message.contains("not a mouth channel"), "{err}");

        let unknown = VISEME_TARGETS_RON.replace("\"sil\": {}", "\"sill\": {}");
        assert!(
            CoarticulationParams::from_ron(("t.ron", &unknown), ("c.ron", COARTICULATION_RON))
                .is_err()
        );

        let zero = COARTICULATION_RON.replace(
            "\"PP\": (anticipation_s: 0.07",
            "\"PP\": (anticipation_s: 0.0",
        );
        let err = CoarticulationParams::from_ron(("t.ron", VISEME_TARGETS_RON), ("c.ron", &zero))
            .unwrap_err();
        assert!(err.message.contains("anticipation_s"), "{err}");
        assert_eq!(err.source_name, "c.ron");
    }
}
