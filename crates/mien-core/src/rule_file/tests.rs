//! Rule files: custom sets load, and every kind of fault is reported where it is.

use crate::{
    ARYA2009_RON, Action, Aggregation, Channel, EmotionMix, EmotionPoint, LocatedError, RuleSet,
};

const MEMBERSHIPS: &str = "memberships: (Z: [0, 0, 10], L: [0, 10, 25, 50], M: [25, 50, 75], H: [50, 75, 100], VH: [75, 100]),";
const EMOTIONS: &str = r#"emotions: [(name: "calm", arousal: -30, valence: 20, agency: 0)],"#;

fn file(body: &str) -> String {
    format!("(\n    version: 1,\n    {MEMBERSHIPS}\n    {EMOTIONS}\n{body}\n)\n")
}

fn error_of(text: &str) -> LocatedError {
    RuleSet::from_ron("study.ron", text).expect_err("the file should be refused")
}

#[test]
fn the_embedded_default_loads() {
    let rules = RuleSet::from_ron("arya2009.ron", ARYA2009_RON).unwrap();
    assert_eq!(rules, RuleSet::arya2009());
}

#[test]
fn two_input_rules_with_comparisons() {
    let text = file(
        "    rules: [\n        (when: [(arousal, is, PM), (agency, below, PL)], then: OpenCloseJaw, value: -30),\n        \
         (when: [(arousal, is, PH), (agency, is, PM)], then: SqueezeEyebrow, value: 25),\n        \
         (when: [(valence, above, Z)], then: LowerRaiseMouthCornerLeft, value: 10),\n    ],",
    );
    let rules = RuleSet::from_ron("study.ron", &text).unwrap();
    let ids: Vec<&str> = rules.rules().iter().map(|r| r.id()).collect();
    assert_eq!(
        ids,
        [
            "arousal.PM+agency.<PL.OpenCloseJaw",
            "arousal.PH+agency.PM.SqueezeEyebrow",
            "valence.LowerRaiseMouthCornerLeft.>Z"
        ]
    );
    let mut e = rules.new_evaluation();
    // arousal 55: PM 0.8; agency -20: every label below PL, so <PL = 1.
    rules.evaluate(EmotionPoint::new(55.0, 0.0, -20.0), &mut e);
    assert!((e.action(Action::OpenCloseJaw) - -24.0).abs() < 1e-12);
    assert_eq!(e.strengths[1], 0.0);
    // agency 30: PL 0.8, so <PL = 0 and the rule does not fire; with PM 0.2 and PH 0.2 (arousal 55): MIN = 0.2.
    rules.evaluate(EmotionPoint::new(55.0, 0.0, 30.0), &mut e);
    assert_eq!(e.action(Action::OpenCloseJaw), 0.0);
    assert!((e.action(Action::SqueezeEyebrow) - 25.0 * 0.2).abs() < 1e-12);
    // A channel target moves only its channel.
    rules.evaluate(EmotionPoint::new(0.0, 40.0, 0.0), &mut e);
    assert!((e.frame[Channel::LowerRaiseMouthCornerLeft] - 10.0).abs() < 1e-12);
    assert_eq!(e.frame[Channel::LowerRaiseMouthCornerRight], 0.0);
}

#[test]
fn each_aggregation_mode() {
    let body = |mode: &str| {
        file(&format!(
            "    aggregation: {mode},\n    table: [(dimension: arousal, action: OpenCloseJaw, values: [0, 0, 0, 0, 0, 0, -30, -50, -60])],\n    \
             rules: [(when: [(valence, is, PL)], then: OpenCloseJaw, value: 40)],"
        ))
    };
    // arousal 55 → PM 0.8, PH 0.2: the row gives -24 and -10; valence 20 → PL 1: +40.
    let point = EmotionPoint::new(55.0, 20.0, 0.0);
    let expect = [("sum", 6.0), ("max_magnitude", 40.0), ("mean", 2.0)];
    for (mode, value) in expect {
        let rules = RuleSet::from_ron("study.ron", &body(mode)).unwrap();
        let mut e = rules.new_evaluation();
        rules.evaluate(point, &mut e);
        assert!(
            (e.action(Action::OpenCloseJaw) - value).abs() < 1e-12,
            "{mode}: {}",
            e.action(Action::OpenCloseJaw)
        );
    }
    assert_eq!(
        RuleSet::from_ron("s", &body("mean")).unwrap().aggregation(),
        Aggregation::Mean
    );
}

#[test]
fn a_study_adds_an_emotion_with_its_own_face() {
    let text = "(version: 1, memberships: (Z: [0, 0, 10], L: [0, 10, 25, 50], M: [25, 50, 75], H: [50, 75, 100], VH: [75, 100]),\n\
        emotions: [(name: \"joy\", arousal: 17.3, valence: 42.2, agency: 12.5),\n\
                   (name: \"pride\", arousal: 20, valence: 30, agency: 40, face: {\"LowerRaiseMouthCorner\": 30, \"RaiseNose\": 5})],\n\
        table: [(dimension: valence, action: LowerRaiseMouthCorner, values: [-50, -50, -40, -20, 0, 20, 40, 50, 50])])";
    let rules = RuleSet::from_ron("study.ron", text).unwrap();
    let mix = EmotionMix::parse("pride=100", rules.emotions()).unwrap();
    assert_eq!(
        mix.point(rules.emotions()),
        EmotionPoint::new(20.0, 30.0, 40.0)
    );
    let face = rules.face(1).unwrap();
    assert_eq!(face.actions[Action::LowerRaiseMouthCorner.index()], 30.0);
    assert_eq!(
        face.channels[Channel::LowerRaiseMouthCornerRight.index()],
        30.0
    );
    assert_eq!(face.channels[Channel::RaiseNose.index()], 5.0);
    assert_eq!(rules.name(), "unnamed");
}

#[test]
fn faults_are_reported_with_line_and_column() {
    let row = |dim: &str, action: &str, values: &str| {
        file(&format!(
            "    table: [\n        (dimension: {dim}, action: {action}, values: [{values}]),\n    ],"
        ))
    };
    let cases: Vec<(String, usize, &str)> = vec![
        (row("arousl", "OpenCloseJaw", "0, 0, 0, 0, 0, 0, 0, 0, 0"), 6, "arousl"),
        (row("arousal", "OpenJaw", "0, 0, 0, 0, 0, 0, 0, 0, 0"), 6, "unknown action `OpenJaw`"),
        (row("arousal", "OpenCloseJaw", "0, 0, 0, 0, 0, 0, 120, 0, 0"), 6, "120 is outside -100..100"),
        (row("arousal", "OpenCloseJaw", "0, 0, 0"), 6, "9 values"),
        (
            file("    table: [\n        (dimension: arousal, action: OpenCloseJaw, values: [0, 0, 0, 0, 0, 0, -30, -50, -60]),\n        \
                  (dimension: arousal, action: OpenCloseJaw, values: [0, 0, 0, 0, 0, 0, -30, -50, -60]),\n    ],"),
            7,
            "duplicate rule `arousal.OpenCloseJaw.NVH`",
        ),
        (
            file("    table: [\n        (dimension: arousal, action: OpenCloseJaw, values: [0, 0, 0, 0, 0, 0, -30, -50, -60]),\n    ],\n    \
                  rules: [\n        (when: [(arousal, is, PM)], then: OpenCloseJaw, value: -30),\n    ],"),
            9,
            "duplicate rule `arousal.OpenCloseJaw.PM`",
        ),
        (file("    rules: [(when: [(arousal, is, PX)], then: OpenCloseJaw, value: 1)],"), 5, "PX"),
        (file("    rules: [(when: [(arousal, bigger, PL)], then: OpenCloseJaw, value: 1)],"), 5, "bigger"),
        (file("    rules: [(when: [], then: OpenCloseJaw, value: 1)],"), 5, "one or two inputs"),
        (file("    colour: blue,"), 5, "colour"),
        (
            "(\n    version: 1,\n    memberships: (Z: [0, 0, 10], L: [0, 10, 25, 50], M: [25, 50, 75], H: [50, 75, 100], VH: [100, 75]),\n    {EMOTIONS}\n)"
                .replace("{EMOTIONS}", EMOTIONS),
            3,
            "increasing",
        ),
        (
            "(\n    version: 1,\n    memberships: (Z: [0, 0, 10], L: [0, 10, 20, 40], M: [25, 50, 75], H: [50, 75, 100], VH: [75, 100]),\n    {EMOTIONS}\n)"
                .replace("{EMOTIONS}", EMOTIONS),
            3,
            "sum to 1",
        ),
        (
            "(\n    version: 2,\n    {MEMBERSHIPS}\n    {EMOTIONS}\n)".replace("{MEMBERSHIPS}", MEMBERSHIPS).replace("{EMOTIONS}", EMOTIONS),
            2,
            "version 2",
        ),
        (
            format!("(\n    version: 1,\n    {MEMBERSHIPS}\n    emotions: [(name: \"a\", arousal: 1, valence: 1, agency: 1),\n        (name: \"a\", arousal: 1, valence: 1, agency: 1)],\n)"),
            5,
            "defined twice",
        ),
        (
            format!("(\n    version: 1,\n    {MEMBERSHIPS}\n    emotions: [(name: \"a\", arousal: 1, valence: 1, agency: 1, face: {{\"Grin\": 3}})],\n)"),
            4,
            "unknown action `Grin`",
        ),
        (format!("(\n    version: 1,\n    {MEMBERSHIPS}\n)"), 4, "emotions"),
        ("(\n    version: 1,\n    memberships: (Z: [0, 0, 10],\n".to_owned(), 3, "end of file"),
        ("\u{0}\u{1}garbage".to_owned(), 1, ""),
    ];
    for (text, line, needle) in cases {
        let err = error_of(&text);
        assert_eq!(err.source_name, "study.ron");
        assert_eq!(err.line, line, "{err}\n---\n{text}");
        assert!(err.column >= 1, "{err}");
        assert!(err.message.contains(needle), "`{needle}` not in: {err}");
        assert!(
            err.to_string().starts_with(&format!("study.ron:{line}:")),
            "{err}"
        );
    }
}
