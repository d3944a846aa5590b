//! Fitting: exact recovery of a known rule set, the ridge, clamping, and the
//! shipped `perceptual` set being the fit of its base and targets.

use super::*;
use crate::fit_targets::{TargetRow, targets_from_ron};
use crate::{
    ARYA2009_RON, EmotionPoint, PERCEPTUAL_BASE_RON, PERCEPTUAL_RON, PERCEPTUAL_TARGETS_RON,
};

/// The rows of `rules`' own evaluated channels at `points` (every channel a target).
fn rows_of(rules: &RuleSet, points: &[EmotionPoint]) -> Vec<TargetRow> {
    let mut eval = rules.new_evaluation();
    points
        .iter()
        .map(|&point| {
            rules.evaluate(point, &mut eval);
            TargetRow {
                name: format!("{point:?}"),
                point,
                values: eval.frame.channels.map(Some),
                weight: 1.0,
            }
        })
        .collect()
}

fn grid(step: f64) -> Vec<EmotionPoint> {
    let n = (200.0 / step) as i32;
    let axis: Vec<f64> = (0..=n).map(|i| -100.0 + f64::from(i) * step).collect();
    let mut points = Vec::new();
    for &a in &axis {
        for &v in &axis {
            for &g in &axis {
                points.push(EmotionPoint::new(a, v, g));
            }
        }
    }
    points
}

#[test]
fn arya2009_is_recovered_from_zeros() {
    let paper = RuleSet::arya2009();
    let zeros = paper
        .with_nominals(&vec![0.0; paper.rules().len()])
        .unwrap();
    let rows = rows_of(&paper, &grid(12.5));
    let fitted = fit(&zeros, &rows, 0.01, false).unwrap();
    assert!(fitted.overall.rmse_before > 5.0, "{:?}", fitted.overall);
    assert!(fitted.overall.rmse_after < 0.1, "{:?}", fitted.overall);
    // At other points (off the grid), the channels agree within 0.5.
    let mut a = paper.new_evaluation();
    let mut b = paper.new_evaluation();
    for point in grid(7.3).into_iter().step_by(7) {
        let point = EmotionPoint::new(point.arousal + 1.1, point.valence - 0.7, point.agency + 2.3);
        paper.evaluate(point, &mut a);
        fitted.rules.evaluate(point, &mut b);
        for c in Channel::ALL {
            let (x, y) = (a.frame[c], b.frame[c]);
            assert!((x - y).abs() <= 0.5, "{c} at {point:?}: {x} vs {y}");
        }
    }
}

#[test]
fn unreached_rules_stay_and_the_ridge_pulls_towards_the_base() {
    let paper = RuleSet::arya2009();
    // One row at arousal 20 (PL only): only the PL/Z rules are reached.
    let mut rows = rows_of(&paper, &[EmotionPoint::new(20.0, 0.0, 0.0)]);
    rows[0].values[Channel::OpenCloseJaw.index()] = Some(-40.0);
    let strong = fit(&paper, &rows, 1e-6, true).unwrap();
    let weak = fit(&paper, &rows, 1.0, true).unwrap();
    let jaw = |f: &Fit| {
        let mut e = f.rules.new_evaluation();
        f.rules.evaluate(EmotionPoint::new(20.0, 0.0, 0.0), &mut e);
        e.frame[Channel::OpenCloseJaw]
    };
    assert!((jaw(&strong) - -40.0).abs() < 0.01, "{}", jaw(&strong));
    // λ = 1 with one row of strength 1 (two rules reach it, arousal PL and agency Z... ) shrinks the change.
    assert!(
        jaw(&weak) > -40.0 + 1.0 && jaw(&weak) < -5.0,
        "{}",
        jaw(&weak)
    );
    for (before, after) in paper.rules().iter().zip(strong.rules.rules()) {
        if before.id().starts_with("arousal.") && !before.id().ends_with(".PL") {
            assert_eq!(before.nominal(), after.nominal(), "{}", before.id());
        }
    }
    let jaw_fit = strong
        .channels
        .iter()
        .find(|c| c.channel == Channel::OpenCloseJaw)
        .unwrap();
    assert!((jaw_fit.rmse_before - 40.0).abs() < 1e-9);
    assert!(jaw_fit.rmse_after < 0.01);
    // Left out, the only row has nothing to learn from: the base predicts it.
    assert!((jaw_fit.rmse_leave_one_out.unwrap() - 40.0).abs() < 1e-9);
}

#[test]
fn values_past_the_range_are_clamped_and_the_rest_refitted() {
    let text = ARYA2009_RON.replace(
        "rules: [],",
        "rules: [(when: [(arousal, is, PL)], then: RaiseNose, value: 0)],",
    );
    let base = RuleSet::from_ron("b.ron", &text).unwrap();
    // arousal 30: PL 0.8 → RaiseNose 100 needs a nominal of 125.
    let mut rows = rows_of(&base, &[EmotionPoint::new(30.0, 0.0, 0.0)]);
    rows[0].values[Channel::RaiseNose.index()] = Some(100.0);
    let fitted = fit(&base, &rows, 1e-6, false).unwrap();
    let nose = fitted.rules.rules().last().unwrap();
    assert_eq!(nose.nominal(), 100.0);
    assert_eq!(fitted.clamped_rules, 1);
}

#[test]
fn bad_requests_are_refused() {
    let paper = RuleSet::arya2009();
    let rows = rows_of(&paper, &[EmotionPoint::NEUTRAL]);
    assert_eq!(
        fit(&paper, &rows, 0.0, false).unwrap_err(),
        FitError::Ridge(0.0)
    );
    assert_eq!(fit(&paper, &[], 0.1, false).unwrap_err(), FitError::NoRows);
    let max = RuleSet::from_ron(
        "m.ron",
        &ARYA2009_RON.replace("aggregation: sum", "aggregation: max_magnitude"),
    )
    .unwrap();
    assert_eq!(
        fit(&max, &rows, 0.1, false).unwrap_err(),
        FitError::NotSum("max_magnitude")
    );
}

/// The header `mien fit` writes for the shipped set (the same text the CLI makes).
pub(crate) fn shipped_header() -> String {
    crate::fit_header(
        "assets/rules/perceptual-targets.ron",
        "assets/rules/perceptual-base.ron",
        PERCEPTUAL_FIT_RIDGE,
    )
}

/// The ridge the shipped set is fitted with (`mien fit`'s default).
const PERCEPTUAL_FIT_RIDGE: f64 = crate::DEFAULT_RIDGE;

#[test]
fn the_shipped_perceptual_set_is_the_fit_of_its_base_and_targets() {
    let base = RuleSet::from_ron("assets/rules/perceptual-base.ron", PERCEPTUAL_BASE_RON).unwrap();
    let rows = targets_from_ron(
        "assets/rules/perceptual-targets.ron",
        PERCEPTUAL_TARGETS_RON,
        base.emotions(),
    )
    .unwrap();
    let fitted = fit(&base, &rows, PERCEPTUAL_FIT_RIDGE, false).unwrap();
    let text = fitted.rules.to_ron(&shipped_header());
    assert!(
        text == PERCEPTUAL_RON,
        "assets/rules/perceptual.ron is stale: run `mien fit assets/rules/perceptual-targets.ron \
         --rules assets/rules/perceptual-base.ron --out assets/rules/perceptual.ron --force`"
    );
}
