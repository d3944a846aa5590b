//! Papagayo `.pgo` projects (`lipsync version 1`): the sound path, the frame rate,
//! the length in frames, then voices → phrases → words → phonemes, each phoneme
//! `frame name` (frames count from 0). A phoneme lasts until the next one in its word
//! or until the word's last frame; time between words is silence.

use mien_core::quote_token;

use crate::bounds::{check_count, check_fps, check_frame};
use crate::cue::{CueOrigin, Segment};
use crate::error::{ImportErrorKind, Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Sets a Papagayo project may use.
const SETS: &[SymbolSet] = &[
    SymbolSet::PrestonBlair,
    SymbolSet::Arpabet,
    SymbolSet::Rhubarb,
];

/// A line cursor with 1-based line numbers.
struct Lines<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    last: usize,
}

impl<'a> Lines<'a> {
    fn next(&mut self, what: &str) -> ParseResult<(&'a str, usize)> {
        match self.lines.next() {
            Some((i, line)) => {
                self.last = i + 1;
                Ok((line.trim(), i + 1))
            }
            None => Err(ParseError::syntax(
                Location::line(self.last + 1),
                format!("the file ends early (truncated?) where {what} was expected"),
            )),
        }
    }

    fn int(&mut self, what: &str) -> ParseResult<(i64, usize)> {
        let (line, number) = self.next(what)?;
        let value = line.parse::<i64>().map_err(|_| {
            ParseError::syntax(
                Location::at(number, 1),
                format!("`{}` is not a whole number ({what})", quote_token(line)),
            )
        })?;
        Ok((value, number))
    }
}

fn whole(field: &str, number: usize, column: usize, what: &str) -> ParseResult<i64> {
    field.parse::<i64>().map_err(|_| {
        ParseError::syntax(
            Location::at(number, column),
            format!("`{}` is not a whole number ({what})", quote_token(field)),
        )
    })
}

/// Reads a `.pgo` project's voice `voice` (default: the first), at `fps` if given
/// (else the project's own rate).
pub(crate) fn parse(bytes: &[u8], voice: Option<&str>, fps: Option<f64>) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let mut lines = Lines {
        lines: text.lines().enumerate(),
        last: 0,
    };
    let (header, _) = lines.next("the header `lipsync version 1`")?;
    if header != "lipsync version 1" {
        return Err(ParseError::syntax(
            Location::line(1),
            format!(
                "the header is `{}`, expected `lipsync version 1`",
                quote_token(header)
            ),
        ));
    }
    lines.next("the sound file's path")?;
    let (file_fps, fps_line) = lines.int("the frame rate")?;
    let file_fps = check_fps(
        file_fps as f64,
        Some(Location::at(fps_line, 1)),
        "the project's frame rate",
    )?;
    let fps = match fps {
        Some(fps) => check_fps(fps, None, "the frame rate given for the project")?,
        None => file_fps,
    };
    let (length, length_line) = lines.int("the length in frames")?;
    if length < 0 {
        return Err(ParseError::timing(
            Some(Location::at(length_line, 1)),
            format!("the length {length} frames is negative"),
        ));
    }
    check_frame(
        length as f64,
        fps,
        Some(Location::at(length_line, 1)),
        "the project's length",
    )?;
    let (voices, _) = lines.int("the number of voices")?;
    let mut chosen: Option<Vec<Segment>> = None;
    let mut names = Vec::new();
    let mut last_frame = length;
    for _ in 0..voices.max(0) {
        let (name, _) = lines.next("a voice's name")?;
        let name = name.to_owned();
        lines.next("a voice's text")?;
        let (phrases, _) = lines.int("the number of phrases")?;
        let mut segments = Vec::new();
        for _ in 0..phrases.max(0) {
            lines.next("a phrase's text")?;
            lines.int("a phrase's first frame")?;
            lines.int("a phrase's last frame")?;
            let (words, _) = lines.int("the number of words")?;
            for _ in 0..words.max(0) {
                let (line, number) = lines.next("a word line `text start end phonemes`")?;
                let fields: Vec<&str> = line.split_whitespace().take(5).collect();
                let [word, start, end, count] = fields.as_slice() else {
                    return Err(ParseError::syntax(
                        Location::at(number, 1),
                        format!(
                            "expected a word line `text start end phonemes`, found {} field(s)",
                            if fields.len() > 4 {
                                "more than 4".to_owned()
                            } else {
                                fields.len().to_string()
                            }
                        ),
                    ));
                };
                let word = quote_token(word);
                let start = whole(start, number, 1, "the word's first frame")?;
                let end = whole(end, number, 1, "the word's last frame")?;
                let count = whole(count, number, 1, "the word's number of phonemes")?;
                for (frame, what) in [(start, "first"), (end, "last")] {
                    check_frame(
                        frame as f64 + 1.0,
                        fps,
                        Some(Location::line(number)),
                        &format!("the {what} frame of word `{word}`"),
                    )?;
                }
                if end < start {
                    return Err(ParseError::timing(
                        Some(Location::line(number)),
                        format!(
                            "word `{word}` ends (frame {end}) before it starts (frame {start})"
                        ),
                    ));
                }
                last_frame = last_frame.max(end + 1);
                let mut phonemes = Vec::new();
                for _ in 0..count.max(0) {
                    let (line, number) = lines.next("a phoneme line `frame phoneme`")?;
                    let mut fields = line.split_whitespace();
                    let (Some(frame), Some(phoneme), None) =
                        (fields.next(), fields.next(), fields.next())
                    else {
                        return Err(ParseError::syntax(
                            Location::at(number, 1),
                            "expected a phoneme line `frame phoneme` (a frame number and a phoneme)",
                        ));
                    };
                    let frame = whole(frame, number, 1, "the phoneme's frame")?;
                    if frame < start || frame > end {
                        return Err(ParseError::timing(
                            Some(Location::line(number)),
                            format!(
                                "phoneme `{}` at frame {frame} is outside its word `{word}` (frames {start}–{end})",
                                quote_token(phoneme)
                            ),
                        ));
                    }
                    check_count(
                        segments.len() + phonemes.len() + 1,
                        Some(Location::line(number)),
                        "phonemes in one voice",
                    )?;
                    phonemes.push((frame, phoneme.to_string(), number));
                }
                for (i, (frame, phoneme, number)) in phonemes.iter().enumerate() {
                    let until = phonemes.get(i + 1).map_or(end + 1, |next| next.0);
                    segments.push(Segment {
                        start_s: *frame as f64 / fps,
                        end_s: until as f64 / fps,
                        symbol: phoneme.clone(),
                        origin: CueOrigin {
                            line: *number,
                            entry: "phoneme",
                            tier: Some(name.clone()),
                            index: segments.len() + 1,
                        },
                        column: Some(1),
                    });
                }
            }
        }
        let wanted = voice.is_none_or(|v| v == name);
        if wanted && chosen.is_none() {
            chosen = Some(segments);
        }
        names.push(name);
    }
    let mut notes = Vec::new();
    let segments = match (chosen, voice) {
        (Some(segments), _) => segments,
        (None, Some(voice)) => {
            return Err(ParseError::whole(ImportErrorKind::MissingTier(format!(
                "no voice named `{}` (voices: {})",
                quote_token(voice),
                names
                    .iter()
                    .map(|n| format!("`{}`", quote_token(n)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))));
        }
        (None, None) => {
            return Err(ParseError::whole(ImportErrorKind::MissingTier(
                "the project has no voices".into(),
            )));
        }
    };
    if voice.is_none() && names.len() > 1 {
        notes.push(format!(
            "reading the first of {} voices, `{}`; choose another with --tier",
            names.len(),
            quote_token(&names[0])
        ));
    }
    Ok(Parsed {
        segments,
        clip_end_s: Some(last_frame as f64 / fps),
        set: SetHint::Detect(SETS),
        notes,
        frame_rate: Some(fps),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const PROJECT: &str = "lipsync version 1\nhello.wav\n24\n48\n2\n\tVoice 1\n\thello|world\n\t2\n\t\thello\n\t\t2\n\t\t13\n\t\t1\n\t\t\thello 2 13 4\n\t\t\t\t2 etc\n\t\t\t\t5 E\n\t\t\t\t8 L\n\t\t\t\t11 O\n\t\tworld\n\t\t20\n\t\t30\n\t\t1\n\t\t\tworld 20 30 3\n\t\t\t\t20 WQ\n\t\t\t\t24 L\n\t\t\t\t28 etc\n\tVoice 2\n\thi\n\t1\n\t\thi\n\t\t0\n\t\t5\n\t\t1\n\t\t\thi 0 5 2\n\t\t\t\t0 etc\n\t\t\t\t3 AI\n";

    #[test]
    fn reads_phrases_of_the_first_voice() {
        let parsed = parse(PROJECT.as_bytes(), None, None).unwrap();
        let got: Vec<(f64, f64, &str)> = parsed
            .segments
            .iter()
            .map(|s| (s.start_s * 24.0, s.end_s * 24.0, s.symbol.as_str()))
            .collect();
        assert_eq!(
            got,
            [
                (2.0, 5.0, "etc"),
                (5.0, 8.0, "E"),
                (8.0, 11.0, "L"),
                (11.0, 14.0, "O"),
                (20.0, 24.0, "WQ"),
                (24.0, 28.0, "L"),
                (28.0, 31.0, "etc")
            ]
        );
        assert_eq!(parsed.clip_end_s, Some(2.0));
        assert!(parsed.notes[0].contains("Voice 1"));
        let second = parse(PROJECT.as_bytes(), Some("Voice 2"), Some(10.0)).unwrap();
        assert_eq!(second.segments[1].start_s, 0.3);
        assert!(parse(PROJECT.as_bytes(), Some("Voice 3"), None).is_err());
    }

    #[test]
    fn rejects_malformed() {
        assert!(parse(b"lipsync version 2\n", None, None).is_err());
        let e = parse(
            PROJECT.replace("\t\t\t\t5 E", "\t\t\t\tfive E").as_bytes(),
            None,
            None,
        )
        .unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(15));
        let truncated: Vec<&str> = PROJECT.lines().take(14).collect();
        let e = parse(truncated.join("\n").as_bytes(), None, None).unwrap_err();
        assert!(e.kind.to_string().contains("truncated"));
        let e = parse(
            PROJECT.replace("\t\t\t\t8 L", "\t\t\t\t40 L").as_bytes(),
            None,
            None,
        )
        .unwrap_err();
        assert!(e.kind.to_string().contains("outside"));
    }

    #[test]
    fn rates_and_frames_past_the_limits_are_refused() {
        let e = parse(
            PROJECT.replacen("\n24\n", "\n1000000\n", 1).as_bytes(),
            None,
            None,
        )
        .unwrap_err();
        assert_eq!(e.location, Some(Location::at(3, 1)));
        assert_eq!(
            e.kind.to_string(),
            "the project's frame rate 1000000 fps is past the limit of 1000 fps"
        );
        assert!(parse(PROJECT.as_bytes(), None, Some(1e6)).is_err());
        let e = parse(
            PROJECT
                .replacen("\n48\n", "\n9223372036854775807\n", 1)
                .as_bytes(),
            None,
            None,
        )
        .unwrap_err();
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        let e = parse(
            PROJECT
                .replace("world 20 30 3", "world 20 9223372036854775807 3")
                .as_bytes(),
            None,
            None,
        )
        .unwrap_err();
        assert_eq!(e.location, Some(Location::line(22)));
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
    }
}
