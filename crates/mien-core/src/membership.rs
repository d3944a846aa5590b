//! Membership sets: how strongly a coordinate belongs to each of the nine labels.

use crate::Label;

/// The five magnitudes a label has on `a = |x|`; the positive labels use them
/// for `x ≥ 0`, the mirrored negative labels for `x < 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Magnitude {
    /// Zero.
    Z,
    /// Low.
    L,
    /// Medium.
    M,
    /// High.
    H,
    /// Very high.
    VH,
}

impl Magnitude {
    /// The magnitudes, from zero outward.
    pub const ALL: [Magnitude; 5] = [
        Magnitude::Z,
        Magnitude::L,
        Magnitude::M,
        Magnitude::H,
        Magnitude::VH,
    ];

    /// The magnitude's name (`VH`).
    pub const fn name(self) -> &'static str {
        match self {
            Magnitude::Z => "Z",
            Magnitude::L => "L",
            Magnitude::M => "M",
            Magnitude::H => "H",
            Magnitude::VH => "VH",
        }
    }
}

/// A trapezoid on `a = |x|`: 0 up to `points[0]`, rising to 1 at `points[1]`,
/// 1 up to `points[2]`, falling to 0 at `points[3]`. A shoulder keeps 1 to
/// infinity (`points[2] = points[3] = ∞`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    points: [f64; 4],
}

/// Why a list of breakpoints is not a shape.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShapeError {
    /// Not 2, 3 or 4 breakpoints.
    #[error(
        "a membership shape has 2 breakpoints (a shoulder), 3 (a triangle) or 4 (a trapezoid), not {0}"
    )]
    Count(usize),
    /// A breakpoint that is negative, infinite or not a number.
    #[error("breakpoint {0} is not a finite number ≥ 0 (breakpoints are on |x|)")]
    OutOfRange(f64),
    /// A breakpoint below the one before it.
    #[error("breakpoints must be increasing, but {next} follows {previous}")]
    NotIncreasing {
        /// The earlier breakpoint.
        previous: f64,
        /// The smaller one that follows it.
        next: f64,
    },
}

impl Shape {
    /// A shape from its breakpoints on `|x|`: `[rise_start, full]` (a shoulder),
    /// `[start, peak, end]` (a triangle) or `[start, full_start, full_end, end]`.
    pub fn from_breakpoints(points: &[f64]) -> Result<Shape, ShapeError> {
        for &p in points {
            if !(p.is_finite() && p >= 0.0) {
                return Err(ShapeError::OutOfRange(p));
            }
        }
        for pair in points.windows(2) {
            if pair[1] < pair[0] {
                return Err(ShapeError::NotIncreasing {
                    previous: pair[0],
                    next: pair[1],
                });
            }
        }
        let points = match *points {
            [a, b] => [a, b, f64::INFINITY, f64::INFINITY],
            [a, b, c] => [a, b, b, c],
            [a, b, c, d] => [a, b, c, d],
            _ => return Err(ShapeError::Count(points.len())),
        };
        Ok(Shape { points })
    }

    /// The finite breakpoints.
    pub fn breakpoints(&self) -> impl Iterator<Item = f64> + '_ {
        self.points.iter().copied().filter(|p| p.is_finite())
    }

    /// The membership at `a` (a magnitude, `a ≥ 0`).
    #[inline]
    pub fn value(&self, a: f64) -> f64 {
        let [p0, p1, p2, p3] = self.points;
        if a < p0 {
            0.0
        } else if a < p1 {
            (a - p0) / (p1 - p0)
        } else if a <= p2 {
            1.0
        } else if a < p3 {
            (p3 - a) / (p3 - p2)
        } else {
            0.0
        }
    }
}

/// Why five shapes do not make a membership set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MembershipError {
    /// The memberships do not add up to 1 at some magnitude.
    #[error("memberships must sum to 1 everywhere, but at |x| = {at} they sum to {sum}")]
    SumNotOne {
        /// The magnitude where the sum is off.
        at: f64,
        /// The sum there.
        sum: f64,
    },
    /// A label other than Z is not 0 at x = 0, which breaks the mirror symmetry.
    #[error(
        "only Z may be above 0 at x = 0, but {0} is (the negative side would not mirror the positive)"
    )]
    NonZeroAtOrigin(&'static str),
}

/// The membership functions of one dimension: a shape per magnitude, mirrored
/// around zero, summing to 1 everywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MembershipSet {
    shapes: [Shape; 5],
}

impl MembershipSet {
    /// The tolerance of the sum-to-one check.
    pub const SUM_TOLERANCE: f64 = 1e-9;

    /// A set from one shape per magnitude (Z, L, M, H, VH), checked to sum to 1
    /// and to be mirror-symmetric.
    pub fn new(shapes: [Shape; 5]) -> Result<MembershipSet, MembershipError> {
        let set = MembershipSet { shapes };
        for (magnitude, shape) in Magnitude::ALL.iter().zip(&shapes).skip(1) {
            if shape.value(0.0) != 0.0 {
                return Err(MembershipError::NonZeroAtOrigin(magnitude.name()));
            }
        }
        // The sum is piecewise linear between breakpoints: checking every
        // breakpoint, every midpoint and a point past the last one covers it.
        let mut points: Vec<f64> = shapes.iter().flat_map(|s| s.breakpoints()).collect();
        points.push(0.0);
        points.sort_by(f64::total_cmp);
        points.dedup();
        let last = points[points.len() - 1];
        let mids: Vec<f64> = points.windows(2).map(|w| (w[0] + w[1]) / 2.0).collect();
        for at in points
            .iter()
            .chain(&mids)
            .copied()
            .chain([last + 1.0, last * 2.0 + 1e6])
        {
            let sum: f64 = set.shapes.iter().map(|s| s.value(at)).sum();
            if (sum - 1.0).abs() > Self::SUM_TOLERANCE {
                return Err(MembershipError::SumNotOne { at, sum });
            }
        }
        Ok(set)
    }

    /// The shape of `magnitude`.
    pub fn shape(&self, magnitude: Magnitude) -> &Shape {
        &self.shapes[magnitude as usize]
    }

    /// The membership of `x` in every label, indexed by [`Label::index`].
    #[inline]
    pub fn memberships(&self, x: f64) -> [f64; Label::COUNT] {
        let a = x.abs();
        let mut m = [0.0; Label::COUNT];
        m[Label::Z.index()] = self.shapes[0].value(a);
        let base = Label::Z.index();
        for k in 1..5 {
            let value = self.shapes[k].value(a);
            if x >= 0.0 {
                m[base + k] = value;
            } else {
                m[base - k] = value;
            }
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_set() -> MembershipSet {
        MembershipSet::new([
            Shape::from_breakpoints(&[0.0, 0.0, 10.0]).unwrap(),
            Shape::from_breakpoints(&[0.0, 10.0, 25.0, 50.0]).unwrap(),
            Shape::from_breakpoints(&[25.0, 50.0, 75.0]).unwrap(),
            Shape::from_breakpoints(&[50.0, 75.0, 100.0]).unwrap(),
            Shape::from_breakpoints(&[75.0, 100.0]).unwrap(),
        ])
        .unwrap()
    }

    #[test]
    fn the_papers_two_points() {
        let set = default_set();
        let m = set.memberships(20.0);
        assert_eq!(m[Label::PL.index()], 1.0);
        assert_eq!(m.iter().sum::<f64>(), 1.0);
        let m = set.memberships(30.0);
        assert!((m[Label::PL.index()] - 0.8).abs() < 1e-12);
        assert!((m[Label::PM.index()] - 0.2).abs() < 1e-12);
    }

    #[test]
    fn negative_side_mirrors() {
        let set = default_set();
        let m = set.memberships(-30.0);
        assert!((m[Label::NL.index()] - 0.8).abs() < 1e-12);
        assert!((m[Label::NM.index()] - 0.2).abs() < 1e-12);
        assert_eq!(set.memberships(-250.0)[Label::NVH.index()], 1.0);
        assert_eq!(set.memberships(0.0)[Label::Z.index()], 1.0);
    }

    #[test]
    fn shapes_reject_bad_breakpoints() {
        assert_eq!(Shape::from_breakpoints(&[1.0]), Err(ShapeError::Count(1)));
        assert!(matches!(
            Shape::from_breakpoints(&[10.0, 5.0, 20.0]),
            Err(ShapeError::NotIncreasing {
                previous: 10.0,
                next: 5.0
            })
        ));
        assert!(matches!(
            Shape::from_breakpoints(&[-1.0, 5.0]),
            Err(ShapeError::OutOfRange(_))
        ));
    }

    #[test]
    fn a_gap_between_labels_is_refused() {
        let err = MembershipSet::new([
            Shape::from_breakpoints(&[0.0, 0.0, 10.0]).unwrap(),
            Shape::from_breakpoints(&[0.0, 10.0, 20.0, 40.0]).unwrap(),
            Shape::from_breakpoints(&[25.0, 50.0, 75.0]).unwrap(),
            Shape::from_breakpoints(&[50.0, 75.0, 100.0]).unwrap(),
            Shape::from_breakpoints(&[75.0, 100.0]).unwrap(),
        ])
        .unwrap_err();
        assert!(matches!(err, MembershipError::SumNotOne { .. }), "{err}");
    }

    #[test]
    fn a_set_without_a_shoulder_is_refused() {
        let err = MembershipSet::new([
            Shape::from_breakpoints(&[0.0, 0.0, 10.0]).unwrap(),
            Shape::from_breakpoints(&[0.0, 10.0, 25.0, 50.0]).unwrap(),
            Shape::from_breakpoints(&[25.0, 50.0, 75.0]).unwrap(),
            Shape::from_breakpoints(&[50.0, 75.0, 100.0]).unwrap(),
            Shape::from_breakpoints(&[75.0, 100.0, 100.0, 120.0]).unwrap(),
        ])
        .unwrap_err();
        assert!(matches!(err, MembershipError::SumNotOne { .. }), "{err}");
    }
}
