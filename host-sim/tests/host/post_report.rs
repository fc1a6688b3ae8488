//! Post-processing of a synthetic run-up with known answers, through the library
//! (`post::report`) and the command line (`whirl report`).
//!
//! The synthetic run: a linear ramp 0 -> `MAX_RPM` over `DURATION` s. The record node moves
//! on a circle with a synchronous (1x) part of Lorentzian amplitude peaking at
//! `f_Rot = RESONANCE` (peak `A_RES`), plus a subsynchronous part of amplitude `A_WHIP` at the
//! fixed normalised frequency `f = WHIP_F` that switches on at `f_Rot = WHIP_ON`, on top of a
//! static offset (gravity sag). Two films and an unknown extra column complete the CSV.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::support::temp_dir;
use whirl_sim::post::{self, ReportOptions, column};

const MAX_RPM: f64 = 12_000.0;
const DURATION: f64 = 10.0;
const SAMPLE_RATE: f64 = 4000.0;
const RESONANCE: f64 = 0.3;
/// Half-width at half maximum of the Lorentzian resonance, in f_Rot.
const RESONANCE_WIDTH: f64 = 0.03;
const A_RES: f64 = 20e-6;
const WHIP_ON: f64 = 0.5;
const WHIP_F: f64 = 0.2;
const A_WHIP: f64 = 10e-6;
const NODE: &str = "seal";
const FILMS: [&str; 2] = ["tsi", "tso"];

fn max_speed_hz() -> f64 {
    MAX_RPM / 60.0
}

/// Writes the synthetic run folder and returns its path.
fn synthetic_run(tag: &str) -> PathBuf {
    let dir = temp_dir(&format!("post-{tag}"));
    let mut header = vec![
        column::TIME.to_string(),
        column::SPEED.to_string(),
        column::x(NODE),
        column::y(NODE),
    ];
    for f in FILMS {
        header.extend([
            column::ex(f),
            column::ey(f),
            column::eps(f),
            column::fmin(f),
            column::fx(f),
            column::fy(f),
        ]);
    }
    header.push("ring_temperature_K".into());
    let file = std::fs::File::create(dir.join("timeseries.csv")).unwrap();
    let mut w = std::io::BufWriter::new(file);
    writeln!(w, "{}", header.join(",")).unwrap();
    let n = (DURATION * SAMPLE_RATE).round() as usize + 1;
    let tau = std::f64::consts::TAU;
    let clearance = [10e-6, 30e-6];
    for i in 0..n {
        let t = i as f64 / SAMPLE_RATE;
        let f_rot = t / DURATION;
        // Spin angle of the linear ramp: 2 pi * integral of the speed (rev/s).
        let phi = std::f64::consts::PI * max_speed_hz() * t * t / DURATION;
        let a1 = A_RES / (1.0 + ((f_rot - RESONANCE) / RESONANCE_WIDTH).powi(2));
        let whip = if f_rot >= WHIP_ON { A_WHIP } else { 0.0 };
        let psi = tau * WHIP_F * max_speed_hz() * t;
        let x = -3e-6 + a1 * phi.sin() + whip * psi.sin();
        let y = -25e-6 + a1 * phi.cos() + whip * psi.cos();
        let mut row = vec![t, f_rot * MAX_RPM, x, y];
        for (k, c) in clearance.iter().enumerate() {
            let scale = 0.3 + 0.1 * k as f64;
            let ex = 0.2 * c * (1.0 - f_rot) + scale * (x + 3e-6) * c / 30e-6;
            let ey = -0.6 * c * (1.0 - 0.5 * f_rot) + scale * (y + 25e-6) * c / 30e-6;
            let eps = ex.hypot(ey) / c;
            let fmin = 1.0 - 0.5 * f_rot * (1.0 + 0.2 * k as f64);
            row.extend([ex, ey, eps, fmin, 10.0 * ex / c, 20.0 - 5.0 * ey / c]);
        }
        row.push(300.0 + 50.0 * f_rot);
        let line: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        writeln!(w, "{}", line.join(",")).unwrap();
    }
    w.flush().unwrap();
    let run = serde_json::json!({
        "max_speed_rpm": MAX_RPM,
        "min_speed_rpm": 0.0,
        "duration_s": DURATION,
        "record_node": NODE,
        "films": FILMS,
        "wall_time_s": 12.5,
        "steps": 4321,
        "film_solves": 98765,
        "rejected_steps": 12,
        "integrator": "synthetic"
    });
    std::fs::write(dir.join("run.json"), run.to_string()).unwrap();
    dir
}

fn remove(dir: &Path) {
    std::fs::remove_dir_all(dir).ok();
}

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

/// Parses a `.npy` header: (shape, data offset).
fn npy_shape(bytes: &[u8]) -> (Vec<usize>, usize) {
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + len]).unwrap();
    assert!(header.contains("'descr': '<f8'") && header.contains("'fortran_order': False"));
    let shape = header
        .split("'shape': (")
        .nth(1)
        .unwrap()
        .split(')')
        .next()
        .unwrap();
    let shape = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect();
    (shape, 10 + len)
}

#[test]
fn whirl_report_writes_every_file_and_the_summary_keys() {
    let dir = synthetic_run("cli");
    let out = Command::new(env!("CARGO_BIN_EXE_whirl"))
        .env_remove("RUST_BACKTRACE")
        .arg("report")
        .arg(&dir)
        .args(["--orbits", "0.3,0.62,0.97"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(printed, v, "stdout is the summary");
    for key in [
        "synchronous_resonance_f_rot",
        "synchronous_resonance_amplitude",
        "whip_onset_f_rot",
        "whip_frequency_f",
        "whip_threshold",
        "max_amplitude",
        "max_amplitude_f_rot",
        "max_speed_rpm",
        "min_speed_rpm",
        "duration_s",
        "record_node",
        "films",
        "wall_time_s",
        "steps",
        "film_solves",
        "rejected_steps",
        "integrator",
        "stft",
        "whip_criterion",
        "film_extremes",
        "orbits",
        "files",
    ] {
        assert!(v.get(key).is_some(), "summary.json lacks `{key}`");
    }
    assert!(v["whip_onset_f_rot"].is_number() && v["synchronous_resonance_f_rot"].is_number());
    assert_eq!(v["orbits"].as_array().unwrap().len(), 3);
    let pngs = [
        "spectrogram.png".to_string(),
        "envelope.png".into(),
        "eccentricity.png".into(),
        "fmin.png".into(),
        format!("orbit_{NODE}.png"),
        format!("orbit_{}.png", FILMS[0]),
        format!("orbit_{}.png", FILMS[1]),
    ];
    let files: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    for png in &pngs {
        assert!(files.contains(&png.as_str()), "{png} not listed");
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{png}");
        // A drawn chart with axes, labels and data, not an empty canvas.
        assert!(bytes.len() > 20_000, "{png}: {} bytes", bytes.len());
    }
    // NumPy files: shapes match the CSV and the spectrogram settings.
    let columns = std::fs::read_to_string(dir.join("columns.txt")).unwrap();
    let names: Vec<&str> = columns.lines().collect();
    assert_eq!(names[..2], ["time_s", "speed_rpm"]);
    let n = (DURATION * SAMPLE_RATE) as usize + 1;
    let bytes = std::fs::read(dir.join("timeseries.npy")).unwrap();
    let (shape, offset) = npy_shape(&bytes);
    assert_eq!(shape, vec![n, names.len()]);
    assert_eq!(bytes.len() - offset, n * names.len() * 8);
    assert_eq!(offset % 64, 0);
    // Row 1, column 0 is the second time sample.
    let at = offset + names.len() * 8;
    let t1 = f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
    assert!((t1 - 1.0 / SAMPLE_RATE).abs() < 1e-12);
    let frames = v["stft"]["frames"].as_u64().unwrap() as usize;
    let bytes = std::fs::read(dir.join("spectrogram.npy")).unwrap();
    let (shape, offset) = npy_shape(&bytes);
    assert_eq!(shape[0], frames);
    assert_eq!(bytes.len() - offset, shape[0] * shape[1] * 8);
    let bytes = std::fs::read(dir.join("spectrogram_f.npy")).unwrap();
    assert_eq!(npy_shape(&bytes).0, vec![shape[1]]);
    let frames_csv = std::fs::read_to_string(dir.join("frames.csv")).unwrap();
    assert_eq!(frames_csv.lines().count(), frames + 1);

    // Bad input: one line naming the problem, non-zero exit.
    let out = Command::new(env!("CARGO_BIN_EXE_whirl"))
        .env_remove("RUST_BACKTRACE")
        .arg("report")
        .arg(&dir)
        .args(["--record-node", "nowhere"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("x_nowhere_m") && err.lines().count() == 1,
        "{err}"
    );
    remove(&dir);
}
