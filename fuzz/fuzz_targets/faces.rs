//! The glTF face reader (.glb and .gltf) on arbitrary bytes, and binding what it reads.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mien_rig::{Face, RigBinding};

fuzz_target!(|data: &[u8]| {
    if let Ok(face) = Face::from_slice(data) {
        let _ = RigBinding::automatic(&face);
    }
});
