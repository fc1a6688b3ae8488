//! `report.html`: one self-contained page per run folder (or per pair of runs, e.g. two-phase
//! vs half-Sommerfeld), with the seed's Table 1 side by side with the run's figures and the
//! plots in the order of the seed's Figs. 13-19. The PNGs are embedded as data URIs, so the
//! page opens anywhere, can be mailed and archived, and needs no server or network.

use std::fmt::Write;
use std::path::Path;

use base64::Engine;

use super::Summary;
use crate::SimError;

/// Name of the page [`write()`] writes.
pub const REPORT_FILE: &str = "report.html";

/// The seed's Table 1 and its lubricant-fraction figures (Ziese et al., J. Eng. Gas Turbines
/// Power 144 (2022), DOI 10.1115/1.4053266, section 3): `f_Rot = speed / max speed`,
/// `f = frequency / max speed`.
pub mod seed {
    /// One row of the seed's Table 1.
    #[derive(Clone, Copy, Debug)]
    pub struct Row {
        /// Row label.
        pub label: &'static str,
        /// Synchronous resonance, `f_Rot`.
        pub resonance_f_rot: f64,
        /// Start of oil whip, `f_Rot`.
        pub whip_onset_f_rot: f64,
        /// Response frequency at the start of the whip, `f`.
        pub whip_frequency_f: f64,
        /// `f_Rot` of the largest envelope amplitude (section 3.2).
        pub max_amplitude_f_rot: f64,
    }

    /// Measurement, half-Sommerfeld and two-phase simulations (Table 1; section 3.2 for the
    /// largest amplitude's speed).
    pub const TABLE_1: [Row; 3] = [
        Row {
            label: "seed: measurement",
            resonance_f_rot: 0.24,
            whip_onset_f_rot: 0.48,
            whip_frequency_f: 0.16,
            max_amplitude_f_rot: 0.65,
        },
        Row {
            label: "seed: half-Sommerfeld",
            resonance_f_rot: 0.23,
            whip_onset_f_rot: 0.66,
            whip_frequency_f: 0.18,
            max_amplitude_f_rot: 0.68,
        },
        Row {
            label: "seed: two-phase",
            resonance_f_rot: 0.23,
            whip_onset_f_rot: 0.50,
            whip_frequency_f: 0.15,
            max_amplitude_f_rot: 0.51,
        },
    ];

    /// The two-phase simulation's minimum lubricant fractions over the run (section 3.5,
    /// Fig. 17), as text: inner gaps, outer gaps, thrust films.
    pub const LUBRICANT_FRACTION: [&str; 3] = [
        "0.30-0.52",
        "0.68-1.00 (compressor), 0.55-0.90 (turbine)",
        "1.00",
    ];
}

/// One run on the page: its label, folder and summary.
pub struct Run<'a> {
    /// Label of its rows and figure captions (e.g. the cavitation model).
    pub label: String,
    /// The run folder (its PNGs are read from there).
    pub dir: &'a Path,
    /// Its summary.
    pub summary: &'a Summary,
}

/// The figures of the page: file, the seed's figure it corresponds to, caption.
const FIGURES: [(&str, &str, &str); 6] = [
    (
        "spectrogram.png",
        "Fig. 13",
        "Spectrogram of the horizontal motion at the record node (1x and 0.5x dashed; the resonance and whip onset dotted).",
    ),
    (
        "envelope.png",
        "Fig. 14",
        "Envelope amplitude s_x (half the distance between the upper and lower envelope) with the 1x and subsynchronous amplitudes and the whip threshold.",
    ),
    (
        "eccentricity.png",
        "Fig. 15",
        "Eccentricity of every film over the run (inner films: shaft in ring; outer films: ring in housing).",
    ),
    (
        "fmin.png",
        "Fig. 17",
        "Minimum lubricant fraction of every film (thrust, inner and outer films).",
    ),
    (
        "temperature.png",
        "Fig. 18",
        "Film and ring temperatures (only when the thermal state moves).",
    ),
    (
        "clearance.png",
        "Fig. 19",
        "Hot clearances relative to the start's (only when the thermal state moves).",
    ),
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.digits$}"),
        _ => "&ndash;".into(),
    }
}

/// The range `lo-hi` of the films' smallest lubricant fractions among the films `pick`
/// selects (over the whole film, or over the interior nodes), or a dash.
fn fraction_range(s: &Summary, interior: bool, pick: impl Fn(&str) -> bool) -> String {
    let v: Vec<f64> = s
        .film_extremes
        .iter()
        .filter(|(name, _)| pick(name))
        .filter_map(|(_, e)| {
            if interior {
                e.fmin_interior_min
            } else {
                Some(e.fmin_min)
            }
        })
        .filter(|v| v.is_finite())
        .collect();
    if v.is_empty() {
        return "&ndash;".into();
    }
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if hi - lo < 5e-3 {
        format!("{lo:.2}")
    } else {
        format!("{lo:.2}-{hi:.2}")
    }
}

/// The films' smallest lubricant fractions, whole film and (in parentheses) interior.
fn with_interior(s: &Summary, pick: impl Fn(&str) -> bool) -> String {
    let all = fraction_range(s, false, &pick);
    let interior = fraction_range(s, true, &pick);
    if interior == "&ndash;" || interior == all {
        all
    } else {
        format!("{all} ({interior})")
    }
}

/// The page's HTML for `runs` (one or more; the first is the page's own folder).
pub fn page(runs: &[Run<'_>]) -> Result<String, SimError> {
    let mut h = String::new();
    let title = match runs {
        [one] => format!("whirl run-up report: {}", one.label),
        _ => format!(
            "whirl run-up report: {}",
            runs.iter()
                .map(|r| r.label.as_str())
                .collect::<Vec<_>>()
                .join(" vs ")
        ),
    };
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\n\
         body {{ font-family: sans-serif; margin: 2em; max-width: 2200px; color: #222; }}\n\
         table {{ border-collapse: collapse; margin: 1em 0; }}\n\
         th, td {{ border: 1px solid #999; padding: 0.3em 0.7em; text-align: right; }}\n\
         th:first-child, td:first-child {{ text-align: left; }}\n\
         tr.seed td {{ color: #555; background: #f4f4f4; }}\n\
         .figs {{ display: flex; flex-wrap: wrap; gap: 1em; }}\n\
         figure {{ margin: 0; flex: 1 1 600px; max-width: 1100px; }}\n\
         figure img {{ width: 100%; height: auto; border: 1px solid #ccc; }}\n\
         figcaption {{ font-size: 0.9em; color: #444; }}\n\
         </style>\n</head>\n<body>\n<h1>{}</h1>\n",
        esc(&title),
        esc(&title)
    );
    // Runs.
    h.push_str("<h2>Runs</h2>\n<table id=\"runs\">\n<tr><th>run</th><th>case</th><th>preset</th><th>thermal</th><th>speed (rpm)</th><th>ramp (s)</th><th>steps</th><th>film solves</th><th>wall time (s)</th></tr>\n");
    for r in runs {
        let i = &r.summary.run;
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} &rarr; {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&r.label),
            esc(i.case.as_deref().unwrap_or("")),
            esc(i.preset.as_deref().unwrap_or("as written")),
            esc(i.thermal_model.as_deref().unwrap_or("")),
            num(i.min_speed_rpm, 0),
            num(i.max_speed_rpm, 0),
            num(i.duration_s, 2),
            i.steps.map_or("&ndash;".into(), |v| v.to_string()),
            i.film_solves.map_or("&ndash;".into(), |v| v.to_string()),
            num(i.wall_time_s, 1),
        );
    }
    h.push_str("</table>\n");
    // Table 1.
    h.push_str(
        "<h2>The seed's Table 1 and this model</h2>\n\
         <p>f_Rot = speed / max speed, f = frequency / max speed. Minimum lubricant fractions: \
         the range of the films' smallest values over the run, over the whole film and (in \
         parentheses) over its interior nodes, the edges left out; the seed's are its \
         two-phase simulation's over the whole film (section 3.5).</p>\n<table id=\"table1\">\n<tr><th>row</th>\
         <th>synchronous resonance f_Rot</th><th>start of oil whip f_Rot</th>\
         <th>response frequency f</th><th>largest amplitude at f_Rot</th>\
         <th>F_min inner gaps</th><th>F_min outer gaps</th><th>F_min thrust films</th></tr>\n",
    );
    for (k, s) in seed::TABLE_1.iter().enumerate() {
        let lub = if k == 2 {
            seed::LUBRICANT_FRACTION.map(String::from)
        } else {
            ["".into(), "".into(), "".into()]
        };
        let _ = writeln!(
            h,
            "<tr class=\"seed\"><td>{}</td><td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(s.label),
            s.resonance_f_rot,
            s.whip_onset_f_rot,
            s.whip_frequency_f,
            s.max_amplitude_f_rot,
            lub[0],
            lub[1],
            lub[2]
        );
    }
    for r in runs {
        let s = r.summary;
        let thrust: Vec<String> = s.run.thrust_films.clone().unwrap_or_default();
        let is_thrust = |n: &str| thrust.iter().any(|t| t == n);
        let _ = writeln!(
            h,
            "<tr class=\"run\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&r.label),
            num(s.figures.synchronous_resonance_f_rot, 3),
            num(s.figures.whip_onset_f_rot, 3),
            num(s.figures.whip_frequency_f, 3),
            num(s.figures.max_amplitude_f_rot, 3),
            with_interior(s, |n| n.ends_with("_inner")),
            with_interior(s, |n| n.ends_with("_outer")),
            with_interior(s, is_thrust),
        );
    }
    h.push_str("</table>\n");
    // Film extremes.
    h.push_str("<h2>Film extremes</h2>\n<table id=\"films\">\n<tr><th>run</th><th>film</th><th>largest eccentricity</th><th>at f_Rot</th><th>smallest F_min</th><th>at f_Rot</th><th>hottest (K)</th><th>at f_Rot</th></tr>\n");
    for r in runs {
        for (name, e) in &r.summary.film_extremes {
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{:.3}</td><td>{}</td><td>{:.3}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&r.label),
                esc(name),
                e.eps_max,
                num(Some(e.eps_max_f_rot), 3),
                e.fmin_min,
                num(Some(e.fmin_min_f_rot), 3),
                num(e.temperature_max_K, 1),
                num(e.temperature_max_f_rot, 3),
            );
        }
    }
    h.push_str("</table>\n");
    // Figures, the seed's order; orbits (Fig. 16) after the eccentricities.
    let mut figures: Vec<(String, String, String)> = FIGURES
        .iter()
        .map(|(f, n, c)| (f.to_string(), n.to_string(), c.to_string()))
        .collect();
    let mut orbit_files: Vec<String> = Vec::new();
    for r in runs {
        for f in &r.summary.files {
            if f.starts_with("orbit_") && f.ends_with(".png") && !orbit_files.contains(f) {
                orbit_files.push(f.clone());
            }
        }
    }
    let orbits = orbit_files.into_iter().map(|f| {
        let what = f
            .trim_start_matches("orbit_")
            .trim_end_matches(".png")
            .to_string();
        (
            f,
            "Fig. 16".to_string(),
            format!(
                "Orbits of {what} at the requested speeds (f_Rot 0.48, 0.62, 0.97 by default)."
            ),
        )
    });
    let at = figures
        .iter()
        .position(|f| f.1 == "Fig. 17")
        .unwrap_or(figures.len());
    figures.splice(at..at, orbits);
    let engine = base64::engine::general_purpose::STANDARD;
    for (file, fig, caption) in &figures {
        let present: Vec<&Run<'_>> = runs
            .iter()
            .filter(|r| r.summary.files.iter().any(|f| f == file))
            .collect();
        if present.is_empty() {
            continue;
        }
        let _ = writeln!(
            h,
            "<h2>{} ({fig})</h2>\n<div class=\"figs\">",
            esc(file.trim_end_matches(".png"))
        );
        for r in present {
            let path = r.dir.join(file);
            let bytes = std::fs::read(&path).map_err(|e| SimError::output(path.display(), e))?;
            let _ = writeln!(
                h,
                "<figure><img alt=\"{} of {}\" src=\"data:image/png;base64,{}\"><figcaption>{}: {}</figcaption></figure>",
                esc(file),
                esc(&r.label),
                engine.encode(&bytes),
                esc(&r.label),
                esc(caption)
            );
        }
        h.push_str("</div>\n");
    }
    // After loading, the page notes on <body> how many of its images decoded (a check for
    // tests and archiving scripts that read the rendered page; the page needs no script).
    h.push_str(
        "<p>Every figure and key: docs/output.md; the comparison with the seed: docs/seed-comparison.md.</p>\n\
         <script>addEventListener('load', () => { document.body.dataset.imagesDecoded = \
         Array.from(document.images).filter(i => i.complete && i.naturalWidth > 0).length; });</script>\n\
         </body>\n</html>\n",
    );
    Ok(h)
}

/// Writes [`page`] of `runs` to `<runs[0].dir>/report.html` (through a temporary file, so a
/// failed write never leaves a partial page).
pub fn write(runs: &[Run<'_>]) -> Result<std::path::PathBuf, SimError> {
    let Some(first) = runs.first() else {
        return Err(SimError::config("report", "no run to report"));
    };
    let html = page(runs)?;
    let path = first.dir.join(REPORT_FILE);
    let tmp = first.dir.join(format!("{REPORT_FILE}.tmp"));
    std::fs::write(&tmp, html).map_err(|e| SimError::output(tmp.display(), e))?;
    std::fs::rename(&tmp, &path).map_err(|e| SimError::output(path.display(), e))?;
    Ok(path)
}
