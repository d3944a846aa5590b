//! Scoring a lip-sync track against a reference phone alignment, frame by frame, as
//! Rhubarb Lip Sync's users judge one: by mouth shape, by openness, and by whether the
//! lips close on every p/b/m.
//!
//! Both tracks are reduced to Rhubarb's shape letters at each frame. A viseme becomes a
//! shape by [`shape_of`] (`sil`→X, `PP`→A, `FF`→G, `TH DD kk CH SS nn RR ih`→B, `aa`→D,
//! `E`→C, `oh`→E, `ou`→F), and a shape an openness class: closed {A, X}, mid
//! {B, E, F, G, H}, open {C, D}. A bilabial of the reference (a run of touching `PP`
//! cues) counts as closed when the scored track shows `PP` on some frame within
//! [`BILABIAL_WINDOW_S`] of it.

use mien_core::Viseme;

use crate::VisemeTrack;

/// How far from a reference p/b/m a `PP` frame may be and still close it, in seconds.
pub const BILABIAL_WINDOW_S: f64 = 0.05;

/// The reference's lip closures, (start, end) in seconds: each run of touching `PP`
/// cues is one (a TIMIT stop's closure and release, `bcl b`, are two phones of one
/// closure).
fn bilabial_runs(reference: &VisemeTrack) -> Vec<(f64, f64)> {
    let mut runs: Vec<(f64, f64)> = Vec::new();
    for cue in reference.cues().iter().filter(|c| c.viseme == Viseme::PP) {
        match runs.last_mut() {
            Some(last) if cue.start_s <= last.1 + 1e-9 => last.1 = last.1.max(cue.end_s),
            _ => runs.push((cue.start_s, cue.end_s)),
        }
    }
    runs
}

/// Rhubarb's mouth shape for a viseme.
pub fn shape_of(viseme: Viseme) -> char {
    match viseme {
        Viseme::Sil => 'X',
        Viseme::PP => 'A',
        Viseme::FF => 'G',
        Viseme::Aa => 'D',
        Viseme::E => 'C',
        Viseme::Oh => 'E',
        Viseme::Ou => 'F',
        _ => 'B',
    }
}

/// How open a shape is: 0 closed, 1 mid, 2 open.
pub fn openness_of(shape: char) -> u8 {
    match shape {
        'A' | 'X' => 0,
        'C' | 'D' => 2,
        _ => 1,
    }
}

/// The agreement of one track with its reference.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LipsyncScore {
    /// Frames scored.
    pub frames: usize,
    /// Frames whose shapes agree.
    pub exact: usize,
    /// Frames whose openness classes agree.
    pub openness: usize,
    /// The reference's p/b/m.
    pub bilabials: usize,
    /// Of those, the ones the track closes.
    pub bilabials_closed: usize,
}

impl LipsyncScore {
    /// Scores `frames` (the scored track's top viseme at `t = i / fps`) against the
    /// reference viseme track `reference`, over the frames the reference covers.
    pub fn of_frames(reference: &VisemeTrack, frames: &[Viseme], fps: f64) -> LipsyncScore {
        let mut score = LipsyncScore::default();
        for (i, &predicted) in frames.iter().enumerate() {
            let Some(truth) = reference.viseme_at(i as f64 / fps) else {
                continue;
            };
            let (a, b) = (shape_of(truth), shape_of(predicted));
            score.frames += 1;
            score.exact += usize::from(a == b);
            score.openness += usize::from(openness_of(a) == openness_of(b));
        }
        for (start_s, end_s) in bilabial_runs(reference) {
            score.bilabials += 1;
            let from = ((start_s - BILABIAL_WINDOW_S) * fps).ceil().max(0.0) as usize;
            let to = ((end_s + BILABIAL_WINDOW_S) * fps).floor().max(0.0) as usize;
            let closed = frames
                .get(from..=to.min(frames.len().saturating_sub(1)))
                .is_some_and(|f| f.contains(&Viseme::PP));
            score.bilabials_closed += usize::from(closed);
        }
        score
    }

    /// Adds another clip's counts.
    pub fn add(&mut self, other: &LipsyncScore) {
        self.frames += other.frames;
        self.exact += other.exact;
        self.openness += other.openness;
        self.bilabials += other.bilabials;
        self.bilabials_closed += other.bilabials_closed;
    }

    /// The share of frames with the right shape, in percent.
    pub fn exact_percent(&self) -> f64 {
        percent(self.exact, self.frames)
    }

    /// The share of frames with the right openness, in percent.
    pub fn openness_percent(&self) -> f64 {
        percent(self.openness, self.frames)
    }

    /// The share of p/b/m the track closes, in percent.
    pub fn bilabial_percent(&self) -> f64 {
        percent(self.bilabials_closed, self.bilabials)
    }
}

fn percent(n: usize, of: usize) -> f64 {
    if of == 0 {
        0.0
    } else {
        100.0 * n as f64 / of as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viseme_track::VisemeCue;

    fn track(cues: &[(f64, f64, Viseme)]) -> VisemeTrack {
        VisemeTrack::from_contiguous(
            cues.iter()
                .map(|&(start_s, end_s, viseme)| VisemeCue {
                    start_s,
                    end_s,
                    viseme,
                })
                .collect(),
        )
    }

    #[test]
    fn shapes_openness_and_closures_are_counted() {
        // Reference: silence, "m", "a", silence at 10 fps.
        let reference = track(&[
            (0.0, 0.2, Viseme::Sil),
            (0.2, 0.3, Viseme::PP),
            (0.3, 0.6, Viseme::Aa),
            (0.6, 0.8, Viseme::Sil),
        ]);
        let fps = 10.0;
        let perfect = [
            Viseme::Sil,
            Viseme::Sil,
            Viseme::PP,
            Viseme::Aa,
            Viseme::Aa,
            Viseme::Aa,
            Viseme::Sil,
            Viseme::Sil,
            Viseme::Sil,
        ];
        let s = LipsyncScore::of_frames(&reference, &perfect, fps);
        assert_eq!((s.frames, s.exact, s.openness), (9, 9, 9));
        assert_eq!((s.bilabials, s.bilabials_closed), (1, 1));
        // Mid-open everywhere: right openness only on… no frame that is closed or open.
        let mid = [Viseme::Ih; 9];
        let s = LipsyncScore::of_frames(&reference, &mid, fps);
        assert_eq!((s.exact, s.openness, s.bilabials_closed), (0, 0, 0));
        // `oh` for `aa`: the shape is wrong (E for D), the openness too (mid for open).
        let mut rounded = perfect;
        rounded[4] = Viseme::Oh;
        let s = LipsyncScore::of_frames(&reference, &rounded, fps);
        assert_eq!((s.exact, s.openness), (8, 8));
        // A closure 100 ms late misses the ±50 ms window.
        let mut late = perfect;
        late[2] = Viseme::Aa;
        late[4] = Viseme::PP;
        let s = LipsyncScore::of_frames(&reference, &late, fps);
        assert_eq!(s.bilabials_closed, 0);
        assert!((s.exact_percent() - 700.0 / 9.0).abs() < 1e-9);
    }

    #[test]
    fn touching_bilabial_cues_are_one_closure() {
        // TIMIT's "bcl b": a closure and its release, two PP cues that touch; then a
        // vowel and a second, separate m.
        let reference = track(&[
            (0.0, 0.2, Viseme::Sil),
            (0.2, 0.3, Viseme::PP),
            (0.3, 0.4, Viseme::PP),
            (0.4, 0.8, Viseme::Aa),
            (0.8, 0.9, Viseme::PP),
            (0.9, 1.0, Viseme::Sil),
        ]);
        let mut frames = [Viseme::Aa; 10];
        frames[3] = Viseme::PP;
        let s = LipsyncScore::of_frames(&reference, &frames, 10.0);
        assert_eq!((s.bilabials, s.bilabials_closed), (2, 1));
    }
}
