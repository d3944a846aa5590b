//! Rig maps: data that says which morph target each side of a channel, and each
//! viseme, drives and with what gain.
//!
//! The shipped maps are `assets/rigs/arkit52.ron` (the ARKit 52 blend shapes),
//! `assets/rigs/oculus15.ron` (the 15 Oculus visemes), `assets/rigs/vroid.ron`
//! (VRoid Studio's `Fcl_` expression shapes), `assets/rigs/rpm.ron` (Ready Player Me's
//! own `mouthSmile`, `eyesClosed`, `mouthOpen`) and `assets/rigs/vrm.ron` (the preset
//! expressions a VRM avatar declares, as `vrm:happy`); their comments document the format. A user's map in the same format replaces them.

use std::collections::BTreeSet;
use std::fmt;

use mien_core::{Channel, LocatedError, Region, Viseme, quote_token, ron_text};
use serde::Deserialize;
use serde::de::{self, Deserializer};

/// The text of the shipped ARKit 52 map.
pub const ARKIT52_RON: &str = include_str!("../../../assets/rigs/arkit52.ron");
/// The text of the shipped Oculus viseme map.
pub const OCULUS15_RON: &str = include_str!("../../../assets/rigs/oculus15.ron");
/// The text of the shipped VRoid map.
pub const VROID_RON: &str = include_str!("../../../assets/rigs/vroid.ron");
/// The shipped Ready Player Me map's text (`assets/rigs/rpm.ron`): its avatars' own shapes.
pub const RPM_RON: &str = include_str!("../../../assets/rigs/rpm.ron");
/// The shipped VRM map's text (`assets/rigs/vrm.ron`): the presets a VRM avatar declares.
pub const VRM_RON: &str = include_str!("../../../assets/rigs/vrm.ron");
/// The version of the rig-map format this build reads.
pub const RIG_MAP_VERSION: u32 = 1;

/// Which side of a signed channel an entry reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// `max(0, value)`: a corner's raise, a lid's close.
    Positive,
    /// `max(0, -value)`: a corner's lowering, a lid's widening, the jaw's opening.
    Negative,
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Side::Positive => "+",
            Side::Negative => "-",
        })
    }
}

/// What an entry reads from a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Input {
    /// One side of a channel, as a fraction of its full 100 %.
    Channel(Channel, Side),
    /// A viseme's weight (0..1).
    Viseme(Viseme),
    /// How far the lips close over the jaw's opening ([`mien_core::lip_seal`]): for a
    /// shape that holds the lips together over an open jaw (ARKit's `mouthClose`).
    LipSeal,
}

/// Which part of a frame's channel values an input reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub enum Part {
    /// The mixed channels, speech and expression together.
    #[default]
    Mixed,
    /// The expression layer's part of each channel alone ([`Frame::expression`]):
    /// for a face whose visemes carry speech, so that its jaw and lip shapes show
    /// the expression without speaking a second time.
    ///
    /// [`Frame::expression`]: mien_core::Frame::expression
    Expression,
}

impl Input {
    /// The face region the input moves: its channel's, the lips' for the lip seal,
    /// none for a viseme (it moves the whole mouth).
    pub fn region(self) -> Option<Region> {
        match self {
            Input::Channel(channel, _) => Some(channel.region()),
            Input::LipSeal => Some(Region::Lips),
            Input::Viseme(_) => None,
        }
    }

    /// The input's value in `frame`, 0..1 for in-range frames; 0 where the frame
    /// holds something that is not a finite number.
    pub fn read(self, frame: &mien_core::Frame) -> f64 {
        self.read_part(frame, Part::Mixed)
    }

    /// [`read`](Self::read) from `part` of the frame's channels (visemes are read
    /// as they are).
    pub fn read_part(self, frame: &mien_core::Frame, part: Part) -> f64 {
        let channels = match part {
            Part::Mixed => &frame.channels,
            Part::Expression => &frame.expression,
        };
        let v = match self {
            Input::Channel(channel, Side::Positive) => channels[channel.index()] / 100.0,
            Input::Channel(channel, Side::Negative) => -channels[channel.index()] / 100.0,
            Input::Viseme(viseme) => frame.visemes[viseme.index()],
            Input::LipSeal => mien_core::lip_seal(channels),
        };
        if v.is_finite() { v.max(0.0) } else { 0.0 }
    }
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::Channel(channel, side) => write!(f, "{channel}{side}"),
            Input::Viseme(viseme) => write!(f, "viseme {viseme}"),
            Input::LipSeal => f.write_str("the lip seal"),
        }
    }
}

/// One line of a rig map: `target += gain × input`.
#[derive(Debug, Clone, PartialEq)]
pub struct MapEntry {
    /// The target's name as the map spells it (matched by [`crate::target_name::key`]).
    pub target: String,
    /// Other names the same target goes by (`I` for `ih`).
    pub aliases: Vec<String>,
    /// What the entry reads.
    pub input: Input,
    /// The weight the target gets when the input is full (−4..4; a negative gain
    /// subtracts from the target's sum, which is clamped to 0..1).
    pub gain: f64,
}

/// A rig map: entries from channel sides and visemes to target names.
#[derive(Debug, Clone, PartialEq)]
pub struct RigMap {
    /// The map's name, shown by `mien rig inspect`.
    pub name: String,
    /// Name prefixes a face's targets may carry and the match ignores (`viseme_`).
    pub prefixes: Vec<String>,
    /// The entries, in file order.
    pub entries: Vec<MapEntry>,
    /// Target names of the map's naming scheme that mien has no channel for;
    /// such targets stay at rest and are reported as known rather than unknown.
    pub without_channel: Vec<String>,
}

impl RigMap {
    /// The shipped map for faces with ARKit 52 blend shapes.
    pub fn arkit52() -> RigMap {
        // The embedded file is checked by the tests; reading it cannot fail.
        RigMap::from_ron("assets/rigs/arkit52.ron", ARKIT52_RON)
            .expect("the embedded ARKit map is valid")
    }

    /// The shipped map for faces with the 15 Oculus viseme targets.
    pub fn oculus15() -> RigMap {
        // The embedded file is checked by the tests; reading it cannot fail.
        RigMap::from_ron("assets/rigs/oculus15.ron", OCULUS15_RON)
            .expect("the embedded viseme map is valid")
    }

    /// The shipped map for VRoid Studio faces (`Fcl_BRW_…`, `Fcl_EYE_…`, `Fcl_MTH_…`).
    pub fn vroid() -> RigMap {
        // The embedded file is checked by the tests; reading it cannot fail.
        RigMap::from_ron("assets/rigs/vroid.ron", VROID_RON)
            .expect("the embedded VRoid map is valid")
    }

    /// The shipped map for Ready Player Me avatars' own shapes (`mouthSmile`, `eyesClosed`, `mouthOpen`).
    pub fn rpm() -> RigMap {
        // The embedded file is checked by the tests; reading it cannot fail.
        RigMap::from_ron("assets/rigs/rpm.ron", RPM_RON)
            .expect("the embedded Ready Player Me map is valid")
    }

    /// The shipped map for the preset expressions a VRM avatar declares (`vrm:happy`, …).
    pub fn vrm() -> RigMap {
        // The embedded file is checked by the tests; reading it cannot fail.
        RigMap::from_ron("assets/rigs/vrm.ron", VRM_RON).expect("the embedded VRM map is valid")
    }

    /// Reads and validates a rig map from RON `text`; `source_name` names it in errors.
    pub fn from_ron(source_name: &str, text: &str) -> Result<RigMap, LocatedError> {
        let raw: RawMap = ron_text::parse(source_name, text)?;
        Ok(RigMap {
            name: raw.name,
            prefixes: raw.prefixes,
            entries: raw.entries.0,
            without_channel: raw.without_channel,
        })
    }

    /// Whether any entry reads a channel (rather than a viseme).
    pub fn reads_channels(&self) -> bool {
        self.entries
            .iter()
            .any(|e| matches!(e.input, Input::Channel(..)))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMap {
    /// Checked while read; nothing else needs it.
    #[serde(rename = "version")]
    _version: mien_core::FormatVersion,
    name: String,
    #[serde(default)]
    prefixes: Vec<String>,
    entries: Entries,
    #[serde(default)]
    without_channel: Vec<String>,
}

/// The entries, checked for repeats as a whole.
struct Entries(Vec<MapEntry>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Seq;
        impl<'de> de::Visitor<'de> for Seq {
            type Value = Entries;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a list of entries")
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Entries, A::Error> {
                let mut seen = BTreeSet::new();
                let mut entries = Vec::new();
                while let Some(entry) = seq.next_element::<Entry>()? {
                    let entry = entry.0;
                    if !seen.insert((crate::target_name::key(&entry.target, &[]), entry.input)) {
                        return Err(de::Error::custom(format!(
                            "`{}` is driven by {} twice; give one entry with the summed gain",
                            quote_token(&entry.target),
                            entry.input
                        )));
                    }
                    entries.push(entry);
                }
                Ok(Entries(entries))
            }
        }
        d.deserialize_seq(Seq)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEntry {
    target: String,
    #[serde(default)]
    aliases: Vec<String>,
    #[serde(default)]
    channel: Option<ChannelName>,
    #[serde(default)]
    side: Option<Side>,
    #[serde(default)]
    viseme: Option<VisemeName>,
    #[serde(default)]
    derived: Option<Derived>,
    gain: Gain,
}

/// A value derived from several channels.
#[derive(Deserialize)]
#[serde(rename_all = "snake_case")]
enum Derived {
    /// [`Input::LipSeal`].
    LipSeal,
}

/// One entry, checked: a channel with a side, a viseme, or a derived value.
struct Entry(MapEntry);

impl<'de> Deserialize<'de> for Entry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = RawEntry::deserialize(d)?;
        if raw.target.trim().is_empty() {
            return Err(de::Error::custom("an entry's `target` is empty"));
        }
        if let Some(Derived::LipSeal) = raw.derived {
            if raw.channel.is_some() || raw.side.is_some() || raw.viseme.is_some() {
                return Err(de::Error::custom(format!(
                    "entry for `{}`: `derived` reads no `channel`, `side` or `viseme`",
                    quote_token(&raw.target)
                )));
            }
            return Ok(Entry(MapEntry {
                target: raw.target,
                aliases: raw.aliases,
                input: Input::LipSeal,
                gain: raw.gain.0,
            }));
        }
        let input = match (raw.channel, raw.side, raw.viseme) {
            (Some(c), Some(side), None) => Input::Channel(c.0, side),
            (Some(c), None, None) => {
                return Err(de::Error::custom(format!(
                    "entry for `{}`: channel {} needs `side: positive` or `side: negative`",
                    quote_token(&raw.target),
                    c.0
                )));
            }
            (None, None, Some(v)) => Input::Viseme(v.0),
            (None, Some(_), Some(_)) => {
                return Err(de::Error::custom(format!(
                    "entry for `{}`: a viseme has no `side`",
                    quote_token(&raw.target)
                )));
            }
            (Some(_), _, Some(_)) => {
                return Err(de::Error::custom(format!(
                    "entry for `{}`: give either `channel` or `viseme`, not both",
                    quote_token(&raw.target)
                )));
            }
            (None, _, None) => {
                return Err(de::Error::custom(format!(
                    "entry for `{}`: give a `channel` (with a `side`), a `viseme` or `derived: lip_seal`",
                    quote_token(&raw.target)
                )));
            }
        };
        Ok(Entry(MapEntry {
            target: raw.target,
            aliases: raw.aliases,
            input,
            gain: raw.gain.0,
        }))
    }
}

/// A channel by its full name.
struct ChannelName(Channel);

impl<'de> Deserialize<'de> for ChannelName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Name;
        impl de::Visitor<'_> for Name {
            type Value = ChannelName;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a channel name such as LowerRaiseMouthCornerLeft")
            }
            fn visit_str<E: de::Error>(self, name: &str) -> Result<ChannelName, E> {
                name.parse::<Channel>().map(ChannelName).map_err(|e| {
                    E::custom(format!(
                        "{e} (a channel is a full name such as LowerRaiseMouthCornerLeft)"
                    ))
                })
            }
        }
        d.deserialize_identifier(Name)
    }
}

/// A viseme by its name in the Oculus set.
struct VisemeName(Viseme);

impl<'de> Deserialize<'de> for VisemeName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        name.parse::<Viseme>()
            .map(VisemeName)
            .map_err(de::Error::custom)
    }
}

/// A gain in −4..4 (a channel's percentages reach a full target before 100 %
/// where the model's largest values stay well below it; a negative gain subtracts,
/// so that a target shows one action only where another is weaker).
struct Gain(f64);

impl<'de> Deserialize<'de> for Gain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let g = f64::deserialize(d)?;
        if (-4.0..=4.0).contains(&g) {
            Ok(Gain(g))
        } else {
            Err(de::Error::custom(format!("gain {g} is outside -4..4")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_maps_read() {
        let arkit = RigMap::arkit52();
        assert_eq!(arkit.name, "arkit52");
        assert!(arkit.reads_channels());
        let jaw = arkit
            .entries
            .iter()
            .find(|e| e.target == "jawOpen")
            .unwrap();
        assert_eq!(
            jaw.input,
            Input::Channel(Channel::OpenCloseJaw, Side::Negative)
        );
        assert_eq!(jaw.gain, 1.0);
        let oculus = RigMap::oculus15();
        assert!(!oculus.reads_channels());
        let visemes: BTreeSet<Viseme> = oculus
            .entries
            .iter()
            .filter_map(|e| {
                if let Input::Viseme(v) = e.input {
                    Some(v)
                } else {
                    None
                }
            })
            .collect();
        assert_eq!(visemes.len(), Viseme::COUNT);
    }

    #[test]
    fn an_entry_reads_the_lip_seal_alone() {
        let map = |entry: &str| {
            RigMap::from_ron(
                "m.ron",
                &format!("(version: 1, name: \"m\", entries: [{entry}])"),
            )
        };
        let m = map(r#"(target: "mouthClose", derived: lip_seal, gain: 1.0)"#).unwrap();
        assert_eq!(m.entries[0].input, Input::LipSeal);
        let mut frame = mien_core::Frame::NEUTRAL;
        frame[Channel::OpenCloseJaw] = -20.0;
        frame[Channel::LowerRaiseBottomLip] = 60.0;
        assert!((Input::LipSeal.read(&frame) - 0.2).abs() < 1e-12);
        let both = map(r#"(target: "mouthClose", derived: lip_seal, channel: PressLips, side: positive, gain: 1.0)"#)
            .unwrap_err()
            .to_string();
        assert!(both.contains("`derived` reads no `channel`"), "{both}");
        let unknown = map(r#"(target: "mouthClose", derived: lip_gap, gain: 1.0)"#)
            .unwrap_err()
            .to_string();
        assert!(unknown.contains("lip_seal"), "{unknown}");
    }

    #[test]
    fn the_arkit_map_accounts_for_all_52_names() {
        let arkit = RigMap::arkit52();
        let mut names: BTreeSet<&str> = arkit.entries.iter().map(|e| e.target.as_str()).collect();
        names.extend(arkit.without_channel.iter().map(String::as_str));
        assert_eq!(names.len(), 52, "{names:?}");
        for driven in arkit.entries.iter().map(|e| e.target.as_str()) {
            assert!(
                !arkit.without_channel.iter().any(|w| w == driven),
                "{driven} is both driven and without a channel"
            );
        }
    }

    /// The expression shapes every VRoid Studio face carries, as VRoid names them.
    const VROID_SHAPES: [&str; 57] = [
        "Fcl_ALL_Neutral",
        "Fcl_ALL_Angry",
        "Fcl_ALL_Fun",
        "Fcl_ALL_Joy",
        "Fcl_ALL_Sorrow",
        "Fcl_ALL_Surprised",
        "Fcl_BRW_Angry",
        "Fcl_BRW_Fun",
        "Fcl_BRW_Joy",
        "Fcl_BRW_Sorrow",
        "Fcl_BRW_Surprised",
        "Fcl_EYE_Natural",
        "Fcl_EYE_Angry",
        "Fcl_EYE_Close",
        "Fcl_EYE_Close_R",
        "Fcl_EYE_Close_L",
        "Fcl_EYE_Fun",
        "Fcl_EYE_Joy",
        "Fcl_EYE_Joy_R",
        "Fcl_EYE_Joy_L",
        "Fcl_EYE_Sorrow",
        "Fcl_EYE_Surprised",
        "Fcl_EYE_Spread",
        "Fcl_EYE_Iris_Hide",
        "Fcl_EYE_Highlight_Hide",
        "Fcl_MTH_Close",
        "Fcl_MTH_Up",
        "Fcl_MTH_Down",
        "Fcl_MTH_Angry",
        "Fcl_MTH_Small",
        "Fcl_MTH_Large",
        "Fcl_MTH_Neutral",
        "Fcl_MTH_Fun",
        "Fcl_MTH_Joy",
        "Fcl_MTH_Sorrow",
        "Fcl_MTH_Surprised",
        "Fcl_MTH_SkinFung",
        "Fcl_MTH_SkinFung_R",
        "Fcl_MTH_SkinFung_L",
        "Fcl_MTH_A",
        "Fcl_MTH_I",
        "Fcl_MTH_U",
        "Fcl_MTH_E",
        "Fcl_MTH_O",
        "Fcl_HA_Hide",
        "Fcl_HA_Fung1",
        "Fcl_HA_Fung1_Low",
        "Fcl_HA_Fung1_Up",
        "Fcl_HA_Fung2",
        "Fcl_HA_Fung2_Low",
        "Fcl_HA_Fung2_Up",
        "Fcl_HA_Fung3",
        "Fcl_HA_Fung3_Up",
        "Fcl_HA_Fung3_Low",
        "Fcl_HA_Short",
        "Fcl_HA_Short_Up",
        "Fcl_HA_Short_Low",
    ];

    #[test]
    fn the_vroid_map_accounts_for_every_vroid_shape() {
        let vroid = RigMap::vroid();
        assert_eq!(vroid.name, "vroid");
        let key = |n: &str| crate::target_name::key(n, &vroid.prefixes);
        let driven: BTreeSet<String> = vroid.entries.iter().map(|e| key(&e.target)).collect();
        let known: BTreeSet<String> = vroid.without_channel.iter().map(|n| key(n)).collect();
        assert!(
            driven.is_disjoint(&known),
            "{:?}",
            driven.intersection(&known)
        );
        let all: BTreeSet<String> = VROID_SHAPES.iter().map(|n| key(n)).collect();
        assert_eq!(all.len(), 57, "every shape has its own key");
        let listed: BTreeSet<String> = driven.union(&known).cloned().collect();
        assert_eq!(listed, all);
        // The sorrowful brow and eye, the wide eye and the open jaw subtract.
        let subtracting: BTreeSet<&str> = vroid
            .entries
            .iter()
            .filter(|e| e.gain < 0.0)
            .map(|e| e.target.as_str())
            .collect();
        assert_eq!(
            subtracting,
            BTreeSet::from([
                "Fcl_BRW_Sorrow",
                "Fcl_EYE_Sorrow",
                "Fcl_EYE_Spread",
                "Fcl_MTH_A"
            ])
        );
    }

    #[test]
    fn the_vrm_map_accounts_for_every_vrm_preset() {
        let vrm = RigMap::vrm();
        assert_eq!(vrm.name, "vrm");
        let driven: BTreeSet<&str> = vrm.entries.iter().map(|e| e.target.as_str()).collect();
        let known: BTreeSet<&str> = vrm.without_channel.iter().map(String::as_str).collect();
        assert!(driven.is_disjoint(&known));
        let all: BTreeSet<String> = crate::vrm::VrmPreset::ALL
            .iter()
            .map(|p| p.map_target())
            .collect();
        let listed: BTreeSet<String> = driven.union(&known).map(|s| (*s).to_owned()).collect();
        assert_eq!(listed, all);
    }

    fn error(text: &str) -> LocatedError {
        RigMap::from_ron("my.ron", text).unwrap_err()
    }

    #[test]
    fn faults_name_the_file_line_and_column() {
        let e = error(
            "(\n  version: 1,\n  name: \"x\",\n  entries: [(target: \"jawOpen\", channel: OpenJaw, side: negative, gain: 1.0)],\n)",
        );
        assert_eq!((e.source_name.as_str(), e.line), ("my.ron", 4), "{e}");
        assert!(e.message.contains("unknown channel `OpenJaw`"), "{e}");
        let e = error("(version: 2, name: \"x\", entries: [])");
        assert!(e.message.contains("version 2"), "{e}");
        let e = error("(version: 1, name: \"x\", entries: [], colour: 3)");
        assert!(e.message.contains("colour"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a\", channel: PressLips, gain: 1.0)])",
        );
        assert!(e.message.contains("needs `side"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a\", viseme: \"aa\", side: positive, gain: 1.0)])",
        );
        assert!(e.message.contains("no `side`"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a\", viseme: \"AA\", gain: 1.0)])",
        );
        assert!(e.message.contains("unknown viseme"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a\", viseme: \"aa\", gain: 4.5)])",
        );
        assert!(e.message.contains("outside -4..4"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a\", viseme: \"aa\", gain: -4.5)])",
        );
        assert!(e.message.contains("outside -4..4"), "{e}");
        let e = error(
            "(version: 1, name: \"x\", entries: [(target: \"a_L\", viseme: \"aa\", gain: 0.5), (target: \"aLeft\", viseme: \"aa\", gain: 0.5)])",
        );
        assert!(e.message.contains("twice"), "{e}");
    }
}
