//! Per-frame measurements of a clip: level, band energies, band centroids,
//! zero-crossing rate and LPC formants, over a Hann window centred on each frame's time.

use std::sync::Arc;

use realfft::num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};

use super::DecodedAudio;
use super::frames::{frame_time_s, sample_at};
use super::lpc::FormantEstimator;
use super::params::{AudioFallbackParams, Bands, Denoise, Formants};

/// The level reported for digital silence, in dBFS.
pub(crate) const SILENCE_DBFS: f64 = -200.0;

/// What one analysis window holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FrameFeatures {
    /// Level of the window within the voice band, dBFS (full scale = 1.0): the RMS
    /// level scaled by the voice band's share of the window's power.
    pub level_dbfs: f64,
    /// Energy share of the low, mid and high bands (of their sum; all 0 in silence).
    pub band_share: [f64; 3],
    /// Spectral centroid of the low band in Hz, a proxy of the first formant (0 in silence).
    pub low_centroid_hz: f64,
    /// Spectral centroid of the mid band in Hz, a proxy of the second formant (0 in silence).
    pub mid_centroid_hz: f64,
    /// Zero crossings per second within the window.
    pub zero_crossings_per_s: f64,
    /// The first two formants (Hz) of the window's all-pole model; `None` in silence
    /// or when no stable model fits.
    pub formants: Option<(f64, f64)>,
}

/// The mean power spectrum of a clip's steady noise, in the extractor's bins.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct NoiseSpectrum {
    /// Mean power per bin.
    power: Vec<f64>,
    /// Its sum over the voice band.
    voice: f64,
}

/// Converts a mean square to dBFS.
pub(crate) fn mean_square_to_db(ms: f64) -> f64 {
    if ms > 0.0 {
        (10.0 * ms.log10()).max(SILENCE_DBFS)
    } else {
        SILENCE_DBFS
    }
}

/// The RMS level (dBFS) of `samples` over `[centre - half, centre + half]`, zeros outside.
pub(crate) fn level_dbfs(samples: &[f32], centre: i64, half: i64) -> f64 {
    let len = samples.len() as i64;
    let (lo, hi) = (
        (centre - half).clamp(0, len),
        (centre + half + 1).clamp(0, len),
    );
    let n = (2 * half + 1) as f64;
    let sum: f64 = samples[lo as usize..hi as usize]
        .iter()
        .map(|&s| f64::from(s) * f64::from(s))
        .sum();
    mean_square_to_db(sum / n)
}

/// The fewest frames worth a thread of their own in [`measure_frames`] (a few seconds).
const FRAMES_PER_THREAD: usize = 500;

/// The most threads [`measure_frames`] uses.
const MAX_THREADS: usize = 8;

/// Measures frames `0..n` of `audio` at `fps` with `params`' window, bands and
/// formants, less `noise` where given. Long clips are measured on several threads, one
/// extractor each on consecutive stretches of frames: a frame's measurement depends on
/// its window alone, so the result is the same on any number of threads.
pub(crate) fn measure_frames(
    audio: &DecodedAudio,
    params: &AudioFallbackParams,
    n: usize,
    fps: f64,
    noise: Option<(&NoiseSpectrum, &Denoise)>,
) -> Vec<FrameFeatures> {
    let measure = |frames: std::ops::Range<usize>| {
        let mut extractor = FeatureExtractor::for_params(audio.sample_rate, params);
        frames
            .map(|i| extractor.measure(&audio.samples, i, fps, noise))
            .collect::<Vec<_>>()
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |p| p.get())
        .min(MAX_THREADS)
        .min(n / FRAMES_PER_THREAD)
        .max(1);
    if threads == 1 {
        return measure(0..n);
    }
    let stretch = n.div_ceil(threads);
    let measure = &measure;
    std::thread::scope(|scope| {
        let parts: Vec<_> = (0..threads)
            .map(|t| scope.spawn(move || measure(t * stretch..((t + 1) * stretch).min(n))))
            .collect();
        parts
            .into_iter()
            .flat_map(|part| part.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    })
}

/// Measures every frame of a clip; owns its FFT plan and buffers.
pub(crate) struct FeatureExtractor {
    rate: u32,
    half: i64,
    window: Vec<f32>,
    fft: Arc<dyn RealToComplex<f32>>,
    input: Vec<f32>,
    spectrum: Vec<Complex<f32>>,
    scratch: Vec<Complex<f32>>,
    /// Bin ranges of the low, mid and high bands.
    band_bins: [(usize, usize); 3],
    /// Bin range of the voice band.
    voice_bins: (usize, usize),
    bin_hz: f64,
    power: Vec<f64>,
    lpc: FormantEstimator,
    min_f1_hz: f64,
    min_spacing_hz: f64,
}

impl FeatureExtractor {
    /// An extractor for audio at `rate` Hz with a window of `window_s` seconds, bands
    /// `bands` and formants estimated as `formants` says.
    pub(crate) fn new(
        rate: u32,
        window_s: f64,
        bands: &Bands,
        formants: &Formants,
    ) -> FeatureExtractor {
        let half = ((window_s * f64::from(rate) / 2.0).round() as i64).max(1);
        let n_win = (2 * half + 1) as usize;
        let n_fft = n_win.next_power_of_two();
        let window = (0..n_win)
            .map(|k| {
                let x = std::f64::consts::PI * 2.0 * (k as f64 + 0.5) / n_win as f64;
                (0.5 - 0.5 * x.cos()) as f32
            })
            .collect();
        let fft = RealFftPlanner::<f32>::new().plan_fft_forward(n_fft);
        let input = fft.make_input_vec();
        let spectrum = fft.make_output_vec();
        let scratch = fft.make_scratch_vec();
        let bin_hz = f64::from(rate) / n_fft as f64;
        let n_bins = spectrum.len();
        let to_bins = |(lo, hi): (f64, f64)| {
            let a = ((lo / bin_hz).ceil() as usize).min(n_bins);
            let b = ((hi / bin_hz).floor() as usize + 1).min(n_bins);
            (a, b.max(a))
        };
        let band_bins = [
            to_bins(bands.low_hz),
            to_bins(bands.mid_hz),
            to_bins(bands.high_hz),
        ];
        let voice_bins = to_bins(bands.voice_hz);
        let lpc = FormantEstimator::new(
            bin_hz,
            n_bins,
            rate,
            formants.max_hz.0,
            formants.order as usize,
            formants.pre_emphasis.0,
        );
        FeatureExtractor {
            power: vec![0.0; n_bins],
            lpc,
            min_f1_hz: formants.min_f1_hz.0,
            min_spacing_hz: formants.min_spacing_hz.0,
            rate,
            half,
            window,
            fft,
            input,
            spectrum,
            scratch,
            band_bins,
            voice_bins,
            bin_hz,
        }
    }

    /// An extractor for audio at `rate` Hz with `params`' window, bands and formants.
    pub(crate) fn for_params(rate: u32, params: &AudioFallbackParams) -> FeatureExtractor {
        FeatureExtractor::new(rate, params.window_s.0, &params.bands, &params.formants)
    }

    /// Measures the window centred on frame `i` at `fps`, less `noise` where given.
    pub(crate) fn measure(
        &mut self,
        samples: &[f32],
        i: usize,
        fps: f64,
        noise: Option<(&NoiseSpectrum, &Denoise)>,
    ) -> FrameFeatures {
        let (level, crossings) = self.load(samples, i, fps);
        self.features(level, crossings, noise)
    }

    /// The mean power spectrum of the windows centred on `frames` at `fps`: the clip's
    /// steady noise when they are its quietest; `None` when all are silent.
    pub(crate) fn noise_spectrum(
        &mut self,
        samples: &[f32],
        frames: &[usize],
        fps: f64,
    ) -> Option<NoiseSpectrum> {
        let mut power = vec![0.0; self.power.len()];
        let mut counted = 0usize;
        for &i in frames {
            if self.load(samples, i, fps).0 <= SILENCE_DBFS {
                continue;
            }
            counted += 1;
            for (sum, &p) in power.iter_mut().zip(&self.power) {
                *sum += p;
            }
        }
        if counted == 0 {
            return None;
        }
        power.iter_mut().for_each(|p| *p /= counted as f64);
        let voice = power[self.voice_bins.0..self.voice_bins.1].iter().sum();
        Some(NoiseSpectrum { power, voice })
    }

    /// Fills `self.power` with the spectrum of the window centred on frame `i` at
    /// `fps`; returns the window's RMS level (dBFS; the spectrum is not filled in
    /// silence) and its zero crossings per second.
    fn load(&mut self, samples: &[f32], i: usize, fps: f64) -> (f64, f64) {
        let centre = sample_at(frame_time_s(i, fps), self.rate);
        let level = level_dbfs(samples, centre, self.half);
        let len = samples.len() as i64;
        let start = centre - self.half;
        self.input.iter_mut().for_each(|x| *x = 0.0);
        // The window's samples inside the clip (outside it the input stays 0, which
        // counts no crossing).
        let lo = start.clamp(0, len);
        let hi = (start + self.window.len() as i64).clamp(lo, len);
        // (A window wholly past the end has lo = hi = len, and nothing inside.)
        let offset = if hi > lo { (lo - start) as usize } else { 0 };
        let inside = &samples[lo as usize..hi as usize];
        for ((x, &s), &w) in self.input[offset..]
            .iter_mut()
            .zip(inside)
            .zip(&self.window[offset..])
        {
            *x = s * w;
        }
        let mut crossings = 0usize;
        let mut previous: Option<bool> = None;
        for &s in inside.iter().filter(|&&s| s != 0.0) {
            let positive = s > 0.0;
            if previous.is_some_and(|p| p != positive) {
                crossings += 1;
            }
            previous = Some(positive);
        }
        let zero_crossings_per_s =
            crossings as f64 * f64::from(self.rate) / self.window.len() as f64;
        if level <= SILENCE_DBFS
            || self
                .fft
                .process_with_scratch(&mut self.input, &mut self.spectrum, &mut self.scratch)
                .is_err()
        {
            return (SILENCE_DBFS.min(level), zero_crossings_per_s);
        }
        let power = |c: &Complex<f32>| {
            f64::from(c.re) * f64::from(c.re) + f64::from(c.im) * f64::from(c.im)
        };
        for (p, c) in self.power.iter_mut().zip(&self.spectrum) {
            *p = power(c);
        }
        (level, zero_crossings_per_s)
    }

    /// The level within the voice band of the spectrum in `self.power`, of a window at
    /// RMS `level` (dBFS), less `noise`'s where given: the band's power less the
    /// noise's, as a whole (a sum over many bins varies little from frame to frame, so
    /// that a pause falls to the floor).
    fn voice_level(&self, level: f64, noise: Option<(&NoiseSpectrum, &Denoise)>) -> f64 {
        let total: f64 = self.power.iter().sum();
        let mut voice: f64 = self.power[self.voice_bins.0..self.voice_bins.1]
            .iter()
            .sum();
        if let Some((noise, d)) = noise {
            voice = (voice - noise.voice).max(d.level_floor.0 * voice);
        }
        if total > 0.0 && voice > 0.0 {
            (level + 10.0 * (voice / total).log10()).max(SILENCE_DBFS)
        } else {
            SILENCE_DBFS
        }
    }

    /// The measurements of the spectrum in `self.power`, of a window at `level` with
    /// `zero_crossings_per_s`, less `noise` where given.
    fn features(
        &mut self,
        level: f64,
        zero_crossings_per_s: f64,
        noise: Option<(&NoiseSpectrum, &Denoise)>,
    ) -> FrameFeatures {
        if level <= SILENCE_DBFS {
            return FrameFeatures {
                level_dbfs: level,
                band_share: [0.0; 3],
                low_centroid_hz: 0.0,
                mid_centroid_hz: 0.0,
                zero_crossings_per_s,
                formants: None,
            };
        }
        let level = self.voice_level(level, noise);
        if let Some((noise, d)) = noise {
            // Each bin's power less the noise's, for the spectrum's shape.
            for (p, &n) in self.power.iter_mut().zip(&noise.power) {
                *p = (*p - d.over_subtraction.0 * n).max(d.spectrum_floor.0 * *p);
            }
        }
        let mut band = [0.0f64; 3];
        let mut centroid = [0.0f64; 3];
        for (b, &(lo, hi)) in self.band_bins.iter().enumerate() {
            let mut weighted = 0.0;
            for (k, &p) in self.power.iter().enumerate().take(hi).skip(lo) {
                band[b] += p;
                weighted += p * k as f64 * self.bin_hz;
            }
            centroid[b] = if band[b] > 0.0 {
                weighted / band[b]
            } else {
                0.0
            };
        }
        let sum: f64 = band.iter().sum();
        let band_share = if sum > 0.0 {
            band.map(|e| e / sum)
        } else {
            [0.0; 3]
        };
        FrameFeatures {
            level_dbfs: level,
            band_share,
            low_centroid_hz: centroid[0],
            mid_centroid_hz: centroid[1],
            zero_crossings_per_s,
            formants: self
                .lpc
                .formants(&self.power, self.min_f1_hz, self.min_spacing_hz),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bands() -> Bands {
        Bands {
            low_hz: (100.0, 900.0),
            mid_hz: (900.0, 2800.0),
            high_hz: (3500.0, 10000.0),
            voice_hz: (20.0, 10000.0),
        }
    }

    fn formants() -> Formants {
        Formants {
            max_hz: crate::audio::params::Positive(4000.0),
            order: 10,
            pre_emphasis: crate::audio::params::Fraction(0.9),
            min_f1_hz: crate::audio::params::Positive(180.0),
            min_spacing_hz: crate::audio::params::Positive(150.0),
        }
    }

    fn tone(freq: f64, rate: u32, secs: f64, amp: f64) -> Vec<f32> {
        (0..(secs * f64::from(rate)) as usize)
            .map(|n| {
                (amp * (2.0 * std::f64::consts::PI * freq * n as f64 / f64::from(rate)).sin())
                    as f32
            })
            .collect()
    }

    #[test]
    fn a_tone_lands_in_its_band_at_its_level() {
        let rate = 16_000;
        let mut fx = FeatureExtractor::new(rate, 0.03, &bands(), &formants());
        let low = fx.measure(&tone(300.0, rate, 0.5, 0.5), 15, 60.0, None);
        // RMS of a 0.5 sine: 0.5/sqrt(2) → about -9 dBFS.
        assert!((low.level_dbfs - -9.03).abs() < 0.2, "{}", low.level_dbfs);
        assert!(low.band_share[0] > 0.95);
        assert!(
            (low.low_centroid_hz - 300.0).abs() < 30.0,
            "{}",
            low.low_centroid_hz
        );
        assert!((low.zero_crossings_per_s - 600.0).abs() < 60.0);
        let high = fx.measure(&tone(5000.0, rate, 0.5, 0.5), 15, 60.0, None);
        assert!(high.band_share[2] > 0.95);
    }

    #[test]
    fn the_noise_taken_out_leaves_a_pause_at_the_floor_and_a_tone_at_its_level() {
        let rate = 16_000;
        let mut white = crate::audio::white_noise(99);
        let mut noise = move || white() as f32 * 0.2;
        // 0.5 s of noise, then 0.5 s of a 300 Hz tone over it.
        let tone = tone(300.0, rate, 0.5, 0.5);
        let samples: Vec<f32> = (0..16_000)
            .map(|k| noise() + if k >= 8_000 { tone[k - 8_000] } else { 0.0 })
            .collect();
        let mut fx = FeatureExtractor::new(rate, 0.03, &bands(), &formants());
        let plain: Vec<_> = (0..100)
            .map(|i| fx.measure(&samples, i, 100.0, None))
            .collect();
        let quiet: Vec<usize> = (5..45).collect();
        let spectrum = fx.noise_spectrum(&samples, &quiet, 100.0).unwrap();
        let d = Denoise {
            clean_above_db: crate::audio::params::Positive(16.0),
            level_floor: crate::audio::params::Fraction(0.03),
            over_subtraction: crate::audio::params::NonNegative(1.0),
            spectrum_floor: crate::audio::params::Fraction(0.1),
        };
        let less: Vec<_> = (0..100)
            .map(|i| fx.measure(&samples, i, 100.0, Some((&spectrum, &d))))
            .collect();
        let (raw, with) = (plain[25].level_dbfs, plain[75].level_dbfs);
        // Measured again without the noise, a frame is what it was.
        assert_eq!(plain[75], fx.measure(&samples, 75, 100.0, None));
        // A pause: at the floor (15 dB under its own level), or near it.
        assert!(
            less[25].level_dbfs < raw - 10.0,
            "{raw} {}",
            less[25].level_dbfs
        );
        // The tone: its own level, about -9 dBFS, where the noise made it louder.
        let tone_less = less[75];
        assert!(
            (tone_less.level_dbfs - -9.03).abs() < 0.5,
            "{with} {}",
            tone_less.level_dbfs
        );
        assert!(tone_less.level_dbfs < with);
        let mut fresh = FeatureExtractor::new(rate, 0.03, &bands(), &formants());
        assert!(
            fresh
                .noise_spectrum(&[0.0; 1000], &[0, 1, 2], 100.0)
                .is_none()
        );
    }

    #[test]
    fn a_long_clip_measures_the_same_on_threads_as_on_one() {
        let rate = 16_000;
        let mut noise = crate::audio::white_noise(7);
        // 12 s of a tone under noise: 1200 frames at 100 fps, two threads' worth.
        let samples: Vec<f32> = tone(220.0, rate, 12.0, 0.3)
            .into_iter()
            .map(|s| s + noise() as f32 * 0.05)
            .collect();
        let audio = DecodedAudio {
            sample_rate: rate,
            samples,
            channels_in_source: 1,
        };
        let params = AudioFallbackParams::builtin();
        let n = 1200;
        let threaded = measure_frames(&audio, &params, n, 100.0, None);
        let mut fx = FeatureExtractor::for_params(rate, &params);
        let one: Vec<_> = (0..n)
            .map(|i| fx.measure(&audio.samples, i, 100.0, None))
            .collect();
        assert_eq!(threaded, one);
    }

    #[test]
    fn silence_and_edges_are_quiet_not_errors() {
        let mut fx = FeatureExtractor::new(8000, 0.03, &bands(), &formants());
        let f = fx.measure(&[0.0; 100], 0, 60.0, None);
        assert_eq!(f.level_dbfs, SILENCE_DBFS);
        assert_eq!(f.band_share, [0.0; 3]);
        // A frame past the end of the samples is silence.
        let f = fx.measure(&[0.5; 100], 100, 60.0, None);
        assert_eq!(f.level_dbfs, SILENCE_DBFS);
        assert!(fx.measure(&[], 0, 60.0, None).level_dbfs <= SILENCE_DBFS);
    }
}
