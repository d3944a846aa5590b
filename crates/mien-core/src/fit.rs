//! Fitting a rule set's nominal values to target faces by ridge-regularised least squares.
//!
//! Under `sum` aggregation a channel's value at a point is `Σ_r a_r · s_r(point)`
//! over the rules that reach it (Equation 2), and the strengths `s_r` depend only on
//! the memberships, which the fit keeps. So the nominal values `a` solve a linear least
//! squares problem: minimise `Σ w (A a − y)² + λ Σ (a − a_base)²`, whose normal
//! equations `(AᵀWA + λI) a = AᵀWy + λ a_base` are symmetric positive definite for
//! λ > 0 and are solved by [`Cholesky`](crate::cholesky::Cholesky). The ridge keeps
//! rules the targets barely constrain near the base's values; rules no target row
//! reaches at all are left exactly as they are. Values past -100..100 are fixed at the
//! bound and the rest solved again (an active set), and every value is rounded to
//! 0.01, as a rule file writes it. The clamp of each channel to -100..100 after
//! aggregation is not part of the linear model; targets lie inside it.

use crate::cholesky::Cholesky;
use crate::fit_targets::TargetRow;
use crate::{Aggregation, Channel, RuleSet};

/// The ridge `mien fit` uses unless told otherwise (and the shipped set was fitted with).
pub const DEFAULT_RIDGE: f64 = 0.05;

/// The comment a fitted rule file starts with: how it was made and how to remake it.
pub fn fit_header(targets: &str, base: &str, ridge: f64) -> String {
    format!(
        "Fitted by `mien fit {targets} --rules {base} --ridge {ridge}`.\n\n\
         The rules, memberships and emotions are the base's; each nominal value was solved by\n\
         least squares so that the Expression Units (Equation 2, summed per channel) reproduce\n\
         the targets' faces, regularised towards the base's value, clamped to -100..100 and\n\
         rounded to 0.01. Rules no target reaches keep the base's value. Change the base or\n\
         the targets and fit again rather than editing this file."
    )
}

/// Why a fit could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The base does not add its rules' outputs, so the model is not linear in them.
    #[error(
        "the base rule set aggregates by `{0}`; fitting needs `sum` (only then is a channel linear in the rules' nominal values)"
    )]
    NotSum(&'static str),
    /// A ridge that is not a number > 0.
    #[error("the ridge must be a number > 0, not {0}")]
    Ridge(f64),
    /// No rows to fit.
    #[error("there are no target rows to fit")]
    NoRows,
    /// The normal equations could not be solved (numerically singular).
    #[error("the normal equations are singular; raise the ridge")]
    Singular,
}

/// The fit of one channel over the rows that give it a target.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelFit {
    /// The channel.
    pub channel: Channel,
    /// How many rows give it a target.
    pub rows: usize,
    /// The weighted root-mean-square error of the base set.
    pub rmse_before: f64,
    /// The weighted root-mean-square error of the fitted set.
    pub rmse_after: f64,
    /// The leave-one-out error: each row predicted by a fit without it (if computed).
    pub rmse_leave_one_out: Option<f64>,
}

/// A fitted rule set and how well it fits.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// The base with its nominal values replaced.
    pub rules: RuleSet,
    /// Per channel with targets and a rule or a non-zero target, in frame order.
    pub channels: Vec<ChannelFit>,
    /// The same errors over every channel of `channels` together.
    pub overall: ChannelTotals,
    /// How many rules the targets reach (and were fitted).
    pub fitted_rules: usize,
    /// How many fitted rules ended at -100 or 100.
    pub clamped_rules: usize,
}

/// Errors over all reported channels together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelTotals {
    /// The base's weighted RMSE.
    pub rmse_before: f64,
    /// The fitted set's weighted RMSE.
    pub rmse_after: f64,
    /// The leave-one-out RMSE (if computed).
    pub rmse_leave_one_out: Option<f64>,
}

/// One target value: a row's channel, the rules that reach it with their strengths.
struct Sample {
    row: usize,
    y: f64,
    w: f64,
    terms: Vec<(usize, f64)>,
}

/// The least-squares problem of a base and its target rows.
struct Problem {
    base: Vec<f64>,
    supported: Vec<usize>,
    samples: Vec<Sample>,
    ridge: f64,
}

impl Problem {
    fn new(base: &RuleSet, rows: &[TargetRow], ridge: f64) -> Problem {
        let rules = base.rules();
        let mut eval = base.new_evaluation();
        let mut samples = Vec::new();
        let mut reached = vec![false; rules.len()];
        for (row_index, row) in rows.iter().enumerate() {
            base.evaluate(row.point, &mut eval);
            for channel in Channel::ALL {
                let Some(y) = row.values[channel.index()] else {
                    continue;
                };
                let terms: Vec<(usize, f64)> = rules
                    .iter()
                    .zip(&eval.strengths)
                    .enumerate()
                    .filter(|(_, (rule, s))| {
                        **s > 0.0 && rule.target().channels().contains(&channel)
                    })
                    .map(|(r, (_, s))| (r, *s))
                    .collect();
                for &(r, _) in &terms {
                    reached[r] = true;
                }
                samples.push(Sample {
                    row: row_index,
                    y,
                    w: row.weight,
                    terms,
                });
            }
        }
        Problem {
            base: rules.iter().map(|r| r.nominal()).collect(),
            supported: (0..rules.len()).filter(|&r| reached[r]).collect(),
            samples,
            ridge,
        }
    }

    /// The nominal values fitted to every row but `skip`, rounded to 0.01.
    fn solve(&self, skip: Option<usize>) -> Result<(Vec<f64>, usize), FitError> {
        let mut x = self.base.clone();
        let mut fixed = vec![false; x.len()];
        loop {
            let free: Vec<usize> = self
                .supported
                .iter()
                .copied()
                .filter(|&r| !fixed[r])
                .collect();
            let mut slot = vec![usize::MAX; x.len()];
            for (k, &r) in free.iter().enumerate() {
                slot[r] = k;
            }
            let m = free.len();
            let mut normal = vec![0.0; m * m];
            let mut rhs = vec![0.0; m];
            for (k, &r) in free.iter().enumerate() {
                normal[k * m + k] = self.ridge;
                rhs[k] = self.ridge * self.base[r];
            }
            let mut active = Vec::new();
            for sample in self.samples.iter().filter(|s| Some(s.row) != skip) {
                let mut y = sample.y;
                active.clear();
                for &(r, a) in &sample.terms {
                    if slot[r] == usize::MAX {
                        y -= a * x[r];
                    } else {
                        active.push((slot[r], a));
                    }
                }
                for &(i, ai) in &active {
                    rhs[i] += sample.w * ai * y;
                    for &(j, aj) in &active {
                        if j <= i {
                            normal[i * m + j] += sample.w * ai * aj;
                        }
                    }
                }
            }
            let solution = Cholesky::factor(m, &normal)
                .ok_or(FitError::Singular)?
                .solve(&rhs);
            let mut out_of_range = false;
            for (&r, &v) in free.iter().zip(&solution) {
                if v.abs() > 100.0 {
                    fixed[r] = true;
                    out_of_range = true;
                    x[r] = v.clamp(-100.0, 100.0);
                } else {
                    x[r] = v;
                }
            }
            if !out_of_range {
                break;
            }
        }
        for &r in &self.supported {
            x[r] = ((x[r] * 100.0).round() / 100.0).clamp(-100.0, 100.0);
            if x[r] == 0.0 {
                x[r] = 0.0;
            }
        }
        let clamped = self
            .supported
            .iter()
            .filter(|&&r| x[r].abs() == 100.0)
            .count();
        Ok((x, clamped))
    }
}

/// Fits `base`'s nominal values to `rows` with ridge `ridge` (λ, > 0, in the units of
/// a squared strength: 0.01 barely shrinks, 1 pulls a rule half-way back to the base
/// where one row of strength 1 constrains it). With `leave_one_out`, also refits
/// once per row without it to predict it.
pub fn fit(
    base: &RuleSet,
    rows: &[TargetRow],
    ridge: f64,
    leave_one_out: bool,
) -> Result<Fit, FitError> {
    if base.aggregation() != Aggregation::Sum {
        return Err(FitError::NotSum(base.aggregation().name()));
    }
    if !(ridge.is_finite() && ridge > 0.0) {
        return Err(FitError::Ridge(ridge));
    }
    if rows.is_empty() {
        return Err(FitError::NoRows);
    }
    let problem = Problem::new(base, rows, ridge);
    let (nominals, clamped_rules) = problem.solve(None)?;
    let rules = base
        .with_nominals(&nominals)
        .expect("fitted values are clamped to -100..100");

    let before = predictions(base, rows);
    let after = predictions(&rules, rows);
    let held_out = if leave_one_out {
        let mut out = Vec::with_capacity(rows.len());
        for i in 0..rows.len() {
            let (values, _) = problem.solve(Some(i))?;
            let set = base.with_nominals(&values).expect("clamped values");
            out.push(predictions(&set, &rows[i..=i]).remove(0));
        }
        Some(out)
    } else {
        None
    };

    let reached: Vec<bool> = Channel::ALL
        .iter()
        .map(|c| {
            base.rules()
                .iter()
                .any(|r| r.target().channels().contains(c))
        })
        .collect();
    let mut channels = Vec::new();
    let mut totals = [Weighted::default(); 3];
    for channel in Channel::ALL {
        let c = channel.index();
        let targeted: Vec<usize> = (0..rows.len())
            .filter(|&i| rows[i].values[c].is_some())
            .collect();
        let nonzero = targeted.iter().any(|&i| rows[i].values[c] != Some(0.0));
        if targeted.is_empty() || !(reached[c] || nonzero) {
            continue;
        }
        let mut errors = [Weighted::default(); 3];
        for &i in &targeted {
            let y = rows[i].values[c].expect("targeted");
            let w = rows[i].weight;
            errors[0].add(w, before[i][c] - y);
            errors[1].add(w, after[i][c] - y);
            if let Some(held) = &held_out {
                errors[2].add(w, held[i][c] - y);
            }
        }
        for (total, e) in totals.iter_mut().zip(&errors) {
            total.merge(e);
        }
        channels.push(ChannelFit {
            channel,
            rows: targeted.len(),
            rmse_before: errors[0].rmse(),
            rmse_after: errors[1].rmse(),
            rmse_leave_one_out: held_out.as_ref().map(|_| errors[2].rmse()),
        });
    }
    Ok(Fit {
        rules,
        channels,
        overall: ChannelTotals {
            rmse_before: totals[0].rmse(),
            rmse_after: totals[1].rmse(),
            rmse_leave_one_out: held_out.as_ref().map(|_| totals[2].rmse()),
        },
        fitted_rules: problem.supported.len(),
        clamped_rules,
    })
}

/// Each row's evaluated channels under `rules` (clamped, as evaluation gives them).
fn predictions(rules: &RuleSet, rows: &[TargetRow]) -> Vec<[f64; Channel::COUNT]> {
    let mut eval = rules.new_evaluation();
    rows.iter()
        .map(|row| {
            rules.evaluate(row.point, &mut eval);
            eval.frame.channels
        })
        .collect()
}

/// A running weighted sum of squared errors.
#[derive(Debug, Clone, Copy, Default)]
struct Weighted {
    squares: f64,
    weight: f64,
}

impl Weighted {
    fn add(&mut self, w: f64, error: f64) {
        self.squares += w * error * error;
        self.weight += w;
    }

    fn merge(&mut self, other: &Weighted) {
        self.squares += other.squares;
        self.weight += other.weight;
    }

    fn rmse(&self) -> f64 {
        if self.weight > 0.0 {
            (self.squares / self.weight).sqrt()
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests;
