//! `whirl linear [CASE.toml] [--preset quick|seed]`: the run-up's model linearised about its
//! static equilibrium at a scan of constant speeds: the unbalance response of the record
//! node, the damped modes and the linear oil-whip threshold. Seconds, where the nonlinear
//! run-up takes minutes: the first look at a design, and the map the run-up's resonance and
//! whip are read against.

use crate::SimError;
use crate::cli::runup::{Preset, load};
use crate::runup::RunUp;
use crate::runup::linear::{stability, unbalance_response};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

/// Linearises the run-up model about its static equilibrium at a scan of constant speeds
/// from the case's minimum to its maximum speed, and prints, per speed, the record node's
/// steady unbalance response and the least damped modes; then the linear unbalance
/// resonance (the speed of the largest response) and the oil-whip threshold (the first
/// speed at which the least damped mode grows), normalised like the run-up's report:
/// `f_Rot = speed / max speed`, `f = frequency / max speed`.
///
/// The films are linearised as the run-up integrates them (frequency-dependent coefficients
/// with lubricant history), semi-floating rings on their contact. Same case files and
/// presets as `whirl runup`; without a case, the built-in turbocharger at the quick preset.
#[derive(Args, Debug)]
pub struct LinearArgs {
    /// Case file (TOML), as for `whirl runup`. Default: the built-in turbocharger.
    pub case: Option<PathBuf>,
    /// Resolution preset of the films, as for `whirl runup` (only the grids matter here).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Speeds in the scan, evenly spaced from the case's minimum to its maximum speed.
    #[arg(long, default_value_t = 37)]
    pub speeds: usize,
    /// Modes listed per speed (least damped first).
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// Also write the scan as CSV to this path (one row per speed; columns in docs/runup.md).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Print the result as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// One mode at one speed.
#[derive(Clone, Debug, Serialize)]
pub struct LinearMode {
    /// Damped frequency, Hz.
    pub frequency_hz: f64,
    /// `f`: the frequency over the maximum speed in rev/s.
    pub f: f64,
    /// Growth rate σ, 1/s (positive: unstable).
    pub growth_rate_per_s: f64,
    /// Damping ratio `-σ / |λ|`.
    pub damping_ratio: f64,
}

/// The analysis at one speed.
#[derive(Clone, Debug, Serialize)]
pub struct LinearPoint {
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// `f_Rot`: the speed over the maximum speed.
    pub f_rot: f64,
    /// Amplitude of the record node's horizontal unbalance response `|x̂|`, m.
    pub response_x_m: f64,
    /// Amplitude of its vertical unbalance response `|ŷ|`, m.
    pub response_y_m: f64,
    /// Least damped modes first.
    pub modes: Vec<LinearMode>,
    /// Film eccentricities at the equilibrium, in film order.
    pub eccentricity: Vec<f64>,
}

/// The scan and what it shows.
#[derive(Clone, Debug, Serialize)]
pub struct LinearResult {
    /// The case's name.
    pub case: String,
    /// Maximum speed the normalisation uses, rev/min.
    pub max_speed_rpm: f64,
    /// Film names, the order of `eccentricity`.
    pub films: Vec<String>,
    /// The scan.
    pub points: Vec<LinearPoint>,
    /// `f_Rot` of the largest horizontal unbalance response, refined by a parabola through
    /// the scan's highest point and its neighbours (`None` at an end of the scan: no peak).
    pub resonance_f_rot: Option<f64>,
    /// `f_Rot` at which the least damped mode's growth rate first crosses zero, linear
    /// between the scan's speeds (`None`: stable over the range; the first speed if unstable
    /// there).
    pub threshold_f_rot: Option<f64>,
    /// `f` of the mode that goes unstable there.
    pub threshold_f: Option<f64>,
}

/// Runs the analysis.
pub fn analyse(args: &LinearArgs) -> Result<LinearResult, SimError> {
    if args.speeds < 2 {
        return Err(SimError::config(
            "--speeds",
            format!(
                "at least 2 speeds are needed for a scan, got {}",
                args.speeds
            ),
        ));
    }
    let (case, rotor, name, _) = load(args.case.as_deref(), args.preset)?;
    let run = RunUp::new(&case, &rotor)?;
    let model = run.model();
    let mut point = run.operating_point();
    let (lo, hi) = (case.speed.min_rpm, case.speed.max_rpm);
    let max_hz = hi / 60.0;
    let mut points = Vec::with_capacity(args.speeds);
    for i in 0..args.speeds {
        let rpm = lo + (hi - lo) * i as f64 / (args.speeds - 1) as f64;
        let st = stability(model, &mut point, rpm)?;
        let [x, y] = unbalance_response(model, &mut point, rpm)?;
        let modes = st
            .eigenvalues
            .iter()
            .filter(|l| l.im > 0.0)
            .take(args.modes)
            .map(|l| {
                let hz = l.im / core::f64::consts::TAU;
                LinearMode {
                    frequency_hz: hz,
                    f: hz / max_hz,
                    growth_rate_per_s: l.re,
                    damping_ratio: -l.re / l.re.hypot(l.im),
                }
            })
            .collect();
        points.push(LinearPoint {
            speed_rpm: rpm,
            f_rot: rpm / hi,
            response_x_m: x.norm(),
            response_y_m: y.norm(),
            modes,
            eccentricity: st.eccentricity.clone(),
        });
    }
    let resonance_f_rot = peak(&points);
    let (threshold_f_rot, threshold_f) = threshold(&points);
    Ok(LinearResult {
        case: name,
        max_speed_rpm: hi,
        films: run.film_names(),
        points,
        resonance_f_rot,
        threshold_f_rot,
        threshold_f,
    })
}

/// `f_Rot` of the largest `response_x_m`, parabola through it and its neighbours.
fn peak(points: &[LinearPoint]) -> Option<f64> {
    let i = (0..points.len())
        .max_by(|&a, &b| points[a].response_x_m.total_cmp(&points[b].response_x_m))?;
    if i == 0 || i + 1 == points.len() {
        return None;
    }
    let (a, b, c) = (
        points[i - 1].response_x_m,
        points[i].response_x_m,
        points[i + 1].response_x_m,
    );
    let h = points[i + 1].f_rot - points[i].f_rot;
    let den = a - 2.0 * b + c;
    let shift = if den < 0.0 { 0.5 * (a - c) / den } else { 0.0 };
    Some(points[i].f_rot + shift.clamp(-1.0, 1.0) * h)
}

/// First zero crossing of the least damped mode's growth rate, and that mode's `f`.
fn threshold(points: &[LinearPoint]) -> (Option<f64>, Option<f64>) {
    let growth = |p: &LinearPoint| p.modes.first().map(|m| (m.growth_rate_per_s, m.f));
    let Some(first) = points.first().and_then(growth) else {
        return (None, None);
    };
    if first.0 >= 0.0 {
        return (Some(points[0].f_rot), Some(first.1));
    }
    for w in points.windows(2) {
        let (Some((ga, fa)), Some((gb, fb))) = (growth(&w[0]), growth(&w[1])) else {
            continue;
        };
        if ga < 0.0 && gb >= 0.0 {
            let s = ga / (ga - gb);
            return (
                Some(w[0].f_rot + s * (w[1].f_rot - w[0].f_rot)),
                Some(fa + s * (fb - fa)),
            );
        }
    }
    (None, None)
}

/// Runs the command; returns the text to print.
pub fn run(args: &LinearArgs) -> Result<String, SimError> {
    let r = analyse(args)?;
    if let Some(path) = &args.csv {
        write_csv(path, &r)?;
    }
    if args.json {
        return serde_json::to_string_pretty(&r).map_err(|e| SimError::output("stdout (JSON)", e));
    }
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "whirl linear: {} (max speed {:.0} rpm; f_Rot = speed / max speed, f = frequency / max speed)",
        r.case, r.max_speed_rpm
    );
    let _ = writeln!(
        s,
        "  {:>8} {:>6} {:>11} {:>11}   modes, least damped first: f (damping ratio)",
        "rpm", "f_Rot", "|x| (m)", "|y| (m)"
    );
    for p in &r.points {
        let modes: Vec<String> = p
            .modes
            .iter()
            .map(|m| format!("{:.3} ({:+.3})", m.f, m.damping_ratio))
            .collect();
        let _ = writeln!(
            s,
            "  {:>8.0} {:>6.3} {:>11.3e} {:>11.3e}   {}",
            p.speed_rpm,
            p.f_rot,
            p.response_x_m,
            p.response_y_m,
            modes.join("  ")
        );
    }
    let fmt = |v: Option<f64>| v.map_or("none in the range".to_string(), |v| format!("{v:.3}"));
    let _ = writeln!(
        s,
        "\n  unbalance resonance   f_Rot {}\n  whip threshold        f_Rot {}   mode f {}",
        fmt(r.resonance_f_rot),
        fmt(r.threshold_f_rot),
        fmt(r.threshold_f)
    );
    Ok(s)
}

fn write_csv(path: &std::path::Path, r: &LinearResult) -> Result<(), SimError> {
    use std::fmt::Write;
    let n_modes = r.points.iter().map(|p| p.modes.len()).max().unwrap_or(0);
    let mut s = String::from("speed_rpm,f_rot,response_x_m,response_y_m");
    for k in 1..=n_modes {
        let _ = write!(s, ",mode{k}_f,mode{k}_growth_per_s,mode{k}_damping_ratio");
    }
    for f in &r.films {
        let _ = write!(s, ",eps_{f}");
    }
    s.push('\n');
    for p in &r.points {
        let _ = write!(
            s,
            "{:e},{:e},{:e},{:e}",
            p.speed_rpm, p.f_rot, p.response_x_m, p.response_y_m
        );
        for k in 0..n_modes {
            match p.modes.get(k) {
                Some(m) => {
                    let _ = write!(
                        s,
                        ",{:e},{:e},{:e}",
                        m.f, m.growth_rate_per_s, m.damping_ratio
                    );
                }
                None => s.push_str(",,,"),
            }
        }
        for e in &p.eccentricity {
            let _ = write!(s, ",{e:e}");
        }
        s.push('\n');
    }
    std::fs::write(path, s).map_err(|e| SimError::output(path.display(), e))
}
