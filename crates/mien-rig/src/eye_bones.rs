//! Eye bones: the skeleton joints that turn a face's eyes (Ready Player Me's
//! `LeftEye`, VRoid's `J_Adj_L_FaceEye`, Mixamo's `mixamorig:LeftEye`, Blender's
//! `eye.L`), found by name among a file's skin joints, and how far a gaze channel
//! turns them.

use mien_core::Channel;

/// Degrees an eye bone turns at ±100 % of a yaw channel: the built-in gaze model's
/// full scale (`yaw_full_scale_deg` in `assets/gaze.ron`; a test holds them equal).
pub const YAW_FULL_SCALE_DEG: f32 = 30.0;
/// Degrees an eye bone turns at ±100 % of a pitch channel (`pitch_full_scale_deg`).
pub const PITCH_FULL_SCALE_DEG: f32 = 25.0;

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
    /// The joint and every node below it, whose skin weight turns with it.
    pub nodes: Vec<usize>,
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
