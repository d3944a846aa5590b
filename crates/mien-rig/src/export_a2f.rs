//! Frames as NVIDIA Audio2Face's blend-shape export: one JSON object with `exportFps`,
//! `trackPath`, `numPoses`, `numFrames`, `facsNames` (the 52 ARKit shapes, as ARKit
//! spells them) and `weightMat` (one row of 52 weights, 0..1, per frame).

use std::io::Write;

use mien_core::Frame;

use crate::arkit_weights::{ARKIT_SHAPES, ArkitWeights};

/// Writes `frames` (frame `i` at `i / fps`) in Audio2Face's blend-shape export layout;
/// `track_path` names the audio the animation was made from.
pub fn write_a2f_json(
    w: &mut dyn Write,
    frames: &[Frame],
    fps: f64,
    track_path: &str,
    weights: &ArkitWeights,
) -> std::io::Result<()> {
    use std::fmt::Write as _;
    let mut text = String::from("{\"exportFps\":");
    text.push_str(&serde_json::to_string(&fps)?);
    text.push_str(",\"trackPath\":");
    text.push_str(&serde_json::to_string(track_path)?);
    let _ = write!(
        text,
        ",\"numPoses\":{},\"numFrames\":{},\"facsNames\":",
        ARKIT_SHAPES.len(),
        frames.len()
    );
    text.push_str(&serde_json::to_string(&ARKIT_SHAPES[..])?);
    text.push_str(",\"weightMat\":[");
    let mut shapes = [0.0f32; 52];
    for (i, frame) in frames.iter().enumerate() {
        if i > 0 {
            text.push(',');
        }
        weights.weights(frame, &mut shapes);
        text.push('[');
        for (k, v) in shapes.iter().enumerate() {
            if k > 0 {
                text.push(',');
            }
            let _ = write!(text, "{v}");
        }
        text.push(']');
    }
    text.push_str("]}\n");
    w.write_all(text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_export_reads_back_as_audio2faces_layout() {
        let mut frame = Frame::NEUTRAL;
        frame[mien_core::Channel::OpenCloseJaw] = -50.0;
        let mut out = Vec::new();
        write_a2f_json(
            &mut out,
            &[Frame::NEUTRAL, frame],
            30.0,
            "a.wav",
            &ArkitWeights::shipped(),
        )
        .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(v["exportFps"], 30.0);
        assert_eq!(v["trackPath"], "a.wav");
        assert_eq!(v["numPoses"], 52);
        assert_eq!(v["numFrames"], 2);
        assert_eq!(v["facsNames"][17], "jawOpen");
        let rows = v["weightMat"].as_array().unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[1].as_array().unwrap().len(), 52);
        assert_eq!(rows[1][17], 0.5);
        assert_eq!(rows[0][17], 0.0);
    }
}
