//! Baking a 60-second timeline at 60 fps onto an ARKit-52 face of three meshes
//! (head with all 52 shapes, teeth and eyes sharing some), and the per-frame step alone;
//! the per-frame step of a VRM avatar driven through its presets, and the same
//! minute as VRM Animation (`.vrma`).

use criterion::{Criterion, criterion_group, criterion_main};
use mien_core::{Channel, Frame, Viseme};
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::{Face, RigBinding, RigMap, bake, write_vrma};
use serde_json::json;

/// A face with every ARKit name on the head, and the jaw and gaze on two more meshes.
fn face() -> Face {
    let arkit = RigMap::arkit52();
    let mut names: Vec<&str> = arkit.entries.iter().map(|e| e.target.as_str()).collect();
    names.dedup();
    names.extend(arkit.without_channel.iter().map(String::as_str));
    let meshes = vec![
        SyntheticMesh::new("head", &names),
        SyntheticMesh::new("teeth", &["jawOpen", "mouthClose"]),
        SyntheticMesh::new(
            "eyes",
            &[
                "eyeLookUpLeft",
                "eyeLookDownLeft",
                "eyeLookUpRight",
                "eyeLookDownRight",
            ],
        ),
    ];
    Face::from_slice(&SyntheticFace::new(meshes).to_glb()).expect("the synthetic face loads")
}

/// A VRM 1.0 avatar whose 17 presets (every one but `neutral`) each bind two of its
/// 34 targets, with names no shipped map knows, and whose looks are expressions.
fn vrm_face() -> Face {
    let names: Vec<String> = (0..34).map(|i| format!("Shape{i}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let presets: serde_json::Map<String, serde_json::Value> = mien_rig::vrm::VrmPreset::ALL
        .iter()
        .filter(|p| **p != mien_rig::vrm::VrmPreset::Neutral)
        .enumerate()
        .map(|(i, p)| {
            let binds = json!([{"node": 0, "index": 2 * i, "weight": 1.0},
                               {"node": 0, "index": 2 * i + 1, "weight": 0.5}]);
            (
                p.name().to_owned(),
                json!({"morphTargetBinds": binds, "overrideMouth": "blend"}),
            )
        })
        .collect();
    let face = SyntheticFace {
        extensions: Some(json!({"VRMC_vrm": {
            "specVersion": "1.0",
            "lookAt": {"type": "expression"},
            "expressions": {"preset": presets},
        }})),
        ..SyntheticFace::new(vec![SyntheticMesh::new("body", &names)])
    };
    Face::from_slice(&face.to_glb()).expect("the synthetic VRM avatar loads")
}

/// 60 s at 60 fps of every channel and viseme moving.
fn frames() -> Vec<Frame> {
    (0..=3600)
        .map(|i| {
            let t = i as f64 / 60.0;
            let mut frame = Frame::NEUTRAL;
            for (k, c) in Channel::ALL.into_iter().enumerate() {
                frame[c] = 100.0 * (t * 0.7 + k as f64).sin();
            }
            for v in Viseme::ALL {
                frame.visemes[v.index()] = 0.5 + 0.5 * (t * 3.0 + v.index() as f64).cos();
            }
            frame
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let face = face();
    let binding = RigBinding::automatic(&face).expect("the face binds");
    let frames = frames();
    c.bench_function("bake 60 s at 60 fps (3 meshes, 58 targets)", |b| {
        b.iter(|| {
            bake(
                &face,
                &binding,
                std::hint::black_box(&frames),
                60.0,
                "bench",
            )
            .expect("bakes")
        })
    });
    let mut weights = vec![0.0f32; binding.weight_count()];
    c.bench_function("weights of one frame", |b| {
        b.iter(|| {
            binding
                .weights(std::hint::black_box(&frames[1234]), &mut weights)
                .expect("fits")
        })
    });
    let vrm = vrm_face();
    let vrm_binding = RigBinding::automatic(&vrm).expect("the avatar binds");
    let mut weights = vec![0.0f32; vrm_binding.weight_count()];
    c.bench_function("weights of one frame (VRM avatar, 17 presets)", |b| {
        b.iter(|| {
            vrm_binding
                .weights(std::hint::black_box(&frames[1234]), &mut weights)
                .expect("fits")
        })
    });
    c.bench_function("vrma 60 s at 60 fps", |b| {
        b.iter(|| write_vrma(std::hint::black_box(&frames), 60.0, "bench").expect("writes"))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
