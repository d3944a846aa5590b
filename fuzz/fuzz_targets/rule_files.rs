//! The rule-file reader on arbitrary text.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mien_core::RuleSet;

fuzz_target!(|data: &[u8]| {
    let _ = RuleSet::from_ron("rules.ron", &String::from_utf8_lossy(data));
});
