//! `[thermal]`: the thermal state of a film (`whirl bearing`, `whirl thrust`) and of a
//! run-up's films, rings and thrust faces.

use super::check::{non_negative, positive};
use crate::SimError;
use serde::Deserialize;

/// Thermal model names.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ThermalModel {
    /// Every film at its `fluid.temperature` (viscosity, gas solubility), clearances as
    /// built.
    #[default]
    Isothermal,
    /// The kernel's lumped energy balance ([`whirl_kernel::LumpedFilm`]): one temperature
    /// per film from its dissipation, the oil through it (with mixing at the grooves) and
    /// the heat into its walls; a floating ring's temperature from its two films.
    Lumped,
    /// The 3-D energy equation in the film with adiabatic walls (no heat into the solids:
    /// the oil carries all of it away; [`crate::thermal::energy`]).
    Adiabatic,
    /// The 3-D energy equation in the film coupled to heat conduction in the shaft
    /// (rotationally symmetric) and the housing (3-D) around it (conjugate;
    /// [`crate::thermal::energy`], `[thermal.solids]`).
    #[serde(rename = "3d")]
    ThreeD,
}

impl ThermalModel {
    /// The model's name as the case file spells it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Isothermal => "isothermal",
            Self::Lumped => "lumped",
            Self::Adiabatic => "adiabatic",
            Self::ThreeD => "3d",
        }
    }

    /// Whether it is one of the 3-D models (`"adiabatic"`, `"3d"`).
    pub fn is_3d(self) -> bool {
        matches!(self, Self::Adiabatic | Self::ThreeD)
    }
}

fn default_layers() -> usize {
    10
}

/// `[thermal.solids]`: the solids of the 3-D model (`model = "3d"`) around a journal film.
/// The shaft is held at `thermal.journal_temperature` at `shaft_end_distance` beyond each
/// of the film's edges (the seed's `l_i`, its Fig. 10; absent: adiabatic ends); the
/// housing's outer surface gives heat to `thermal.bore_temperature` with the coefficient
/// `housing_heat_transfer` (absent temperature: adiabatic outside).
///
/// A thrust face (`whirl thrust`) reads the same keys for its two plates: the runner (the
/// shaft's collar, spinning) takes the shaft's conductivity, `shaft_cells` through its
/// `runner_thickness`, and is held at `thermal.journal_temperature` at `shaft_end_distance`
/// behind its back; the pads' ring takes the housing's conductivity, `housing_cells` through
/// its `housing_thickness` (default: the pads' radial width) and gives heat from its back to
/// `thermal.bore_temperature` through `housing_heat_transfer`. The ring keys do not apply.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolidsConfig {
    /// Shaft conductivity, W/(m K) (default 45: a steel shaft).
    #[serde(default = "default_shaft_conductivity")]
    pub shaft_conductivity: f64,
    /// Cells across the shaft's radius (default 10, the seed's).
    #[serde(default = "default_shaft_cells")]
    pub shaft_cells: usize,
    /// A floating ring's conductivity, W/(m K) (default 100: a bronze or brass ring).
    #[serde(default = "default_ring_conductivity")]
    pub ring_conductivity: f64,
    /// Cells through a floating ring's wall (default 7, the seed's).
    #[serde(default = "default_ring_cells")]
    pub ring_cells: usize,
    /// Housing (bushing) conductivity, W/(m K) (default 50: cast iron).
    #[serde(default = "default_housing_conductivity")]
    pub housing_conductivity: f64,
    /// Housing wall thickness around the bore, m (default: the journal radius).
    pub housing_thickness: Option<f64>,
    /// Cells through the housing wall (default 5, the seed's).
    #[serde(default = "default_housing_cells")]
    pub housing_cells: usize,
    /// A thrust face's runner (collar) thickness, m (default: the pads' radial width).
    pub runner_thickness: Option<f64>,
    /// Distance beyond each film edge where the shaft is at `thermal.journal_temperature`,
    /// m (default 5e-3).
    #[serde(default = "default_shaft_end_distance")]
    pub shaft_end_distance: f64,
    /// Heat transfer coefficient from the housing's outer surface to
    /// `thermal.bore_temperature`, W/(m² K) (default 1e4: the housing held 5 mm of cast
    /// iron beyond its outer surface; a free surface in air is of order 10-100).
    #[serde(default = "default_housing_heat_transfer")]
    pub housing_heat_transfer: f64,
}

fn default_shaft_conductivity() -> f64 {
    45.0
}
fn default_shaft_cells() -> usize {
    10
}
fn default_ring_conductivity() -> f64 {
    100.0
}
fn default_ring_cells() -> usize {
    7
}
fn default_housing_conductivity() -> f64 {
    50.0
}
fn default_housing_cells() -> usize {
    5
}
fn default_shaft_end_distance() -> f64 {
    5e-3
}
fn default_housing_heat_transfer() -> f64 {
    1e4
}

impl Default for SolidsConfig {
    fn default() -> Self {
        Self {
            shaft_conductivity: default_shaft_conductivity(),
            shaft_cells: default_shaft_cells(),
            ring_conductivity: default_ring_conductivity(),
            ring_cells: default_ring_cells(),
            housing_conductivity: default_housing_conductivity(),
            housing_thickness: None,
            runner_thickness: None,
            housing_cells: default_housing_cells(),
            shaft_end_distance: default_shaft_end_distance(),
            housing_heat_transfer: default_housing_heat_transfer(),
        }
    }
}

impl SolidsConfig {
    /// Checks the values (`prefix` the key path, e.g. `"thermal.solids."`).
    pub fn validate(&self, prefix: &str) -> Result<(), SimError> {
        let k = |n: &str| format!("{prefix}{n}");
        positive(&k("shaft_conductivity"), self.shaft_conductivity, "W/(m K)")?;
        positive(&k("ring_conductivity"), self.ring_conductivity, "W/(m K)")?;
        positive(
            &k("housing_conductivity"),
            self.housing_conductivity,
            "W/(m K)",
        )?;
        if let Some(t) = self.housing_thickness {
            positive(&k("housing_thickness"), t, "m")?;
        }
        if let Some(t) = self.runner_thickness {
            positive(&k("runner_thickness"), t, "m")?;
        }
        non_negative(&k("shaft_end_distance"), self.shaft_end_distance, "m")?;
        positive(
            &k("housing_heat_transfer"),
            self.housing_heat_transfer,
            "W/(m^2 K)",
        )?;
        for (key, n) in [
            ("shaft_cells", self.shaft_cells),
            ("ring_cells", self.ring_cells),
            ("housing_cells", self.housing_cells),
        ] {
            if !(1..=40).contains(&n) {
                return Err(SimError::config(
                    k(key),
                    format!("must be 1 to 40 cells; got {n}"),
                ));
            }
        }
        Ok(())
    }
}

/// The 3-D model's keys of a `[thermal]` table: `layers`, and `solids` only with `"3d"`.
fn check_three_d(
    model: ThermalModel,
    layers: usize,
    solids: Option<&SolidsConfig>,
) -> Result<(), SimError> {
    check_layers("thermal.layers", layers)?;
    if let Some(s) = solids {
        if model != ThermalModel::ThreeD {
            return Err(SimError::config(
                "thermal.solids",
                "the solids belong to model = \"3d\"",
            ));
        }
        s.validate("thermal.solids.")?;
    }
    Ok(())
}

/// Layers across the gap of the 3-D model: `2..=40`.
fn check_layers(key: &str, n: usize) -> Result<(), SimError> {
    if (2..=40).contains(&n) {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!("must be 2 to 40 layers across the gap; got {n}"),
        ))
    }
}

/// Thermal expansion of the solids for the thermal clearance change (S 32 with bore and
/// journal at their own temperatures); absent: the clearances stay as built.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpansionConfig {
    /// Temperature at which the geometry's clearances hold, K (default 293.15).
    #[serde(default = "default_reference_temperature")]
    pub reference_temperature: f64,
    /// Expansion coefficient of the journal (the shaft; a thrust face's runner), 1/K.
    pub journal: Option<f64>,
    /// Expansion coefficient of the bore (the housing), 1/K.
    pub bore: Option<f64>,
    /// Expansion coefficient of a floating ring (the inner film's bore, the outer film's
    /// journal), 1/K.
    pub ring: Option<f64>,
}

fn default_reference_temperature() -> f64 {
    293.15
}

fn default_carry_over() -> f64 {
    0.8
}

/// `[thermal]` of a `whirl bearing` or `whirl thrust` case.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalConfig {
    /// `"isothermal"` (default), `"lumped"`, `"adiabatic"` or `"3d"`.
    #[serde(default)]
    pub model: ThermalModel,
    /// Oil supply temperature, K (default: `fluid.temperature`).
    pub supply_temperature: Option<f64>,
    /// Layers across the gap of the 3-D models (default 10, the seed's).
    #[serde(default = "default_layers")]
    pub layers: usize,
    /// The solids of `model = "3d"` (`[thermal.solids]`; defaults as [`SolidsConfig`]).
    pub solids: Option<SolidsConfig>,
    /// Fresh oil into the film's grooves, m³/s (default: what the film draws from them).
    pub supply_flow: Option<f64>,
    /// Share of the hot oil reaching a groove that stays in it and re-enters the film,
    /// dimensionless in [0, 1] (default 0.8).
    #[serde(default = "default_carry_over")]
    pub carry_over: f64,
    /// Fixed temperature of the journal (shaft; a thrust face's runner), K (default: an
    /// adiabatic journal).
    pub journal_temperature: Option<f64>,
    /// Fixed temperature of the bore (housing; a thrust face's pads), K (default: an
    /// adiabatic bore).
    pub bore_temperature: Option<f64>,
    /// Thermal expansion for the hot clearance (`[thermal.expansion]`).
    pub expansion: Option<ExpansionConfig>,
}

impl Default for ThermalConfig {
    /// No `[thermal]` table: isothermal, the defaults of every key.
    fn default() -> Self {
        Self {
            model: ThermalModel::Isothermal,
            supply_temperature: None,
            layers: default_layers(),
            solids: None,
            supply_flow: None,
            carry_over: default_carry_over(),
            journal_temperature: None,
            bore_temperature: None,
            expansion: None,
        }
    }
}

impl ThermalConfig {
    /// Checks the values; `ring` says whether the case has a floating ring.
    pub fn validate(&self, ring: bool) -> Result<(), SimError> {
        if let Some(t) = self.supply_temperature {
            positive("thermal.supply_temperature", t, "K")?;
        }
        if let Some(q) = self.supply_flow {
            positive("thermal.supply_flow", q, "m^3/s")?;
        }
        unit_share("thermal.carry_over", self.carry_over)?;
        check_three_d(self.model, self.layers, self.solids.as_ref())?;
        if self.model.is_3d() && self.supply_flow.is_some() {
            return Err(SimError::config(
                "thermal.supply_flow",
                "the 3-D models take the grooves' flows from the film (perfect mixing with carry_over); give no supply_flow",
            ));
        }
        if let Some(t) = self.journal_temperature {
            positive("thermal.journal_temperature", t, "K")?;
        }
        if let Some(t) = self.bore_temperature {
            positive("thermal.bore_temperature", t, "K")?;
        }
        if let Some(e) = &self.expansion {
            e.validate("thermal.expansion.", ring)?;
        }
        Ok(())
    }
}

impl ExpansionConfig {
    /// Checks the values (`prefix` the key path).
    pub fn validate(&self, prefix: &str, ring: bool) -> Result<(), SimError> {
        positive(
            &format!("{prefix}reference_temperature"),
            self.reference_temperature,
            "K",
        )?;
        for (k, v) in [
            ("journal", self.journal),
            ("bore", self.bore),
            ("ring", self.ring),
        ] {
            if let Some(v) = v {
                non_negative(&format!("{prefix}{k}"), v, "1/K")?;
            }
        }
        if self.ring.is_some() && !ring {
            return Err(SimError::config(
                format!("{prefix}ring"),
                "the case has no floating ring",
            ));
        }
        Ok(())
    }
}

/// `value` in [0, 1].
fn unit_share(key: &str, value: f64) -> Result<(), SimError> {
    if value.is_finite() && (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!("must be in [0, 1] (dimensionless); got {value}"),
        ))
    }
}

fn default_step() -> f64 {
    5e-3
}

/// `[thermal]` of a run-up: the films' (and rings') thermal state, updated quasi-statically
/// every `step` of simulated time from the films' mean dissipation and flows over the
/// interval (the seed's 5 ms).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunUpThermalConfig {
    /// `"isothermal"` (default), `"lumped"`, `"adiabatic"` or `"3d"` (the 3-D models for the
    /// journal films and semi-floating rings; thrust faces without a temperature table keep
    /// the lumped balance).
    #[serde(default)]
    pub model: ThermalModel,
    /// Layers across the gap of the 3-D models (default 10, the seed's).
    #[serde(default = "default_layers")]
    pub layers: usize,
    /// The solids of `model = "3d"` (`[thermal.solids]`; defaults as [`SolidsConfig`]): the
    /// shaft's ends held at the `shaft_temperature` table's value, the housing's outside
    /// giving heat to the `housing_temperature` table's (absent tables: adiabatic).
    pub solids: Option<SolidsConfig>,
    /// Thermal time step, s (default 5e-3): the integrator's steps end on the updates.
    #[serde(default = "default_step")]
    pub step: f64,
    /// Oil supply temperature, K (default: each film's `fluid.temperature`).
    pub supply_temperature: Option<f64>,
    /// Share of the hot oil reaching a groove that re-enters the film, in [0, 1] (default
    /// 0.8).
    #[serde(default = "default_carry_over")]
    pub carry_over: f64,
    /// Shaft temperature vs speed, `[[rev/min, K], ...]` increasing in speed (linear between
    /// points, constant beyond); absent: an adiabatic shaft.
    #[serde(default)]
    pub shaft_temperature: Vec<[f64; 2]>,
    /// Housing temperature vs speed, `[[rev/min, K], ...]`; absent: an adiabatic housing.
    #[serde(default)]
    pub housing_temperature: Vec<[f64; 2]>,
    /// Thermal expansion for the hot clearances (`[thermal.expansion]`).
    pub expansion: Option<ExpansionConfig>,
}

impl Default for RunUpThermalConfig {
    /// No `[thermal]` table: isothermal, the defaults of every key.
    fn default() -> Self {
        Self {
            model: ThermalModel::Isothermal,
            layers: default_layers(),
            solids: None,
            step: default_step(),
            supply_temperature: None,
            carry_over: default_carry_over(),
            shaft_temperature: Vec::new(),
            housing_temperature: Vec::new(),
            expansion: None,
        }
    }
}

impl RunUpThermalConfig {
    /// Checks the values.
    pub fn validate(&self) -> Result<(), SimError> {
        positive("thermal.step", self.step, "s")?;
        check_three_d(self.model, self.layers, self.solids.as_ref())?;
        if let Some(t) = self.supply_temperature {
            positive("thermal.supply_temperature", t, "K")?;
        }
        unit_share("thermal.carry_over", self.carry_over)?;
        for (key, table) in [
            ("thermal.shaft_temperature", &self.shaft_temperature),
            ("thermal.housing_temperature", &self.housing_temperature),
        ] {
            check_speed_table(key, table)?;
        }
        if let Some(e) = &self.expansion {
            e.validate("thermal.expansion.", true)?;
        }
        Ok(())
    }
}

/// A `[[rev/min, K], ...]` table: finite speeds, strictly increasing; positive temperatures.
pub fn check_speed_table(key: &str, table: &[[f64; 2]]) -> Result<(), SimError> {
    for (i, p) in table.iter().enumerate() {
        super::check::finite(&format!("{key}[{i}][0]"), p[0], "rev/min")?;
        positive(&format!("{key}[{i}][1]"), p[1], "K")?;
        if i > 0 && p[0] <= table[i - 1][0] {
            return Err(SimError::config(
                format!("{key}[{i}][0]"),
                "speeds must increase strictly (rev/min)",
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn runup(text: &str) -> Result<RunUpThermalConfig, String> {
        let c: RunUpThermalConfig = toml::from_str(text).map_err(|e| e.to_string())?;
        c.validate().map_err(|e| e.to_string())?;
        Ok(c)
    }

    /// A run-up's `[thermal]`: defaults, and each bad value named with its key and unit.
    #[test]
    fn run_up_thermal_keys_are_checked_by_name() {
        let none = RunUpThermalConfig::default();
        assert_eq!(
            (none.model, none.step, none.carry_over),
            (ThermalModel::Isothermal, 5e-3, 0.8)
        );
        none.validate().unwrap();
        ThermalConfig::default().validate(true).unwrap();
        let c = runup("model = \"lumped\"").unwrap();
        assert_eq!(c.model, ThermalModel::Lumped);
        assert_eq!(c.step, 5e-3);
        assert_eq!(c.carry_over, 0.8);
        for (text, key, unit) in [
            ("step = 0.0", "thermal.step", "in s"),
            ("carry_over = -0.1", "thermal.carry_over", "[0, 1]"),
            (
                "shaft_temperature = [[4000.0, 363.0], [3000.0, 370.0]]",
                "thermal.shaft_temperature[1][0]",
                "rev/min",
            ),
            (
                "housing_temperature = [[4000.0, -1.0]]",
                "thermal.housing_temperature[0][1]",
                "in K",
            ),
            (
                "[expansion]\nreference_temperature = 0.0",
                "thermal.expansion.reference_temperature",
                "in K",
            ),
            ("[expansion]\nbore = -1e-6", "thermal.expansion.bore", "1/K"),
        ] {
            let e = runup(text).unwrap_err();
            assert!(e.contains(key) && e.contains(unit), "{text}: {e}");
        }
        let c = runup("model = \"3d\"\nlayers = 6\n[solids]\nring_cells = 3").unwrap();
        assert_eq!((c.model, c.layers), (ThermalModel::ThreeD, 6));
        assert_eq!(c.solids.map(|s| s.ring_cells), Some(3));
        for (text, key) in [
            ("model = \"3d\"\nlayers = 1", "thermal.layers"),
            ("model = \"lumped\"\n[solids]", "thermal.solids"),
            (
                "model = \"3d\"\n[solids]\nshaft_cells = 0",
                "thermal.solids.shaft_cells",
            ),
        ] {
            let e = runup(text).unwrap_err();
            assert!(e.contains(key), "{text}: {e}");
        }
        assert!(runup("heat_fraction = 0.5").is_err());
    }
}
