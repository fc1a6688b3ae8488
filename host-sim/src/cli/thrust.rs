//! `whirl thrust CASE.toml`: one thrust-bearing face at a prescribed gap or at the axial
//! equilibrium under a load.

use crate::SimError;
use crate::config::ThermalModel;
use crate::config::ThrustCase;
use crate::film::{ThrustBearing, ThrustLoad, ThrustMotion, ThrustSpec, build_thrust};
use crate::thermal::{
    FIXED_POINT_ITERATIONS, FIXED_POINT_RELAXATION, FIXED_POINT_TOL, ThermalReport, film_alone,
};
use crate::units::rad_per_s;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

/// Solves one thrust-bearing face (sector pads with taper and flat land, feed grooves between
/// them, the runner spinning over them): the film at the prescribed `operating.gap`, or the
/// gap where it carries `operating.load`; prints axial force, tilting moments, friction,
/// flows and the 3x3 stiffness and damping in (z, beta_X, beta_Y).
///
/// The case format (TOML, SI units) is documented in docs/thrust.md; an example is
/// examples/thrust.toml.
#[derive(Args, Debug)]
pub struct ThrustArgs {
    /// Case file (TOML).
    pub case: PathBuf,
    /// Print machine-readable JSON on stdout instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Results of `whirl thrust`, SI. Forces and moments act on the runner about the bearing
/// centre; `moment_Nm` is `[M_X, M_Y]` (a positive `beta_X` opens the gap at +Y, so a
/// restoring `M_X` is negative); the coefficients are `K_ab = −∂Q_a/∂q_b`,
/// `C_ab = −∂Q_a/∂q̇_b` in the order `(z, beta_X, beta_Y)` with `Q = (F_z, M_X, M_Y)`.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct ThrustResult {
    /// Cavitation model.
    pub model: String,
    /// Grid of one pad, `[cells over a pad pitch, radial nodes]`.
    pub grid_per_pad: [usize; 2],
    /// Number of pads.
    pub pads: u8,
    /// Runner speed, rev/min.
    pub speed_rpm: f64,
    /// Film at the flat land (runner untilted), m.
    pub gap_m: f64,
    /// Runner tilt `[beta_X, beta_Y]`, rad.
    pub tilt_rad: [f64; 2],
    /// Axial force on the runner, N (positive: pushes it away from the pads).
    pub axial_force_N: f64,
    /// Moments `[M_X, M_Y]` on the runner, N·m.
    pub moment_Nm: [f64; 2],
    /// Torque against the runner's spin, N·m.
    pub friction_torque_Nm: f64,
    /// Power dissipated in the film, W.
    pub power_loss_W: f64,
    /// Minimum film thickness, m.
    pub min_film_m: f64,
    /// Maximum absolute pressure, Pa.
    pub max_pressure_Pa: f64,
    /// Minimum lubricant fraction, whole film (edge nodes included).
    pub min_fraction: f64,
    /// Minimum lubricant fraction, interior nodes.
    pub min_fraction_interior: f64,
    /// Flow out through the inner radius, m³/s (negative: drawn in).
    pub inner_flow_m3_s: f64,
    /// Flow out through the outer radius, m³/s.
    pub outer_flow_m3_s: f64,
    /// Flow from the feed grooves, m³/s.
    pub supply_flow_m3_s: f64,
    /// Stiffness in (z, beta_X, beta_Y): N/m, N/rad, N·m/m, N·m/rad.
    pub stiffness: [[f64; 3]; 3],
    /// Damping in the same layout per unit rate.
    pub damping: [[f64; 3]; 3],
    /// Relative closure error of the oil balance (the worst pad's).
    pub mass_balance_rel_error: f64,
    /// Kernel Newton iterations of the last solve (the most of any pad).
    pub iterations: u16,
    /// `"isothermal"`, `"lumped"`, `"adiabatic"` or `"3d"` (`[thermal] model`).
    pub thermal_model: String,
    /// Fixed-point iterations of the thermal state (0 when isothermal).
    pub thermal_iterations: usize,
    /// The thermal figures (journal: the runner; bore: the pads; hot clearance: the gap at
    /// the land).
    #[serde(flatten)]
    pub thermal: ThermalReport,
}

/// Solves the case.
pub fn solve(case: &ThrustCase) -> Result<ThrustResult, SimError> {
    case.validate()?;
    let op = &case.operating;
    let g = &case.geometry;
    // The reference land gap: the prescribed one, or for a load a start from half the taper
    // (the equilibrium moves the runner from there).
    let land_gap = op.gap.unwrap_or(if g.taper_depth > 0.0 {
        0.5 * g.taper_depth
    } else {
        10e-6
    });
    let spec = ThrustSpec {
        geometry: g,
        fluid: &case.fluid,
        cavitation: &case.cavitation,
        land_gap,
        ambient_pressure: op.ambient_pressure,
        supply_pressure: op.supply_pressure.unwrap_or(op.ambient_pressure),
        centrifugal: op.centrifugal,
        sealed_outer_rim: op.sealed_outer_rim,
    };
    let mut film = build_thrust(&spec, case.grid.per_pad, "thrust", "")?;
    let motion = ThrustMotion {
        tilt: op.tilt,
        omega: rad_per_s(op.speed_rpm),
        ..ThrustMotion::default()
    };
    let face = |film: &mut dyn ThrustBearing| -> Result<(ThrustMotion, ThrustLoad), SimError> {
        match op.load {
            Some(w) => film.equilibrium(w, &motion, true),
            None => Ok((motion, film.evaluate(&motion, None, true)?)),
        }
    };
    let th = &case.thermal;
    let ((motion, l), thermal, thermal_iterations) = match th.model {
        ThermalModel::Isothermal => {
            let (m, l) = face(film.as_mut())?;
            let gap = land_gap + m.axial;
            let r = ThermalReport::isothermal(case.fluid.temperature, l.flows.dissipation, gap);
            ((m, l), r, 0)
        }
        ThermalModel::Lumped => {
            let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
            let model = crate::thermal::lumped(&case.fluid, supply, th.carry_over, th.supply_flow);
            film.set_temperature(supply);
            let mut found = None;
            for k in 1..=FIXED_POINT_ITERATIONS {
                let (m, l) = face(film.as_mut())?;
                let sol = film_alone(
                    &model,
                    &l.flows,
                    th.journal_temperature,
                    th.bore_temperature,
                    "thrust film",
                )?;
                let (t, t_next) = (film.temperature(), sol.balance.temperatures.film);
                if (t_next - t).abs() < FIXED_POINT_TOL {
                    let r = ThermalReport::of(&sol, land_gap + m.axial);
                    found = Some(((m, l), r, k));
                    break;
                }
                film.set_temperature(t + FIXED_POINT_RELAXATION * (t_next - t));
            }
            found.ok_or_else(|| {
                SimError::Numerics(format!(
                    "thrust film: the lumped film temperature did not converge in {FIXED_POINT_ITERATIONS} iterations"
                ))
            })?
        }
        ThermalModel::Adiabatic | ThermalModel::ThreeD => {
            three_d(case, film.as_mut(), land_gap, face)?
        }
    };
    Ok(ThrustResult {
        model: case.cavitation.model.name().to_string(),
        grid_per_pad: case.grid.per_pad,
        pads: g.pads,
        speed_rpm: op.speed_rpm,
        gap_m: land_gap + motion.axial,
        tilt_rad: op.tilt,
        axial_force_N: l.force[0],
        moment_Nm: [l.force[1], l.force[2]],
        friction_torque_Nm: l.friction_torque,
        power_loss_W: l.power_loss,
        min_film_m: l.min_film,
        max_pressure_Pa: l.max_pressure,
        min_fraction: l.min_fraction,
        min_fraction_interior: l.min_fraction_interior,
        inner_flow_m3_s: l.inner_flow,
        outer_flow_m3_s: l.outer_flow,
        supply_flow_m3_s: l.supply_flow,
        stiffness: l.stiffness,
        damping: l.damping,
        mass_balance_rel_error: l.mass_balance_error,
        iterations: l.iterations,
        thermal_model: th.model.name().into(),
        thermal_iterations,
        thermal,
    })
}

/// Runs the command; returns the text to print.
pub fn run(args: &ThrustArgs) -> Result<String, SimError> {
    run_case(&ThrustCase::from_file(&args.case)?, args.json)
}

/// Solves a loaded case and returns what `whirl thrust` prints: the JSON of `--json` when
/// `json`, else the table (the Python package calls this too).
pub fn run_case(case: &ThrustCase, json: bool) -> Result<String, SimError> {
    let r = solve(case)?;
    if json {
        serde_json::to_string_pretty(&r).map_err(|e| SimError::output("stdout (JSON)", e))
    } else {
        Ok(table(&r))
    }
}

fn table(r: &ThrustResult) -> String {
    let mut t = format!(
        "whirl thrust: {} film, {} pads on a {} x {} grid each, {:.0} rpm ({} Newton iterations)\n",
        r.model, r.pads, r.grid_per_pad[0], r.grid_per_pad[1], r.speed_rpm, r.iterations
    );
    let sci = |v: f64| format!("{v:>12.4e}");
    let rows: [(&str, String, &str); 13] = [
        ("gap at the land", sci(r.gap_m), "m"),
        ("axial force", sci(r.axial_force_N), "N (on the runner)"),
        (
            "moment (x, y)",
            format!("{:>12.4e} {:>12.4e}", r.moment_Nm[0], r.moment_Nm[1]),
            "N m",
        ),
        ("friction torque", sci(r.friction_torque_Nm), "N m"),
        ("power loss", sci(r.power_loss_W), "W"),
        ("minimum film", sci(r.min_film_m), "m"),
        ("maximum pressure", sci(r.max_pressure_Pa), "Pa (absolute)"),
        (
            "minimum fraction",
            format!("{:>12.4}", r.min_fraction),
            "(whole film)",
        ),
        (
            "  interior nodes",
            format!("{:>12.4}", r.min_fraction_interior),
            "(edges excluded)",
        ),
        ("inner flow", sci(r.inner_flow_m3_s), "m^3/s (out)"),
        ("outer flow", sci(r.outer_flow_m3_s), "m^3/s (out)"),
        ("supply flow", sci(r.supply_flow_m3_s), "m^3/s"),
        (
            "mass balance error",
            format!("{:>12.2e}", r.mass_balance_rel_error),
            "",
        ),
    ];
    for (label, v, unit) in rows {
        t.push_str(format!("{label:<25}{v} {unit}").trim_end());
        t.push('\n');
    }
    for (name, m, unit) in [
        ("stiffness", &r.stiffness, "N/m, N/rad; N m/m, N m/rad"),
        ("damping", &r.damping, "per unit rate"),
    ] {
        for (a, row) in m.iter().enumerate() {
            let label = match a {
                0 => format!("{name} (z, bx, by)"),
                _ => String::new(),
            };
            let unit = if a == 0 { unit } else { "" };
            let line = format!(
                "{label:<25}{:>12.4e} {:>12.4e} {:>12.4e} {unit}",
                row[0], row[1], row[2]
            );
            t.push_str(line.trim_end());
            t.push('\n');
        }
    }
    t.trim_end().to_string()
}

/// The face at the fixed point of the 3-D thermal model ([`crate::thermal::energy`]), as
/// `whirl bearing` finds a journal's: the pads' mean flow field (they share one temperature
/// field) → the energy of one pad pitch of film (and the runner and the pads' ring for
/// `"3d"`) → the layers' viscosities averaged across the gap back into every pad, relaxed,
/// to [`FIXED_POINT_TOL`]. The report's journal is the runner's surface, its bore the pads'.
fn three_d(
    case: &ThrustCase,
    film: &mut dyn ThrustBearing,
    land_gap: f64,
    face: impl Fn(&mut dyn ThrustBearing) -> Result<(ThrustMotion, ThrustLoad), SimError>,
) -> Result<((ThrustMotion, ThrustLoad), ThermalReport, usize), SimError> {
    use crate::thermal::energy::{EnergySolver, JournalModel};
    let th = &case.thermal;
    let g = &case.geometry;
    let supply = th.supply_temperature.unwrap_or(case.fluid.temperature);
    let (runner, pads) = crate::thermal::thrust_sides(
        th.model,
        &th.solids.unwrap_or_default(),
        g.outer_radius - g.inner_radius,
        th.journal_temperature,
        th.bore_temperature,
    );
    let model = JournalModel {
        nz: th.layers,
        oil: crate::thermal::oil(&case.fluid),
        supply_temperature: supply,
        carry_over: th.carry_over,
        // (Only a shell's geometry reads these; the plates take the film's own metric.)
        radius: 0.5 * (g.inner_radius + g.outer_radius),
        clearance: land_gap,
        journal: runner,
        bore: pads,
    };
    film.set_temperature(supply);
    film.set_viscosity_field(None)?;
    let mut state: Option<Vec<f64>> = None;
    let mut solver = EnergySolver::new();
    let mut picard = crate::thermal::Picard::default();
    let mut last = f64::INFINITY;
    for k in 1..=FIXED_POINT_ITERATIONS {
        let (m, l) = face(film)?;
        let flow = film.flow_field()?;
        let prev = state.take().unwrap_or_else(|| model.start(&flow));
        let mut e = model.solve_with(&mut solver, &flow, &prev)?;
        let change = e
            .temperature
            .iter()
            .zip(&prev)
            .fold(0.0f64, |a, (t, p)| a.max((t - p).abs()));
        if picard.converged(change, 0.0, f64::INFINITY) {
            let mut r = crate::thermal::energy::report(&e, &flow, supply, land_gap + m.axial);
            // The system is one pad pitch; the face's heat is every pad's.
            let pads = f64::from(g.pads);
            r.heat_to_oil_W *= pads;
            r.heat_to_solids_W *= pads;
            r.dissipation_W *= pads;
            return Ok(((m, l), r, k));
        }
        let w = picard.relaxation();
        for (t, p) in e.temperature.iter_mut().zip(&prev) {
            *t = p + w * (*t - p);
        }
        let (eta, temp) = e.kernel_fields(&model.oil);
        film.set_viscosity_field(Some((&eta, &temp)))?;
        state = Some(e.temperature);
        last = change;
    }
    Err(SimError::Numerics(format!(
        "thrust film: the 3-D thermal state did not converge in {FIXED_POINT_ITERATIONS} iterations (the last changed a temperature by {last:.3e} K)"
    )))
}
