//! Fuzzing the rig-map reader with byte-level mutations of the shipped maps: never
//! a panic, every error one clean located line.

#[path = "../../mien-core/tests/support/mutations.rs"]
mod mutations;

use mien_rig::{ARKIT52_RON, OCULUS15_RON, RigMap};
use mutations::{WRONG_SHAPES, apply, check_error, config, mutations};
use proptest::prelude::*;

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mutated_arkit_maps_never_panic(m in mutations()) {
        let text = apply(ARKIT52_RON, OCULUS15_RON, &m);
        if let Err(e) = RigMap::from_ron("arkit52.ron", &text) {
            check_error("arkit52.ron", &e.to_string())?;
        }
    }

    #[test]
    fn mutated_viseme_maps_never_panic(m in mutations()) {
        let text = apply(OCULUS15_RON, ARKIT52_RON, &m);
        if let Err(e) = RigMap::from_ron("oculus15.ron", &text) {
            check_error("oculus15.ron", &e.to_string())?;
        }
    }
}

#[test]
fn deep_nesting_in_a_rig_map_is_a_clean_error() {
    let deep = format!(
        "(version: 1, name: \"x\", prefixes: {}",
        "[".repeat(100_000)
    );
    let e = RigMap::from_ron("deep.ron", &deep).unwrap_err();
    assert_eq!(e.line, 1, "{e}");
    assert!(e.message.starts_with("expected"), "{e}");
}

#[test]
fn wrong_shapes_name_no_rust_types() {
    for text in WRONG_SHAPES {
        let e = RigMap::from_ron("rig.ron", text).unwrap_err();
        check_error("rig.ron", &e.to_string()).unwrap();
    }
}
