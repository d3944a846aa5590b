//! Fit targets: both formats read the same rows, and faults are located.

use super::*;
use crate::RuleSet;

const RON: &str = r#"(
    version: 1,
    rows: [
        (name: "surprise", mix: {"surprise": 50}, values: {"LowerRaiseEyebrow": 30, "OpenCloseJaw": -20}, weight: 2),
        (name: "rated", point: (55, 33.3, 6.18), values: {"RaiseNose": 20}, others: free),
    ],
)"#;

const CSV: &str = "# version: 1\n\
name,arousal,valence,agency,mix,weight,others,LowerRaiseEyebrow,OpenCloseJaw,RaiseNose\n\
surprise,,,,surprise=50,2,,30,-20,\n\
rated,55,33.3,6.18,,,free,,,20\n";

#[test]
fn ron_and_csv_read_the_same_rows() {
    let emotions = RuleSet::arya2009().emotions().to_vec();
    let ron = targets_from_ron("t.ron", RON, &emotions).unwrap();
    let csv = targets_from_csv("t.csv", CSV, &emotions).unwrap();
    assert_eq!(ron, csv);
    assert_eq!(ron[0].point, EmotionPoint::new(30.0, 0.0, 0.0));
    assert_eq!(ron[0].weight, 2.0);
    assert_eq!(
        ron[0].values[Channel::LowerRaiseEyebrowOuterRight.index()],
        Some(30.0)
    );
    assert_eq!(ron[0].values[Channel::RaiseNose.index()], Some(0.0));
    assert_eq!(ron[1].values[Channel::RaiseNose.index()], Some(20.0));
    assert_eq!(ron[1].values[Channel::OpenCloseJaw.index()], None);
}

#[test]
fn quoted_mixes_in_csv() {
    let emotions = RuleSet::arya2009().emotions().to_vec();
    let text = "# version: 1\nname,mix,RaiseNose\n\"a, b\",\"joy=50,surprise=50\",10\n";
    let rows = targets_from_csv("t.csv", text, &emotions).unwrap();
    assert_eq!(rows[0].name, "a, b");
    assert!((rows[0].point.arousal - (17.3 + 60.0) / 2.0).abs() < 1e-12);
}

#[test]
fn faults_are_located() {
    let emotions = RuleSet::arya2009().emotions().to_vec();
    let ron_error = |text: &str| targets_from_ron("t.ron", text, &emotions).unwrap_err();
    let e = ron_error(&RON.replace("\"RaiseNose\"", "\"Sneer\""));
    assert_eq!((e.line, e.source_name.as_str()), (5, "t.ron"));
    assert!(
        e.message.contains("unknown action or channel `Sneer`"),
        "{e}"
    );
    let e = ron_error(&RON.replace("\"surprise\": 50", "\"awe\": 50"));
    assert_eq!(e.line, 4);
    assert!(e.message.contains("unknown emotion `awe`"), "{e}");
    let e = ron_error(&RON.replace("weight: 2", "weight: 0"));
    assert!(e.message.contains("weight 0"), "{e}");
    let e = ron_error(&RON.replace("-20", "-120"));
    assert!(e.message.contains("outside -100..100"), "{e}");
    let e = ron_error(&RON.replace("version: 1", "version: 2"));
    assert!(e.message.contains("unsupported version 2"), "{e}");
    let e = ron_error(&RON.replace("others: free", "colour: free"));
    assert!(e.message.contains("colour"), "{e}");
    let e = ron_error(&RON.replace(
        "point: (55, 33.3, 6.18)",
        "point: (55, 33.3, 6.18), mix: {\"joy\": 1}",
    ));
    assert!(e.message.contains("not both"), "{e}");

    let csv_error = |text: &str| targets_from_csv("t.csv", text, &emotions).unwrap_err();
    let e = csv_error(&CSV.replace("# version: 1", "# version: 3"));
    assert_eq!((e.line, e.column), (1, 1));
    assert!(e.message.contains("unsupported version `3`"), "{e}");
    let e = csv_error(&CSV.replace("6.18", "six"));
    assert_eq!((e.line, e.column), (4, 15));
    assert!(e.message.contains("`six` is not a number"), "{e}");
    let e = csv_error(&CSV.replace(",RaiseNose", ",Sneer"));
    assert_eq!(e.line, 2);
    let e = csv_error(&CSV.replace("free,,,20", "free,,20"));
    assert!(e.message.contains("cells"), "{e}");
    let e = csv_error(&CSV.replace("surprise=50", "awe=50"));
    assert!(e.message.contains("unknown emotion `awe`"), "{e}");
    assert_eq!(csv_error("name\n").line, 1);
}

#[test]
fn mutated_targets_never_panic() {
    let emotions = RuleSet::arya2009().emotions().to_vec();
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    for (text, csv) in [(crate::PERCEPTUAL_TARGETS_RON, false), (CSV, true)] {
        for _ in 0..300 {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..1 + next() % 4 {
                let at = (next() % bytes.len() as u64) as usize;
                match next() % 3 {
                    0 => bytes[at] = b"(){}[],:\"#-.019eZ\n"[(next() % 18) as usize],
                    1 => {
                        bytes.remove(at);
                    }
                    _ => bytes.insert(at, bytes[at]),
                }
            }
            let mutated = String::from_utf8_lossy(&bytes);
            // Either rows or a located error; never a panic.
            let result = if csv {
                targets_from_csv("m.csv", &mutated, &emotions)
            } else {
                targets_from_ron("m.ron", &mutated, &emotions)
            };
            if let Err(e) = result {
                assert!(e.line >= 1 && e.column >= 1, "{e}");
            }
        }
    }
}
