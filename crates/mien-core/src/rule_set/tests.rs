//! The spec's statements about evaluation, checked on the default rule set.

use proptest::prelude::*;

use crate::membership::Magnitude;
use crate::{
    Action, Aggregation, BlendMode, Channel, Dimension, EmotionMix, EmotionPoint, EmotionState,
    Label, RuleSet,
};

fn approx(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn the_worked_example() {
    let rules = RuleSet::arya2009();
    let mut e = rules.new_evaluation();
    rules.evaluate(EmotionPoint::new(55.0, 33.3, 6.18), &mut e);
    assert!(approx(
        e.membership(Dimension::Arousal, Label::PM),
        0.8,
        1e-12
    ));
    assert!(approx(
        e.membership(Dimension::Arousal, Label::PH),
        0.2,
        1e-12
    ));
    assert!(approx(
        e.membership(Dimension::Valence, Label::PL),
        0.668,
        1e-12
    ));
    assert!(approx(
        e.membership(Dimension::Valence, Label::PM),
        0.332,
        1e-12
    ));
    assert!(approx(
        e.membership(Dimension::Agency, Label::Z),
        0.382,
        1e-12
    ));
    assert!(approx(
        e.membership(Dimension::Agency, Label::PL),
        0.618,
        1e-12
    ));
    assert!(approx(e.action(Action::OpenCloseJaw), -34.0, 1e-9));
    assert!(approx(e.action(Action::LowerRaiseMouthCorner), 26.64, 1e-9));
    assert!(approx(e.action(Action::SqueezeEyebrow), 21.63, 1e-9));
    assert_eq!(
        e.frame[Channel::OpenCloseJaw],
        e.action(Action::OpenCloseJaw)
    );
    assert_eq!(
        e.frame[Channel::LowerRaiseMouthCornerLeft],
        e.action(Action::LowerRaiseMouthCorner)
    );
    assert_eq!(
        e.frame[Channel::LowerRaiseMouthCornerRight],
        e.action(Action::LowerRaiseMouthCorner)
    );
    assert_eq!(
        e.frame[Channel::SqueezeEyebrowRight],
        e.action(Action::SqueezeEyebrow)
    );
}

/// Table 6 as the spec prints it: (dimension, action, NVH..PVH).
const TABLE_6: [(Dimension, Action, [f64; 9]); 12] = {
    use Action::*;
    use Dimension::*;
    [
        (
            Arousal,
            OpenCloseJaw,
            [0., 0., 0., 0., 0., 0., -30., -50., -60.],
        ),
        (
            Arousal,
            CloseEyelidTop,
            [0., 0., 0., 0., 0., 0., 0., 25., 30.],
        ),
        (
            Arousal,
            CloseEyelidBottom,
            [0., 0., 0., 0., 0., 0., 0., -20., -25.],
        ),
        (
            Valence,
            LowerRaiseBottomLip,
            [50., 40., 30., 15., 0., 0., 0., 0., 0.],
        ),
        (
            Valence,
            StretchMouthCorner,
            [-15., -10., -5., -5., 0., 30., 40., 50., 60.],
        ),
        (
            Valence,
            LowerRaiseMouthCorner,
            [-50., -50., -40., -20., 0., 20., 40., 50., 50.],
        ),
        (
            Valence,
            CloseEyelidTop,
            [-30., -25., -20., -5., 0., -5., -20., -25., -30.],
        ),
        (
            Valence,
            CloseEyelidBottom,
            [26., 17., 8., 4., 0., 2., 15., 20., 25.],
        ),
        (
            Valence,
            LowerRaiseEyebrow,
            [-80., -70., -60., -30., 0., 15., 25., 35., 45.],
        ),
        (
            Agency,
            OpenCloseJaw,
            [-31., -20., 0., 0., 0., 0., 0., 0., 0.],
        ),
        (
            Agency,
            StretchMouthCorner,
            [-10., -10., -5., 0., 0., -5., -10., -15., -15.],
        ),
        (
            Agency,
            SqueezeEyebrow,
            [0., 0., 0., 0., 0., 35., 50., 90., 90.],
        ),
    ]
};

/// A coordinate where `label` has membership 1 under the default set.
fn peak_of(rules: &RuleSet, dimension: Dimension, label: Label) -> f64 {
    let set = rules.membership_set(dimension);
    let magnitude = Magnitude::ALL[(label.index() as isize - 4).unsigned_abs()];
    let full_start = set.shape(magnitude).breakpoints().nth(1).unwrap_or(0.0);
    if label.index() < Label::Z.index() {
        -full_start
    } else {
        full_start
    }
}

#[test]
fn every_table_6_cell_at_its_labels_peak() {
    let rules = RuleSet::arya2009();
    let mut e = rules.new_evaluation();
    for (dimension, action, row) in TABLE_6 {
        for (label, expected) in Label::ALL.into_iter().zip(row) {
            let mut point = EmotionPoint::NEUTRAL;
            point[dimension] = peak_of(&rules, dimension, label);
            rules.evaluate(point, &mut e);
            assert_eq!(
                e.membership(dimension, label),
                1.0,
                "{dimension} {label} at {point:?}"
            );
            assert_eq!(e.action(action), expected, "{dimension}.{action}.{label}");
            let id = format!("{dimension}.{action}.{label}");
            let i = rules.rules().iter().position(|r| r.id() == id).expect(&id);
            assert_eq!(rules.rules()[i].nominal(), expected);
            assert_eq!(e.strengths[i], 1.0, "{id}");
        }
    }
    assert_eq!(rules.rules().len(), 12 * 9);
}

#[test]
fn table_3_and_defaults_are_loaded() {
    let rules = RuleSet::arya2009();
    let names: Vec<&str> = rules.emotions().iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names,
        ["joy", "sadness", "fear", "anger", "disgust", "surprise"]
    );
    assert_eq!(
        rules.emotions()[2].point,
        EmotionPoint::new(14.8, -44.4, -79.4)
    );
    assert_eq!(rules.aggregation(), Aggregation::Sum);
    assert_eq!(rules.name(), "arya2009");
}

#[test]
fn the_mix_example_goes_through_equation_1() {
    let rules = RuleSet::arya2009();
    let mix = EmotionMix::parse(
        "joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74",
        rules.emotions(),
    )
    .unwrap();
    let mut by_mix = rules.new_evaluation();
    BlendMode::Eu
        .evaluate(&rules, EmotionState::Mix(&mix), &mut by_mix)
        .unwrap();
    assert!(approx(by_mix.point.valence, 33.45, 0.005));
    assert!(approx(by_mix.point.agency, 6.60, 0.005));
    let mut by_point = rules.new_evaluation();
    rules.evaluate(mix.point(rules.emotions()), &mut by_point);
    assert_eq!(by_mix, by_point);
}

#[test]
fn average_normalises_and_differs_from_eu() {
    let rules = RuleSet::arya2009();
    let mut avg = rules.new_evaluation();
    let mut eu = rules.new_evaluation();
    let half_joy = EmotionMix::parse("joy=50", rules.emotions()).unwrap();
    BlendMode::Average
        .evaluate(&rules, EmotionState::Mix(&half_joy), &mut avg)
        .unwrap();
    rules.evaluate(rules.emotions()[0].point, &mut eu);
    assert_eq!(
        avg.actions, eu.actions,
        "joy at 50% averages to the full joy face"
    );

    let mixed = EmotionMix::parse("surprise=50,anger=50", rules.emotions()).unwrap();
    BlendMode::Average
        .evaluate(&rules, EmotionState::Mix(&mixed), &mut avg)
        .unwrap();
    BlendMode::Eu
        .evaluate(&rules, EmotionState::Mix(&mixed), &mut eu)
        .unwrap();
    assert_ne!(avg.actions, eu.actions);
    let mut surprise = rules.new_evaluation();
    let mut anger = rules.new_evaluation();
    rules.evaluate(rules.emotions()[5].point, &mut surprise);
    rules.evaluate(rules.emotions()[3].point, &mut anger);
    for a in Action::ALL {
        let mean = (surprise.action(a) + anger.action(a)) / 2.0;
        assert!(approx(avg.action(a), mean, 1e-12), "{a}");
    }

    let zero = EmotionMix::parse("joy=0,anger=0", rules.emotions()).unwrap();
    BlendMode::Average
        .evaluate(&rules, EmotionState::Mix(&zero), &mut avg)
        .unwrap();
    assert!(
        avg.actions
            .iter()
            .chain(&avg.frame.channels)
            .all(|v| *v == 0.0)
    );
    assert!(
        BlendMode::Average
            .evaluate(&rules, EmotionState::Point(EmotionPoint::NEUTRAL), &mut avg)
            .is_err()
    );
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        -150.0..150.0f64,
        Just(0.0),
        Just(20.0),
        Just(-30.0),
        Just(100.0),
        Just(-1e6)
    ]
}

fn point() -> impl Strategy<Value = EmotionPoint> {
    (coordinate(), coordinate(), coordinate()).prop_map(|(a, v, g)| EmotionPoint::new(a, v, g))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn memberships_sum_to_one_and_mirror(x in coordinate()) {
        let rules = RuleSet::arya2009();
        for d in Dimension::ALL {
            let set = rules.membership_set(d);
            let m = set.memberships(x);
            let mirrored = set.memberships(-x);
            prop_assert!((m.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            for l in Label::ALL {
                prop_assert!((0.0..=1.0).contains(&m[l.index()]));
                if x != 0.0 {
                    prop_assert_eq!(m[l.index()], mirrored[l.mirrored().index()]);
                }
            }
        }
    }

    #[test]
    fn outputs_stay_in_range(p in point()) {
        let rules = RuleSet::arya2009();
        let mut e = rules.new_evaluation();
        rules.evaluate(p, &mut e);
        for v in e.actions.iter().chain(&e.frame.channels) {
            prop_assert!((-100.0..=100.0).contains(v), "{v}");
        }
    }

    #[test]
    fn outputs_are_continuous(p in point(), step in point()) {
        // Every membership is piecewise linear with slopes of at most 1/10 per
        // unit; with nominal values of at most 100 and 12 rows, a move of at most
        // 1e-3 per coordinate changes a channel by at most 12 · 100 · 1e-4 · 2.
        let rules = RuleSet::arya2009();
        let small = EmotionPoint::new(step.arousal * 1e-3 / 1e6, step.valence * 1e-3 / 1e6, step.agency * 1e-3 / 1e6);
        let q = EmotionPoint::new(p.arousal + small.arousal, p.valence + small.valence, p.agency + small.agency);
        let (mut a, mut b) = (rules.new_evaluation(), rules.new_evaluation());
        rules.evaluate(p, &mut a);
        rules.evaluate(q, &mut b);
        for (x, y) in a.frame.channels.iter().zip(&b.frame.channels) {
            prop_assert!((x - y).abs() <= 0.24 + 1e-9, "{x} vs {y}");
        }
    }

    #[test]
    fn average_of_one_emotion_is_its_eu_face(index in 0usize..6) {
        let rules = RuleSet::arya2009();
        let name = &rules.emotions()[index].name;
        let mix = EmotionMix::parse(&format!("{name}=100"), rules.emotions()).unwrap();
        let (mut avg, mut eu) = (rules.new_evaluation(), rules.new_evaluation());
        BlendMode::Average.evaluate(&rules, EmotionState::Mix(&mix), &mut avg).unwrap();
        BlendMode::Eu.evaluate(&rules, EmotionState::Mix(&mix), &mut eu).unwrap();
        prop_assert_eq!(avg.actions, eu.actions);
        prop_assert_eq!(avg.frame, eu.frame);
    }

    #[test]
    fn evaluation_is_deterministic(p in point()) {
        let (r1, r2) = (RuleSet::arya2009(), RuleSet::arya2009());
        let (mut a, mut b) = (r1.new_evaluation(), r2.new_evaluation());
        r1.evaluate(p, &mut a);
        r2.evaluate(p, &mut b);
        r1.evaluate(EmotionPoint::new(1.0, 2.0, 3.0), &mut a);
        r1.evaluate(p, &mut a);
        prop_assert_eq!(a.frame.channels.map(f64::to_bits), b.frame.channels.map(f64::to_bits));
        prop_assert_eq!(a.strengths, b.strengths);
    }
}
