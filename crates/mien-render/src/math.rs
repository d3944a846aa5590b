//! The little linear algebra the renderer needs: column-major 4×4 matrices,
//! 3-vectors and bounding boxes.

/// A 3-vector.
pub(crate) type Vec3 = [f32; 3];
/// A column-major 4×4 matrix, as glTF and WGSL store them.
pub(crate) type Mat4 = [[f32; 4]; 4];

/// The identity matrix.
pub(crate) const IDENTITY: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// `a + b`.
pub(crate) fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b`.
pub(crate) fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a · s`.
pub(crate) fn scale(a: Vec3, s: f32) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// The cross product `a × b`.
pub(crate) fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The dot product `a · b`.
pub(crate) fn dot(a: Vec3, b: Vec3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a` scaled to unit length, or `fallback` when it has none.
pub(crate) fn normalize_or(a: Vec3, fallback: Vec3) -> Vec3 {
    let length = dot(a, a).sqrt();
    if length > 1e-20 && length.is_finite() {
        scale(a, 1.0 / length)
    } else {
        fallback
    }
}

/// The product `a · b`.
pub(crate) fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut out = [[0.0; 4]; 4];
    for (c, column) in out.iter_mut().enumerate() {
        for (r, value) in column.iter_mut().enumerate() {
            *value = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

/// The point `p` transformed by `m` (w = 1, no projection).
pub(crate) fn transform_point(m: &Mat4, p: Vec3) -> Vec3 {
    let mut out = [m[3][0], m[3][1], m[3][2]];
    for (k, value) in out.iter_mut().enumerate() {
        *value += m[0][k] * p[0] + m[1][k] * p[1] + m[2][k] * p[2];
    }
    out
}

/// The direction `d` transformed by the linear part of `m`.
pub(crate) fn transform_vector(m: &Mat4, d: Vec3) -> Vec3 {
    let mut out = [0.0; 3];
    for (k, value) in out.iter_mut().enumerate() {
        *value = m[0][k] * d[0] + m[1][k] * d[1] + m[2][k] * d[2];
    }
    out
}

/// The matrix that transforms normals for `m`: the inverse transpose of its
/// linear part (as a 4×4 with no translation), scaled to keep a uniformly
/// scaled normal's length (so that normal deltas keep theirs relative to the
/// rest normal), and the linear part's determinant.
pub(crate) fn normal_matrix(m: &Mat4) -> (Mat4, f32) {
    let column = |c: usize| [m[c][0], m[c][1], m[c][2]];
    let (a0, a1, a2) = (column(0), column(1), column(2));
    // The inverse transpose of a 3×3 matrix with columns a0, a1, a2 has the
    // columns a1×a2, a2×a0, a0×a1 divided by the determinant.
    let det = dot(a0, cross(a1, a2));
    // cbrt(|det|) / det: the inverse transpose times the scale of a uniform scaling.
    let inv = if det.abs() > 1e-30 {
        det.abs().cbrt() / det
    } else {
        0.0
    };
    let mut out = IDENTITY;
    for (c, v) in [cross(a1, a2), cross(a2, a0), cross(a0, a1)]
        .into_iter()
        .enumerate()
    {
        out[c] = [v[0] * inv, v[1] * inv, v[2] * inv, 0.0];
    }
    (out, det)
}

/// A right-handed view matrix for an eye at `eye` looking along `forward` with `up`.
pub(crate) fn look_to(eye: Vec3, forward: Vec3, up: Vec3) -> Mat4 {
    let (s, u, f) = view_axes(forward, up);
    [
        [s[0], u[0], -f[0], 0.0],
        [s[1], u[1], -f[1], 0.0],
        [s[2], u[2], -f[2], 0.0],
        [-dot(s, eye), -dot(u, eye), dot(f, eye), 1.0],
    ]
}

/// The view's axes in world space for a camera looking along `forward` with `up`
/// above it: the image's right, its up and the forward direction, all unit length.
pub(crate) fn view_axes(forward: Vec3, up: Vec3) -> (Vec3, Vec3, Vec3) {
    let f = normalize_or(forward, [0.0, 0.0, -1.0]);
    let s = normalize_or(cross(f, up), [1.0, 0.0, 0.0]);
    (s, cross(s, f), f)
}

/// A right-handed perspective projection with depth 0..1 (wgpu's clip space).
pub(crate) fn perspective(fov_y: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fov_y / 2.0).tan();
    let range = far / (near - far);
    [
        [f / aspect, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, range, -1.0],
        [0.0, 0.0, range * near, 0.0],
    ]
}

/// An axis-aligned bounding box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The smallest corner.
    pub min: [f32; 3],
    /// The largest corner.
    pub max: [f32; 3],
}

impl Bounds {
    /// A box that holds nothing; growing it by a point gives that point.
    pub const EMPTY: Bounds = Bounds {
        min: [f32::INFINITY; 3],
        max: [f32::NEG_INFINITY; 3],
    };

    /// Grows the box to hold `p` (non-finite points are ignored).
    pub fn grow(&mut self, p: [f32; 3]) {
        if p.iter().all(|v| v.is_finite()) {
            for (k, v) in p.into_iter().enumerate() {
                self.min[k] = self.min[k].min(v);
                self.max[k] = self.max[k].max(v);
            }
        }
    }

    /// Grows the box to hold `other`.
    pub fn union(&mut self, other: &Bounds) {
        if !other.is_empty() {
            self.grow(other.min);
            self.grow(other.max);
        }
    }

    /// Whether the box holds no point.
    pub fn is_empty(&self) -> bool {
        (0..3).any(|k| self.min[k] > self.max[k])
    }

    /// The box's centre.
    pub fn centre(&self) -> [f32; 3] {
        [0, 1, 2].map(|k| (self.min[k] + self.max[k]) / 2.0)
    }

    /// Half the box's size along each axis.
    pub fn half_extent(&self) -> [f32; 3] {
        [0, 1, 2].map(|k| (self.max[k] - self.min[k]) / 2.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_matrix_of_a_scale_is_its_inverse_times_its_mean_scale() {
        let m = [
            [2.0, 0.0, 0.0, 0.0],
            [0.0, 4.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
            [5.0, 6.0, 7.0, 1.0],
        ];
        let (n, det) = normal_matrix(&m);
        assert_eq!(det, -8.0);
        // The inverse (0.5, 0.25, −1) times cbrt(8) = 2.
        assert_eq!(transform_vector(&n, [1.0, 1.0, 1.0]), [1.0, 0.5, -2.0]);
        let uniform = [
            [3.0, 0.0, 0.0, 0.0],
            [0.0, 3.0, 0.0, 0.0],
            [0.0, 0.0, 3.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let (n, _) = normal_matrix(&uniform);
        let d = transform_vector(&n, [0.0, 0.25, 0.0]);
        assert!(
            (d[1] - 0.25).abs() < 1e-6,
            "a uniform scale keeps a normal delta's length: {d:?}"
        );
    }

    #[test]
    fn look_to_along_minus_z_is_a_translation() {
        let v = look_to([1.0, 2.0, 3.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]);
        assert_eq!(transform_point(&v, [1.0, 2.0, 0.0]), [0.0, 0.0, -3.0]);
    }
}
