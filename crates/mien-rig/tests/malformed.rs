//! Truncated and mutated faces never panic the loader, the binder or the baker.

use mien_core::Frame;
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::{Face, RigBinding, bake};
use proptest::prelude::*;

fn glb() -> Vec<u8> {
    let mut spec = SyntheticFace::new(vec![
        SyntheticMesh::new("head", &["jawOpen", "mouthSmile_L", "viseme_aa"]),
        SyntheticMesh::new("teeth", &["jawOpen"]),
    ]);
    spec.skinned = true;
    spec.to_glb()
}

/// Loads, binds and bakes whatever loads (at rest, and with every channel and viseme
/// moved); only errors may come back.
fn exercise(bytes: &[u8]) {
    if let Ok(face) = Face::from_slice(bytes)
        && let Ok(binding) = RigBinding::automatic(&face)
    {
        let mut busy = Frame::NEUTRAL;
        busy.channels
            .iter_mut()
            .enumerate()
            .for_each(|(i, c)| *c = if i % 2 == 0 { 70.0 } else { -70.0 });
        busy.visemes.iter_mut().for_each(|v| *v = 0.5);
        let _ = bake(&face, &binding, &[Frame::NEUTRAL, busy], 60.0, "fuzz");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn truncated_glbs_give_errors(cut in 0usize..2000) {
        let glb = glb();
        let cut = cut % glb.len();
        prop_assert!(Face::from_slice(&glb[..cut]).is_err());
    }

    #[test]
    fn mutated_glbs_never_panic(flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..12)) {
        let mut glb = glb();
        for (at, byte) in flips {
            let at = at % glb.len();
            glb[at] = byte;
        }
        exercise(&glb);
    }

    #[test]
    fn mutated_gltf_json_never_panics(flips in proptest::collection::vec((any::<usize>(), b'0'..=b'9'), 1..6)) {
        // Digits land on indices, counts, offsets and lengths as often as anywhere.
        let mut json = SyntheticFace::new(vec![SyntheticMesh::new("head", &["jawOpen", "eyeBlink_L"])]).to_gltf();
        let digits: Vec<usize> = json.iter().enumerate().filter(|(_, b)| b.is_ascii_digit()).map(|(i, _)| i).collect();
        for (at, digit) in flips {
            json[digits[at % digits.len()]] = digit;
        }
        exercise(&json);
    }

    #[test]
    fn mutated_vrm_declarations_never_panic(
        flips in proptest::collection::vec((any::<usize>(), b'0'..=b'9'), 1..6),
        vrm0 in any::<bool>(),
    ) {
        // Digits in a VRM declaration land on nodes, meshes, target indices and weights.
        let mut face = SyntheticFace::bone_eyed("eye", "Bone_1");
        face.meshes[1] = SyntheticMesh::new("head", &["Ah", "Smile", "Close_L"]);
        let bind = |index: usize| serde_json::json!({"morphTargetBinds": [{"node": 1, "index": index, "weight": 0.75}]});
        face.extensions = Some(if vrm0 {
            serde_json::json!({"VRM": {
                "humanoid": {"humanBones": [{"bone": "leftEye", "node": 2}]},
                "firstPerson": {"lookAtTypeName": "BlendShape", "lookAtHorizontalOuter": {"xRange": 90, "yRange": 1}},
                "blendShapeMaster": {"blendShapeGroups": [
                    {"presetName": "a", "binds": [{"mesh": 1, "index": 0, "weight": 100}], "isBinary": true},
                    {"presetName": "joy", "binds": [{"mesh": 1, "index": 1, "weight": 60}]},
                    {"presetName": "lookleft", "binds": [{"mesh": 1, "index": 2, "weight": 100}]},
                ]},
            }})
        } else {
            serde_json::json!({"VRMC_vrm": {
                "humanoid": {"humanBones": {"leftEye": {"node": 2}}},
                "lookAt": {"type": "expression", "rangeMapHorizontalOuter": {"inputMaxValue": 0, "outputScale": 1}},
                "expressions": {"preset": {
                    "aa": bind(0), "happy": bind(1), "blinkLeft": bind(2), "lookLeft": bind(2),
                }},
            }})
        });
        let mut json = face.to_gltf();
        let start = json.windows(4).position(|w| w == b"\"VRM").unwrap_or(0);
        let digits: Vec<usize> = json.iter().enumerate().skip(start).filter(|(_, b)| b.is_ascii_digit()).map(|(i, _)| i).collect();
        for (at, digit) in flips {
            json[digits[at % digits.len()]] = digit;
        }
        exercise(&json);
    }

    #[test]
    fn mutated_draco_streams_never_panic(flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
        // Bytes of the Draco streams of a file Google's encoder wrote: each decodes,
        // or is an error (the decoder is another project's code).
        let (original, streams) = &*DRACO_FACE;
        let mut glb = original.clone();
        for (at, byte) in flips {
            let at = streams[at % streams.len()];
            glb[at] = byte;
        }
        exercise(&glb);
    }
}

/// tests/fixtures/faces/draco_face.glb and the offsets in it of its Draco streams' bytes.
static DRACO_FACE: std::sync::LazyLock<(Vec<u8>, Vec<usize>)> = std::sync::LazyLock::new(|| {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/faces/draco_face.glb"
    );
    let glb = std::fs::read(path).unwrap();
    let json_length = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let json: serde_json::Value = serde_json::from_slice(&glb[20..20 + json_length]).unwrap();
    let bin = 20 + json_length + 8;
    let mut offsets = Vec::new();
    for mesh in json["meshes"].as_array().unwrap() {
        for primitive in mesh["primitives"].as_array().unwrap() {
            let view = &json["bufferViews"]
                [primitive["extensions"]["KHR_draco_mesh_compression"]["bufferView"]
                    .as_u64()
                    .unwrap() as usize];
            let start = bin + view["byteOffset"].as_u64().unwrap_or(0) as usize;
            offsets.extend(start..start + view["byteLength"].as_u64().unwrap() as usize);
        }
    }
    (glb, offsets)
});
