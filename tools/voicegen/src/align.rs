//! Turns espeak-ng's event stream into phone and word intervals over the whole clip.

use crate::espeak::Event;

/// One labelled span `[start, end)` in samples; an empty label is silence.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Interval {
    /// First sample.
    pub start: usize,
    /// One past the last sample.
    pub end: usize,
    /// IPA phone or word text; empty for silence.
    pub text: String,
}

/// The phone and word tiers of a line, both covering `0..total` samples exactly.
#[derive(Debug, Clone)]
pub struct Alignment {
    /// Phones (IPA), with silences as empty intervals.
    pub phones: Vec<Interval>,
    /// Words, from their first phone's start to their last phone's end.
    pub words: Vec<Interval>,
}

/// Builds the tiers from `events` for a clip of `total` samples whose speech starts
/// `offset` samples in (leading silence added before espeak-ng's audio).
///
/// A phone runs from its event to the next phoneme event; espeak-ng's pause events
/// (empty names) become silence. A phone belongs to the word whose word event came
/// before it in the stream. Phone names pass through [`crate::ipa::clean`]. Neighbouring silences are merged and empty spans dropped.
pub fn align(
    events: &[Event],
    text: &str,
    offset: usize,
    total: usize,
) -> Result<Alignment, String> {
    // (start, ipa, word index) for each phoneme event.
    let mut marks: Vec<(usize, String, Option<usize>)> = Vec::new();
    let mut word_texts: Vec<String> = Vec::new();
    let mut current_word: Option<usize> = None;
    let chars: Vec<char> = text.chars().collect();
    for event in events {
        match event {
            Event::Word {
                text_position,
                length,
                ..
            } => {
                if *length == 0 || *text_position == 0 {
                    current_word = None;
                    continue;
                }
                let from = (*text_position - 1).min(chars.len());
                let to = (from + *length).min(chars.len());
                word_texts.push(chars[from..to].iter().collect());
                current_word = Some(word_texts.len() - 1);
            }
            Event::Phoneme { sample, ipa } => {
                let word = if ipa.is_empty() { None } else { current_word };
                let ipa = crate::ipa::clean(ipa)?;
                marks.push(((*sample + offset).min(total), ipa, word));
            }
        }
    }
    // Phones: from each mark to the next (the last to the end of the clip).
    let mut phones: Vec<Interval> = Vec::new();
    let mut words: Vec<Interval> = Vec::new();
    let push = |tier: &mut Vec<Interval>, start: usize, end: usize, text: &str| {
        if end <= start {
            return;
        }
        match tier.last_mut() {
            Some(last) if last.text.is_empty() && text.is_empty() => last.end = end,
            _ => tier.push(Interval {
                start,
                end,
                text: text.to_owned(),
            }),
        }
    };
    let first = marks.first().map_or(total, |m| m.0);
    push(&mut phones, 0, first, "");
    let mut word_spans: Vec<Option<(usize, usize)>> = vec![None; word_texts.len()];
    for (i, (start, ipa, word)) in marks.iter().enumerate() {
        let end = marks.get(i + 1).map_or(total, |m| m.0);
        push(&mut phones, *start, end, ipa);
        if let Some(w) = *word
            && end > *start
        {
            let span = word_spans[w].get_or_insert((*start, end));
            span.0 = span.0.min(*start);
            span.1 = span.1.max(end);
        }
    }
    // Words: their spans in order, silence between.
    let mut cursor = 0;
    for (w, span) in word_spans.iter().enumerate() {
        let Some((start, end)) = *span else { continue };
        let start = start.max(cursor);
        push(&mut words, cursor, start, "");
        push(&mut words, start, end, &word_texts[w]);
        cursor = cursor.max(end);
    }
    push(&mut words, cursor, total, "");
    Ok(Alignment { phones, words })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ph(sample: usize, ipa: &str) -> Event {
        Event::Phoneme {
            sample,
            ipa: ipa.into(),
        }
    }

    #[test]
    fn tiers_cover_the_clip_and_merge_silences() {
        let events = vec![
            Event::Word {
                sample: 0,
                text_position: 1,
                length: 2,
            },
            ph(10, "h"),
            ph(20, "a"),
            ph(30, ""),
            ph(40, ""),
            Event::Word {
                sample: 40,
                text_position: 4,
                length: 2,
            },
            ph(40, "m"),
            ph(50, "u"),
        ];
        let a = align(&events, "ha mu", 5, 70).unwrap();
        let phones: Vec<_> = a
            .phones
            .iter()
            .map(|i| (i.start, i.end, i.text.as_str()))
            .collect();
        assert_eq!(
            phones,
            vec![
                (0, 15, ""),
                (15, 25, "h"),
                (25, 35, "a"),
                (35, 45, ""),
                (45, 55, "m"),
                (55, 70, "u")
            ]
        );
        let words: Vec<_> = a
            .words
            .iter()
            .map(|i| (i.start, i.end, i.text.as_str()))
            .collect();
        assert_eq!(
            words,
            vec![(0, 15, ""), (15, 35, "ha"), (35, 45, ""), (45, 70, "mu")]
        );
    }
}
