//! The audio-only fallback's noise gate: the clip's reference level and noise floor,
//! the gate that opens on speech and shuts fast at its end, and the offline refinement
//! of its open runs.

use super::features::{FrameFeatures, SILENCE_DBFS};
use super::frames::runs_where;
use super::smoothing::percentile;

/// The noise gate's state machine. Besides the levels, it shuts fast when the level
/// falls far below its recent peak (the end of a word, even in a reverberant room), and
/// then opens again only on a new onset: a rise above the lowest level since it shut.
pub(super) struct Gate {
    open_db: f64,
    close_db: f64,
    floor_dbfs: f64,
    hold_frames: usize,
    release_drop_db: f64,
    peak_decay_db: f64,
    reopen_rise_db: f64,
    open: bool,
    below_for: usize,
    peak: f64,
    trough: f64,
}

impl Gate {
    /// A shut gate that opens over `open_db` and closes under `close_db`, with `g`'s
    /// floor, hold, release and reopening, at `fps`.
    pub(super) fn new(g: &super::params::Gate, open_db: f64, close_db: f64, fps: f64) -> Gate {
        Gate {
            open_db,
            close_db,
            floor_dbfs: g.floor_dbfs,
            hold_frames: (g.hold_s.0 * fps).round() as usize,
            release_drop_db: g.release_drop_db.0,
            peak_decay_db: g.peak_decay_db_per_s.0 / fps,
            reopen_rise_db: g.reopen_rise_db.0,
            open: false,
            below_for: 0,
            peak: SILENCE_DBFS,
            trough: SILENCE_DBFS,
        }
    }

    /// Steps the gate by one frame of `level` (dBFS); whether it is open after it.
    pub(super) fn step(&mut self, level: f64) -> bool {
        if level <= self.floor_dbfs {
            self.open = false;
            self.trough = level;
        } else if !self.open {
            self.trough = self.trough.min(level);
            self.open = level > self.open_db && level >= self.trough + self.reopen_rise_db;
            self.below_for = 0;
            self.peak = level;
        } else {
            self.peak = level.max(self.peak - self.peak_decay_db);
            if level < self.peak - self.release_drop_db {
                self.open = false;
                self.trough = level;
            } else if level < self.close_db {
                self.below_for += 1;
                if self.below_for > self.hold_frames {
                    self.open = false;
                    self.trough = level;
                }
            } else {
                self.below_for = 0;
            }
        }
        self.open
    }
}

/// The gate's open runs, refined with what an offline analysis can see: runs that never
/// rise clearly above the open level are noise (shut), onsets move earlier over a rising
/// level just under the open level, and a run's quiet tail is shut.
pub(super) fn refine_runs(
    speaking: &mut [bool],
    levels: &[f64],
    open_db: f64,
    g: &super::params::Gate,
    fps: f64,
) {
    let n = speaking.len();
    let lead = (g.onset_lead_s.0 * fps).round() as usize;
    for (start, end) in runs_where(n, |i| speaking[i]) {
        let peak = levels[start..end]
            .iter()
            .copied()
            .fold(SILENCE_DBFS, f64::max);
        if g.min_peak_above_open_db.0 > 0.0 && peak < open_db + g.min_peak_above_open_db.0 {
            speaking[start..end].iter_mut().for_each(|s| *s = false);
            continue;
        }
        if g.offset_trim_db.0 > 0.0 {
            let mut e = end;
            while e > start + 1
                && levels[e - 1] < peak - g.offset_trim_db.0
                && levels[e - 1] < open_db + g.offset_trim_db.0
            {
                e -= 1;
                speaking[e] = false;
            }
        }
        let mut s = start;
        while s > 0
            && start - s < lead
            && !speaking[s - 1]
            && levels[s - 1] > open_db - g.onset_lead_db.0
            && levels[s - 1] <= levels[s]
        {
            s -= 1;
            speaking[s] = true;
        }
    }
}

/// The clip's reference level: the gate's `reference_percentile` of its audible
/// frames' `levels` (`None` when none is audible).
pub(super) fn reference_level(levels: &[f64], g: &super::params::Gate) -> Option<f64> {
    let audible: Vec<f64> = levels
        .iter()
        .copied()
        .filter(|&l| l > SILENCE_DBFS && l > g.floor_dbfs)
        .collect();
    percentile(&audible, g.reference_percentile.0)
}

/// Every frame's level.
pub(super) fn levels_of(features: &[FrameFeatures]) -> Vec<f64> {
    features.iter().map(|f| f.level_dbfs).collect()
}

/// The noise floor over every frame's `levels` (digital silence is no noise); one
/// too close to the reference is no floor but the speech itself (a clip without
/// pauses), and [`SILENCE_DBFS`] is returned.
pub(super) fn noise_floor(levels: &[f64], g: &super::params::Gate, reference: f64) -> f64 {
    percentile(levels, g.noise_percentile.0)
        .filter(|&l| l < reference - g.noise_within_db.0)
        .unwrap_or(SILENCE_DBFS)
}
