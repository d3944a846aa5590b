//! Mouth frames from the audio-only fallback: its jaw opening and coarse viseme
//! class turned into the same speech channels coarticulation writes.

use mien_core::{Channel, Frame, Viseme};

use super::guarantees::apply_closure;
use super::params::{CoarticulationParams, SPEECH_CHANNELS};
use crate::FallbackFrame;

/// How far a fully open fallback jaw (`jaw_open = 1`) opens `OpenCloseJaw` (percent):
/// the widest vowel target's opening, so both paths share one scale.
fn full_jaw_open(params: &CoarticulationParams) -> f64 {
    Viseme::ALL
        .iter()
        .map(|&v| -params.target(v, Channel::OpenCloseJaw))
        .fold(0.0, f64::max)
}

/// Writes the speech channels and viseme weights of one fallback frame into `frame`.
///
/// The lips take the shape of the frame's viseme target; the jaw opens by the
/// frame's `jaw_open` on the scale of the widest viseme target. When the fallback
/// hears a closure (`lip_open = 0`, including its p/b/m class), the lips meet by the
/// same rule as the cue-driven closure; in silence the mouth is at rest.
pub fn fallback_mouth(fallback: &FallbackFrame, params: &CoarticulationParams, frame: &mut Frame) {
    let target = &params.targets[fallback.viseme.index()];
    for (channel, value) in SPEECH_CHANNELS.into_iter().zip(target) {
        frame[channel] = *value;
    }
    // `0.0 - x`, not `-x`: a shut jaw is 0, never -0 (which the CSV and JSON would print).
    frame[Channel::OpenCloseJaw] = 0.0 - full_jaw_open(params) * fallback.jaw_open.clamp(0.0, 1.0);
    if fallback.lip_open <= 0.0 && fallback.jaw_open > 0.0 {
        apply_closure(frame, &params.closure, 1.0);
    }
    frame.visemes = [0.0; Viseme::COUNT];
    frame.visemes[fallback.viseme.index()] = 1.0;
}

#[cfg(test)]
mod tests {
    use mien_core::{Viseme, lip_aperture};

    use super::*;

    #[test]
    fn silence_rests_and_vowels_open() {
        let p = CoarticulationParams::builtin();
        let mut f = Frame::NEUTRAL;
        let silent = FallbackFrame {
            jaw_open: 0.0,
            lip_open: 0.0,
            viseme: Viseme::Sil,
        };
        fallback_mouth(&silent, &p, &mut f);
        assert_eq!(f.channels, Frame::NEUTRAL.channels);
        // A shut jaw is 0, not -0 (which CSV and JSON print as "-0").
        assert!(f[Channel::OpenCloseJaw].is_sign_positive());
        assert_eq!(format!("{}", f[Channel::OpenCloseJaw]), "0");
        assert_eq!(f.viseme(Viseme::Sil), 1.0);
        let vowel = FallbackFrame {
            jaw_open: 0.8,
            lip_open: 0.7,
            viseme: Viseme::Aa,
        };
        fallback_mouth(&vowel, &p, &mut f);
        assert_eq!(f[Channel::OpenCloseJaw], -48.0);
        assert!(lip_aperture(&f) > 20.0);
        let closed = FallbackFrame {
            jaw_open: 0.1,
            lip_open: 0.0,
            viseme: Viseme::PP,
        };
        fallback_mouth(&closed, &p, &mut f);
        assert_eq!(lip_aperture(&f), 0.0);
    }
}
