//! The run-up case file (TOML): rotor tables, film bearings, speed ramp, integration and
//! output. SI units unless a key says otherwise. See `docs/runup.md`.

use super::check::{non_negative, positive};
use super::{
    BearingConfig, CavitationConfig, DiskConfig, FluidConfig, GeometryConfig, GridConfig,
    MaterialConfig, ModesCase, RotorConfig, ShaftConfig, UnbalanceConfig, parse_error, read_case,
};
use crate::SimError;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A run-up case.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunUpCase {
    /// Path of a rotor file (`whirl modes` format) relative to this file, instead of inline
    /// rotor tables.
    pub rotor_file: Option<PathBuf>,
    /// Shaft material (inline rotor).
    pub material: Option<MaterialConfig>,
    /// Shaft elements (inline rotor).
    #[serde(default)]
    pub shaft: Vec<ShaftConfig>,
    /// Rigid disks (inline rotor).
    #[serde(default)]
    pub disk: Vec<DiskConfig>,
    /// Linear bearings and seals (inline rotor).
    #[serde(default)]
    pub bearing: Vec<BearingConfig>,
    /// Unbalances (added to those of the rotor file).
    #[serde(default)]
    pub unbalance: Vec<UnbalanceConfig>,
    /// Nonlinear journal films between rotor nodes and the housing.
    pub film: Vec<FilmConfig>,
    /// Thrust-bearing faces at rotor nodes (thrust collars), one table per face.
    #[serde(default)]
    pub thrust: Vec<ThrustFaceConfig>,
    /// Speed ramp.
    pub speed: SpeedConfig,
    /// Speed-dependent axial force on the rotor (`[axial_load]`).
    pub axial_load: Option<AxialLoadConfig>,
    /// Time integration.
    #[serde(default)]
    pub integration: IntegrationConfig,
    /// Recording.
    #[serde(default)]
    pub output: OutputConfig,
    /// Thermal state of the films and rings (`[thermal]`; isothermal by default).
    #[serde(default)]
    pub thermal: super::RunUpThermalConfig,
    /// Set when a speed table came with ramp keys (an error reported by `validate`).
    #[serde(skip)]
    speed_table_with_ramp: bool,
}

/// Which way a thrust face carries the collar.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
pub enum FaceDirection {
    /// The pads sit on the collar's −z side: the film pushes the rotor towards +z, and the
    /// rotor's +z displacement opens it.
    #[serde(rename = "+z")]
    PlusZ,
    /// The pads sit on the collar's +z side: the film pushes towards −z.
    #[serde(rename = "-z")]
    MinusZ,
}

impl FaceDirection {
    /// +1 or −1: the face's film coordinates are this times the rotor's `(z, θ_x, θ_y)`.
    pub fn sign(self) -> f64 {
        match self {
            Self::PlusZ => 1.0,
            Self::MinusZ => -1.0,
        }
    }
}

/// `[[thrust]]`: one face of a thrust bearing at a rotor node (the collar), coupling the
/// rotor's axial DOF and the node's tilts (docs/runup.md, docs/thrust.md).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustFaceConfig {
    /// Name used in output columns (letters, digits, `-`, `_`).
    pub name: String,
    /// Rotor node of the collar.
    pub node: u16,
    /// `"+z"`: the film pushes the collar towards +z; `"-z"`: towards −z.
    pub direction: FaceDirection,
    /// Film at the flat land with the rotor at z = 0, untilted, m (half the axial play of a
    /// double-acting bearing).
    pub land_gap: f64,
    /// Pads (as in `whirl thrust`).
    pub geometry: super::ThrustGeometryConfig,
    /// Lubricant.
    pub fluid: FluidConfig,
    /// Cavitation model.
    #[serde(default)]
    pub cavitation: CavitationConfig,
    /// Grid of one pad (default `[15, 8]`).
    #[serde(default = "default_thrust_grid")]
    pub grid: super::ThrustGridConfig,
    /// Ambient pressure at the inner and outer radius, Pa absolute (default 1e5).
    #[serde(default = "default_ambient")]
    pub ambient_pressure: f64,
    /// Supply pressure in the feed grooves, Pa absolute (default: ambient).
    pub supply_pressure: Option<f64>,
    /// The runner's centrifugal radial flow (default true).
    #[serde(default = "default_tilt")]
    pub centrifugal: bool,
    /// Seal the outer rim: no oil leaves there (default false).
    #[serde(default)]
    pub sealed_outer_rim: bool,
    /// Film temperature against speed, `[[rev/min, K], ...]` increasing in speed, linear
    /// between points and constant beyond (default: `fluid.temperature` throughout).
    #[serde(default)]
    pub temperature_table: Vec<[f64; 2]>,
}

fn default_thrust_grid() -> super::ThrustGridConfig {
    super::ThrustGridConfig { per_pad: [15, 8] }
}

/// `[[film]]`: a journal film at a rotor node.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilmConfig {
    /// Name used in output columns (letters, digits, `-`, `_`).
    pub name: String,
    /// Rotor node of the journal.
    pub node: u16,
    /// Geometry (as in `whirl bearing`).
    pub geometry: GeometryConfig,
    /// Lubricant.
    pub fluid: FluidConfig,
    /// Cavitation model.
    #[serde(default)]
    pub cavitation: CavitationConfig,
    /// Grid (32x8, 48x10, 80x13 or 160x26).
    #[serde(default = "default_film_grid")]
    pub grid: GridConfig,
    /// Ambient pressure, Pa absolute (default 1e5).
    #[serde(default = "default_ambient")]
    pub ambient_pressure: f64,
    /// Supply pressure in the grooves, Pa absolute (default: ambient).
    pub supply_pressure: Option<f64>,
    /// Whether the journal's tilt (the rotor's slope at the node) enters the film gap and the
    /// film's tilting moments act on the rotor (default true). `false` models a
    /// self-aligning bearing: the film sees the journal's translation only.
    #[serde(default = "default_tilt")]
    pub tilt: bool,
    /// A floating ring between this journal film and the housing (`[film.ring]`).
    pub ring: Option<super::RingConfig>,
}

fn default_film_grid() -> GridConfig {
    GridConfig { nx: 48, ny: 10 }
}
fn default_tilt() -> bool {
    true
}
fn default_ambient() -> f64 {
    1.0e5
}

/// `[speed]`: linear ramp Ω(t) from `min_rpm` to `max_rpm` over `duration`, or a table of
/// (time, speed) points, piecewise linear (`table = [[0.0, 4000.0], [3.0, 20000.0], ...]`,
/// s and rev/min, times from 0 and increasing). With a table the ramp keys are filled in from
/// it (first speed, largest speed, last time) and must not be given.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedConfig {
    /// Speed at t = 0, rev/min (> 0: the films need speed to carry the rotor).
    #[serde(default)]
    pub min_rpm: f64,
    /// Speed at the end, rev/min (the largest speed of a table).
    #[serde(default)]
    pub max_rpm: f64,
    /// Ramp duration, s.
    #[serde(default)]
    pub duration: f64,
    /// Speed table [[t (s), speed (rev/min)], ...] instead of the ramp.
    pub table: Option<Vec<[f64; 2]>>,
}

impl SpeedConfig {
    /// The profile's points (t s, Ω rev/min): the table, or the ramp's two ends.
    pub fn points(&self) -> Vec<[f64; 2]> {
        match &self.table {
            Some(t) => t.clone(),
            None => vec![[0.0, self.min_rpm], [self.duration, self.max_rpm]],
        }
    }

    /// Fills the ramp keys from a table (first speed, largest speed, last time).
    fn resolve(&mut self) {
        if let Some(t) = &self.table
            && let (Some(first), Some(last)) = (t.first(), t.last())
        {
            self.min_rpm = first[1];
            self.max_rpm = t.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
            self.duration = last[0];
        }
    }

    /// Stretches the profile to `duration` s (presets), keeping its shape.
    pub fn set_duration(&mut self, duration: f64) {
        if let Some(t) = &mut self.table
            && self.duration > 0.0
        {
            let k = duration / self.duration;
            for p in t.iter_mut() {
                p[0] *= k;
            }
        }
        self.duration = duration;
    }

    fn validate(&self, table_given_with_ramp: bool) -> Result<(), SimError> {
        if table_given_with_ramp {
            return Err(SimError::config(
                "speed.table",
                "give either the table or min_rpm, max_rpm and duration, not both",
            ));
        }
        if let Some(t) = &self.table {
            if t.len() < 2 {
                return Err(SimError::config(
                    "speed.table",
                    "needs at least two [time (s), speed (rev/min)] points",
                ));
            }
            if t[0][0] != 0.0 {
                return Err(SimError::config("speed.table", "must start at time 0 (s)"));
            }
            for (n, w) in t.windows(2).enumerate() {
                if !(w[1][0].is_finite() && w[1][0] > w[0][0]) {
                    return Err(SimError::config(
                        format!("speed.table[{}]", n + 1),
                        "times must increase (s)",
                    ));
                }
            }
            for (n, p) in t.iter().enumerate() {
                positive(&format!("speed.table[{n}]"), p[1], "rev/min")?;
            }
        }
        for (k, v) in [
            ("speed.min_rpm", self.min_rpm),
            ("speed.max_rpm", self.max_rpm),
            ("speed.duration", self.duration),
        ] {
            positive(k, v, if k.ends_with("rpm") { "rev/min" } else { "s" })?;
        }
        // Equal speeds are a run at constant speed; below is a run-down.
        if self.table.is_none() && self.max_rpm < self.min_rpm {
            return Err(SimError::config(
                "speed.max_rpm",
                format!(
                    "{} rev/min is below speed.min_rpm = {} rev/min (a run-down: give \
                     speed.table)",
                    self.max_rpm, self.min_rpm
                ),
            ));
        }
        Ok(())
    }
}

/// `[axial_load]`: axial force on the rotor (e.g. the gas forces on compressor and turbine
/// wheels) as a function of speed, piecewise linear and constant beyond the table's ends.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxialLoadConfig {
    /// `[[speed (rev/min), force (N, along +Z)], ...]`, speeds increasing.
    pub table: Vec<[f64; 2]>,
}

impl AxialLoadConfig {
    /// Force at `rpm`, N.
    pub fn force(&self, rpm: f64) -> f64 {
        let t = &self.table;
        match t.iter().position(|p| p[0] > rpm) {
            Some(0) => t[0][1],
            Some(i) => {
                let (a, b) = (t[i - 1], t[i]);
                a[1] + (b[1] - a[1]) * (rpm - a[0]) / (b[0] - a[0])
            }
            None => t[t.len() - 1][1],
        }
    }
}

/// `[integration]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegrationConfig {
    /// Relative tolerance of the local error (default 1e-4, as the seed).
    #[serde(default = "default_tol")]
    pub rtol: f64,
    /// Absolute tolerance of the local error, as a fraction of the smallest film clearance
    /// (default 1e-4: displacements are measured in clearances).
    #[serde(default = "default_tol")]
    pub atol: f64,
    /// Largest step, s (default: 1/20 of a revolution at max speed).
    pub max_step: Option<f64>,
    /// Interior fixed-interface modes of the Craig-Bampton reduction (film and record nodes
    /// stay physical); default 6.
    #[serde(default = "default_modes")]
    pub interior_modes: usize,
    /// Gravity along −Y, m/s² (default 9.80665).
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    /// Mass-conserving film history (`true`) or quasi-static films.
    #[serde(default = "default_true")]
    pub film_history: bool,
    /// Time integrator of the whole system (motion and film contents): `"tr-bdf2"`
    /// (default: TR-BDF2, Bank et al. 1985, each step a trapezoidal stage over
    /// `γ = 2 − √2` of it and a second-order backward difference over the rest, for the
    /// rotor and the film contents alike: second order and L-stable, the films exactly
    /// conservative; two corrector solves a step, but in the Jeffcott and turbocharger
    /// run-ups under half the steps of the trapezoidal rule, and a half to a fifth of its
    /// wall time) or `"trapezoidal"` (the trapezoidal rule for the motion, the films'
    /// history by `history_scheme`, first order with the default split).
    #[serde(default)]
    pub method: IntegrationMethod,
    /// Time scheme of the films' lubricant history under `method = "trapezoidal"`:
    /// `"split"` (default: `F₋₁ ḣ + h ΔF/Δt`
    /// with the motion's own rate, first order, conservative to `F₋₁ (Δh − ḣΔt)` per step),
    /// `"bdf2"` (the content's second-order backward difference: exactly conservative and
    /// second order against a prescribed motion, but against the trapezoidal motion its squeeze
    /// from past contents put the Jeffcott growth rates 20 % off, and the Jeffcott run-up took
    /// 2.4 times the steps) or `"euler"` (the content's backward Euler: exactly conservative,
    /// first order).
    #[serde(default)]
    pub history_scheme: Option<HistoryScheme>,
    /// Whether the films' lubricant storage error (the history's local error per node, RMS
    /// over a film) limits the step like the motion's error (`true`), or is only counted
    /// (`false`). Default: `true` under `method = "tr-bdf2"` (measured: 1.7 % more steps in
    /// the Jeffcott run-up, none in the turbocharger's), `false` under `"trapezoidal"`
    /// (its first-order split history over a cavitation front forces small steps in deep
    /// whip).
    #[serde(default)]
    pub storage_error_control: Option<bool>,
}

/// `integration.method`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegrationMethod {
    /// The trapezoidal rule (average acceleration), one corrector a step.
    Trapezoidal,
    /// TR-BDF2 for the motion and the film contents together.
    #[default]
    TrBdf2,
}

impl IntegrationConfig {
    /// Whether the films' storage error limits the step (`storage_error_control`, or its
    /// default for the method).
    pub fn storage_control(&self) -> bool {
        self.storage_error_control
            .unwrap_or(self.method == IntegrationMethod::TrBdf2)
    }

    /// The films' history scheme: TR-BDF2's own under `method = "tr-bdf2"`, else
    /// `history_scheme` (default split). Errors: a `history_scheme` set with
    /// `method = "tr-bdf2"`.
    pub fn film_scheme(&self) -> Result<whirl_kernel::TimeScheme, SimError> {
        match (self.method, self.history_scheme) {
            (IntegrationMethod::TrBdf2, None) => Ok(whirl_kernel::TimeScheme::TrBdf2),
            (IntegrationMethod::TrBdf2, Some(_)) => Err(SimError::config(
                "integration.history_scheme",
                "applies to method = \"trapezoidal\" only: under \"tr-bdf2\" the film \
                 contents follow the integrator's own stages (remove the key)",
            )),
            (IntegrationMethod::Trapezoidal, s) => Ok(s.unwrap_or_default().kernel()),
        }
    }
}

/// `integration.history_scheme`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HistoryScheme {
    /// The product-rule split with the motion's rate ([`whirl_kernel::TimeScheme::Split`]).
    #[default]
    Split,
    /// The content's second-order backward difference ([`whirl_kernel::TimeScheme::Bdf2`]).
    Bdf2,
    /// The content's backward Euler ([`whirl_kernel::TimeScheme::BackwardEuler`]).
    Euler,
}

impl HistoryScheme {
    /// The kernel's scheme.
    pub fn kernel(self) -> whirl_kernel::TimeScheme {
        match self {
            Self::Split => whirl_kernel::TimeScheme::Split,
            Self::Bdf2 => whirl_kernel::TimeScheme::Bdf2,
            Self::Euler => whirl_kernel::TimeScheme::BackwardEuler,
        }
    }
}

fn default_tol() -> f64 {
    1e-4
}
fn default_modes() -> usize {
    6
}
fn default_gravity() -> f64 {
    crate::units::STANDARD_GRAVITY
}
fn default_true() -> bool {
    true
}

impl Default for IntegrationConfig {
    fn default() -> Self {
        Self {
            rtol: default_tol(),
            atol: default_tol(),
            max_step: None,
            interior_modes: default_modes(),
            gravity: default_gravity(),
            film_history: true,
            method: IntegrationMethod::TrBdf2,
            history_scheme: None,
            storage_error_control: None,
        }
    }
}

/// `[output]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    /// Rotor node whose motion is recorded and analysed (the seed: the sealing disk).
    pub record_node: Option<u16>,
    /// Its name in the output columns (default `node<N>`).
    pub record_name: Option<String>,
    /// Output samples per revolution at max speed (default 16).
    #[serde(default = "default_samples")]
    pub samples_per_revolution: f64,
}

fn default_samples() -> f64 {
    16.0
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            record_node: None,
            record_name: None,
            samples_per_revolution: default_samples(),
        }
    }
}

impl RunUpCase {
    /// Parses a case file; a `rotor_file` is resolved relative to it.
    pub fn from_file(path: &Path) -> Result<(Self, RotorConfig), SimError> {
        let text = read_case(path)?;
        let case = Self::parse(&path.display().to_string(), &text)?;
        let rotor = case.rotor(path.parent().unwrap_or(Path::new(".")))?;
        Ok((case, rotor))
    }

    /// Parses a case from TOML text.
    pub fn from_toml(text: &str) -> Result<Self, SimError> {
        Self::parse("<text>", text)
    }

    fn parse(path: &str, text: &str) -> Result<Self, SimError> {
        let mut case: Self = toml::from_str(text).map_err(|e| parse_error(path, text, &e))?;
        let s = &case.speed;
        case.speed_table_with_ramp =
            s.table.is_some() && (s.min_rpm != 0.0 || s.max_rpm != 0.0 || s.duration != 0.0);
        case.speed.resolve();
        Ok(case)
    }

    /// The rotor tables: from `rotor_file` (plus inline unbalances) or inline.
    pub fn rotor(&self, base: &Path) -> Result<RotorConfig, SimError> {
        match &self.rotor_file {
            Some(file) => {
                if !self.shaft.is_empty() || !self.disk.is_empty() || self.material.is_some() {
                    return Err(SimError::config(
                        "rotor_file",
                        "give either rotor_file or inline [[shaft]] tables, not both",
                    ));
                }
                let p = base.join(file);
                let text = read_case(&p)?;
                let modes = ModesCase::from_toml(&p.display().to_string(), &text)?;
                let mut r = modes.rotor();
                self.replace_film_bearings(&mut r);
                r.bearing.extend(self.bearing.iter().cloned());
                r.unbalance.extend(self.unbalance.iter().cloned());
                Ok(r)
            }
            None => {
                let mut r = RotorConfig {
                    material: self.material.clone(),
                    shaft: self.shaft.clone(),
                    disk: self.disk.clone(),
                    bearing: self.bearing.clone(),
                    unbalance: self.unbalance.clone(),
                };
                self.replace_thrust_springs(&mut r);
                Ok(r)
            }
        }
    }

    /// Drops the rotor file's linear bearings at film nodes: there the film replaces the
    /// linearised bearing the modal analysis used. At a thrust face's node the film replaces
    /// the bearing's tilt and axial springs and dampers (its lateral coefficients stay).
    pub fn replace_film_bearings(&self, rotor: &mut RotorConfig) {
        let film_nodes: Vec<u32> = self.film.iter().map(|f| u32::from(f.node)).collect();
        rotor.bearing.retain(|b| !film_nodes.contains(&b.node));
        self.replace_thrust_springs(rotor);
    }

    /// At a thrust face's node the film replaces the tilt and axial springs and dampers of
    /// the linear bearings there (their lateral coefficients stay).
    pub fn replace_thrust_springs(&self, rotor: &mut RotorConfig) {
        let thrust_nodes: Vec<u32> = self.thrust.iter().map(|f| u32::from(f.node)).collect();
        for b in &mut rotor.bearing {
            if thrust_nodes.contains(&b.node) {
                b.tilt_stiffness = 0.0;
                b.tilt_damping = 0.0;
                b.kzz = 0.0;
                b.czz = 0.0;
            }
        }
    }

    /// Checks the run-up tables (the rotor validates itself when built).
    pub fn validate(&self, n_nodes: usize) -> Result<(), SimError> {
        self.speed.validate(self.speed_table_with_ramp)?;
        self.thermal.validate()?;
        if let Some(a) = &self.axial_load {
            if a.table.is_empty() {
                return Err(SimError::config(
                    "axial_load.table",
                    "needs at least one [speed (rev/min), force (N)] point",
                ));
            }
            for (n, p) in a.table.iter().enumerate() {
                if !(p[0].is_finite() && p[1].is_finite() && p[0] >= 0.0) {
                    return Err(SimError::config(
                        format!("axial_load.table[{n}]"),
                        "needs a speed >= 0 (rev/min) and a finite force (N)",
                    ));
                }
                if n > 0 && p[0] <= a.table[n - 1][0] {
                    return Err(SimError::config(
                        format!("axial_load.table[{n}]"),
                        "speeds must increase (rev/min)",
                    ));
                }
            }
        }
        let it = &self.integration;
        for (k, v) in [("integration.rtol", it.rtol), ("integration.atol", it.atol)] {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(SimError::config(k, "must be in (0, 1) (dimensionless)"));
            }
        }
        if let Some(h) = it.max_step {
            positive("integration.max_step", h, "s")?;
        }
        non_negative("integration.gravity", it.gravity, "m/s^2")?;
        if self.film.is_empty() {
            return Err(SimError::config(
                "film",
                "a run-up needs at least one [[film]]",
            ));
        }
        for (i, f) in self.film.iter().enumerate() {
            let prefix = format!("film[{i}].");
            check_site(&prefix, f.node, &f.name, n_nodes)?;
            f.geometry.validate(&prefix)?;
            f.fluid.validate(&prefix)?;
            if let Some(r) = &f.ring {
                r.validate(&format!("{prefix}ring."), &f.geometry)?;
            }
            f.cavitation.validate(
                &prefix,
                f.geometry.has_supply() || f.ring.is_some(),
                f.ambient_pressure,
            )?;
            positive(
                &format!("{prefix}ambient_pressure"),
                f.ambient_pressure,
                "Pa absolute",
            )?;
        }
        for (i, t) in self.thrust.iter().enumerate() {
            let prefix = format!("thrust[{i}].");
            check_site(&prefix, t.node, &t.name, n_nodes)?;
            let names = self
                .film
                .iter()
                .map(|f| &f.name)
                .chain(self.thrust[..i].iter().map(|t| &t.name));
            for n in names {
                if *n == t.name {
                    return Err(SimError::config(
                        format!("{prefix}name"),
                        format!("`{n}` is already the name of a film"),
                    ));
                }
            }
            positive(&format!("{prefix}land_gap"), t.land_gap, "m")?;
            t.geometry.validate(&format!("{prefix}geometry."))?;
            t.fluid.validate(&prefix)?;
            t.cavitation.validate(&prefix, true, t.ambient_pressure)?;
            positive(
                &format!("{prefix}ambient_pressure"),
                t.ambient_pressure,
                "Pa absolute",
            )?;
            if let Some(p) = t.supply_pressure {
                positive(&format!("{prefix}supply_pressure"), p, "Pa absolute")?;
            }
            super::check_thrust_grid(&format!("{prefix}grid.per_pad"), t.grid.per_pad)?;
            for (n, p) in t.temperature_table.iter().enumerate() {
                let key = format!("{prefix}temperature_table[{n}]");
                if !(p[0].is_finite() && p[0] >= 0.0 && p[1].is_finite() && p[1] > 0.0) {
                    return Err(SimError::config(
                        key,
                        "needs a speed >= 0 (rev/min) and a temperature > 0 (K)",
                    ));
                }
                if n > 0 && p[0] <= t.temperature_table[n - 1][0] {
                    return Err(SimError::config(key, "speeds must increase (rev/min)"));
                }
            }
        }
        if let Some(n) = self.output.record_node
            && usize::from(n) >= n_nodes
        {
            return Err(SimError::config(
                "output.record_node",
                format!("node {n} does not exist"),
            ));
        }
        let sp = self.output.samples_per_revolution;
        if !(sp.is_finite() && sp >= 4.0) {
            return Err(SimError::config(
                "output.samples_per_revolution",
                "must be >= 4",
            ));
        }
        Ok(())
    }
}

/// Checks the rotor node and the output name of a film or thrust face whose keys start with
/// `prefix`.
fn check_site(prefix: &str, node: u16, name: &str, n_nodes: usize) -> Result<(), SimError> {
    if usize::from(node) >= n_nodes {
        return Err(SimError::config(
            format!("{prefix}node"),
            format!("node {node} does not exist (rotor has {n_nodes} nodes)"),
        ));
    }
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    {
        return Err(SimError::config(
            format!("{prefix}name"),
            "use letters, digits, '-' and '_'",
        ));
    }
    Ok(())
}
