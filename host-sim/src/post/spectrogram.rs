//! Short-time Fourier transform of a run-up signal: the seed's spectrogram ("waterfall"),
//! with speeds and frequencies normalised by the maximum speed.
//!
//! # Definitions
//!
//! - Frame `i` covers samples `start_i .. start_i + window` with `start_i = i * hop`; frames
//!   that would run past the end are not formed.
//! - Each frame is detrended: its straight line, least squares weighted by the window, is
//!   subtracted, which removes the static journal position and its slow drift. (An unweighted
//!   fit would pick up a slope from any oscillation over a non-integer number of periods and
//!   leak it into the lowest bins; the weighted one does not.) The frame is then multiplied
//!   by a periodic Hann window `w_j = (1 - cos(2 pi j / window)) / 2`, zero-padded to `nfft`
//!   samples and transformed.
//! - Amplitude `A_k = 2 |X_k| / sum_j w_j`, in the unit of the signal (m for displacements):
//!   a sine of amplitude `A` at a bin frequency reads `A`. Between bins the Hann window reads
//!   low by at most 15 % without padding; the default 4x zero padding reduces that to < 1 %.
//! - Frequency of bin `k`: `f_k = k * sample_rate / nfft / (max_speed_rpm / 60)` (the
//!   frequency normalised by the maximum speed, the seed's `f`).
//! - Frame speed: `f_Rot = speed(t_c) / max_speed_rpm` at the frame centre
//!   `t_c = t[start + (window - 1) / 2]` (linear interpolation between samples).
//! - Resolution: one bin of the unpadded transform, `sample_rate / window / (max_speed_rpm /
//!   60)` in `f`; two tones closer than about twice this are not separated, and the Hann main
//!   lobe reaches two such bins either side of a tone.

use realfft::RealFftPlanner;

use crate::SimError;

/// Settings of the short-time Fourier transform.
#[derive(Clone, Debug, PartialEq)]
pub struct StftOptions {
    /// Window length, samples. `None`: [`default_window`].
    pub window: Option<usize>,
    /// Step between frame starts, samples. `None`: chosen so that the run gives about
    /// `frames` frames (and never a gap between frames).
    pub hop: Option<usize>,
    /// Number of frames aimed at when `hop` is `None`.
    pub frames: usize,
    /// Zero padding factor: the transform length is the next power of two of
    /// `window * zero_padding`. It refines the frequency grid, not the resolution.
    pub zero_padding: usize,
    /// Highest normalised frequency `f` kept.
    pub f_max: f64,
}

impl Default for StftOptions {
    fn default() -> Self {
        Self {
            window: None,
            hop: None,
            frames: 200,
            zero_padding: 4,
            f_max: 1.25,
        }
    }
}

/// Default window length, samples, for `n` samples at `sample_rate` (Hz) of a run whose
/// maximum speed is `max_speed_hz` (rev/s).
///
/// The window duration is `T_w = sqrt(T / max_speed_hz)` with `T` the run duration. In the
/// seed's normalised units this balances the two smearings of a run-up spectrogram: the
/// frequency resolution `1 / (T_w max_speed_hz)` in `f` and the speed sweep `T_w / T` in
/// `f_Rot` across one window of a linear ramp. For the seed's 10 s ramp to 2500 rev/s it is
/// 63 ms: 0.0063 in both. The result is clamped to `16 ..= n`.
pub fn default_window(n: usize, sample_rate: f64, max_speed_hz: f64) -> usize {
    let duration = (n.saturating_sub(1)) as f64 / sample_rate;
    let t_w = (duration / max_speed_hz).sqrt();
    let w = (t_w * sample_rate).round();
    let w = if w.is_finite() && w > 0.0 {
        w as usize
    } else {
        n
    };
    w.clamp(16.min(n), n)
}

/// A spectrogram: one amplitude spectrum per frame, frames ordered in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrogram {
    /// Maximum speed used for normalisation, rpm.
    pub max_speed_rpm: f64,
    /// Sample rate of the signal, Hz.
    pub sample_rate_hz: f64,
    /// Window length, samples.
    pub window: usize,
    /// Step between frames, samples.
    pub hop: usize,
    /// Transform length (window plus zero padding), samples.
    pub nfft: usize,
    /// First sample of each frame.
    pub frame_start: Vec<usize>,
    /// Time at each frame centre, s.
    pub time_s: Vec<f64>,
    /// Normalised speed `f_Rot` at each frame centre.
    pub f_rot: Vec<f64>,
    /// Change of `f_Rot` across each frame (last sample minus first), the speed smearing of
    /// the frame.
    pub f_rot_sweep: Vec<f64>,
    /// Normalised frequency `f` of each bin, from 0 to at most [`StftOptions::f_max`].
    pub f: Vec<f64>,
    amplitude: Vec<f64>,
}

impl Spectrogram {
    /// Spectrogram of `signal` sampled at the uniformly spaced times `time` (s), with the spin
    /// speed `speed_rpm` at the same times, normalised by `max_speed_rpm`.
    pub fn compute(
        time: &[f64],
        speed_rpm: &[f64],
        signal: &[f64],
        max_speed_rpm: f64,
        opts: &StftOptions,
    ) -> Result<Self, SimError> {
        let n = signal.len();
        if time.len() != n || speed_rpm.len() != n {
            return Err(SimError::Numerics(format!(
                "spectrogram: {} times, {} speeds, {} signal samples",
                time.len(),
                speed_rpm.len(),
                n
            )));
        }
        if n < 4 {
            return Err(SimError::Numerics(format!(
                "spectrogram: {n} samples, need at least 4"
            )));
        }
        if !(max_speed_rpm.is_finite() && max_speed_rpm > 0.0) {
            return Err(SimError::config(
                "max_speed_rpm",
                format!("must be positive, rpm (got {max_speed_rpm})"),
            ));
        }
        if !(opts.f_max.is_finite() && opts.f_max > 0.0) {
            return Err(SimError::config("stft.f_max", "must be positive"));
        }
        let sample_rate_hz = (n - 1) as f64 / (time[n - 1] - time[0]);
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(SimError::Numerics(
                "spectrogram: time does not increase".into(),
            ));
        }
        let max_speed_hz = max_speed_rpm / 60.0;
        let frames_wanted = opts.frames.max(1);
        let mut window = opts
            .window
            .unwrap_or_else(|| default_window(n, sample_rate_hz, max_speed_hz))
            .clamp(4, n);
        let hop = match opts.hop {
            Some(h) => h.max(1),
            None => {
                let h = ((n - window) / (frames_wanted.max(2) - 1)).max(1);
                if opts.window.is_none() && h > window {
                    // Long runs: widen the window so the frames tile the run without gaps.
                    window = h.min(n);
                }
                h
            }
        };
        let nfft = (window * opts.zero_padding.max(1)).next_power_of_two();
        let n_bins = ((opts.f_max * max_speed_hz * nfft as f64 / sample_rate_hz).floor() as usize
            + 1)
        .min(nfft / 2 + 1);
        let hann: Vec<f64> = (0..window)
            .map(|j| 0.5 * (1.0 - (std::f64::consts::TAU * j as f64 / window as f64).cos()))
            .collect();
        let hann_sum: f64 = hann.iter().sum();
        let mut planner = RealFftPlanner::<f64>::new();
        let fft = planner.plan_fft_forward(nfft);
        let mut input = fft.make_input_vec();
        let mut output = fft.make_output_vec();
        let mut scratch = fft.make_scratch_vec();

        let n_frames = (n - window) / hop + 1;
        let mut spec = Self {
            max_speed_rpm,
            sample_rate_hz,
            window,
            hop,
            nfft,
            frame_start: Vec::with_capacity(n_frames),
            time_s: Vec::with_capacity(n_frames),
            f_rot: Vec::with_capacity(n_frames),
            f_rot_sweep: Vec::with_capacity(n_frames),
            f: (0..n_bins)
                .map(|k| k as f64 * sample_rate_hz / nfft as f64 / max_speed_hz)
                .collect(),
            amplitude: Vec::with_capacity(n_frames * n_bins),
        };
        // Detrending: x_j - (a + b (j - jc)), least squares weighted by the window. The
        // window's weights make the fitted line blind to oscillations (their weighted
        // projection on a line decays like the Hann sidelobes), so it removes the static
        // position and drift without leaking a ramp into the lowest bins.
        let jc = window as f64 / 2.0;
        let sw: f64 = hann_sum;
        let swjj: f64 = hann
            .iter()
            .enumerate()
            .map(|(j, w)| w * (j as f64 - jc).powi(2))
            .sum();
        let swj: f64 = hann
            .iter()
            .enumerate()
            .map(|(j, w)| w * (j as f64 - jc))
            .sum();
        for i in 0..n_frames {
            let start = i * hop;
            let seg = &signal[start..start + window];
            let swx: f64 = seg.iter().zip(&hann).map(|(v, w)| w * v).sum();
            let swjx: f64 = seg
                .iter()
                .zip(&hann)
                .enumerate()
                .map(|(j, (v, w))| w * (j as f64 - jc) * v)
                .sum();
            // Normal equations of the weighted fit (swj is ~0 by symmetry of the window).
            let det = sw * swjj - swj * swj;
            let slope = (sw * swjx - swj * swx) / det;
            let mean = (swx - slope * swj) / sw;
            input.iter_mut().for_each(|v| *v = 0.0);
            for (j, (v, w)) in seg.iter().zip(&hann).enumerate() {
                input[j] = (v - mean - slope * (j as f64 - jc)) * w;
            }
            fft.process_with_scratch(&mut input, &mut output, &mut scratch)
                .map_err(|e| SimError::Numerics(format!("spectrogram FFT: {e}")))?;
            spec.amplitude
                .extend(output[..n_bins].iter().enumerate().map(|(k, c)| {
                    let scale = if k == 0 { 1.0 } else { 2.0 };
                    scale * c.norm() / hann_sum
                }));
            let centre = start as f64 + (window - 1) as f64 / 2.0;
            spec.frame_start.push(start);
            spec.time_s.push(interpolate(time, centre));
            spec.f_rot
                .push(interpolate(speed_rpm, centre) / max_speed_rpm);
            spec.f_rot_sweep
                .push((speed_rpm[start + window - 1] - speed_rpm[start]) / max_speed_rpm);
        }
        Ok(spec)
    }

    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.frame_start.len()
    }

    /// Number of frequency bins per frame.
    pub fn n_bins(&self) -> usize {
        self.f.len()
    }

    /// All amplitudes, row-major (`n_frames` rows of `n_bins`), in the signal's unit.
    pub fn amplitude(&self) -> &[f64] {
        &self.amplitude
    }

    /// Amplitude spectrum of frame `i`, one value per bin of [`Spectrogram::f`].
    pub fn frame(&self, i: usize) -> &[f64] {
        let nb = self.n_bins();
        &self.amplitude[i * nb..(i + 1) * nb]
    }

    /// Frequency resolution in `f`: one bin of the unpadded transform,
    /// `sample_rate / window / (max_speed_rpm / 60)`.
    pub fn resolution_f(&self) -> f64 {
        self.sample_rate_hz / self.window as f64 / (self.max_speed_rpm / 60.0)
    }

    /// Window duration, s.
    pub fn window_s(&self) -> f64 {
        self.window as f64 / self.sample_rate_hz
    }

    /// Highest peak of frame `i` with `lo <= f <= hi`: `(f, amplitude)`, refined by a parabola
    /// through the highest bin and its neighbours. `None` if no bin lies in the range.
    pub fn peak_in(&self, i: usize, lo: f64, hi: f64) -> Option<(f64, f64)> {
        let a = self.frame(i);
        let df = self.f.get(1).copied().unwrap_or(1.0);
        let k_lo = (lo / df).ceil().max(0.0) as usize;
        let k_hi = ((hi / df).floor().max(-1.0) as isize).min(a.len() as isize - 1);
        if k_hi < k_lo as isize {
            return None;
        }
        let k_hi = k_hi as usize;
        let k = (k_lo..=k_hi).max_by(|&p, &q| a[p].total_cmp(&a[q]))?;
        if k == 0 || k + 1 >= a.len() {
            return Some((self.f[k], a[k]));
        }
        let (y0, y1, y2) = (a[k - 1], a[k], a[k + 1]);
        let den = y0 - 2.0 * y1 + y2;
        let delta = if den < 0.0 {
            (0.5 * (y0 - y2) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        let peak = y1 - 0.25 * (y0 - y2) * delta;
        Some(((k as f64 + delta) * df, peak.max(y1)))
    }
}

/// Linear interpolation of `v` at the fractional sample index `x` (clamped to the ends).
fn interpolate(v: &[f64], x: f64) -> f64 {
    let last = v.len() - 1;
    let x = x.clamp(0.0, last as f64);
    let i = (x.floor() as usize).min(last);
    if i == last {
        return v[last];
    }
    let r = x - i as f64;
    v[i] + r * (v[i + 1] - v[i])
}
