//! `whirl bearing` on one journal film: the film at a prescribed position or at static
//! equilibrium under a load, its linearised coefficients and the derived engineering figures
//! (eccentricity ratio, attitude angle, Sommerfeld number).
//!
//! The film is the film layer's ([`crate::film::build_film`]: the grid and the cavitation
//! model are chosen there, once); a case with a `[ring]` table is solved by
//! [`crate::ring::run`] instead.
//!
//! Layer: uses [`crate::config`] and [`crate::film`]; used by the CLI.

pub use crate::config::{
    BearingCase, CavitationConfig, CavitationModel, CircumferentialGrooveConfig, EdgeConfig,
    FluidConfig, GeometryConfig, GridConfig, GrooveConfig, MultilobeConfig, OperatingConfig,
    VogelConfig,
};

use crate::SimError;
use crate::film::{
    FilmEquilibrium, FilmMotion, FilmReport, FilmSpec, Linearise, build_film, modified_reynolds,
};
use crate::units::rad_per_s;
use serde::Serialize;

/// Results of `whirl bearing` on one journal film, SI; angles in degrees. Field names carry
/// the unit (and its capitalisation: `_N`, `_Pa`, `_W`), as the JSON keys do; the film's own
/// figures are those of every film at equilibrium ([`FilmReport`], flattened into the same
/// JSON object).
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct BearingResult {
    /// Cavitation model used.
    pub model: String,
    /// Grid used, `[nx, ny]`.
    pub grid: [usize; 2],
    /// Angle from the load line to the line of centres, positive in the direction of
    /// rotation, degrees. With a prescribed position the load line is the reversed film force.
    pub attitude_angle_deg: f64,
    /// Load carried |F|, N.
    pub load_N: f64,
    /// Sommerfeld number S = (R/c)² η N / P with N the journal speed in rev/s and
    /// P = W / (2 R B).
    pub sommerfeld: f64,
    /// Friction torque braking the journal, N·m (positive when it opposes the spin).
    pub friction_torque_Nm: f64,
    /// Newton iterations of the last film solve.
    pub iterations: u16,
    /// The film's figures (eccentricity ratio |e|/c with c = `geometry.clearance`, position,
    /// force, extremes, flows, coefficients, oil balance).
    #[serde(flatten)]
    pub film: FilmReport,
}

/// Solves the case: equilibrium under `operating.load` or the film at `operating.position`.
pub fn run(case: &BearingCase) -> Result<BearingResult, SimError> {
    case.validate()?;
    let g = &case.grid;
    let geo = &case.geometry;
    let op = &case.operating;
    let mut film = build_film(&FilmSpec::of_case(case), (g.nx, g.ny), "bearing", "")?;
    let omega = rad_per_s(op.speed_rpm);
    let mut motion = FilmMotion {
        omega,
        omega_bushing: rad_per_s(op.bushing_speed_rpm),
        ..FilmMotion::default()
    };
    let (motion, load, load_dir) = match (op.load, op.position) {
        (Some(load), None) => {
            let w = (load[0].powi(2) + load[1].powi(2)).sqrt();
            // Start a third of the clearance along the load.
            let start = if w > 0.0 {
                0.3 * film.mean_clearance() / w
            } else {
                0.0
            };
            motion.pose[0] = load[0] * start;
            motion.pose[1] = load[1] * start;
            let (m, l) = film.equilibrium(load, &motion, Linearise::Full)?;
            (m, l, load[1].atan2(load[0]))
        }
        (None, Some(pos)) => {
            motion.pose[0] = pos[0];
            motion.pose[1] = pos[1];
            let l = film.evaluate(&motion, None, Linearise::Full)?;
            (motion, l, (-l.force[1]).atan2(-l.force[0]))
        }
        _ => unreachable!("validated: exactly one of load and position"),
    };
    let (ex, ey) = (motion.pose[0], motion.pose[1]);
    let mut att = (ey.atan2(ex) - load_dir).to_degrees();
    att = (att + 540.0).rem_euclid(360.0) - 180.0;
    if omega < 0.0 {
        att = -att;
    }
    let w = (load.force[0].powi(2) + load.force[1].powi(2)).sqrt();
    let eta = case.fluid.kernel().viscosity.at(case.fluid.temperature);
    let n = op.speed_rpm.abs() / 60.0;
    let sommerfeld =
        (geo.radius / geo.clearance).powi(2) * eta * n / (w / (2.0 * geo.radius * geo.width));
    let equilibrium = FilmEquilibrium {
        position: [ex, ey],
        load,
        contact: [0.0; 2],
    };
    Ok(BearingResult {
        model: case.cavitation.model.name().to_string(),
        grid: [g.nx, g.ny],
        attitude_angle_deg: att,
        load_N: w,
        sommerfeld,
        friction_torque_Nm: -load.torque_journal * omega.signum(),
        iterations: load.iterations,
        film: FilmReport::new(
            &equilibrium,
            geo.clearance,
            modified_reynolds(case.fluid.density, omega, geo.clearance, eta),
        ),
    })
}
