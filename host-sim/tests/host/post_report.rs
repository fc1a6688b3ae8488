//! Post-processing of a synthetic run-up with known answers (tests/support/synthetic_run.rs)
//! through the library (`post::report`). The command line (`whirl report`) on the same run:
//! tests/cli/report.rs.

use crate::support::synthetic_run::{
    A_RES, A_WHIP, DURATION, RESONANCE, RESONANCE_WIDTH, SAMPLE_RATE, WHIP_F, WHIP_ON,
    max_speed_hz, remove, synthetic_run,
};
use whirl_sim::post::{self, ReportOptions};

/// The documented default window: sqrt(run duration / max speed in rev/s), in samples.
fn expected_window() -> usize {
    ((DURATION / max_speed_hz()).sqrt() * SAMPLE_RATE).round() as usize
}

#[test]
fn synthetic_run_up_gives_the_seed_figures() {
    let dir = synthetic_run("lib");
    let opts = ReportOptions {
        plots: false,
        ..ReportOptions::default()
    };
    let s = post::report(&dir, &opts).unwrap();
    let f = &s.figures;
    assert_eq!(s.stft.window_samples, expected_window());
    let n = (DURATION * SAMPLE_RATE) as usize + 1;
    // Resolution of the STFT, from the window: in speed, a frame spans window / n of the ramp;
    // in frequency, one bin of the unpadded transform is 1 / (T_w * max speed).
    let window_f_rot = expected_window() as f64 / n as f64;
    let hop_f_rot = s.stft.hop_samples as f64 / n as f64;
    let resolution_f = SAMPLE_RATE / expected_window() as f64 / max_speed_hz();
    assert!((s.stft.resolution_f - resolution_f).abs() < 1e-12);

    // The 1x amplitude is a window average of a symmetric peak, so its maximum sits at the
    // resonance to within half a window (the speed span a frame averages over).
    let tol_resonance = 0.5 * window_f_rot;
    let res = f.synchronous_resonance_f_rot.unwrap();
    assert!(
        (res - RESONANCE).abs() <= tol_resonance,
        "resonance at {res}"
    );
    // Window averaging lowers the peak: the Lorentzian drops by 1/(1 + (w/2/width)^2) at the
    // window's edges, the Hann weights average that to less than half of the drop.
    let drop = 1.0 - 1.0 / (1.0 + (0.5 * window_f_rot / RESONANCE_WIDTH).powi(2));
    let a_res = f.synchronous_resonance_amplitude.unwrap();
    assert!(
        a_res <= A_RES * 1.01 && a_res >= A_RES * (1.0 - 0.5 * drop - 0.01),
        "{a_res}"
    );

    // Onset: a frame reads the whip once its window overlaps the switch-on, fully once it is
    // inside; the threshold crossing lies within half a window of the switch-on, plus one
    // frame step for the interpolation between frames.
    let tol_onset = 0.5 * window_f_rot + hop_f_rot;
    let onset = f.whip_onset_f_rot.unwrap();
    assert!(
        (onset - WHIP_ON).abs() <= tol_onset,
        "onset at {onset}, tol {tol_onset}"
    );
    // The default threshold is 0.2 of the highest 1x amplitude.
    assert!((f.whip_threshold - 0.2 * a_res).abs() < 1e-15);
    // Frequency: within half a resolution bin (the peak is refined on the padded grid).
    let whip_f = f.whip_frequency_f.unwrap();
    assert!(
        (whip_f - WHIP_F).abs() <= 0.5 * resolution_f,
        "whip at f = {whip_f}"
    );

    // Maximum envelope amplitude: at resonance, where the whip is off. The resonance is
    // sampled at 67 samples per period (crest missed by < 0.11 %) and the amplitude changes
    // by < 0.1 % within one period, so the frame's (max - min) / 2 is A_RES within 1 %.
    const RTOL_MAX_AMPLITUDE: f64 = 0.01;
    assert!(
        (f.max_amplitude - A_RES).abs() <= RTOL_MAX_AMPLITUDE * A_RES,
        "max amplitude {}",
        f.max_amplitude
    );
    // Every frame containing the peak reads nearly the same maximum: within one window.
    let at = f.max_amplitude_f_rot.unwrap();
    assert!(
        (at - RESONANCE).abs() <= window_f_rot + hop_f_rot,
        "max at {at}"
    );

    // run.json is carried over, unknown keys included; films and their extremes are there.
    assert_eq!(s.run.steps, Some(4321));
    assert_eq!(s.run.film_solves, Some(98765));
    assert_eq!(s.run.extra["integrator"], "synthetic");
    assert_eq!(s.film_extremes.len(), 2);
    let fmin = s.film_extremes["tso"].fmin_min;
    assert!((fmin - (1.0 - 0.6)).abs() < 1e-3, "{fmin}");
    for name in [
        "timeseries.npy",
        "columns.txt",
        "spectrogram.npy",
        "frames.csv",
        "summary.json",
    ] {
        assert!(dir.join(name).is_file(), "{name}");
    }
    remove(&dir);
}

#[test]
fn without_whip_the_onset_is_null() {
    // The same run with the whip threshold above anything subsynchronous: no onset.
    let dir = synthetic_run("nowhip");
    let mut opts = ReportOptions {
        plots: false,
        ..ReportOptions::default()
    };
    opts.whip.threshold = Some(2.0 * A_WHIP);
    let s = post::report(&dir, &opts).unwrap();
    assert_eq!(s.figures.whip_onset_f_rot, None);
    assert_eq!(s.figures.whip_frequency_f, None);
    assert!(s.figures.synchronous_resonance_f_rot.is_some());
    remove(&dir);
}
