//! How the outputs of the rules that reach the same channel combine.

use serde::{Deserialize, Serialize};

/// The combination of rule outputs per action and channel, clamped to -100..100 after.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Aggregation {
    /// The sum of all outputs (the project default; within one dimension it is
    /// the membership-weighted interpolation of the table row).
    #[default]
    Sum,
    /// The output with the largest magnitude; ties go to the first rule in file order.
    MaxMagnitude,
    /// The mean over the rules whose strength is above zero.
    Mean,
}

impl Aggregation {
    /// The mode's name as files spell it.
    pub const fn name(self) -> &'static str {
        match self {
            Aggregation::Sum => "sum",
            Aggregation::MaxMagnitude => "max_magnitude",
            Aggregation::Mean => "mean",
        }
    }
}

/// The running combination of the outputs that reach one action or channel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Accumulator {
    sum: f64,
    fired: u32,
    best: f64,
    best_order: u32,
}

impl Accumulator {
    /// An accumulator that has seen nothing.
    pub(crate) const EMPTY: Accumulator = Accumulator {
        sum: 0.0,
        fired: 0,
        best: 0.0,
        best_order: u32::MAX,
    };

    /// Takes the output of the rule at position `order` with strength `strength`.
    #[inline]
    pub(crate) fn add(&mut self, order: u32, strength: f64, output: f64) {
        if strength <= 0.0 {
            return;
        }
        self.sum += output;
        self.fired += 1;
        if output.abs() > self.best.abs()
            || (output.abs() == self.best.abs() && order < self.best_order)
        {
            self.best = output;
            self.best_order = order;
        }
    }

    /// Both accumulators' outputs together.
    #[inline]
    pub(crate) fn merged(self, other: Accumulator) -> Accumulator {
        let (best, best_order) = if other.best.abs() > self.best.abs()
            || (other.best.abs() == self.best.abs() && other.best_order < self.best_order)
        {
            (other.best, other.best_order)
        } else {
            (self.best, self.best_order)
        };
        Accumulator {
            sum: self.sum + other.sum,
            fired: self.fired + other.fired,
            best,
            best_order,
        }
    }

    /// The combined value under `mode`, clamped to -100..100.
    #[inline]
    pub(crate) fn value(&self, mode: Aggregation) -> f64 {
        let v = match mode {
            Aggregation::Sum => self.sum,
            Aggregation::MaxMagnitude => self.best,
            Aggregation::Mean if self.fired > 0 => self.sum / f64::from(self.fired),
            Aggregation::Mean => 0.0,
        };
        v.clamp(-100.0, 100.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_mode_combines_as_documented() {
        let mut acc = Accumulator::EMPTY;
        acc.add(0, 0.5, 10.0);
        acc.add(1, 0.0, 99.0); // strength 0: does not fire
        acc.add(2, 1.0, -30.0);
        assert_eq!(acc.value(Aggregation::Sum), -20.0);
        assert_eq!(acc.value(Aggregation::Mean), -10.0);
        assert_eq!(acc.value(Aggregation::MaxMagnitude), -30.0);
    }

    #[test]
    fn max_magnitude_ties_go_to_the_first_rule() {
        let mut a = Accumulator::EMPTY;
        a.add(5, 1.0, -20.0);
        let mut b = Accumulator::EMPTY;
        b.add(3, 1.0, 20.0);
        assert_eq!(a.merged(b).value(Aggregation::MaxMagnitude), 20.0);
        assert_eq!(b.merged(a).value(Aggregation::MaxMagnitude), 20.0);
    }

    #[test]
    fn sums_are_clamped() {
        let mut acc = Accumulator::EMPTY;
        acc.add(0, 1.0, 80.0);
        acc.add(1, 1.0, 80.0);
        assert_eq!(acc.value(Aggregation::Sum), 100.0);
        assert_eq!(Accumulator::EMPTY.value(Aggregation::Mean), 0.0);
    }
}
