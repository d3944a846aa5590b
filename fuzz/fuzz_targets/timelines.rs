//! The timeline reader (RON and JSON) on arbitrary text; the files it names do not exist.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use mien_timeline::Timeline;

fuzz_target!(|data: &[u8]| {
    let Some((&pick, bytes)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(bytes);
    let source = if pick % 2 == 0 { "t.ron" } else { "t.json" };
    let _ = Timeline::from_text(source, &text, Path::new("/nonexistent"), Path::new(source));
});
