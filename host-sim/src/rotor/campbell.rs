//! Campbell diagram: damped modes over a list of speeds, mode tracking, critical speeds.
//!
//! Modes are followed from one speed to the next by the modal assurance criterion of their
//! translational shapes (`MAC = |a^H b|^2 / (|a|^2 |b|^2)`), so a line of the diagram is one
//! physical mode even where frequencies cross. A critical speed is a speed where a tracked
//! forward-whirl mode crosses the synchronous line `f = Omega / 2 pi`, interpolated linearly
//! between the two bracketing speeds.

use std::path::Path;

use faer::c64;
use rayon::prelude::*;

use super::assembly::Rotor;
use super::modal::{ModalOptions, ModalResult, ModalSolver, Whirl};
use crate::SimError;
use crate::plot::{LineChart, Rgb, Series, SeriesStyle};

/// Two modes at neighbouring speeds belong to the same line when their MAC is at least this.
/// A degenerate pair at zero speed against its split forward/backward modes gives 0.5.
const MAC_MATCH: f64 = 0.3;

pub use crate::units::RAD_PER_S_PER_RPM;

/// One line of the Campbell diagram: a mode followed over speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// `(speed index, mode index)` into [`Campbell::results`], increasing speed.
    pub points: Vec<(usize, usize)>,
}

/// A crossing of a forward-whirl mode with the synchronous (1x) line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CriticalSpeed {
    /// Spin speed of the crossing, rad/s.
    pub speed: f64,
    /// Index into [`Campbell::tracks`] of the mode that crosses.
    pub track: usize,
}

/// Campbell diagram data.
#[derive(Clone, Debug)]
pub struct Campbell {
    /// Modal results per speed, in increasing speed.
    pub results: Vec<ModalResult>,
    /// Modes followed over speed.
    pub tracks: Vec<Track>,
    /// Forward-whirl crossings with 1x, increasing speed.
    pub critical_speeds: Vec<CriticalSpeed>,
}

/// Damped modes at every speed of `speeds` (rad/s, strictly increasing, >= 0), tracked, with
/// the critical speeds.
pub fn campbell(
    rotor: &Rotor,
    speeds: &[f64],
    options: &ModalOptions,
) -> Result<Campbell, SimError> {
    if speeds.is_empty() {
        return Err(SimError::config(
            "analysis.speeds_rpm",
            "needs at least one speed, in rpm",
        ));
    }
    for (i, s) in speeds.iter().enumerate() {
        if !(s.is_finite() && *s >= 0.0) {
            return Err(SimError::config(
                format!("analysis.speeds_rpm[{i}]"),
                format!(
                    "must be finite and >= 0, in rpm; got {}",
                    s / RAD_PER_S_PER_RPM
                ),
            ));
        }
        if i > 0 && *s <= speeds[i - 1] {
            return Err(SimError::config(
                "analysis.speeds_rpm",
                "must be strictly increasing, in rpm",
            ));
        }
    }
    let solver = ModalSolver::new(rotor, options)?;
    // The speeds are independent: solve them on rayon's pool. Each solve is sequential and
    // deterministic, `collect` keeps the speed order, and the first failing speed (in that
    // order) is the error reported, so the result does not depend on the thread count.
    let results = speeds
        .par_iter()
        .map(|&s| solver.solve(s))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let tracks = track_modes(&results);
    let critical_speeds = critical_speeds(&results, &tracks);
    Ok(Campbell {
        results,
        tracks,
        critical_speeds,
    })
}

fn mac(a: &[[c64; 4]], b: &[[c64; 4]]) -> f64 {
    let (mut ab, mut aa, mut bb) = (c64::new(0.0, 0.0), 0.0, 0.0);
    for (na, nb) in a.iter().zip(b) {
        for d in 0..2 {
            ab += na[d].conj() * nb[d];
            aa += na[d].norm_sqr();
            bb += nb[d].norm_sqr();
        }
    }
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

fn track_modes(results: &[ModalResult]) -> Vec<Track> {
    let mut tracks: Vec<Track> = Vec::new();
    // Track index of each mode at the previous speed.
    let mut previous: Vec<usize> = Vec::new();
    for (k, res) in results.iter().enumerate() {
        let mut current = vec![usize::MAX; res.modes.len()];
        if k > 0 {
            let prev = &results[k - 1];
            let mut pairs = Vec::new();
            for (a, ma) in prev.modes.iter().enumerate() {
                for (b, mb) in res.modes.iter().enumerate() {
                    let m = mac(&ma.shape, &mb.shape);
                    if m >= MAC_MATCH {
                        let df = (ma.frequency_hz - mb.frequency_hz).abs()
                            / ma.frequency_hz.max(mb.frequency_hz);
                        pairs.push((m - 0.1 * df, a, b));
                    }
                }
            }
            pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
            let mut used_prev = vec![false; prev.modes.len()];
            for (_, a, b) in pairs {
                if !used_prev[a] && current[b] == usize::MAX {
                    used_prev[a] = true;
                    current[b] = previous[a];
                }
            }
        }
        for (b, slot) in current.iter_mut().enumerate() {
            if *slot == usize::MAX {
                *slot = tracks.len();
                tracks.push(Track { points: Vec::new() });
            }
            tracks[*slot].points.push((k, b));
        }
        previous = current;
    }
    tracks
}

fn critical_speeds(results: &[ModalResult], tracks: &[Track]) -> Vec<CriticalSpeed> {
    let mut out = Vec::new();
    for (t, track) in tracks.iter().enumerate() {
        for w in track.points.windows(2) {
            let ((k0, m0), (k1, m1)) = (w[0], w[1]);
            let (r0, r1) = (&results[k0], &results[k1]);
            let (a, b) = (&r0.modes[m0], &r1.modes[m1]);
            let forward =
                b.whirl == Whirl::Forward && (a.whirl == Whirl::Forward || r0.speed == 0.0);
            if !forward {
                continue;
            }
            let h0 = a.frequency_hz - r0.speed / core::f64::consts::TAU;
            let h1 = b.frequency_hz - r1.speed / core::f64::consts::TAU;
            if (h0 > 0.0 && h1 <= 0.0) || (h0 < 0.0 && h1 >= 0.0) {
                let speed = r0.speed + (r1.speed - r0.speed) * h0 / (h0 - h1);
                out.push(CriticalSpeed { speed, track: t });
            }
        }
    }
    out.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    out
}

impl Campbell {
    /// Whirl direction of a track: the label most of its points carry.
    pub fn track_whirl(&self, track: &Track) -> Whirl {
        let forward = track
            .points
            .iter()
            .filter(|&&(k, m)| self.results[k].modes[m].whirl == Whirl::Forward)
            .count();
        if 2 * forward >= track.points.len() {
            Whirl::Forward
        } else {
            Whirl::Backward
        }
    }

    /// Campbell diagram as a chart: frequency (Hz) over speed (rpm), forward modes solid red,
    /// backward modes dashed blue, the 1x line and the critical speeds.
    pub fn chart(&self, title: &str) -> LineChart {
        const FORWARD: Rgb = Rgb(200, 30, 30);
        const BACKWARD: Rgb = Rgb(30, 70, 200);
        let mut series = Vec::new();
        let (mut fw_label, mut bw_label) = (false, false);
        let mut f_max: f64 = 0.0;
        for track in &self.tracks {
            let points: Vec<(f64, f64)> = track
                .points
                .iter()
                .map(|&(k, m)| {
                    let r = &self.results[k];
                    (r.speed / RAD_PER_S_PER_RPM, r.modes[m].frequency_hz)
                })
                .collect();
            f_max = points.iter().fold(f_max, |acc, p| acc.max(p.1));
            let forward = self.track_whirl(track) == Whirl::Forward;
            let label = match (forward, fw_label, bw_label) {
                (true, false, _) => {
                    fw_label = true;
                    Some("forward whirl".to_string())
                }
                (false, _, false) => {
                    bw_label = true;
                    Some("backward whirl".to_string())
                }
                _ => None,
            };
            let style = if points.len() == 1 {
                SeriesStyle::Markers
            } else if forward {
                SeriesStyle::Line
            } else {
                SeriesStyle::Dashed
            };
            series.push(Series {
                label,
                points,
                color: if forward { FORWARD } else { BACKWARD },
                style,
            });
        }
        let s_max = self
            .results
            .last()
            .map_or(0.0, |r| r.speed / RAD_PER_S_PER_RPM);
        // 1x line up to the top of the chart.
        let end = s_max.min(f_max * 60.0 * 1.05).max(s_max * 0.05);
        series.push(Series {
            label: Some("1x".into()),
            points: vec![(0.0, 0.0), (end, end / 60.0)],
            color: Rgb(0, 0, 0),
            style: SeriesStyle::Line,
        });
        if !self.critical_speeds.is_empty() {
            series.push(Series {
                label: Some("critical speed".into()),
                points: self
                    .critical_speeds
                    .iter()
                    .map(|c| {
                        (
                            c.speed / RAD_PER_S_PER_RPM,
                            c.speed / core::f64::consts::TAU,
                        )
                    })
                    .collect(),
                color: Rgb(20, 140, 40),
                style: SeriesStyle::Markers,
            });
        }
        LineChart {
            title: title.to_string(),
            x_label: "speed (rpm)".into(),
            y_label: "damped natural frequency (Hz)".into(),
            series,
            x_range: Some((0.0, s_max.max(1.0))),
            y_range: Some((0.0, (f_max * 1.05).max(1.0))),
        }
    }

    /// Writes the Campbell diagram as a PNG to `path`.
    pub fn write_png(&self, path: &Path, title: &str) -> Result<(), SimError> {
        crate::plot::write_png(&self.chart(title), path, (1000, 700))
    }
}
