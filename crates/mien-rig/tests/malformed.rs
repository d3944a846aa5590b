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

/// Loads, binds and bakes whatever loads; only errors may come back.
fn exercise(bytes: &[u8]) {
    if let Ok(face) = Face::from_slice(bytes)
        && let Ok(binding) = RigBinding::automatic(&face)
    {
        let _ = bake(&face, &binding, &[Frame::NEUTRAL; 2], 60.0, "fuzz");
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
}
