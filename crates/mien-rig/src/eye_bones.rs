//! Eye bones: the skeleton joints that turn a face's eyes (Ready Player Me's
//! `LeftEye`, VRoid's `J_Adj_L_FaceEye`, Mixamo's `mixamorig:LeftEye`, Blender's
//! `eye.L`), found by name among a file's skin joints, and how far a gaze channel
//! turns them.

use std::sync::LazyLock;

use mien_core::{Channel, ron_text};
use serde::Deserialize;

/// How far the gaze channels turn an eye at ±100 %: the built-in gaze model's full
/// scale, read from `assets/gaze.ron` (its `yaw_full_scale_deg` and
/// `pitch_full_scale_deg`), so that a bone turns an eye as far as the gaze model means.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
pub struct FullScale {
    /// Degrees of yaw at ±100 %.
    #[serde(rename = "yaw_full_scale_deg")]
    pub yaw_deg: f32,
    /// Degrees of pitch at ±100 %.
    #[serde(rename = "pitch_full_scale_deg")]
    pub pitch_deg: f32,
}

/// The built-in gaze model's full scale (see [`FullScale`]).
pub fn full_scale() -> FullScale {
    static SCALE: LazyLock<FullScale> = LazyLock::new(|| {
        // The embedded file is checked by the gaze model's tests; reading it cannot fail.
        ron_text::parse("assets/gaze.ron", include_str!("../../../assets/gaze.ron"))
            .expect("the built-in gaze model names its full scale")
    });
    *SCALE
}

/// Which eye: the character's own left or right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum EyeSide {
    /// The character's left eye.
    Left,
    /// The character's right eye.
    Right,
}

impl EyeSide {
    /// Both sides, left first.
    pub const BOTH: [EyeSide; 2] = [EyeSide::Left, EyeSide::Right];

    /// The gaze channels that turn this eye: yaw (+ toward the character's left)
    /// and pitch (+ up).
    pub fn channels(self) -> [Channel; 2] {
        match self {
            EyeSide::Left => [Channel::YawEyeballLeft, Channel::PitchEyeballLeft],
            EyeSide::Right => [Channel::YawEyeballRight, Channel::PitchEyeballRight],
        }
    }

    /// Its index in `[left, right]` pairs.
    pub fn index(self) -> usize {
        match self {
            EyeSide::Left => 0,
            EyeSide::Right => 1,
        }
    }

    /// `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            EyeSide::Left => "left",
            EyeSide::Right => "right",
        }
    }
}

/// One eye bone of a face.
#[derive(Debug, Clone, PartialEq)]
pub struct EyeBone {
    /// Which eye it turns.
    pub side: EyeSide,
    /// The joint's node.
    pub node: usize,
    /// The joint's name in the file.
    pub name: String,
    /// The joint's world position: the point the eye turns about.
    pub pivot: [f32; 3],
    /// The joint's own rotation, relative to its parent (a unit quaternion `[x, y, z, w]`).
    pub rest_rotation: [f32; 4],
    /// The joint's rotation in the world.
    pub world_rotation: [f32; 4],
    /// The joint and every node below it, whose skin weight turns with it.
    pub nodes: Vec<usize>,
}

impl EyeBone {
    /// The joint's rotation relative to its parent once the eye is turned by `turn`
    /// (a world-space rotation about the joint's own point): `world' = turn × world`,
    /// so `rest' = rest × world⁻¹ × turn × world`.
    pub fn turned(&self, turn: [f32; 4]) -> [f32; 4] {
        let world = self.world_rotation;
        quat_mul(
            self.rest_rotation,
            quat_mul(quat_conj(world), quat_mul(turn, world)),
        )
    }
}

/// How one eye turns: about the face's up and left axes (unit length) by as much as
/// the gaze channels say, at most `yaw_full_deg` and `pitch_full_deg`. The renderer
/// turns an eye so in its upright frame; a bake, in the file's space (see
/// `mien_render::eye_turns`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EyeTurn {
    /// Which eye.
    pub side: EyeSide,
    /// The face's up, the axis of yaw (+ turns the eye toward the character's left).
    pub up: [f32; 3],
    /// The character's left, the axis of pitch (+ turns the eye up).
    pub left: [f32; 3],
    /// Degrees of yaw at ±100 %.
    pub yaw_full_deg: f32,
    /// Degrees of pitch at ±100 %.
    pub pitch_full_deg: f32,
}

impl EyeTurn {
    /// The world-space turn (a unit quaternion `[x, y, z, w]`) for yaw and pitch
    /// fractions of the full scale (−1..1): the yaw about up after the pitch about left.
    pub fn world_rotation(&self, yaw: f32, pitch: f32) -> [f32; 4] {
        let yaw = axis_angle(self.up, (yaw * self.yaw_full_deg).to_radians());
        // Pitch up turns forward toward up: about the left axis by minus the angle.
        let pitch = axis_angle(self.left, -(pitch * self.pitch_full_deg).to_radians());
        quat_mul(yaw, pitch)
    }
}

/// The unit quaternion turning by `angle` radians about the unit `axis`.
fn axis_angle(axis: [f32; 3], angle: f32) -> [f32; 4] {
    let (s, c) = (angle / 2.0).sin_cos();
    [axis[0] * s, axis[1] * s, axis[2] * s, c]
}

/// The product `a × b` of quaternions `[x, y, z, w]` (b's turn first).
pub fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// The inverse of a unit quaternion.
pub fn quat_conj(q: [f32; 4]) -> [f32; 4] {
    [-q[0], -q[1], -q[2], q[3]]
}

/// `v` turned by the unit quaternion `q`.
pub fn quat_rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
    let p = quat_mul(quat_mul(q, [v[0], v[1], v[2], 0.0]), quat_conj(q));
    [p[0], p[1], p[2]]
}

/// The eye a joint named `name` turns, if its name says it is an eye bone: a word
/// `eye` or `eyeball` (`LeftEye`, `FaceEye`, `eye.L`), a side (`Left`, `L`, `_l_`),
/// and none of the words of the parts around an eye (lids, lashes, brows) or of a
/// chain's end (`LeftEye_end`).
pub fn eye_side(name: &str) -> Option<EyeSide> {
    let name = name.rsplit([':', '|', '/']).next().unwrap_or(name);
    let words = words(name);
    let is = |w: &str| words.iter().any(|x| x == w);
    if !(is("eye") || is("eyeball")) {
        return None;
    }
    const NOT_THE_EYE: [&str; 16] = [
        "lid",
        "eyelid",
        "lash",
        "lashes",
        "brow",
        "eyebrow",
        "end",
        "nub",
        "socket",
        "target",
        "look",
        "highlight",
        "tip",
        "upper",
        "lower",
        "blink",
    ];
    if NOT_THE_EYE.iter().any(|w| is(w)) {
        return None;
    }
    match (is("l") || is("left"), is("r") || is("right")) {
        (true, false) => Some(EyeSide::Left),
        (false, true) => Some(EyeSide::Right),
        _ => None,
    }
}

/// The lower-case words of a name: split at anything not a letter or digit and
/// where a lower-case letter meets a capital (`J_Adj_L_FaceEye`: j, adj, l, face, eye).
fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    let mut previous_lower = false;
    for c in name.chars() {
        if !c.is_alphanumeric() {
            if !current.is_empty() {
                out.push(std::mem::take(&mut current));
            }
            previous_lower = false;
            continue;
        }
        if c.is_uppercase() && previous_lower && !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
        previous_lower = c.is_lowercase() || c.is_ascii_digit();
        current.extend(c.to_lowercase());
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eye_bones_of_the_usual_rigs_are_found_with_their_side() {
        for (name, side) in [
            ("LeftEye", EyeSide::Left),
            ("RightEye", EyeSide::Right),
            ("J_Adj_L_FaceEye", EyeSide::Left),
            ("J_Adj_R_FaceEye", EyeSide::Right),
            ("mixamorig:LeftEye", EyeSide::Left),
            ("eye.L", EyeSide::Left),
            ("DEF-eye.R", EyeSide::Right),
            ("Eye_L", EyeSide::Left),
            ("FACIAL_R_Eye", EyeSide::Right),
            ("eyeball_left", EyeSide::Left),
        ] {
            assert_eq!(eye_side(name), Some(side), "{name}");
        }
    }

    #[test]
    fn a_turn_of_the_eye_turns_forward_toward_the_left_and_up() {
        // A face looking along +Z with +Y up: its left is +X.
        let turn = EyeTurn {
            side: EyeSide::Left,
            up: [0.0, 1.0, 0.0],
            left: [1.0, 0.0, 0.0],
            yaw_full_deg: 30.0,
            pitch_full_deg: 25.0,
        };
        let rotate = quat_rotate;
        let f = rotate(turn.world_rotation(1.0, 0.0), [0.0, 0.0, 1.0]);
        assert!(
            (f[0] - 0.5).abs() < 1e-6 && (f[2] - 0.866_025).abs() < 1e-5,
            "{f:?}"
        );
        let f = rotate(turn.world_rotation(0.0, 1.0), [0.0, 0.0, 1.0]);
        assert!((f[1] - 25f32.to_radians().sin()).abs() < 1e-6, "{f:?}");
    }

    #[test]
    fn other_joints_near_the_eyes_are_not_eye_bones() {
        for name in [
            "Head",
            "LeftEye_end",
            "EyeLid_L",
            "eyelid.L",
            "J_Adj_L_FaceEyeLash",
            "LeftEyebrow",
            "Eye",
            "EyesLookAt",
            "eye_L_upper",
            "LeftHand",
            "eyes",
        ] {
            assert_eq!(eye_side(name), None, "{name}");
        }
    }
}
