//! Writing a rule set back as a commented rule file that [`RuleSet::from_ron`] reads.
//!
//! Runs of nine single-input `is` rules on one dimension and target, labels in
//! order NVH..PVH, become table rows; every other rule is written explicitly.
//! Numbers are written in their shortest exact form, except nominal values, which
//! are rounded to 0.01 (rule outputs are percentages). The output is a function of
//! the rule set and the header alone, so equal inputs give equal bytes.

use std::fmt::Write;

use crate::membership::Magnitude;
use crate::{Action, Channel, Comparison, Dimension, Face, Label, MembershipSet, Rule, RuleSet};

/// Rounds a nominal value to 0.01 and writes it without trailing zeros (`-30`, `12.5`).
pub fn format_nominal(value: f64) -> String {
    let rounded = (value * 100.0).round() / 100.0;
    let rounded = if rounded == 0.0 { 0.0 } else { rounded };
    let text = format!("{rounded:.2}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    text.to_owned()
}

/// A coordinate or breakpoint in its shortest exact form (`-17.2`, `0`).
fn format_number(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    format!("{value}")
}

impl RuleSet {
    /// The rule set as a rule file. `header` is written first as `//` comment
    /// lines (one per line of it); the fields follow with comments of their own.
    pub fn to_ron(&self, header: &str) -> String {
        let mut out = String::new();
        for line in header.lines() {
            if line.is_empty() {
                out.push_str("//\n");
            } else {
                let _ = writeln!(out, "// {line}");
            }
        }
        out.push_str("(\n    // The format's version; always 1.\n    version: 1,\n\n");
        let _ = writeln!(
            out,
            "    // A name shown in outputs.\n    name: {:?},\n",
            self.name()
        );
        let _ = writeln!(
            out,
            "    // How outputs reaching one action or channel combine: sum, max_magnitude or mean.\n    \
             aggregation: {},\n",
            self.aggregation().name()
        );
        self.write_memberships(&mut out);
        self.write_emotions(&mut out);
        self.write_rules(&mut out);
        out.push_str(")\n");
        out
    }

    fn write_memberships(&self, out: &mut String) {
        let shared = *self.membership_set(Dimension::Arousal);
        out.push_str(
            "    // Membership shapes on a = |x| for Z, L, M, H, VH (positive labels for x >= 0,\n    \
             // negative labels mirrored): [start, full], [start, peak, end] or\n    \
             // [start, full, full_end, end].\n",
        );
        let _ = writeln!(out, "    memberships: {},", membership_text(&shared));
        let own: Vec<String> = Dimension::ALL
            .into_iter()
            .filter(|&d| *self.membership_set(d) != shared)
            .map(|d| format!("{d}: {}", membership_text(self.membership_set(d))))
            .collect();
        if !own.is_empty() {
            let _ = writeln!(out, "    memberships_by_dimension: ({}),", own.join(", "));
        }
        out.push('\n');
    }

    fn write_emotions(&self, out: &mut String) {
        out.push_str(
            "    // The emotions a mix may name, at 100 % (Equation 1: a mix is the point\n    \
             // sum(strength x coordinates)).\n    emotions: [\n",
        );
        for (i, emotion) in self.emotions().iter().enumerate() {
            let _ = write!(
                out,
                "        (name: {:?}, arousal: {}, valence: {}, agency: {}",
                emotion.name,
                format_number(emotion.point.arousal),
                format_number(emotion.point.valence),
                format_number(emotion.point.agency)
            );
            if let Some(face) = self.given_face(i) {
                let _ = write!(out, ", face: {{{}}}", face_text(face));
            }
            out.push_str("),\n");
        }
        out.push_str("    ],\n\n");
    }

    fn write_rules(&self, out: &mut String) {
        let rules = self.rules();
        let mut rows = Vec::new();
        let mut explicit = Vec::new();
        let mut i = 0;
        while i < rules.len() {
            if let Some(dimension) = row_at(&rules[i..]) {
                rows.push((dimension, &rules[i..i + Label::COUNT]));
                i += Label::COUNT;
            } else {
                explicit.push(&rules[i]);
                i += 1;
            }
        }
        out.push_str(
            "    // Table rows: the rule `IF dimension is LABEL THEN action = value` for each\n    \
             // label, NVH NH NM NL Z PL PM PH PVH (Equation 2: output = value x membership).\n    \
             table: [\n",
        );
        for (dimension, row) in rows {
            let values: Vec<String> = row
                .iter()
                .map(|r| format!("{:>7}", format_nominal(r.nominal())))
                .collect();
            let _ = writeln!(
                out,
                "        (dimension: {dimension}, action: {}, values: [{}]),",
                row[0].target(),
                values.join(",")
            );
        }
        out.push_str(
            "    ],\n\n    // Rules of one or two inputs (AND = MIN), each input (dimension, is|below|above, LABEL).\n    \
             rules: [\n",
        );
        for rule in explicit {
            let inputs: Vec<String> = rule
                .inputs()
                .iter()
                .map(|input| {
                    let comparison = match input.comparison {
                        Comparison::Is => "is",
                        Comparison::Below => "below",
                        Comparison::Above => "above",
                    };
                    format!("({}, {comparison}, {})", input.dimension, input.label)
                })
                .collect();
            let _ = writeln!(
                out,
                "        (when: [{}], then: {}, value: {}),",
                inputs.join(", "),
                rule.target(),
                format_nominal(rule.nominal())
            );
        }
        out.push_str("    ],\n");
    }
}

/// The dimension of a table row starting at `rules[0]`, if the next nine rules make one.
fn row_at(rules: &[Rule]) -> Option<Dimension> {
    let row = rules.get(..Label::COUNT)?;
    let first = row[0].inputs().first()?;
    let target = row[0].target();
    let is_row = row.iter().zip(Label::ALL).all(|(rule, label)| {
        matches!(rule.inputs(), [input] if input.dimension == first.dimension
            && input.comparison == Comparison::Is
            && input.label == label)
            && rule.target() == target
    });
    is_row.then_some(first.dimension)
}

/// A membership set as the file writes it: `(Z: [..], L: [..], ...)`.
fn membership_text(set: &MembershipSet) -> String {
    let shapes: Vec<String> = Magnitude::ALL
        .into_iter()
        .map(|m| {
            let mut points: Vec<f64> = set.shape(m).breakpoints().collect();
            // A triangle is stored as a trapezoid with one full point.
            if points.len() == 4 && points[1] == points[2] {
                points.remove(2);
            }
            let points: Vec<String> = points.into_iter().map(format_number).collect();
            format!("{}: [{}]", m.name(), points.join(", "))
        })
        .collect();
    format!("({})", shapes.join(", "))
}

/// A nominal face as the file writes it: actions whose channels all agree, then
/// the remaining non-zero channels.
fn face_text(face: &Face) -> String {
    let mut parts = Vec::new();
    let mut covered = [false; Channel::COUNT];
    for action in Action::ALL {
        let value = face.actions[action.index()];
        if value != 0.0
            && action
                .channels()
                .iter()
                .all(|c| face.channels[c.index()] == value)
        {
            parts.push(format!("{:?}: {}", action.name(), format_number(value)));
            for c in action.channels() {
                covered[c.index()] = true;
            }
        }
    }
    for channel in Channel::ALL {
        let value = face.channels[channel.index()];
        if value != 0.0 && !covered[channel.index()] {
            parts.push(format!("{:?}: {}", channel.name(), format_number(value)));
        }
    }
    parts.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ARYA2009_RON, EmotionPoint};

    #[test]
    fn nominal_values_are_rounded_and_trimmed() {
        assert_eq!(format_nominal(-30.0), "-30");
        assert_eq!(format_nominal(12.5), "12.5");
        assert_eq!(format_nominal(-3.0749), "-3.07");
        assert_eq!(format_nominal(-0.001), "0");
        assert_eq!(format_nominal(99.999), "100");
    }

    #[test]
    fn a_written_set_reads_back_equal() {
        let rules = RuleSet::arya2009();
        let text = rules.to_ron("The paper's set, written back.");
        assert!(text.starts_with("// The paper's set, written back.\n("));
        let back = RuleSet::from_ron("written.ron", &text).unwrap();
        assert_eq!(back, rules);
        // Written again, the bytes do not change.
        assert_eq!(back.to_ron("The paper's set, written back."), text);
    }

    #[test]
    fn explicit_rules_faces_and_own_memberships_survive() {
        let text = ARYA2009_RON
            .replace(
                "rules: [],",
                "rules: [(when: [(arousal, is, PM), (agency, below, PL)], then: OpenCloseJaw, value: -30), \
                 (when: [(valence, above, Z)], then: RaiseNose, value: 12.25)],",
            )
            .replace(
                "(name: \"joy\",      arousal:  17.3, valence:  42.2, agency:  12.5),",
                "(name: \"joy\", arousal: 17.3, valence: 42.2, agency: 12.5, face: {\"LowerRaiseMouthCorner\": 40, \"RaiseNose\": 5}),",
            )
            .replace(
                "    // memberships_by_dimension: (valence:",
                "    memberships_by_dimension: (valence: (Z: [0, 0, 5], L: [0, 5, 25, 50], M: [25, 50, 75], H: [50, 75, 100], VH: [75, 100])),\n    // (valence:",
            );
        let rules = RuleSet::from_ron("custom.ron", &text).unwrap();
        let written = rules.to_ron("");
        let back = RuleSet::from_ron("written.ron", &written).unwrap();
        assert_eq!(back, rules);
        assert!(written.contains("memberships_by_dimension: (valence:"));
        assert!(written.contains("face: {\"LowerRaiseMouthCorner\": 40, \"RaiseNose\": 5}"));
        let mut a = rules.new_evaluation();
        let mut b = back.new_evaluation();
        let point = EmotionPoint::new(55.0, 20.0, -20.0);
        rules.evaluate(point, &mut a);
        back.evaluate(point, &mut b);
        assert_eq!(a, b);
    }
}
