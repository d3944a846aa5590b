//! The cue track: timed symbols of one set covering a clip from 0 to its end.

use mien_core::{quote_token, seconds};

use crate::bounds::{check_count, check_time};
use crate::error::{Location, ParseError, ParseResult};
use crate::symbol_set::SymbolSet;

/// Gaps and overlaps smaller than this (seconds) are rounding, not content.
pub(crate) const TIME_EPSILON_S: f64 = 1e-9;

/// One timed symbol: a phoneme or a mouth shape, or silence when the symbol is empty.
#[derive(Debug, Clone, PartialEq)]
pub struct Cue {
    /// Start in seconds from the clip's start.
    pub start_s: f64,
    /// End in seconds; never before `start_s`.
    pub end_s: f64,
    /// The symbol as the file spells it (trimmed); empty for silence.
    pub symbol: String,
}

impl Cue {
    /// A cue from `start_s` to `end_s` with `symbol`.
    pub fn new(start_s: f64, end_s: f64, symbol: impl Into<String>) -> Cue {
        Cue {
            start_s,
            end_s,
            symbol: symbol.into(),
        }
    }

    /// Whether the cue is silence (an empty symbol: a gap or an empty interval).
    pub fn is_silence(&self) -> bool {
        self.symbol.is_empty()
    }

    /// The cue's length in seconds.
    pub fn duration_s(&self) -> f64 {
        self.end_s - self.start_s
    }
}

/// Where a cue came from in its file, for messages about it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CueOrigin {
    /// The 1-based line the cue's entry starts on.
    pub line: usize,
    /// What the format calls the entry (`interval`, `mouth cue`, `viseme mark`, …).
    pub entry: &'static str,
    /// The tier (TextGrid) or voice (Papagayo) it belongs to, where the format has them.
    pub tier: Option<String>,
    /// The 1-based number of the entry (interval, mouth cue, mark, phone) in its tier or file.
    pub index: usize,
}

/// Why cues do not form a track.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// A time is not a finite number of seconds.
    #[error("cue {index}: time {time} is not a finite number")]
    NotFinite {
        /// The 0-based cue index.
        index: usize,
        /// The offending time.
        time: f64,
    },
    /// The first cue does not start at 0.
    #[error("the first cue starts at {start_s} s, not at 0")]
    NotFromZero {
        /// The first cue's start.
        start_s: f64,
    },
    /// A cue ends before it starts.
    #[error("cue {index} ends at {end_s} s, before its start {start_s} s")]
    Backwards {
        /// The 0-based cue index.
        index: usize,
        /// Its start.
        start_s: f64,
        /// Its end.
        end_s: f64,
    },
    /// A cue does not start where the previous one ends.
    #[error("cue {index} starts at {start_s} s, but the previous cue ends at {previous_end_s} s")]
    NotContiguous {
        /// The 0-based cue index.
        index: usize,
        /// Its start.
        start_s: f64,
        /// The previous cue's end.
        previous_end_s: f64,
    },
}

/// Timed cues of one symbol set, contiguous from 0 to the clip's end.
///
/// Invariants: the first cue starts at 0, each cue starts where the previous one
/// ends, no cue ends before it starts, and every time is finite. Silence is a cue
/// with an empty symbol.
#[derive(Debug, Clone, PartialEq)]
pub struct CueTrack {
    set: SymbolSet,
    cues: Vec<Cue>,
}

impl CueTrack {
    /// A track of `cues` from `set`, checked against the invariants.
    pub fn new(set: SymbolSet, cues: Vec<Cue>) -> Result<CueTrack, TrackError> {
        let mut previous_end = 0.0;
        for (index, cue) in cues.iter().enumerate() {
            for time in [cue.start_s, cue.end_s] {
                if !time.is_finite() {
                    return Err(TrackError::NotFinite { index, time });
                }
            }
            if index == 0 && cue.start_s != 0.0 {
                return Err(TrackError::NotFromZero {
                    start_s: cue.start_s,
                });
            }
            if cue.start_s != previous_end {
                return Err(TrackError::NotContiguous {
                    index,
                    start_s: cue.start_s,
                    previous_end_s: previous_end,
                });
            }
            if cue.end_s < cue.start_s {
                return Err(TrackError::Backwards {
                    index,
                    start_s: cue.start_s,
                    end_s: cue.end_s,
                });
            }
            previous_end = cue.end_s;
        }
        Ok(CueTrack { set, cues })
    }

    /// The set the symbols belong to.
    pub fn set(&self) -> SymbolSet {
        self.set
    }

    /// The same cues, read as symbols of `set`.
    pub fn with_set(mut self, set: SymbolSet) -> CueTrack {
        self.set = set;
        self
    }

    /// The cues, in time order.
    pub fn cues(&self) -> &[Cue] {
        &self.cues
    }

    /// The clip's length in seconds (the last cue's end; 0 for an empty track).
    pub fn duration_s(&self) -> f64 {
        self.cues.last().map_or(0.0, |cue| cue.end_s)
    }

    /// The track cut at `end_s`: cues past it dropped, the one across it shortened.
    pub fn trimmed(&self, end_s: f64) -> CueTrack {
        let end_s = end_s.max(0.0);
        let cues = self
            .cues
            .iter()
            .filter(|c| c.start_s < end_s || (c.start_s == 0.0 && end_s == 0.0))
            .map(|c| Cue::new(c.start_s, c.end_s.min(end_s), c.symbol.clone()))
            .collect();
        CueTrack {
            set: self.set,
            cues,
        }
    }

    /// The index of the cue that holds time `t` (a boundary belongs to the later cue;
    /// the clip's end to the last cue), or `None` outside the clip.
    pub fn cue_index_at(&self, t: f64) -> Option<usize> {
        if self.cues.is_empty() || !(0.0..=self.duration_s()).contains(&t) {
            return None;
        }
        let after = self.cues.partition_point(|cue| cue.start_s <= t);
        Some(after.saturating_sub(1))
    }
}

/// A timed entry read from a file, before gaps are filled.
#[derive(Debug, Clone)]
pub(crate) struct Segment {
    pub start_s: f64,
    pub end_s: f64,
    pub symbol: String,
    pub origin: CueOrigin,
    /// The column of the entry, where the format has one.
    pub column: Option<usize>,
}

impl Segment {
    fn location(&self) -> Location {
        Location {
            line: self.origin.line,
            column: self.column,
        }
    }
}

/// A track together with where each cue came from (`None` for filled gaps).
pub(crate) type AssembledTrack = (CueTrack, Vec<Option<CueOrigin>>);

/// Builds a track from entries in time order: checks their times, fills gaps with
/// silence, and runs to `clip_end_s` (where the format states the clip's end).
pub(crate) fn assemble(
    set: SymbolSet,
    segments: Vec<Segment>,
    clip_end_s: Option<f64>,
) -> ParseResult<AssembledTrack> {
    // Gaps double the count at most; the entries themselves were counted as read.
    check_count(segments.len(), None, "entries")?;
    let mut cues = Vec::with_capacity(segments.len() + 2);
    let mut origins = Vec::with_capacity(segments.len() + 2);
    let mut previous_end = 0.0_f64;
    for segment in segments {
        let location = Some(segment.location());
        let what = describe(&segment.origin);
        for (name, time) in [("start", segment.start_s), ("end", segment.end_s)] {
            check_time(time, location, &format!("the {name} of {what}"))?;
            if time < 0.0 {
                return Err(ParseError::timing(
                    location,
                    format!("{what}: its {name} time {} is negative", seconds(time)),
                ));
            }
        }
        if segment.end_s < segment.start_s {
            return Err(ParseError::timing(
                location,
                format!(
                    "{what} runs backwards: it ends at {}, before its start {}",
                    seconds(segment.end_s),
                    seconds(segment.start_s)
                ),
            ));
        }
        let mut start = segment.start_s;
        if start < previous_end - TIME_EPSILON_S {
            return Err(ParseError::timing(
                location,
                format!(
                    "{what} starts at {}, before the previous entry ends ({}): entries overlap or are out of order",
                    seconds(start),
                    seconds(previous_end)
                ),
            ));
        }
        if (start - previous_end).abs() <= TIME_EPSILON_S {
            start = previous_end;
        } else {
            cues.push(Cue::new(previous_end, start, ""));
            origins.push(None);
        }
        let end = segment.end_s.max(start);
        cues.push(Cue::new(start, end, segment.symbol.trim()));
        origins.push(Some(segment.origin));
        previous_end = end;
    }
    if let Some(clip_end) = clip_end_s {
        check_time(clip_end, None, "the clip's end")?;
        if clip_end < 0.0 {
            return Err(ParseError::timing(
                None,
                format!("the clip's end {} is negative", seconds(clip_end)),
            ));
        }
        if previous_end > clip_end + TIME_EPSILON_S {
            let location = origins
                .iter()
                .rev()
                .flatten()
                .next()
                .map(|o| Location::line(o.line));
            return Err(ParseError::timing(
                location,
                format!(
                    "an entry ends at {}, after the clip's end {}",
                    seconds(previous_end),
                    seconds(clip_end)
                ),
            ));
        }
        if clip_end > previous_end + TIME_EPSILON_S {
            cues.push(Cue::new(previous_end, clip_end, ""));
            origins.push(None);
        }
    }
    let track = CueTrack::new(set, cues)
        .map_err(|err| ParseError::timing(None, format!("internal track error: {err}")))?;
    Ok((track, origins))
}

/// "interval 3 of `phones`" or "mouth cue 3".
pub(crate) fn describe(origin: &CueOrigin) -> String {
    match &origin.tier {
        Some(tier) => format!(
            "{} {} of `{}`",
            origin.entry,
            origin.index,
            quote_token(tier)
        ),
        None => format!("{} {}", origin.entry, origin.index),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trimmed_track_ends_where_it_is_cut() {
        let track = CueTrack::new(
            SymbolSet::Arpabet,
            vec![
                Cue::new(0.0, 1.0, "AA"),
                Cue::new(1.0, 2.0, "M"),
                Cue::new(2.0, 2.5, ""),
            ],
        )
        .unwrap();
        let cut = track.trimmed(1.5);
        assert_eq!(cut.duration_s(), 1.5);
        assert_eq!(cut.cues().len(), 2);
        assert_eq!(cut.cues()[1], Cue::new(1.0, 1.5, "M"));
        assert_eq!(track.trimmed(9.0), track);
    }

    fn seg(start_s: f64, end_s: f64, symbol: &str, line: usize) -> Segment {
        Segment {
            start_s,
            end_s,
            symbol: symbol.to_owned(),
            origin: CueOrigin {
                line,
                entry: "entry",
                tier: None,
                index: line,
            },
            column: None,
        }
    }

    #[test]
    fn fills_gaps_and_runs_to_the_clip_end() {
        let (track, origins) = assemble(
            SymbolSet::Arpabet,
            vec![seg(0.1, 0.2, " AA1 ", 1), seg(0.2, 0.3, "B", 2)],
            Some(0.5),
        )
        .unwrap();
        let symbols: Vec<_> = track.cues().iter().map(|c| c.symbol.as_str()).collect();
        assert_eq!(symbols, ["", "AA1", "B", ""]);
        assert_eq!(track.duration_s(), 0.5);
        assert_eq!(origins.iter().filter(|o| o.is_some()).count(), 2);
        assert_eq!(track.cue_index_at(0.2), Some(2));
        assert_eq!(track.cue_index_at(0.5), Some(3));
        assert_eq!(track.cue_index_at(0.6), None);
    }

    #[test]
    fn rejects_overlaps_backwards_negative_and_overruns() {
        let overlap = assemble(
            SymbolSet::Arpabet,
            vec![seg(0.0, 0.3, "A", 1), seg(0.2, 0.4, "B", 2)],
            None,
        );
        let err = overlap.unwrap_err();
        assert_eq!(err.location, Some(Location::line(2)));
        assert!(matches!(err.kind, crate::ImportErrorKind::Timing(ref m) if m.contains("overlap")));
        let backwards =
            assemble(SymbolSet::Arpabet, vec![seg(0.3, 0.2, "A", 4)], None).unwrap_err();
        assert!(backwards.kind.to_string().contains("backwards"));
        let negative =
            assemble(SymbolSet::Arpabet, vec![seg(-0.1, 0.2, "A", 1)], None).unwrap_err();
        assert!(negative.kind.to_string().contains("negative"));
        let overrun =
            assemble(SymbolSet::Arpabet, vec![seg(0.0, 0.6, "A", 1)], Some(0.5)).unwrap_err();
        assert!(overrun.kind.to_string().contains("after the clip's end"));
    }

    #[test]
    fn new_checks_invariants() {
        assert!(CueTrack::new(SymbolSet::Ipa, vec![Cue::new(0.1, 0.2, "a")]).is_err());
        assert!(
            CueTrack::new(
                SymbolSet::Ipa,
                vec![Cue::new(0.0, 0.2, "a"), Cue::new(0.3, 0.4, "b")]
            )
            .is_err()
        );
        assert!(CueTrack::new(SymbolSet::Ipa, vec![Cue::new(0.0, f64::NAN, "a")]).is_err());
        assert!(
            CueTrack::new(
                SymbolSet::Ipa,
                vec![Cue::new(0.0, 0.2, "a"), Cue::new(0.2, 0.2, "b")]
            )
            .is_ok()
        );
    }
}
