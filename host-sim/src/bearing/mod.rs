//! One journal film from a case file: configuration, validation, and the solve at a
//! prescribed position or at static equilibrium under a load.
//!
//! The film physics is the kernel's ([`whirl_kernel::Journal`]); this module maps the
//! user's SI case (serde/TOML, f64) onto it, chooses the cavitation model and grid once at
//! the top (one monomorphised solve per model and grid size), and computes the derived
//! engineering figures (eccentricity ratio, attitude angle, Sommerfeld number).
//!
//! Grids offered: 32×8, 48×10, 80×13, 160×26 (`NX × NY`: cells around × nodes across).

mod config;
pub(crate) use config::toml_reason;

pub use config::{
    BearingCase, CavitationConfig, CavitationModel, CircumferentialGrooveConfig, EdgeConfig,
    FluidConfig, GeometryConfig, GridConfig, GrooveConfig, MultilobeConfig, OperatingConfig,
    VogelConfig,
};

use crate::SimError;
use serde::Serialize;
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, CircumferentialGroove, Edges, FilmState, Gap, Grid,
    Grooved, HalfSommerfeld, Journal, Kinematics, Multilobe, NotFed, PlainBore, Pose, SolveOptions,
    SwiftStieber, TwoPhase, Workspace,
};

/// Bore profile chosen at run time.
#[derive(Clone, Copy, Debug)]
enum Bore {
    Plain(PlainBore<f64>),
    Lobed(Multilobe<f64>),
}

impl Gap<f64> for Bore {
    fn clearance(&self, theta: f64, y: f64) -> f64 {
        match self {
            Self::Plain(b) => b.clearance(theta, y),
            Self::Lobed(b) => b.clearance(theta, y),
        }
    }
}

/// Results of `whirl bearing`, SI; angles in degrees. Field names carry the unit (and its
/// capitalisation: `_N`, `_Pa`, `_W`), as the JSON keys do.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct BearingResult {
    /// Cavitation model used.
    pub model: String,
    /// Grid used, `[nx, ny]`.
    pub grid: [usize; 2],
    /// |e| / c, dimensionless (c = `geometry.clearance`).
    pub eccentricity_ratio: f64,
    /// Angle from the load line to the line of centres, positive in the direction of
    /// rotation, degrees. With a prescribed position the load line is the reversed film force.
    pub attitude_angle_deg: f64,
    /// Journal centre relative to the bore centre, m.
    pub position_m: [f64; 2],
    /// Film force on the journal, N.
    pub force_N: [f64; 2],
    /// Load carried |F|, N.
    pub load_N: f64,
    /// Sommerfeld number S = (R/c)² η N / P with N the journal speed in rev/s and
    /// P = W / (2 R B).
    pub sommerfeld: f64,
    /// Minimum film thickness, m.
    pub min_film_m: f64,
    /// Maximum absolute pressure, Pa.
    pub max_pressure_Pa: f64,
    /// Minimum lubricant fraction, dimensionless.
    pub min_fraction: f64,
    /// Friction torque braking the journal, N·m (positive when it opposes the spin).
    pub friction_torque_Nm: f64,
    /// Power dissipated in the film, W.
    pub power_loss_W: f64,
    /// Net side leakage through both edges, m³/s.
    pub side_flow_m3_s: f64,
    /// Flow supplied by grooves, m³/s.
    pub supply_flow_m3_s: f64,
    /// Stiffness [[kxx, kxy], [kyx, kyy]], N/m (k_ij = −∂F_i/∂x_j).
    pub stiffness_N_per_m: [[f64; 2]; 2],
    /// Damping [[cxx, cxy], [cyx, cyy]], N·s/m (c_ij = −∂F_i/∂ẋ_j).
    pub damping_N_s_per_m: [[f64; 2]; 2],
    /// Relative closure error of the film's volume balance, dimensionless.
    pub mass_balance_rel_error: f64,
    /// Newton iterations of the last film solve.
    pub iterations: u16,
}

/// Solves the case: equilibrium under `operating.load` or the film at `operating.position`.
pub fn run(case: &BearingCase) -> Result<BearingResult, SimError> {
    case.validate()?;
    let g = &case.grid;
    match (g.nx, g.ny) {
        (32, 8) => dispatch::<32, 8>(case),
        (48, 10) => dispatch::<48, 10>(case),
        (80, 13) => dispatch::<80, 13>(case),
        (160, 26) => dispatch::<160, 26>(case),
        _ => Err(SimError::config(
            "grid",
            format!(
                "{} x {} is not offered; use nx, ny = 32, 8 | 48, 10 | 80, 13 | 160, 26",
                g.nx, g.ny
            ),
        )),
    }
}

fn dispatch<const NX: usize, const NY: usize>(
    case: &BearingCase,
) -> Result<BearingResult, SimError> {
    let cav = &case.cavitation;
    let p_amb = case.operating.ambient_pressure;
    match cav.model {
        CavitationModel::TwoPhase => {
            let m = TwoPhase::new(
                cav.reference_pressure,
                cav.reference_temperature,
                cav.bubble_content,
                cav.bunsen,
            )
            .map_err(|e| SimError::config("cavitation", e.to_string()))?;
            solve::<_, NX, NY>(case, m, "two-phase")
        }
        CavitationModel::HalfSommerfeld => {
            solve::<_, NX, NY>(case, HalfSommerfeld, "half-sommerfeld")
        }
        CavitationModel::SwiftStieber => {
            let p_cav = cav.cavitation_pressure.unwrap_or(p_amb);
            solve::<_, NX, NY>(case, SwiftStieber { p_cav }, "swift-stieber")
        }
    }
}

/// The keys that define one journal film, shared by `whirl bearing` and the run-up's films.
#[derive(Clone, Copy, Debug)]
pub struct FilmSpec<'a> {
    /// Geometry tables.
    pub geometry: &'a GeometryConfig,
    /// Lubricant.
    pub fluid: &'a FluidConfig,
    /// Cavitation model and edges.
    pub cavitation: &'a CavitationConfig,
    /// Ambient pressure, Pa absolute.
    pub ambient_pressure: f64,
    /// Supply pressure in the grooves, Pa absolute.
    pub supply_pressure: f64,
    /// Connecting channels into this film (a floating ring's inner film), fed from a groove
    /// at `supply_pressure`. With channels, the axial grooves are the channels' mouths:
    /// they deepen the gap but are not held at supply pressure.
    pub channels: &'a [Channel<f64>],
}

/// Builds the kernel film of `spec` with the cavitation model `cav` at grid `NX × NY`.
/// `prefix` is the key path of the film's tables in the case file (for error messages, e.g.
/// `"film[0]."`; empty for `whirl bearing`).
pub fn build_journal<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    spec: &FilmSpec<'_>,
    cav: C,
    prefix: &str,
) -> Result<Journal<f64, C, NX, NY>, SimError> {
    let geo = spec.geometry;
    let key = |k: &str| format!("{prefix}{k}");
    let grid = Grid::<f64, NX, NY>::new(geo.radius, geo.width)
        .map_err(|e| SimError::config(key("geometry"), e.to_string()))?;
    let deg = std::f64::consts::PI / 180.0;
    let bore = match &geo.multilobe {
        None => Bore::Plain(
            PlainBore::new(geo.clearance)
                .map_err(|e| SimError::config(key("geometry.clearance"), e.to_string()))?,
        ),
        Some(m) => Bore::Lobed(
            Multilobe::new(m.lobes, geo.clearance, m.preload, m.first_lobe_deg * deg)
                .map_err(|e| SimError::config(key("geometry.multilobe"), e.to_string()))?,
        ),
    };
    let grooves: Vec<AxialGroove<f64>> = geo
        .axial_groove
        .iter()
        .map(|g| AxialGroove {
            centre: g.center_deg * deg,
            span: g.span_deg * deg,
            length: g.length.unwrap_or(geo.width),
            depth: g.depth,
        })
        .collect();
    let gap = Grooved {
        bore,
        grooves: &grooves,
    };
    let edges = match spec.cavitation.edges() {
        EdgeConfig::Ambient => Edges::Ambient,
        EdgeConfig::FreeDraining => Edges::FreeDraining,
    };
    let boundary = Boundary {
        ambient_pressure: spec.ambient_pressure,
        supply_pressure: spec.supply_pressure,
        edges,
    };
    let fluid = spec.fluid.kernel();
    let made = match (&geo.circumferential_groove, spec.channels.is_empty()) {
        (None, true) => Journal::<f64, C, NX, NY>::new(grid, &gap, cav, fluid, boundary),
        (None, false) => {
            Journal::with_channels(grid, &NotFed(gap), cav, fluid, boundary, spec.channels)
        }
        (Some(cg), _) => {
            let gap = CircumferentialGroove {
                bore: gap,
                width: cg.width,
                depth: cg.depth,
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, spec.channels)
        }
    };
    made.map_err(|e| {
        let text = e.to_string();
        let k = if text.contains("free-draining") {
            "cavitation.edges"
        } else if text.contains("channel") {
            "channel"
        } else {
            "geometry"
        };
        SimError::config(key(k), text)
    })
}

fn solve<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    case: &BearingCase,
    cav: C,
    name: &str,
) -> Result<BearingResult, SimError> {
    let geo = &case.geometry;
    let op = &case.operating;
    let spec = FilmSpec {
        geometry: geo,
        fluid: &case.fluid,
        cavitation: &case.cavitation,
        ambient_pressure: op.ambient_pressure,
        supply_pressure: op.supply_pressure(),
        channels: &[],
    };
    let journal = build_journal::<C, NX, NY>(&spec, cav, "")?;
    let fluid = case.fluid.kernel();
    let mut state = Box::new(FilmState::<f64, NX, NY>::new(op.ambient_pressure));
    let mut ws = Box::new(Workspace::<f64, NX, NY>::new());
    let omega = op.speed_rpm * std::f64::consts::TAU / 60.0;
    let temperature = case.fluid.temperature;
    let mut kin = Kinematics::steady(Pose::default(), omega, temperature);
    kin.omega_bushing = op.bushing_speed_rpm * std::f64::consts::TAU / 60.0;
    let opts = SolveOptions::default();
    let c = geo.clearance;
    let film_err = |context: String| {
        move |e| SimError::Film {
            context: context.clone(),
            source: e,
        }
    };
    let (kin, out, load_dir) = match (op.load, op.position) {
        (Some(load), None) => {
            let w = (load[0].powi(2) + load[1].powi(2)).sqrt();
            // Start a third of the clearance along the load.
            let start = if w > 0.0 {
                0.3 * journal.mean_clearance() / w
            } else {
                0.0
            };
            kin.pose.ex = load[0] * start;
            kin.pose.ey = load[1] * start;
            let (k, out) = journal
                .equilibrium(&mut state, &mut ws, load, &kin, &opts)
                .map_err(film_err(format!("equilibrium under load {load:?} N")))?;
            (k, out, load[1].atan2(load[0]))
        }
        (None, Some(pos)) => {
            kin.pose.ex = pos[0];
            kin.pose.ey = pos[1];
            let out = journal
                .solve(&mut state, &mut ws, &kin, &opts)
                .map_err(film_err(format!("position {pos:?} m")))?;
            (kin, out, (-out.force[1]).atan2(-out.force[0]))
        }
        _ => unreachable!("validated: exactly one of load and position"),
    };
    let coef = journal
        .coefficients(&state, &mut ws, &kin, &opts)
        .map_err(film_err("linearised coefficients".to_string()))?;
    let e = (kin.pose.ex.powi(2) + kin.pose.ey.powi(2)).sqrt();
    let mut att = (kin.pose.ey.atan2(kin.pose.ex) - load_dir).to_degrees();
    att = (att + 540.0).rem_euclid(360.0) - 180.0;
    if omega < 0.0 {
        att = -att;
    }
    let w = (out.force[0].powi(2) + out.force[1].powi(2)).sqrt();
    let eta = fluid.viscosity.at(temperature);
    let n = op.speed_rpm.abs() / 60.0;
    let sommerfeld = (geo.radius / c).powi(2) * eta * n / (w / (2.0 * geo.radius * geo.width));
    let k2 = |m: [[f64; 4]; 4]| [[m[0][0], m[0][1]], [m[1][0], m[1][1]]];
    Ok(BearingResult {
        model: name.to_string(),
        grid: [NX, NY],
        eccentricity_ratio: e / c,
        attitude_angle_deg: att,
        position_m: [kin.pose.ex, kin.pose.ey],
        force_N: out.force,
        load_N: w,
        sommerfeld,
        min_film_m: out.h_min,
        max_pressure_Pa: out.p_max,
        min_fraction: out.fraction_min,
        friction_torque_Nm: -out.torque_journal * omega.signum(),
        power_loss_W: out.power_loss,
        side_flow_m3_s: out.side_flow,
        supply_flow_m3_s: out.supply_flow,
        stiffness_N_per_m: k2(coef.stiffness),
        damping_N_s_per_m: k2(coef.damping),
        mass_balance_rel_error: out.mass_balance_error,
        iterations: out.info.iterations,
    })
}
