//! Uniform white noise from a fixed linear congruential sequence: the same samples on
//! every run, for the analyses' unit tests, the accuracy test and the benchmark (which
//! include this file by its path).

/// Uniform white noise in -0.5..0.5 from the sequence started at `seed`.
pub fn white_noise(mut seed: u32) -> impl FnMut() -> f64 {
    move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        f64::from(seed >> 8) / f64::from(1u32 << 24) - 0.5
    }
}
