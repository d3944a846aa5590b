//! `mien eval`: the facial actions the Expression-Unit model sets for an emotional state, and why.

use std::fmt::Write as _;
use std::path::PathBuf;

use mien_core::{
    Action, BlendMode, Channel, Comparison, Dimension, EmotionMix, EmotionPoint, EmotionState,
    Evaluation, Label, RuleSet,
};
use serde::Serialize;

use crate::error::CliError;
use crate::ordered_json::OrderedMap;
use crate::output_format::OutputFormat;
use crate::rules_arg;

/// Arguments of `mien eval`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Show the facial actions the Expression-Unit model sets for an emotional state, and why",
    long_about = "Show the facial actions the Expression-Unit model sets for an emotional state, and why.\n\n\
An emotional state is a point (arousal, valence, agency), each about -100..100: arousal is excitement, valence \
pleasantness, agency self- (+, e.g. anger) versus other-directed (-, e.g. fear).\n\
A mix of emotions in percent maps to the point sum(strength x the emotion's coordinates) (Equation 1); fuzzy rules \
on the three dimensions then set each facial action.\n\n\
The rules are the built-in `perceptual` set unless --rules names another: it keeps the paper's model (the same \
dimensions, memberships, emotions and rule form) with rules for every facial action of the six emotions' FACS \
prototypes, fitted by `mien fit`, so each emotion at full strength shows its prototype. `--rules arya2009` is the \
paper's Table 6 unchanged, which has no rules for the nose, the cheeks, the upper lip or the inner brows alone.",
    after_help = "Examples:\n  mien eval --mix joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74\n  \
mien eval --point 55,33.3,6.18 --format json\n  mien eval --point -20,-45.5,-60 --explain\n  \
mien eval --mix surprise=50,anger=50 --blend average\n  mien eval --point 55,33.3,6.18 --rules arya2009\n  \
mien eval --point 55,33.3,6.18 --rules my-study.ron",
    group(clap::ArgGroup::new("state").required(true).args(["mix", "point"]))
)]
pub struct EvalArgs {
    /// A mix of emotions in percent, e.g. `joy=80,surprise=20` (names from the rule set).
    #[arg(long, value_name = "EMOTION=PERCENT,...", allow_hyphen_values = true)]
    mix: Option<String>,

    /// A point in emotion space, `arousal,valence,agency`, e.g. `55,33.3,6.18` or `-20,-45.5,-60`.
    #[arg(long, value_name = "A,V,G", allow_hyphen_values = true)]
    point: Option<String>,

    /// `eu` evaluates the mixed point; `average` is the classic weighted average of each emotion's face (mixes only).
    #[arg(long, value_name = "MODE", default_value = "eu", value_parser = ["eu", "average"])]
    blend: String,

    /// A built-in rule set by name (`perceptual`, the default, fitted to the FACS prototypes;
    /// `arya2009`, the paper's Table 6) or a rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

    /// Output format.
    #[arg(long, value_enum, default_value_t)]
    format: OutputFormat,

    /// List every rule that fired, with its memberships, strength and output.
    #[arg(long)]
    explain: bool,
}

/// Runs `mien eval`.
pub fn run(args: EvalArgs, access: &mien_files::FileAccess) -> Result<(), CliError> {
    let rules = rules_arg::load(args.rules.as_deref(), access)?;
    let blend: BlendMode = args.blend.parse().map_err(CliError::input)?;
    let mix = match &args.mix {
        Some(text) => Some(
            EmotionMix::parse(text, rules.emotions())
                .map_err(|e| CliError::input(format!("--mix: {e}")))?,
        ),
        None => None,
    };
    let state = match (&mix, &args.point) {
        (Some(mix), _) => EmotionState::Mix(mix),
        (None, Some(text)) => EmotionState::Point(parse_point(text)?),
        (None, None) => {
            return Err(CliError::input(
                "give an emotional state with --mix or --point",
            ));
        }
    };
    let mut eval = rules.new_evaluation();
    blend
        .evaluate(&rules, state, &mut eval)
        .map_err(|e| CliError::input(format!("--blend {blend}: {e}")))?;
    let report = Report {
        rules: &rules,
        blend,
        mix: mix.as_ref(),
        eval: &eval,
        explain: args.explain,
    };
    let text = match args.format {
        OutputFormat::Table => report.table(),
        OutputFormat::Json => report.json()?,
        OutputFormat::Csv => report.csv(),
    };
    crate::write_stdout(&text)
}

/// Reads `arousal,valence,agency`.
fn parse_point(text: &str) -> Result<EmotionPoint, CliError> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(CliError::input(format!(
            "--point `{text}`: expected three numbers `arousal,valence,agency`, e.g. 55,33.3,6.18"
        )));
    }
    let mut values = [0.0; 3];
    for ((value, part), dimension) in values.iter_mut().zip(&parts).zip(Dimension::ALL) {
        *value = part
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                CliError::input(format!(
                    "--point `{text}`: {dimension} `{part}` is not a finite number"
                ))
            })?;
    }
    Ok(EmotionPoint::new(values[0], values[1], values[2]))
}

/// One evaluation, ready to print in any format.
struct Report<'a> {
    rules: &'a RuleSet,
    blend: BlendMode,
    mix: Option<&'a EmotionMix>,
    eval: &'a Evaluation,
    explain: bool,
}

/// One fired rule, for `--explain` (and the studio's table).
#[derive(Serialize)]
pub(crate) struct FiredRule<'a> {
    id: &'a str,
    inputs: Vec<FiredInput>,
    strength: f64,
    nominal: f64,
    output: f64,
}

/// One input of a fired rule.
#[derive(Serialize)]
struct FiredInput {
    dimension: &'static str,
    comparison: Comparison,
    label: &'static str,
    membership: f64,
}

/// The rules of `rules` that fired in `eval` (strength above 0), in rule-set order,
/// with their memberships, strength, nominal value and output.
pub(crate) fn fired_rules<'a>(rules: &'a RuleSet, eval: &Evaluation) -> Vec<FiredRule<'a>> {
    rules
        .rules()
        .iter()
        .zip(&eval.strengths)
        .filter(|(_, s)| **s > 0.0)
        .map(|(rule, &strength)| FiredRule {
            id: rule.id(),
            inputs: rule
                .inputs()
                .iter()
                .map(|i| FiredInput {
                    dimension: i.dimension.name(),
                    comparison: i.comparison,
                    label: i.label.name(),
                    membership: i.membership(&eval.memberships),
                })
                .collect(),
            strength,
            nominal: rule.nominal(),
            output: rule.nominal() * strength,
        })
        .collect()
}

impl Report<'_> {
    fn fired(&self) -> Vec<FiredRule<'_>> {
        fired_rules(self.rules, self.eval)
    }

    /// The mix's normalised weights, as the `average` blend uses them.
    fn average_weights(&self) -> Vec<(&str, f64)> {
        let Some(mix) = self.mix else {
            return Vec::new();
        };
        let total: f64 = mix.parts.iter().map(|&(_, p)| p).sum();
        mix.parts
            .iter()
            .map(|&(i, p)| {
                (
                    self.rules.emotions()[i].name.as_str(),
                    if total > 0.0 { p / total } else { 0.0 },
                )
            })
            .collect()
    }

    fn json(&self) -> Result<String, CliError> {
        #[derive(Serialize)]
        struct Json<'a> {
            version: u32,
            rules: &'a str,
            blend: &'static str,
            #[serde(skip_serializing_if = "Option::is_none")]
            mix: Option<OrderedMap<f64>>,
            point: OrderedMap<f64>,
            memberships: OrderedMap<OrderedMap<f64>>,
            actions: OrderedMap<f64>,
            channels: OrderedMap<f64>,
            #[serde(skip_serializing_if = "Option::is_none")]
            fired: Option<Vec<FiredRule<'a>>>,
            #[serde(skip_serializing_if = "Option::is_none")]
            weights: Option<OrderedMap<f64>>,
        }
        let e = self.eval;
        let json = Json {
            version: 1,
            rules: self.rules.name(),
            blend: self.blend.name(),
            mix: self.mix.map(|m| {
                m.parts
                    .iter()
                    .map(|&(i, p)| (self.rules.emotions()[i].name.clone(), p))
                    .collect()
            }),
            point: Dimension::ALL
                .iter()
                .map(|&d| (d.name(), e.point[d]))
                .collect(),
            memberships: Dimension::ALL
                .iter()
                .map(|&d| {
                    (
                        d.name(),
                        Label::ALL
                            .iter()
                            .map(|&l| (l.name(), e.membership(d, l)))
                            .collect(),
                    )
                })
                .collect(),
            actions: Action::ALL
                .iter()
                .map(|&a| (a.name(), e.action(a)))
                .collect(),
            channels: e.frame.iter().map(|(c, v)| (c.name(), v)).collect(),
            fired: (self.explain && self.blend == BlendMode::Eu).then(|| self.fired()),
            weights: (self.explain && self.blend == BlendMode::Average)
                .then(|| self.average_weights().into_iter().collect()),
        };
        let mut text = serde_json::to_string_pretty(&json).map_err(CliError::internal)?;
        text.push('\n');
        Ok(text)
    }

    fn csv(&self) -> String {
        let e = self.eval;
        let mut header: Vec<String> = Dimension::ALL.iter().map(|d| d.name().to_owned()).collect();
        let mut row: Vec<f64> = Dimension::ALL.iter().map(|&d| e.point[d]).collect();
        for d in Dimension::ALL {
            for l in Label::ALL {
                header.push(format!("{d}.{l}"));
                row.push(e.membership(d, l));
            }
        }
        for (c, v) in e.frame.iter() {
            header.push(c.name().to_owned());
            row.push(v);
        }
        if self.explain {
            for (rule, s) in self.rules.rules().iter().zip(&e.strengths) {
                header.push(format!("rule:{}", rule.id()));
                row.push(*s);
            }
        }
        let row: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        format!("{}\n{}\n", header.join(","), row.join(","))
    }

    fn table(&self) -> String {
        let e = self.eval;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "rule set  {} ({} aggregation), blend {}",
            self.rules.name(),
            self.rules.aggregation().name(),
            self.blend
        );
        if let Some(mix) = self.mix {
            let parts: Vec<String> = mix
                .parts
                .iter()
                .map(|&(i, p)| format!("{} {}%", self.rules.emotions()[i].name, p))
                .collect();
            let _ = writeln!(out, "mix       {}", parts.join(", "));
        }
        let _ = writeln!(
            out,
            "point     arousal {:.2}  valence {:.2}  agency {:.2}",
            e.point.arousal, e.point.valence, e.point.agency
        );
        if self.blend == BlendMode::Eu {
            let _ = writeln!(out, "\nmemberships");
            for d in Dimension::ALL {
                let labels: Vec<String> = Label::ALL
                    .iter()
                    .filter(|&&l| e.membership(d, l) > 0.0)
                    .map(|&l| format!("{l} {:.3}", e.membership(d, l)))
                    .collect();
                let _ = writeln!(out, "  {:<8} {}", d.name(), labels.join("  "));
            }
        }
        let _ = writeln!(out, "\nactions");
        for a in Action::ALL {
            let _ = writeln!(out, "  {:<24} {:>8.2}", a.name(), e.action(a));
        }
        let moving: Vec<(Channel, f64)> = e.frame.iter().filter(|(_, v)| *v != 0.0).collect();
        let _ = writeln!(
            out,
            "\nchannels ({} of {} moving; the rest 0)",
            moving.len(),
            Channel::COUNT
        );
        for (c, v) in moving {
            let _ = writeln!(out, "  {:<30} {:>8.2}", c.name(), v);
        }
        if self.explain {
            match self.blend {
                BlendMode::Eu => {
                    let fired = self.fired();
                    let _ = writeln!(
                        out,
                        "\nrules fired ({} of {})",
                        fired.len(),
                        self.rules.rules().len()
                    );
                    let _ = writeln!(
                        out,
                        "  {:<44} {:<28} {:>8} {:>8} {:>8}",
                        "id", "memberships", "strength", "nominal", "output"
                    );
                    for r in fired {
                        let m: Vec<String> = r
                            .inputs
                            .iter()
                            .map(|i| {
                                let cmp = i.comparison.symbol();
                                format!("{} {}{} {:.3}", i.dimension, cmp, i.label, i.membership)
                            })
                            .collect();
                        let _ = writeln!(
                            out,
                            "  {:<44} {:<28} {:>8.3} {:>8.2} {:>8.2}",
                            r.id,
                            m.join(", "),
                            r.strength,
                            r.nominal,
                            r.output
                        );
                    }
                }
                BlendMode::Average => {
                    let _ = writeln!(
                        out,
                        "\naverage of nominal faces (no rule fires at the mixed point)"
                    );
                    for (name, w) in self.average_weights() {
                        let _ = writeln!(out, "  {name:<12} weight {w:.4}");
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_parse_with_negatives_and_spaces() {
        assert_eq!(
            parse_point("-20, -45.5,-60").unwrap(),
            EmotionPoint::new(-20.0, -45.5, -60.0)
        );
        assert!(parse_point("1,2").is_err());
        assert!(parse_point("1,2,x").is_err());
        assert!(parse_point("1,2,NaN").is_err());
        assert!(parse_point("1,2,3,4").is_err());
    }
}
