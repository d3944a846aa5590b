//! Audio decoding (WAV, MP3, Ogg Vorbis, FLAC) on arbitrary bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = mien_speech::decode(data);
});
