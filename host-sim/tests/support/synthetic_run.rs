//! A synthetic run-up with known answers, for the post-processing tests through the library
//! (`post::report`, tests/host/post_report.rs) and the command line (`whirl report`,
//! tests/cli/report.rs).
//!
//! The synthetic run: a linear ramp 0 -> `MAX_RPM` over `DURATION` s. The record node moves
//! on a circle with a synchronous (1x) part of Lorentzian amplitude peaking at
//! `f_Rot = RESONANCE` (peak `A_RES`), plus a subsynchronous part of amplitude `A_WHIP` at the
//! fixed normalised frequency `f = WHIP_F` that switches on at `f_Rot = WHIP_ON`, on top of a
//! static offset (gravity sag). Two films and an unknown extra column complete the CSV.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::temp_dir;
use whirl_sim::post::column;

pub const MAX_RPM: f64 = 12_000.0;
pub const DURATION: f64 = 10.0;
pub const SAMPLE_RATE: f64 = 4000.0;
pub const RESONANCE: f64 = 0.3;
/// Half-width at half maximum of the Lorentzian resonance, in f_Rot.
pub const RESONANCE_WIDTH: f64 = 0.03;
pub const A_RES: f64 = 20e-6;
pub const WHIP_ON: f64 = 0.5;
pub const WHIP_F: f64 = 0.2;
pub const A_WHIP: f64 = 10e-6;
pub const NODE: &str = "seal";
pub const FILMS: [&str; 2] = ["tsi", "tso"];

pub fn max_speed_hz() -> f64 {
    MAX_RPM / 60.0
}

/// Writes the synthetic run folder (a temporary folder named after `tag`) and returns its path.
pub fn synthetic_run(tag: &str) -> PathBuf {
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

pub fn remove(dir: &Path) {
    std::fs::remove_dir_all(dir).ok();
}
