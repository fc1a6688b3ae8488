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
use crate::config::ThermalModel;
use crate::film::{
    FilmBearing, FilmEquilibrium, FilmLoad, FilmMotion, FilmReport, FilmSpec, Linearise,
    build_film, modified_reynolds,
};
use crate::thermal::{
    ClearanceLaw, FIXED_POINT_ITERATIONS, FIXED_POINT_RELAXATION, FIXED_POINT_TOL, ThermalReport,
    film_alone,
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
    /// `"isothermal"` or `"lumped"` (`[thermal] model`).
    pub thermal_model: String,
    /// Fixed-point iterations of the thermal state (0 when isothermal).
    pub thermal_iterations: usize,
    /// The thermal figures: temperatures, heat to oil and solids, energy balance, hot
    /// clearance (isothermal: every temperature the fluid's).
    #[serde(flatten)]
    pub thermal: ThermalReport,
}

/// The 3-D thermal field of a `whirl bearing` solution (`"adiabatic"`, `"3d"`): the solved
/// energy system and the film's flows it was solved for.
#[derive(Clone, Debug)]
pub struct ThermalField {
    /// Temperatures of the film's cells and the solids, and the heat ledger.
    pub energy: crate::thermal::energy::Energy,
    /// The film's flows.
    pub flow: crate::thermal::energy::FlowField,
}

/// Solves the case: equilibrium under `operating.load` or the film at `operating.position`.
pub fn run(case: &BearingCase) -> Result<BearingResult, SimError> {
    run_with_field(case).map(|(r, _)| r)
}

/// [`run`], with the 3-D thermal field (`None` for the isothermal and lumped models).
pub fn run_with_field(
    case: &BearingCase,
) -> Result<(BearingResult, Option<ThermalField>), SimError> {
    case.validate()?;
    let g = &case.grid;
    let geo = &case.geometry;
    let op = &case.operating;
    let mut film = build_film(&FilmSpec::of_case(case), (g.nx, g.ny), "bearing", "")?;
    let omega = rad_per_s(op.speed_rpm);
    let th = &case.thermal;
    let mut field = None;
    let (motion, load, load_dir, thermal, iterations) = match th.model {
        ThermalModel::Isothermal => {
            let (m, l, d) = solve(case, film.as_mut())?;
            let t = case.fluid.temperature;
            let report = ThermalReport::isothermal(t, l.flows.dissipation, film.mean_clearance());
            (m, l, d, report, 0)
        }
        ThermalModel::Lumped => {
            let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
            let model = crate::thermal::lumped(&case.fluid, supply, th.carry_over, th.supply_flow);
            let law = ClearanceLaw::of(
                th.expansion.as_ref(),
                geo.radius,
                geo.clearance,
                |e| e.journal,
                |e| e.bore,
            );
            film.set_temperature(supply);
            let mut found = None;
            for k in 1..=FIXED_POINT_ITERATIONS {
                let (m, l, d) = solve(case, film.as_mut())?;
                let sol = film_alone(
                    &model,
                    &l.flows,
                    th.journal_temperature,
                    th.bore_temperature,
                    "bearing film",
                )?;
                let t_next = sol.balance.temperatures.film;
                let dc_next = law.map_or(0.0, |law| law.change(sol.bore, sol.journal));
                let (t, dc) = (film.temperature(), film.clearance_change());
                if (t_next - t).abs() < FIXED_POINT_TOL && (dc_next - dc).abs() < 1e-11 {
                    found = Some((m, l, d, ThermalReport::of(&sol, film.mean_clearance()), k));
                    break;
                }
                film.set_temperature(t + FIXED_POINT_RELAXATION * (t_next - t));
                film.set_clearance_change(dc + FIXED_POINT_RELAXATION * (dc_next - dc))?;
            }
            found.ok_or_else(|| {
                SimError::Numerics(format!(
                    "bearing film: the lumped film temperature did not converge in {FIXED_POINT_ITERATIONS} iterations"
                ))
            })?
        }
        ThermalModel::Adiabatic | ThermalModel::ThreeD => {
            let (m, l, d, r, k, f) = three_d(case, film.as_mut())?;
            field = Some(f);
            (m, l, d, r, k)
        }
    };
    let (ex, ey) = (motion.pose[0], motion.pose[1]);
    let mut att = (ey.atan2(ex) - load_dir).to_degrees();
    att = (att + 540.0).rem_euclid(360.0) - 180.0;
    if omega < 0.0 {
        att = -att;
    }
    let w = (load.force[0].powi(2) + load.force[1].powi(2)).sqrt();
    let eta = case.fluid.kernel().viscosity.at(film.temperature());
    let n = op.speed_rpm.abs() / 60.0;
    let sommerfeld =
        (geo.radius / geo.clearance).powi(2) * eta * n / (w / (2.0 * geo.radius * geo.width));
    let equilibrium = FilmEquilibrium {
        position: [ex, ey],
        load,
        contact: [0.0; 2],
    };
    let result = BearingResult {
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
        thermal_model: th.model.name().into(),
        thermal_iterations: iterations,
        thermal,
    };
    Ok((result, field))
}

/// The film of a case at equilibrium under `operating.load`, or at `operating.position`:
/// the motion, the film's load there and the load line's angle (rad).
fn solve(
    case: &BearingCase,
    film: &mut dyn FilmBearing,
) -> Result<(FilmMotion, FilmLoad, f64), SimError> {
    let op = &case.operating;
    let mut motion = FilmMotion {
        omega: rad_per_s(op.speed_rpm),
        omega_bushing: rad_per_s(op.bushing_speed_rpm),
        ..FilmMotion::default()
    };
    Ok(match (op.load, op.position) {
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
    })
}

/// The film at the fixed point of the 3-D thermal model ([`crate::thermal::energy`]):
/// film solve → energy of the film (and its shaft and housing for `"3d"`) → the layers'
/// viscosities averaged across the gap back into the film, relaxed; the clearance from the
/// solids' mean surface temperatures.
fn three_d(
    case: &BearingCase,
    film: &mut dyn FilmBearing,
) -> Result<
    (
        FilmMotion,
        FilmLoad,
        f64,
        ThermalReport,
        usize,
        ThermalField,
    ),
    SimError,
> {
    use crate::thermal::energy::{EnergySolver, JournalModel};
    let th = &case.thermal;
    let geo = &case.geometry;
    let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
    let (journal, bore) = crate::thermal::journal_sides(
        th.model,
        &th.solids.unwrap_or_default(),
        geo.radius,
        th.journal_temperature,
        th.bore_temperature,
    );
    let model = JournalModel {
        nz: th.layers,
        oil: crate::thermal::oil(&case.fluid),
        supply_temperature: supply,
        carry_over: th.carry_over,
        radius: geo.radius,
        clearance: geo.clearance,
        journal,
        bore,
    };
    let law = ClearanceLaw::of(
        th.expansion.as_ref(),
        geo.radius,
        geo.clearance,
        |e| e.journal,
        |e| e.bore,
    );
    film.set_temperature(supply);
    film.set_viscosity_field(None)?;
    let mut state: Option<Vec<f64>> = None;
    // The energy system's pattern and work vectors, kept across the iterations.
    let mut solver = EnergySolver::new();
    let mut picard = crate::thermal::Picard::default();
    let mut last = f64::INFINITY;
    for k in 1..=FIXED_POINT_ITERATIONS {
        let (m, l, d) = solve(case, film)?;
        let flow = film.flow_field()?;
        let prev = state.take().unwrap_or_else(|| model.start(&flow));
        let mut e = model.solve_with(&mut solver, &flow, &prev)?;
        let change = e
            .temperature
            .iter()
            .zip(&prev)
            .fold(0.0f64, |a, (t, p)| a.max((t - p).abs()));
        let dc_next = law.map_or(0.0, |law| {
            law.change(e.bore_surface(&flow), e.journal_surface(&flow))
        });
        let dc = film.clearance_change();
        if picard.converged(change, (dc_next - dc).abs(), 1e-11) {
            let report = crate::thermal::energy::report(&e, &flow, supply, film.mean_clearance());
            return Ok((m, l, d, report, k, ThermalField { energy: e, flow }));
        }
        let w = picard.relaxation();
        for (t, p) in e.temperature.iter_mut().zip(&prev) {
            *t = p + w * (*t - p);
        }
        let (eta, temp) = e.kernel_fields(&model.oil);
        film.set_viscosity_field(Some((&eta, &temp)))?;
        film.set_clearance_change(dc + w * (dc_next - dc))?;
        state = Some(e.temperature);
        last = change;
    }
    Err(SimError::Numerics(format!(
        "bearing film: the 3-D thermal state did not converge in {FIXED_POINT_ITERATIONS} iterations (the last changed a temperature by {last:.3e} K)"
    )))
}
