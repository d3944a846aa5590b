//! The viseme track: timed visemes covering a clip from 0 to its end.

use mien_core::Viseme;

/// One timed viseme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VisemeCue {
    /// Start in seconds from the clip's start.
    pub start_s: f64,
    /// End in seconds; never before `start_s`.
    pub end_s: f64,
    /// The mouth shape.
    pub viseme: Viseme,
}

/// Timed visemes, contiguous from 0 to the clip's end (the same invariants as a
/// [`crate::CueTrack`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VisemeTrack {
    cues: Vec<VisemeCue>,
}

impl VisemeTrack {
    /// A track of cues built from a contiguous cue track (checked by the caller).
    pub(crate) fn from_contiguous(cues: Vec<VisemeCue>) -> VisemeTrack {
        VisemeTrack { cues }
    }

    /// The cues, in time order.
    pub fn cues(&self) -> &[VisemeCue] {
        &self.cues
    }

    /// The clip's length in seconds.
    pub fn duration_s(&self) -> f64 {
        self.cues.last().map_or(0.0, |cue| cue.end_s)
    }

    /// The viseme shown at time `t` (a boundary belongs to the later cue), or `None`
    /// outside the clip.
    pub fn viseme_at(&self, t: f64) -> Option<Viseme> {
        if self.cues.is_empty() || !(0.0..=self.duration_s()).contains(&t) {
            return None;
        }
        let after = self.cues.partition_point(|cue| cue.start_s <= t);
        self.cues.get(after.saturating_sub(1)).map(|cue| cue.viseme)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn looks_up_by_time() {
        let track = VisemeTrack::from_contiguous(vec![
            VisemeCue {
                start_s: 0.0,
                end_s: 0.5,
                viseme: Viseme::Sil,
            },
            VisemeCue {
                start_s: 0.5,
                end_s: 1.0,
                viseme: Viseme::Aa,
            },
        ]);
        assert_eq!(track.viseme_at(0.25), Some(Viseme::Sil));
        assert_eq!(track.viseme_at(0.5), Some(Viseme::Aa));
        assert_eq!(track.viseme_at(1.0), Some(Viseme::Aa));
        assert_eq!(track.viseme_at(1.5), None);
        assert_eq!(track.duration_s(), 1.0);
    }
}
