//! Frames as Live Link Face's CSV: the layout the Live Link Face app records and
//! Unreal's Live Link Face importer reads.
//!
//! One header row, `Timecode,BlendShapeCount,` the 52 shapes in the app's column order
//! and PascalCase spelling, then the head and eye rotations; one row per frame with the
//! timecode `HH:MM:SS:FF.000` (`FF` the frame within its second), the count 61, the
//! weights 0..1 and the rotations −1..1. mien moves no head: its three columns are 0.

use std::io::Write;

use mien_core::Frame;

use crate::arkit_weights::{ARKIT_SHAPES, ArkitWeights, EyeRotations};

/// The shape columns in Live Link Face's order, as it spells them. The app's order
/// differs from ARKit's in two places: `JawRight` before `JawLeft`, `MouthRight`
/// before `MouthLeft`.
pub const LIVE_LINK_SHAPES: [&str; 52] = [
    "EyeBlinkLeft",
    "EyeLookDownLeft",
    "EyeLookInLeft",
    "EyeLookOutLeft",
    "EyeLookUpLeft",
    "EyeSquintLeft",
    "EyeWideLeft",
    "EyeBlinkRight",
    "EyeLookDownRight",
    "EyeLookInRight",
    "EyeLookOutRight",
    "EyeLookUpRight",
    "EyeSquintRight",
    "EyeWideRight",
    "JawForward",
    "JawRight",
    "JawLeft",
    "JawOpen",
    "MouthClose",
    "MouthFunnel",
    "MouthPucker",
    "MouthRight",
    "MouthLeft",
    "MouthSmileLeft",
    "MouthSmileRight",
    "MouthFrownLeft",
    "MouthFrownRight",
    "MouthDimpleLeft",
    "MouthDimpleRight",
    "MouthStretchLeft",
    "MouthStretchRight",
    "MouthRollLower",
    "MouthRollUpper",
    "MouthShrugLower",
    "MouthShrugUpper",
    "MouthPressLeft",
    "MouthPressRight",
    "MouthLowerDownLeft",
    "MouthLowerDownRight",
    "MouthUpperUpLeft",
    "MouthUpperUpRight",
    "BrowDownLeft",
    "BrowDownRight",
    "BrowInnerUp",
    "BrowOuterUpLeft",
    "BrowOuterUpRight",
    "CheekPuff",
    "CheekSquintLeft",
    "CheekSquintRight",
    "NoseSneerLeft",
    "NoseSneerRight",
    "TongueOut",
];

/// The rotation columns after the shapes.
pub const LIVE_LINK_ROTATIONS: [&str; 9] = [
    "HeadYaw",
    "HeadPitch",
    "HeadRoll",
    "LeftEyeYaw",
    "LeftEyePitch",
    "LeftEyeRoll",
    "RightEyeYaw",
    "RightEyePitch",
    "RightEyeRoll",
];

/// The header row, without its line end.
pub fn live_link_header() -> String {
    let mut header = String::from("Timecode,BlendShapeCount");
    for name in LIVE_LINK_SHAPES.iter().chain(&LIVE_LINK_ROTATIONS) {
        header.push(',');
        header.push_str(name);
    }
    header
}

/// The timecode of frame `i` at `fps`: `HH:MM:SS:FF.000`, `FF` the frame within its
/// second (two digits, or more at 100 fps and over).
pub fn timecode(i: usize, fps: f64) -> String {
    let t = i as f64 / fps;
    let whole = t.floor();
    let frame = ((t - whole) * fps + 1e-9).floor() as u64;
    let whole = whole as u64;
    let (h, m, s) = (whole / 3600, whole / 60 % 60, whole % 60);
    format!("{h:02}:{m:02}:{s:02}:{frame:02}.000")
}

/// Writes `frames` (frame `i` at `i / fps`) as Live Link Face CSV, the shapes through
/// `weights`.
pub fn write_live_link_csv(
    w: &mut dyn Write,
    frames: &[Frame],
    fps: f64,
    weights: &ArkitWeights,
) -> std::io::Result<()> {
    use std::fmt::Write as _;
    let order: Vec<usize> = LIVE_LINK_SHAPES
        .iter()
        .map(|name| {
            ARKIT_SHAPES
                .iter()
                .position(|s| s.eq_ignore_ascii_case(name))
                .unwrap_or(0)
        })
        .collect();
    let mut row = live_link_header();
    row.push('\n');
    w.write_all(row.as_bytes())?;
    let mut shapes = [0.0f32; 52];
    for (i, frame) in frames.iter().enumerate() {
        row.clear();
        row.push_str(&timecode(i, fps));
        row.push_str(",61");
        weights.weights(frame, &mut shapes);
        for &k in &order {
            let _ = write!(row, ",{}", shapes[k]);
        }
        let eyes = EyeRotations::of(frame);
        row.push_str(",0,0,0");
        for v in eyes.left.iter().chain(&eyes.right) {
            let _ = write!(row, ",{v}");
        }
        row.push('\n');
        w.write_all(row.as_bytes())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_columns_are_live_link_faces() {
        let header = live_link_header();
        assert!(header.starts_with(
            "Timecode,BlendShapeCount,EyeBlinkLeft,EyeLookDownLeft,EyeLookInLeft,EyeLookOutLeft,EyeLookUpLeft,EyeSquintLeft,EyeWideLeft,EyeBlinkRight,"
        ));
        assert!(header.contains(",JawForward,JawRight,JawLeft,JawOpen,MouthClose,MouthFunnel,MouthPucker,MouthRight,MouthLeft,MouthSmileLeft,"));
        assert!(header.ends_with(
            ",NoseSneerRight,TongueOut,HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll"
        ));
        assert_eq!(header.split(',').count(), 2 + 61);
        // Every shape is one of ARKit's, each once.
        for name in LIVE_LINK_SHAPES {
            assert_eq!(
                ARKIT_SHAPES
                    .iter()
                    .filter(|s| s.eq_ignore_ascii_case(name))
                    .count(),
                1,
                "{name}"
            );
        }
    }

    #[test]
    fn timecodes_count_frames_within_the_second() {
        assert_eq!(timecode(0, 60.0), "00:00:00:00.000");
        assert_eq!(timecode(59, 60.0), "00:00:00:59.000");
        assert_eq!(timecode(61, 60.0), "00:00:01:01.000");
        assert_eq!(timecode(3600 * 30 + 7, 30.0), "01:00:00:07.000");
        assert_eq!(timecode(3, 29.97), "00:00:00:03.000");
    }

    #[test]
    fn rows_carry_the_weights_by_name() {
        let mut frame = Frame::NEUTRAL;
        frame[mien_core::Channel::OpenCloseJaw] = -50.0;
        let mut out = Vec::new();
        write_live_link_csv(
            &mut out,
            &[Frame::NEUTRAL, frame],
            60.0,
            &ArkitWeights::shipped(),
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        let header: Vec<&str> = lines[0].split(',').collect();
        let row: Vec<&str> = lines[2].split(',').collect();
        assert_eq!(row.len(), header.len());
        let jaw = header.iter().position(|h| *h == "JawOpen").unwrap();
        assert_eq!((row[0], row[1], row[jaw]), ("00:00:00:01.000", "61", "0.5"));
    }
}
