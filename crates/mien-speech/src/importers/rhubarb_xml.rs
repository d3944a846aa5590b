//! Rhubarb Lip Sync's XML output: `<rhubarbResult>` with `<metadata><duration>` and
//! `<mouthCues>` of `<mouthCue start end>SHAPE</mouthCue>`; `<soundFile>` is ignored.

use mien_core::quote_token;

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint};
use crate::nesting::check_xml;
use crate::quoted::{tidy, without_position};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// The first child element of `parent` named `name`.
fn child<'a, 'input>(
    parent: roxmltree::Node<'a, 'input>,
    name: &str,
) -> Option<roxmltree::Node<'a, 'input>> {
    parent
        .children()
        .find(|n| n.is_element() && n.tag_name().name() == name)
}

/// Reads Rhubarb's XML.
pub(crate) fn parse(bytes: &[u8]) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    check_xml(&text)?;
    let document = roxmltree::Document::parse(&text).map_err(|err| {
        let pos = err.pos();
        let message = err.to_string();
        ParseError::syntax(
            Location::at(pos.row as usize, pos.col as usize),
            format!("not well-formed XML: {}", tidy(without_position(&message))),
        )
    })?;
    let at = |node: roxmltree::Node| {
        let pos = document.text_pos_at(node.range().start);
        Location::at(pos.row as usize, pos.col as usize)
    };
    let root = document.root_element();
    if root.tag_name().name() != "rhubarbResult" {
        return Err(ParseError::syntax(
            at(root),
            format!(
                "the root element is <{}>, expected <rhubarbResult>",
                quote_token(root.tag_name().name())
            ),
        ));
    }
    let number = |node: roxmltree::Node, value: &str, what: &str| {
        let trimmed = value.trim();
        trimmed
            .parse::<f64>()
            .ok()
            .filter(|v| {
                v.is_finite()
                    && trimmed
                        .bytes()
                        .all(|b| b.is_ascii_digit() || b"+-.eE".contains(&b))
            })
            .ok_or_else(|| {
                ParseError::syntax(
                    at(node),
                    format!(
                        "`{}` is not a time in seconds ({what})",
                        quote_token(trimmed)
                    ),
                )
            })
            .and_then(|t| check_time(t, Some(at(node)), &format!("the {what}")))
    };
    let clip_end_s = match child(root, "metadata").and_then(|m| child(m, "duration")) {
        Some(node) => Some(number(node, node.text().unwrap_or(""), "<duration>")?),
        None => None,
    };
    let cues = child(root, "mouthCues")
        .ok_or_else(|| ParseError::syntax(at(root), "no <mouthCues> element in <rhubarbResult>"))?;
    let mut segments = Vec::new();
    for node in cues.children().filter(|n| n.is_element()) {
        if node.tag_name().name() != "mouthCue" {
            return Err(ParseError::syntax(
                at(node),
                format!(
                    "<{}> inside <mouthCues>, expected <mouthCue>",
                    quote_token(node.tag_name().name())
                ),
            ));
        }
        let attribute = |name: &str| {
            node.attribute(name).ok_or_else(|| {
                ParseError::syntax(at(node), format!("<mouthCue> has no `{name}` attribute"))
            })
        };
        check_count(segments.len() + 1, Some(at(node)), "mouth cues")?;
        let start = number(node, attribute("start")?, "start")?;
        let end = number(node, attribute("end")?, "end")?;
        let location = at(node);
        segments.push(Segment {
            start_s: start,
            end_s: end,
            symbol: node.text().unwrap_or("").to_owned(),
            origin: CueOrigin {
                line: location.line,
                entry: "mouth cue",
                tier: None,
                index: segments.len() + 1,
            },
            column: location.column,
        });
    }
    Ok(Parsed {
        segments,
        clip_end_s,
        set: SetHint::Fixed(SymbolSet::Rhubarb),
        notes: Vec::new(),
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HI: &str = r#"<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>C:\Users\player\Desktop\av\hi\hi.wav</soundFile>
    <duration>0.47</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.05">X</mouthCue>
    <mouthCue start="0.05" end="0.27">D</mouthCue>
    <mouthCue start="0.27" end="0.31">C</mouthCue>
    <mouthCue start="0.31" end="0.43">B</mouthCue>
    <mouthCue start="0.43" end="0.47">X</mouthCue>
  </mouthCues>
</rhubarbResult>
"#;

    #[test]
    fn reads_the_documented_example() {
        let parsed = parse(HI.as_bytes()).unwrap();
        assert_eq!(parsed.segments.len(), 5);
        assert_eq!(parsed.segments[1].symbol, "D");
        assert_eq!(parsed.segments[1].origin.line, 9);
        assert_eq!(parsed.clip_end_s, Some(0.47));
    }

    #[test]
    fn rejects_malformed() {
        let e = parse(HI.replace("end=\"0.27\"", "end=\"soon\"").as_bytes()).unwrap_err();
        assert_eq!(e.location, Some(Location::at(9, 5)));
        let e = parse(HI.replace("</mouthCues>", "").as_bytes()).unwrap_err();
        assert!(e.kind.to_string().contains("XML"));
        assert!(parse(b"<other/>").is_err());
        assert!(parse(HI.replace(" start=\"0.05\"", "").as_bytes()).is_err());
        assert!(parse(&HI.as_bytes()[..200]).is_err());
    }

    #[test]
    fn deep_nesting_is_a_clean_error() {
        for depth in [10_000, 20_000] {
            let deep = format!(
                "<rhubarbResult>{}{}</rhubarbResult>",
                "<a>".repeat(depth),
                "</a>".repeat(depth)
            );
            let e = parse(deep.as_bytes()).unwrap_err();
            assert_eq!(e.location, Some(Location::at(1, 16 + 3 * 63)));
            assert_eq!(
                e.kind.to_string(),
                "XML elements nested more than 64 levels deep, past the limit of 64"
            );
        }
    }

    #[test]
    fn times_past_a_day_and_hostile_names_are_refused_cleanly() {
        let e = parse(HI.replace("end=\"0.27\"", "end=\"1e9\"").as_bytes()).unwrap_err();
        assert_eq!(e.location, Some(Location::at(9, 5)));
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        let long = "x".repeat(500);
        let e = parse(
            HI.replace("end=\"0.27\"", &format!("end=\"{long}\""))
                .as_bytes(),
        )
        .unwrap_err();
        assert!(e.kind.to_string().len() < 80, "{}", e.kind);
        let e = parse(
            HI.replace("</mouthCues>", &format!("</m{long}>"))
                .as_bytes(),
        )
        .unwrap_err();
        assert!(!e.kind.to_string().contains(&long[..21]), "{}", e.kind);
        let e = parse(format!("<r{long}/>").as_bytes()).unwrap_err();
        assert!(e.kind.to_string().contains("…"), "{}", e.kind);
    }
}
