//! The run output folder as written by the run-up: `timeseries.csv` ([`Recording`]) and
//! `run.json` ([`RunInfo`]), plus the column names of the CSV ([`column`](mod@column)).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::SimError;

/// Column names of `timeseries.csv`. The run-up writes them, post-processing reads them; both
/// use these functions so the names cannot drift apart. Units are in the names (SI).
pub mod column {
    /// Time t, s.
    pub const TIME: &str = "time_s";
    /// Spin speed of the rotor, rpm.
    pub const SPEED: &str = "speed_rpm";

    /// Horizontal displacement X of rotor node `node`, m.
    pub fn x(node: &str) -> String {
        format!("x_{node}_m")
    }
    /// Vertical displacement Y of rotor node `node`, m.
    pub fn y(node: &str) -> String {
        format!("y_{node}_m")
    }
    /// Horizontal position of the journal relative to the bore centre of film `film`, m.
    pub fn ex(film: &str) -> String {
        format!("ex_{film}_m")
    }
    /// Vertical position of the journal relative to the bore centre of film `film`, m.
    pub fn ey(film: &str) -> String {
        format!("ey_{film}_m")
    }
    /// Normalised eccentricity |e|/c of film `film` (S 33), dimensionless.
    pub fn eps(film: &str) -> String {
        format!("eps_{film}")
    }
    /// Minimum lubricant fraction F over film `film`, dimensionless (1 = full film).
    pub fn fmin(film: &str) -> String {
        format!("fmin_{film}")
    }
    /// Minimum lubricant fraction F over the interior (flux-balance) nodes of film `film`,
    /// dimensionless: the minimum without the edge rows, where a free-draining edge's
    /// zero-gradient condition can leave the fraction near zero.
    pub fn fmin_interior(film: &str) -> String {
        format!("fmin_interior_{film}")
    }
    /// Horizontal film force of film `film` on the journal, N.
    pub fn fx(film: &str) -> String {
        format!("fx_{film}_N")
    }
    /// Vertical film force of film `film` on the journal, N.
    pub fn fy(film: &str) -> String {
        format!("fy_{film}_N")
    }
    /// Minimum film thickness of film `film`, m.
    pub fn hmin(film: &str) -> String {
        format!("hmin_{film}_m")
    }
    /// Power dissipated in film `film`, W.
    pub fn power(film: &str) -> String {
        format!("power_{film}_W")
    }
    /// Net side leakage of film `film` over both edges, m³/s.
    pub fn qside(film: &str) -> String {
        format!("qside_{film}_m3_s")
    }
    /// Temperature of film `film` (its viscosity and gas solubility), K.
    pub fn temp(film: &str) -> String {
        format!("temp_{film}_K")
    }
    /// Temperature of the journal of film `film` (the shaft; an outer film's ring; a thrust
    /// face's runner), K.
    pub fn temp_journal(film: &str) -> String {
        format!("temp_journal_{film}_K")
    }
    /// Temperature of the bore of film `film` (the housing; an inner film's ring), K.
    pub fn temp_bore(film: &str) -> String {
        format!("temp_bore_{film}_K")
    }
    /// Hot clearance of film `film` (smallest clearance as built plus the thermal change), m.
    pub fn clearance(film: &str) -> String {
        format!("clearance_{film}_m")
    }

    /// The columns of film `film`, in the order the run-up writes them.
    pub fn film(film: &str) -> [String; 14] {
        [
            ex(film),
            ey(film),
            eps(film),
            fmin(film),
            fmin_interior(film),
            fx(film),
            fy(film),
            hmin(film),
            power(film),
            qside(film),
            temp(film),
            temp_journal(film),
            temp_bore(film),
            clearance(film),
        ]
    }
}

/// Relative deviation of one time step from the mean step that still counts as uniform
/// sampling. The run-up interpolates to a fixed rate, so only rounding of the printed times
/// makes steps differ; 10 % accepts times printed with as few as ~7 significant digits and
/// still rejects raw adaptive integrator steps.
const UNIFORM_STEP_TOLERANCE: f64 = 0.1;

/// A recorded run: named columns of equal length, sampled uniformly in time, loaded from the
/// run-up's `timeseries.csv`.
///
/// Columns `time_s` and `speed_rpm` are required; every other column is optional and unknown
/// columns are kept (access them by name).
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Recording {
    /// Recording from column names and column data. Fails if the lengths differ, a name is
    /// repeated, `time_s` or `speed_rpm` is missing, there are fewer than two samples, or time
    /// is not increasing and uniformly sampled.
    pub fn new(names: Vec<String>, columns: Vec<Vec<f64>>) -> Result<Self, SimError> {
        Self::checked(names, columns, "recording")
    }

    fn checked(names: Vec<String>, columns: Vec<Vec<f64>>, source: &str) -> Result<Self, SimError> {
        let bad = |reason: String| SimError::Data {
            path: source.to_string(),
            reason,
        };
        if names.len() != columns.len() {
            return Err(bad(format!(
                "{} names for {} columns",
                names.len(),
                columns.len()
            )));
        }
        for (i, n) in names.iter().enumerate() {
            if names[..i].contains(n) {
                return Err(bad(format!("column `{n}` appears twice")));
            }
        }
        let rec = Self { names, columns };
        let n = rec.column(column::TIME).map_err(|_| {
            bad(format!(
                "no column `{}` (columns: {})",
                column::TIME,
                rec.names.join(", ")
            ))
        })?;
        let n = n.len();
        if rec.try_column(column::SPEED).is_none() {
            return Err(bad(format!(
                "no column `{}` (columns: {})",
                column::SPEED,
                rec.names.join(", ")
            )));
        }
        if let Some((name, c)) = rec
            .names
            .iter()
            .zip(&rec.columns)
            .find(|(_, c)| c.len() != n)
        {
            return Err(bad(format!(
                "column `{name}` has {} samples, `time_s` has {n}",
                c.len()
            )));
        }
        if n < 2 {
            return Err(bad(format!("{n} samples: need at least two")));
        }
        let t = rec.time();
        let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(bad("time_s does not increase".into()));
        }
        if let Some(i) = (1..n).find(|&i| {
            let step = t[i] - t[i - 1];
            let deviation = (step - dt).abs();
            deviation.is_nan() || deviation > UNIFORM_STEP_TOLERANCE * dt
        }) {
            return Err(bad(format!(
                "time_s is not uniformly sampled: step {} s at t = {} s, mean step {dt} s",
                t[i] - t[i - 1],
                t[i - 1]
            )));
        }
        Ok(rec)
    }

    /// Reads `timeseries.csv`: a header row of column names, then one row of numbers per
    /// sample. A last row with fewer fields than the header (a file still being written, or
    /// cut off by a crash) is dropped; any other malformed row is an error.
    pub fn from_csv(path: &Path) -> Result<Self, SimError> {
        let source = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| SimError::Data {
            path: source.clone(),
            reason: e.to_string(),
        })?;
        Self::from_csv_reader(std::io::BufReader::new(file), &source)
    }

    /// As [`Recording::from_csv`], from any reader; `source` names it in errors.
    pub fn from_csv_reader(reader: impl std::io::Read, source: &str) -> Result<Self, SimError> {
        let bad = |reason: String| SimError::Data {
            path: source.to_string(),
            reason,
        };
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(reader);
        let names: Vec<String> = rdr
            .headers()
            .map_err(|e| bad(e.to_string()))?
            .iter()
            .map(str::to_string)
            .collect();
        if names.is_empty() {
            return Err(bad("empty header row".into()));
        }
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        let mut short_row: Option<u64> = None;
        for record in rdr.records() {
            let record = record.map_err(|e| bad(e.to_string()))?;
            let line = record.position().map_or(0, |p| p.line());
            if let Some(l) = short_row {
                return Err(bad(format!(
                    "line {l} has fewer fields than the header ({})",
                    names.len()
                )));
            }
            if record.len() < names.len() {
                short_row = Some(line);
                continue;
            }
            if record.len() > names.len() {
                return Err(bad(format!(
                    "line {line} has {} fields, the header {}",
                    record.len(),
                    names.len()
                )));
            }
            for ((field, col), name) in record.iter().zip(columns.iter_mut()).zip(&names) {
                let v: f64 = field.parse().map_err(|_| {
                    bad(format!(
                        "line {line}, column `{name}`: `{field}` is not a number"
                    ))
                })?;
                col.push(v);
            }
        }
        Self::checked(names, columns, source)
    }

    /// Column names in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Whether there are no samples (never true for a constructed recording).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column `name`, or `None`.
    pub fn try_column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// The column `name`; an error naming the available columns if there is none.
    pub fn column(&self, name: &str) -> Result<&[f64], SimError> {
        self.try_column(name).ok_or_else(|| SimError::Data {
            path: "timeseries.csv".into(),
            reason: format!("no column `{name}` (columns: {})", self.names.join(", ")),
        })
    }

    /// Time t of each sample, s.
    pub fn time(&self) -> &[f64] {
        self.try_column(column::TIME).unwrap_or(&[])
    }

    /// Spin speed at each sample, rpm.
    pub fn speed_rpm(&self) -> &[f64] {
        self.try_column(column::SPEED).unwrap_or(&[])
    }

    /// Sample rate, Hz: (samples - 1) / (last time - first time).
    pub fn sample_rate(&self) -> f64 {
        let t = self.time();
        (t.len() - 1) as f64 / (t[t.len() - 1] - t[0])
    }

    /// Rotor nodes that have both an `x_NAME_m` and a `y_NAME_m` column, in file order.
    pub fn nodes(&self) -> Vec<String> {
        self.names
            .iter()
            .filter_map(|n| n.strip_prefix("x_")?.strip_suffix("_m"))
            .filter(|node| self.try_column(&column::y(node)).is_some())
            .map(str::to_string)
            .collect()
    }

    /// Films that have an `eps_NAME` column, in file order.
    pub fn films(&self) -> Vec<String> {
        self.names
            .iter()
            .filter_map(|n| n.strip_prefix("eps_"))
            .map(str::to_string)
            .collect()
    }

    /// The samples as a row-major matrix (one row per sample, one column per name), for
    /// writing `timeseries.npy`.
    pub fn to_row_major(&self) -> Vec<f64> {
        let (n, m) = (self.len(), self.columns.len());
        let mut out = Vec::with_capacity(n * m);
        for i in 0..n {
            out.extend(self.columns.iter().map(|c| c[i]));
        }
        out
    }
}

/// The run-up's `run.json`: speed range and cost of the run. Every field may be missing (the
/// file is written at the end of a run, and older or partial runs lack some keys); unknown
/// keys are kept in `extra` and copied to `summary.json`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Highest spin speed of the run-up, rpm: the reference of `f_Rot` and `f`.
    #[serde(default)]
    pub max_speed_rpm: Option<f64>,
    /// Lowest spin speed of the run-up, rpm.
    #[serde(default)]
    pub min_speed_rpm: Option<f64>,
    /// Simulated time, s.
    #[serde(default)]
    pub duration_s: Option<f64>,
    /// Rotor node whose motion is analysed (the seed's sealing disk).
    #[serde(default)]
    pub record_node: Option<String>,
    /// Names of the films with columns in `timeseries.csv`.
    #[serde(default)]
    pub films: Option<Vec<String>>,
    /// Those of them that are thrust faces (an axial displacement, no orbit: no
    /// `orbit_<film>.png`).
    #[serde(default)]
    pub thrust_films: Option<Vec<String>>,
    /// Wall-clock time of the run, s.
    #[serde(default)]
    pub wall_time_s: Option<f64>,
    /// Accepted integrator steps.
    #[serde(default)]
    pub steps: Option<u64>,
    /// Film solves (all films, all steps and Jacobian evaluations).
    #[serde(default)]
    pub film_solves: Option<u64>,
    /// Film solves that converged with an edge node's free-draining condition unsettled.
    #[serde(default)]
    pub unsettled_edge_solves: Option<u64>,
    /// Rejected integrator steps.
    #[serde(default)]
    pub rejected_steps: Option<u64>,
    /// Step attempts (accepted or rejected) whose local error the films' lubricant storage
    /// set, not the motion (`integration.storage_error_control = true`).
    #[serde(default)]
    pub storage_limited_steps: Option<u64>,
    /// Step attempts that passed the motion's error test with a film's storage error above
    /// its tolerance.
    #[serde(default)]
    pub storage_over_tolerance_steps: Option<u64>,
    /// The case that was run (a file path, or the built-in case's name).
    #[serde(default)]
    pub case: Option<String>,
    /// Newton iterations of the step equations.
    #[serde(default)]
    pub newton_iterations: Option<u64>,
    /// Resolution preset (`quick`, `seed`), if one was applied.
    #[serde(default)]
    pub preset: Option<String>,
    /// Thermal model of the run (`isothermal`, `lumped`).
    #[serde(default)]
    pub thermal_model: Option<String>,
    /// Thermal step, s (a lumped run).
    #[serde(default)]
    pub thermal_step_s: Option<f64>,
    /// Updates of the thermal state (a lumped run).
    #[serde(default)]
    pub thermal_updates: Option<u64>,
    /// The largest relative energy-balance error of any film in any thermal update.
    #[serde(default)]
    pub thermal_balance_error: Option<f64>,
    /// Wall time spent in the thermal state's bookkeeping and updates, s.
    #[serde(default)]
    pub thermal_wall_time_s: Option<f64>,
    /// Of it, the 3-D energy systems' solves (`"adiabatic"`, `"3d"`), s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_energy_wall_time_s: Option<f64>,
    /// The 3-D energy systems' solves, their Krylov iterations and preconditioner
    /// factorisations, `[solves, iterations, factorisations]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_energy_solves: Option<[u64; 3]>,
    /// Each film's modified Reynolds number `ρ Ω c²/η` at the highest speed (fluid inertia,
    /// neglected by the Reynolds equation, matters above 1), by film name.
    #[serde(default)]
    pub modified_reynolds: Option<std::collections::BTreeMap<String, f64>>,
    /// Keys this version does not know, kept as they are.
    #[serde(flatten)]
    pub extra: serde_json::Map<String, serde_json::Value>,
}

impl RunInfo {
    /// Reads `run.json`. A missing file gives `Ok(None)`; an unreadable or malformed one is an
    /// error.
    pub fn from_json_file(path: &Path) -> Result<Option<Self>, SimError> {
        let source = path.display().to_string();
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => {
                return Err(SimError::Data {
                    path: source,
                    reason: e.to_string(),
                });
            }
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| SimError::Data {
                path: source,
                reason: e.to_string(),
            })
    }
}
