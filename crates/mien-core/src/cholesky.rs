//! A dense Cholesky factorisation for the fit's regularised normal equations.
//!
//! Why not a crate: the system `(AᵀWA + λI) x = AᵀWy + λx₀` is symmetric and,
//! with λ > 0, positive definite, and it has a few hundred unknowns at most (one
//! per rule). That is exactly what Cholesky solves stably in some forty lines,
//! so mien-core keeps its three dependencies instead of pulling in a linear-algebra
//! library for one call.

/// A lower-triangular factor `L` of a symmetric positive-definite matrix `M = L·Lᵀ`.
#[derive(Debug, Clone, PartialEq)]
pub struct Cholesky {
    n: usize,
    /// Row-major, full n×n; only the lower triangle is used.
    l: Vec<f64>,
}

impl Cholesky {
    /// Factors the n×n row-major matrix `m` (only its lower triangle is read).
    /// `None` when it is not positive definite (a pivot ≤ 0 or not finite).
    pub fn factor(n: usize, m: &[f64]) -> Option<Cholesky> {
        assert_eq!(m.len(), n * n, "an n×n matrix");
        let mut l = vec![0.0; n * n];
        for j in 0..n {
            let mut d = m[j * n + j];
            for k in 0..j {
                d -= l[j * n + k] * l[j * n + k];
            }
            if !(d > 0.0 && d.is_finite()) {
                return None;
            }
            let d = d.sqrt();
            l[j * n + j] = d;
            for i in j + 1..n {
                let mut s = m[i * n + j];
                for k in 0..j {
                    s -= l[i * n + k] * l[j * n + k];
                }
                l[i * n + j] = s / d;
            }
        }
        Some(Cholesky { n, l })
    }

    /// Solves `M x = b` by forward and back substitution.
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.n;
        assert_eq!(b.len(), n, "a right-hand side of n values");
        let mut y = b.to_vec();
        for i in 0..n {
            for k in 0..i {
                y[i] -= self.l[i * n + k] * y[k];
            }
            y[i] /= self.l[i * n + i];
        }
        for i in (0..n).rev() {
            for k in i + 1..n {
                y[i] -= self.l[k * n + i] * y[k];
            }
            y[i] /= self.l[i * n + i];
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_known_system() {
        // M = [[4, 12, -16], [12, 37, -43], [-16, -43, 98]] = L Lᵀ with L = [[2,0,0],[6,1,0],[-8,5,3]].
        let m = [4.0, 12.0, -16.0, 12.0, 37.0, -43.0, -16.0, -43.0, 98.0];
        let c = Cholesky::factor(3, &m).unwrap();
        assert_eq!(c.l, vec![2.0, 0.0, 0.0, 6.0, 1.0, 0.0, -8.0, 5.0, 3.0]);
        let x = [1.0, -2.0, 0.5];
        let b: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| m[i * 3 + j] * x[j]).sum())
            .collect();
        for (got, want) in c.solve(&b).iter().zip(x) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
    }

    #[test]
    fn refuses_matrices_that_are_not_positive_definite() {
        assert!(Cholesky::factor(2, &[1.0, 2.0, 2.0, 1.0]).is_none());
        assert!(Cholesky::factor(1, &[0.0]).is_none());
        assert!(Cholesky::factor(1, &[f64::NAN]).is_none());
    }

    #[test]
    fn random_spd_systems_round_trip() {
        // A deterministic pseudo-random A; M = AᵀA + I is positive definite.
        let n = 12;
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % 2000) as f64 / 1000.0 - 1.0
        };
        let a: Vec<f64> = (0..n * n).map(|_| next()).collect();
        let mut m = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                m[i * n + j] = (0..n).map(|k| a[k * n + i] * a[k * n + j]).sum::<f64>()
                    + if i == j { 1.0 } else { 0.0 };
            }
        }
        let x: Vec<f64> = (0..n).map(|_| next() * 50.0).collect();
        let b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| m[i * n + j] * x[j]).sum())
            .collect();
        let got = Cholesky::factor(n, &m).unwrap().solve(&b);
        for (g, w) in got.iter().zip(&x) {
            assert!((g - w).abs() < 1e-9, "{g} vs {w}");
        }
    }
}
