//! Every timing format's importer on arbitrary bytes: the first byte picks the file
//! name's extension (which steers format detection), the rest is the file.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mien_speech::{ImportOptions, import};

const NAMES: [&str; 10] = [
    "a.TextGrid",
    "a.phn",
    "a.json",
    "a.tsv",
    "a.xml",
    "a.marks",
    "a.pgo",
    "a.dat",
    "a.txt",
    "a",
];

fuzz_target!(|data: &[u8]| {
    let Some((&pick, bytes)) = data.split_first() else {
        return;
    };
    let options = ImportOptions {
        file_name: NAMES[pick as usize % NAMES.len()].to_owned(),
        ..ImportOptions::default()
    };
    let _ = import(bytes, &options);
});
