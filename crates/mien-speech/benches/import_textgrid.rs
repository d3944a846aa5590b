//! Importing a 60-second Montreal-Forced-Aligner-style TextGrid (words and phones
//! tiers, long text format), and mapping it onto visemes.

use std::fmt::Write as _;
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use mien_speech::{ImportOptions, VisemeMaps, import};

/// A long-format TextGrid of `seconds` of speech: words of four phones, 80 ms per
/// phone, a 100 ms pause after every fifth word.
fn textgrid(seconds: f64) -> String {
    const PHONES: [&str; 12] = [
        "HH", "AH0", "L", "OW1", "W", "ER1", "D", "M", "AY1", "CH", "IY1", "S",
    ];
    let mut words = Vec::new();
    let mut phones = Vec::new();
    let mut t = 0.0;
    let mut n = 0;
    while t + 0.32 <= seconds {
        let start = t;
        for k in 0..4 {
            phones.push((t, t + 0.08, PHONES[(n * 4 + k) % PHONES.len()]));
            t += 0.08;
        }
        words.push((start, t, "word"));
        n += 1;
        if n % 5 == 0 && t + 0.1 <= seconds {
            phones.push((t, t + 0.1, ""));
            words.push((t, t + 0.1, ""));
            t += 0.1;
        }
    }
    let mut out = format!(
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0 \nxmax = {seconds} \ntiers? <exists> \nsize = 2 \nitem []: \n"
    );
    for (i, (name, intervals)) in [("words", &words), ("phones", &phones)]
        .into_iter()
        .enumerate()
    {
        let _ = write!(
            out,
            "    item [{}]:\n        class = \"IntervalTier\" \n        name = \"{name}\" \n        xmin = 0 \n        xmax = {seconds} \n        intervals: size = {} \n",
            i + 1,
            intervals.len()
        );
        for (j, (a, b, text)) in intervals.iter().enumerate() {
            let _ = write!(
                out,
                "        intervals [{}]:\n            xmin = {a} \n            xmax = {b} \n            text = \"{text}\" \n",
                j + 1
            );
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let text = textgrid(60.0);
    let options = ImportOptions::for_file("line.TextGrid");
    let maps = VisemeMaps::builtin();
    let imported = import(text.as_bytes(), &options).expect("the generated grid imports");
    assert!(imported.track.cues().len() > 500);
    c.bench_function("import 60 s TextGrid", |b| {
        b.iter(|| import(black_box(text.as_bytes()), &options).expect("imports"))
    });
    c.bench_function("import and map 60 s TextGrid", |b| {
        b.iter(|| maps.map(&import(black_box(text.as_bytes()), &options).expect("imports")))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
