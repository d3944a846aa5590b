//! The input formats, and telling them apart by a file's extension and content.

use std::fmt;
use std::str::FromStr;

/// A file format that [`crate::import`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InputFormat {
    /// A Praat TextGrid in the long or short text format (Montreal Forced Aligner, Praat).
    TextGrid,
    /// TIMIT `.phn` phone labels in sample offsets.
    Timit,
    /// Gentle's alignment JSON.
    Gentle,
    /// Rhubarb Lip Sync's TSV output.
    RhubarbTsv,
    /// Rhubarb Lip Sync's XML output.
    RhubarbXml,
    /// Rhubarb Lip Sync's JSON output.
    RhubarbJson,
    /// Amazon Polly speech marks (JSON lines).
    Polly,
    /// A Papagayo `.pgo` project (`lipsync version 1`).
    Papagayo,
    /// A Moho switch file (`MohoSwitch1`, `.dat`) from Papagayo or Rhubarb.
    Moho,
    /// mien's own cue-track JSON.
    Native,
}

impl InputFormat {
    /// Every format, in a fixed order.
    pub const ALL: [InputFormat; 10] = [
        InputFormat::TextGrid,
        InputFormat::Timit,
        InputFormat::Gentle,
        InputFormat::RhubarbTsv,
        InputFormat::RhubarbXml,
        InputFormat::RhubarbJson,
        InputFormat::Polly,
        InputFormat::Papagayo,
        InputFormat::Moho,
        InputFormat::Native,
    ];

    /// The format's name on the command line (`textgrid`, `rhubarb-tsv`, …).
    pub const fn name(self) -> &'static str {
        match self {
            InputFormat::TextGrid => "textgrid",
            InputFormat::Timit => "timit",
            InputFormat::Gentle => "gentle",
            InputFormat::RhubarbTsv => "rhubarb-tsv",
            InputFormat::RhubarbXml => "rhubarb-xml",
            InputFormat::RhubarbJson => "rhubarb-json",
            InputFormat::Polly => "polly",
            InputFormat::Papagayo => "papagayo",
            InputFormat::Moho => "moho",
            InputFormat::Native => "mien",
        }
    }

    /// The format of a file named `file_name` holding `bytes`, or `None` when neither
    /// tells. An extension that names a format decides; `.json` (and Polly's `.marks`)
    /// name the JSON family, within which the content decides; `.txt` and others are
    /// told by content alone.
    pub fn detect(file_name: &str, bytes: &[u8]) -> Option<InputFormat> {
        let extension = file_name
            .rsplit_once('.')
            .map(|(_, ext)| ext.to_ascii_lowercase())
            .unwrap_or_default();
        match extension.as_str() {
            "textgrid" => return Some(InputFormat::TextGrid),
            "phn" => return Some(InputFormat::Timit),
            "pgo" => return Some(InputFormat::Papagayo),
            "dat" => return Some(InputFormat::Moho),
            "xml" => return Some(InputFormat::RhubarbXml),
            "tsv" => return Some(InputFormat::RhubarbTsv),
            "json" | "marks" => return Some(InputFormat::sniff_json(&head_text(bytes))),
            _ => {}
        }
        InputFormat::sniff(bytes)
    }

    /// Which JSON format `text` (the start of a file) is; Gentle's when nothing tells,
    /// so that what is not JSON at all is reported by a JSON parser.
    fn sniff_json(text: &str) -> InputFormat {
        let text = text.trim_start_matches('\u{feff}').trim_start();
        let first_line = text.lines().next().unwrap_or("");
        if text.contains("\"mouthCues\"") {
            InputFormat::RhubarbJson
        } else if first_line.contains("\"type\"") && first_line.contains("\"time\"") {
            InputFormat::Polly
        } else if text.contains("\"cues\"") && text.contains("\"version\"") {
            InputFormat::Native
        } else {
            InputFormat::Gentle
        }
    }

    /// The format told from content alone.
    fn sniff(bytes: &[u8]) -> Option<InputFormat> {
        let head = &bytes[..bytes.len().min(SNIFFED_BYTES)];
        let text = head_text(bytes);
        let utf16 = head.starts_with(&[0xFF, 0xFE]) || head.starts_with(&[0xFE, 0xFF]);
        let text = text.trim_start_matches('\u{feff}').trim_start();
        if utf16
            || text.starts_with("File type = \"ooTextFile")
            || head.starts_with(b"ooBinaryFile")
            || text.starts_with("\"Praat chronological TextGrid")
        {
            return Some(InputFormat::TextGrid);
        }
        if text.starts_with("lipsync version") {
            return Some(InputFormat::Papagayo);
        }
        if text.starts_with("MohoSwitch1") {
            return Some(InputFormat::Moho);
        }
        if text.starts_with('<') {
            return Some(InputFormat::RhubarbXml);
        }
        if text.starts_with('{') {
            return Some(InputFormat::sniff_json(text));
        }
        let first = text.lines().find(|l| !l.trim().is_empty())?;
        let fields: Vec<&str> = first.split_whitespace().collect();
        match fields.as_slice() {
            [a, b, _] if a.parse::<u64>().is_ok() && b.parse::<u64>().is_ok() => {
                Some(InputFormat::Timit)
            }
            [a, _] if a.parse::<f64>().is_ok() => Some(InputFormat::RhubarbTsv),
            _ => None,
        }
    }
}

/// How many bytes from a file's start content sniffing looks at.
const SNIFFED_BYTES: usize = 4096;

/// The start of `bytes` as text, for sniffing (invalid UTF-8 replaced).
fn head_text(bytes: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(&bytes[..bytes.len().min(SNIFFED_BYTES)])
}

impl fmt::Display for InputFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the input formats.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown input format `{}` (expected one of: textgrid timit gentle rhubarb-tsv rhubarb-xml rhubarb-json polly papagayo moho mien)",
    mien_core::quote_token(&self.0)
)]
pub struct UnknownInputFormat(pub String);

impl FromStr for InputFormat {
    type Err = UnknownInputFormat;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        InputFormat::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| UnknownInputFormat(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects_by_extension_then_content() {
        let d = |name: &str, text: &str| InputFormat::detect(name, text.as_bytes());
        assert_eq!(d("a.TextGrid", ""), Some(InputFormat::TextGrid));
        assert_eq!(d("a.phn", ""), Some(InputFormat::Timit));
        assert_eq!(
            d("a.json", "{\"metadata\":{}, \"mouthCues\": []}"),
            Some(InputFormat::RhubarbJson)
        );
        assert_eq!(
            d("a.json", "{\"transcript\": \"x\", \"words\": []}"),
            Some(InputFormat::Gentle)
        );
        assert_eq!(
            d(
                "a.marks",
                "{\"time\":6,\"type\":\"viseme\",\"value\":\"p\"}\n"
            ),
            Some(InputFormat::Polly)
        );
        assert_eq!(
            d("a.json", "{\"version\": 1, \"set\": \"ipa\", \"cues\": []}"),
            Some(InputFormat::Native)
        );
        assert_eq!(d("a.txt", "0.00\tX\n"), Some(InputFormat::RhubarbTsv));
        assert_eq!(d("a", "0 3050 h#\n"), Some(InputFormat::Timit));
        assert_eq!(
            d("a", "File type = \"ooTextFile\"\n"),
            Some(InputFormat::TextGrid)
        );
        assert_eq!(d("a", "MohoSwitch1\n"), Some(InputFormat::Moho));
        assert_eq!(d("a", "lipsync version 1\n"), Some(InputFormat::Papagayo));
        assert_eq!(d("a", "hello"), None);
        // The extension names the JSON family: content never sends a `.json` file to
        // the XML, TextGrid or TSV parsers.
        assert_eq!(d("a.json", "<rhubarbResult/>"), Some(InputFormat::Gentle));
        assert_eq!(
            d("a.JSON", "File type = \"ooTextFile\"\n"),
            Some(InputFormat::Gentle)
        );
        assert_eq!(d("a.json", "0.00\tX\n"), Some(InputFormat::Gentle));
        assert_eq!(
            d(
                "a.json",
                "{\"time\":6,\"type\":\"viseme\",\"value\":\"p\"}\n"
            ),
            Some(InputFormat::Polly)
        );
        assert_eq!(d("a.marks", "<x/>"), Some(InputFormat::Gentle));
        assert_eq!(
            d("a.txt", "<rhubarbResult/>"),
            Some(InputFormat::RhubarbXml)
        );
        for f in InputFormat::ALL {
            assert_eq!(f.name().parse::<InputFormat>(), Ok(f));
        }
    }
}
