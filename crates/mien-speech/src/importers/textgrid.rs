//! Praat TextGrid in the long and short text formats, read as Praat reads them.
//!
//! Praat reads text files free-form: when it looks for a number, a string or an
//! enumerated value (`<exists>`), it skips whitespace-separated words that start
//! otherwise (the labels `xmin =`, `item [1]:` of the long format), treats a word
//! starting with `!` as a comment to the end of the line, and stops with an error
//! on a word that starts like a value of the wrong kind. So the long and the short
//! format are one grammar. Strings are in double quotes, a doubled quote being one
//! quote. The binary and the "chronological" formats are refused.

use mien_core::{escape_control, quote_token, seconds};

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{ImportErrorKind, Location, ParseError, ParseResult};
use crate::importers::{PHONEMIC, Parsed, SetHint};
use crate::text::{Fallback, decode};

/// How many tiers a message lists by name.
const TIERS_LISTED: usize = 10;

/// Tier names chosen as the phone tier, in order, compared without case.
const PHONE_TIER_NAMES: [&str; 4] = ["phones", "phone", "phonemes", "phn"];

/// A tier as read.
struct Tier {
    name: String,
    line: usize,
    intervals: Option<Vec<Interval>>,
}

/// An interval as read.
struct Interval {
    xmin: f64,
    xmax: f64,
    text: String,
    location: Location,
}

/// A character cursor that counts lines and columns; NUL ends the text, as in Praat.
struct Reader<'a> {
    chars: std::str::Chars<'a>,
    line: usize,
    column: usize,
    /// Whether the last character read was a carriage return (for CR LF).
    after_cr: bool,
}

/// The kinds of value Praat looks for.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Number,
    String,
    Enum,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Number => "a number",
            Kind::String => "a string",
            Kind::Enum => "an enumerated value such as <exists>",
        }
    }

    fn of(c: char) -> Option<Kind> {
        match c {
            '-' | '+' | '0'..='9' => Some(Kind::Number),
            '"' => Some(Kind::String),
            '<' => Some(Kind::Enum),
            _ => None,
        }
    }
}

fn is_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\n' | '\r')
}

impl<'a> Reader<'a> {
    fn new(text: &'a str) -> Reader<'a> {
        Reader {
            chars: text.chars(),
            line: 1,
            column: 0,
            after_cr: false,
        }
    }

    /// The next character, or `None` at the end (or at a NUL).
    fn next(&mut self) -> Option<char> {
        let c = self.chars.next().filter(|&c| c != '\0')?;
        match c {
            '\n' if self.after_cr => {}
            '\n' | '\r' => {
                self.line += 1;
                self.column = 0;
            }
            _ => self.column += 1,
        }
        self.after_cr = c == '\r';
        Some(c)
    }

    /// The location of the character last read.
    fn here(&self) -> Location {
        Location::at(self.line, self.column.max(1))
    }

    /// Skips to the first character of a value of `kind`, returning it and its location.
    fn seek(&mut self, kind: Kind, what: &str) -> ParseResult<(char, Location)> {
        loop {
            let Some(c) = self.next() else {
                return Err(ParseError::syntax(
                    self.here(),
                    format!(
                        "the text ends early (truncated?) while looking for {} ({what})",
                        kind.name()
                    ),
                ));
            };
            if is_space(c) {
                continue;
            }
            if c == '!' {
                while let Some(c) = self.next() {
                    if c == '\n' || c == '\r' {
                        break;
                    }
                }
                continue;
            }
            match Kind::of(c) {
                Some(found) if found == kind => return Ok((c, self.here())),
                Some(found) => {
                    return Err(ParseError::syntax(
                        self.here(),
                        format!(
                            "found {} where {} was expected ({what})",
                            found.name(),
                            kind.name()
                        ),
                    ));
                }
                None => {
                    while let Some(c) = self.next() {
                        if is_space(c) {
                            break;
                        }
                    }
                }
            }
        }
    }

    /// Reads the rest of a whitespace-delimited word that starts with `first`.
    fn word(&mut self, first: char, what: &str, location: Location) -> ParseResult<String> {
        let mut word = String::from(first);
        while let Some(c) = self.next() {
            if is_space(c) {
                break;
            }
            word.push(c);
            if word.len() > 40 {
                return Err(ParseError::syntax(
                    location,
                    format!(
                        "found long text `{}` while looking for a number ({what})",
                        quote_token(&word)
                    ),
                ));
            }
        }
        if !word.is_ascii() {
            return Err(ParseError::syntax(
                location,
                format!(
                    "found strange text `{}` while looking for a number ({what})",
                    quote_token(&word)
                ),
            ));
        }
        Ok(word)
    }

    /// Reads a real number (Praat also reads `1/3` and `50%`).
    fn real(&mut self, what: &str) -> ParseResult<(f64, Location)> {
        loop {
            let (first, location) = self.seek(Kind::Number, what)?;
            let word = self.word(first, what, location)?;
            if word == "+" {
                continue;
            }
            let value = parse_real(&word).ok_or_else(|| {
                ParseError::syntax(
                    location,
                    format!("`{}` is not a number ({what})", quote_token(&word)),
                )
            })?;
            return Ok((value, location));
        }
    }

    /// Reads a non-negative integer.
    fn count(&mut self, what: &str) -> ParseResult<(usize, Location)> {
        let (first, location) = self.seek(Kind::Number, what)?;
        let word = self.word(first, what, location)?;
        let digits = word.strip_prefix('+').unwrap_or(&word);
        if word.starts_with('-') {
            return Err(ParseError::syntax(
                location,
                format!(
                    "`{}` is negative; expected a count ({what})",
                    quote_token(&word)
                ),
            ));
        }
        let value = digits.parse::<u32>().map_err(|_| {
            ParseError::syntax(
                location,
                format!("`{}` is not a whole number ({what})", quote_token(&word)),
            )
        })?;
        Ok((value as usize, location))
    }

    /// Reads a string in double quotes; `""` inside is one quote.
    fn string(&mut self, what: &str) -> ParseResult<(String, Location)> {
        let (_, location) = self.seek(Kind::String, what)?;
        let mut text = String::new();
        loop {
            let Some(c) = self.next() else {
                return Err(ParseError::syntax(
                    location,
                    format!("unterminated string ({what}): the text ends before its closing quote"),
                ));
            };
            if c == '"' {
                match self.next() {
                    None => break,
                    Some('"') => {}
                    Some(next) if is_space(next) => break,
                    Some(next) => {
                        return Err(ParseError::syntax(
                            self.here(),
                            format!(
                                "character `{}` follows a closing quote ({what}): end of string or undoubled quote?",
                                escape_control(next.encode_utf8(&mut [0; 4]))
                            ),
                        ));
                    }
                }
            }
            text.push(c);
        }
        Ok((text, location))
    }

    /// Reads an enumerated value such as `<exists>`.
    fn enumerated(&mut self, what: &str) -> ParseResult<(String, Location)> {
        let (_, location) = self.seek(Kind::Enum, what)?;
        let mut text = String::new();
        loop {
            match self.next() {
                None => {
                    return Err(ParseError::syntax(
                        location,
                        format!("the text ends inside an enumerated value ({what})"),
                    ));
                }
                Some('>') => break,
                Some(c) if is_space(c) => {
                    return Err(ParseError::syntax(
                        location,
                        format!("no matching `>` in an enumerated value ({what})"),
                    ));
                }
                Some(c) => text.push(c),
            }
            if text.len() > 40 {
                return Err(ParseError::syntax(
                    location,
                    format!("strange text in an enumerated value ({what})"),
                ));
            }
        }
        Ok((text, location))
    }
}

/// A number as Praat writes and reads it: a decimal with optional exponent, a
/// fraction `a/b`, or a percentage `n%`.
fn parse_real(word: &str) -> Option<f64> {
    if let Some((numerator, denominator)) = word.split_once('/') {
        let value = parse_decimal(numerator)? / parse_decimal(denominator)?;
        return value.is_finite().then_some(value);
    }
    if let Some(percent) = word.strip_suffix('%') {
        return parse_decimal(percent).map(|v| v / 100.0);
    }
    parse_decimal(word)
}

fn parse_decimal(word: &str) -> Option<f64> {
    let unsigned = word.strip_prefix(['+', '-']).unwrap_or(word);
    let (mantissa, exponent) = match unsigned.find(['e', 'E']) {
        Some(i) => (&unsigned[..i], Some(&unsigned[i + 1..])),
        None => (unsigned, None),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    let mantissa_ok = digits(int) && digits(frac) && !(int.is_empty() && frac.is_empty());
    let exponent_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['+', '-']).unwrap_or(e);
        !e.is_empty() && digits(e)
    });
    if !(mantissa_ok && exponent_ok) {
        return None;
    }
    word.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Reads a TextGrid and takes its phone tier (or the tier named `tier`).
pub(crate) fn parse(bytes: &[u8], tier: Option<&str>) -> ParseResult<Parsed> {
    let (tiers, xmax) = read_tiers(bytes)?;
    choose(tiers, tier, xmax)
}

/// Tier names read as the word tier, compared without case.
const WORD_TIER_NAMES: [&str; 2] = ["words", "word"];

/// The words of a TextGrid's word tier (an interval tier named `words` or `word`),
/// in time order, without the empty intervals; `None` when it has no word tier.
pub(crate) fn words(bytes: &[u8]) -> ParseResult<Option<Vec<crate::Word>>> {
    let (tiers, _) = read_tiers(bytes)?;
    let tier = WORD_TIER_NAMES.iter().find_map(|wanted| {
        tiers
            .iter()
            .find(|t| t.intervals.is_some() && t.name.eq_ignore_ascii_case(wanted))
    });
    Ok(tier.map(|t| {
        t.intervals
            .iter()
            .flatten()
            .filter(|i| !i.text.trim().is_empty())
            .map(|i| crate::Word {
                start_s: i.xmin,
                end_s: i.xmax,
                text: i.text.trim().to_owned(),
            })
            .collect()
    }))
}

/// Reads every tier of a TextGrid, and its xmax.
fn read_tiers(bytes: &[u8]) -> ParseResult<(Vec<Tier>, f64)> {
    if bytes.starts_with(b"ooBinaryFile") {
        return Err(ParseError::whole(ImportErrorKind::Refused(
            "this is a TextGrid in Praat's binary format, which mien does not read; save it from Praat as a text file (Save as text file…)".into(),
        )));
    }
    let text = decode(bytes, Fallback::Latin1)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let first_line = text.lines().next().unwrap_or("");
    if first_line.contains("Praat chronological TextGrid text file") {
        return Err(ParseError::whole(ImportErrorKind::Refused(
            "this is a TextGrid in Praat's chronological text format, which mien does not read; save it from Praat as a text file (Save as text file…)".into(),
        )));
    }
    if !first_line.contains("ooTextFile") {
        return Err(ParseError::syntax(
            Location::line(1),
            "not a Praat text file: the first line should be `File type = \"ooTextFile\"`",
        ));
    }
    let body_start = text.find(['\n', '\r']).map_or(text.len(), |i| i);
    let mut reader = Reader::new(&text[body_start..]);
    let (class, location) = reader.string("the object class")?;
    if class.split_whitespace().next() != Some("TextGrid") {
        return Err(ParseError::syntax(
            location,
            format!(
                "the object class is `{}`, expected `TextGrid`",
                quote_token(&class)
            ),
        ));
    }
    let (xmin, xmin_at) = reader.real("the TextGrid's xmin")?;
    let (xmax, xmax_at) = reader.real("the TextGrid's xmax")?;
    check_time(xmin, Some(xmin_at), "the TextGrid's xmin")?;
    check_time(xmax, Some(xmax_at), "the TextGrid's xmax")?;
    if xmin < 0.0 {
        return Err(ParseError::timing(
            Some(xmin_at),
            format!("the TextGrid starts at a negative time ({})", seconds(xmin)),
        ));
    }
    if xmax < xmin {
        return Err(ParseError::timing(
            Some(xmax_at),
            format!(
                "the TextGrid ends ({}) before it starts ({})",
                seconds(xmax),
                seconds(xmin)
            ),
        ));
    }
    let (exists, exists_at) = reader.enumerated("whether the TextGrid has tiers")?;
    let tier_count = match exists.as_str() {
        "exists" => reader.count("the number of tiers")?.0,
        "absent" => 0,
        other => {
            return Err(ParseError::syntax(
                exists_at,
                format!("`<{}>` is not `<exists>` or `<absent>`", quote_token(other)),
            ));
        }
    };
    let mut tiers = Vec::new();
    for t in 1..=tier_count {
        tiers.push(read_tier(&mut reader, t)?);
    }
    Ok((tiers, xmax))
}

fn read_tier(reader: &mut Reader<'_>, t: usize) -> ParseResult<Tier> {
    let (class, class_at) = reader.string(&format!("the class of tier {t}"))?;
    let (name, _) = reader.string(&format!("the name of tier {t}"))?;
    let shown = quote_token(&name);
    let (tier_min, tier_min_at) = reader.real(&format!("the xmin of tier `{shown}`"))?;
    let (tier_max, tier_max_at) = reader.real(&format!("the xmax of tier `{shown}`"))?;
    check_time(
        tier_min,
        Some(tier_min_at),
        &format!("the xmin of tier `{shown}`"),
    )?;
    check_time(
        tier_max,
        Some(tier_max_at),
        &format!("the xmax of tier `{shown}`"),
    )?;
    if tier_max < tier_min {
        return Err(ParseError::timing(
            Some(tier_max_at),
            format!(
                "tier `{shown}` ends ({}) before it starts ({})",
                seconds(tier_max),
                seconds(tier_min)
            ),
        ));
    }
    match class.as_str() {
        "IntervalTier" => {
            let (count, count_at) =
                reader.count(&format!("the number of intervals of tier `{shown}`"))?;
            check_count(
                count,
                Some(count_at),
                &format!("intervals in tier `{shown}`"),
            )?;
            let mut intervals = Vec::with_capacity(count.min(1 << 16));
            for i in 1..=count {
                let what = |field: &str| format!("the {field} of interval {i} of tier `{shown}`");
                let (xmin, location) = reader.real(&what("xmin"))?;
                let (xmax, xmax_at) = reader.real(&what("xmax"))?;
                check_time(xmin, Some(location), &what("xmin"))?;
                check_time(xmax, Some(xmax_at), &what("xmax"))?;
                let (text, _) = reader.string(&what("text"))?;
                intervals.push(Interval {
                    xmin,
                    xmax,
                    text,
                    location,
                });
            }
            Ok(Tier {
                name,
                line: class_at.line,
                intervals: Some(intervals),
            })
        }
        "TextTier" => {
            let (count, count_at) =
                reader.count(&format!("the number of points of tier `{shown}`"))?;
            check_count(count, Some(count_at), &format!("points in tier `{shown}`"))?;
            for i in 1..=count {
                reader.real(&format!("the time of point {i} of tier `{shown}`"))?;
                reader.string(&format!("the mark of point {i} of tier `{shown}`"))?;
            }
            Ok(Tier {
                name,
                line: class_at.line,
                intervals: None,
            })
        }
        other => Err(ParseError::syntax(
            class_at,
            format!(
                "tier {t} has class `{}`, expected `IntervalTier` or `TextTier`",
                quote_token(other)
            ),
        )),
    }
}

fn choose(tiers: Vec<Tier>, wanted: Option<&str>, xmax: f64) -> ParseResult<Parsed> {
    let names = || {
        let mut list: Vec<String> = tiers
            .iter()
            .take(TIERS_LISTED)
            .map(|t| {
                format!(
                    "`{}`{}",
                    quote_token(&t.name),
                    if t.intervals.is_some() {
                        ""
                    } else {
                        " (point tier)"
                    }
                )
            })
            .collect();
        if tiers.len() > TIERS_LISTED {
            list.push(format!("and {} more", tiers.len() - TIERS_LISTED));
        }
        if list.is_empty() {
            "none".to_owned()
        } else {
            list.join(", ")
        }
    };
    let missing = |message: String| ParseError::whole(ImportErrorKind::MissingTier(message));
    let mut notes = Vec::new();
    let index = match wanted {
        Some(name) => {
            let i = tiers.iter().position(|t| t.name == name).ok_or_else(|| {
                missing(format!(
                    "no tier named `{}` (tiers: {})",
                    quote_token(name),
                    names()
                ))
            })?;
            if tiers[i].intervals.is_none() {
                return Err(missing(format!(
                    "tier `{}` is a point tier; phones need an interval tier",
                    quote_token(name)
                )));
            }
            i
        }
        None => {
            let by_name = PHONE_TIER_NAMES.iter().find_map(|wanted| {
                tiers
                    .iter()
                    .position(|t| t.intervals.is_some() && t.name.eq_ignore_ascii_case(wanted))
            });
            let interval_tiers: Vec<usize> = (0..tiers.len())
                .filter(|&i| tiers[i].intervals.is_some())
                .collect();
            match (by_name, interval_tiers.as_slice()) {
                (Some(i), _) => i,
                (None, [only]) => {
                    notes.push(format!(
                        "reading the only interval tier, `{}`",
                        quote_token(&tiers[*only].name)
                    ));
                    *only
                }
                (None, _) => {
                    return Err(missing(format!(
                        "no phone tier (named phones, phone, phonemes or phn); choose one with --tier (tiers: {})",
                        names()
                    )));
                }
            }
        }
    };
    let tier = tiers
        .into_iter()
        .nth(index)
        .ok_or_else(|| missing("no such tier".into()))?;
    let name = tier.name;
    let _ = tier.line;
    let segments = tier
        .intervals
        .unwrap_or_default()
        .into_iter()
        .enumerate()
        .map(|(i, interval)| Segment {
            start_s: interval.xmin,
            end_s: interval.xmax,
            symbol: interval.text,
            origin: CueOrigin {
                line: interval.location.line,
                entry: "interval",
                tier: Some(name.clone()),
                index: i + 1,
            },
            column: interval.location.column,
        })
        .collect();
    Ok(Parsed {
        segments,
        clip_end_s: Some(xmax),
        set: SetHint::Detect(PHONEMIC),
        notes,
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ImportErrorKind;

    pub(crate) const LONG: &str = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0 \nxmax = 1 \ntiers? <exists> \nsize = 2 \nitem []: \n    item [1]:\n        class = \"IntervalTier\" \n        name = \"words\" \n        xmin = 0 \n        xmax = 1 \n        intervals: size = 1 \n        intervals [1]:\n            xmin = 0 \n            xmax = 1 \n            text = \"say \"\"hi\"\"\" \n    item [2]:\n        class = \"IntervalTier\" \n        name = \"phones\" \n        xmin = 0 \n        xmax = 1 \n        intervals: size = 3 \n        intervals [1]:\n            xmin = 0 \n            xmax = 0.25 \n            text = \"\" \n        intervals [2]:\n            xmin = 0.25 \n            xmax = 0.5 \n            text = \"HH\" \n        intervals [3]:\n            xmin = 0.5 \n            xmax = 1 \n            text = \"AY1\" \n";

    const SHORT: &str = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n2\n\"IntervalTier\"\n\"words\"\n0\n1\n1\n0\n1\n\"say \"\"hi\"\"\"\n\"IntervalTier\"\n\"phones\"\n0\n1\n3\n0\n0.25\n\"\"\n0.25\n0.5\n\"HH\"\n0.5\n1\n\"AY1\"\n";

    fn symbols(parsed: &Parsed) -> Vec<(f64, f64, &str)> {
        parsed
            .segments
            .iter()
            .map(|s| (s.start_s, s.end_s, s.symbol.as_str()))
            .collect()
    }

    #[test]
    fn the_word_tier_lists_its_words() {
        let words = words(LONG.as_bytes()).unwrap().unwrap();
        assert_eq!(words.len(), 1);
        assert_eq!((words[0].start_s, words[0].end_s), (0.0, 1.0));
        assert_eq!(words[0].text, "say \"hi\"");
        let no_words = LONG.replace("\"words\"", "\"ortho\"");
        assert_eq!(super::words(no_words.as_bytes()).unwrap(), None);
    }

    #[test]
    fn long_and_short_formats_read_the_same() {
        let long = parse(LONG.as_bytes(), None).unwrap();
        let short = parse(SHORT.as_bytes(), None).unwrap();
        assert_eq!(
            symbols(&long),
            [(0.0, 0.25, ""), (0.25, 0.5, "HH"), (0.5, 1.0, "AY1")]
        );
        assert_eq!(symbols(&long), symbols(&short));
        assert_eq!(long.clip_end_s, Some(1.0));
        assert_eq!(long.segments[1].origin.line, 30);
        let words = parse(LONG.as_bytes(), Some("words")).unwrap();
        assert_eq!(words.segments[0].symbol, "say \"hi\"");
    }

    #[test]
    fn reads_utf16_with_bom_both_orders() {
        let ipa = LONG.replace("AY1", "aɪ");
        for big_endian in [false, true] {
            let mut bytes = if big_endian {
                vec![0xFE, 0xFF]
            } else {
                vec![0xFF, 0xFE]
            };
            for unit in ipa.encode_utf16() {
                bytes.extend(if big_endian {
                    unit.to_be_bytes()
                } else {
                    unit.to_le_bytes()
                });
            }
            let parsed = parse(&bytes, None).unwrap();
            assert_eq!(parsed.segments[2].symbol, "aɪ");
        }
    }

    #[test]
    fn comments_fractions_and_point_tiers() {
        let text = "File type = \"ooTextFile short\"\n\"TextGrid\" ! a comment with \"quotes\" and 12\n0 1/2 <exists> 2\n\"TextTier\" \"marks\" 0 0.5 1 0.25 \"click\"\n\"IntervalTier\" \"seg\" 0 50% 1 0 0.5 \"a\"\n";
        let parsed = parse(text.as_bytes(), None).unwrap();
        assert_eq!(symbols(&parsed), [(0.0, 0.5, "a")]);
        assert_eq!(parsed.clip_end_s, Some(0.5));
        assert!(parsed.notes[0].contains("seg"));
    }

    fn error(text: &str) -> ParseError {
        match parse(text.as_bytes(), None) {
            Err(e) => e,
            Ok(_) => panic!("accepted: {text}"),
        }
    }

    #[test]
    fn rejects_what_praat_rejects_with_line_and_column() {
        let e = error(&LONG.replace(
            "xmin = 0.25 \n            xmax = 0.5",
            "xmin = \"0.25\" \n            xmax = 0.5",
        ));
        assert_eq!(e.location, Some(Location::at(30, 20)));
        assert!(
            e.kind
                .to_string()
                .contains("found a string where a number was expected"),
            "{:?}",
            e.kind
        );
        let e = error(&LONG.replace("text = \"HH\"", "text = 12"));
        assert!(
            e.kind.to_string().contains("found a number where a string"),
            "{:?}",
            e.kind
        );
        let e = error(&LONG[..LONG.len() - 40]);
        assert!(e.kind.to_string().contains("ends early"), "{:?}", e.kind);
        let e = error(&LONG.replace("\"AY1\" \n", "\"AY1 \n"));
        assert!(
            e.kind.to_string().contains("unterminated string"),
            "{:?}",
            e.kind
        );
        assert_eq!(e.location.map(|l| l.line), Some(36));
        let e = error(&LONG.replace("\"HH\"", "\"HH\"x"));
        assert!(
            e.kind.to_string().contains("undoubled quote"),
            "{:?}",
            e.kind
        );
        let e = error(&LONG.replace("xmax = 0.25", "xmax = 0.2.5"));
        assert!(e.kind.to_string().contains("not a number"), "{:?}", e.kind);
        let e = error(&LONG.replace("<exists>", "<maybe>"));
        assert!(e.kind.to_string().contains("<maybe>"), "{:?}", e.kind);
        let e = error(&LONG.replace("\"ooTextFile\"", "\"something\""));
        assert_eq!(e.location, Some(Location::line(1)));
        let e = error(&LONG.replace("\"TextGrid\"", "\"Sound\""));
        assert!(e.kind.to_string().contains("Sound"));
        let e = error(&LONG.replace(
            "\"IntervalTier\" \n        name = \"phones\"",
            "\"Tier\" \n        name = \"phones\"",
        ));
        assert!(e.kind.to_string().contains("IntervalTier"));
        let e = error(&LONG.replace("size = 3", "size = -3"));
        assert!(e.kind.to_string().contains("negative"));
    }

    #[test]
    fn refuses_binary_and_chronological_formats() {
        let e = error("ooBinaryFile\x08TextGrid\x00\x00");
        assert!(matches!(e.kind, ImportErrorKind::Refused(ref m) if m.contains("binary")));
        let e = error("\"Praat chronological TextGrid text file\"\n0 1 ! Time domain.\n");
        assert!(matches!(e.kind, ImportErrorKind::Refused(ref m) if m.contains("chronological")));
    }

    #[test]
    fn tier_choice() {
        let e = match parse(LONG.as_bytes(), Some("nope")) {
            Err(e) => e,
            Ok(_) => panic!(),
        };
        assert!(
            matches!(e.kind, ImportErrorKind::MissingTier(ref m) if m.contains("`words`") && m.contains("`phones`"))
        );
        let renamed = LONG.replace("\"phones\"", "\"segments\"");
        let e = error(&renamed);
        assert!(matches!(e.kind, ImportErrorKind::MissingTier(_)));
        let named = LONG.replace("\"phones\"", "\"PHONEMES\"");
        assert_eq!(parse(named.as_bytes(), None).unwrap().segments.len(), 3);
    }

    #[test]
    fn times_past_a_day_and_hostile_names() {
        let e = error(&LONG.replace("xmax = 1 \ntiers?", "xmax = 1e9 \ntiers?"));
        assert_eq!(e.location, Some(Location::at(5, 8)));
        assert_eq!(
            e.kind.to_string(),
            "the TextGrid's xmax is at 1000000000 s, past the limit of 24 hours (86400 s) for any time"
        );
        let e = error(&LONG.replace(
            "xmax = 0.5 \n            text = \"HH\"",
            "xmax = 99999999 \n            text = \"HH\"",
        ));
        assert!(matches!(e.kind, ImportErrorKind::Limit(_)), "{:?}", e.kind);
        assert!(
            e.kind
                .to_string()
                .starts_with("the xmax of interval 2 of tier `phones`"),
            "{}",
            e.kind
        );
        let e = error(&LONG.replace("intervals: size = 3", "intervals: size = 5000000000"));
        assert!(e.kind.to_string().contains("whole number"), "{}", e.kind);
        let e = error(&LONG.replace("intervals: size = 3", "intervals: size = 3000000"));
        assert!(
            e.kind.to_string().contains("more than 2000000 intervals"),
            "{}",
            e.kind
        );
        let hostile = format!("\u{1b}]0;{}", "y".repeat(300));
        let e = match parse(
            LONG.replace("\"phones\"", &format!("\"{hostile}\""))
                .as_bytes(),
            Some("x"),
        ) {
            Err(e) => e,
            Ok(_) => panic!("accepted"),
        };
        let message = e.kind.to_string();
        assert!(
            message.contains("`\\u{1b}]0;yyyyyyyyyyyyyyyy…`"),
            "{message}"
        );
        assert!(
            !message.contains('\u{1b}') && message.len() < 120,
            "{message}"
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(parse_real("1e-3"), Some(0.001));
        assert_eq!(parse_real("-.5"), Some(-0.5));
        assert_eq!(parse_real("1/4"), Some(0.25));
        assert_eq!(parse_real("1/0"), None);
        assert_eq!(parse_real("inf"), None);
        assert_eq!(parse_real("1e"), None);
        assert_eq!(parse_real("."), None);
    }
}
