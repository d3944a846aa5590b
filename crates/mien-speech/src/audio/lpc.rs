//! Formant estimates by selective linear prediction: an all-pole model fitted to the
//! power spectrum below a cut-off, whose envelope peaks are the formants.
//!
//! The autocorrelation of the band-limited signal is the inverse cosine transform of
//! the pre-emphasised power spectrum's bins below the cut-off (Makhoul 1975), so one
//! FFT per frame serves both the band energies and the formants, at any sample rate.
//! The predictor comes from Levinson–Durbin; its envelope `1 / |A(e^jθ)|²` is sampled
//! on a fixed grid (by one small real FFT of the predictor's coefficients, which gives
//! `A` on exactly that grid) and its first peaks above a floor are F1 and F2.

use std::sync::Arc;

use realfft::num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};

/// The all-pole formant estimator for one FFT size and cut-off; owns its tables.
pub(crate) struct FormantEstimator {
    /// Number of spectrum bins used (below the cut-off).
    bins: usize,
    /// The pre-emphasis weight of each bin.
    emphasis: Vec<f64>,
    /// `cos(π j k / bins)` for lag `j` and bin `k`, row-major by lag.
    lag_cos: Vec<f64>,
    /// Frequency (Hz) of each envelope grid point.
    grid_hz: Vec<f64>,
    /// The real FFT of length `2 * GRID_POINTS` that samples `A` on the grid.
    grid_fft: Arc<dyn RealToComplex<f64>>,
    /// Its input (the predictor, zero-padded), output and scratch.
    grid_in: Vec<f64>,
    grid_out: Vec<Complex<f64>>,
    grid_scratch: Vec<Complex<f64>>,
    order: usize,
    /// Scratch: autocorrelation, predictor, envelope.
    r: Vec<f64>,
    a: Vec<f64>,
    tmp: Vec<f64>,
    env: Vec<f64>,
}

/// Points of the envelope grid between 0 Hz and the cut-off.
const GRID_POINTS: usize = 200;

impl FormantEstimator {
    /// An estimator for spectra with bins `bin_hz` apart and `n_bins` bins, fitting
    /// `order` poles to the band below `max_hz` with pre-emphasis `pre_emphasis`
    /// (0: none; 0.97 is the usual first-difference filter at the source rate `rate`).
    pub(crate) fn new(
        bin_hz: f64,
        n_bins: usize,
        rate: u32,
        max_hz: f64,
        order: usize,
        pre_emphasis: f64,
    ) -> FormantEstimator {
        let cut = (max_hz.min(f64::from(rate) / 2.0) / bin_hz).floor() as usize;
        let bins = cut.clamp(1, n_bins.max(1));
        let order = order.clamp(2, 40);
        let emphasis = (0..bins)
            .map(|k| {
                let w = 2.0 * std::f64::consts::PI * k as f64 * bin_hz / f64::from(rate);
                1.0 + pre_emphasis * pre_emphasis - 2.0 * pre_emphasis * w.cos()
            })
            .collect();
        let lag_cos = (0..=order)
            .flat_map(|j| {
                (0..bins)
                    .map(move |k| (std::f64::consts::PI * j as f64 * k as f64 / bins as f64).cos())
            })
            .collect();
        let top_hz = bins as f64 * bin_hz;
        let grid_hz: Vec<f64> = (0..GRID_POINTS)
            .map(|g| top_hz * g as f64 / GRID_POINTS as f64)
            .collect();
        // Grid point g is θ = π g / GRID_POINTS = 2π g / (2 GRID_POINTS): bin g of a
        // real FFT of that length.
        let grid_fft = RealFftPlanner::<f64>::new().plan_fft_forward(2 * GRID_POINTS);
        let grid_in = grid_fft.make_input_vec();
        let grid_out = grid_fft.make_output_vec();
        let grid_scratch = grid_fft.make_scratch_vec();
        FormantEstimator {
            bins,
            emphasis,
            lag_cos,
            grid_hz,
            grid_fft,
            grid_in,
            grid_out,
            grid_scratch,
            order,
            r: vec![0.0; order + 1],
            a: vec![0.0; order + 1],
            tmp: vec![0.0; order + 1],
            env: vec![0.0; GRID_POINTS],
        }
    }

    /// F1 and F2 in Hz from the power of each spectrum bin: the first envelope peak at
    /// or above `min_f1_hz`, and the next one at least `min_spacing_hz` above it (F2 is
    /// F1 when the two merge into one peak). `None` when the spectrum is empty or the
    /// model is unstable.
    pub(crate) fn formants(
        &mut self,
        power: &[f64],
        min_f1_hz: f64,
        min_spacing_hz: f64,
    ) -> Option<(f64, f64)> {
        let bins = self.bins.min(power.len());
        if bins < 2 {
            return None;
        }
        for j in 0..=self.order {
            let row = &self.lag_cos[j * self.bins..j * self.bins + bins];
            self.r[j] = power[..bins]
                .iter()
                .zip(&self.emphasis)
                .zip(row)
                .map(|((p, e), c)| p * e * c)
                .sum();
        }
        if !(self.r[0] > 0.0 && self.r[0].is_finite()) {
            return None;
        }
        // A little lag windowing (white-noise correction) keeps the recursion stable.
        self.r[0] *= 1.0 + 1e-6;
        if !levinson(&self.r, &mut self.a, &mut self.tmp) {
            return None;
        }
        self.grid_in.iter_mut().for_each(|x| *x = 0.0);
        self.grid_in[..=self.order].copy_from_slice(&self.a);
        if self
            .grid_fft
            .process_with_scratch(
                &mut self.grid_in,
                &mut self.grid_out,
                &mut self.grid_scratch,
            )
            .is_err()
        {
            return None;
        }
        for (e, c) in self.env.iter_mut().zip(&self.grid_out) {
            *e = 1.0 / (c.re * c.re + c.im * c.im).max(1e-30);
        }
        let mut peaks = (1..GRID_POINTS - 1)
            .filter(|&g| self.env[g] > self.env[g - 1] && self.env[g] >= self.env[g + 1])
            .map(|g| self.grid_hz[g])
            .filter(|&hz| hz >= min_f1_hz);
        let f1 = peaks.next()?;
        let f2 = peaks.find(|&hz| hz >= f1 + min_spacing_hz).unwrap_or(f1);
        Some((f1, f2))
    }
}

/// Levinson–Durbin: the predictor `a` (a[0] = 1) of autocorrelation `r`; false when a
/// reflection coefficient reaches 1 (no stable model).
fn levinson(r: &[f64], a: &mut [f64], tmp: &mut [f64]) -> bool {
    let p = r.len() - 1;
    a.iter_mut().for_each(|x| *x = 0.0);
    a[0] = 1.0;
    let mut err = r[0];
    for i in 1..=p {
        let acc: f64 = (0..i).map(|j| a[j] * r[i - j]).sum();
        let k = -acc / err;
        if !k.is_finite() || k.abs() >= 1.0 {
            return false;
        }
        tmp[..=i].copy_from_slice(&a[..=i]);
        for j in 1..i {
            a[j] = tmp[j] + k * tmp[i - j];
        }
        a[i] = k;
        err *= 1.0 - k * k;
        if err <= 0.0 {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The power spectrum of two resonances at `f1` and `f2` over a sloping source.
    fn vowel_power(bin_hz: f64, n: usize, f1: f64, f2: f64) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let f = k as f64 * bin_hz;
                let res = |fm: f64, bw: f64| 1.0 / (1.0 + ((f - fm) / bw).powi(2));
                (res(f1, 60.0) + 0.5 * res(f2, 90.0) + 0.05 * res(2900.0, 150.0))
                    / (1.0 + f / 500.0)
            })
            .collect()
    }

    #[test]
    fn finds_the_two_formants_of_a_vowel_envelope() {
        let bin_hz = 22_050.0 / 1024.0;
        let mut est = FormantEstimator::new(bin_hz, 513, 22_050, 4000.0, 10, 0.9);
        for (f1, f2) in [(750.0, 1250.0), (300.0, 2200.0), (500.0, 1000.0)] {
            let (e1, e2) = est
                .formants(&vowel_power(bin_hz, 513, f1, f2), 180.0, 150.0)
                .unwrap();
            assert!((e1 - f1).abs() < 80.0, "F1 {e1} for {f1}");
            assert!((e2 - f2).abs() < 150.0, "F2 {e2} for {f2}");
        }
    }

    #[test]
    fn empty_or_silent_spectra_give_nothing() {
        let mut est = FormantEstimator::new(20.0, 100, 8000, 4000.0, 10, 0.97);
        assert_eq!(est.formants(&[0.0; 100], 180.0, 150.0), None);
        assert_eq!(est.formants(&[], 180.0, 150.0), None);
        assert_eq!(est.formants(&[f64::NAN; 100], 180.0, 150.0), None);
    }
}
