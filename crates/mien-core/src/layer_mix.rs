//! Layer mixing: the expression layer modulated over the speech layer, per channel,
//! with per-layer, per-region dampening.

use std::collections::BTreeMap;

use serde::Deserialize;
use serde::de::{self, Deserializer};

use crate::{Channel, Frame, LocatedError, Region, Target, Viseme, quote_token, ron_text};

/// The text of the built-in mixing rules.
pub const DEFAULT_MIX_RON: &str = include_str!("../../../assets/mix/default.ron");

/// How one channel combines the two layers.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MixMode {
    /// The expression layer alone.
    Expression,
    /// The speech layer alone.
    Speech,
    /// Expression plus speech.
    Add,
    /// `speech + expression × (1 − min(1, |speech| / limit))`: speech takes the
    /// channel over as it moves it further, up to `limit` percent.
    SpeechOver(f64),
}

impl MixMode {
    /// Combines an expression value `e` and a speech value `s`, clamped to -100..100.
    #[inline]
    pub fn combine(self, e: f64, s: f64) -> f64 {
        let v = match self {
            MixMode::Expression => e,
            MixMode::Speech => s,
            MixMode::Add => e + s,
            MixMode::SpeechOver(limit) => s + e * (1.0 - (s.abs() / limit).min(1.0)),
        };
        v.clamp(-100.0, 100.0)
    }
}

/// The mixing rule of every channel.
#[derive(Debug, Clone, PartialEq)]
pub struct MixRules {
    modes: [MixMode; Channel::COUNT],
    contacts_full_from_gain: f64,
}

/// Dampening gains (0..1) per layer and region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerGains {
    /// The expression layer's gain per region, indexed by [`Region::index`].
    pub expression: [f64; Region::ALL.len()],
    /// The speech layer's gain per region.
    pub speech: [f64; Region::ALL.len()],
}

impl LayerGains {
    /// Every gain 1: nothing dampened.
    pub const NONE: LayerGains = LayerGains {
        expression: [1.0; Region::ALL.len()],
        speech: [1.0; Region::ALL.len()],
    };
}

impl Default for LayerGains {
    fn default() -> Self {
        LayerGains::NONE
    }
}

impl MixRules {
    /// The built-in rules (`assets/mix/default.ron`).
    pub fn builtin() -> MixRules {
        // The embedded file is checked by the tests.
        MixRules::from_ron("assets/mix/default.ron", DEFAULT_MIX_RON)
            .expect("the embedded mixing rules are valid")
    }

    /// Reads mixing rules from RON `text`; `source_name` names it in errors.
    pub fn from_ron(source_name: &str, text: &str) -> Result<MixRules, LocatedError> {
        let raw: RawMixFile = ron_text::parse(source_name, text)?;
        let mut modes = [raw.default.0; Channel::COUNT];
        for (key, mode) in raw.channels {
            if let Some(target) = Target::from_name(&key.0) {
                for c in target.channels() {
                    modes[c.index()] = mode.0;
                }
            }
        }
        Ok(MixRules {
            modes,
            contacts_full_from_gain: raw.contacts_full_from_gain.map_or(0.1, |g| g.0),
        })
    }

    /// How strongly the speech contacts are enforced at a lips speech gain of
    /// `gain`: fully from `contacts_full_from_gain` up, fading to none at 0 (a muted
    /// voice makes no contact).
    pub fn contact_scale(&self, gain: f64) -> f64 {
        (gain / self.contacts_full_from_gain).clamp(0.0, 1.0)
    }

    /// The rule of `channel`.
    pub fn mode(&self, channel: Channel) -> MixMode {
        self.modes[channel.index()]
    }

    /// Mixes the dampened `expression` over the dampened `speech` into `out`, channel
    /// by channel, and keeps the expression's part of each (the mix less what the
    /// speech layer alone would give) in `out.expression`. Viseme weights come from
    /// the speech layer, their non-silent part scaled by the lips' speech gain (the
    /// rest goes to `sil`).
    ///
    /// The speech layer's contacts are not enforced here: the caller re-applies them
    /// to `out` (they depend on the speech model's data).
    pub fn mix(&self, expression: &Frame, speech: &Frame, gains: &LayerGains, out: &mut Frame) {
        for channel in Channel::ALL {
            let i = channel.index();
            let r = channel.region().index();
            let e = expression.channels[i] * gains.expression[r];
            let s = speech.channels[i] * gains.speech[r];
            let mode = self.modes[i];
            out.channels[i] = mode.combine(e, s);
            // What the expression adds over the speech layer alone.
            out.expression[i] = out.channels[i] - mode.combine(0.0, s);
        }
        let g = gains.speech[Region::Lips.index()];
        let mut voiced = 0.0;
        for v in Viseme::ALL.into_iter().skip(1) {
            let w = speech.visemes[v.index()] * g;
            out.visemes[v.index()] = w;
            voiced += w;
        }
        out.visemes[Viseme::Sil.index()] = (1.0 - voiced).max(0.0);
    }
}

struct Mode(MixMode);

impl<'de> Deserialize<'de> for Mode {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let mode = MixMode::deserialize(d)?;
        if let MixMode::SpeechOver(limit) = mode
            && !(limit > 0.0 && limit <= 100.0)
        {
            return Err(de::Error::custom(format!(
                "speech_over's limit {limit} must be in (0, 100]"
            )));
        }
        Ok(Mode(mode))
    }
}

/// A mixing-rules key: a channel or a side-less action, checked when read.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
struct Key(String);

impl<'de> Deserialize<'de> for Key {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        if Target::from_name(&name).is_none() {
            return Err(de::Error::custom(format!(
                "unknown channel `{}`",
                quote_token(&name)
            )));
        }
        Ok(Key(name))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMixFile {
    /// Checked while read; nothing else needs it.
    #[serde(rename = "version")]
    _version: crate::FormatVersion,
    default: Mode,
    channels: BTreeMap<Key, Mode>,
    #[serde(default)]
    contacts_full_from_gain: Option<Gain>,
}

/// A gain in (0, 1].
struct Gain(f64);

impl<'de> Deserialize<'de> for Gain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let g = f64::deserialize(d)?;
        if g > 0.0 && g <= 1.0 {
            Ok(Gain(g))
        } else {
            Err(de::Error::custom(format!(
                "a gain in (0, 1] is expected, not {g}"
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_rules() {
        let rules = MixRules::builtin();
        assert_eq!(rules.mode(Channel::OpenCloseJaw), MixMode::Add);
        assert_eq!(
            rules.mode(Channel::StretchMouthCornerRight),
            MixMode::SpeechOver(40.0)
        );
        assert_eq!(
            rules.mode(Channel::LowerRaiseMouthCornerLeft),
            MixMode::Expression
        );
        assert_eq!(rules.mode(Channel::SqueezeEyebrowLeft), MixMode::Expression);
    }

    #[test]
    fn rounding_beats_a_smile_and_the_smile_persists_otherwise() {
        let over = MixMode::SpeechOver(40.0);
        assert_eq!(over.combine(30.0, -60.0), -60.0);
        assert!((over.combine(30.0, 4.0) - (4.0 + 27.0)).abs() < 1e-12);
        assert_eq!(MixMode::Add.combine(-80.0, -60.0), -100.0);
    }

    #[test]
    fn dampening_scales_each_layer_by_region() {
        let rules = MixRules::builtin();
        let mut e = Frame::NEUTRAL;
        let mut s = Frame::NEUTRAL;
        e[Channel::OpenCloseJaw] = -20.0;
        e[Channel::LowerRaiseEyebrowInnerLeft] = 40.0;
        s[Channel::OpenCloseJaw] = -40.0;
        s.visemes[Viseme::Aa.index()] = 0.8;
        s.visemes[Viseme::Sil.index()] = 0.2;
        let mut gains = LayerGains::NONE;
        gains.speech[Region::Jaw.index()] = 0.5;
        gains.speech[Region::Lips.index()] = 0.5;
        gains.expression[Region::Brows.index()] = 0.25;
        let mut out = Frame::NEUTRAL;
        rules.mix(&e, &s, &gains, &mut out);
        assert_eq!(out[Channel::OpenCloseJaw], -40.0);
        assert_eq!(out[Channel::LowerRaiseEyebrowInnerLeft], 10.0);
        assert_eq!(out.viseme(Viseme::Aa), 0.4);
        assert!((out.viseme(Viseme::Sil) - 0.6).abs() < 1e-12);
        // The expression's part of each channel: what it adds over the speech alone.
        assert_eq!(out.expression[Channel::OpenCloseJaw.index()], -20.0);
        assert_eq!(
            out.expression[Channel::LowerRaiseEyebrowInnerLeft.index()],
            10.0
        );
    }

    #[test]
    fn the_expression_part_is_what_the_expression_adds() {
        let rules = MixRules::builtin();
        let (mut e, mut s, mut out) = (Frame::NEUTRAL, Frame::NEUTRAL, Frame::NEUTRAL);
        // A fearful stretch (speech_over 40) over speech that stretches the mouth too:
        // the speech takes the channel over as it moves it further, and the
        // expression's part shrinks.
        e[Channel::StretchMouthCornerLeft] = 30.0;
        s[Channel::StretchMouthCornerLeft] = 20.0;
        // A jaw (add) opened by both: the expression's part is its own.
        e[Channel::OpenCloseJaw] = -30.0;
        s[Channel::OpenCloseJaw] = -50.0;
        rules.mix(&e, &s, &LayerGains::NONE, &mut out);
        let i = Channel::StretchMouthCornerLeft.index();
        assert!((out.channels[i] - 35.0).abs() < 1e-12);
        assert!((out.expression[i] - 15.0).abs() < 1e-12);
        assert_eq!(out[Channel::OpenCloseJaw], -80.0);
        assert_eq!(out.expression[Channel::OpenCloseJaw.index()], -30.0);
        // With no speech, all of each channel is the expression's.
        rules.mix(&e, &Frame::NEUTRAL, &LayerGains::NONE, &mut out);
        assert_eq!(out.expression, out.channels);
    }

    #[test]
    fn bad_files_say_where() {
        let err = MixRules::from_ron(
            "m.ron",
            "(version: 1, default: expression, channels: {\"Grin\": add})",
        )
        .unwrap_err();
        assert!(err.message.contains("unknown channel `Grin`"), "{err}");
        let err =
            MixRules::from_ron("m.ron", "(version: 1, default: blend, channels: {})").unwrap_err();
        assert_eq!((err.line, err.column), (1, 23));
        let err = MixRules::from_ron(
            "m.ron",
            "(version: 1, default: speech_over(0), channels: {})",
        )
        .unwrap_err();
        assert!(err.message.contains("limit"), "{err}");
    }
}
