//! What the page asks the studio server: the state of its controls, as JSON, checked
//! before anything is computed from it.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use mien_core::Region;
use mien_timeline::Layer;
use serde::Deserialize;

/// The most bytes a request body may have.
pub const MAX_BODY_BYTES: u64 = 64 * 1024;

/// The page's controls: which rule set, where on the timeline, the emotional state
/// (when the page sets one), and the dampening sliders.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateRequest {
    /// The index of the rule set in the info's `rule_sets`.
    pub rules: usize,
    /// The time on the timeline (seconds; 0 without a timeline).
    #[serde(default)]
    pub t: f64,
    /// A point (arousal, valence, agency) that replaces the timeline's emotion tracks.
    #[serde(default)]
    pub point: Option<[f64; 3]>,
    /// A mix of the rule set's emotions in percent that replaces the tracks, placed by
    /// Equation 1 (wins over `point`).
    #[serde(default)]
    pub mix: Option<BTreeMap<String, f64>>,
    /// The dampening sliders that are not at 1.
    #[serde(default)]
    pub dampening: Vec<Dampen>,
}

/// One dampening slider: a gain (0..1) on one layer in one region.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dampen {
    /// The layer it scales.
    pub layer: Layer,
    /// The region it scales.
    pub region: Region,
    /// The gain.
    pub gain: f64,
}

/// The emotional state a request asks for instead of the timeline's tracks.
#[derive(Debug, Clone, PartialEq)]
pub enum Override {
    /// Follow the timeline's tracks (or the neutral face without a timeline).
    None,
    /// A point.
    Point([f64; 3]),
    /// A mix, by emotion name, in percent.
    Mix(Vec<(String, f64)>),
}

impl StateRequest {
    /// Parses and checks a request body; the message says what is wrong.
    pub fn parse(body: &[u8]) -> Result<StateRequest, String> {
        let request: StateRequest =
            serde_json::from_slice(body).map_err(|e| format!("the request: {e}"))?;
        if !request.t.is_finite() || request.t < 0.0 {
            return Err(format!("t {} is not a number of seconds ≥ 0", request.t));
        }
        if let Some(p) = request.point
            && p.iter().any(|v| !v.is_finite())
        {
            return Err("the point has a coordinate that is not a finite number".to_owned());
        }
        if let Some(mix) = &request.mix
            && let Some((name, p)) = mix.iter().find(|(_, p)| !p.is_finite())
        {
            return Err(format!("mix {name}: {p} is not a finite percentage"));
        }
        for d in &request.dampening {
            if !(0.0..=1.0).contains(&d.gain) {
                return Err(format!(
                    "dampening {} {}: gain {} is outside 0..1",
                    layer_name(d.layer),
                    d.region,
                    d.gain
                ));
            }
        }
        Ok(request)
    }

    /// The state that replaces the timeline's tracks, if any.
    pub fn state(&self) -> Override {
        match (&self.mix, self.point) {
            (Some(mix), _) => Override::Mix(mix.iter().map(|(n, p)| (n.clone(), *p)).collect()),
            (None, Some(p)) => Override::Point(p),
            (None, None) => Override::None,
        }
    }
}

/// A layer's name as timeline files spell it.
pub fn layer_name(layer: Layer) -> &'static str {
    match layer {
        Layer::Speech => "speech",
        Layer::Expression => "expression",
        Layer::Both => "both",
    }
}

/// The sliders' settings as a timeline's `dampening` list (RON), to paste into a
/// character: one constant envelope per slider not at 1.
pub fn dampening_ron(dampening: &[Dampen]) -> String {
    let mut out = String::from(
        "// The studio's dampening sliders; gains multiply with any envelope the character has.\n\
         dampening: [\n",
    );
    for d in dampening.iter().filter(|d| d.gain != 1.0) {
        let _ = writeln!(
            out,
            "    (layer: {}, regions: [\"{}\"], keys: [(time_s: 0.0, gain: {:?})]),",
            layer_name(d.layer),
            d.region,
            d.gain
        );
    }
    out.push_str("],\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_parse_and_bad_ones_say_why() {
        let r = StateRequest::parse(
            br#"{"rules":1,"t":0.5,"point":[10,-20,30],"dampening":[{"layer":"speech","region":"lips","gain":0.25}]}"#,
        )
        .unwrap();
        assert_eq!(r.state(), Override::Point([10.0, -20.0, 30.0]));
        assert_eq!(r.dampening[0].region, Region::Lips);
        let mix = StateRequest::parse(br#"{"rules":0,"point":[1,2,3],"mix":{"joy":50}}"#).unwrap();
        assert_eq!(mix.state(), Override::Mix(vec![("joy".to_owned(), 50.0)]));
        for (body, says) in [
            (&br#"{"rules":0,"t":-1}"#[..], "t -1"),
            (
                br#"{"rules":0,"dampening":[{"layer":"speech","region":"lips","gain":2}]}"#,
                "outside 0..1",
            ),
            (
                br#"{"rules":0,"dampening":[{"layer":"speech","region":"ears","gain":1}]}"#,
                "ears",
            ),
            (br#"{"rules":0,"colour":1}"#, "colour"),
            (b"not json", "the request"),
        ] {
            let err = StateRequest::parse(body).unwrap_err();
            assert!(err.contains(says), "{err}");
        }
    }

    #[test]
    fn the_ron_names_only_the_sliders_that_dampen() {
        let text = dampening_ron(&[
            Dampen {
                layer: Layer::Speech,
                region: Region::Lips,
                gain: 0.5,
            },
            Dampen {
                layer: Layer::Expression,
                region: Region::Brows,
                gain: 1.0,
            },
        ]);
        assert!(
            text.contains(
                r#"(layer: speech, regions: ["lips"], keys: [(time_s: 0.0, gain: 0.5)]),"#
            ),
            "{text}"
        );
        assert!(!text.contains("brows"), "{text}");
    }

    #[test]
    fn the_ron_reads_back_as_a_character_s_dampening() {
        let sliders = [
            Dampen {
                layer: Layer::Speech,
                region: Region::Lips,
                gain: 0.35,
            },
            Dampen {
                layer: Layer::Expression,
                region: Region::MouthCorners,
                gain: 0.0,
            },
        ];
        let text = format!(
            "(version: 1, duration_s: 1, characters: [(name: \"A\", {})])",
            dampening_ron(&sliders)
        );
        let loaded = mien_timeline::Timeline::from_text(
            "t.ron",
            &text,
            std::path::Path::new("."),
            std::path::Path::new("t.ron"),
        )
        .unwrap_or_else(|e| panic!("{text}\n{e:?}"));
        let envelopes = &loaded.timeline.characters[0].envelopes;
        assert_eq!(envelopes.len(), 2);
        assert_eq!(envelopes[0].layer, Layer::Speech);
        assert_eq!(
            envelopes[1].regions,
            mien_core::RegionSet::of(&[Region::MouthCorners])
        );
    }
}
