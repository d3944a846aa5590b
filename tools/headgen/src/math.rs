//! Small numeric helpers: smooth weights, curves sampled by x, and 2-D polygon distances.

use glam::{Vec2, Vec3};

/// Hermite smoothstep from 0 at `e0` to 1 at `e1` (either order), clamped outside.
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Compact bump: 1 at distance 0, falling smoothly to exactly 0 at distance `r` and beyond.
pub fn bump(d: f32, r: f32) -> f32 {
    let d = d.abs();
    if d >= r {
        return 0.0;
    }
    let u = 1.0 - (d / r) * (d / r);
    u * u
}

/// Compact elliptical bump around the origin with radii `rx` and `ry`.
pub fn ellipse_bump(dx: f32, dy: f32, rx: f32, ry: f32) -> f32 {
    bump(((dx / rx).powi(2) + (dy / ry).powi(2)).sqrt(), 1.0)
}

/// Linear interpolation.
pub fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

/// A polyline sampled by its x coordinate (points sorted by ascending x).
#[derive(Clone, Debug)]
pub struct Curve {
    pts: Vec<Vec3>,
}

impl Curve {
    /// Builds a curve from points in any order; they are sorted by x.
    pub fn new(mut pts: Vec<Vec3>) -> Self {
        pts.sort_by(|a, b| a.x.total_cmp(&b.x));
        Curve { pts }
    }

    /// The smallest x of the curve.
    pub fn x_min(&self) -> f32 {
        self.pts[0].x
    }

    /// The largest x of the curve.
    pub fn x_max(&self) -> f32 {
        self.pts[self.pts.len() - 1].x
    }

    /// The point at `x`, interpolated linearly; `x` is clamped to the curve's range.
    pub fn at(&self, x: f32) -> Vec3 {
        let x = x.clamp(self.x_min(), self.x_max());
        for w in self.pts.windows(2) {
            if x <= w[1].x {
                let span = w[1].x - w[0].x;
                let t = if span > 0.0 { (x - w[0].x) / span } else { 0.0 };
                return w[0].lerp(w[1], t);
            }
        }
        self.pts[self.pts.len() - 1]
    }

    /// The points, sorted by x.
    pub fn points(&self) -> &[Vec3] {
        &self.pts
    }
}

/// Distance from `p` to a closed polygon in the plane; 0 inside it.
pub fn polygon_distance(p: Vec2, poly: &[Vec2]) -> f32 {
    let n = poly.len();
    let mut inside = false;
    let mut best = f32::INFINITY;
    for i in 0..n {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        if (a.y > p.y) != (b.y > p.y) {
            let xc = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < xc {
                inside = !inside;
            }
        }
        let ab = b - a;
        let t = ((p - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
        best = best.min((a + ab * t - p).length());
    }
    if inside { 0.0 } else { best }
}

/// Mirrors a vector across the mid-sagittal plane (x → −x).
pub fn mirror(v: Vec3) -> Vec3 {
    Vec3::new(-v.x, v.y, v.z)
}

/// Converts an sRGB-encoded channel in 0..1 to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}
