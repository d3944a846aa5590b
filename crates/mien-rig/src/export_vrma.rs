//! Frames as a VRM Animation (`.vrma`, `VRMC_vrm_animation` 1.0): the preset
//! expressions' weights and the gaze, for any VRM avatar, which a VRM runtime
//! (three-vrm's animation loader, UniVRM) plays on it.
//!
//! A VRM runtime sets every morph target its avatar's presets bind from the presets'
//! weights at every frame, so it overrides a baked morph-weight animation of those
//! targets; a `.vrma` drives the presets themselves. Each preset the shipped VRM map
//! drives (`assets/rigs/vrm.ron`: the emotions, the vowels, each eye's blink; not the
//! both-eyes blink, which each eye's own replaces) has a node named after it whose
//! translation's x is the preset's weight (0..1) at every frame, as the specification
//! asks. A `lookAt` node's rotation is the gaze: the two eyes' gaze channels averaged,
//! at the gaze model's full scale, as yaw about +Y (toward the character's left) and
//! pitch about +X (down), in the specification's extrinsic Z-X-Y order. Frame `i` is
//! at `i / fps`, sampled `LINEAR`. A `hips` node, the humanoid's root at a standing
//! figure's height, is not animated: mien moves no body. The avatar's binary presets
//! and overrides are the runtime's to apply.

use mien_core::Frame;
use serde_json::{Value, json};

use crate::arkit_weights::EyeRotations;
use crate::bake::frame_times;
use crate::buffer_writer::BufferWriter;
use crate::container;
use crate::error::BakeError;
use crate::eye_bones::{self, quat_mul};
use crate::rig_map::{Input, RigMap};
use crate::target_name::key;
use crate::vrm::{VrmGroup, VrmPreset};

/// The presets a `.vrma` carries, each with the VRM map's entries that drive it.
fn presets(map: &RigMap) -> Vec<(VrmPreset, Vec<(Input, f64)>)> {
    VrmPreset::ALL
        .into_iter()
        .filter(|p| p.group() != Some(VrmGroup::LookAt) && *p != VrmPreset::Blink)
        .map(|preset| {
            let wanted = key(&preset.map_target(), &map.prefixes);
            let terms: Vec<(Input, f64)> = map
                .entries
                .iter()
                .filter(|e| key(&e.target, &map.prefixes) == wanted)
                .map(|e| (e.input, e.gain))
                .collect();
            (preset, terms)
        })
        .filter(|(_, terms)| !terms.is_empty())
        .collect()
}

/// The gaze of `frame` as the `lookAt` node's rotation `[x, y, z, w]`.
fn look_rotation(frame: &Frame) -> [f32; 4] {
    let eyes = EyeRotations::of(frame);
    let full = eye_bones::full_scale();
    let yaw = (eyes.left[0] + eyes.right[0]) / 2.0 * full.yaw_deg;
    // mien's pitch is + up; the specification's + down.
    let pitch = -(eyes.left[1] + eyes.right[1]) / 2.0 * full.pitch_deg;
    let half = |deg: f32| deg.to_radians() / 2.0;
    let about_y = [0.0, half(yaw).sin(), 0.0, half(yaw).cos()];
    let about_x = [half(pitch).sin(), 0.0, 0.0, half(pitch).cos()];
    quat_mul(about_y, about_x)
}

/// Writes `frames` (frame `i` at `i / fps`) as a `.vrma` whose animation is called
/// `name` (see the module docs).
pub fn write_vrma(frames: &[Frame], fps: f64, name: &str) -> Result<Vec<u8>, BakeError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(BakeError::FrameRate(fps));
    }
    if frames.is_empty() {
        return Err(BakeError::NoFrames);
    }
    let times = frame_times(frames.len(), fps)?;
    let map = RigMap::vrm();
    let presets = presets(&map);
    let mut w = BufferWriter::default();
    let floats =
        |values: &[f32]| -> Vec<u8> { values.iter().flat_map(|v| v.to_le_bytes()).collect() };
    let time = w.raw(
        &floats(&times),
        json!({"componentType": 5126, "count": times.len(), "type": "SCALAR",
               "min": [times[0]], "max": [times[times.len() - 1]]}),
    );
    let mut nodes = Vec::new();
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut declared = serde_json::Map::new();
    for (preset, terms) in &presets {
        let translations: Vec<f32> = frames
            .iter()
            .flat_map(|frame| {
                let sum: f64 = terms.iter().map(|(i, g)| g * i.read(frame)).sum();
                [sum.clamp(0.0, 1.0) as f32, 0.0, 0.0]
            })
            .collect();
        let output = w.raw(
            &floats(&translations),
            json!({"componentType": 5126, "count": frames.len(), "type": "VEC3"}),
        );
        declared.insert(preset.name().to_owned(), json!({"node": nodes.len()}));
        channels.push(json!({"sampler": samplers.len(), "target": {"node": nodes.len(), "path": "translation"}}));
        samplers.push(json!({"input": time, "output": output, "interpolation": "LINEAR"}));
        nodes.push(json!({"name": preset.name()}));
    }
    let rotations: Vec<f32> = frames.iter().flat_map(look_rotation).collect();
    let output = w.raw(
        &floats(&rotations),
        json!({"componentType": 5126, "count": frames.len(), "type": "VEC4"}),
    );
    let look = nodes.len();
    channels.push(json!({"sampler": samplers.len(), "target": {"node": look, "path": "rotation"}}));
    samplers.push(json!({"input": time, "output": output, "interpolation": "LINEAR"}));
    nodes.push(json!({"name": "lookAt"}));
    // The humanoid's root at a standing figure's hips, unanimated: runtimes take a
    // file without one, or with hips at the floor, for one that breaks the VRM T-pose.
    let hips = nodes.len();
    nodes.push(json!({"name": "hips", "translation": [0.0, 0.95, 0.0]}));
    let BufferWriter {
        bin,
        views,
        accessors,
    } = w;
    let document: Value = json!({
        "asset": {"version": "2.0", "generator": "mien (VRM Animation: preset expressions and gaze)"},
        "extensionsUsed": ["VRMC_vrm_animation"],
        "extensions": {"VRMC_vrm_animation": {
            "specVersion": "1.0",
            "humanoid": {"humanBones": {"hips": {"node": hips}}},
            "expressions": {"preset": declared},
            // The head-to-eyes offset of an adult head, for runtimes that retarget the gaze.
            "lookAt": {"node": look, "offsetFromHeadBone": [0.0, 0.06, 0.0]},
        }},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes,
        "animations": [{"name": name, "channels": channels, "samplers": samplers}],
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": views,
        "accessors": accessors,
    });
    Ok(container::write_glb(document.to_string().as_bytes(), &bin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use mien_core::Channel;

    /// The floats of accessor `index` of a `.vrma` this module wrote.
    fn floats(glb: &[u8], index: usize) -> Vec<f32> {
        let parts = container::read(glb).unwrap();
        let doc: Value = serde_json::from_slice(parts.json).unwrap();
        let view =
            &doc["bufferViews"][doc["accessors"][index]["bufferView"].as_u64().unwrap() as usize];
        let start = view["byteOffset"].as_u64().unwrap() as usize;
        let len = view["byteLength"].as_u64().unwrap() as usize;
        parts.bin.unwrap()[start..start + len]
            .chunks(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect()
    }

    #[test]
    fn presets_and_gaze_are_animated_nodes() {
        let mut smile = Frame::NEUTRAL;
        smile[Channel::LowerRaiseMouthCornerLeft] = 50.0;
        smile[Channel::LowerRaiseMouthCornerRight] = 50.0;
        smile[Channel::OpenCloseJaw] = -25.0;
        smile[Channel::YawEyeballLeft] = 100.0;
        smile[Channel::YawEyeballRight] = 100.0;
        let glb = write_vrma(&[Frame::NEUTRAL, smile], 30.0, "line").unwrap();
        let parts = container::read(&glb).unwrap();
        let doc: Value = serde_json::from_slice(parts.json).unwrap();
        let ext = &doc["extensions"]["VRMC_vrm_animation"];
        assert_eq!(ext["specVersion"], "1.0");
        let preset = |name: &str| ext["expressions"]["preset"][name]["node"].as_u64();
        assert!(preset("lookLeft").is_none() && preset("blink").is_none());
        let happy = preset("happy").unwrap() as usize;
        assert_eq!(doc["nodes"][happy]["name"], "happy");
        // The node's translation x is the weight: 0 at rest, 0.5 smiling.
        let channel = doc["animations"][0]["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["target"]["node"] == json!(happy))
            .unwrap();
        let sampler =
            &doc["animations"][0]["samplers"][channel["sampler"].as_u64().unwrap() as usize];
        assert_eq!(
            floats(&glb, sampler["output"].as_u64().unwrap() as usize),
            [0.0, 0.0, 0.0, 0.5, 0.0, 0.0]
        );
        assert_eq!(
            floats(&glb, sampler["input"].as_u64().unwrap() as usize),
            [0.0, 1.0 / 30.0]
        );
        let aa = preset("aa").unwrap();
        assert_eq!(doc["nodes"][aa as usize]["name"], "aa");
        // The gaze 30° to the character's left: a turn about +Y by +30°.
        let look = ext["lookAt"]["node"].as_u64().unwrap() as usize;
        let channel = doc["animations"][0]["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["target"]["node"] == json!(look))
            .unwrap();
        assert_eq!(channel["target"]["path"], "rotation");
        let sampler =
            &doc["animations"][0]["samplers"][channel["sampler"].as_u64().unwrap() as usize];
        let q = floats(&glb, sampler["output"].as_u64().unwrap() as usize);
        assert_eq!(&q[..4], &[0.0, 0.0, 0.0, 1.0]);
        assert!((q[5] - 15f32.to_radians().sin()).abs() < 1e-6, "{q:?}");
        assert!(q[4].abs() < 1e-6 && q[6].abs() < 1e-6, "{q:?}");
    }

    #[test]
    fn bad_rates_and_no_frames_are_errors() {
        assert!(matches!(
            write_vrma(&[Frame::NEUTRAL], 0.0, "x"),
            Err(BakeError::FrameRate(_))
        ));
        assert!(matches!(
            write_vrma(&[], 30.0, "x"),
            Err(BakeError::NoFrames)
        ));
    }
}
