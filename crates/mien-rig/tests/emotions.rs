//! The default rule set through the ARKit rig map: each of the six emotions at full
//! strength shows its FACS prototype's shapes, mixes show both components, and the
//! map's gains bring the strongest values to the full shapes (the jaw to two thirds of
//! ARKit's widest). Through the VRoid map, each emotion shows its own regions' looks.

use std::collections::BTreeMap;

use mien_core::{EmotionMix, RuleSet};
use mien_rig::{Input, RigMap};

/// The ARKit weights (clamped to 0..1) of the default set at `mix`, and the sums
/// before clamping.
fn weights(mix: &str) -> (BTreeMap<String, f64>, BTreeMap<String, f64>) {
    weights_through(&RigMap::arkit52(), mix)
}

/// The weights (clamped to 0..1) `map` gives the default set at `mix`, and the sums
/// before clamping.
fn weights_through(map: &RigMap, mix: &str) -> (BTreeMap<String, f64>, BTreeMap<String, f64>) {
    let rules = RuleSet::default_set();
    let mix = EmotionMix::parse(mix, rules.emotions()).expect("a valid mix");
    let mut eval = rules.new_evaluation();
    rules.evaluate(mix.point(rules.emotions()), &mut eval);
    let mut raw = BTreeMap::new();
    for entry in &map.entries {
        *raw.entry(entry.target.clone()).or_insert(0.0) +=
            entry.gain * entry.input.read(&eval.frame);
    }
    let clamped = raw
        .iter()
        .map(|(k, v)| (k.clone(), v.clamp(0.0, 1.0)))
        .collect();
    (clamped, raw)
}

fn show(mix: &str, w: &BTreeMap<String, f64>) -> String {
    let moved: Vec<String> = w
        .iter()
        .filter(|(_, v)| **v >= 0.05)
        .map(|(k, v)| format!("{k} {v:.2}"))
        .collect();
    format!("{mix}: {}", moved.join(", "))
}

/// Asserts each of `high` (a shape, or shapes joined by `|` of which the largest
/// counts; `shape:min` with its own minimum) is ≥ `min` and each of `low` < 0.1.
fn check(mix: &str, high: &[&str], min: f64, low: &[&str]) {
    check_through(&RigMap::arkit52(), mix, high, min, low);
}

/// [`check`] through `map`.
fn check_through(map: &RigMap, mix: &str, high: &[&str], min: f64, low: &[&str]) {
    let (w, _) = weights_through(map, mix);
    eprintln!("{}", show(mix, &w));
    for shape in high {
        // `shape:min` sets its own minimum.
        let (shape, min) = shape
            .rsplit_once(':')
            .and_then(|(s, m)| Some((s, m.parse().ok()?)))
            .unwrap_or((*shape, min));
        let value = shape
            .split('|')
            .map(|s| *w.get(s).unwrap_or_else(|| panic!("no shape {s}")))
            .fold(0.0, f64::max);
        assert!(
            value >= min,
            "{mix}: {shape} is {value:.3}, not ≥ {min}\n{}",
            show(mix, &w)
        );
    }
    for shape in low {
        let value = w[*shape];
        assert!(
            value < 0.1,
            "{mix}: {shape} is {value:.3}, not < 0.1\n{}",
            show(mix, &w)
        );
    }
}

#[test]
fn joy_is_cheeks_raised_and_corners_up() {
    check(
        "joy=100",
        // AU 6 + 12: the cheeks push the lower lids up; the lid tightener (AU 7,
        // eyeSquint) and the lip stretcher (AU 20, mouthStretch: fear's) are not joy.
        &[
            "cheekSquintLeft",
            "cheekSquintRight",
            "mouthSmileLeft",
            "mouthSmileRight",
        ],
        0.4,
        &[
            "mouthStretchLeft",
            "mouthStretchRight",
            "eyeBlinkLeft",
            "mouthFrownLeft",
            "mouthFrownRight",
            "browDownLeft",
            "browInnerUp",
            "noseSneerLeft",
            "eyeWideLeft",
        ],
    );
}

#[test]
fn sadness_is_inner_brows_up_corners_down_chin_raised() {
    check(
        "sadness=100",
        &[
            "browInnerUp",
            "mouthFrownLeft",
            "mouthFrownRight",
            "mouthShrugLower",
        ],
        0.4,
        &[
            "mouthSmileLeft",
            "mouthSmileRight",
            "browOuterUpLeft",
            "eyeWideLeft",
            "jawOpen",
            "cheekSquintLeft",
        ],
    );
}

#[test]
fn surprise_is_brows_up_eyes_wide_jaw_dropped() {
    check(
        "surprise=100",
        &[
            "browInnerUp",
            "browOuterUpLeft",
            "browOuterUpRight",
            "eyeWideLeft",
            "eyeWideRight",
            "jawOpen",
        ],
        0.4,
        &[
            "eyeBlinkLeft",
            "eyeBlinkRight",
            "browDownLeft",
            "browDownRight",
            "noseSneerLeft",
            "mouthFrownLeft",
        ],
    );
}

#[test]
fn fear_is_brows_up_and_together_eyes_wide_lips_stretched() {
    check(
        "fear=100",
        &[
            "browInnerUp",
            "browOuterUpLeft",
            "browDownLeft",
            "eyeWideLeft",
            "eyeWideRight",
            "mouthStretchLeft",
            "mouthStretchRight",
            "jawOpen:0.3",
        ],
        0.4,
        &[
            "eyeBlinkLeft",
            "mouthSmileLeft",
            "noseSneerLeft",
            "cheekSquintLeft",
        ],
    );
}

#[test]
fn anger_is_brows_down_a_glare_and_a_square_open_mouth() {
    check(
        "anger=100",
        &[
            "browDownLeft",
            "browDownRight",
            "eyeWideLeft",
            "eyeSquintLeft",
            "eyeSquintRight",
            "mouthUpperUpLeft",
            "mouthLowerDownLeft",
            "jawOpen:0.3",
        ],
        0.4,
        &[
            "browInnerUp",
            "browOuterUpLeft",
            "eyeBlinkLeft",
            "mouthSmileLeft",
        ],
    );
}

#[test]
fn disgust_is_nose_wrinkled_upper_lip_up_lower_lip_down() {
    check(
        "disgust=100",
        &[
            "noseSneerLeft",
            "noseSneerRight",
            "mouthUpperUpLeft",
            "mouthUpperUpRight",
            "mouthLowerDownLeft",
            "mouthLowerDownRight",
            "browDownLeft",
        ],
        0.4,
        &[
            "mouthSmileLeft",
            "mouthSmileRight",
            "browInnerUp",
            "browOuterUpLeft",
            "eyeWideLeft",
        ],
    );
}

#[test]
fn mixes_show_both_components() {
    // joy's smile and cheeks with surprise's brows, eyes and jaw.
    check(
        "joy=80,surprise=80",
        &[
            "mouthSmileLeft",
            "cheekSquintLeft",
            "browOuterUpLeft",
            "eyeWideLeft",
            "jawOpen",
        ],
        0.3,
        &["mouthFrownLeft", "noseSneerLeft"],
    );
    // sadness's raised inner brows, frown and chin with anger's lowered brows and raised upper lip.
    check(
        "sadness=80,anger=80",
        &[
            "browInnerUp",
            "mouthFrownLeft",
            "mouthShrugLower",
            "browDownLeft",
            "mouthUpperUpLeft",
        ],
        0.3,
        &["mouthSmileLeft"],
    );
    // fear's stretched lips and drawn brows with surprise's high brows, wide eyes and dropped jaw.
    check(
        "fear=80,surprise=80",
        &[
            "mouthStretchLeft",
            "browDownLeft",
            "browInnerUp",
            "browOuterUpLeft",
            "eyeWideLeft",
            "jawOpen",
        ],
        0.3,
        &["eyeBlinkLeft", "eyeBlinkRight"],
    );
    // anger's glare and lowered brows with disgust's wrinkled nose and lips.
    check(
        "anger=70,disgust=70",
        &[
            "browDownLeft",
            "eyeSquintLeft",
            "noseSneerLeft",
            "mouthUpperUpLeft",
            "mouthLowerDownLeft",
        ],
        0.3,
        &["browInnerUp", "mouthSmileLeft"],
    );
}

#[test]
fn the_strongest_values_reach_the_full_shapes() {
    let rules = RuleSet::default_set();
    let names: Vec<String> = rules.emotions().iter().map(|e| e.name.clone()).collect();
    let mut mixes: Vec<String> = names.iter().map(|n| format!("{n}=100")).collect();
    for (i, a) in names.iter().enumerate() {
        for b in &names[i + 1..] {
            mixes.push(format!("{a}=100,{b}=100"));
        }
    }
    let mut strongest: BTreeMap<String, f64> = BTreeMap::new();
    for mix in &mixes {
        for (shape, v) in weights(mix).1 {
            let s = strongest.entry(shape).or_insert(0.0);
            *s = s.max(v);
        }
    }
    // The shapes the expression layer drives (blinks, gaze, speech-only and viseme
    // shapes are not for these rules to fill).
    let map = RigMap::arkit52();
    for entry in &map.entries {
        let Input::Channel(channel, _) = entry.input else {
            continue;
        };
        let name = entry.target.as_str();
        let expression = !name.starts_with("eyeLook")
            && !name.starts_with("eyeBlink")
            && !matches!(
                name,
                "cheekPuff"
                    | "mouthPucker"
                    | "mouthFunnel"
                    | "mouthRollUpper"
                    | "mouthRollLower"
                    | "mouthPressLeft"
                    | "mouthPressRight"
            );
        if !expression {
            continue;
        }
        let value = strongest[name];
        if name == "jawOpen" {
            // ARKit's jawOpen 1 is a yawn: surprise's jaw drop stops short of it.
            assert!(
                (0.55..=0.75).contains(&value),
                "jawOpen peaks at {value:.3} over the emotions and their mixes; at gain 1 the widest jaw (surprise) should open it about two thirds"
            );
            continue;
        }
        assert!(
            (0.95..=1.3).contains(&value),
            "{name} (from {channel}) peaks at {value:.3} over the emotions and their mixes; its gains should bring the strongest value to about 1"
        );
    }
}

/// A VRoid face's looks, one emotion at a time: the shapes each emotion's actions
/// choose, and the looks of the others kept away.
#[test]
fn each_emotion_chooses_its_own_vroid_looks() {
    let vroid = RigMap::vroid();
    let check = |mix: &str, high: &[&str], min: f64, low: &[&str]| {
        check_through(&vroid, mix, high, min, low)
    };
    check(
        "joy=100",
        &["Fcl_MTH_Fun", "Fcl_EYE_Joy_L:0.5", "Fcl_EYE_Joy_R:0.5"],
        0.9,
        &[
            "Fcl_MTH_Down",
            "Fcl_BRW_Sorrow",
            "Fcl_BRW_Angry",
            "Fcl_EYE_Spread",
        ],
    );
    check(
        "sadness=100",
        &["Fcl_BRW_Sorrow", "Fcl_MTH_Down", "Fcl_EYE_Sorrow:0.6"],
        0.9,
        &[
            "Fcl_MTH_Fun",
            "Fcl_BRW_Surprised",
            "Fcl_BRW_Angry",
            "Fcl_EYE_Spread",
            "Fcl_MTH_A",
        ],
    );
    check(
        "fear=100",
        // Wide eyes and stretched lips; the brows both raised and, by a half, sorrowful.
        &[
            "Fcl_EYE_Spread",
            "Fcl_MTH_Large",
            "Fcl_BRW_Sorrow:0.3",
            "Fcl_BRW_Surprised:0.4",
        ],
        0.9,
        &["Fcl_MTH_Fun", "Fcl_BRW_Angry", "Fcl_EYE_Angry"],
    );
    check(
        "anger=100",
        // The glare: brows down and the eyes narrowed from above, not widened; the
        // snarl's raised lip closes the vowel into the angry mouth.
        &["Fcl_BRW_Angry", "Fcl_EYE_Angry:0.7", "Fcl_MTH_Angry:0.5"],
        0.9,
        &[
            "Fcl_EYE_Spread",
            "Fcl_BRW_Sorrow",
            "Fcl_BRW_Surprised",
            "Fcl_MTH_Fun",
        ],
    );
    check(
        "disgust=100",
        &["Fcl_BRW_Angry", "Fcl_MTH_Angry:0.6", "Fcl_MTH_Down:0.4"],
        0.85,
        &["Fcl_EYE_Spread", "Fcl_MTH_A", "Fcl_MTH_Fun"],
    );
    check(
        "surprise=100",
        &["Fcl_BRW_Surprised", "Fcl_EYE_Spread", "Fcl_MTH_A:0.8"],
        0.95,
        &[
            "Fcl_BRW_Sorrow",
            "Fcl_EYE_Sorrow",
            "Fcl_BRW_Angry",
            "Fcl_MTH_Large",
        ],
    );
}

/// A VRM avatar's presets, one emotion at a time: each emotion shows its own preset
/// nearly whole and keeps the other emotions' away (fear, which VRM has no preset
/// for, shows as surprise with some sadness; disgust as anger).
#[test]
fn each_emotion_chooses_its_own_vrm_preset() {
    let vrm = RigMap::vrm();
    let check =
        |mix: &str, high: &[&str], min: f64, low: &[&str]| check_through(&vrm, mix, high, min, low);
    check(
        "joy=100",
        // Its parted lips (the jaw 10 % open) give `aa` 0.16.
        &["vrm:happy"],
        0.95,
        &["vrm:sad", "vrm:angry", "vrm:surprised"],
    );
    check(
        "sadness=100",
        &["vrm:sad"],
        0.95,
        &["vrm:happy", "vrm:angry", "vrm:surprised", "vrm:aa"],
    );
    check(
        "fear=100",
        &[
            "vrm:surprised:0.4",
            "vrm:sad:0.25",
            "vrm:ih:0.4",
            "vrm:aa:0.4",
        ],
        0.0,
        &["vrm:happy", "vrm:angry"],
    );
    check(
        "anger=100",
        &["vrm:angry"],
        0.9,
        &["vrm:happy", "vrm:sad", "vrm:surprised"],
    );
    check(
        "disgust=100",
        &["vrm:angry"],
        0.85,
        &["vrm:happy", "vrm:surprised", "vrm:aa"],
    );
    check(
        "surprise=100",
        &["vrm:surprised", "vrm:aa:0.8"],
        0.95,
        &["vrm:happy", "vrm:sad", "vrm:angry"],
    );
}

/// A Ready Player Me avatar's own shapes: joy smiles, the other emotions do not, and
/// no emotion closes the eyes as a blink does.
#[test]
fn only_joy_smiles_on_a_ready_player_me_avatar() {
    let rpm = RigMap::rpm();
    check_through(&rpm, "joy=100", &["mouthSmile"], 0.95, &["eyesClosed"]);
    for mix in [
        "sadness=100",
        "fear=100",
        "anger=100",
        "disgust=100",
        "surprise=100",
    ] {
        check_through(&rpm, mix, &[], 0.0, &["mouthSmile"]);
        let (w, _) = weights_through(&rpm, mix);
        assert!(w["eyesClosed"] < 0.25, "{mix}: {}", show(mix, &w));
    }
}
