//! Fit targets: rows of an emotional state and the channel values wanted there,
//! read from RON or CSV and checked against a rule set's emotions.
//!
//! RON:
//!
//! ```text
//! (
//!     version: 1,
//!     rows: [
//!         (name: "surprise", mix: {"surprise": 100},
//!          values: {"LowerRaiseEyebrow": 60, "CloseEyelidTop": -50, "OpenCloseJaw": -50}),
//!         (name: "rated", point: (55, 33.3, 6.18), values: {"RaiseNose": 20}, others: free, weight: 3),
//!     ],
//! )
//! ```
//!
//! CSV: a first line `# version: 1`, then a header `name,arousal,valence,agency,mix,weight,others,`
//! followed by action or channel names (every column but `name` is optional); a row gives
//! either a point or a mix (`"joy=80,surprise=80"`), an empty cell leaves its channel to
//! `others`. A value named by an action sets each of its channels. Channels a row does not
//! give are targets of 0 (`others: zero`, the default) or not targets at all (`others: free`).

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};

use crate::{Channel, Emotion, EmotionMix, EmotionPoint, FormatVersion, Target};

/// One row of targets.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetRow {
    /// The row's name, for reports.
    pub name: String,
    /// The emotional state (a mix is mapped by Equation 1 with the rule set's emotions).
    pub point: EmotionPoint,
    /// The wanted value of each channel, or `None` where the row sets no target.
    pub values: [Option<f64>; Channel::COUNT],
    /// How much the row counts (> 0; default 1).
    pub weight: f64,
}

/// What a row wants of the channels it does not name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Others {
    /// They are targets of 0: the state shows nothing there.
    #[default]
    Zero,
    /// They are not targets.
    Free,
}

/// A targets file that could not be read, with where and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{source_name}:{line}:{column}: {message}")]
pub struct TargetsError {
    /// The file's name as the caller gave it.
    pub source_name: String,
    /// The 1-based line of the fault.
    pub line: usize,
    /// The 1-based column of the fault.
    pub column: usize,
    /// What was expected and what was found.
    pub message: String,
}

thread_local! {
    static EMOTIONS: RefCell<Vec<Emotion>> = const { RefCell::new(Vec::new()) };
}

/// Reads targets from RON `text`; mixes name `emotions`.
pub fn targets_from_ron(
    source_name: &str,
    text: &str,
    emotions: &[Emotion],
) -> Result<Vec<TargetRow>, TargetsError> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct RawFile {
        #[serde(rename = "version")]
        _version: FormatVersion,
        rows: Vec<RawRow>,
    }
    EMOTIONS.with(|e| *e.borrow_mut() = emotions.to_vec());
    let parsed = ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str::<RawFile>(text);
    EMOTIONS.with(|e| e.borrow_mut().clear());
    let raw = parsed.map_err(|e| TargetsError {
        source_name: source_name.to_owned(),
        line: e.span.start.line,
        column: e.span.start.col,
        message: e.code.to_string(),
    })?;
    if raw.rows.is_empty() {
        return Err(TargetsError {
            source_name: source_name.to_owned(),
            line: 1,
            column: 1,
            message: "a targets file has at least one row".to_owned(),
        });
    }
    Ok(raw.rows.into_iter().map(|r| r.0).collect())
}

/// One RON row, checked while read.
struct RawRow(TargetRow);

impl<'de> Deserialize<'de> for RawRow {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Row {
            name: String,
            #[serde(default)]
            point: Option<(f64, f64, f64)>,
            #[serde(default)]
            mix: Option<BTreeMap<String, f64>>,
            values: BTreeMap<TargetName, f64>,
            #[serde(default)]
            others: Others,
            #[serde(default)]
            weight: Option<f64>,
        }
        let row = Row::deserialize(d)?;
        let point = match (row.point, row.mix) {
            (Some((a, v, g)), None) => checked_point(a, v, g).map_err(de::Error::custom)?,
            (None, Some(mix)) => EMOTIONS
                .with(|e| mix_point(mix.iter().map(|(k, v)| (k.as_str(), *v)), &e.borrow()))
                .map_err(de::Error::custom)?,
            _ => {
                return Err(de::Error::custom(format!(
                    "row `{}` gives either `point: (arousal, valence, agency)` or `mix: {{\"joy\": 80}}`, and not both",
                    row.name
                )));
            }
        };
        let values = row.values.into_iter().map(|(name, value)| (name.0, value));
        let (values, weight) =
            row_values(values, row.others, row.weight).map_err(de::Error::custom)?;
        Ok(RawRow(TargetRow {
            name: row.name,
            point,
            values,
            weight,
        }))
    }
}

/// An action or channel name used as a map key (ordered by name).
struct TargetName(Target);

impl PartialEq for TargetName {
    fn eq(&self, other: &Self) -> bool {
        self.0.name() == other.0.name()
    }
}

impl Eq for TargetName {}

impl PartialOrd for TargetName {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for TargetName {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.name().cmp(other.0.name())
    }
}

impl<'de> Deserialize<'de> for TargetName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct NameVisitor;
        impl Visitor<'_> for NameVisitor {
            type Value = TargetName;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an action or channel name")
            }
            fn visit_str<E: de::Error>(self, name: &str) -> Result<TargetName, E> {
                target_of(name).map(TargetName).map_err(E::custom)
            }
        }
        d.deserialize_str(NameVisitor)
    }
}

fn target_of(name: &str) -> Result<Target, String> {
    Target::from_name(name).ok_or_else(|| {
        format!(
            "unknown action or channel `{}` (e.g. LowerRaiseMouthCorner, RaiseNose, LowerRaiseEyebrowInnerLeft)",
            crate::quote_token(name)
        )
    })
}

fn checked_point(a: f64, v: f64, g: f64) -> Result<EmotionPoint, String> {
    let point = EmotionPoint::new(a, v, g);
    if point.is_finite() {
        Ok(point)
    } else {
        Err("a point's coordinates must be finite numbers".to_owned())
    }
}

fn mix_point<'a>(
    parts: impl IntoIterator<Item = (&'a str, f64)>,
    emotions: &[Emotion],
) -> Result<EmotionPoint, String> {
    EmotionMix::from_named(parts, emotions)
        .map(|mix| mix.point(emotions))
        .map_err(|e| e.to_string())
}

/// The row's per-channel targets from its named values and `others`, and its weight.
fn row_values(
    named: impl IntoIterator<Item = (Target, f64)>,
    others: Others,
    weight: Option<f64>,
) -> Result<([Option<f64>; Channel::COUNT], f64), String> {
    let fill = match others {
        Others::Zero => Some(0.0),
        Others::Free => None,
    };
    let mut values = [fill; Channel::COUNT];
    let mut set = [false; Channel::COUNT];
    for (target, value) in named {
        if !(-100.0..=100.0).contains(&value) {
            return Err(format!(
                "the target of `{target}` is {value}, outside -100..100"
            ));
        }
        for &c in target.channels() {
            if set[c.index()] {
                return Err(format!("channel `{c}` is given twice in one row"));
            }
            set[c.index()] = true;
            values[c.index()] = Some(value);
        }
    }
    let weight = weight.unwrap_or(1.0);
    if !(weight.is_finite() && weight > 0.0) {
        return Err(format!("weight {weight} is not a number > 0"));
    }
    Ok((values, weight))
}

/// Reads targets from CSV `text` (see the module's documentation); mixes name `emotions`.
pub fn targets_from_csv(
    source_name: &str,
    text: &str,
    emotions: &[Emotion],
) -> Result<Vec<TargetRow>, TargetsError> {
    let fail = |line: usize, column: usize, message: String| TargetsError {
        source_name: source_name.to_owned(),
        line,
        column,
        message,
    };
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    match lines.next() {
        Some((_, first)) if first.trim() == "# version: 1" => {}
        Some((_, first)) if first.trim_start().starts_with("# version:") => {
            return Err(fail(
                1,
                1,
                format!(
                    "unsupported version `{}`; this build reads version 1",
                    crate::quote_token(first.trim_start()["# version:".len()..].trim())
                ),
            ));
        }
        _ => {
            return Err(fail(
                1,
                1,
                "a CSV targets file starts with the line `# version: 1`".to_owned(),
            ));
        }
    }
    let mut lines = lines.filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
    let Some((header_line, header)) = lines.next() else {
        return Err(fail(2, 1, "the header row is missing".to_owned()));
    };
    #[derive(Clone, Copy, PartialEq)]
    enum Column {
        Name,
        Coordinate(usize),
        Mix,
        Weight,
        Others,
        Value(Target),
    }
    let mut columns = Vec::new();
    for (cell, column) in split_csv(header).map_err(|(c, m)| fail(header_line, c, m))? {
        let kind = match cell.trim() {
            "name" => Column::Name,
            "arousal" => Column::Coordinate(0),
            "valence" => Column::Coordinate(1),
            "agency" => Column::Coordinate(2),
            "mix" => Column::Mix,
            "weight" => Column::Weight,
            "others" => Column::Others,
            other => Column::Value(target_of(other).map_err(|m| fail(header_line, column, m))?),
        };
        if columns.iter().any(|(k, _)| *k == kind) {
            return Err(fail(
                header_line,
                column,
                format!("column `{}` appears twice", crate::quote_token(cell.trim())),
            ));
        }
        columns.push((kind, column));
    }
    if !columns.iter().any(|(k, _)| *k == Column::Name) {
        return Err(fail(
            header_line,
            1,
            "the header has no `name` column".to_owned(),
        ));
    }
    let mut rows = Vec::new();
    for (line, text) in lines {
        let cells = split_csv(text).map_err(|(c, m)| fail(line, c, m))?;
        if cells.len() != columns.len() {
            return Err(fail(
                line,
                1,
                format!(
                    "this row has {} cells; the header has {}",
                    cells.len(),
                    columns.len()
                ),
            ));
        }
        let mut name = String::new();
        let mut coordinates: [Option<f64>; 3] = [None; 3];
        let mut mix = None;
        let mut weight = None;
        let mut others = Others::Zero;
        let mut named = Vec::new();
        for ((cell, column), (kind, _)) in cells.iter().zip(&columns) {
            let cell = cell.trim();
            let number = || {
                cell.parse::<f64>().map_err(|_| {
                    fail(
                        line,
                        *column,
                        format!("`{}` is not a number", crate::quote_token(cell)),
                    )
                })
            };
            match kind {
                Column::Name => name = cell.to_owned(),
                _ if cell.is_empty() => {}
                Column::Coordinate(i) => coordinates[*i] = Some(number()?),
                Column::Mix => mix = Some((cell.to_owned(), *column)),
                Column::Weight => weight = Some(number()?),
                Column::Others => {
                    others = match cell {
                        "zero" => Others::Zero,
                        "free" => Others::Free,
                        _ => {
                            return Err(fail(
                                line,
                                *column,
                                format!(
                                    "`others` is `zero` or `free`, not `{}`",
                                    crate::quote_token(cell)
                                ),
                            ));
                        }
                    }
                }
                Column::Value(target) => named.push((*target, number()?)),
            }
        }
        let point = match (coordinates, mix) {
            ([Some(a), Some(v), Some(g)], None) => {
                checked_point(a, v, g).map_err(|m| fail(line, 1, m))?
            }
            ([None, None, None], Some((text, column))) => EmotionMix::parse(&text, emotions)
                .map(|m| m.point(emotions))
                .map_err(|e| fail(line, column, e.to_string()))?,
            _ => {
                return Err(fail(
                    line,
                    1,
                    format!(
                        "row `{}` gives either all of arousal, valence and agency or a mix, and not both",
                        crate::quote_token(&name)
                    ),
                ));
            }
        };
        let (values, weight) = row_values(named, others, weight).map_err(|m| fail(line, 1, m))?;
        rows.push(TargetRow {
            name,
            point,
            values,
            weight,
        });
    }
    if rows.is_empty() {
        return Err(fail(
            header_line,
            1,
            "a targets file has at least one row".to_owned(),
        ));
    }
    Ok(rows)
}

/// Splits one CSV line into cells with their 1-based columns; `"..."` quotes a
/// cell (`""` inside is a quote).
fn split_csv(line: &str) -> Result<Vec<(String, usize)>, (usize, String)> {
    let mut cells = Vec::new();
    let mut chars = line.char_indices().peekable();
    loop {
        let start = chars.peek().map_or(line.len(), |&(i, _)| i) + 1;
        let mut cell = String::new();
        if let Some(&(_, '"')) = chars.peek() {
            chars.next();
            loop {
                match chars.next() {
                    Some((_, '"')) if matches!(chars.peek(), Some(&(_, '"'))) => {
                        chars.next();
                        cell.push('"');
                    }
                    Some((_, '"')) => break,
                    Some((_, c)) => cell.push(c),
                    None => return Err((start, "a quoted cell is not closed".to_owned())),
                }
            }
            match chars.next() {
                None => {
                    cells.push((cell, start));
                    return Ok(cells);
                }
                Some((_, ',')) => cells.push((cell, start)),
                Some((i, _)) => {
                    return Err((i + 1, "a quoted cell ends before a comma".to_owned()));
                }
            }
        } else {
            loop {
                match chars.next() {
                    None => {
                        cells.push((cell, start));
                        return Ok(cells);
                    }
                    Some((_, ',')) => break,
                    Some((_, c)) => cell.push(c),
                }
            }
            cells.push((cell, start));
        }
    }
}

#[cfg(test)]
mod tests;
