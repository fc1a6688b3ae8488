//! The `whirl bearing` case file (TOML). Every quantity is SI unless its key says otherwise
//! (`speed_rpm`, `*_deg`). Unknown keys are errors. See `docs/bearing-case.md`.

use super::check::{finite, non_negative, positive};
use crate::SimError;
use serde::Deserialize;

/// A single journal-film case.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingCase {
    /// Bore and journal geometry.
    pub geometry: GeometryConfig,
    /// Lubricant.
    pub fluid: FluidConfig,
    /// Speeds, load or position, boundary pressures.
    pub operating: OperatingConfig,
    /// Cavitation model.
    #[serde(default)]
    pub cavitation: CavitationConfig,
    /// Grid.
    #[serde(default)]
    pub grid: GridConfig,
    /// A floating ring around the journal (`[ring]`): the film above becomes the ring's
    /// inner film, and the shaft and ring are put in equilibrium together.
    pub ring: Option<super::RingConfig>,
    /// The thermal state (`[thermal]`): isothermal at `fluid.temperature` (default), or
    /// the lumped energy balance of each film (and ring).
    #[serde(default)]
    pub thermal: super::ThermalConfig,
}

/// `[geometry]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryConfig {
    /// Journal radius R, m.
    pub radius: f64,
    /// Bearing width B, m.
    pub width: f64,
    /// Radial clearance c, m (the lobe clearance c_l for a multilobe bore).
    pub clearance: f64,
    /// Optional multilobe bore.
    pub multilobe: Option<MultilobeConfig>,
    /// Axial grooves held at the supply pressure (at a floating ring's inner film: the
    /// grooves at the channel mouths, fed by the channels).
    #[serde(default)]
    pub axial_groove: Vec<GrooveConfig>,
    /// Optional circumferential supply groove at mid-width, held at the supply pressure
    /// (a squeeze-film damper land; a floating ring's outer film).
    pub circumferential_groove: Option<CircumferentialGrooveConfig>,
}

/// `[geometry.circumferential_groove]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircumferentialGrooveConfig {
    /// Groove width b_g (axial), m, centred at mid-width.
    pub width: f64,
    /// Groove depth, m (default 0.5 mm: deep enough to hold one pressure).
    #[serde(default = "default_circumferential_depth")]
    pub depth: f64,
}

fn default_circumferential_depth() -> f64 {
    5e-4
}

/// `[geometry.multilobe]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultilobeConfig {
    /// Number of lobes (2..=8).
    pub lobes: u8,
    /// Preload m = 1 − c_min/c_l, dimensionless.
    pub preload: f64,
    /// Centre of the first lobe, degrees from +X towards +Y.
    #[serde(default)]
    pub first_lobe_deg: f64,
}

/// `[[geometry.axial_groove]]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrooveConfig {
    /// Centre angle, degrees from +X towards +Y.
    pub center_deg: f64,
    /// Angular span, degrees.
    pub span_deg: f64,
    /// Axial length, m, centred (default: the whole width).
    pub length: Option<f64>,
    /// Groove depth, m (default 0.2 mm).
    #[serde(default = "default_groove_depth")]
    pub depth: f64,
}

fn default_groove_depth() -> f64 {
    2e-4
}

/// `[fluid]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidConfig {
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Constant viscosity η, Pa·s (or give `[fluid.vogel]`, `[fluid.exponential]` or
    /// `[fluid.table]`).
    pub viscosity: Option<f64>,
    /// Vogel law η = a·exp(b/(T + c)).
    pub vogel: Option<VogelConfig>,
    /// Exponential law η = η_ref·exp(−β (T − T_ref)).
    pub exponential: Option<ExponentialConfig>,
    /// Measured viscosities, log-linear between the points.
    pub table: Option<ViscosityTableConfig>,
    /// Film temperature, K (default 323.15 K): Vogel viscosity and gas solubility.
    #[serde(default = "default_temperature")]
    pub temperature: f64,
    /// Specific heat c_p, J/(kg·K) (default 2000).
    #[serde(default = "default_specific_heat")]
    pub specific_heat: f64,
    /// Thermal conductivity of the liquid k, W/(m·K) (default 0.13, a mineral oil).
    #[serde(default = "default_conductivity")]
    pub conductivity: f64,
}

impl FluidConfig {
    /// The kernel's fluid (validated by [`BearingCase::validate`] or the run-up's checks).
    pub fn kernel(&self) -> whirl_kernel::Fluid<f64> {
        // An invalid table (which validation reports) becomes a NaN viscosity, which the
        // kernel refuses, as a missing viscosity does.
        let viscosity = match (&self.vogel, &self.exponential, &self.table) {
            (Some(v), _, _) => whirl_kernel::Viscosity::Vogel {
                a: v.a,
                b: v.b,
                c: v.c,
            },
            (None, Some(e), _) => whirl_kernel::Viscosity::Exponential {
                eta_ref: e.eta_ref,
                t_ref: e.t_ref,
                beta: e.beta,
            },
            (None, None, Some(t)) => t.kernel().map_or(
                whirl_kernel::Viscosity::Constant(f64::NAN),
                whirl_kernel::Viscosity::Table,
            ),
            (None, None, None) => {
                whirl_kernel::Viscosity::Constant(self.viscosity.unwrap_or(f64::NAN))
            }
        };
        whirl_kernel::Fluid {
            density: self.density,
            specific_heat: self.specific_heat,
            conductivity: self.conductivity,
            viscosity,
        }
    }
}

fn default_temperature() -> f64 {
    323.15
}
fn default_specific_heat() -> f64 {
    2000.0
}
fn default_conductivity() -> f64 {
    0.13
}

/// `[fluid.exponential]`: η = η_ref·exp(−β (T − T_ref)).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExponentialConfig {
    /// Viscosity at the reference temperature, Pa·s.
    pub eta_ref: f64,
    /// Reference temperature, K.
    pub t_ref: f64,
    /// Temperature coefficient, 1/K (0 to 1; 0 is isoviscous).
    pub beta: f64,
}

/// `[fluid.table]`: measured viscosities, `points = [[T, eta], ...]`; ln η is linear in T
/// between the points and continues the end segments beyond them
/// ([`whirl_kernel::ViscosityTable`]).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscosityTableConfig {
    /// The points `[temperature (K), viscosity η (Pa·s)]`: 2 to 16, temperatures strictly
    /// increasing, viscosities positive. Read as lists, not pairs, so that a point of three
    /// numbers is an error, not a pair with its third number dropped.
    pub points: Vec<Vec<f64>>,
}

impl ViscosityTableConfig {
    /// The kernel's table, or the kernel's reason for refusing the points (a point that is
    /// not a pair becomes a NaN point, which the kernel refuses).
    pub fn kernel(&self) -> Result<whirl_kernel::ViscosityTable<f64>, whirl_kernel::ParamError> {
        let points: Vec<(f64, f64)> = self
            .points
            .iter()
            .map(|p| match p[..] {
                [t, eta] => (t, eta),
                _ => (f64::NAN, f64::NAN),
            })
            .collect();
        whirl_kernel::ViscosityTable::new(&points)
    }
}

/// `[fluid.vogel]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VogelConfig {
    /// a, Pa·s.
    pub a: f64,
    /// b, K.
    pub b: f64,
    /// c, K.
    pub c: f64,
}

/// `[operating]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatingConfig {
    /// Journal speed, rev/min.
    pub speed_rpm: f64,
    /// Bushing (bore) speed, rev/min (default 0: fixed bore).
    #[serde(default)]
    pub bushing_speed_rpm: f64,
    /// Static load on the journal [F_X, F_Y], N: solve for equilibrium.
    pub load: Option<[f64; 2]>,
    /// Prescribed journal position [e_X, e_Y], m.
    pub position: Option<[f64; 2]>,
    /// Ambient pressure, Pa absolute (default 1e5).
    #[serde(default = "default_ambient")]
    pub ambient_pressure: f64,
    /// Supply pressure in the grooves, Pa absolute (default: ambient).
    pub supply_pressure: Option<f64>,
}

fn default_ambient() -> f64 {
    1.0e5
}

impl OperatingConfig {
    /// Supply pressure, Pa absolute.
    pub fn supply_pressure(&self) -> f64 {
        self.supply_pressure.unwrap_or(self.ambient_pressure)
    }
}

/// Cavitation model names.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum CavitationModel {
    /// Mass-conserving two-phase model (S 17-19).
    TwoPhase,
    /// Gümbel / half-Sommerfeld.
    HalfSommerfeld,
    /// Reynolds / Swift-Stieber.
    SwiftStieber,
    /// Mass-conserving Jakobsson-Floberg-Olsson (Elrod-Adams), at the cavitation pressure.
    Jfo,
}

impl CavitationModel {
    /// The model's name as the case file spells it.
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoPhase => "two-phase",
            Self::HalfSommerfeld => "half-sommerfeld",
            Self::SwiftStieber => "swift-stieber",
            Self::Jfo => "jfo",
        }
    }
}

/// Edge condition names.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum EdgeConfig {
    /// Held at ambient (flooded).
    Ambient,
    /// Free draining (two-phase and JFO; needs a groove).
    FreeDraining,
}

/// `[cavitation]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CavitationConfig {
    /// `"two-phase"` (default), `"half-sommerfeld"`, `"swift-stieber"` or `"jfo"`.
    #[serde(default = "default_model")]
    pub model: CavitationModel,
    /// Bunsen coefficient α_B, dimensionless (two-phase; default 0.085).
    #[serde(default = "default_bunsen")]
    pub bunsen: f64,
    /// Bubble content r_B0 at the reference state, dimensionless (two-phase; default 0.01).
    #[serde(default = "default_bubble")]
    pub bubble_content: f64,
    /// Reference pressure p0 of the bubble content, Pa absolute (default 1e5).
    #[serde(default = "default_ambient")]
    pub reference_pressure: f64,
    /// Reference temperature T0 of the bubble content, K (default 293.15).
    #[serde(default = "default_ref_temperature")]
    pub reference_temperature: f64,
    /// Cavitation pressure, Pa absolute (Swift-Stieber and JFO; default: ambient).
    pub cavitation_pressure: Option<f64>,
    /// `"free-draining"` (default for two-phase) or `"ambient"` edges.
    pub edges: Option<EdgeConfig>,
}

fn default_model() -> CavitationModel {
    CavitationModel::TwoPhase
}
fn default_bunsen() -> f64 {
    0.085
}
fn default_bubble() -> f64 {
    0.01
}
fn default_ref_temperature() -> f64 {
    293.15
}

impl Default for CavitationConfig {
    fn default() -> Self {
        Self {
            model: default_model(),
            bunsen: default_bunsen(),
            bubble_content: default_bubble(),
            reference_pressure: default_ambient(),
            reference_temperature: default_ref_temperature(),
            cavitation_pressure: None,
            edges: None,
        }
    }
}

impl CavitationConfig {
    /// Edge condition with its model-dependent default.
    pub fn edges(&self) -> EdgeConfig {
        self.edges.unwrap_or(match self.model {
            CavitationModel::TwoPhase => EdgeConfig::FreeDraining,
            _ => EdgeConfig::Ambient,
        })
    }
}

/// `[grid]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridConfig {
    /// Cells around the circumference.
    pub nx: usize,
    /// Nodes across the width (including both edges).
    pub ny: usize,
}

impl Default for GridConfig {
    fn default() -> Self {
        Self { nx: 80, ny: 13 }
    }
}

impl BearingCase {
    /// Reads and parses a case file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, SimError> {
        super::load_case(path)
    }

    /// Parses a case from TOML text.
    pub fn from_toml(text: &str) -> Result<Self, SimError> {
        super::parse_case("<text>", text)
    }

    /// Checks every value, naming the key and its unit.
    pub fn validate(&self) -> Result<(), SimError> {
        let g = &self.geometry;
        g.validate("")?;
        self.fluid.validate("")?;
        let op = &self.operating;
        finite("operating.speed_rpm", op.speed_rpm, "rev/min")?;
        finite(
            "operating.bushing_speed_rpm",
            op.bushing_speed_rpm,
            "rev/min",
        )?;
        positive(
            "operating.ambient_pressure",
            op.ambient_pressure,
            "Pa absolute",
        )?;
        if let Some(p) = op.supply_pressure {
            positive("operating.supply_pressure", p, "Pa absolute")?;
        }
        match (op.load, op.position) {
            (Some(l), None) => {
                finite("operating.load", l[0], "N")?;
                finite("operating.load", l[1], "N")?;
                if l[0] == 0.0 && l[1] == 0.0 {
                    return Err(SimError::config(
                        "operating.load",
                        "must not be zero (N); give position = [0, 0] for a centred journal",
                    ));
                }
                if op.speed_rpm == 0.0 {
                    return Err(SimError::config(
                        "operating.speed_rpm",
                        "must be non-zero to carry a static load (rev/min)",
                    ));
                }
            }
            (None, Some(p)) => {
                finite("operating.position", p[0], "m")?;
                finite("operating.position", p[1], "m")?;
                let cmin = match &g.multilobe {
                    Some(m) => g.clearance * (1.0 - m.preload),
                    None => g.clearance,
                };
                if (p[0].powi(2) + p[1].powi(2)).sqrt() >= cmin {
                    return Err(SimError::config(
                        "operating.position",
                        format!("|position| must be below the minimum clearance {cmin:e} m"),
                    ));
                }
            }
            _ => {
                return Err(SimError::config(
                    "operating",
                    "give exactly one of load = [Fx, Fy] (N) or position = [ex, ey] (m)",
                ));
            }
        }
        self.thermal.validate(self.ring.is_some())?;
        if let Some(r) = &self.ring {
            r.validate("ring.", g)?;
            if op.position.is_some() {
                return Err(SimError::config(
                    "operating.position",
                    "a floating-ring case is solved at equilibrium: give load = [Fx, Fy] (N)",
                ));
            }
        }
        let channels = self.ring.as_ref().is_some_and(|r| !r.channel.is_empty());
        self.cavitation
            .validate("", g.has_supply() || channels, op.ambient_pressure)?;
        Ok(())
    }
}

impl GeometryConfig {
    /// Checks the geometry; `prefix` is prepended to the key names (e.g. `"film[0]."`).
    pub fn validate(&self, prefix: &str) -> Result<(), SimError> {
        self.validate_table(&format!("{prefix}geometry."))
    }

    /// Checks the geometry held in the table whose key path is `table` (ending in `.`,
    /// e.g. `"ring.outer."`).
    pub fn validate_table(&self, table: &str) -> Result<(), SimError> {
        let g = self;
        let prefix = table;
        let k = |name: &str| format!("{table}{name}");
        positive(&k("radius"), g.radius, "m")?;
        positive(&k("width"), g.width, "m")?;
        positive(&k("clearance"), g.clearance, "m")?;
        if g.clearance >= g.radius {
            return Err(SimError::config(
                k("clearance"),
                "must be smaller than geometry.radius (m)",
            ));
        }
        if let Some(m) = &g.multilobe {
            if !(2..=8).contains(&m.lobes) {
                return Err(SimError::config(k("multilobe.lobes"), "must be 2..=8"));
            }
            if !(m.preload.is_finite() && (0.0..1.0).contains(&m.preload)) {
                return Err(SimError::config(
                    k("multilobe.preload"),
                    "must be in [0, 1) (dimensionless)",
                ));
            }
            finite(&k("multilobe.first_lobe_deg"), m.first_lobe_deg, "degrees")?;
        }
        if let Some(cg) = &g.circumferential_groove {
            positive(&k("circumferential_groove.width"), cg.width, "m")?;
            if cg.width >= g.width {
                return Err(SimError::config(
                    k("circumferential_groove.width"),
                    format!("must be narrower than {prefix}width (m)"),
                ));
            }
            non_negative(&k("circumferential_groove.depth"), cg.depth, "m")?;
        }
        for (n, gr) in g.axial_groove.iter().enumerate() {
            let key = |f: &str| format!("{prefix}axial_groove[{n}].{f}");
            finite(&key("center_deg"), gr.center_deg, "degrees")?;
            positive(&key("span_deg"), gr.span_deg, "degrees")?;
            if gr.span_deg >= 360.0 {
                return Err(SimError::config(
                    key("span_deg"),
                    "must be below 360 degrees",
                ));
            }
            if let Some(l) = gr.length {
                positive(&key("length"), l, "m")?;
                if l > g.width {
                    return Err(SimError::config(
                        key("length"),
                        format!(
                            "{l} m is longer than the bearing ({prefix}width = {} m)",
                            g.width
                        ),
                    ));
                }
            }
            non_negative(&key("depth"), gr.depth, "m")?;
        }
        Ok(())
    }

    /// Whether the film has a groove held at supply pressure.
    pub fn has_supply(&self) -> bool {
        !self.axial_groove.is_empty() || self.circumferential_groove.is_some()
    }

    /// Smallest bore clearance of the centred journal, m.
    pub fn min_clearance(&self) -> f64 {
        match &self.multilobe {
            Some(m) => self.clearance * (1.0 - m.preload),
            None => self.clearance,
        }
    }
}

impl FluidConfig {
    /// Checks the fluid; `prefix` is prepended to the key names.
    pub fn validate(&self, prefix: &str) -> Result<(), SimError> {
        let f = self;
        let k = |name: &str| format!("{prefix}fluid.{name}");
        positive(&k("density"), f.density, "kg/m^3")?;
        positive(&k("temperature"), f.temperature, "K")?;
        positive(&k("specific_heat"), f.specific_heat, "J/(kg K)")?;
        positive(&k("conductivity"), f.conductivity, "W/(m K)")?;
        let given: Vec<String> = [
            (f.viscosity.is_some(), k("viscosity")),
            (f.vogel.is_some(), format!("[{}]", k("vogel"))),
            (f.exponential.is_some(), format!("[{}]", k("exponential"))),
            (f.table.is_some(), format!("[{}]", k("table"))),
        ]
        .into_iter()
        .filter_map(|(is_given, key)| is_given.then_some(key))
        .collect();
        if given.len() != 1 {
            let got = if given.is_empty() {
                "none".to_string()
            } else {
                given.join(" and ")
            };
            return Err(SimError::config(
                k("viscosity"),
                format!(
                    "give exactly one of viscosity (Pa s), [{}], [{}] or [{}]; got {got}",
                    k("vogel"),
                    k("exponential"),
                    k("table")
                ),
            ));
        }
        if let Some(eta) = f.viscosity {
            positive(&k("viscosity"), eta, "Pa s")?;
        } else if let Some(e) = &f.exponential {
            positive(&k("exponential.eta_ref"), e.eta_ref, "Pa s")?;
            positive(&k("exponential.t_ref"), e.t_ref, "K")?;
            if !(e.beta.is_finite() && (0.0..=1.0).contains(&e.beta)) {
                return Err(SimError::config(
                    k("exponential.beta"),
                    "must be in [0, 1] (1/K)",
                ));
            }
        } else if let Some(v) = &f.vogel {
            positive(&k("vogel.a"), v.a, "Pa s")?;
            finite(&k("vogel.b"), v.b, "K")?;
            finite(&k("vogel.c"), v.c, "K")?;
            if f.temperature + v.c <= 0.0 {
                return Err(SimError::config(
                    k("vogel.c"),
                    "fluid.temperature + c must be positive (K)",
                ));
            }
        } else if let Some(t) = &f.table {
            const POINTS: &str =
                "points are [T (K), eta (Pa s)], 2 to 16, T strictly increasing, eta positive";
            if let Some(n) = t.points.iter().position(|p| p.len() != 2) {
                return Err(SimError::config(
                    format!("{}[{n}]", k("table.points")),
                    format!(
                        "must be a pair [T (K), eta (Pa s)]; got {} numbers",
                        t.points[n].len()
                    ),
                ));
            }
            let table = t.kernel().map_err(|e| {
                SimError::config(
                    k("table.points"),
                    format!("{e} ({} given; {POINTS})", t.points.len()),
                )
            })?;
            if let Err(e) = whirl_kernel::Viscosity::Table(table).validate_at(f.temperature) {
                return Err(SimError::config(
                    k("table.points"),
                    format!("{e} at {} = {} K", k("temperature"), f.temperature),
                ));
            }
        }
        Ok(())
    }
}

impl CavitationConfig {
    /// Checks the model parameters; `grooved` says whether the film has a supply (groove or
    /// channels), `ambient_pressure` is the film's edge pressure (Pa absolute).
    pub fn validate(
        &self,
        prefix: &str,
        grooved: bool,
        ambient_pressure: f64,
    ) -> Result<(), SimError> {
        let c = self;
        let k = |name: &str| format!("{prefix}cavitation.{name}");
        let mass_conserving = matches!(c.model, CavitationModel::TwoPhase | CavitationModel::Jfo);
        if mass_conserving && c.edges() == EdgeConfig::FreeDraining && !grooved {
            return Err(SimError::config(
                k("edges"),
                "free-draining edges need a supply: add [[geometry.axial_groove]], [geometry.circumferential_groove] or channels, or set edges = \"ambient\"",
            ));
        }
        if c.model == CavitationModel::TwoPhase {
            positive(&k("bunsen"), c.bunsen, "dimensionless")?;
            if c.bunsen >= 1.0 {
                return Err(SimError::config(
                    k("bunsen"),
                    "must be below 1 (dimensionless)",
                ));
            }
            positive(&k("bubble_content"), c.bubble_content, "dimensionless")?;
            positive(
                &k("reference_pressure"),
                c.reference_pressure,
                "Pa absolute",
            )?;
            positive(&k("reference_temperature"), c.reference_temperature, "K")?;
        }
        if let Some(p) = c.cavitation_pressure {
            positive(&k("cavitation_pressure"), p, "Pa absolute")?;
        }
        if c.model == CavitationModel::Jfo {
            let p_cav = c.cavitation_pressure.unwrap_or(ambient_pressure);
            if p_cav > ambient_pressure {
                return Err(SimError::config(
                    k("cavitation_pressure"),
                    "must not exceed the ambient pressure for JFO (Pa absolute)",
                ));
            }
            // Mass conservation: with the cavity at ambient pressure the edges cannot feed
            // it, and without a supply nothing replaces the oil that leaves: the only
            // steady films are starved ones without load.
            if p_cav == ambient_pressure && !grooved {
                return Err(SimError::config(
                    k("cavitation_pressure"),
                    "a JFO film without a supply groove or channels needs a cavitation pressure below the ambient pressure (Pa absolute): nothing else refills it",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `[fluid]` of a case, parsed alone.
    fn fluid(text: &str) -> FluidConfig {
        toml::from_str(text).unwrap()
    }

    /// The conductivity reaches the kernel's fluid: 0.13 W/(m K) unless given.
    #[test]
    fn conductivity_defaults_and_maps_to_the_kernel() {
        let f = fluid("density = 850.0\nviscosity = 0.02\n");
        assert_eq!(f.kernel().conductivity, 0.13);
        let f = fluid("density = 850.0\nviscosity = 0.02\nconductivity = 0.145\n");
        assert_eq!(f.kernel().conductivity, 0.145);
        assert!(f.validate("").is_ok());
        for bad in ["0.0", "-0.13", "nan", "inf"] {
            let f = fluid(&format!(
                "density = 850.0\nviscosity = 0.02\nconductivity = {bad}\n"
            ));
            let e = f.validate("film[1].").unwrap_err().to_string();
            assert!(
                e.contains("`film[1].fluid.conductivity`") && e.contains("W/(m K)"),
                "{e}"
            );
        }
    }

    /// `[fluid.table]` becomes the kernel's table law with the given points.
    #[test]
    fn table_maps_to_the_kernel_law() {
        let f = fluid("density = 850.0\n[table]\npoints = [[313.15, 0.03], [373.15, 0.006]]\n");
        assert!(f.validate("").is_ok());
        let whirl_kernel::Viscosity::Table(table) = f.kernel().viscosity else {
            panic!("not a table: {:?}", f.kernel().viscosity)
        };
        let points: Vec<(f64, f64)> = table.points().collect();
        assert_eq!(points.len(), 2);
        assert_eq!((points[0].0, points[1].0), (313.15, 373.15));
        assert!((points[1].1 - 0.006).abs() < 1e-17);
        // Log-linear midway: the geometric mean.
        let eta = f.kernel().viscosity.at(343.15);
        assert!((eta - (0.03f64 * 0.006).sqrt()).abs() < 1e-16, "{eta}");
    }

    /// An invalid table is reported by validation; the kernel's fluid built from it anyway
    /// carries a NaN viscosity the kernel refuses (no panic).
    #[test]
    fn invalid_table_is_an_error_and_a_refused_kernel_fluid() {
        for points in [
            "[[313.15, 0.03]]",
            "[[313.15, 0.03], [300.0, 0.04]]",
            "[[313.15, 0.03], [373.15, 0.0]]",
            "[[313.15, 0.03], [373.15, 0.006, 2.0]]",
            "[[313.15, 0.03], [373.15]]",
        ] {
            let f = fluid(&format!("density = 850.0\n[table]\npoints = {points}\n"));
            let e = f.validate("").unwrap_err().to_string();
            assert!(e.contains("`fluid.table.points"), "{points}: {e}");
            let kernel = f.kernel();
            assert!(kernel.viscosity.at(323.15).is_nan(), "{points}");
            assert!(kernel.validate_at(323.15).is_err(), "{points}");
        }
    }

    /// Two laws at once is an error naming both; the check is the same for every pair.
    #[test]
    fn exactly_one_viscosity_law() {
        let table = "[table]\npoints = [[313.15, 0.03], [373.15, 0.006]]\n";
        let exponential = "[exponential]\neta_ref = 0.02\nt_ref = 313.15\nbeta = 0.03\n";
        for (text, named) in [
            (
                format!("density = 850.0\nviscosity = 0.02\n{table}"),
                "fluid.viscosity and [fluid.table]",
            ),
            (
                format!("density = 850.0\n{exponential}{table}"),
                "[fluid.exponential] and [fluid.table]",
            ),
            ("density = 850.0\n".to_string(), "got none"),
        ] {
            let e = fluid(&text).validate("").unwrap_err().to_string();
            assert!(
                e.contains("`fluid.viscosity`") && e.contains("exactly one") && e.contains(named),
                "{e}"
            );
        }
    }
}
