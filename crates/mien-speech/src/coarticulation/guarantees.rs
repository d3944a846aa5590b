//! The articulatory guarantees: contacts the mouth must make whatever the blend says.

use mien_core::{Channel, Frame, bottom_lip_to_close};

use super::params::ContactRule;

/// Pulls `frame` toward bilabial closure by `weight` (1 = closed and pressed).
///
/// The closed shape keeps the blend's jaw but opens it at most
/// `max_jaw_open_percent`, keeps the top lip from rising, presses the lips at least
/// `amount_percent`, and raises the bottom lip until the lips meet, plus
/// `second_percent` to spare, so that `LipAperture` is exactly 0 at weight 1.
pub(crate) fn apply_closure(frame: &mut Frame, rule: &ContactRule, weight: f64) {
    if weight <= 0.0 {
        return;
    }
    let mut closed = *frame;
    closed[Channel::OpenCloseJaw] = closed[Channel::OpenCloseJaw].max(-rule.max_jaw_open_percent);
    closed[Channel::LowerRaiseTopLip] = closed[Channel::LowerRaiseTopLip].min(0.0);
    closed[Channel::PressLips] = closed[Channel::PressLips].max(rule.amount_percent);
    let seal = (bottom_lip_to_close(&closed) + rule.second_percent).min(100.0);
    closed[Channel::LowerRaiseBottomLip] = closed[Channel::LowerRaiseBottomLip].max(seal);
    blend_toward(frame, &closed, weight);
}

/// Pulls `frame` toward labiodental contact by `weight`: the lower lip raised at
/// least `amount_percent` and pulled back at least `second_percent` under the upper
/// teeth, the jaw open at most `max_jaw_open_percent`.
pub(crate) fn apply_labiodental(frame: &mut Frame, rule: &ContactRule, weight: f64) {
    if weight <= 0.0 {
        return;
    }
    let mut contact = *frame;
    contact[Channel::OpenCloseJaw] = contact[Channel::OpenCloseJaw].max(-rule.max_jaw_open_percent);
    contact[Channel::LowerRaiseBottomLip] =
        contact[Channel::LowerRaiseBottomLip].max(rule.amount_percent);
    contact[Channel::PushPullBottomLip] =
        contact[Channel::PushPullBottomLip].min(-rule.second_percent);
    blend_toward(frame, &contact, weight);
}

/// Whether the lower lip is at the upper teeth under `rule` (the labiodental rule):
/// raised and pulled back at least as far as it asks, the jaw no more open.
pub fn lower_lip_at_teeth(frame: &Frame, rule: &ContactRule) -> bool {
    const SLACK: f64 = 1e-9;
    frame[Channel::LowerRaiseBottomLip] >= rule.amount_percent - SLACK
        && frame[Channel::PushPullBottomLip] <= -rule.second_percent + SLACK
        && frame[Channel::OpenCloseJaw] >= -rule.max_jaw_open_percent - SLACK
}

/// Moves the speech channels of `frame` a share `weight` of the way to `goal`.
fn blend_toward(frame: &mut Frame, goal: &Frame, weight: f64) {
    if weight >= 1.0 {
        frame.channels = goal.channels;
        return;
    }
    for (v, g) in frame.channels.iter_mut().zip(&goal.channels) {
        *v += weight * (g - *v);
    }
}

#[cfg(test)]
mod tests {
    use mien_core::lip_aperture;

    use super::*;
    use crate::coarticulation::CoarticulationParams;

    #[test]
    fn closure_at_full_weight_meets_the_lips_even_from_a_wide_open_jaw() {
        let p = CoarticulationParams::builtin();
        let mut f = Frame::NEUTRAL;
        f[Channel::OpenCloseJaw] = -80.0;
        f[Channel::LowerRaiseTopLip] = 30.0;
        f[Channel::LowerRaiseBottomLip] = -40.0;
        apply_closure(&mut f, &p.closure, 1.0);
        assert_eq!(lip_aperture(&f), 0.0);
        assert_eq!(f[Channel::OpenCloseJaw], -p.closure.max_jaw_open_percent);
        assert!(f[Channel::PressLips] >= p.closure.amount_percent);
    }

    #[test]
    fn labiodental_reaches_the_teeth() {
        let p = CoarticulationParams::builtin();
        let mut f = Frame::NEUTRAL;
        f[Channel::OpenCloseJaw] = -50.0;
        assert!(!lower_lip_at_teeth(&f, &p.labiodental));
        apply_labiodental(&mut f, &p.labiodental, 1.0);
        assert!(lower_lip_at_teeth(&f, &p.labiodental));
    }
}
