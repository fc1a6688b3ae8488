//! The seed's figures of merit (its Table 1 and Fig. 14) from a spectrogram of the horizontal
//! motion: synchronous resonance, onset and frequency of oil whip, envelope amplitude.
//!
//! # Per-frame quantities ([`FrameSeries`])
//!
//! With `r` the spectrogram's frequency resolution ([`Spectrogram::resolution_f`]) and `s` the
//! speed sweep across the frame ([`Spectrogram::f_rot_sweep`]):
//!
//! - **1x amplitude**: the highest spectrum peak within `|f - f_Rot| <= r/2 + |s|/2` (the
//!   synchronous line, allowing for the speed change inside the frame), m.
//! - **Subsynchronous amplitude and frequency**: the highest peak in the band
//!   `max(band_low_f, 2r) < f < min(band_high_ratio * f_Rot, f_Rot - 2r - |s|/2)`, which keeps
//!   clear of the static offset (DC) and of the Hann main lobe of the 1x line. Zero (and the
//!   frequency NaN) where the band is empty, i.e. at low speed.
//! - **Envelope amplitude** `s_x = (max x - min x) / 2` over the frame's samples: half the
//!   distance between the upper and lower envelopes, synchronous and subsynchronous motion
//!   together (the seed's Fig. 14), m.
//!
//! # Figures ([`FiguresOfMerit`])
//!
//! - `synchronous_resonance_f_rot`: `f_Rot` of the highest 1x amplitude, refined by a parabola
//!   through that frame and its neighbours; `None` if the 1x amplitude does not fall to
//!   1/√2 of that peak (its half-power level) on both sides within the run (no resonance
//!   inside the speed range, e.g. a response still rising at the top speed).
//! - `whip_threshold`: [`WhipCriterion::threshold`] if set, else
//!   [`WhipCriterion::threshold_ratio`] times the highest 1x amplitude of the run, m.
//! - `whip_onset_f_rot`: the first frame whose subsynchronous amplitude exceeds the threshold
//!   and from which it stays above it in at least [`WhipCriterion::persistence`] of the
//!   remaining frames, with at least [`WhipCriterion::min_tail`] of the run remaining; the
//!   `f_Rot` at which the threshold is crossed is interpolated linearly from the previous
//!   frame. `None` if no frame qualifies (no whip, or whip that dies out before the end).
//! - `whip_frequency_f`: median of the subsynchronous peak frequency over the onset frame and
//!   the following frames above the threshold, five frames at most.
//! - `max_amplitude`: the highest `s_x`, m; `max_amplitude_f_rot` its frame's `f_Rot`.

use serde::Serialize;

use super::spectrogram::Spectrogram;

/// How subsynchronous motion (oil whirl/whip) is separated and when it counts as whip.
#[derive(Clone, Debug, PartialEq)]
pub struct WhipCriterion {
    /// Threshold on the subsynchronous amplitude as a fraction of the highest 1x amplitude of
    /// the run (used when `threshold` is `None`). Default 0.2: whip in turbochargers reaches
    /// the size of the unbalance resonance, while the 1x line's Hann sidelobes stay below
    /// 0.03 of it.
    pub threshold_ratio: f64,
    /// Absolute threshold on the subsynchronous amplitude, m (e.g. a fraction of the bearing
    /// clearance); overrides `threshold_ratio`.
    pub threshold: Option<f64>,
    /// Fraction of the frames from the onset to the end of the run that must be above the
    /// threshold. Default 0.9: brief dropouts do not move the onset.
    pub persistence: f64,
    /// Fraction of all frames that must remain from the onset to the end. Default 0.05: a
    /// blip in the last frames is not an onset.
    pub min_tail: f64,
    /// Lower edge of the subsynchronous band in `f`. Default 0.05.
    pub band_low_f: f64,
    /// Upper edge of the subsynchronous band as a fraction of `f_Rot`. Default 0.9.
    pub band_high_ratio: f64,
}

impl Default for WhipCriterion {
    fn default() -> Self {
        Self {
            threshold_ratio: 0.2,
            threshold: None,
            persistence: 0.9,
            min_tail: 0.05,
            band_low_f: 0.05,
            band_high_ratio: 0.9,
        }
    }
}

impl WhipCriterion {
    /// The subsynchronous band `(lo, hi)` in `f` for frame `i` of `spec` (may be empty,
    /// `lo >= hi`).
    pub fn band(&self, spec: &Spectrogram, i: usize) -> (f64, f64) {
        let r = spec.resolution_f();
        let f_rot = spec.f_rot[i];
        let lo = self.band_low_f.max(2.0 * r);
        let hi =
            (self.band_high_ratio * f_rot).min(f_rot - 2.0 * r - 0.5 * spec.f_rot_sweep[i].abs());
        (lo, hi)
    }
}

/// Half-width in `f` of the window around `f = f_Rot` searched for the 1x line in frame `i`.
pub fn synchronous_half_width(spec: &Spectrogram, i: usize) -> f64 {
    0.5 * spec.resolution_f() + 0.5 * spec.f_rot_sweep[i].abs()
}

/// Per-frame series of a run-up, one entry per spectrogram frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameSeries {
    /// Frame-centre time, s.
    pub time_s: Vec<f64>,
    /// Frame-centre normalised speed `f_Rot`.
    pub f_rot: Vec<f64>,
    /// Amplitude of the synchronous (1x) line, m.
    pub amplitude_1x: Vec<f64>,
    /// Highest subsynchronous amplitude, m (0 where the band is empty).
    pub amplitude_sub: Vec<f64>,
    /// Normalised frequency `f` of that peak (NaN where the band is empty).
    pub frequency_sub: Vec<f64>,
    /// Envelope amplitude `s_x = (max - min) / 2` of the signal over the frame, m.
    pub envelope: Vec<f64>,
}

impl FrameSeries {
    /// The series of `signal` (the samples `spec` was computed from) over the frames of
    /// `spec`, with the subsynchronous band of `crit`.
    pub fn new(spec: &Spectrogram, signal: &[f64], crit: &WhipCriterion) -> Self {
        let n = spec.n_frames();
        let mut s = Self {
            time_s: spec.time_s.clone(),
            f_rot: spec.f_rot.clone(),
            amplitude_1x: Vec::with_capacity(n),
            amplitude_sub: Vec::with_capacity(n),
            frequency_sub: Vec::with_capacity(n),
            envelope: envelope_amplitude(signal, &spec.frame_start, spec.window),
        };
        for i in 0..n {
            let f_rot = spec.f_rot[i];
            let hw = synchronous_half_width(spec, i);
            let a1 = spec
                .peak_in(i, f_rot - hw, f_rot + hw)
                .map_or(0.0, |(_, a)| a);
            s.amplitude_1x.push(a1);
            let (lo, hi) = crit.band(spec, i);
            let (f, a) = if lo < hi {
                spec.peak_in(i, lo, hi).unwrap_or((f64::NAN, 0.0))
            } else {
                (f64::NAN, 0.0)
            };
            s.amplitude_sub.push(a);
            s.frequency_sub.push(f);
        }
        s
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.f_rot.len()
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.f_rot.is_empty()
    }
}

/// Envelope amplitude `(max - min) / 2` of `signal` over the frames starting at `starts`,
/// `window` samples each (cut at the end of the signal).
pub fn envelope_amplitude(signal: &[f64], starts: &[usize], window: usize) -> Vec<f64> {
    starts
        .iter()
        .map(|&s| {
            let seg = &signal[s.min(signal.len())..(s + window).min(signal.len())];
            let (lo, hi) = seg
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                });
            if hi >= lo { 0.5 * (hi - lo) } else { 0.0 }
        })
        .collect()
}

/// The seed's figures of merit of one run (definitions in the [module docs](self)).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FiguresOfMerit {
    /// `f_Rot` of the synchronous resonance (peak of the 1x amplitude).
    pub synchronous_resonance_f_rot: Option<f64>,
    /// 1x amplitude at the synchronous resonance, m.
    pub synchronous_resonance_amplitude: Option<f64>,
    /// `f_Rot` from which subsynchronous motion stays above the threshold (oil whip onset).
    pub whip_onset_f_rot: Option<f64>,
    /// Dominant subsynchronous frequency at the onset, normalised by the maximum speed.
    pub whip_frequency_f: Option<f64>,
    /// Threshold used for the onset, m.
    pub whip_threshold: f64,
    /// Highest envelope amplitude `s_x`, m.
    pub max_amplitude: f64,
    /// `f_Rot` of the highest envelope amplitude.
    pub max_amplitude_f_rot: Option<f64>,
}

/// Number of frames from the onset over which the whip frequency is taken (median).
const WHIP_FREQUENCY_FRAMES: usize = 5;

impl FiguresOfMerit {
    /// Figures of `series` with the whip criterion `crit`.
    pub fn new(series: &FrameSeries, crit: &WhipCriterion) -> Self {
        let n = series.len();
        let argmax = |v: &[f64]| {
            (0..v.len())
                .filter(|&i| v[i].is_finite())
                .max_by(|&p, &q| v[p].total_cmp(&v[q]))
        };
        let (res_f, res_a, max_1x) = match argmax(&series.amplitude_1x) {
            Some(k) => {
                let a = series.amplitude_1x[k];
                // A resonance is a peak with both half-power points (1/√2 of the peak) inside
                // the run: a 1x amplitude still rising at the end of the range is not one.
                let half_power = a * core::f64::consts::FRAC_1_SQRT_2;
                let drops = |v: &[f64]| v.iter().any(|&x| x <= half_power);
                if k == 0
                    || k + 1 >= n
                    || !drops(&series.amplitude_1x[..k])
                    || !drops(&series.amplitude_1x[k + 1..])
                {
                    (None, None, a)
                } else {
                    let f = parabola_vertex(
                        [series.f_rot[k - 1], series.f_rot[k], series.f_rot[k + 1]],
                        [series.amplitude_1x[k - 1], a, series.amplitude_1x[k + 1]],
                    );
                    (Some(f), Some(a), a)
                }
            }
            None => (None, None, 0.0),
        };
        let threshold = crit.threshold.unwrap_or(crit.threshold_ratio * max_1x);
        let above: Vec<bool> = series
            .amplitude_sub
            .iter()
            .map(|&a| a > threshold)
            .collect();
        let min_tail = ((crit.min_tail * n as f64).ceil() as usize).max(1);
        let mut count_from = vec![0usize; n + 1];
        for i in (0..n).rev() {
            count_from[i] = count_from[i + 1] + usize::from(above[i]);
        }
        let onset = (0..n).find(|&i| {
            let tail = n - i;
            above[i] && tail >= min_tail && count_from[i] as f64 >= crit.persistence * tail as f64
        });
        let (onset_f, whip_f) = match onset {
            Some(i) => {
                let f_on = if i == 0 {
                    series.f_rot[0]
                } else {
                    let (a0, a1) = (series.amplitude_sub[i - 1], series.amplitude_sub[i]);
                    let r = ((threshold - a0) / (a1 - a0)).clamp(0.0, 1.0);
                    series.f_rot[i - 1] + r * (series.f_rot[i] - series.f_rot[i - 1])
                };
                let mut fs: Vec<f64> = (i..n)
                    .filter(|&j| above[j] && series.frequency_sub[j].is_finite())
                    .take(WHIP_FREQUENCY_FRAMES)
                    .map(|j| series.frequency_sub[j])
                    .collect();
                fs.sort_by(f64::total_cmp);
                let median = match fs.len() {
                    0 => None,
                    m if m % 2 == 1 => Some(fs[m / 2]),
                    m => Some(0.5 * (fs[m / 2 - 1] + fs[m / 2])),
                };
                (Some(f_on), median)
            }
            None => (None, None),
        };
        let (max_amp, max_amp_f) = match argmax(&series.envelope) {
            Some(k) => (series.envelope[k], Some(series.f_rot[k])),
            None => (0.0, None),
        };
        Self {
            synchronous_resonance_f_rot: res_f,
            synchronous_resonance_amplitude: res_a,
            whip_onset_f_rot: onset_f,
            whip_frequency_f: whip_f,
            whip_threshold: threshold,
            max_amplitude: max_amp,
            max_amplitude_f_rot: max_amp_f,
        }
    }
}

/// Abscissa of the vertex of the parabola through three points, clamped to their range; the
/// middle abscissa if the points are collinear or the parabola opens upwards.
fn parabola_vertex(x: [f64; 3], y: [f64; 3]) -> f64 {
    let (d0, d2) = (x[1] - x[0], x[1] - x[2]);
    let num = d0 * d0 * (y[1] - y[2]) - d2 * d2 * (y[1] - y[0]);
    let den = d0 * (y[1] - y[2]) - d2 * (y[1] - y[0]);
    if den.abs() <= f64::EPSILON * (num.abs() + 1e-300) || !den.is_finite() {
        return x[1];
    }
    let v = x[1] - 0.5 * num / den;
    let (lo, hi) = (x[0].min(x[2]), x[0].max(x[2]));
    if v.is_finite() { v.clamp(lo, hi) } else { x[1] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parabola_vertex_of_a_parabola() {
        // y = -(x - 0.3)^2 sampled unevenly.
        let x = [0.2, 0.27, 0.41];
        let y = x.map(|v: f64| -(v - 0.3).powi(2));
        assert!((parabola_vertex(x, y) - 0.3).abs() < 1e-12);
        // Flat: the middle point.
        assert_eq!(parabola_vertex([0.0, 1.0, 2.0], [1.0, 1.0, 1.0]), 1.0);
    }

    fn series_with_1x(a: Vec<f64>) -> FrameSeries {
        let n = a.len();
        FrameSeries {
            time_s: (0..n).map(|i| i as f64).collect(),
            f_rot: (0..n).map(|i| (i + 1) as f64 / n as f64).collect(),
            amplitude_1x: a,
            amplitude_sub: vec![0.0; n],
            frequency_sub: vec![f64::NAN; n],
            envelope: vec![0.0; n],
        }
    }

    /// A resonance needs its half-power points inside the run: a peak one frame before the
    /// end of a rising response is none; a peak falling below 1/√2 on both sides is one.
    #[test]
    fn resonance_needs_both_half_power_points() {
        let crit = WhipCriterion::default();
        let rising = series_with_1x(vec![1.0, 2.0, 3.0, 4.0, 5.0, 4.9]);
        assert_eq!(
            FiguresOfMerit::new(&rising, &crit).synchronous_resonance_f_rot,
            None
        );
        let peak = series_with_1x(vec![1.0, 2.0, 5.0, 2.0, 1.0, 1.0]);
        let f = FiguresOfMerit::new(&peak, &crit).synchronous_resonance_f_rot;
        assert!((f.unwrap() - 0.5).abs() < 1e-12, "{f:?}");
    }

    #[test]
    fn envelope_of_a_step_signal() {
        let x = [0.0, 1.0, -1.0, 3.0, 3.0, 3.0];
        assert_eq!(envelope_amplitude(&x, &[0, 3], 3), vec![1.0, 0.0]);
    }
}
