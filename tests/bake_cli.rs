//! End-to-end tests of `mien bake`: every example timeline baked onto faces, the
//! results re-loaded and checked by the Khronos glTF-Validator.

mod support;

use support::{mien, mien_ok, root, scratch, validator_errors};

use std::path::{Path, PathBuf};

use mien_rig::synthetic::{OCULUS_VISEME_TARGETS, SyntheticFace, SyntheticMesh};

/// A small ARKit-named face: a head with mouth and brow targets, and teeth following the jaw.
fn arkit_face(dir: &Path) -> PathBuf {
    let face = SyntheticFace::new(vec![
        SyntheticMesh::new(
            "head",
            &[
                "jawOpen",
                "mouthSmileLeft",
                "mouthSmileRight",
                "mouthFunnel",
                "mouthPucker",
                "browInnerUp",
                "eyeBlinkLeft",
                "eyeBlinkRight",
            ],
        ),
        SyntheticMesh::new("teeth", &["jawOpen"]),
    ]);
    let path = dir.join("arkit.glb");
    std::fs::write(&path, face.to_glb()).unwrap();
    path
}

/// The morph-target weights of the first channel of a baked file's first animation,
/// every frame's in a row.
fn baked_weights(glb: &Path) -> Vec<f32> {
    let gltf = gltf::Gltf::open(glb).expect("the bake re-loads");
    let channel = gltf.animations().next().unwrap().channels().next().unwrap();
    match channel.reader(|_| gltf.blob.as_deref()).read_outputs() {
        Some(gltf::animation::util::ReadOutputs::MorphTargetWeights(w)) => w.into_f32().collect(),
        _ => panic!("morph-target weights"),
    }
}

#[test]
fn every_example_timeline_bakes_validates_and_reloads() {
    let dir = scratch("examples");
    let mut faces = vec![arkit_face(&dir)];
    let head = root().join("assets/faces/head.glb");
    if head.is_file() {
        faces.push(head);
    }
    for face in &faces {
        for (timeline, characters) in [
            ("greeting", &["Mia"][..]),
            ("cutscene", &["Ana", "Ben"]),
            ("dampening", &["Mia"]),
        ] {
            for character in characters {
                let out_dir = dir.join(format!(
                    "{timeline}-{character}-{}",
                    face.file_stem().unwrap().to_string_lossy()
                ));
                let path = root().join("timelines").join(format!("{timeline}.ron"));
                let out = mien(&[
                    "bake",
                    &path.display().to_string(),
                    "--face",
                    &face.display().to_string(),
                    "--character",
                    character,
                    "--out",
                    &out_dir.display().to_string(),
                ]);
                assert!(
                    out.status.success(),
                    "{timeline}/{character}: {}",
                    String::from_utf8_lossy(&out.stderr)
                );
                let glb = out_dir.join("animation.glb");
                let gltf = gltf::Gltf::open(&glb).expect("the bake re-loads");
                let animation = gltf.animations().next().expect("an animation");
                assert_eq!(animation.name(), Some(*character));
                let sampler = animation.samplers().next().unwrap();
                let frames = sampler.input().count();
                let csv = std::fs::read_to_string(out_dir.join("channels.csv")).unwrap();
                assert_eq!(
                    csv.lines().count() - 1,
                    frames,
                    "channels.csv has a row per baked frame"
                );
                assert!(animation.channels().count() >= 1);
                validator_errors(&glb);
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bake_folders_bad_faces_and_two_identical_runs() {
    let dir = scratch("folders");
    let face = arkit_face(&dir).display().to_string();
    let greeting = root().join("timelines/greeting.ron").display().to_string();
    let out_dir = dir.join("out");
    let o = out_dir.display().to_string();
    assert!(
        mien(&["bake", &greeting, "--face", &face, "--out", &o])
            .status
            .success()
    );
    let first = std::fs::read(out_dir.join("animation.glb")).unwrap();
    // mien wrote that folder: it may replace it; the bytes are the same.
    assert!(
        mien(&["bake", &greeting, "--face", &face, "--out", &o])
            .status
            .success()
    );
    assert_eq!(std::fs::read(out_dir.join("animation.glb")).unwrap(), first);
    // A folder mien did not write is refused without --force.
    let theirs = dir.join("theirs");
    std::fs::create_dir_all(&theirs).unwrap();
    std::fs::write(theirs.join("notes.txt"), "mine").unwrap();
    let out = mien(&[
        "bake",
        &greeting,
        "--face",
        &face,
        "--out",
        &theirs.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));
    assert!(
        mien(&[
            "bake",
            &greeting,
            "--face",
            &face,
            "--out",
            &theirs.display().to_string(),
            "--force"
        ])
        .status
        .success()
    );
    assert_eq!(
        std::fs::read_to_string(theirs.join("notes.txt")).unwrap(),
        "mine"
    );
    // Bad faces: not glTF, truncated, missing.
    let readme = root().join("README.md").display().to_string();
    let cut = dir.join("cut.glb");
    std::fs::write(&cut, &std::fs::read(&face).unwrap()[..40]).unwrap();
    for bad in [
        readme,
        cut.display().to_string(),
        "/no/such/face.glb".to_owned(),
    ] {
        let out = mien(&[
            "bake",
            &greeting,
            "--face",
            &bad,
            "--out",
            &dir.join("bad").display().to_string(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(String::from_utf8_lossy(&out.stderr).starts_with("mien: error:"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_character_bakes_and_rig_maps_drive_any_face() {
    let dir = scratch("characters");
    let cutscene = root().join("timelines/cutscene.ron").display().to_string();
    let out_dir = dir.join("out");
    let o = out_dir.display().to_string();
    let out = mien(&["bake", &cutscene, "--out", &o]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !out_dir.join("animation.glb").exists(),
        "two characters: no root file"
    );
    for name in ["Ana", "Ben"] {
        let glb = out_dir.join(name).join("animation.glb");
        let gltf = gltf::Gltf::open(&glb).expect("a valid glTF");
        let animation = gltf.animations().next().expect("an animation");
        assert_eq!(animation.name(), Some(name));
        assert!(out_dir.join(name).join("channels.csv").is_file());
    }
    // One character picked: its files at the root, as for a one-character timeline.
    let one = dir.join("one");
    let out = mien(&[
        "bake",
        &cutscene,
        "--character",
        "Ben",
        "--out",
        &one.display().to_string(),
    ]);
    assert!(out.status.success());
    assert!(one.join("animation.glb").is_file() && !one.join("Ben").exists());

    // A face with its own target names: refused without a map, driven with one.
    let face = SyntheticFace::new(vec![SyntheticMesh::new("head", &["OpenMouth", "SmileL"])]);
    let face_path = dir.join("own.glb");
    std::fs::write(&face_path, face.to_glb()).unwrap();
    let map_path = dir.join("own_map.ron");
    std::fs::write(
        &map_path,
        r#"(
    version: 1,
    name: "own",
    prefixes: [],
    entries: [
        (target: "OpenMouth", channel: OpenCloseJaw, side: negative, gain: 1.0),
        (target: "SmileL", channel: LowerRaiseMouthCornerLeft, side: positive, gain: 1.0),
    ],
)"#,
    )
    .unwrap();
    let greeting = root().join("timelines/greeting.ron").display().to_string();
    let (f, m) = (
        face_path.display().to_string(),
        map_path.display().to_string(),
    );
    let refused = mien(&[
        "bake",
        &greeting,
        "--face",
        &f,
        "--out",
        &dir.join("x").display().to_string(),
    ]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--map"));
    let mapped = dir.join("mapped");
    mien_ok(&[
        "bake",
        &greeting,
        "--face",
        &f,
        "--map",
        &m,
        "--out",
        &mapped.display().to_string(),
    ]);
    let weights = baked_weights(&mapped.join("animation.glb"));
    assert!(
        weights.chunks(2).any(|w| w[0] > 0.2),
        "the mouth opens while Mia speaks"
    );
    assert!(weights.chunks(2).any(|w| w[1] > 0.2), "and smiles");

    // The same map named by the timeline, per character.
    let timeline = dir.join("own.ron");
    std::fs::write(
        &timeline,
        r#"(version: 1, duration_s: 1, characters: [(name: "Kai", face: "own.glb", map: "own_map.ron",
            tracks: [(name: "m", keys: [(time_s: 0, mix: {"joy": 100})])])])"#,
    )
    .unwrap();
    let t = timeline.display().to_string();
    assert!(mien(&["check", &t]).status.success());
    let out = mien(&[
        "bake",
        &t,
        "--out",
        &dir.join("own_out").display().to_string(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn web_encoded_faces_validate_bake_and_reload() {
    let dir = scratch("web_faces");
    let head = mien_rig::Face::open(&root().join("assets/faces/head.glb")).unwrap();
    let greeting = root().join("timelines/greeting.ron").display().to_string();
    let rewritten = |options| mien_rig::rewrite::rewrite(&head, &options);
    for (name, bytes) in [
        (
            "meshopt_quantized",
            rewritten(mien_rig::rewrite::Rewrite {
                quantize: true,
                meshopt: true,
                minus_z_up: true,
                ..Default::default()
            }),
        ),
        (
            "sparse",
            rewritten(mien_rig::rewrite::Rewrite {
                sparse: true,
                quantize: true,
                ..Default::default()
            }),
        ),
        // Google's Draco encoder's own output (tests/fixtures/faces/README.md).
        (
            "draco",
            std::fs::read(root().join("tests/fixtures/faces/draco_face.glb")).unwrap(),
        ),
    ] {
        let face = dir.join(format!("{name}.glb"));
        std::fs::write(&face, bytes).unwrap();
        validator_errors(&face);
        let out_dir = dir.join(name);
        let out = mien(&[
            "bake",
            &greeting,
            "--face",
            &face.display().to_string(),
            "--out",
            &out_dir.display().to_string(),
        ]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let baked = out_dir.join("animation.glb");
        validator_errors(&baked);
        let reloaded = mien_rig::Face::open(&baked).unwrap();
        assert_eq!(reloaded.animation_count(), 1, "{name}");
        assert_eq!(
            reloaded.model(),
            mien_rig::Face::open(&face).unwrap().model(),
            "{name}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A face rigged with visemes for speech, beside ARKit lip names on an empty jaw and
/// VRoid's open mouth (as exporters that add ARKit names to a VRoid avatar leave
/// it): the visemes speak, and the jaw and lip shapes show the expression alone, so
/// a surprised face opens its mouth there without speaking a second time.
#[test]
fn a_viseme_face_shows_the_expressions_jaw_through_its_other_shapes() {
    let dir = scratch("viseme_face");
    let mut names: Vec<&str> = OCULUS_VISEME_TARGETS.to_vec();
    names.extend(["jawOpen", "mouthFunnel", "Fcl_MTH_A"]);
    let mut mesh = SyntheticMesh::new("Face", &names);
    mesh.targets[15].delta = [0.0; 3];
    let face = dir.join("hybrid.glb");
    std::fs::write(&face, SyntheticFace::new(vec![mesh]).to_glb()).unwrap();
    let f = face.display().to_string();
    let inspect = mien(&["rig", "inspect", &f]);
    assert!(
        String::from_utf8_lossy(&inspect.stderr).contains("show the expression alone"),
        "{}",
        String::from_utf8_lossy(&inspect.stderr)
    );
    let baked = |timeline: &Path, out: &str| -> Vec<Vec<f32>> {
        let out_dir = dir.join(out);
        let path = timeline.display().to_string();
        mien_ok(&[
            "bake",
            &path,
            "--face",
            &f,
            "--out",
            &out_dir.display().to_string(),
        ]);
        let weights = baked_weights(&out_dir.join("animation.glb"));
        weights.chunks(names.len()).map(<[f32]>::to_vec).collect()
    };
    let (aa, open) = (10, 17);
    // Six emotions, no voice: the visemes stay silent, the surprised and fearful
    // jaw opens VRoid's mouth.
    let silent = baked(&root().join("timelines/six-emotions.ron"), "six");
    assert!(silent.iter().all(|w| w[aa] == 0.0));
    let widest = silent.iter().map(|w| w[open]).fold(0.0, f32::max);
    assert!(widest > 0.3, "the open mouth reaches {widest}");
    // A spoken line: the visemes speak, and the open mouth follows the
    // expression's jaw alone: frame for frame as it does with the voice muted.
    let greeting = root().join("timelines/greeting.ron");
    let spoken = baked(&greeting, "greeting");
    let text = std::fs::read_to_string(&greeting).unwrap();
    let muted_text = text
        .replace("\"../", &format!("\"{}/", root().display()))
        .replace(
            "(layer: speech, regions: [\"mouth\"], keys: [(time_s: 0.0, gain: 1.0)])",
            "(layer: speech, regions: [\"mouth\"], keys: [(time_s: 0.0, gain: 0.0)])",
        );
    assert!(muted_text.contains("gain: 0.0)])"));
    let muted_path = dir.join("muted.ron");
    std::fs::write(&muted_path, muted_text).unwrap();
    let muted = baked(&muted_path, "muted");
    assert!(spoken.iter().any(|w| w[aa] > 0.3), "the visemes speak");
    assert!(
        muted.iter().all(|w| w[aa] == 0.0),
        "the muted voice moves no viseme"
    );
    assert_eq!(spoken.len(), muted.len());
    assert!(
        spoken.iter().any(|w| w[open] > 0.2),
        "the arc's surprise opens the mouth"
    );
    for (i, (a, b)) in spoken.iter().zip(&muted).enumerate() {
        assert!(
            (a[open] - b[open]).abs() < 1e-6,
            "frame {i}: {} with the voice, {} without",
            a[open],
            b[open]
        );
    }
}
