//! VRM avatars: their declared preset expressions driven through `assets/rigs/vrm.ron`
//! (exact weights, binary presets, overrides, look ranges), VRM 0.x read under the
//! 1.0 names, the humanoid's eye bones, and presets left at rest where shapes named
//! for another map move their regions.

use mien_core::{Channel, Frame};
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::vrm::VrmPreset;
use mien_rig::{ExpressionStatus, Face, RigBinding, RigMap, TargetStatus, bake};
use serde_json::{Value, json};

fn weights(binding: &RigBinding, frame: &Frame) -> Vec<f32> {
    let mut out = vec![f32::NAN; binding.weight_count()];
    binding.weights(frame, &mut out).expect("the buffer fits");
    out
}

/// What the binding does with the face's `preset`.
fn status_of(binding: &RigBinding, preset: VrmPreset) -> ExpressionStatus {
    binding
        .expressions()
        .iter()
        .find(|e| e.preset == preset)
        .map(|e| e.status.clone())
        .expect("the face declares the preset")
}

fn close(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

/// A VRM 1.0 avatar whose one mesh's targets have names no map knows.
fn vrm1(happy: Value, aa: Value) -> Face {
    let bind = |index: usize, weight: f64| json!({"morphTargetBinds": [{"node": 0, "index": index, "weight": weight}]});
    let mut presets = json!({
        "blinkLeft": bind(2, 1.0),
        "blinkRight": bind(3, 1.0),
        "blink": bind(4, 1.0),
        "lookLeft": bind(5, 1.0),
        "relaxed": bind(6, 1.0),
    });
    presets["happy"] = happy;
    presets["aa"] = aa;
    let face = SyntheticFace {
        extensions: Some(json!({"VRMC_vrm": {
            "specVersion": "1.0",
            "lookAt": {"type": "expression", "rangeMapHorizontalOuter": {"inputMaxValue": 45.0, "outputScale": 1.0}},
            "expressions": {"preset": presets},
        }})),
        ..SyntheticFace::new(vec![SyntheticMesh::new(
            "Body",
            &[
                "Smile",
                "MouthA",
                "CloseL",
                "CloseR",
                "CloseBoth",
                "EyesL",
                "Calm",
            ],
        )])
    };
    Face::from_slice(&face.to_glb()).expect("the VRM face loads")
}

fn preset(weight: f64, extra: Value) -> Value {
    let mut v = json!({"morphTargetBinds": [{"node": 0, "index": 0, "weight": weight}]});
    if let (Value::Object(v), Value::Object(extra)) = (&mut v, extra) {
        v.extend(extra);
    }
    v
}

fn talking_smile() -> Frame {
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseMouthCornerLeft] = 50.0;
    frame[Channel::LowerRaiseMouthCornerRight] = 50.0;
    frame[Channel::OpenCloseJaw] = -50.0;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    frame[Channel::YawEyeballLeft] = 100.0;
    frame[Channel::YawEyeballRight] = 100.0;
    frame
}

#[test]
fn a_vrm_avatar_is_driven_through_its_declared_presets() {
    let aa = json!({"morphTargetBinds": [{"node": 0, "index": 1, "weight": 1.0}]});
    let face = vrm1(preset(0.8, json!({})), aa);
    let binding = RigBinding::automatic(&face).expect("the presets drive it");
    let vrm = binding.maps().iter().find(|m| m.name == "vrm").unwrap();
    assert!(vrm.used, "{vrm:?}");
    // happy 0.5 × its bind 0.8; aa at the jaw's 50 % × 1.6; the character's left eye
    // closed by its own blink, the both-eyes blink at rest; the eyes 30° to the
    // character's left of the look's 45°; relaxed has no action and rests.
    let w = weights(&binding, &talking_smile());
    assert!(
        close(&w, &[0.4, 0.8, 1.0, 0.0, 0.0, 30.0 / 45.0, 0.0]),
        "{w:?}"
    );
    let status = |p: VrmPreset| status_of(&binding, p);
    assert_eq!(
        status(VrmPreset::Blink),
        ExpressionStatus::Rests("blinkLeft and blinkRight close the eyes one by one".to_owned())
    );
    assert_eq!(
        status(VrmPreset::Relaxed),
        ExpressionStatus::Rests("vrm knows it, mien has no channel for it".to_owned())
    );
    assert_eq!(
        binding.meshes()[0].targets[0].status,
        TargetStatus::Expressions(vec![(VrmPreset::Happy, 0.8)])
    );
    // Targets the presets move are no unmapped targets.
    let warnings = binding.warnings().join("\n");
    assert!(!warnings.contains("Smile"), "{warnings}");
    assert!(warnings.contains("CloseBoth"), "{warnings}");
    // Baked like any other face.
    let baked = bake(
        &face,
        &binding,
        &[Frame::NEUTRAL, talking_smile()],
        30.0,
        "vrm",
    )
    .unwrap();
    assert_eq!(Face::from_slice(&baked).unwrap().animation_count(), 1);
}

#[test]
fn overrides_and_binary_presets_follow_vrm_1_0() {
    let aa = json!({"morphTargetBinds": [{"node": 0, "index": 1, "weight": 1.0}]});
    // A smile that blocks the vowels stops them while it shows at all.
    let face = vrm1(preset(1.0, json!({"overrideMouth": "block"})), aa.clone());
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(
        binding.warnings().contains(
            &"the avatar's VRM happy stops the vowels while it shows (`overrideMouth: block`)"
                .to_owned()
        ),
        "{:?}",
        binding.warnings()
    );
    let w = weights(&binding, &talking_smile());
    assert_eq!((w[0], w[1]), (0.5, 0.0), "{w:?}");
    let mut jaw_only = Frame::NEUTRAL;
    jaw_only[Channel::OpenCloseJaw] = -50.0;
    assert!(close(&weights(&binding, &jaw_only)[..2], &[0.0, 0.8]));

    // One that blends weakens them by its weight: 0.8 × (1 − 0.5).
    let face = vrm1(preset(1.0, json!({"overrideMouth": "blend"})), aa.clone());
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(
        binding.warnings().contains(
            &"the avatar's VRM happy weakens the vowels by its weight (`overrideMouth: blend`)"
                .to_owned()
        ),
        "{:?}",
        binding.warnings()
    );
    let w = weights(&binding, &talking_smile());
    assert!(close(&w[..2], &[0.5, 0.4]), "{w:?}");

    // A binary vowel: 0.8 shows as 1, and weakened at all, not at all; 0.4 as 0.
    let mut binary = aa.clone();
    binary["isBinary"] = json!(true);
    let face = vrm1(
        preset(1.0, json!({"overrideMouth": "blend"})),
        binary.clone(),
    );
    let binding = RigBinding::automatic(&face).unwrap();
    assert_eq!(weights(&binding, &talking_smile())[1], 0.0);
    assert_eq!(weights(&binding, &jaw_only)[1], 1.0);
    jaw_only[Channel::OpenCloseJaw] = -25.0;
    assert_eq!(weights(&binding, &jaw_only)[1], 0.0);

    // A smile that blocks the blinks keeps the eyes open while it shows.
    let face = vrm1(preset(1.0, json!({"overrideBlink": "block"})), aa);
    let w = weights(&RigBinding::automatic(&face).unwrap(), &talking_smile());
    assert!(close(&w[..3], &[0.5, 0.8, 0.0]), "{w:?}");
}

#[test]
fn vrm0_presets_bones_and_shapes_named_for_other_maps() {
    // A VRM 0.x avatar: an eye skinned to a bone no name rule knows, which the
    // humanoid names `leftEye`; a head with an ARKit jaw and two shapes of its own.
    let mut face = SyntheticFace::bone_eyed("EyeMesh", "Bone_07");
    face.meshes[1] = SyntheticMesh::new("Head", &["jawOpen", "Grin", "Wink", "Ah"]);
    let joint = face.joint_node().unwrap();
    face.extensions = Some(json!({"VRM": {
        "humanoid": {"humanBones": [{"bone": "leftEye", "node": joint}]},
        "blendShapeMaster": {"blendShapeGroups": [
            {"presetName": "joy", "binds": [{"mesh": 1, "index": 1, "weight": 100}]},
            {"presetName": "blink_l", "binds": [{"mesh": 1, "index": 2, "weight": 50}]},
            {"presetName": "a", "binds": [{"mesh": 1, "index": 0, "weight": 100}]},
            {"presetName": "o", "binds": [{"mesh": 1, "index": 3, "weight": 100}]},
        ]},
    }}));
    let face = Face::from_slice(&face.to_glb()).unwrap();
    assert_eq!(face.vrm().unwrap().version, "0.x");
    let binding = RigBinding::automatic(&face).unwrap();
    assert_eq!(binding.eye_bones().len(), 1);
    assert_eq!(binding.eye_bones()[0].1, "Bone_07");
    let status = |p: VrmPreset| status_of(&binding, p);
    // The ARKit jaw drives the jaw: the whole-face joy and the vowels rest; the
    // vowel bound to the ARKit target itself says so.
    assert_eq!(
        status(VrmPreset::Happy),
        ExpressionStatus::Rests("the face's arkit52 targets drive its jaw".to_owned())
    );
    assert_eq!(
        status(VrmPreset::Oh),
        ExpressionStatus::Rests("the face's arkit52 targets drive its jaw".to_owned())
    );
    assert_eq!(
        status(VrmPreset::Aa),
        ExpressionStatus::Rests("its target jawOpen is driven by name".to_owned())
    );
    // blink_l's bind weight 50 is 0.5.
    let mut frame = Frame::NEUTRAL;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    frame[Channel::OpenCloseJaw] = -40.0;
    let w = weights(&binding, &frame);
    assert_eq!(binding.meshes()[0].label, "Head");
    assert!(close(&w, &[0.4, 0.0, 0.5, 0.0]), "{w:?}");

    // A user's map drives the presets it names as given, whatever else moves; it
    // names them by their 1.0 names only (`vrm:joy` is no preset).
    let mine = RigMap::from_ron(
        "mine.ron",
        r#"(version: 1, name: "mine", entries: [
            (target: "vrm:joy", channel: LowerRaiseMouthCornerLeft, side: positive, gain: 1.0),
            (target: "vrm:happy", channel: LowerRaiseMouthCornerRight, side: positive, gain: 1.0),
        ])"#,
    )
    .unwrap();
    let binding = RigBinding::with_maps(&face, &[mine]).unwrap();
    frame[Channel::LowerRaiseMouthCornerRight] = 30.0;
    let w = weights(&binding, &frame);
    assert!(close(&w, &[0.0, 0.3, 0.0, 0.0]), "{w:?}");
}
