//! The 52 ARKit blend-shape weights of a frame, through an ARKit rig map (the shipped
//! `assets/rigs/arkit52.ron` by default), for exports that carry weights rather than a
//! face: Live Link Face CSV and Audio2Face JSON.

use std::sync::LazyLock;

use mien_core::{Channel, Frame};

use crate::rig_map::{Input, RigMap};
use crate::target_name::key;

/// The 52 ARKit blend shapes in Apple's order (`ARFaceAnchor.BlendShapeLocation`, the
/// Live Link Face wire order), as ARKit spells them: `assets/rigs/arkit52_shapes.txt`,
/// which the head generator reads too.
pub static ARKIT_SHAPES: LazyLock<[&str; 52]> = LazyLock::new(|| {
    shape_names(ARKIT52_SHAPES_TXT)
        .collect::<Vec<_>>()
        .try_into()
        .expect("assets/rigs/arkit52_shapes.txt names 52 shapes")
});

/// The shipped list of the ARKit shapes.
const ARKIT52_SHAPES_TXT: &str = include_str!("../../../assets/rigs/arkit52_shapes.txt");

/// The names of a shape list: one a line, `#` comments and blank lines skipped.
fn shape_names(text: &str) -> impl Iterator<Item = &str> {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
}

/// Eye rotations in −1..1 as Live Link Face sends them: yaw, pitch, roll of each eye.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EyeRotations {
    /// The left eye's yaw, pitch and roll.
    pub left: [f32; 3],
    /// The right eye's yaw, pitch and roll.
    pub right: [f32; 3],
}

impl EyeRotations {
    /// The yaw, pitch and roll of the eye on `side`.
    pub fn of_side(&self, side: crate::eye_bones::EyeSide) -> [f32; 3] {
        match side {
            crate::eye_bones::EyeSide::Left => self.left,
            crate::eye_bones::EyeSide::Right => self.right,
        }
    }

    /// The eyes of `frame`: yaw is the gaze channel's turn toward the character's left
    /// and pitch its turn up, each as a fraction of its full 100 %; mien has no eye roll.
    pub fn of(frame: &Frame) -> EyeRotations {
        let fraction = |c: Channel| {
            let v = frame.channels[c.index()] / 100.0;
            if v.is_finite() {
                v.clamp(-1.0, 1.0) as f32
            } else {
                0.0
            }
        };
        EyeRotations {
            left: [
                fraction(Channel::YawEyeballLeft),
                fraction(Channel::PitchEyeballLeft),
                0.0,
            ],
            right: [
                fraction(Channel::YawEyeballRight),
                fraction(Channel::PitchEyeballRight),
                0.0,
            ],
        }
    }
}

/// What drives each of the 52 shapes, resolved from a rig map once.
#[derive(Debug, Clone, PartialEq)]
pub struct ArkitWeights {
    /// For each shape of [`ARKIT_SHAPES`], its map entries: input and gain.
    terms: Vec<Vec<(Input, f64)>>,
}

impl ArkitWeights {
    /// The shapes as `map` drives them; a map entry counts for the shape whose name
    /// matches its target (or one of its aliases) as a face's target would.
    pub fn new(map: &RigMap) -> ArkitWeights {
        let terms = ARKIT_SHAPES
            .iter()
            .map(|shape| {
                let wanted = key(shape, &[]);
                map.entries
                    .iter()
                    .filter(|e| {
                        key(&e.target, &map.prefixes) == wanted
                            || e.aliases.iter().any(|a| key(a, &map.prefixes) == wanted)
                    })
                    .map(|e| (e.input, e.gain))
                    .collect()
            })
            .collect();
        ArkitWeights { terms }
    }

    /// The shapes as the shipped ARKit map (`assets/rigs/arkit52.ron`) drives them.
    pub fn shipped() -> ArkitWeights {
        ArkitWeights::new(&RigMap::arkit52())
    }

    /// How many shapes some map entry drives (the rest stay at 0).
    pub fn driven(&self) -> usize {
        self.terms.iter().filter(|t| !t.is_empty()).count()
    }

    /// Writes the 52 weights (0..1, in [`ARKIT_SHAPES`] order) of `frame` into `out`:
    /// each the sum of its entries' `gain × input`, clamped as a face's weight is.
    pub fn weights(&self, frame: &Frame, out: &mut [f32; 52]) {
        for (w, terms) in out.iter_mut().zip(&self.terms) {
            let sum: f64 = terms
                .iter()
                .map(|(input, gain)| gain * input.read(frame))
                .sum();
            *w = sum.clamp(0.0, 1.0) as f32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_list_names_52_shapes_each_right_after_its_left() {
        assert_eq!(ARKIT_SHAPES[0], "eyeBlinkLeft");
        assert_eq!(ARKIT_SHAPES[51], "tongueOut");
        for (i, name) in ARKIT_SHAPES.iter().enumerate() {
            if let Some(stem) = name.strip_suffix("Right") {
                assert!(
                    ARKIT_SHAPES[..i].contains(&format!("{stem}Left").as_str()),
                    "{name}"
                );
            }
        }
    }

    #[test]
    fn the_shipped_map_drives_the_shapes_it_has_channels_for() {
        let weights = ArkitWeights::shipped();
        // 52 shapes, less the nine the map lists as without a channel.
        assert_eq!(weights.driven(), 43);
        let mut frame = Frame::NEUTRAL;
        frame[Channel::OpenCloseJaw] = -50.0;
        frame[Channel::LowerRaiseMouthCornerLeft] = 80.0;
        frame[Channel::YawEyeballLeft] = 30.0;
        let mut out = [0.0; 52];
        weights.weights(&frame, &mut out);
        let at = |name: &str| out[ARKIT_SHAPES.iter().position(|s| *s == name).unwrap()];
        assert_eq!(at("jawOpen"), 0.5);
        assert_eq!(at("mouthSmileLeft"), 1.0);
        assert_eq!(at("mouthSmileRight"), 0.0);
        assert_eq!(at("eyeLookOutLeft"), 0.3);
        assert_eq!(EyeRotations::of(&frame).left, [0.3, 0.0, 0.0]);
        assert_eq!(at("mouthClose"), 0.0, "the lips follow the jaw");
    }

    #[test]
    fn lips_that_meet_over_an_open_jaw_hold_mouth_close_at_the_jaw_s_weight() {
        // A p, b or m as the coarticulation's closure makes it: the jaw open 20 %, the
        // lips pressed and the bottom lip raised until LipAperture is 0.
        let mut frame = Frame::NEUTRAL;
        frame[Channel::OpenCloseJaw] = -20.0;
        frame[Channel::PressLips] = 30.0;
        frame[Channel::LowerRaiseBottomLip] = mien_core::bottom_lip_to_close(&frame);
        assert_eq!(mien_core::lip_aperture(&frame), 0.0);
        let mut out = [0.0; 52];
        ArkitWeights::shipped().weights(&frame, &mut out);
        let at = |name: &str| out[ARKIT_SHAPES.iter().position(|s| *s == name).unwrap()];
        assert!((at("jawOpen") - 0.2).abs() < 1e-6);
        assert!((at("mouthClose") - at("jawOpen")).abs() < 1e-6);
    }

    #[test]
    fn the_shapes_are_apples_fifty_two() {
        let mut sorted = ARKIT_SHAPES.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 52);
        assert_eq!(ARKIT_SHAPES[17], "jawOpen");
        assert_eq!(ARKIT_SHAPES[51], "tongueOut");
    }
}
