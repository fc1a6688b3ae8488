//! Post-processing of a run-up: spectrogram (waterfall), envelope amplitude, eccentricities,
//! minimum lubricant fraction and orbits, and the seed's figures of merit (its Table 1), from
//! the run output folder (physics.md §8; every file and key: `docs/output.md`).
//!
//! # What the caller provides
//!
//! A folder with `timeseries.csv` (written by the run-up while it runs; columns in
//! [`column`](mod@column)) and, optionally, `run.json` ([`RunInfo`]). [`report`] reads both
//! and writes into the same folder:
//!
//! - `summary.json`: [`Summary`] (figures of merit, settings used, the run's cost);
//! - `timeseries.npy` + `columns.txt`: the CSV as a float64 matrix (one row per sample);
//! - `spectrogram.npy` (frames x bins, amplitude in m), `spectrogram_f_rot.npy`,
//!   `spectrogram_f.npy`, and `frames.csv` (per-frame 1x, subsynchronous and envelope
//!   amplitudes);
//! - PNGs: `spectrogram.png`, `envelope.png`, `eccentricity.png`, `fmin.png`,
//!   `orbit_<node>.png` and `orbit_<film>.png`.
//!
//! # Normalisation
//!
//! Speeds as `f_Rot = speed / max_speed`, frequencies as `f = frequency / max_speed` (both
//! speeds in rev/s), as in the seed; `max_speed` is `run.json`'s `max_speed_rpm`, or the
//! highest recorded speed without it. The signal analysed is the horizontal motion
//! `x_<record_node>_m` of the record node (the seed's sealing disk).
//!
//! Definitions of the spectrogram: [`spectrogram`]; of the figures of merit: [`merit`].

pub mod html;
pub mod merit;
pub mod npy;
pub mod plots;
pub mod recording;
pub mod spectrogram;

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use serde::Serialize;

pub use merit::{FiguresOfMerit, FrameSeries, WhipCriterion};
pub use recording::{Recording, RunInfo, column};
pub use spectrogram::{Spectrogram, StftOptions};

use crate::SimError;
use crate::plot::{LineChart, Rgb, Series, SeriesStyle};

/// Name of the time-series file in a run folder.
pub const TIMESERIES_FILE: &str = "timeseries.csv";
/// Name of the run description in a run folder.
pub const RUN_FILE: &str = "run.json";
/// Name of the summary written by [`report`].
pub const SUMMARY_FILE: &str = "summary.json";

/// What [`report`] computes and draws.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportOptions {
    /// Rotor node whose horizontal motion is analysed. `None`: `run.json`'s `record_node`,
    /// else the first node with `x_`/`y_` columns.
    pub record_node: Option<String>,
    /// `f_Rot` values at which orbits are drawn (the seed's 0.48, 0.62, 0.97).
    pub orbit_f_rot: Vec<f64>,
    /// Length of each orbit, in revolutions at the orbit's speed, centred on the first time
    /// the speed reaches the orbit's `f_Rot`.
    pub orbit_revolutions: f64,
    /// Spectrogram settings.
    pub stft: StftOptions,
    /// Subsynchronous band and whip onset criterion.
    pub whip: WhipCriterion,
    /// Decades of amplitude shown by the spectrogram's colour scale.
    pub decades: f64,
    /// Whether to draw the PNGs and `report.html` (the data files and `summary.json` are
    /// always written).
    pub plots: bool,
    /// Label of the run in `report.html`. `None`: the folder's name.
    pub label: Option<String>,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            record_node: None,
            orbit_f_rot: vec![0.48, 0.62, 0.97],
            orbit_revolutions: 8.0,
            stft: StftOptions::default(),
            whip: WhipCriterion::default(),
            decades: 3.0,
            plots: true,
            label: None,
        }
    }
}

/// Spectrogram settings actually used (`summary.json` key `stft`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StftSummary {
    /// Sample rate of the recording, Hz.
    pub sample_rate_hz: f64,
    /// Window length, samples.
    pub window_samples: usize,
    /// Window duration, s.
    pub window_s: f64,
    /// Step between frames, samples.
    pub hop_samples: usize,
    /// Transform length with zero padding, samples.
    pub nfft: usize,
    /// Number of frames.
    pub frames: usize,
    /// Frequency resolution in `f` (one bin of the unpadded transform).
    pub resolution_f: f64,
    /// Largest speed sweep across one frame, in `f_Rot`.
    pub max_f_rot_sweep: f64,
}

/// Whip criterion actually used (`summary.json` key `whip_criterion`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WhipCriterionSummary {
    /// See [`WhipCriterion::threshold_ratio`].
    pub threshold_ratio: f64,
    /// See [`WhipCriterion::threshold`], m.
    pub threshold: Option<f64>,
    /// See [`WhipCriterion::persistence`].
    pub persistence: f64,
    /// See [`WhipCriterion::min_tail`].
    pub min_tail: f64,
    /// See [`WhipCriterion::band_low_f`].
    pub band_low_f: f64,
    /// See [`WhipCriterion::band_high_ratio`].
    pub band_high_ratio: f64,
}

/// Extremes of one film over the run (`summary.json` key `film_extremes`).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct FilmExtremes {
    /// Highest normalised eccentricity `eps`.
    pub eps_max: f64,
    /// `f_Rot` at the highest `eps`.
    pub eps_max_f_rot: f64,
    /// Lowest minimum lubricant fraction `fmin`.
    pub fmin_min: f64,
    /// `f_Rot` at the lowest `fmin`.
    pub fmin_min_f_rot: f64,
    /// Lowest interior minimum `fmin_interior` (`None`: a recording without the column).
    pub fmin_interior_min: Option<f64>,
    /// `f_Rot` at the lowest `fmin_interior`.
    pub fmin_interior_min_f_rot: Option<f64>,
    /// Highest film temperature, K (`None`: a recording without the column).
    pub temperature_max_K: Option<f64>,
    /// `f_Rot` at the highest film temperature.
    pub temperature_max_f_rot: Option<f64>,
    /// Hot clearance at the start and at the end of the run, m.
    pub clearance_start_m: Option<f64>,
    /// Hot clearance at the end of the run, m.
    pub clearance_end_m: Option<f64>,
}

/// Where an orbit was taken (`summary.json` key `orbits`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OrbitWindow {
    /// Requested `f_Rot`.
    pub f_rot: f64,
    /// Centre time of the orbit, s; `None` if the run never reaches `f_rot`.
    pub time_s: Option<f64>,
    /// Duration of the orbit, s.
    pub duration_s: Option<f64>,
}

/// Everything [`report`] found, as written to `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The seed's figures of merit (keys at the top level of `summary.json`).
    #[serde(flatten)]
    pub figures: FiguresOfMerit,
    /// `run.json`, with `max_speed_rpm`, `min_speed_rpm`, `duration_s`, `record_node` and
    /// `films` set to the values used (from the recording where `run.json` lacks them); its
    /// keys sit at the top level of `summary.json`.
    #[serde(flatten)]
    pub run: RunInfo,
    /// Spectrogram settings used.
    pub stft: StftSummary,
    /// Whip criterion used.
    pub whip_criterion: WhipCriterionSummary,
    /// Extremes per film.
    pub film_extremes: BTreeMap<String, FilmExtremes>,
    /// Orbit windows.
    pub orbits: Vec<OrbitWindow>,
    /// Files written, relative to the run folder.
    pub files: Vec<String>,
}

/// Reads `dir/timeseries.csv` and `dir/run.json` (optional), writes all outputs into `dir`
/// and returns the summary. See [`report_recording`].
pub fn report(dir: &Path, opts: &ReportOptions) -> Result<Summary, SimError> {
    let rec = Recording::from_csv(&dir.join(TIMESERIES_FILE))?;
    let run = RunInfo::from_json_file(&dir.join(RUN_FILE))?.unwrap_or_default();
    report_recording(dir, &rec, &run, opts)
}

/// Post-processes `rec` (with the run description `run`) and writes all outputs into `dir`.
///
/// Data files are written first, then the PNGs, then `summary.json`; if a PNG fails, the
/// summary is still written and the first error is returned.
pub fn report_recording(
    dir: &Path,
    rec: &Recording,
    run: &RunInfo,
    opts: &ReportOptions,
) -> Result<Summary, SimError> {
    let t = rec.time();
    let speed = rec.speed_rpm();
    let speed_max = speed.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let max_speed_rpm = run.max_speed_rpm.unwrap_or(speed_max);
    if !(max_speed_rpm.is_finite() && max_speed_rpm > 0.0) {
        return Err(SimError::Data {
            path: dir.join(RUN_FILE).display().to_string(),
            reason: format!("max_speed_rpm must be positive (got {max_speed_rpm})"),
        });
    }
    let node = match (&opts.record_node, &run.record_node) {
        (Some(n), _) | (None, Some(n)) => n.clone(),
        (None, None) => rec
            .nodes()
            .into_iter()
            .next()
            .ok_or_else(|| SimError::Data {
                path: dir.join(TIMESERIES_FILE).display().to_string(),
                reason: "no rotor node columns x_NAME_m, y_NAME_m and no record_node given".into(),
            })?,
    };
    let x = rec.column(&column::x(&node))?;
    let y = rec.column(&column::y(&node))?;
    let films = run.films.clone().unwrap_or_else(|| rec.films());
    let f_rot: Vec<f64> = speed.iter().map(|s| s / max_speed_rpm).collect();

    let spec = Spectrogram::compute(t, speed, x, max_speed_rpm, &opts.stft)?;
    let series = FrameSeries::new(&spec, x, &opts.whip);
    let figures = FiguresOfMerit::new(&series, &opts.whip);

    let mut files = Vec::new();
    let mut write_npy = |name: &str, shape: &[usize], data: &[f64]| {
        npy::write(&dir.join(name), shape, data).map(|()| files.push(name.to_string()))
    };
    write_npy(
        "timeseries.npy",
        &[rec.len(), rec.names().len()],
        &rec.to_row_major(),
    )?;
    write_npy(
        "spectrogram.npy",
        &[spec.n_frames(), spec.n_bins()],
        spec.amplitude(),
    )?;
    write_npy("spectrogram_f_rot.npy", &[spec.n_frames()], &spec.f_rot)?;
    write_npy("spectrogram_f.npy", &[spec.n_bins()], &spec.f)?;
    write_text(&dir.join("columns.txt"), &(rec.names().join("\n") + "\n"))?;
    files.push("columns.txt".into());
    write_frames_csv(&dir.join("frames.csv"), &series, &spec)?;
    files.push("frames.csv".into());

    let mut film_extremes = BTreeMap::new();
    let mut film_data = Vec::with_capacity(films.len());
    // Temperatures (films, rings) and relative hot clearances vs speed (the seed's
    // Figs. 18-19).
    let mut thermal_data: Vec<(String, Vec<f64>)> = Vec::new();
    let mut clearance_data: Vec<(String, Vec<f64>)> = Vec::new();
    for film in &films {
        let eps = rec.column(&column::eps(film))?;
        let fmin = rec.column(&column::fmin(film))?;
        let ex = rec.column(&column::ex(film))?;
        let ey = rec.column(&column::ey(film))?;
        let (i_eps, i_f) = (
            argmax(eps),
            argmax(&fmin.iter().map(|v| -v).collect::<Vec<_>>()),
        );
        let interior = rec.try_column(&column::fmin_interior(film)).and_then(|c| {
            argmax(&c.iter().map(|v| -v).collect::<Vec<_>>()).map(|k| (c[k], f_rot[k]))
        });
        let temp = rec.try_column(&column::temp(film));
        let hottest = temp.and_then(|c| argmax(c).map(|k| (c[k], f_rot[k])));
        let clearance = rec.try_column(&column::clearance(film));
        if let (Some(i), Some(j)) = (i_eps, i_f) {
            film_extremes.insert(
                film.clone(),
                FilmExtremes {
                    eps_max: eps[i],
                    eps_max_f_rot: f_rot[i],
                    fmin_min: fmin[j],
                    fmin_min_f_rot: f_rot[j],
                    fmin_interior_min: interior.map(|x| x.0),
                    fmin_interior_min_f_rot: interior.map(|x| x.1),
                    temperature_max_K: hottest.map(|x| x.0),
                    temperature_max_f_rot: hottest.map(|x| x.1),
                    clearance_start_m: clearance.and_then(|c| c.first().copied()),
                    clearance_end_m: clearance.and_then(|c| c.last().copied()),
                },
            );
        }
        if let Some(c) = temp {
            thermal_data.push((film.clone(), c.to_vec()));
            // A ring's temperature: its inner film's bore.
            if let (Some(ring), Some(tb)) = (
                film.strip_suffix("_inner"),
                rec.try_column(&column::temp_bore(film)),
            ) {
                thermal_data.push((format!("{ring} ring"), tb.to_vec()));
            }
        }
        // A film whose clearance never moves (a thrust face's) stays off the chart.
        if let Some(c) = clearance
            && let Some(&c0) = c.first()
            && c0 > 0.0
            && c.iter().any(|&v| v != c0)
        {
            clearance_data.push((film.clone(), c.iter().map(|v| v / c0).collect::<Vec<_>>()));
        }
        film_data.push((film.as_str(), eps, fmin, ex, ey));
    }

    let orbits: Vec<OrbitWindow> = opts
        .orbit_f_rot
        .iter()
        .map(|&target| orbit_window(t, speed, max_speed_rpm, target, opts.orbit_revolutions))
        .collect();

    let mut first_error = None;
    if opts.plots {
        let mut plot = |name: String, r: Result<(), SimError>| match r {
            Ok(()) => files.push(name),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        };
        let mut markers = Vec::new();
        if let Some(f) = figures.synchronous_resonance_f_rot {
            markers.push(plots::Marker {
                f_rot: f,
                label: format!("resonance {f:.2}"),
            });
        }
        if let Some(f) = figures.whip_onset_f_rot {
            markers.push(plots::Marker {
                f_rot: f,
                label: format!("whip onset {f:.2}"),
            });
        }
        let style = plots::HeatMapStyle {
            title: format!("Spectrogram of the horizontal motion x at {node}"),
            decades: opts.decades,
            ..plots::HeatMapStyle::default()
        };
        plot(
            "spectrogram.png".into(),
            plots::write_spectrogram_png(
                &spec,
                &dir.join("spectrogram.png"),
                &style,
                &markers,
                "m",
            ),
        );
        plot(
            "envelope.png".into(),
            envelope_chart(&node, &series, figures.whip_threshold)
                .and_then(|c| crate::plot::write_png(&c, &dir.join("envelope.png"), (1000, 650))),
        );
        if !film_data.is_empty() {
            let chart = per_film_chart(
                "Normalised eccentricity |e| / c",
                "eps",
                &f_rot,
                film_data.iter().map(|d| (d.0, d.1)),
                Some(1.0),
            );
            plot(
                "eccentricity.png".into(),
                crate::plot::write_png(&chart, &dir.join("eccentricity.png"), (1000, 650)),
            );
            let chart = per_film_chart(
                "Minimum lubricant fraction",
                "F_min",
                &f_rot,
                film_data.iter().map(|d| (d.0, d.2)),
                Some(1.0),
            );
            plot(
                "fmin.png".into(),
                crate::plot::write_png(&chart, &dir.join("fmin.png"), (1000, 650)),
            );
        }
        // Only a run whose thermal state moved has temperature and clearance plots.
        let moves = |d: &[(String, Vec<f64>)]| {
            d.iter().any(|(_, v)| {
                let (lo, hi) = span(v);
                hi - lo > 1e-9 * hi.abs().max(1.0)
            })
        };
        if moves(&thermal_data) {
            let mut chart = per_film_chart(
                "Film and ring temperatures",
                "temperature (K)",
                &f_rot,
                thermal_data.iter().map(|d| (d.0.as_str(), d.1.as_slice())),
                None,
            );
            chart.y_range = Some(padded(thermal_data.iter().map(|d| span(&d.1))));
            plot(
                "temperature.png".into(),
                crate::plot::write_png(&chart, &dir.join("temperature.png"), (1000, 650)),
            );
        }
        if moves(&clearance_data) {
            let mut chart = per_film_chart(
                "Hot clearance relative to the start's",
                "c / c(start)",
                &f_rot,
                clearance_data
                    .iter()
                    .map(|d| (d.0.as_str(), d.1.as_slice())),
                None,
            );
            chart.y_range = Some(padded(clearance_data.iter().map(|d| span(&d.1))));
            plot(
                "clearance.png".into(),
                crate::plot::write_png(&chart, &dir.join("clearance.png"), (1000, 650)),
            );
        }
        let windows: Vec<(f64, usize, usize)> = orbits
            .iter()
            .filter_map(|o| {
                let (tc, d) = (o.time_s?, o.duration_s?);
                let (a, b) = sample_range(t, tc - 0.5 * d, tc + 0.5 * d);
                Some((o.f_rot, a, b))
            })
            .collect();
        if !windows.is_empty() {
            let panels: Vec<plots::OrbitPanel> = windows
                .iter()
                .map(|&(f, a, b)| plots::OrbitPanel {
                    title: format!("f_Rot = {f}"),
                    points: (a..b).map(|i| (x[i] * 1e6, y[i] * 1e6)).collect(),
                    circle: None,
                })
                .collect();
            let name = format!("orbit_{node}.png");
            plot(
                name.clone(),
                plots::write_orbits_png(
                    &format!("Orbit of {node}"),
                    "x (µm)",
                    "y (µm)",
                    &panels,
                    &dir.join(&name),
                ),
            );
            let thrust = run.thrust_films.as_deref().unwrap_or(&[]);
            for (film, eps, _, ex, ey) in &film_data {
                // A thrust face moves axially: it has no orbit to draw.
                if thrust.iter().any(|t| t == film) {
                    continue;
                }
                // (ex, ey) scaled to length eps: the orbit in units of the clearance, valid
                // while the clearance changes with temperature.
                let scaled = |i: usize| {
                    let r = ex[i].hypot(ey[i]);
                    if r > 0.0 {
                        (ex[i] * eps[i] / r, ey[i] * eps[i] / r)
                    } else {
                        (0.0, 0.0)
                    }
                };
                let panels: Vec<plots::OrbitPanel> = windows
                    .iter()
                    .map(|&(f, a, b)| plots::OrbitPanel {
                        title: format!("f_Rot = {f}"),
                        points: (a..b).map(scaled).collect(),
                        circle: Some(1.0),
                    })
                    .collect();
                let name = format!("orbit_{film}.png");
                plot(
                    name.clone(),
                    plots::write_orbits_png(
                        &format!("Journal orbit in film {film} (circle: clearance)"),
                        "e_x / c",
                        "e_y / c",
                        &panels,
                        &dir.join(&name),
                    ),
                );
            }
        }
    }

    let duration = t[t.len() - 1] - t[0];
    let speed_min = speed.iter().copied().fold(f64::INFINITY, f64::min);
    let run = RunInfo {
        max_speed_rpm: Some(max_speed_rpm),
        min_speed_rpm: Some(run.min_speed_rpm.unwrap_or(speed_min)),
        duration_s: Some(run.duration_s.unwrap_or(duration)),
        record_node: Some(node.clone()),
        films: Some(films.clone()),
        ..run.clone()
    };
    let w = &opts.whip;
    files.push(SUMMARY_FILE.into());
    let summary = Summary {
        figures,
        run,
        stft: StftSummary {
            sample_rate_hz: spec.sample_rate_hz,
            window_samples: spec.window,
            window_s: spec.window_s(),
            hop_samples: spec.hop,
            nfft: spec.nfft,
            frames: spec.n_frames(),
            resolution_f: spec.resolution_f(),
            max_f_rot_sweep: spec
                .f_rot_sweep
                .iter()
                .fold(0.0, |m: f64, v| m.max(v.abs())),
        },
        whip_criterion: WhipCriterionSummary {
            threshold_ratio: w.threshold_ratio,
            threshold: w.threshold,
            persistence: w.persistence,
            min_tail: w.min_tail,
            band_low_f: w.band_low_f,
            band_high_ratio: w.band_high_ratio,
        },
        film_extremes,
        orbits,
        files,
    };
    let mut summary = summary;
    if opts.plots && first_error.is_none() {
        summary.files.push(html::REPORT_FILE.into());
    }
    let json = serde_json::to_string_pretty(&summary)
        .map_err(|e| SimError::output(dir.join(SUMMARY_FILE).display(), e))?;
    write_text(&dir.join(SUMMARY_FILE), &(json + "\n"))?;
    if opts.plots && first_error.is_none() {
        html::write(&[html::Run {
            label: opts.label.clone().unwrap_or_else(|| folder_label(dir)),
            dir,
            summary: &summary,
        }])?;
    }
    match first_error {
        Some(e) => Err(e),
        None => Ok(summary),
    }
}

/// A run folder's name, as its label in `report.html`.
pub fn folder_label(dir: &Path) -> String {
    dir.canonicalize()
        .ok()
        .as_deref()
        .unwrap_or(dir)
        .file_name()
        .map_or_else(
            || dir.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        )
}

fn argmax(v: &[f64]) -> Option<usize> {
    (0..v.len())
        .filter(|&i| v[i].is_finite())
        .max_by(|&p, &q| v[p].total_cmp(&v[q]))
}

/// Orbit window at `target` f_Rot: centred on the first sample whose speed reaches it.
fn orbit_window(
    t: &[f64],
    speed: &[f64],
    max_speed_rpm: f64,
    target: f64,
    revolutions: f64,
) -> OrbitWindow {
    let found = speed
        .iter()
        .position(|&s| s > 0.0 && s / max_speed_rpm >= target);
    let (time_s, duration_s) = match found {
        Some(i) => (Some(t[i]), Some(revolutions / (speed[i] / 60.0))),
        None => (None, None),
    };
    OrbitWindow {
        f_rot: target,
        time_s,
        duration_s,
    }
}

/// Sample index range `a..b` with `t0 <= t[i] <= t1` (uniform sampling).
fn sample_range(t: &[f64], t0: f64, t1: f64) -> (usize, usize) {
    let n = t.len();
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    let idx = |tv: f64| (((tv - t[0]) / dt).round().max(0.0) as usize).min(n - 1);
    (idx(t0), idx(t1) + 1)
}

/// The ten colours of the tab10 palette: a run with two rings and two thrust faces draws
/// eight films and two rings on one chart, each in its own colour.
const PALETTE: [Rgb; 10] = [
    Rgb(31, 119, 180),
    Rgb(214, 39, 40),
    Rgb(44, 160, 44),
    Rgb(255, 127, 14),
    Rgb(148, 103, 189),
    Rgb(140, 86, 75),
    Rgb(227, 119, 194),
    Rgb(127, 127, 127),
    Rgb(188, 189, 34),
    Rgb(23, 190, 207),
];

/// Points per bound line of a per-sample quantity drawn against `f_Rot`.
const PLOT_BUCKETS: usize = 600;

/// Room above the data for the legend (upper left) of line charts, as a factor on the top.
const LEGEND_HEADROOM: f64 = 1.3;

/// The finite range of `v`, `(lo, hi)`.
fn span(v: &[f64]) -> (f64, f64) {
    v.iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        })
}

/// The union of ranges, widened by a tenth below and the legend's headroom above.
fn padded(spans: impl Iterator<Item = (f64, f64)>) -> (f64, f64) {
    let (lo, hi) = spans.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (l, h)| {
        (a.min(l), b.max(h))
    });
    let d = (hi - lo).max(1e-12 * hi.abs().max(1.0));
    (lo - 0.1 * d, hi + (LEGEND_HEADROOM - 1.0) * 2.0 * d)
}

fn per_film_chart<'a>(
    title: &str,
    y_label: &str,
    f_rot: &[f64],
    films: impl Iterator<Item = (&'a str, &'a [f64])>,
    y_top: Option<f64>,
) -> LineChart {
    let mut hi: f64 = y_top.unwrap_or(0.0);
    let mut series = Vec::new();
    for (k, (name, v)) in films.enumerate() {
        let pts: Vec<(f64, f64)> = f_rot.iter().copied().zip(v.iter().copied()).collect();
        hi = v
            .iter()
            .copied()
            .filter(|x| x.is_finite())
            .fold(hi, f64::max);
        let (lower, upper) = plots::min_max_bounds(&pts, PLOT_BUCKETS);
        let color = PALETTE[k % PALETTE.len()];
        series.push(Series {
            label: Some(name.to_string()),
            points: upper,
            color,
            style: SeriesStyle::Line,
        });
        series.push(Series {
            label: None,
            points: lower,
            color,
            style: SeriesStyle::Line,
        });
    }
    LineChart {
        title: format!("{title} (bounds of the samples)"),
        x_label: "f_Rot = speed / max speed".into(),
        y_label: y_label.into(),
        series,
        x_range: None,
        y_range: Some((0.0, hi * LEGEND_HEADROOM)),
    }
}

fn envelope_chart(node: &str, s: &FrameSeries, threshold: f64) -> Result<LineChart, SimError> {
    let um = |v: &[f64]| -> Vec<(f64, f64)> {
        s.f_rot.iter().zip(v).map(|(f, a)| (*f, a * 1e6)).collect()
    };
    let (x0, x1) = s
        .f_rot
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let top = [&s.envelope, &s.amplitude_1x, &s.amplitude_sub]
        .iter()
        .flat_map(|v| v.iter())
        .copied()
        .filter(|v| v.is_finite())
        .fold(threshold, f64::max)
        * 1e6;
    Ok(LineChart {
        title: format!("Horizontal motion at {node}: envelope amplitude s_x"),
        x_label: "f_Rot = speed / max speed".into(),
        y_label: "amplitude (µm)".into(),
        series: vec![
            Series {
                label: Some("s_x = (upper - lower envelope) / 2".into()),
                points: um(&s.envelope),
                color: PALETTE[0],
                style: SeriesStyle::Line,
            },
            Series {
                label: Some("1x amplitude (spectrogram)".into()),
                points: um(&s.amplitude_1x),
                color: PALETTE[1],
                style: SeriesStyle::Dashed,
            },
            Series {
                label: Some("subsynchronous amplitude (spectrogram)".into()),
                points: um(&s.amplitude_sub),
                color: PALETTE[2],
                style: SeriesStyle::Dashed,
            },
            Series {
                label: Some("whip threshold".into()),
                points: vec![(x0, threshold * 1e6), (x1, threshold * 1e6)],
                color: Rgb(120, 120, 120),
                style: SeriesStyle::Dashed,
            },
        ],
        x_range: None,
        y_range: Some((0.0, top * LEGEND_HEADROOM)),
    })
}

fn write_text(path: &Path, text: &str) -> Result<(), SimError> {
    std::fs::write(path, text).map_err(|e| SimError::output(path.display(), e))
}

fn write_frames_csv(path: &Path, s: &FrameSeries, spec: &Spectrogram) -> Result<(), SimError> {
    let err = |e: std::io::Error| SimError::output(path.display(), e);
    let file = std::fs::File::create(path).map_err(err)?;
    let mut w = std::io::BufWriter::new(file);
    writeln!(
        w,
        "time_s,f_rot,speed_rpm,amplitude_1x_m,amplitude_sub_m,frequency_sub_f,envelope_m"
    )
    .map_err(err)?;
    for i in 0..s.len() {
        writeln!(
            w,
            "{},{},{},{},{},{},{}",
            s.time_s[i],
            s.f_rot[i],
            s.f_rot[i] * spec.max_speed_rpm,
            s.amplitude_1x[i],
            s.amplitude_sub[i],
            s.frequency_sub[i],
            s.envelope[i]
        )
        .map_err(err)?;
    }
    w.flush().map_err(err)
}
