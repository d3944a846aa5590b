//! The edit list of an MP4 (M4A) sound track: which span of the decoded samples the
//! file presents.
//!
//! AAC encoders start the stream with priming samples that are no part of the
//! recording (1024 from FFmpeg, 2112 from Apple's encoders: an iPhone's voice memo)
//! and pad its last frame; the track's edit (`moov/trak/edts/elst`) says where the
//! recording starts and how long it lasts. The decoder mien uses does not apply
//! edits, so [`presented_span`] reads them: without it an M4A voice line would start
//! 46 ms late against the cues aligned on its WAV.

/// The span of the decoded sample frames that the file presents.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct PresentedSpan {
    /// Frames of silence before the first decoded frame (an empty edit: a delay).
    pub(crate) lead_in: u64,
    /// Decoded frames to drop at the start (the encoder's priming).
    pub(crate) skip: u64,
    /// Decoded frames to keep after those (`None`: all the rest).
    pub(crate) keep: Option<u64>,
}

/// How deep boxes nest on the way to an edit list (`moov/trak/edts/elst` is 4).
const MAX_DEPTH: usize = 6;

/// One box: its four-letter type and its payload.
struct Atom<'a> {
    kind: [u8; 4],
    body: &'a [u8],
}

/// The boxes laid end to end in `bytes`; stops at the first one that does not fit.
fn atoms(bytes: &[u8]) -> impl Iterator<Item = Atom<'_>> {
    let mut rest = bytes;
    std::iter::from_fn(move || {
        let size32 = u32::from_be_bytes(rest.get(0..4)?.try_into().ok()?);
        let kind: [u8; 4] = rest.get(4..8)?.try_into().ok()?;
        let (header, size) = match size32 {
            0 => (8, rest.len() as u64),
            1 => (16, u64::from_be_bytes(rest.get(8..16)?.try_into().ok()?)),
            n => (8, u64::from(n)),
        };
        let size = usize::try_from(size).ok()?;
        if size < header || size > rest.len() {
            return None;
        }
        let body = &rest[header..size];
        rest = &rest[size..];
        Some(Atom { kind, body })
    })
}

/// The first box of type `kind` in `bytes`.
fn child<'a>(bytes: &'a [u8], kind: &[u8; 4]) -> Option<&'a [u8]> {
    atoms(bytes).find(|a| &a.kind == kind).map(|a| a.body)
}

/// The box at `path` below `bytes` (at most [`MAX_DEPTH`] deep).
fn descend<'a>(bytes: &'a [u8], path: &[&[u8; 4]]) -> Option<&'a [u8]> {
    path.iter()
        .take(MAX_DEPTH)
        .try_fold(bytes, |inside, kind| child(inside, kind))
}

fn be_u32(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_be_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

fn be_u64(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_be_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

/// The timescale of an `mvhd` or `mdhd` payload (ticks per second; never 0).
fn timescale(header: &[u8]) -> Option<u32> {
    let at = if *header.first()? == 1 { 20 } else { 12 };
    be_u32(header, at).filter(|&t| t > 0)
}

/// An edit's (segment duration in the movie's ticks, media time in the track's ticks
/// or `None` for an empty edit).
fn edits(elst: &[u8]) -> Option<Vec<(u64, Option<u64>)>> {
    let version = *elst.first()?;
    let count = be_u32(elst, 4)? as usize;
    let (entry, wide) = if version == 1 {
        (20, true)
    } else {
        (12, false)
    };
    // The count is the file's word: read no more entries than the box holds.
    let count = count.min(elst.len().saturating_sub(8) / entry);
    (0..count)
        .map(|i| {
            let at = 8 + i * entry;
            let (duration, time) = if wide {
                (be_u64(elst, at)?, be_u64(elst, at + 8)? as i64)
            } else {
                (
                    u64::from(be_u32(elst, at)?),
                    i64::from(be_u32(elst, at + 4)? as i32),
                )
            };
            Some((duration, u64::try_from(time).ok()))
        })
        .collect()
}

/// `ticks` of a `scale`-tick clock in frames at `rate`, rounded.
fn frames(ticks: u64, scale: u32, rate: u32) -> u64 {
    let exact = u128::from(ticks) * u128::from(rate);
    let scale = u128::from(scale);
    u64::try_from((exact + scale / 2) / scale).unwrap_or(u64::MAX)
}

/// The span of an ISO-BMFF file's first sound track (`hdlr` `soun`) that its edit
/// list presents, in frames at `rate`; `None` when `bytes` is no such file, the track
/// has no edit list, or the list is past what this reads (edits after the first that
/// plays media, a rate other than 1).
pub(crate) fn presented_span(bytes: &[u8], rate: u32) -> Option<PresentedSpan> {
    if bytes.get(4..8)? != b"ftyp" || rate == 0 {
        return None;
    }
    let moov = child(bytes, b"moov")?;
    let movie_scale = timescale(child(moov, b"mvhd")?)?;
    let track = atoms(moov).filter(|a| &a.kind == b"trak").find(|trak| {
        descend(trak.body, &[b"mdia", b"hdlr"]).and_then(|h| h.get(8..12)) == Some(b"soun")
    })?;
    let media_scale = timescale(descend(track.body, &[b"mdia", b"mdhd"])?)?;
    let list = edits(descend(track.body, &[b"edts", b"elst"])?)?;
    let mut lead_in = 0u64;
    let mut played = list.iter().skip_while(|(duration, time)| {
        if time.is_none() {
            lead_in = lead_in.saturating_add(frames(*duration, movie_scale, rate));
        }
        time.is_none()
    });
    let &(duration, Some(start)) = played.next()? else {
        return None;
    };
    if played.next().is_some() {
        return None;
    }
    Some(PresentedSpan {
        lead_in,
        skip: frames(start, media_scale, rate),
        keep: (duration > 0).then(|| frames(duration, movie_scale, rate)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn atom(kind: &[u8; 4], body: &[u8]) -> Vec<u8> {
        let mut out = ((body.len() + 8) as u32).to_be_bytes().to_vec();
        out.extend_from_slice(kind);
        out.extend_from_slice(body);
        out
    }

    /// A version-0 `mvhd`/`mdhd` payload with `scale`.
    fn header(scale: u32) -> Vec<u8> {
        let mut b = vec![0u8; 12];
        b.extend_from_slice(&scale.to_be_bytes());
        b.extend_from_slice(&[0u8; 8]);
        b
    }

    /// A file whose one track (handler `handler`) has the version-0 edits `list`.
    fn file(handler: &[u8; 4], list: &[(u32, i32)]) -> Vec<u8> {
        let mut elst = vec![0u8; 4];
        elst.extend_from_slice(&(list.len() as u32).to_be_bytes());
        for (duration, time) in list {
            elst.extend_from_slice(&duration.to_be_bytes());
            elst.extend_from_slice(&time.to_be_bytes());
            elst.extend_from_slice(&0x0001_0000u32.to_be_bytes());
        }
        let mut hdlr = vec![0u8; 8];
        hdlr.extend_from_slice(handler);
        hdlr.extend_from_slice(&[0u8; 12]);
        let mdia = [atom(b"mdhd", &header(44_100)), atom(b"hdlr", &hdlr)].concat();
        let trak = [atom(b"edts", &atom(b"elst", &elst)), atom(b"mdia", &mdia)].concat();
        let moov = [atom(b"mvhd", &header(1000)), atom(b"trak", &trak)].concat();
        [atom(b"ftyp", b"M4A \0\0\0\0"), atom(b"moov", &moov)].concat()
    }

    #[test]
    fn an_encoders_priming_is_skipped_and_its_padding_cut() {
        // 2112 priming frames (Apple's AAC), 1.5 s presented on a millisecond clock.
        let span = presented_span(&file(b"soun", &[(1500, 2112)]), 44_100).unwrap();
        assert_eq!(
            span,
            PresentedSpan {
                lead_in: 0,
                skip: 2112,
                keep: Some(66_150)
            }
        );
        // At another output rate the media's ticks are scaled.
        assert_eq!(
            presented_span(&file(b"soun", &[(1500, 2112)]), 22_050)
                .unwrap()
                .skip,
            1056
        );
    }

    #[test]
    fn an_empty_edit_is_a_delay() {
        let span = presented_span(&file(b"soun", &[(250, -1), (1000, 1024)]), 44_100).unwrap();
        assert_eq!(span.lead_in, 11_025);
        assert_eq!((span.skip, span.keep), (1024, Some(44_100)));
    }

    #[test]
    fn files_and_lists_past_what_this_reads_are_left_alone() {
        assert_eq!(
            presented_span(&file(b"vide", &[(1500, 2112)]), 44_100),
            None
        );
        assert_eq!(
            presented_span(&file(b"soun", &[(500, 0), (500, 9000)]), 44_100),
            None
        );
        assert_eq!(presented_span(b"RIFF\0\0\0\0WAVEfmt ", 44_100), None);
        // Cut anywhere, a file reads as no span or a span; it never panics.
        let whole = file(b"soun", &[(1500, 2112)]);
        for end in 0..whole.len() {
            let _ = presented_span(&whole[..end], 44_100);
        }
        // A count larger than the box reads no entries past its end.
        let mut lying = whole.clone();
        let at = lying.windows(4).position(|w| w == b"elst").unwrap() + 8;
        lying[at..at + 4].copy_from_slice(&u32::MAX.to_be_bytes());
        assert!(presented_span(&lying, 44_100).is_some());
    }
}
