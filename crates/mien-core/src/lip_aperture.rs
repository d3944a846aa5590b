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

#[cfg(test)]
mod tests {
    use super::*;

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
