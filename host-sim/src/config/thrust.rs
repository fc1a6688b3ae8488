//! The `whirl thrust` case file (TOML) and the thrust tables of a run-up. Every quantity is SI
//! unless its key says otherwise (`speed_rpm`, `*_deg`). Unknown keys are errors. See
//! `docs/thrust.md`.

use super::check::{finite, positive};
use super::{CavitationConfig, FluidConfig};
use crate::SimError;
use serde::Deserialize;

/// A single thrust-bearing face.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustCase {
    /// Pads and their profile.
    pub geometry: ThrustGeometryConfig,
    /// Lubricant.
    pub fluid: FluidConfig,
    /// Speed, gap or load, tilt, boundary pressures.
    pub operating: ThrustOperatingConfig,
    /// Cavitation model.
    #[serde(default)]
    pub cavitation: CavitationConfig,
    /// Grid of one pad.
    #[serde(default)]
    pub grid: ThrustGridConfig,
    /// Thermal state (`[thermal]`: isothermal by default, or the lumped balance; the
    /// journal is the runner, the bore the pads).
    #[serde(default)]
    pub thermal: super::ThermalConfig,
}

/// `[geometry]` of a thrust face: `pads` equal segments, each a feed groove (groove `k`
/// centred at `k·360°/pads` from +X) and a pad, tapered over its leading `taper_fraction`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustGeometryConfig {
    /// Inner radius of the pads r_i, m.
    pub inner_radius: f64,
    /// Outer radius of the pads r_o, m.
    pub outer_radius: f64,
    /// Number of pads N (2..=255).
    pub pads: u8,
    /// Angular width of each feed groove, degrees.
    pub groove_deg: f64,
    /// Share of each pad's arc that is tapered (from its leading edge), 0..=1.
    pub taper_fraction: f64,
    /// Taper depth: extra gap at the pad's leading edge, m.
    pub taper_depth: f64,
    /// Groove depth below the land, m (default 0.2 mm; sets the groove's shear only).
    #[serde(default = "default_groove_depth")]
    pub groove_depth: f64,
}

fn default_groove_depth() -> f64 {
    2e-4
}

/// `[operating]` of `whirl thrust`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustOperatingConfig {
    /// Runner speed, rev/min (the runner turns from +X towards +Y; the pads are fixed).
    pub speed_rpm: f64,
    /// Prescribed film at the flat land, m.
    pub gap: Option<f64>,
    /// Axial load the film carries, N (positive, pressing the runner onto the pads): the gap
    /// at equilibrium.
    pub load: Option<f64>,
    /// Runner tilt `[beta_X, beta_Y]` relative to the pads, rad (default 0; a positive
    /// `beta_X` opens the gap at +Y).
    #[serde(default)]
    pub tilt: [f64; 2],
    /// Ambient pressure at the inner and outer radius, Pa absolute (default 1e5).
    #[serde(default = "default_ambient")]
    pub ambient_pressure: f64,
    /// Supply pressure in the feed grooves, Pa absolute (default: ambient).
    pub supply_pressure: Option<f64>,
    /// Include the centrifugal radial flow of the spinning runner (default true).
    #[serde(default = "default_true")]
    pub centrifugal: bool,
    /// Seal the outer rim: no oil leaves there (default false: ambient or free-draining like
    /// the inner rim).
    #[serde(default)]
    pub sealed_outer_rim: bool,
}

fn default_ambient() -> f64 {
    1.0e5
}
fn default_true() -> bool {
    true
}

/// `[grid]` of a thrust face: the grid of one pad pitch (groove and pad).
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustGridConfig {
    /// `[cells around one pad pitch, radial nodes]`: 8x6 | 15x8 | 30x12 (the seed's) | 60x24.
    pub per_pad: [usize; 2],
}

impl Default for ThrustGridConfig {
    fn default() -> Self {
        Self { per_pad: [30, 12] }
    }
}

/// The grids of one pad that are offered (`[cells, radial nodes]`).
pub const THRUST_GRIDS: [[usize; 2]; 4] = [[8, 6], [15, 8], [30, 12], [60, 24]];

impl ThrustCase {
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
        self.geometry.validate("geometry.")?;
        self.fluid.validate("")?;
        self.thermal.validate(false)?;
        if let Some(s) = &self.thermal.solids {
            let ring = s.ring_cells != super::SolidsConfig::default().ring_cells
                || s.ring_conductivity != super::SolidsConfig::default().ring_conductivity;
            if ring {
                return Err(SimError::config(
                    "thermal.solids",
                    "a thrust face has no floating ring: ring_cells and ring_conductivity do not apply",
                ));
            }
        }
        if self.thermal.expansion.is_some() {
            return Err(SimError::config(
                "thermal.expansion",
                "a thrust face's gap is the runner's axial position: no thermal clearance change is offered",
            ));
        }
        let op = &self.operating;
        finite("operating.speed_rpm", op.speed_rpm, "rev/min")?;
        positive(
            "operating.ambient_pressure",
            op.ambient_pressure,
            "Pa absolute",
        )?;
        if let Some(p) = op.supply_pressure {
            positive("operating.supply_pressure", p, "Pa absolute")?;
        }
        for b in op.tilt {
            finite("operating.tilt", b, "rad")?;
        }
        match (op.gap, op.load) {
            (Some(g), None) => positive("operating.gap", g, "m")?,
            (None, Some(w)) => {
                positive("operating.load", w, "N")?;
                if op.speed_rpm == 0.0 {
                    return Err(SimError::config(
                        "operating.speed_rpm",
                        "must be non-zero to carry an axial load (rev/min)",
                    ));
                }
            }
            _ => {
                return Err(SimError::config(
                    "operating",
                    "give exactly one of gap (m, the film at the flat land) or load (N)",
                ));
            }
        }
        check_grid("grid.per_pad", self.grid.per_pad)?;
        // The pads' grooves are the film's supply.
        self.cavitation.validate("", true, op.ambient_pressure)?;
        Ok(())
    }
}

/// Checks that `per_pad` is an offered grid.
pub fn check_grid(key: &str, per_pad: [usize; 2]) -> Result<(), SimError> {
    if THRUST_GRIDS.contains(&per_pad) {
        Ok(())
    } else {
        Err(SimError::config(
            key,
            format!(
                "{} x {} is not offered; use [cells per pad, radial nodes] = [8, 6] | [15, 8] | [30, 12] | [60, 24]",
                per_pad[0], per_pad[1]
            ),
        ))
    }
}

impl ThrustGeometryConfig {
    /// Checks the geometry held in the table whose key path is `table` (ending in `.`).
    pub fn validate(&self, table: &str) -> Result<(), SimError> {
        let k = |name: &str| format!("{table}{name}");
        positive(&k("inner_radius"), self.inner_radius, "m")?;
        positive(&k("outer_radius"), self.outer_radius, "m")?;
        if self.outer_radius <= self.inner_radius {
            return Err(SimError::config(
                k("outer_radius"),
                format!("must be larger than {table}inner_radius (m)"),
            ));
        }
        if self.pads < 2 {
            return Err(SimError::config(k("pads"), "must be 2..=255"));
        }
        positive(&k("groove_deg"), self.groove_deg, "degrees")?;
        let pitch = 360.0 / f64::from(self.pads);
        if self.groove_deg >= pitch {
            return Err(SimError::config(
                k("groove_deg"),
                format!("must be narrower than the pad pitch 360/pads = {pitch} degrees"),
            ));
        }
        if !(self.taper_fraction.is_finite() && (0.0..=1.0).contains(&self.taper_fraction)) {
            return Err(SimError::config(
                k("taper_fraction"),
                "must be in [0, 1] (dimensionless)",
            ));
        }
        super::check::non_negative(&k("taper_depth"), self.taper_depth, "m")?;
        positive(&k("groove_depth"), self.groove_depth, "m")?;
        Ok(())
    }
}
