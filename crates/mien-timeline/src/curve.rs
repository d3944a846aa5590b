//! Keyframed curves of one or more values, eased between keys, sampled at any time.

use crate::document::Ease;

/// Keys at strictly increasing times, each with `width` values.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    width: usize,
    times: Vec<f64>,
    eases: Vec<Ease>,
    values: Vec<f64>,
}

impl Curve {
    /// An empty curve of `width` values per key.
    pub fn new(width: usize) -> Curve {
        Curve {
            width,
            times: Vec::new(),
            eases: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Appends a key; `time_s` must be after the last key's (the loader checks it).
    pub fn push(&mut self, time_s: f64, ease: Ease, values: &[f64]) {
        debug_assert_eq!(values.len(), self.width);
        self.times.push(time_s);
        self.eases.push(ease);
        self.values.extend_from_slice(values);
    }

    /// Drops every key at or after `time_s`.
    pub fn truncate_from(&mut self, time_s: f64) {
        let keep = self.times.partition_point(|&t| t < time_s);
        self.times.truncate(keep);
        self.eases.truncate(keep);
        self.values.truncate(keep * self.width);
    }

    /// The number of values per key.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The number of keys.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether the curve has no key.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The time of the last key.
    pub fn end_s(&self) -> Option<f64> {
        self.times.last().copied()
    }

    fn key(&self, i: usize) -> &[f64] {
        &self.values[i * self.width..(i + 1) * self.width]
    }

    /// Writes the curve's values at `t` into `out` (`width` values). Before the first
    /// key and after the last the curve holds. `cursor` is a hint of where the last
    /// call was (sequential playback finds its segment at once); any value is fine
    /// and the result does not depend on it.
    pub fn sample(&self, t: f64, cursor: &mut usize, out: &mut [f64]) {
        let n = self.times.len();
        if n == 0 {
            out.iter_mut().for_each(|v| *v = 0.0);
            return;
        }
        if t <= self.times[0] || n == 1 {
            out.copy_from_slice(self.key(0));
            return;
        }
        if t >= self.times[n - 1] {
            out.copy_from_slice(self.key(n - 1));
            return;
        }
        // The segment [k-1, k) holding t.
        let hint = *cursor;
        let k = if hint >= 1 && hint < n && self.times[hint - 1] <= t && t < self.times[hint] {
            hint
        } else if hint + 1 < n && hint >= 1 && self.times[hint] <= t && t < self.times[hint + 1] {
            hint + 1
        } else {
            self.times.partition_point(|&time| time <= t)
        };
        *cursor = k;
        let (t0, t1) = (self.times[k - 1], self.times[k]);
        let u = (t - t0) / (t1 - t0);
        let (a, b) = (self.key(k - 1), self.key(k));
        match self.eases[k] {
            Ease::Hold => out.copy_from_slice(a),
            Ease::Linear => lerp(a, b, u, out),
            Ease::Smooth => lerp(a, b, u * u * (3.0 - 2.0 * u), out),
            Ease::Cubic => {
                let before = if k >= 2 { self.key(k - 2) } else { a };
                let after = if k + 1 < n { self.key(k + 1) } else { b };
                for i in 0..self.width {
                    out[i] = catmull_rom(before[i], a[i], b[i], after[i], u);
                }
            }
        }
    }
}

fn lerp(a: &[f64], b: &[f64], u: f64, out: &mut [f64]) {
    for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
        *o = x + (y - x) * u;
    }
}

/// The uniform Catmull-Rom curve through `p1` (u = 0) and `p2` (u = 1).
fn catmull_rom(p0: f64, p1: f64, p2: f64, p3: f64, u: f64) -> f64 {
    let u2 = u * u;
    let u3 = u2 * u;
    0.5 * (2.0 * p1
        + (-p0 + p2) * u
        + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2
        + (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * u3)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(keys: &[(f64, Ease, f64)]) -> Curve {
        let mut c = Curve::new(1);
        for &(t, e, v) in keys {
            c.push(t, e, &[v]);
        }
        c
    }

    fn at(c: &Curve, t: f64) -> f64 {
        let mut out = [0.0];
        c.sample(t, &mut 0, &mut out);
        out[0]
    }

    #[test]
    fn each_ease() {
        let c = curve(&[
            (0.0, Ease::Linear, 0.0),
            (1.0, Ease::Linear, 10.0),
            (2.0, Ease::Hold, 20.0),
            (3.0, Ease::Smooth, 0.0),
        ]);
        assert_eq!(at(&c, -1.0), 0.0);
        assert_eq!(at(&c, 0.5), 5.0);
        assert_eq!(at(&c, 1.5), 10.0, "hold keeps the previous value");
        assert_eq!(at(&c, 2.0), 20.0);
        assert_eq!(at(&c, 2.5), 10.0);
        assert!(at(&c, 2.25) > 15.0, "smooth starts slowly");
        assert_eq!(at(&c, 9.0), 0.0);
        let cubic = curve(&[
            (0.0, Ease::Linear, 0.0),
            (1.0, Ease::Cubic, 10.0),
            (2.0, Ease::Cubic, 10.0),
        ]);
        assert_eq!(at(&cubic, 1.0), 10.0);
        assert!(
            at(&cubic, 1.5) > 10.0,
            "Catmull-Rom overshoots a little past a rising key"
        );
    }

    #[test]
    fn cursor_and_random_access_agree() {
        let c = curve(&[
            (0.0, Ease::Linear, 1.0),
            (0.3, Ease::Smooth, 5.0),
            (0.7, Ease::Cubic, -2.0),
            (1.2, Ease::Linear, 3.0),
        ]);
        let mut cursor = 0;
        for i in 0..=90 {
            let t = i as f64 / 60.0;
            let mut seq = [0.0];
            c.sample(t, &mut cursor, &mut seq);
            let mut random = [0.0];
            c.sample(t, &mut 7, &mut random);
            assert_eq!(seq[0].to_bits(), random[0].to_bits(), "at {t}");
        }
    }

    #[test]
    fn truncating_drops_later_keys() {
        let mut c = curve(&[
            (0.0, Ease::Linear, 1.0),
            (1.0, Ease::Linear, 2.0),
            (2.0, Ease::Linear, 3.0),
        ]);
        c.truncate_from(1.0);
        assert_eq!(c.len(), 1);
        assert_eq!(at(&c, 5.0), 1.0);
    }
}
