//! End-to-end test of a skinned face, as avatar exports store one: the shipped head
//! skinned to the head bone of a Z-up armature scaled to centimetres, its mesh node
//! given a transform that glTF says to ignore. `mien render` must draw it as it draws
//! the plain head: placed by its skeleton, upright, framed on the face.

mod support;

use mien_rig::BufferWriter;
use serde_json::{Value, json};
use support::{mien_ok, root, scratch};

/// A 4×4 matrix, column-major, in f64.
type Matrix = [[f64; 4]; 4];

/// `a × b`.
fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    let mut out = [[0.0; 4]; 4];
    for (c, column) in out.iter_mut().enumerate() {
        for (r, value) in column.iter_mut().enumerate() {
            *value = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

/// Translation, rotation about X by `degrees`, uniform scale: T × R × S.
fn trs(t: [f64; 3], degrees: f64, s: f64) -> Matrix {
    let (sin, cos) = degrees.to_radians().sin_cos();
    let (sin, cos) = (
        if sin.abs() < 1e-12 { 0.0 } else { sin },
        if cos.abs() < 1e-12 { 0.0 } else { cos },
    );
    [
        [s, 0.0, 0.0, 0.0],
        [0.0, s * cos, s * sin, 0.0],
        [0.0, -s * sin, s * cos, 0.0],
        [t[0], t[1], t[2], 1.0],
    ]
}

/// The inverse of a rotation-scale-translation matrix with a uniform scale.
fn invert(m: &Matrix) -> Matrix {
    let s2: f64 = (0..3).map(|r| m[0][r] * m[0][r]).sum();
    let mut out = [[0.0; 4]; 4];
    for c in 0..3 {
        for r in 0..3 {
            out[c][r] = m[r][c] / s2;
        }
    }
    let translation: [f64; 3] =
        std::array::from_fn(|r| -(0..3).map(|k| out[k][r] * m[3][k]).sum::<f64>());
    out[3] = [translation[0], translation[1], translation[2], 1.0];
    out
}

/// The quaternion of a rotation about X by `degrees`, as glTF writes it.
fn about_x(degrees: f64) -> Value {
    let (sin, cos) = (degrees.to_radians() / 2.0).sin_cos();
    json!([sin, 0.0, 0.0, cos])
}

/// The JSON and binary chunks of a GLB.
fn split(glb: &[u8]) -> (Value, Vec<u8>) {
    let json_len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let json = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = u32::from_le_bytes(glb[bin_at..bin_at + 4].try_into().unwrap()) as usize;
    (json, glb[bin_at + 8..bin_at + 8 + bin_len].to_vec())
}

/// The shipped head skinned to the head bone of an armature (Z up, centimetres), its
/// mesh node turned a quarter round (which glTF says to ignore).
fn skinned_head() -> Vec<u8> {
    let (mut json, bin) = split(&std::fs::read(root().join("assets/faces/head.glb")).unwrap());
    // New data goes after the head's own, through mien's glTF buffer writer.
    let mut out = BufferWriter {
        bin,
        views: std::mem::take(json["bufferViews"].as_array_mut().unwrap()),
        accessors: std::mem::take(json["accessors"].as_array_mut().unwrap()),
    };
    // The armature: Hips, Spine, Neck and Head under a node that turns Z up into Y up
    // and scales centimetres to metres; the head bone turned so that its +Y is up.
    let armature = trs([0.0; 3], -90.0, 0.01);
    let locals = [
        trs([0.0, 0.0, 100.0], 0.0, 1.0),
        trs([0.0, 0.0, 20.0], 0.0, 1.0),
        trs([0.0, 0.0, 20.0], 0.0, 1.0),
        trs([0.0, 0.0, 10.0], 90.0, 1.0),
    ];
    let mut world = armature;
    let mut inverse_binds = Vec::new();
    for local in &locals {
        world = multiply(&world, local);
        for column in invert(&world) {
            for v in column {
                inverse_binds.extend_from_slice(&(v as f32).to_le_bytes());
            }
        }
    }
    let ibm = out.raw(
        &inverse_binds,
        json!({"componentType": 5126, "count": 4, "type": "MAT4"}),
    );
    // Every vertex on the head bone (slot 3).
    let primitives = json["meshes"][0]["primitives"].as_array().unwrap().len();
    for p in 0..primitives {
        let position = json["meshes"][0]["primitives"][p]["attributes"]["POSITION"]
            .as_u64()
            .unwrap() as usize;
        let count = out.accessors[position]["count"].as_u64().unwrap() as usize;
        let joints = [3u8, 0, 0, 0].repeat(count);
        let weights: Vec<u8> = [1.0f32, 0.0, 0.0, 0.0]
            .repeat(count)
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let j = out.raw(
            &joints,
            json!({"componentType": 5121, "count": count, "type": "VEC4"}),
        );
        let w = out.raw(
            &weights,
            json!({"componentType": 5126, "count": count, "type": "VEC4"}),
        );
        let attributes = &mut json["meshes"][0]["primitives"][p]["attributes"];
        attributes["JOINTS_0"] = json!(j);
        attributes["WEIGHTS_0"] = json!(w);
    }
    let face = json!({"name": "Face", "mesh": 0, "skin": 0, "rotation": about_x(90.0)});
    json["nodes"] = json!([
        face,
        {"name": "Armature", "rotation": about_x(-90.0), "scale": [0.01, 0.01, 0.01], "children": [2]},
        {"name": "Hips", "translation": [0.0, 0.0, 100.0], "children": [3]},
        {"name": "Spine", "translation": [0.0, 0.0, 20.0], "children": [4]},
        {"name": "Neck", "translation": [0.0, 0.0, 20.0], "children": [5]},
        {"name": "Head", "translation": [0.0, 0.0, 10.0], "rotation": about_x(90.0)},
    ]);
    json["skins"] = json!([{"joints": [2, 3, 4, 5], "inverseBindMatrices": ibm, "skeleton": 1}]);
    json["scenes"] = json!([{"nodes": [0, 1]}]);
    json["buffers"][0]["byteLength"] = json!(out.bin.len());
    json["bufferViews"] = Value::Array(out.views);
    json["accessors"] = Value::Array(out.accessors);
    mien_rig::write_glb(&serde_json::to_vec(&json).unwrap(), &out.bin)
}

/// Frame 10 of the greeting's first second drawn with `face`, 96 pixels square.
fn render(name: &str, face: &std::path::Path) -> mien_render::Image {
    let dir = scratch(name);
    let timeline = dir.join("short.ron");
    std::fs::write(
        &timeline,
        r#"(
    version: 1,
    fps: 30,
    duration_s: 0.3333333333333333,
    characters: [(name: "Mia", tracks: [(keys: [(time_s: 0.0, mix: {"joy": 10}), (time_s: 0.3, mix: {"surprise": 100}, ease: smooth)])])],
)"#,
    )
    .unwrap();
    let out_dir = dir.join("out");
    mien_ok(&[
        "render",
        &timeline.display().to_string(),
        "--face",
        &face.display().to_string(),
        "--size",
        "96",
        "--out",
        &out_dir.display().to_string(),
    ]);
    mien_render::Image::from_png(&std::fs::read(out_dir.join("frames/000010.png")).unwrap())
        .unwrap()
}

/// The share of pixels of `a` and `b` within 12 levels of each other in every channel.
fn alike(a: &mien_render::Image, b: &mien_render::Image) -> f64 {
    let same = a
        .pixels()
        .chunks(4)
        .zip(b.pixels().chunks(4))
        .filter(|(p, q)| p.iter().zip(q.iter()).all(|(x, y)| x.abs_diff(*y) <= 12))
        .count();
    same as f64 / (a.width() * a.height()) as f64
}

#[test]
fn a_skinned_face_is_placed_by_its_skeleton_as_the_plain_head_is() {
    let dir = scratch("skinned_face_files");
    let plain = render("skinned_face_plain", &root().join("assets/faces/head.glb"));
    let skinned_path = dir.join("skinned.glb");
    std::fs::write(&skinned_path, skinned_head()).unwrap();
    let skinned = render("skinned_face_skinned", &skinned_path);
    let share = alike(&plain, &skinned);
    assert!(
        share > 0.99,
        "the skinned head matches the plain one on {share:.3} of its pixels"
    );
    // (That the node's own turn is ignored and the joint places the mesh is checked
    // where the reader computes it, in crates/mien-rig/src/model.rs: a render turns
    // any single face upright and frames it, so it cannot tell the two apart.)
}
