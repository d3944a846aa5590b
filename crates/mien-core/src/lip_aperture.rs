//! `LipAperture`: the vertical opening between the lips, derived from a frame's channels.

use crate::{Channel, Frame};

/// How much a fully open jaw (`OpenCloseJaw = -100`) opens the lips, in percent of the largest opening.
pub const JAW_SHARE: f64 = 0.6;
/// How much a fully raised top lip (`LowerRaiseTopLip = 100`) opens them.
pub const TOP_LIP_SHARE: f64 = 0.2;
/// How much a fully lowered bottom lip (`LowerRaiseBottomLip = -100`) opens them; raising it closes.
pub const BOTTOM_LIP_SHARE: f64 = 0.2;
/// How much pressing the lips (`PressLips = 100`) takes off the opening.
pub const PRESS_SHARE: f64 = 0.2;

/// The vertical opening between the lips in percent of its largest possible value
/// (0 = lips touching):
///
/// `LipAperture = clamp(0.6·max(0, −OpenCloseJaw) + 0.2·LowerRaiseTopLip − 0.2·LowerRaiseBottomLip − 0.2·max(0, PressLips), 0, 100)`
///
/// The jaw carries the lower lip down with it; raising the top lip or lowering the
/// bottom lip opens the mouth further, raising the bottom lip or pressing the lips
/// closes it, so the lips can meet while the jaw stays a little open. The largest
/// opening (jaw fully open, top lip fully raised, bottom lip fully lowered) is 100.
pub fn lip_aperture(frame: &Frame) -> f64 {
    let jaw_open = (-frame[Channel::OpenCloseJaw]).max(0.0);
    let raw = JAW_SHARE * jaw_open + TOP_LIP_SHARE * frame[Channel::LowerRaiseTopLip]
        - BOTTOM_LIP_SHARE * frame[Channel::LowerRaiseBottomLip]
        - PRESS_SHARE * frame[Channel::PressLips].max(0.0);
    raw.clamp(0.0, 100.0)
}

/// The `LowerRaiseBottomLip` value that brings the aperture to exactly 0 with the
/// frame's other channels as they are (at most 100; above it the lips cannot meet).
pub fn bottom_lip_to_close(frame: &Frame) -> f64 {
    let jaw_open = (-frame[Channel::OpenCloseJaw]).max(0.0);
    let others = JAW_SHARE * jaw_open + TOP_LIP_SHARE * frame[Channel::LowerRaiseTopLip]
        - PRESS_SHARE * frame[Channel::PressLips].max(0.0);
    others / BOTTOM_LIP_SHARE
}

/// How far the lips close over the jaw's opening, in shares of the jaw's full
/// opening (0..1): the jaw's opening (`max(0, −OpenCloseJaw) / 100`) times the part
/// of the lip gap it makes that the lips take back (the bottom lip's raise and the
/// press, less the top lip's raise, by the weights of [`lip_aperture`]), clamped to
/// 0..1 of it.
///
/// A face that shows lips meeting over an open jaw with a shape of its own reads it
/// (ARKit's `mouthClose`, whose weight equal to `jawOpen` holds the lips together):
/// 0.2 for lips sealed over a jaw open 20 % (`LipAperture` 0), 0 where the lips
/// follow the jaw or open further.
pub fn lip_seal(channels: &[f64; Channel::COUNT]) -> f64 {
    let value = |c: Channel| channels[c.index()];
    let jaw_open = (-value(Channel::OpenCloseJaw)).max(0.0);
    let jaw_gap = JAW_SHARE * jaw_open;
    if jaw_gap <= 0.0 {
        return 0.0;
    }
    let closing = BOTTOM_LIP_SHARE * value(Channel::LowerRaiseBottomLip)
        + PRESS_SHARE * value(Channel::PressLips).max(0.0)
        - TOP_LIP_SHARE * value(Channel::LowerRaiseTopLip);
    jaw_open / 100.0 * (closing / jaw_gap).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_seal_is_the_jaw_opening_the_lips_take_back() {
        let mut f = Frame::NEUTRAL;
        assert_eq!(lip_seal(&f.channels), 0.0, "no jaw, nothing to seal");
        f[Channel::OpenCloseJaw] = -20.0;
        assert_eq!(lip_seal(&f.channels), 0.0, "the lips follow the jaw");
        f[Channel::LowerRaiseTopLip] = 10.0;
        f[Channel::LowerRaiseBottomLip] = -10.0;
        assert_eq!(lip_seal(&f.channels), 0.0, "the lips open further");
        f[Channel::LowerRaiseTopLip] = 0.0;
        f[Channel::PressLips] = 30.0;
        f[Channel::LowerRaiseBottomLip] = bottom_lip_to_close(&f);
        assert_eq!(lip_aperture(&f), 0.0);
        assert!(
            (lip_seal(&f.channels) - 0.2).abs() < 1e-12,
            "sealed over the whole 20 %"
        );
        f[Channel::LowerRaiseBottomLip] += 50.0;
        assert!(
            (lip_seal(&f.channels) - 0.2).abs() < 1e-12,
            "never more than the jaw"
        );
        f[Channel::LowerRaiseBottomLip] = 15.0;
        f[Channel::PressLips] = 0.0;
        // A quarter of the 12 points of aperture the jaw makes taken back (3, by the lip).
        assert!((lip_seal(&f.channels) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn neutral_is_closed_and_the_widest_is_100() {
        assert_eq!(lip_aperture(&Frame::NEUTRAL), 0.0);
        let mut f = Frame::NEUTRAL;
        f[Channel::OpenCloseJaw] = -100.0;
        f[Channel::LowerRaiseTopLip] = 100.0;
        f[Channel::LowerRaiseBottomLip] = -100.0;
        assert_eq!(lip_aperture(&f), 100.0);
        f[Channel::OpenCloseJaw] = -50.0;
        f[Channel::LowerRaiseTopLip] = 0.0;
        f[Channel::LowerRaiseBottomLip] = 0.0;
        assert_eq!(lip_aperture(&f), 30.0);
    }

    #[test]
    fn the_bottom_lip_can_close_a_slightly_open_jaw() {
        let mut f = Frame::NEUTRAL;
        f[Channel::OpenCloseJaw] = -10.0;
        f[Channel::LowerRaiseTopLip] = -5.0;
        f[Channel::LowerRaiseBottomLip] = bottom_lip_to_close(&f);
        assert_eq!(f[Channel::LowerRaiseBottomLip], 25.0);
        assert_eq!(lip_aperture(&f), 0.0);
    }
}
