//! Binding synthetic faces to the shipped maps: exact weights for known frames,
//! both naming styles, one-sided shapes, shared names across meshes, viseme-only faces.

use mien_core::{Channel, Frame, Viseme};
use mien_rig::synthetic::{OCULUS_VISEME_TARGETS as OCULUS, SyntheticFace, SyntheticMesh};
use mien_rig::{Face, Input, Part, RigBinding, RigMap, Side, TargetStatus};

fn face(meshes: Vec<SyntheticMesh>) -> Face {
    Face::from_slice(&SyntheticFace::new(meshes).to_glb()).expect("the synthetic face loads")
}

fn weights(binding: &RigBinding, frame: &Frame) -> Vec<f32> {
    let mut out = vec![f32::NAN; binding.weight_count()];
    binding.weights(frame, &mut out).expect("the buffer fits");
    out
}

const MOUTH: [&str; 6] = [
    "jawOpen",
    "mouthSmileLeft",
    "mouthSmileRight",
    "mouthFrownLeft",
    "mouthFrownRight",
    "eyeBlinkLeft",
];
const MOUTH_UNDERSCORE: [&str; 6] = [
    "JawOpen",
    "mouthSmile_L",
    "mouthSmile_R",
    "MouthFrown_L",
    "mouthFrown_R",
    "EyeBlink_L",
];

#[test]
fn both_naming_styles_give_the_same_exact_weights() {
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -40.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = 30.0;
    frame[Channel::LowerRaiseMouthCornerRight] = -20.0;
    frame[Channel::CloseEyelidTopLeft] = 75.0;
    for names in [MOUTH, MOUTH_UNDERSCORE] {
        let face = face(vec![SyntheticMesh::new("head", &names)]);
        let binding = RigBinding::automatic(&face).unwrap();
        assert_eq!(binding.weight_count(), 6);
        let expected = [0.4f32, 0.6, 0.0, 0.0, 0.4, 0.75];
        assert_eq!(weights(&binding, &frame), expected, "{names:?}");
        assert!(
            binding.maps()[0].used && !binding.maps()[1].used,
            "{:?}",
            binding.maps()
        );
    }
}

#[test]
fn a_one_sided_smile_moves_only_the_left_corner_target() {
    let face = face(vec![SyntheticMesh::new("head", &MOUTH)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseMouthCornerLeft] = 100.0;
    assert_eq!(weights(&binding, &frame), [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    // Past 100 % the weight clamps to 1; a closed jaw (positive) opens nothing.
    frame[Channel::LowerRaiseMouthCornerLeft] = 140.0;
    frame[Channel::OpenCloseJaw] = 30.0;
    assert_eq!(weights(&binding, &frame), [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
}

#[test]
fn summed_entries_and_non_finite_values() {
    let face = face(vec![SyntheticMesh::new(
        "head",
        &["browInnerUp", "browDown_L", "cheekPuff"],
    )]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseEyebrowInnerLeft] = 40.0;
    frame[Channel::LowerRaiseEyebrowInnerRight] = 40.0;
    frame[Channel::LowerRaiseEyebrowMiddleLeft] = 50.0;
    frame[Channel::SqueezeEyebrowLeft] = 30.0;
    frame[Channel::PuffCheekLeft] = f64::NAN;
    frame[Channel::PuffCheekRight] = 60.0;
    let expected_inner = (0.6f64 * 0.4 + 0.6 * 0.4 + 0.1 * 0.5) as f32;
    let expected_puff = (0.5f64 * 0.6) as f32;
    assert_eq!(
        weights(&binding, &frame),
        [expected_inner, (1.2f64 * 0.3) as f32, expected_puff]
    );
}

#[test]
fn meshes_sharing_names_each_follow_the_jaw() {
    let face = face(vec![
        SyntheticMesh::new("head", &["mouthSmileLeft", "jawOpen"]),
        SyntheticMesh::new("teeth", &["jawOpen"]),
        SyntheticMesh::new("props", &["hatTilt"]),
    ]);
    let binding = RigBinding::automatic(&face).unwrap();
    let driven: Vec<(&str, usize)> = binding
        .driven_meshes()
        .map(|(m, o)| (m.label.as_str(), o))
        .collect();
    assert_eq!(driven, [("head", 0), ("teeth", 2)]);
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -50.0;
    assert_eq!(weights(&binding, &frame), [0.0, 0.5, 0.5]);
    assert_eq!(
        binding.meshes()[2].targets[0].status,
        TargetStatus::Unmapped
    );
    let warnings = binding.warnings().join("\n");
    assert!(
        warnings.contains("props: 1 target matches no rig map and stays at rest: hatTilt"),
        "{warnings}"
    );
    assert!(
        warnings.contains("drive no target of this face"),
        "{warnings}"
    );
}

#[test]
fn a_viseme_only_face_follows_the_speech_layer() {
    let face = face(vec![SyntheticMesh::new("avatar", &OCULUS)]);
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(binding.maps()[1].used, "{:?}", binding.maps());
    assert_eq!(binding.maps()[1].matched, 15);
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Aa.index()] = 0.8;
    frame.visemes[Viseme::Ih.index()] = 0.25;
    frame.visemes[Viseme::Ou.index()] = 1.5;
    frame[Channel::OpenCloseJaw] = -60.0;
    let mut expected = [0.0f32; 15];
    expected[10] = 0.8;
    expected[12] = 0.25;
    expected[14] = 1.0;
    assert_eq!(weights(&binding, &frame), expected);
    assert!(
        binding
            .warnings()
            .iter()
            .any(|w| w.contains("only the speech layer's visemes"))
    );
}

#[test]
fn a_viseme_only_avatar_with_eye_bones_is_told_its_emotions_will_not_show() {
    // A Ready Player Me download with visemes alone: the gaze turns its eye bones, but
    // nothing shows the brows, lids or mouth corners of an emotion.
    let synthetic = SyntheticFace {
        skinned: true,
        joint_name: Some("LeftEye".to_owned()),
        ..SyntheticFace::new(vec![
            SyntheticMesh::new("EyeLeft", &[]),
            SyntheticMesh::new("Wolf3D_Head", &OCULUS),
        ])
    };
    let avatar = Face::from_slice(&synthetic.to_glb()).unwrap();
    let binding = RigBinding::automatic(&avatar).unwrap();
    assert!(!binding.eye_bones().is_empty());
    let warnings = binding.warnings();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("only the speech layer's visemes move it")
                && w.contains("and the gaze its eye bones")
                && w.contains("no emotion shows on it")),
        "{warnings:?}"
    );
    // A face with expression targets hears nothing of it.
    let arkit = face(vec![SyntheticMesh::new("head", &MOUTH)]);
    assert!(
        !RigBinding::automatic(&arkit)
            .unwrap()
            .warnings()
            .iter()
            .any(|w| w.contains("no emotion shows")),
    );
}

#[test]
fn visemes_in_any_case_without_prefix() {
    let face = face(vec![SyntheticMesh::new(
        "avatar",
        &["AA", "ih", "Viseme_OH", "u"],
    )]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    for (v, w) in [
        (Viseme::Aa, 0.1),
        (Viseme::Ih, 0.2),
        (Viseme::Oh, 0.3),
        (Viseme::Ou, 0.4),
    ] {
        frame.visemes[v.index()] = w;
    }
    assert_eq!(weights(&binding, &frame), [0.1, 0.2, 0.3, 0.4]);
}

#[test]
fn arkit_mouth_targets_win_over_viseme_targets() {
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.extend(["jawOpen", "eyeBlinkRight"]);
    let face = face(vec![SyntheticMesh::new("head", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(!binding.maps()[1].used);
    assert!(
        binding.maps()[1]
            .reason
            .contains("ARKit jaw and lip targets")
    );
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Aa.index()] = 1.0;
    frame[Channel::OpenCloseJaw] = -50.0;
    let w = weights(&binding, &frame);
    assert_eq!(&w[..15], &[0.0; 15]);
    assert_eq!(&w[15..], &[0.5, 0.0]);
    assert!(matches!(
        binding.meshes()[0].targets[10].status,
        TargetStatus::NotChosen { .. }
    ));
    assert!(
        binding
            .notes()
            .iter()
            .any(|w| w.contains("15 viseme targets stay at rest"))
    );
}

#[test]
fn a_face_with_eye_targets_and_viseme_mouth_uses_both_maps() {
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.push("eyeBlinkLeft");
    let face = face(vec![SyntheticMesh::new("avatar", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(
        binding
            .maps()
            .iter()
            .filter(|m| !["vroid", "rpm", "vrm"].contains(&m.name.as_str()))
            .all(|m| m.used)
    );
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::PP.index()] = 1.0;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    let w = weights(&binding, &frame);
    assert_eq!((w[1], w[15]), (1.0, 1.0));
}

#[test]
fn known_shapes_without_a_channel_stay_at_rest_as_known() {
    let face = face(vec![SyntheticMesh::new("head", &["tongueOut", "jawOpen"])]);
    let binding = RigBinding::automatic(&face).unwrap();
    assert_eq!(
        binding.meshes()[0].targets[0].status,
        TargetStatus::WithoutChannel {
            map: "arkit52".to_owned()
        }
    );
    assert!(!binding.warnings().iter().any(|w| w.contains("tongueOut")));
}

#[test]
fn nothing_that_maps_is_an_error_naming_the_targets() {
    let face = face(vec![SyntheticMesh::new("blob", &["Key 1", "Key 2"])]);
    let err = RigBinding::automatic(&face).unwrap_err().to_string();
    assert!(
        err.contains("Key 1, Key 2") && err.contains("arkit52"),
        "{err}"
    );
}

#[test]
fn a_user_map_replaces_the_shipped_ones() {
    let map = RigMap::from_ron(
        "mine.ron",
        "(version: 1, name: \"mine\", entries: [(target: \"Key 1\", channel: PressLips, side: positive, gain: 0.5)])",
    )
    .unwrap();
    let face = face(vec![SyntheticMesh::new("blob", &["Key 1", "jawOpen"])]);
    let binding = RigBinding::with_maps(&face, &[map]).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::PressLips] = 80.0;
    frame[Channel::OpenCloseJaw] = -100.0;
    assert_eq!(weights(&binding, &frame), [0.4, 0.0]);
    let TargetStatus::Driven(drives) = &binding.meshes()[0].targets[0].status else {
        panic!("driven")
    };
    assert_eq!(
        drives[0].input,
        Input::Channel(Channel::PressLips, Side::Positive)
    );
}

#[test]
fn a_buffer_of_the_wrong_size_is_refused() {
    let face = face(vec![SyntheticMesh::new("head", &MOUTH)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let err = binding.weights(&Frame::NEUTRAL, &mut [0.0; 5]).unwrap_err();
    assert_eq!((err.expected, err.given), (6, 5));
}

#[test]
fn gaze_follows_the_characters_own_left() {
    let face = face(vec![SyntheticMesh::new(
        "eyes",
        &[
            "eyeLookOutLeft",
            "eyeLookInLeft",
            "eyeLookInRight",
            "eyeLookOutRight",
            "eyeLookUp_L",
            "eyeLookDown_R",
        ],
    )]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    // Both eyes toward the character's left, the left one up, the right one down.
    frame[Channel::YawEyeballLeft] = 50.0;
    frame[Channel::YawEyeballRight] = 50.0;
    frame[Channel::PitchEyeballLeft] = 20.0;
    frame[Channel::PitchEyeballRight] = -10.0;
    assert_eq!(weights(&binding, &frame), [0.5, 0.0, 0.5, 0.0, 0.2, 0.1]);
}

#[test]
fn corner_shapes_alone_leave_speech_to_the_viseme_targets() {
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.extend(["mouthSmileLeft", "mouthSmileRight"]);
    let face = face(vec![SyntheticMesh::new("avatar", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    assert!(
        binding
            .maps()
            .iter()
            .filter(|m| !["vroid", "rpm", "vrm"].contains(&m.name.as_str()))
            .all(|m| m.used),
        "{:?}",
        binding.maps()
    );
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Oh.index()] = 0.75;
    frame[Channel::LowerRaiseMouthCornerRight] = 40.0;
    let w = weights(&binding, &frame);
    assert_eq!((w[13], w[15], w[16]), (0.75, 0.0, 0.8));
}

#[test]
fn arkit_lips_without_a_jaw_that_moves_leave_speech_to_the_visemes() {
    // An exporter that added ARKit names to a face rigged with visemes: its
    // jawOpen moves nothing, its funnel does.
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.extend(["jawOpen", "mouthFunnel", "mouthSmileLeft"]);
    let mut mesh = SyntheticMesh::new("face", &names);
    mesh.targets[15].delta = [0.0; 3];
    let binding = RigBinding::automatic(&face(vec![mesh.clone()])).unwrap();
    assert!(
        binding
            .maps()
            .iter()
            .filter(|m| !["vroid", "rpm", "vrm"].contains(&m.name.as_str()))
            .all(|m| m.used),
        "{:?}",
        binding.maps()
    );
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Aa.index()] = 1.0;
    frame[Channel::OpenCloseJaw] = -50.0;
    frame[Channel::PushPullTopLip] = 40.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = 30.0;
    let w = weights(&binding, &frame);
    // The viseme speaks; the ARKit jaw and lips show the expression's part alone
    // (one layer of speech), none in a frame made by hand; the smile, no speech
    // shape, still follows its corner.
    assert_eq!(w[10], 1.0);
    assert_eq!((w[15], w[16], w[17]), (0.0, 0.0, 0.6));
    assert!(matches!(
        &binding.meshes()[0].targets[16].status,
        TargetStatus::Driven(drives) if drives.iter().all(|d| d.map == "arkit52" && d.part == Part::Expression)
    ));
    assert!(
        binding.notes().iter().any(|n| n.contains(
            "face: 2 ARKit targets show the expression alone, not speech, because the face's visemes carry speech: jawOpen, mouthFunnel"
        )),
        "{:?}",
        binding.notes()
    );
    // A mixed frame's expression part (a pout over the speech) moves the funnel.
    frame.expression[Channel::PushPullTopLip.index()] = 40.0;
    let w = weights(&binding, &frame);
    assert_eq!((w[10], w[16]), (1.0, 0.2));

    // The same face with a jaw that moves speaks through its ARKit targets.
    let mut moving = mesh;
    moving.targets[15].delta = [0.0, 0.25, 0.0];
    let binding = RigBinding::automatic(&face(vec![moving])).unwrap();
    assert!(!binding.maps()[1].used);
    let w = weights(&binding, &frame);
    assert_eq!((w[10], w[15], w[16], w[17]), (0.0, 0.5, 0.2, 0.6));
}

/// Some of the expression shapes of a VRoid Studio face, as VRoid names them.
const VROID: [&str; 8] = [
    "Fcl_BRW_Sorrow",
    "Fcl_BRW_Surprised",
    "Fcl_EYE_Close_L",
    "Fcl_EYE_Close_R",
    "Fcl_EYE_Joy_L",
    "Fcl_MTH_Fun",
    "Fcl_MTH_A",
    "Fcl_ALL_Joy",
];

fn close(actual: &[f32], expected: &[f32]) -> bool {
    actual.len() == expected.len()
        && actual
            .iter()
            .zip(expected)
            .all(|(a, e)| (a - e).abs() < 1e-6)
}

#[test]
fn a_vroid_face_is_driven_through_its_expression_shapes() {
    let face = face(vec![SyntheticMesh::new("Face", &VROID)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let vroid = binding.maps().iter().find(|m| m.name == "vroid").unwrap();
    assert!(vroid.used, "{vroid:?}");
    assert_eq!(vroid.matched, 7, "{vroid:?}");

    // Inner brows raised above the outer ones: the sorrowful brows, by the
    // difference; the outer raise alone gives the surprised ones.
    let mut frame = Frame::NEUTRAL;
    for (channel, value) in [
        (Channel::LowerRaiseEyebrowInnerLeft, 50.0),
        (Channel::LowerRaiseEyebrowInnerRight, 50.0),
        (Channel::LowerRaiseEyebrowOuterLeft, 20.0),
        (Channel::LowerRaiseEyebrowOuterRight, 20.0),
        (Channel::CloseEyelidTopLeft, 100.0),
        (Channel::LiftCheekLeft, 40.0),
        (Channel::LowerRaiseMouthCornerLeft, 30.0),
        (Channel::LowerRaiseMouthCornerRight, 30.0),
        (Channel::OpenCloseJaw, -50.0),
    ] {
        frame[channel] = value;
    }
    let w = weights(&binding, &frame);
    // The character's own left eye closes: VRoid's `_L`.
    assert!(
        close(&w, &[0.51, 0.34, 1.0, 0.0, 0.4, 0.54, 0.8, 0.0]),
        "{w:?}"
    );

    // The whole brow raised (surprise): no sorrow left; the raised top lip
    // (anger's snarl) closes the jaw's vowel.
    frame[Channel::LowerRaiseEyebrowOuterLeft] = 60.0;
    frame[Channel::LowerRaiseEyebrowOuterRight] = 60.0;
    frame[Channel::LowerRaiseTopLip] = 30.0;
    let w = weights(&binding, &frame);
    assert_eq!(w[0], 0.0, "{w:?}");
    assert!(
        (w[1] - 1.0).abs() < 1e-6 && (w[6] - 0.5).abs() < 1e-6,
        "{w:?}"
    );
    // A whole-face preset is known and stays at rest.
    assert!(matches!(
        &binding.meshes()[0].targets[7].status,
        TargetStatus::WithoutChannel { map } if map == "vroid"
    ));
}

#[test]
fn arkit_shapes_that_move_keep_their_regions_on_a_vroid_face() {
    // A "Perfect Sync" VRoid face: ARKit lids and jaw beside VRoid's own shapes.
    let mut names: Vec<&str> = VROID.to_vec();
    names.extend(["eyeBlinkLeft", "eyeBlinkRight", "jawOpen"]);
    let face = face(vec![SyntheticMesh::new("Face", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    frame[Channel::LiftCheekLeft] = 40.0;
    frame[Channel::OpenCloseJaw] = -50.0;
    let w = weights(&binding, &frame);
    // The ARKit lid and jaw move; VRoid's lid and vowel rest; VRoid's smiling eye,
    // in the cheeks, where no ARKit target moves, follows the cheek.
    assert_eq!((w[8], w[10]), (1.0, 0.5), "{w:?}");
    assert_eq!((w[2], w[6]), (0.0, 0.0), "{w:?}");
    assert!((w[4] - 0.4).abs() < 1e-6, "{w:?}");
    let status = |i: usize| &binding.meshes()[0].targets[i].status;
    assert!(matches!(status(2), TargetStatus::NotChosen { map, reason }
        if map == "vroid" && reason == "the face's ARKit targets drive its eyelids"));
    assert!(matches!(status(6), TargetStatus::NotChosen { map, reason }
        if map == "vroid" && reason == "the face's ARKit targets drive its jaw"));
    let vroid = binding.maps().iter().find(|m| m.name == "vroid").unwrap();
    assert!(
        vroid
            .reason
            .contains("its ARKit targets drive its eyelids, jaw"),
        "{vroid:?}"
    );
    assert!(
        binding
            .notes()
            .iter()
            .any(|w| w.contains("Face: 1 VRoid shape stays at rest because the face's ARKit targets drive its jaw: Fcl_MTH_A")),
        "{:?}",
        binding.notes()
    );
}

#[test]
fn visemes_carry_speech_on_a_vroid_face_that_has_them() {
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.extend(["Fcl_MTH_A", "Fcl_MTH_Fun"]);
    let face = face(vec![SyntheticMesh::new("Face", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Aa.index()] = 1.0;
    frame[Channel::OpenCloseJaw] = -50.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = 30.0;
    let w = weights(&binding, &frame);
    // The viseme speaks; VRoid's open mouth shows the expression's part of the jaw
    // alone (speech is shown once), none in a frame made by hand; the smile, no
    // speech shape, follows the corner.
    assert_eq!((w[10], w[15]), (1.0, 0.0), "{w:?}");
    assert!((w[16] - 0.27).abs() < 1e-6, "{w:?}");
    assert!(matches!(&binding.meshes()[0].targets[15].status,
        TargetStatus::Driven(drives) if drives.iter().all(|d| d.map == "vroid" && d.part == Part::Expression)));
    // A surprised jaw over the speech opens it.
    frame.expression[Channel::OpenCloseJaw.index()] = -25.0;
    let w = weights(&binding, &frame);
    assert_eq!(w[10], 1.0);
    assert!(w[15] > 0.2, "{w:?}");
}

#[test]
fn a_target_only_subtractions_would_move_rests_and_says_so() {
    let map = RigMap::from_ron(
        "mine.ron",
        "(version: 1, name: \"mine\", entries: [
            (target: \"frown\", channel: LowerRaiseMouthCornerLeft, side: positive, gain: -1.0),
            (target: \"smile\", channel: LowerRaiseMouthCornerLeft, side: positive, gain: 1.0),
        ])",
    )
    .unwrap();
    let face = face(vec![SyntheticMesh::new("blob", &["frown", "smile"])]);
    let binding = RigBinding::with_maps(&face, &[map]).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::LowerRaiseMouthCornerLeft] = 50.0;
    assert_eq!(weights(&binding, &frame), [0.0, 0.5]);
    assert!(matches!(&binding.meshes()[0].targets[0].status,
        TargetStatus::NotChosen { map, reason } if map == "mine" && reason == "only subtractions in mine would move it"));
    assert!(
        binding.notes().iter().any(|w| w
            == "blob: 1 target of mine stays at rest because only subtractions in mine would move it: frown"),
        "{:?}",
        binding.notes()
    );
}

#[test]
fn a_map_whose_every_match_rests_says_why_in_its_error() {
    let map = RigMap::from_ron(
        "mine.ron",
        "(version: 1, name: \"mine\", entries: [
            (target: \"frown\", channel: LowerRaiseMouthCornerLeft, side: positive, gain: -1.0),
        ])",
    )
    .unwrap();
    let face = face(vec![SyntheticMesh::new("blob", &["frown"])]);
    let error = RigBinding::with_maps(&face, &[map])
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with(
            "every morph target the rig map mine matches stays at rest (frown: only subtractions in mine would move it)"
        ),
        "{error}"
    );
}

/// Ready Player Me's own shapes, in the order its avatars carry them.
const RPM_DEFAULT: [&str; 5] = [
    "mouthOpen",
    "mouthSmile",
    "eyesClosed",
    "eyesLookUp",
    "eyesLookDown",
];

#[test]
fn a_ready_player_me_avatar_smiles_and_blinks_beside_its_visemes() {
    let mut names: Vec<&str> = OCULUS.to_vec();
    names.extend(RPM_DEFAULT);
    let face = face(vec![SyntheticMesh::new("Wolf3D_Head", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let rpm = binding.maps().iter().find(|m| m.name == "rpm").unwrap();
    assert!(rpm.used, "{rpm:?}");
    let mut frame = Frame::NEUTRAL;
    frame.visemes[Viseme::Aa.index()] = 0.6;
    frame[Channel::OpenCloseJaw] = -45.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = 40.0;
    frame[Channel::LowerRaiseMouthCornerRight] = 40.0;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    frame[Channel::CloseEyelidTopRight] = 100.0;
    let w = weights(&binding, &frame);
    // The visemes speak (aa 0.6); mouthOpen shows the expression's part of the jaw
    // alone (none in a frame made by hand), the smile 0.76, the blink whole.
    assert!(
        close(
            &w[10..],
            &[0.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.76, 1.0, 0.0, 0.0]
        ),
        "{w:?}"
    );
    let status = |i: usize| &binding.meshes()[0].targets[i].status;
    assert!(matches!(status(15), TargetStatus::Driven(drives)
        if drives.iter().all(|d| d.map == "rpm" && d.part == Part::Expression)));
    frame.expression[Channel::OpenCloseJaw.index()] = -30.0;
    assert!(weights(&binding, &frame)[15] > 0.2);
    assert!(matches!(status(18), TargetStatus::WithoutChannel { map } if map == "rpm"));
}

#[test]
fn a_ready_player_me_avatar_without_visemes_speaks_through_its_open_mouth() {
    // Its own five shapes alone: before the map, no map matched and it could not be driven.
    let face = face(vec![SyntheticMesh::new("Wolf3D_Head", &RPM_DEFAULT)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -45.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = -30.0;
    assert!(
        close(&weights(&binding, &frame), &[0.45, 0.0, 0.0, 0.0, 0.0]),
        "{:?}",
        weights(&binding, &frame)
    );
}

#[test]
fn arkit_shapes_keep_their_regions_on_a_ready_player_me_avatar() {
    // An avatar downloaded with ARKit shapes and its own: ARKit's smile and blink drive.
    let mut names: Vec<&str> = RPM_DEFAULT.to_vec();
    names.extend([
        "jawOpen",
        "mouthSmileLeft",
        "mouthSmileRight",
        "eyeBlinkLeft",
        "eyeBlinkRight",
    ]);
    let face = face(vec![SyntheticMesh::new("Wolf3D_Head", &names)]);
    let binding = RigBinding::automatic(&face).unwrap();
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -45.0;
    frame[Channel::LowerRaiseMouthCornerLeft] = 40.0;
    frame[Channel::CloseEyelidTopLeft] = 100.0;
    let w = weights(&binding, &frame);
    assert_eq!(&w[..3], &[0.0, 0.0, 0.0], "{w:?}");
    assert!(w[5] > 0.4 && w[6] > 0.7 && w[8] == 1.0, "{w:?}");
}

/// Reallusion's names of the ARKit set on Character Creator and ActorCore heads, in
/// its order, and Apple's names of the same shapes.
const REALLUSION_ARKIT: [(&str, &str); 52] = [
    ("A01_Brow_Inner_Up", "browInnerUp"),
    ("A02_Brow_Down_Left", "browDownLeft"),
    ("A03_Brow_Down_Right", "browDownRight"),
    ("A04_Brow_Outer_Up_Left", "browOuterUpLeft"),
    ("A05_Brow_Outer_Up_Right", "browOuterUpRight"),
    ("A06_Eye_Look_Up_Left", "eyeLookUpLeft"),
    ("A07_Eye_Look_Up_Right", "eyeLookUpRight"),
    ("A08_Eye_Look_Down_Left", "eyeLookDownLeft"),
    ("A09_Eye_Look_Down_Right", "eyeLookDownRight"),
    ("A10_Eye_Look_In_Left", "eyeLookInLeft"),
    ("A11_Eye_Look_In_Right", "eyeLookInRight"),
    ("A12_Eye_Look_Out_Left", "eyeLookOutLeft"),
    ("A13_Eye_Look_Out_Right", "eyeLookOutRight"),
    ("A14_Eye_Blink_Left", "eyeBlinkLeft"),
    ("A15_Eye_Blink_Right", "eyeBlinkRight"),
    ("A16_Eye_Squint_Left", "eyeSquintLeft"),
    ("A17_Eye_Squint_Right", "eyeSquintRight"),
    ("A18_Eye_Wide_Left", "eyeWideLeft"),
    ("A19_Eye_Wide_Right", "eyeWideRight"),
    ("A20_Cheek_Puff", "cheekPuff"),
    ("A21_Cheek_Squint_Left", "cheekSquintLeft"),
    ("A22_Cheek_Squint_Right", "cheekSquintRight"),
    ("A23_Nose_Sneer_Left", "noseSneerLeft"),
    ("A24_Nose_Sneer_Right", "noseSneerRight"),
    ("A25_Jaw_Open", "jawOpen"),
    ("A26_Jaw_Forward", "jawForward"),
    ("A27_Jaw_Left", "jawLeft"),
    ("A28_Jaw_Right", "jawRight"),
    ("A29_Mouth_Funnel", "mouthFunnel"),
    ("A30_Mouth_Pucker", "mouthPucker"),
    ("A31_Mouth_Left", "mouthLeft"),
    ("A32_Mouth_Right", "mouthRight"),
    ("A33_Mouth_Roll_Upper", "mouthRollUpper"),
    ("A34_Mouth_Roll_Lower", "mouthRollLower"),
    ("A35_Mouth_Shrug_Upper", "mouthShrugUpper"),
    ("A36_Mouth_Shrug_Lower", "mouthShrugLower"),
    ("A37_Mouth_Close", "mouthClose"),
    ("A38_Mouth_Smile_Left", "mouthSmileLeft"),
    ("A39_Mouth_Smile_Right", "mouthSmileRight"),
    ("A40_Mouth_Frown_Left", "mouthFrownLeft"),
    ("A41_Mouth_Frown_Right", "mouthFrownRight"),
    ("A42_Mouth_Dimple_Left", "mouthDimpleLeft"),
    ("A43_Mouth_Dimple_Right", "mouthDimpleRight"),
    ("A44_Mouth_Upper_Up_Left", "mouthUpperUpLeft"),
    ("A45_Mouth_Upper_Up_Right", "mouthUpperUpRight"),
    ("A46_Mouth_Lower_Down_Left", "mouthLowerDownLeft"),
    ("A47_Mouth_Lower_Down_Right", "mouthLowerDownRight"),
    ("A48_Mouth_Press_Left", "mouthPressLeft"),
    ("A49_Mouth_Press_Right", "mouthPressRight"),
    ("A50_Mouth_Stretch_Left", "mouthStretchLeft"),
    ("A51_Mouth_Stretch_Right", "mouthStretchRight"),
    ("A52_Tongue_Out", "tongueOut"),
];

#[test]
fn a_character_creator_head_binds_as_an_apple_named_one() {
    let names = |pick: fn(&(&'static str, &'static str)) -> &'static str| -> Vec<&'static str> {
        REALLUSION_ARKIT.iter().map(pick).collect()
    };
    let reallusion = RigBinding::automatic(&face(vec![SyntheticMesh::new(
        "CC_Base_Body",
        &names(|p| p.0),
    )]))
    .unwrap();
    let apple = RigBinding::automatic(&face(vec![SyntheticMesh::new(
        "CC_Base_Body",
        &names(|p| p.1),
    )]))
    .unwrap();
    assert_eq!(reallusion.maps()[0].matched, apple.maps()[0].matched);
    assert!(apple.maps()[0].matched >= 40, "{:?}", apple.maps());
    for (r, a) in reallusion.meshes()[0]
        .targets
        .iter()
        .zip(&apple.meshes()[0].targets)
    {
        assert_eq!(r.status, a.status, "{} and {}", r.name, a.name);
    }
    let frame = {
        let mut f = Frame::NEUTRAL;
        f[Channel::OpenCloseJaw] = -50.0;
        f[Channel::LowerRaiseMouthCornerLeft] = 40.0;
        f
    };
    assert_eq!(weights(&reallusion, &frame), weights(&apple, &frame));
}

#[test]
fn a_shape_a_mesh_carries_twice_is_driven_once() {
    // An ActorCore head carries Reallusion's own shapes beside its numbered ARKit
    // set; some of them have the same name for a map (`Jaw_Open`, `A25_Jaw_Open`),
    // and driving both would open the jaw twice. The first drives; the other rests.
    let binding = RigBinding::automatic(&face(vec![SyntheticMesh::new(
        "CC_Base_Body",
        &[
            "Jaw_Open",
            "Mouth_Smile_L",
            "A25_Jaw_Open",
            "A38_Mouth_Smile_Left",
            "eyeBlink_L",
            "A14_Eye_Blink_Left",
        ],
    )]))
    .unwrap();
    let status = |i: usize| &binding.meshes()[0].targets[i].status;
    for i in [0, 1, 4] {
        assert!(
            matches!(status(i), TargetStatus::Driven(_)),
            "{i}: {:?}",
            status(i)
        );
    }
    for i in [2, 3, 5] {
        assert!(
            matches!(status(i), TargetStatus::NotChosen { map, reason } if map == "arkit52" && reason.contains("earlier target of the same mesh")),
            "{i}: {:?}",
            status(i)
        );
    }
    let mut frame = Frame::NEUTRAL;
    frame[Channel::OpenCloseJaw] = -100.0;
    assert_eq!(weights(&binding, &frame)[..3], [1.0, 0.0, 0.0]);
    let warnings = binding.notes();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("3 ARKit targets stay at rest") && w.contains("A25_Jaw_Open")),
        "{warnings:?}"
    );
}

#[test]
fn meshes_that_rest_the_same_targets_share_one_note() {
    // A Ready Player Me avatar's head and teeth both carry ARKit shapes and visemes.
    let both: Vec<&str> = ["jawOpen", "mouthSmileLeft"]
        .into_iter()
        .chain(OCULUS)
        .collect();
    let binding = RigBinding::automatic(&face(vec![
        SyntheticMesh::new("Wolf3D_Head", &both),
        SyntheticMesh::new("Wolf3D_Teeth", &both),
    ]))
    .unwrap();
    let notes = binding.notes();
    let resting: Vec<&String> = notes.iter().filter(|n| n.contains("at rest")).collect();
    assert_eq!(resting.len(), 1, "{notes:?}");
    assert!(
        resting[0].starts_with(
            "Wolf3D_Head, Wolf3D_Teeth: 15 viseme targets on each stay at rest because"
        ),
        "{notes:?}"
    );
    // A choice of mien's, not a problem: no warning says it.
    let warnings = binding.warnings();
    assert!(
        !warnings.iter().any(|w| w.contains("at rest")),
        "{warnings:?}"
    );
}
