//! Baked files: they re-load with the gltf crate and give back the baked
//! weights, keep the source intact, and come out byte-identical every time.

use mien_core::{Channel, Frame, Viseme};
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::{BakeError, Face, RigBinding, bake};

/// The head, teeth that share `jawOpen`, and eyes with targets mien does not drive.
fn spec() -> SyntheticFace {
    let mut spec = SyntheticFace::new(vec![
        SyntheticMesh::new("head", &["jawOpen", "mouthSmileLeft", "mouthSmileRight"]),
        SyntheticMesh::new("teeth", &["jawOpen"]),
        SyntheticMesh::new("hat", &["flop"]),
    ]);
    spec.skinned = true;
    spec
}

/// A jaw opening over three frames, then a smile on the left only.
fn frames() -> Vec<Frame> {
    [(0.0, 0.0), (-50.0, 0.0), (-100.0, 25.0), (0.0, 100.0)]
        .iter()
        .map(|&(jaw, smile)| {
            let mut f = Frame::NEUTRAL;
            f[Channel::OpenCloseJaw] = jaw;
            f[Channel::LowerRaiseMouthCornerLeft] = smile;
            f.visemes[Viseme::Aa.index()] = 0.5;
            f
        })
        .collect()
}

/// Reads the float accessor `index` of a re-loaded file, every component of every
/// element in turn.
fn floats(gltf: &gltf::Gltf, index: usize) -> Vec<f32> {
    let accessor = gltf.accessors().nth(index).unwrap();
    let view = accessor.view().unwrap();
    let blob = gltf.blob.as_ref().unwrap();
    let start = view.offset() + accessor.offset();
    let values = accessor.count() * accessor.dimensions().multiplicity();
    blob[start..start + 4 * values]
        .chunks(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

#[test]
fn a_bake_reloads_with_its_weights_for_every_driven_node() {
    let source = spec().to_glb();
    let face = Face::from_slice(&source).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let glb = bake(&face, &binding, &frames(), 30.0, "greeting").unwrap();
    let gltf = gltf::Gltf::from_slice(&glb).expect("the bake is valid glTF for the gltf crate");
    let animation = gltf.animations().next().unwrap();
    assert_eq!(animation.name(), Some("greeting"));
    let channels: Vec<(String, usize)> = animation
        .channels()
        .map(|c| {
            (
                c.target().node().name().unwrap().to_owned(),
                c.sampler().output().index(),
            )
        })
        .collect();
    assert_eq!(channels.len(), 2, "the hat is not driven: {channels:?}");
    let time = animation.channels().next().unwrap().sampler().input();
    assert_eq!(
        floats(&gltf, time.index()),
        [0.0, (1.0f64 / 30.0) as f32, (2.0f64 / 30.0) as f32, 0.1]
    );
    assert_eq!(time.min().unwrap(), serde_json::json!([0.0]));
    assert_eq!(time.max().unwrap(), serde_json::json!([0.1f32 as f64]));
    for c in animation.channels() {
        assert_eq!(
            c.sampler().interpolation(),
            gltf::animation::Interpolation::Linear
        );
        assert_eq!(
            c.target().property(),
            gltf::animation::Property::MorphTargetWeights
        );
    }
    assert_eq!(channels[0].0, "head");
    assert_eq!(
        floats(&gltf, channels[0].1),
        [0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 1.0, 0.0]
    );
    assert_eq!(channels[1].0, "teeth");
    assert_eq!(floats(&gltf, channels[1].1), [0.0, 0.5, 1.0, 0.0]);
    // The re-loaded bake is a face mien reads again, skin and all.
    let again = Face::from_slice(&glb).unwrap();
    assert_eq!(again.meshes(), face.meshes());
    assert_eq!(again.skin_count(), 1);
    assert_eq!(again.animation_count(), 1);
}

#[test]
fn the_source_survives_byte_for_byte_and_bakes_are_deterministic() {
    let source = spec().to_glb();
    let face = Face::from_slice(&source).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let a = bake(&face, &binding, &frames(), 60.0, "a").unwrap();
    let b = bake(
        &Face::from_slice(&source).unwrap(),
        &binding,
        &frames(),
        60.0,
        "a",
    )
    .unwrap();
    assert_eq!(a, b);
    let before = gltf::Gltf::from_slice(&source).unwrap();
    let after = gltf::Gltf::from_slice(&a).unwrap();
    let old_bin = before.blob.as_ref().unwrap();
    assert_eq!(
        &after.blob.as_ref().unwrap()[..old_bin.len()],
        old_bin.as_slice()
    );
    let old: serde_json::Value = serde_json::from_slice(&json_chunk(&source)).unwrap();
    let new: serde_json::Value = serde_json::from_slice(&json_chunk(&a)).unwrap();
    for (field, value) in old.as_object().unwrap() {
        match (field.as_str(), value) {
            ("buffers", _) => assert_eq!(
                new["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
                after.blob.as_ref().unwrap().len()
            ),
            (_, serde_json::Value::Array(items)) => assert_eq!(
                &new[field].as_array().unwrap()[..items.len()],
                items.as_slice(),
                "{field}"
            ),
            _ => assert_eq!(&new[field], value, "{field}"),
        }
    }
}

#[test]
fn gltf_sources_become_a_single_glb() {
    let spec = spec();
    let face = Face::from_slice(&spec.to_gltf()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let glb = bake(&face, &binding, &frames(), 60.0, "x").unwrap();
    let gltf = gltf::Gltf::from_slice(&glb).unwrap();
    assert!(
        gltf.buffers()
            .all(|b| matches!(b.source(), gltf::buffer::Source::Bin))
    );
    let from_glb = bake(
        &Face::from_slice(&spec.to_glb()).unwrap(),
        &binding,
        &frames(),
        60.0,
        "x",
    )
    .unwrap();
    assert_eq!(gltf.blob, gltf::Gltf::from_slice(&from_glb).unwrap().blob);
}

/// A 1×1 PNG.
const PNG: [u8; 69] = [
    137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13, 73, 72, 68, 82, 0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0,
    0, 0, 144, 119, 83, 222, 0, 0, 0, 12, 73, 68, 65, 84, 120, 156, 99, 248, 223, 192, 0, 0, 4, 1,
    1, 128, 197, 42, 24, 93, 0, 0, 0, 0, 73, 69, 78, 68, 174, 66, 96, 130,
];

#[test]
fn textures_beside_a_gltf_are_embedded() {
    let mut spec = spec();
    spec.image_uri = Some("skin%20tone.png".to_owned());
    let (json, bin) = spec.to_gltf_with_buffer_file("face.bin");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bake_textures");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("face.gltf"), json).unwrap();
    std::fs::write(dir.join("face.bin"), bin).unwrap();
    std::fs::write(dir.join("skin tone.png"), PNG).unwrap();
    let face = Face::open(&dir.join("face.gltf")).unwrap();
    assert!(face.warnings().is_empty(), "{:?}", face.warnings());
    let binding = RigBinding::automatic(&face).unwrap();
    let glb = bake(&face, &binding, &frames(), 60.0, "x").unwrap();
    let gltf = gltf::Gltf::from_slice(&glb).unwrap();
    let image = gltf.images().next().unwrap();
    let gltf::image::Source::View { view, mime_type } = image.source() else {
        panic!("embedded")
    };
    assert_eq!(mime_type, "image/png");
    assert_eq!(
        &gltf.blob.as_ref().unwrap()[view.offset()..view.offset() + view.length()],
        PNG.as_slice()
    );
    // Loaded from bytes alone the image cannot be reached: it stays a URI, with a warning.
    let (json, _) = spec.to_gltf_with_buffer_file("face.bin");
    let face = Face::from_slice_with(&json, |uri| {
        if uri == "face.bin" {
            Ok(std::fs::read(dir.join("face.bin")).unwrap())
        } else {
            Err("unreachable".to_owned())
        }
    })
    .unwrap();
    assert!(
        face.warnings()[0].contains("is not embedded"),
        "{:?}",
        face.warnings()
    );
}

#[test]
fn bad_bakes_are_refused() {
    let face = Face::from_slice(&spec().to_glb()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    assert_eq!(
        bake(&face, &binding, &[], 60.0, "x").unwrap_err(),
        BakeError::NoFrames
    );
    for fps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            bake(&face, &binding, &frames(), fps, "x"),
            Err(BakeError::FrameRate(_))
        ));
    }
    let other =
        Face::from_slice(&SyntheticFace::new(vec![SyntheticMesh::new("m", &["jawOpen"])]).to_glb())
            .unwrap();
    assert_eq!(
        bake(&other, &binding, &frames(), 60.0, "x").unwrap_err(),
        BakeError::ForeignBinding
    );
    // At 1e-38 frames per second the fifth frame's time overflows single precision.
    let five = [Frame::NEUTRAL; 5];
    assert_eq!(
        bake(&face, &binding, &five, 1e-38, "x").unwrap_err(),
        BakeError::TimesCollide(3, 4)
    );
    assert!(bake(&face, &binding, &five[..4], 1e-38, "x").is_ok());
}

/// The JSON chunk of a `.glb`.
fn json_chunk(glb: &[u8]) -> Vec<u8> {
    let length = u32::from_le_bytes([glb[12], glb[13], glb[14], glb[15]]) as usize;
    glb[20..20 + length].to_vec()
}

/// Reads the VEC4 float accessor `index` of a re-loaded file.
fn quaternions(gltf: &gltf::Gltf, index: usize) -> Vec<[f32; 4]> {
    floats(gltf, index)
        .chunks_exact(4)
        .map(|q| [q[0], q[1], q[2], q[3]])
        .collect()
}

#[test]
fn eye_bones_bake_as_rotations_turned_about_the_faces_axes() {
    use mien_rig::eye_bones::{EyeSide, EyeTurn};
    let synthetic = SyntheticFace::bone_eyed("EyeLeft", "LeftEye");
    let joint = synthetic.joint_node().unwrap();
    let mut json: serde_json::Value = serde_json::from_slice(&synthetic.to_gltf()).unwrap();
    // The bone's rest: a quarter turn about +Z, so that its own axes are not the face's.
    let s = std::f32::consts::FRAC_1_SQRT_2;
    json["nodes"][joint]["rotation"] = serde_json::json!([0.0, 0.0, s, s]);
    let face = Face::from_slice(&serde_json::to_vec(&json).unwrap()).unwrap();
    let binding = RigBinding::automatic(&face).unwrap();
    let turn = EyeTurn {
        side: EyeSide::Left,
        up: [0.0, 1.0, 0.0],
        left: [1.0, 0.0, 0.0],
        yaw_full_deg: 30.0,
        pitch_full_deg: 25.0,
    };
    let mut looking = Frame::NEUTRAL;
    looking[Channel::YawEyeballLeft] = 100.0;
    let frames = [Frame::NEUTRAL, looking];
    let glb = mien_rig::bake_with_eyes(&face, &binding, &frames, 30.0, "look", &[turn]).unwrap();
    let gltf = gltf::Gltf::from_slice(&glb).expect("valid glTF");
    let animation = gltf.animations().next().unwrap();
    let channel = animation
        .channels()
        .find(|c| c.target().property() == gltf::animation::Property::Rotation)
        .expect("a rotation channel");
    assert_eq!(channel.target().node().index(), joint);
    let q = quaternions(&gltf, channel.sampler().output().index());
    // At rest the bone keeps its own rotation; turned, its world rotation is the
    // face's yaw (30° about +Y) after its rest: local' = yaw × rest here (no parent).
    let close = |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5);
    assert!(close(q[0], [0.0, 0.0, s, s]), "{:?}", q[0]);
    let (sy, cy) = (15f32.to_radians().sin(), 15f32.to_radians().cos());
    let yaw = [0.0, sy, 0.0, cy];
    let expected = mien_rig::eye_bones::quat_mul(yaw, [0.0, 0.0, s, s]);
    assert!(close(q[1], expected), "{:?} vs {expected:?}", q[1]);
    // A plain bake leaves the bones alone.
    let plain = bake(&face, &binding, &frames, 30.0, "look").unwrap();
    let gltf = gltf::Gltf::from_slice(&plain).unwrap();
    assert!(
        gltf.animations()
            .next()
            .unwrap()
            .channels()
            .all(|c| c.target().property() != gltf::animation::Property::Rotation)
    );
}
