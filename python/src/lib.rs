//! `whirl._whirl`: the native module of the Python package `whirl`.
//!
//! Every function runs the very library function the `whirl` command runs and returns the
//! text the command prints with `--json` (the Python side parses it), so a result is the
//! command's to the last bit. A case comes as a file path or as TOML text (the Python side
//! turns a dict into TOML text); the Python interpreter is released while a case runs.

use std::path::{Path, PathBuf};

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use whirl_sim::SimError;
use whirl_sim::cli::{bearing, modes, monitor, runup};
use whirl_sim::config::{BearingCase, ModesCase, RunUpCase, ThrustCase};

create_exception!(
    whirl,
    WhirlError,
    PyValueError,
    "An invalid case or a failed run; the message is the `whirl` command's (it names the key \
     and its unit)."
);

/// The name of a case given as text, in error messages.
const TEXT: &str = "<text>";

/// The one-line message of the `whirl` command: the error and its causes, a cause whose text
/// already ends the line not repeated.
fn message(e: &SimError) -> String {
    let mut line = String::new();
    let mut cause: Option<&dyn std::error::Error> = Some(e);
    while let Some(c) = cause {
        let text = c.to_string();
        if !line.ends_with(&text) {
            if !line.is_empty() {
                line += ": ";
            }
            line += &text;
        }
        cause = c.source();
    }
    line
}

fn err(e: SimError) -> PyErr {
    WhirlError::new_err(message(&e))
}

/// A case: the file at `path`, else the TOML `text`.
enum Source {
    File(PathBuf),
    Text(String),
}

impl Source {
    fn new(path: Option<PathBuf>, text: Option<String>) -> PyResult<Self> {
        match (path, text) {
            (Some(p), None) => Ok(Self::File(p)),
            (None, Some(t)) => Ok(Self::Text(t)),
            _ => Err(PyValueError::new_err("give exactly one of path and text")),
        }
    }
}

/// `whirl bearing CASE --json`: one journal film or floating ring.
#[pyfunction]
#[pyo3(signature = (path=None, text=None))]
fn bearing_json(py: Python<'_>, path: Option<PathBuf>, text: Option<String>) -> PyResult<String> {
    let source = Source::new(path, text)?;
    py.detach(|| {
        let case = match &source {
            Source::File(p) => BearingCase::from_file(p)?,
            Source::Text(t) => BearingCase::from_toml(t)?,
        };
        bearing::run_case(&case, true)
    })
    .map_err(err)
}

/// `whirl thrust CASE --json`: one thrust-bearing face.
#[pyfunction]
#[pyo3(signature = (path=None, text=None))]
fn thrust_json(py: Python<'_>, path: Option<PathBuf>, text: Option<String>) -> PyResult<String> {
    let source = Source::new(path, text)?;
    py.detach(|| {
        let case = match &source {
            Source::File(p) => ThrustCase::from_file(p)?,
            Source::Text(t) => ThrustCase::from_toml(t)?,
        };
        whirl_sim::cli::thrust::run_case(&case, true)
    })
    .map_err(err)
}

/// `whirl modes ROTOR --json`: the Campbell diagram of a rotor on linear bearings.
#[pyfunction]
#[pyo3(signature = (path=None, text=None))]
fn modes_json(py: Python<'_>, path: Option<PathBuf>, text: Option<String>) -> PyResult<String> {
    let source = Source::new(path, text)?;
    py.detach(|| {
        let case = match &source {
            Source::File(p) => {
                let name = p.display().to_string();
                ModesCase::from_toml(&name, &whirl_sim::config::read_case(p)?)?
            }
            Source::Text(t) => ModesCase::from_toml(TEXT, t)?,
        };
        let (_, diagram) = modes::solve(&case)?;
        modes::json(&modes::ModesReport::new(&diagram))
    })
    .map_err(err)
}

/// `whirl runup CASE --out OUT [--preset P] --json`: the run-up into the folder `out`;
/// returns summary.json's text. Neither path nor text: the built-in turbocharger (quick
/// preset unless `preset` is given). A text case's `rotor_file` is relative to `base_dir`.
#[pyfunction]
#[pyo3(signature = (out, path=None, text=None, base_dir=None, preset=None, progress=false))]
fn runup_json(
    py: Python<'_>,
    out: PathBuf,
    path: Option<PathBuf>,
    text: Option<String>,
    base_dir: Option<PathBuf>,
    preset: Option<&str>,
    progress: bool,
) -> PyResult<String> {
    let preset = match preset {
        None => None,
        Some("quick") => Some(runup::Preset::Quick),
        Some("seed") => Some(runup::Preset::Seed),
        Some(p) => {
            return Err(WhirlError::new_err(format!(
                "preset: unknown preset `{p}` (quick or seed)"
            )));
        }
    };
    let source = match (path, text) {
        (None, None) => None,
        (p, t) => Some(Source::new(p, t)?),
    };
    let args = runup::RunUpArgs {
        case: None,
        out,
        preset: None,
        quiet: !progress,
        json: true,
        // A run folder that survives a killed worker: `whirl runup CASE --resume DIR`.
        checkpoint_every: 30.0,
        checkpoint_every_steps: None,
        resume: None,
    };
    py.detach(|| {
        let (case, rotor, name, preset) = match &source {
            Some(Source::File(p)) => {
                let (c, r) = RunUpCase::from_file(p)?;
                (c, r, p.display().to_string(), preset)
            }
            Some(Source::Text(t)) => {
                let c = RunUpCase::from_toml(t)?;
                let r = c.rotor(base_dir.as_deref().unwrap_or(Path::new(".")))?;
                (c, r, TEXT.to_string(), preset)
            }
            None => {
                let (c, r) = runup::builtin()?;
                let p = preset.or(Some(runup::Preset::Quick));
                (c, r, "built-in turbocharger".to_string(), p)
            }
        };
        runup::run_case(&args, case, &rotor, &name, preset)
    })
    .map_err(err)
}

/// `whirl monitor INPUT --json`: the condition monitor over a CSV of probe samples or a
/// run-up folder. Options as the command's (None: its defaults); no files unless `out`.
#[pyfunction]
#[pyo3(signature = (
    input, bearing=None, whirl_threshold=None, sync_alarm=None, drift_limit=None,
    hysteresis=0.7, persistence=2, temperature=None, out=None
))]
#[allow(clippy::too_many_arguments)]
fn monitor_json(
    py: Python<'_>,
    input: PathBuf,
    bearing: Option<PathBuf>,
    whirl_threshold: Option<f64>,
    sync_alarm: Option<f64>,
    drift_limit: Option<f64>,
    hysteresis: f64,
    persistence: u8,
    temperature: Option<f64>,
    out: Option<PathBuf>,
) -> PyResult<String> {
    let args = monitor::MonitorArgs {
        input,
        json: true,
        whirl_threshold,
        sync_alarm,
        drift_limit,
        hysteresis,
        persistence,
        bearing,
        temperature,
        no_plot: out.is_none(),
        out,
    };
    py.detach(|| monitor::run(&args)).map_err(err)
}

/// The native module.
#[pymodule]
fn _whirl(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("WhirlError", m.py().get_type::<WhirlError>())?;
    m.add_function(wrap_pyfunction!(bearing_json, m)?)?;
    m.add_function(wrap_pyfunction!(thrust_json, m)?)?;
    m.add_function(wrap_pyfunction!(modes_json, m)?)?;
    m.add_function(wrap_pyfunction!(runup_json, m)?)?;
    m.add_function(wrap_pyfunction!(monitor_json, m)?)?;
    Ok(())
}
