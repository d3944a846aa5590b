//! End-to-end tests of `mien render`: a short timeline rendered small, the output
//! folder checked, and bad faces and foreign folders refused.

mod support;

use support::{mien, root, scratch};

use std::process::Command;

/// A third of a second: a smile arriving, at 30 fps (11 frames).
const SHORT: &str = r#"(
    version: 1,
    fps: 30,
    duration_s: 0.3333333333333333,
    characters: [(name: "Mia", tracks: [(keys: [(time_s: 0.0, mix: {"joy": 10}), (time_s: 0.3, mix: {"joy": 100}, ease: smooth)])])],
)"#;

#[test]
fn a_short_timeline_renders_its_folder() {
    let dir = scratch("short");
    let timeline = dir.join("short.ron");
    std::fs::write(&timeline, SHORT).unwrap();
    let out_dir = dir.join("out");
    let args = [
        "render",
        &timeline.display().to_string(),
        "--size",
        "64",
        "--style",
        "drawing",
        "--out",
        &out_dir.display().to_string(),
    ]
    .map(str::to_owned);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = mien(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let frames: Vec<_> = std::fs::read_dir(out_dir.join("frames")).unwrap().collect();
    assert_eq!(frames.len(), 11);
    for name in [
        "frames/000000.png",
        "frames/000010.png",
        "contact.png",
        "animation.glb",
        "channels.csv",
        ".mien-output",
    ] {
        assert!(out_dir.join(name).is_file(), "{name}");
    }
    let png = std::fs::read(out_dir.join("frames/000010.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let first = std::fs::read(out_dir.join("frames/000000.png")).unwrap();
    assert_ne!(first, png, "the smile changes the picture");
    let has_ffmpeg = Command::new("ffmpeg").arg("-version").output().is_ok();
    assert_eq!(out_dir.join("preview.mp4").is_file(), has_ffmpeg);
    // mien wrote the folder: a second run replaces it and gives the same bytes. It
    // runs as on a headless server (no Wayland runtime folder): stderr holds mien's
    // own lines only, no graphics library's stray "error:".
    let again = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(&args)
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    assert!(again.status.success());
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(
        stderr.lines().all(|line| line.starts_with("mien: ")),
        "{stderr}"
    );
    assert_eq!(
        std::fs::read(out_dir.join("frames/000010.png")).unwrap(),
        png,
        "deterministic frames"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_faces_and_foreign_folders_are_refused() {
    let dir = scratch("refused");
    let timeline = dir.join("short.ron");
    std::fs::write(&timeline, SHORT).unwrap();
    let t = timeline.display().to_string();
    let readme = root().join("README.md").display().to_string();
    let out = mien(&[
        "render",
        &t,
        "--face",
        &readme,
        "--out",
        &dir.join("a").display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("mien: error:"));
    let theirs = dir.join("theirs");
    std::fs::create_dir_all(&theirs).unwrap();
    std::fs::write(theirs.join("keep.txt"), "mine").unwrap();
    let out = mien(&[
        "render",
        &t,
        "--size",
        "32",
        "--out",
        &theirs.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));
    assert_eq!(
        std::fs::read_to_string(theirs.join("keep.txt")).unwrap(),
        "mine"
    );
    let out = mien(&["render", &t, "--size", "8"]);
    assert_eq!(out.status.code(), Some(2), "a size below 16 is refused");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_character_is_in_frame_side_by_side() {
    let dir = scratch("pair");
    let timeline = dir.join("pair.ron");
    std::fs::write(
        &timeline,
        r#"(
    version: 1,
    fps: 12,
    duration_s: 0.5,
    characters: [
        (name: "Ana", tracks: [(keys: [(time_s: 0.0, mix: {"sadness": 100})])]),
        (name: "Ben", tracks: [(keys: [(time_s: 0.0, mix: {"joy": 100})])]),
    ],
)"#,
    )
    .unwrap();
    let t = timeline.display().to_string();
    let out_dir = dir.join("out");
    let o = out_dir.display().to_string();
    let out = mien(&["render", &t, "--size", "48", "--out", &o]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let frame =
        mien_render::Image::from_png(&std::fs::read(out_dir.join("frames/000003.png")).unwrap())
            .unwrap();
    assert_eq!(
        (frame.width(), frame.height()),
        (96, 48),
        "two 48-pixel squares"
    );
    let half = |x0: u32| -> Vec<[u8; 4]> {
        (0..48)
            .flat_map(|y| (x0..x0 + 48).map(move |x| (x, y)))
            .map(|(x, y)| frame.pixel(x, y).unwrap())
            .collect()
    };
    assert_ne!(half(0), half(48), "each character shows its own emotion");
    for name in ["Ana", "Ben"] {
        assert!(out_dir.join(name).join("animation.glb").is_file(), "{name}");
    }
    // --character picks one: a single square, its files at the root.
    let one = dir.join("one");
    let out = mien(&[
        "render",
        &t,
        "--size",
        "48",
        "--character",
        "Ben",
        "--out",
        &one.display().to_string(),
    ]);
    assert!(out.status.success());
    let frame =
        mien_render::Image::from_png(&std::fs::read(one.join("frames/000000.png")).unwrap())
            .unwrap();
    assert_eq!((frame.width(), frame.height()), (48, 48));
    assert!(one.join("animation.glb").is_file());
    let sheet =
        mien_render::Image::from_png(&std::fs::read(one.join("contact.png")).unwrap()).unwrap();
    assert!(sheet.width() > 48 && sheet.height() >= 48);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_compressed_turned_textured_face_renders_from_another_camera() {
    let dir = scratch("web_face");
    let timeline = dir.join("short.ron");
    std::fs::write(&timeline, SHORT).unwrap();
    let head = mien_rig::Face::open(&root().join("assets/faces/head.glb")).unwrap();
    let png = mien_render::Image::from_rgba(2, 1, vec![200, 60, 60, 255, 60, 60, 200, 255])
        .unwrap()
        .to_png()
        .unwrap();
    let face = |texture: Vec<u8>| {
        mien_rig::rewrite::rewrite(
            &head,
            &mien_rig::rewrite::Rewrite {
                quantize: true,
                meshopt: true,
                minus_z_up: true,
                texture: Some(texture),
                ..Default::default()
            },
        )
    };
    let good = dir.join("web_face.glb");
    std::fs::write(&good, face(png)).unwrap();
    let t = timeline.display().to_string();
    // Renders the timeline with `face` into `out` (at 64 pixels from a turned camera,
    // or at 32 from the front); it succeeds, and its messages are returned.
    let render = |face: &std::path::Path, out: &std::path::Path, turned: bool| {
        let (face, out) = (face.display().to_string(), out.display().to_string());
        let mut args = vec!["render", &t, "--face", &face, "--out", &out];
        args.extend(if turned {
            ["--size", "64", "--camera", "yaw=-25,pitch=5,distance=1.2"].as_slice()
        } else {
            ["--size", "32"].as_slice()
        });
        let run = mien(&args);
        let message = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(run.status.success(), "{message}");
        message
    };
    let out_dir = dir.join("out");
    let message = render(&good, &out_dir, true);
    assert!(!message.contains("warning"), "{message}");
    assert!(out_dir.join("frames/000010.png").is_file());
    // A WebP texture (EXT_texture_webp, required, as VRoid and other web exports
    // write it), made by libwebp: decoded and drawn, no warning. Its gradient,
    // red at the top, gives the forehead another colour than the PNG's.
    let webp = dir.join("webp_face.glb");
    let lossy = std::fs::read(root().join("tests/fixtures/faces/gradient_lossy.webp")).unwrap();
    std::fs::write(&webp, face(lossy)).unwrap();
    let webp_out = dir.join("webp");
    let message = render(&webp, &webp_out, true);
    assert!(!message.contains("warning"), "{message}");
    let (png_frame, webp_frame) = (
        std::fs::read(out_dir.join("frames/000000.png")).unwrap(),
        std::fs::read(webp_out.join("frames/000000.png")).unwrap(),
    );
    assert_ne!(png_frame, webp_frame, "the WebP texture is drawn");
    // A texture mien cannot decode: drawn in its material's colour, with a warning.
    let avif = dir.join("avif_face.glb");
    std::fs::write(&avif, face(b"\0\0\0\x1cftypavif\0\0\0\0".to_vec())).unwrap();
    let message = render(&avif, &dir.join("avif"), false);
    assert!(
        message.contains("warning") && message.contains("image/avif"),
        "{message}"
    );
    let out = mien(&["render", &t, "--camera", "roll=10"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("roll"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The pixel (r, g, b) at `(x, y)` of a PNG frame.
fn rgb_at(png: &std::path::Path, x: u32, y: u32) -> [i32; 3] {
    let image = mien_render::Image::from_png(&std::fs::read(png).unwrap()).unwrap();
    let p = image.pixel(x, y).unwrap();
    [p[0], p[1], p[2]].map(i32::from)
}

#[test]
fn a_web_face_with_a_basis_texture_renders_textured_upright_and_talking() {
    // tests/fixtures/faces/web_face.glb: the shipped head (eight targets) with a
    // BasisLZ/ETC1S KTX2 texture, packed by gltfpack (meshopt, quantized,
    // KHR_texture_transform): the encodings of three.js's facecap.glb.
    let dir = scratch("web_face_basis");
    let face = root().join("tests/fixtures/faces/web_face.glb");
    let out_dir = dir.join("out");
    let out = mien(&[
        "render",
        &root().join("timelines/greeting.ron").display().to_string(),
        "--face",
        &face.display().to_string(),
        "--size",
        "64",
        "--out",
        &out_dir.display().to_string(),
    ]);
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{message}");
    assert!(
        !message.contains("KTX2") && !message.contains("image/ktx2"),
        "{message}"
    );
    // The texture runs from warm at the top of the head to blue at the bottom:
    // upright and textured, the forehead is redder than blue, the neck bluer.
    let frame = |i: usize| out_dir.join(format!("frames/{i:06}.png"));
    let warmth = |y: u32| {
        let [r, _, b] = rgb_at(&frame(98), 32, y);
        r - b
    };
    let forehead: i32 = (17..23).map(warmth).sum::<i32>() / 6;
    let neck: i32 = (57..63).map(warmth).sum::<i32>() / 6;
    assert!(
        forehead > 40 && neck < -30,
        "forehead {forehead}, neck {neck}"
    );
    // The hair (untextured, brown) stays on top.
    let [r, g, b] = rgb_at(&frame(98), 32, 9);
    assert!(r > g && g > b && r < 140, "hair {r} {g} {b}");
    // Speech moves the mouth: a frame in the line differs from the silent first
    // frame below the nose.
    let mouth = |i: usize| {
        let image = mien_render::Image::from_png(&std::fs::read(frame(i)).unwrap()).unwrap();
        (38..50)
            .flat_map(|y| (22..42).map(move |x| (x, y)))
            .map(|(x, y)| image.pixel(x, y).unwrap())
            .collect::<Vec<_>>()
    };
    assert_ne!(mouth(0), mouth(60), "the mouth moves under the voice");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Eyes that bones turn (`mien_rig::eye_bones`) turn as far at full scale as the
/// built-in gaze model says the channels' full scale is.
#[test]
fn eye_bones_turn_by_the_gaze_models_full_scale() {
    let model = mien_timeline::GazeModel::builtin();
    let scale = mien_rig::eye_bones::full_scale();
    assert_eq!(model.yaw_full_scale_deg as f32, scale.yaw_deg);
    assert_eq!(model.pitch_full_scale_deg as f32, scale.pitch_deg);
}
