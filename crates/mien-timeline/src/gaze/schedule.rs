//! Building a gaze track's schedule once, from its keys and seed: cycles of a look at
//! the target followed by averted glances, joined by main-sequence saccades, and blinks.
//!
//! The schedule is built front to back from `t = 0`, so it depends only on the keys,
//! the seed and the model; sampling it at any `t` (in any order) is a lookup.

use super::model::GazeModel;
use super::rng::SplitMix64;

/// Where the eyes point, in degrees from straight at the viewer: yaw positive toward the
/// character's own left, pitch positive up.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Direction {
    /// Degrees toward the character's own left.
    pub yaw_deg: f64,
    /// Degrees up.
    pub pitch_deg: f64,
}

impl Direction {
    /// Straight at the viewer.
    pub const VIEWER: Direction = Direction {
        yaw_deg: 0.0,
        pitch_deg: 0.0,
    };

    fn offset(self, yaw_deg: f64, pitch_deg: f64) -> Direction {
        Direction {
            yaw_deg: self.yaw_deg + yaw_deg,
            pitch_deg: self.pitch_deg + pitch_deg,
        }
    }

    /// The angle (degrees) between two directions, as a saccade's amplitude.
    pub fn distance(self, other: Direction) -> f64 {
        (self.yaw_deg - other.yaw_deg).hypot(self.pitch_deg - other.pitch_deg)
    }

    fn lerp(self, to: Direction, s: f64) -> Direction {
        Direction {
            yaw_deg: self.yaw_deg + (to.yaw_deg - self.yaw_deg) * s,
            pitch_deg: self.pitch_deg + (to.pitch_deg - self.pitch_deg) * s,
        }
    }
}

/// One key as the schedule uses it: from `time_s`, a share `direct` (0..1) at `target`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduleKey {
    /// When the key starts.
    pub time_s: f64,
    /// The share of time at the target, 0..1.
    pub direct: f64,
    /// Where the target is.
    pub target: Direction,
}

/// What the eyes do during a segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Motion {
    /// Holding still.
    Fixation(Direction),
    /// Moving from one direction to another (minimum-jerk profile).
    Saccade(Direction, Direction),
}

/// One stretch of the schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Segment {
    pub(crate) start_s: f64,
    pub(crate) end_s: f64,
    pub(crate) motion: Motion,
    /// A fixation on the key's target.
    pub(crate) on_target: bool,
    /// The key in force.
    key: usize,
}

/// The eyes at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GazeSample {
    /// Where they point.
    pub direction: Direction,
    /// Whether they rest on the target (a fixation there; blinks do not interrupt it).
    pub on_target: bool,
    /// The index of the key in force.
    pub key: usize,
    /// How far a blink has closed the lids, 0..1.
    pub blink: f64,
}

impl GazeSample {
    /// Straight at the viewer, no blink: the eyes of a character without a gaze track.
    pub const AT_VIEWER: GazeSample = GazeSample {
        direction: Direction::VIEWER,
        on_target: true,
        key: 0,
        blink: 0.0,
    };
}

/// A whole track's schedule: gaze segments and blink start times.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Schedule {
    pub(crate) segments: Vec<Segment>,
    blinks: Vec<f64>,
    blink_close_s: f64,
    blink_closed_s: f64,
    blink_open_s: f64,
}

/// The minimum-jerk position profile: 0 at 0, 1 at 1, at rest at both ends.
fn minimum_jerk(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

impl Schedule {
    /// Builds the schedule of `keys` (in time order, at least one) for `seed`, far
    /// enough to cover `0..=end_s`.
    pub fn build(model: &GazeModel, seed: u64, keys: &[ScheduleKey], end_s: f64) -> Schedule {
        let mut builder = Builder {
            model,
            rng: SplitMix64::new(seed, 1),
            segments: Vec::new(),
            at: keys.first().map_or(Direction::VIEWER, |k| k.target),
        };
        // Each key's span (to the next key, the last one's to end_s) is cut into whole
        // cycles, so the share over a key's span is its `direct` exactly; past end_s
        // the last key in force goes on for one more long cycle's worth.
        let end_s = end_s.max(0.0);
        let mut t = 0.0;
        for (k, key) in keys.iter().enumerate() {
            let span_end = keys.get(k + 1).map_or(end_s, |n| n.time_s.min(end_s));
            if span_end <= t {
                continue;
            }
            for len in builder.cycle_lengths(key.direct, span_end - t) {
                let end = (t + len).min(span_end);
                builder.cycle(t, end, *key, k);
                t = end;
            }
            t = span_end;
        }
        if let Some(k) = keys.iter().rposition(|key| key.time_s <= end_s).or(Some(0))
            && let Some(key) = keys.get(k)
        {
            let tail = model.cycle_max_s.max(model.cycle_s(key.direct));
            for len in builder.cycle_lengths(key.direct, tail) {
                builder.cycle(t, t + len, *key, k);
                t += len;
            }
        }
        let end_s = t;
        let mut blinks = Vec::new();
        let mut rng = SplitMix64::new(seed, 2);
        let spread = (model.blink_mean_interval_s - model.blink_min_interval_s).max(0.0);
        let mut b = rng.range(0.0, model.blink_mean_interval_s);
        while b < end_s {
            blinks.push(b);
            b += model.blink_min_interval_s - spread * (1.0 - rng.unit()).ln();
        }
        Schedule {
            segments: builder.segments,
            blinks,
            blink_close_s: model.blink_close_s,
            blink_closed_s: model.blink_closed_s,
            blink_open_s: model.blink_open_s,
        }
    }

    /// The eyes at `t` (before the schedule: its start; after it: its end, held).
    pub fn sample(&self, t: f64) -> GazeSample {
        let mut out = GazeSample {
            blink: self.blink(t),
            ..GazeSample::default()
        };
        let i = self
            .segments
            .partition_point(|s| s.start_s <= t)
            .saturating_sub(1);
        let Some(seg) = self.segments.get(i) else {
            return out;
        };
        out.key = seg.key;
        out.on_target = seg.on_target;
        out.direction = match seg.motion {
            Motion::Fixation(d) => d,
            Motion::Saccade(from, to) => {
                let s = (t - seg.start_s) / (seg.end_s - seg.start_s);
                from.lerp(to, minimum_jerk(s))
            }
        };
        out
    }

    /// How far the lids are closed by a blink at `t`, 0..1.
    fn blink(&self, t: f64) -> f64 {
        let i = self.blinks.partition_point(|&b| b <= t);
        let Some(&start) = i.checked_sub(1).and_then(|i| self.blinks.get(i)) else {
            return 0.0;
        };
        let dt = t - start;
        let closed = self.blink_close_s + self.blink_closed_s;
        if dt < self.blink_close_s {
            smoothstep(dt / self.blink_close_s)
        } else if dt < closed {
            1.0
        } else if dt < closed + self.blink_open_s {
            1.0 - smoothstep((dt - closed) / self.blink_open_s)
        } else {
            0.0
        }
    }
}

/// Builds segments cycle by cycle.
struct Builder<'a> {
    model: &'a GazeModel,
    rng: SplitMix64,
    segments: Vec<Segment>,
    /// Where the eyes are at the end of the last segment.
    at: Direction,
}

impl Builder<'_> {
    fn push(&mut self, start_s: f64, end_s: f64, motion: Motion, on_target: bool, key: usize) {
        if end_s > start_s {
            self.segments.push(Segment {
                start_s,
                end_s,
                motion,
                on_target,
                key,
            });
            self.at = match motion {
                Motion::Fixation(d) | Motion::Saccade(_, d) => d,
            };
        }
    }

    /// The lengths of the cycles that fill a span of `span_s` at share `direct`: as
    /// many as keep each between the shortest that fits a look and a glance and the
    /// longest that keeps the share within the window's error, with seeded jitter.
    fn cycle_lengths(&mut self, direct: f64, span_s: f64) -> Vec<f64> {
        let m = self.model;
        let d = direct.clamp(0.0, 1.0);
        let shortest = if d > 0.0 && d < 1.0 {
            (m.min_away_s / (1.0 - d)).max(m.min_direct_s / d)
        } else {
            m.min_away_s
        };
        let longest = m.cycle_s(d).max(shortest);
        let most = ((span_s / shortest).ceil() as usize).max(1);
        let wanted = (span_s / (longest * (1.0 - m.cycle_jitter))).ceil() as usize;
        let count = wanted.clamp(1, most);
        let weights: Vec<f64> = (0..count)
            .map(|_| 1.0 - m.cycle_jitter * self.rng.unit())
            .collect();
        // Each gets the shortest length and a seeded share of the rest, so none is
        // shorter than `shortest` nor (by the count) longer than `longest`; a span
        // that does not hold `count` of the shortest is cut evenly (each a little
        // shorter than the shortest, never longer).
        if span_s < shortest * count as f64 {
            return vec![span_s / count as f64; count];
        }
        let total: f64 = weights.iter().sum();
        let rest = span_s - shortest * count as f64;
        weights
            .iter()
            .map(|w| shortest + rest * w / total)
            .collect()
    }

    /// One cycle from `t` to `end`: a look at the target, then the time away.
    fn cycle(&mut self, t: f64, end: f64, key: ScheduleKey, k: usize) {
        let m = self.model;
        let d = key.direct.clamp(0.0, 1.0);
        let len = end - t;
        let mut direct_len = d * len;
        if d > 0.0 && d < 1.0 && len - direct_len < 0.5 * m.min_away_s {
            // Too short to look away and back.
            direct_len = if d >= 0.5 || len < m.min_away_s {
                len
            } else {
                0.0
            };
        }
        if direct_len > 0.0 {
            let mut start = t;
            let amplitude = self.at.distance(key.target);
            if amplitude > 1e-9 {
                let saccade = m.saccade_s(amplitude).min(direct_len);
                self.push(
                    t,
                    t + saccade,
                    Motion::Saccade(self.at, key.target),
                    false,
                    k,
                );
                start = t + saccade;
            }
            self.push(start, t + direct_len, Motion::Fixation(key.target), true, k);
        }
        if direct_len < len {
            self.away(t + direct_len, end, key.target, d > 0.0, k);
        }
    }

    /// Averted glances from `a` to `b` around `target`, back on it at `b` when `back`.
    fn away(&mut self, a: f64, b: f64, target: Direction, back: bool, k: usize) {
        let m = self.model;
        let len = b - a;
        let mut n = ((len / m.glance_fixation_max_s).ceil() as usize).max(1);
        let mut points: Vec<Direction> = (0..n).map(|_| self.glance(target)).collect();
        let weights: Vec<f64> = (0..n).map(|_| self.rng.range(0.6, 1.4)).collect();
        let mut scale = 1.0;
        loop {
            let pts: Vec<Direction> = points
                .iter()
                .map(|p| {
                    target.offset(
                        (p.yaw_deg - target.yaw_deg) * scale,
                        (p.pitch_deg - target.pitch_deg) * scale,
                    )
                })
                .collect();
            if self.segments.is_empty() {
                // The track starts looking away: already there, not coming from the target.
                self.at = pts[0];
            }
            let mut path = vec![self.at];
            path.extend(&pts);
            if back {
                path.push(target);
            }
            let saccades: Vec<f64> = path
                .windows(2)
                .map(|w| m.saccade_s(w[0].distance(w[1])))
                .collect();
            let moving: f64 = saccades.iter().sum();
            let w: f64 = weights[..n].iter().sum();
            let still = len - moving;
            let fixations: Vec<f64> = weights[..n].iter().map(|x| still * x / w).collect();
            if fixations.iter().all(|&f| f >= m.min_fixation_s) {
                let mut t = a;
                for (i, p) in pts.iter().enumerate() {
                    let from = self.at;
                    self.push(t, t + saccades[i], Motion::Saccade(from, *p), false, k);
                    t += saccades[i];
                    let end = if i + 1 == n && !back {
                        b
                    } else {
                        t + fixations[i]
                    };
                    self.push(t, end, Motion::Fixation(*p), false, k);
                    t = end;
                }
                if back {
                    let from = self.at;
                    self.push(t, b, Motion::Saccade(from, target), false, k);
                }
                return;
            }
            if n > 1 {
                n -= 1;
                points.truncate(n);
            } else if scale > 0.05 {
                scale *= 0.5;
            } else {
                // Too short to move at all: hold a small offset (never the target itself).
                let p = target.offset(m.glance_min_deg * 0.1, 0.0);
                self.push(a, b, Motion::Fixation(p), false, k);
                return;
            }
        }
    }

    /// A seeded averted point around `target`.
    fn glance(&mut self, target: Direction) -> Direction {
        let m = self.model;
        let amplitude = self.rng.range(m.glance_min_deg, m.glance_max_deg);
        let angle = self.rng.range(0.0, std::f64::consts::FRAC_PI_2);
        let side = if self.rng.unit() < 0.5 { 1.0 } else { -1.0 };
        let up = if self.rng.unit() < m.glance_down_share {
            -1.0
        } else {
            1.0
        };
        target.offset(
            side * amplitude * angle.cos(),
            up * amplitude * angle.sin() * m.glance_vertical_scale,
        )
    }
}
