//! End-to-end tests of `mien rig inspect`: the real binary on faces the tests write
//! (tiny glTF files with known targets, from `mien_rig::synthetic`).

mod support;

use support::{mien, stderr, stdout};

use std::path::PathBuf;

use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};

/// Writes `bytes` as `name` in this test binary's scratch folder and returns its path.
fn write(name: &str, bytes: &[u8]) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("rig_cli");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path.display().to_string()
}

/// Bakes `timeline` onto the face at `face` into a new scratch folder named after
/// `scratch`; returns the scratch folder, whose `out` holds the bake.
fn bake_onto(timeline: &str, face: &str, scratch: &str) -> support::Scratch {
    let dir = support::scratch(scratch);
    let out_dir = dir.join("out");
    let out = mien(&[
        "bake",
        timeline,
        "--face",
        face,
        "--out",
        &out_dir.display().to_string(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    dir
}

fn character() -> SyntheticFace {
    let mut face = SyntheticFace::new(vec![
        SyntheticMesh::new(
            "head",
            &[
                "jawOpen",
                "mouthSmile_L",
                "mouthSmile_R",
                "eyeBlinkLeft",
                "tongueOut",
                "viseme_aa",
                "hatTilt",
            ],
        ),
        SyntheticMesh::new("teeth", &["jawOpen"]),
    ]);
    face.skinned = true;
    face
}

#[test]
fn csv_lists_every_target_with_what_drives_it() {
    let path = write("character_csv.glb", &character().to_glb());
    let out = mien(&["rig", "inspect", &path, "--format", "csv"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("mesh,mesh_index,target_index,target,max_delta,driven_by")
    );
    let rows: Vec<&str> = lines.collect();
    let targets: usize = mien_rig::Face::open(std::path::Path::new(&path))
        .unwrap()
        .meshes()
        .iter()
        .map(|m| m.target_count)
        .sum();
    assert_eq!(rows.len(), targets, "{text}");
    assert!(
        rows.iter()
            .any(|r| r.starts_with("head,0,0,jawOpen,") && r.ends_with(",OpenCloseJaw- ×1")),
        "{text}"
    );
    // A reason with a comma is one quoted field.
    assert!(
        rows.iter()
            .all(|r| r.matches(',').count() == 5 || r.contains('"')),
        "{text}"
    );
}

#[test]
fn the_table_shows_meshes_targets_maps_and_inputs() {
    let path = write("character.glb", &character().to_glb());
    let out = mien(&["rig", "inspect", &path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("2 meshes, 2 nodes with meshes, 1 skins, 0 animations"),
        "{text}"
    );
    assert!(
        text.contains("arkit52    used")
            && text.contains("the face has 2 ARKit jaw and lip targets"),
        "{text}"
    );
    assert!(text.contains("oculus15   not used"), "{text}");
    assert!(
        text.contains("mesh head (index 0): 7 morph targets"),
        "{text}"
    );
    assert!(text.contains("skin 0"), "{text}");
    assert!(
        text.contains("mouthSmile_L") && text.contains("LowerRaiseMouthCornerLeft+ ×2"),
        "{text}"
    );
    assert!(
        text.contains("(at rest: arkit52 knows it, mien has no channel for it)"),
        "{text}"
    );
    assert!(
        text.contains(
            "(at rest: oculus15 matches it, but the face's ARKit jaw and lip targets carry speech)"
        ),
        "{text}"
    );
    assert!(text.contains("(at rest: no map matches it)"), "{text}");
    assert!(
        text.contains("OpenCloseJaw-") && text.contains("head/jawOpen ×1, teeth/jawOpen ×1"),
        "{text}"
    );
    let messages = stderr(&out);
    assert!(
        messages.contains(&format!(
            "mien: warning: {path}: head: 1 target matches no rig map and stays at rest: hatTilt"
        )),
        "{messages}"
    );
    assert!(
        messages.contains(&format!(
            "mien: note: {path}: head: 1 viseme target stays at rest because the face's ARKit jaw and lip targets carry speech: viseme_aa"
        )),
        "{messages}"
    );
}

#[test]
fn json_has_every_target_with_its_drives() {
    let path = write("character.gltf", &character().to_gltf());
    let out = mien(&["rig", "inspect", &path, "--format", "json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["format"], "gltf");
    assert_eq!(v["weight_count"], 8);
    let head = &v["meshes"][0]["targets"];
    assert_eq!(head[1]["name"], "mouthSmile_L");
    assert_eq!(head[1]["drives"][0]["channel"], "LowerRaiseMouthCornerLeft");
    assert_eq!(head[1]["drives"][0]["side"], "positive");
    assert_eq!(head[1]["drives"][0]["gain"], 2.0);
    assert_eq!(head[0]["drives"][0]["side"], "negative");
    assert_eq!(head[4]["status"], "without_channel");
    assert_eq!(head[5]["status"], "not_chosen");
    assert_eq!(head[6]["status"], "unmapped");
    assert_eq!(v["meshes"][1]["weights_offset"], 7);
    assert_eq!(
        v["meshes"][0]["primitives"][0]["max_displacement"][1],
        2.0 / 64.0
    );
    assert_eq!(v["maps"][1]["used"], false);
    assert!(
        v["unmapped_channels"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c == "PressLips")
    );
}

#[test]
fn a_viseme_face_says_why_the_viseme_map_is_used() {
    let face = SyntheticFace::new(vec![SyntheticMesh::new(
        "avatar",
        &["viseme_sil", "viseme_PP", "viseme_I", "viseme_U"],
    )]);
    let path = write("avatar.glb", &face.to_glb());
    let out = mien(&["rig", "inspect", &path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("oculus15   used")
            && text.contains("the face has no ARKit jaw or lip targets"),
        "{text}"
    );
    assert!(
        text.contains("viseme ih ×1") && text.contains("viseme ou ×1"),
        "{text}"
    );
    assert!(stderr(&out).contains("only the speech layer's visemes move it"));
}

#[test]
fn a_user_map_replaces_the_shipped_ones() {
    let face = SyntheticFace::new(vec![SyntheticMesh::new("blob", &["Key 1", "jawOpen"])]);
    let path = write("blob.glb", &face.to_glb());
    let map = write(
        "blob_rig.ron",
        b"(version: 1, name: \"blob\", entries: [(target: \"key_1\", channel: PressLips, side: positive, gain: 0.5)])",
    );
    let out = mien(&["rig", "inspect", &path, "--map", &map, "--format", "json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["maps"][0]["name"], "blob");
    assert_eq!(v["meshes"][0]["targets"][0]["drives"][0]["gain"], 0.5);
    assert_eq!(v["meshes"][0]["targets"][1]["status"], "unmapped");

    let bad = write(
        "bad_rig.ron",
        b"(version: 1, name: \"x\",\n entries: [(target: \"a\", chanel: PressLips)])",
    );
    let out = mien(&["rig", "inspect", &path, "--map", &bad]);
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    assert!(
        message.starts_with("mien: error: ") && message.contains("bad_rig.ron:2:"),
        "{message}"
    );
}

/// Runs `mien rig inspect` on `bytes` and returns the error line, checking exit 2.
fn refused(name: &str, bytes: &[u8]) -> String {
    let path = write(name, bytes);
    let out = mien(&["rig", "inspect", &path]);
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{name}: {message}");
    assert!(out.stdout.is_empty());
    assert!(
        message.starts_with("mien: error: ") && !message.contains("panicked"),
        "{message}"
    );
    assert_eq!(message.lines().count(), 1, "{message}");
    message
}

#[test]
fn bad_faces_are_clear_errors_with_exit_2() {
    let no_targets = SyntheticFace::new(vec![SyntheticMesh::new("statue", &[])]).to_glb();
    assert!(refused("statue.glb", &no_targets).contains("no morph targets"));
    // A face that is not there is named once.
    let out = mien(&["rig", "inspect", "no_such_face.glb"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out).trim_end(),
        "mien: error: no_such_face.glb: cannot read the face: no such file"
    );
    let mut compressed = character();
    compressed.required_extensions = vec!["EXT_mesh_gpu_instancing".to_owned()];
    assert!(refused("compressed.glb", &compressed.to_glb()).contains("`EXT_mesh_gpu_instancing`"));
    let glb = character().to_glb();
    assert!(refused("truncated.glb", &glb[..glb.len() / 2]).contains("truncated"));
    assert!(refused("picture.glb", b"\x89PNG\r\n\x1a\n....").contains("not a glTF file"));
    let unmatched = SyntheticFace::new(vec![SyntheticMesh::new("blob", &["Key 1"])]).to_glb();
    assert!(refused("unmatched.glb", &unmatched).contains("no morph target of the face matches"));
    let out = mien(&["rig", "inspect", "/nonexistent/face.glb"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("cannot read"));
}

/// The `max_displacement` of every target of the first mesh in `inspect --format json`.
fn displacements(path: &str) -> Vec<f64> {
    let out = mien(&["rig", "inspect", path, "--format", "json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let mesh = &json["meshes"][0];
    let targets = mesh["primitives"][0]["max_displacement"]
        .as_array()
        .unwrap_or_else(|| panic!("{mesh}"));
    targets.iter().map(|d| d.as_f64().unwrap()).collect()
}

#[test]
fn sparse_quantized_and_compressed_targets_report_their_true_deltas() {
    let head_path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/faces/head.glb");
    let head = mien_rig::Face::open(head_path.as_ref()).unwrap();
    let plain = displacements(head_path);
    assert!(
        plain.iter().filter(|d| **d > 0.001).count() > 40,
        "{plain:?}"
    );
    let sparse = mien_rig::rewrite::rewrite(
        &head,
        &mien_rig::rewrite::Rewrite {
            sparse: true,
            meshopt: true,
            ..Default::default()
        },
    );
    let path = write("sparse_head.glb", &sparse);
    for (got, want) in displacements(&path).iter().zip(&plain) {
        assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    }
}

#[test]
fn a_vroid_face_needs_no_map_and_bakes() {
    // VRoid Studio's names: its shapes drive the face without a map.
    let face = SyntheticFace::new(vec![SyntheticMesh::new(
        "Face",
        &[
            "Fcl_ALL_Joy",
            "Fcl_BRW_Sorrow",
            "Fcl_EYE_Close_L",
            "Fcl_EYE_Joy_L",
            "Fcl_MTH_Fun",
            "Fcl_MTH_A",
        ],
    )]);
    let path = write("vroid.glb", &face.to_glb());
    let out = mien(&["rig", "inspect", &path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("vroid      used")
            && text.contains("the face has 5 VRoid expression shapes that move"),
        "{text}"
    );
    assert!(
        text.contains("LowerRaiseEyebrowInnerLeft+ ×0.85")
            && text.contains("LowerRaiseEyebrowOuterLeft+ ×-0.85")
            && text.contains("LiftCheekLeft+ ×1")
            && text.contains("vroid knows it, mien has no channel for it"),
        "{text}"
    );
    let dir = support::scratch("vroid_bake");
    let out_dir = dir.join("out");
    let out = mien(&[
        "bake",
        "timelines/six-emotions.ron",
        "--face",
        &path,
        "--out",
        &out_dir.display().to_string(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out_dir.join("animation.glb").is_file());
}

#[test]
fn eye_bones_are_reported_with_their_side() {
    let face = SyntheticFace::bone_eyed("EyeRight", "mixamorig:RightEye");
    let joint = face.joint_node().unwrap();
    let path = write("bone_eyed.gltf", &face.to_gltf());
    let out = mien(&["rig", "inspect", &path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("eye bone   mixamorig:RightEye turns the right eye with its gaze channels"),
        "{text}"
    );
    assert!(
        stderr(&out).contains(&format!(
            "mien: note: {path}: the gaze channels turn the eye bones mixamorig:RightEye (in renders"
        )),
        "{}",
        stderr(&out)
    );
    let out = mien(&["rig", "inspect", &path, "--format", "json"]);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        report["eye_bones"],
        serde_json::json!([{"side": "right", "bone": "mixamorig:RightEye"}])
    );
    // A bake turns the bone: a rotation channel on its node, in a valid file.
    let dir = support::scratch("bone_eyed_bake");
    let out_dir = dir.join("out");
    let out = mien(&[
        "bake",
        "timelines/gaze.ron",
        "--character",
        "Ana",
        "--face",
        &path,
        "--out",
        &out_dir.display().to_string(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let baked = out_dir.join("animation.glb");
    let gltf = gltf::Gltf::from_slice(&std::fs::read(&baked).unwrap()).unwrap();
    let animation = gltf.animations().next().unwrap();
    assert!(
        animation.channels().any(
            |c| c.target().property() == gltf::animation::Property::Rotation
                && c.target().node().index() == joint
        ),
        "the eye bone's rotation is animated"
    );
    if let Some(errors) = support::validator_errors(&baked) {
        assert_eq!(
            errors,
            0,
            "the Khronos validator finds errors in {}",
            baked.display()
        );
    }
}

#[test]
fn a_vrm_avatar_is_driven_by_its_declared_presets_and_bakes() {
    // Targets named by an artist (no shipped map knows them), which the file's
    // VRM 1.0 declaration makes its presets.
    let mut face = SyntheticFace::new(vec![SyntheticMesh::new(
        "Body",
        &["Egao", "KuchiA", "MabatakiL", "MabatakiR"],
    )]);
    let bind = |index: usize| serde_json::json!({"morphTargetBinds": [{"node": 0, "index": index, "weight": 1.0}]});
    face.extensions = Some(serde_json::json!({"VRMC_vrm": {
        "specVersion": "1.0",
        "expressions": {"preset": {
            "happy": bind(0), "aa": bind(1), "blinkLeft": bind(2), "blinkRight": bind(3),
            "relaxed": bind(0),
        }},
    }}));
    let path = write("avatar.vrm", &face.to_glb());
    let out = mien(&["rig", "inspect", &path]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("vrm        used")
            && text.contains("the face is a VRM 1.0 avatar with 5 preset expressions"),
        "{text}"
    );
    assert!(
        text.lines()
            .any(|l| l.starts_with("    0  Egao") && l.ends_with("VRM happy ×1"))
            && text.contains("  happy       LowerRaiseMouthCornerLeft+ ×0.5"),
        "{text}"
    );
    assert!(
        text.contains(
            "  relaxed     (at rest: vrm knows it, mien has no channel for it) -> Body/Egao ×1"
        ),
        "{text}"
    );
    assert!(!stderr(&out).contains("Egao"), "{}", stderr(&out));
    let out = mien(&["rig", "inspect", &path, "--format", "json"]);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["vrm"]["version"], "1.0");
    assert_eq!(report["vrm"]["expressions"][0]["preset"], "happy");
    assert_eq!(report["vrm"]["expressions"][0]["status"], "driven");
    assert_eq!(
        report["meshes"][0]["targets"][1]["expressions"],
        serde_json::json!([{"preset": "aa", "weight": 1.0}])
    );
    let dir = bake_onto("timelines/six-emotions.ron", &path, "vrm_bake");
    let out_dir = dir.join("out");
    let baked = out_dir.join("animation.glb");
    let gltf = gltf::Gltf::from_slice(&std::fs::read(&baked).unwrap()).unwrap();
    let animation = gltf.animations().next().unwrap();
    assert!(
        animation
            .channels()
            .any(|c| c.target().property() == gltf::animation::Property::MorphTargetWeights)
    );
    // The presets' own animation, for VRM runtimes.
    let vrma = out_dir.join("animation.vrma");
    let gltf = gltf::Gltf::from_slice(&std::fs::read(&vrma).unwrap()).unwrap();
    let names: Vec<&str> = gltf.nodes().filter_map(|n| n.name()).collect();
    assert!(
        names.contains(&"happy") && names.contains(&"aa") && names.contains(&"lookAt"),
        "{names:?}"
    );
    for file in [&baked, &vrma] {
        if let Some(errors) = support::validator_errors(file) {
            assert_eq!(
                errors,
                0,
                "the Khronos validator finds errors in {}",
                file.display()
            );
        }
    }
}

#[test]
fn a_vrm_avatars_bake_plays_in_three_vrm() {
    // The shipped head as a VRM 1.0 avatar with its own target names and a humanoid.
    let head = mien_rig::Face::open(&support::root().join("assets/faces/head.glb")).unwrap();
    let avatar = mien_rig::rewrite::rewrite(
        &head,
        &mien_rig::rewrite::Rewrite {
            vrm: true,
            ..Default::default()
        },
    );
    let path = write("head.vrm", &avatar);
    let dir = bake_onto("timelines/greeting.ron", &path, "vrm_three");
    let out_dir = dir.join("out");
    let vrma = out_dir.join("animation.vrma");
    if let Some(errors) = support::validator_errors(&vrma) {
        assert_eq!(errors, 0);
    }
    let Some(report) = support::three_vrm_play(&vrma, std::path::Path::new(&path)) else {
        return;
    };
    // three-vrm reads every preset and the gaze, finds them on the avatar, and the
    // greeting's smile and speech move its morph targets.
    let presets: Vec<&str> = report["presets"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|p| p.as_str())
        .collect();
    assert!(
        presets.contains(&"happy") && presets.contains(&"aa"),
        "{report}"
    );
    assert_eq!(report["look_at"], true, "{report}");
    assert!(report["peaks"]["happy"].as_f64().unwrap() > 0.5, "{report}");
    assert!(report["peaks"]["aa"].as_f64().unwrap() > 0.5, "{report}");
    assert!(report["influence"].as_f64().unwrap() > 0.5, "{report}");
}
