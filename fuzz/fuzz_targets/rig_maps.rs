//! The rig-map reader on arbitrary text.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mien_rig::RigMap;

fuzz_target!(|data: &[u8]| {
    let _ = RigMap::from_ron("map.ron", &String::from_utf8_lossy(data));
});
