//! The thermal state of films: the kernel's lumped energy balance ([`whirl_kernel::LumpedFilm`])
//! and its network of film and solid temperatures ([`whirl_kernel::ThermalNetwork`]) wired to
//! the host's films, the thermal clearance change (S 32 with bore and journal each at its own
//! temperature), and the figures `whirl bearing` / `whirl thrust` report.
//!
//! One film alone ([`film_alone`]): the film between its journal and bore, each at a fixed
//! temperature or adiabatic (an adiabatic wall, taking no heat, sits at the film's
//! temperature in the steady state). A floating ring ([`ring_network`]): the inner film
//! between the shaft and the ring, the outer film between the ring and the housing; the
//! ring's temperature is unknown and takes no heat but through its two films, so it settles
//! where the heat the inner film gives it leaves into the outer one.
//!
//! The balance is linear in the temperatures for given flows and dissipation; the film
//! solves (whose viscosity, gas solubility and clearance follow the temperatures) close the
//! loop by a relaxed fixed point ([`FIXED_POINT_RELAXATION`]) in the statics, or once per
//! thermal step from the step's mean flows in the run-up.
//!
//! Layer: uses [`crate::config`] and the kernel; used by [`crate::bearing`],
//! [`crate::ring`], the thrust command and [`crate::runup`].

pub mod energy;

use crate::SimError;
use crate::config::{ExpansionConfig, FluidConfig};
use serde::Serialize;
use whirl_kernel::{
    FilmBalance, FilmFlows, LumpedFilm, OilPath, ParamError, ThermalClearance, ThermalNetwork,
};

/// Fixed-point iterations of the statics' temperatures.
pub const FIXED_POINT_ITERATIONS: usize = 200;
/// Converged when no temperature moves by more than this, K.
pub const FIXED_POINT_TOL: f64 = 1e-4;
/// Under-relaxation of the statics' temperature update: the balance's slope is negative
/// (hotter oil dissipates less), and a slope near −1 makes plain substitution oscillate.
pub const FIXED_POINT_RELAXATION: f64 = 0.5;
/// Iterations of a 3-D fixed point without progress after which its relaxation halves
/// ([`Picard`]). (A cycle of the discrete films' switching measured 7 iterations long.)
pub const FIXED_POINT_STALL_WINDOW: usize = 8;
/// Progress of a 3-D fixed point ([`Picard`]): a change below this fraction of the reference
/// change (the one at the last progress or halving). A converging substitution at the
/// relaxation of 0.5 halves its change in an iteration or two; a stalled one drifts by a few
/// per cent an iteration.
pub const FIXED_POINT_PROGRESS: f64 = 0.5;
/// Smallest relaxation of a stalled 3-D fixed point ([`Picard`]).
pub const FIXED_POINT_MIN_RELAXATION: f64 = 1.0 / 8192.0;
/// Largest residual a stalled 3-D fixed point may end with, K: the largest change of any
/// unknown that one more unrelaxed substitution would make. The films' discrete switching (a
/// node's row type: film or cavitated, an edge drained or held) makes the map jump: measured
/// on the example semi-floating ring with an exponential oil between a shaft at 393.15 K and
/// a housing at 378.15 K, the inner film's position jumped by 3.6 nm in 4.12 µm and the map
/// by up to 0.29 K at one of the system's 27 811 unknowns (its mean oil by < 0.01 K), in a
/// cycle of 7 substitutions that no relaxation of 0.5 leaves.
pub const FIXED_POINT_JUMP_TOL: f64 = 0.5;

/// The 3-D statics' fixed-point control: under-relaxed substitution
/// ([`FIXED_POINT_RELAXATION`]) that halves its relaxation each time
/// [`FIXED_POINT_STALL_WINDOW`] iterations pass without progress ([`FIXED_POINT_PROGRESS`]). Converged
/// when the unrelaxed change is below [`FIXED_POINT_TOL`] (a fixed point), or, once stalled,
/// when the relaxed step is below it and the unrelaxed change (the residual) below
/// [`FIXED_POINT_JUMP_TOL`]: the iterate then sits at a jump of the discrete films' map,
/// within its size of the fixed point the films' switching leaves out.
#[derive(Clone, Copy, Debug)]
pub struct Picard {
    relaxation: f64,
    best: f64,
    since_best: usize,
}

impl Default for Picard {
    fn default() -> Self {
        Self {
            relaxation: FIXED_POINT_RELAXATION,
            best: f64::INFINITY,
            since_best: 0,
        }
    }
}

impl Picard {
    /// Whether the iterate whose unrelaxed substitution changes its unknowns by `change` at
    /// most (K) and the clearances by `moved_c` (m, converged below `clearance_tol`) is the
    /// answer; else records the change for the relaxation of the next step.
    pub fn converged(&mut self, change: f64, moved_c: f64, clearance_tol: f64) -> bool {
        if change < FIXED_POINT_TOL && moved_c < clearance_tol {
            return true;
        }
        let r = self.relaxation;
        if r < FIXED_POINT_RELAXATION
            && change < FIXED_POINT_JUMP_TOL
            && r * change < FIXED_POINT_TOL
            && r * moved_c < clearance_tol
        {
            return true;
        }
        if change < FIXED_POINT_PROGRESS * self.best {
            self.best = change;
            self.since_best = 0;
        } else {
            self.since_best += 1;
            if self.since_best >= FIXED_POINT_STALL_WINDOW && r > FIXED_POINT_MIN_RELAXATION {
                self.relaxation = 0.5 * r;
                self.since_best = 0;
                self.best = change;
            }
        }
        false
    }

    /// The relaxation of the next step.
    pub fn relaxation(&self) -> f64 {
        self.relaxation
    }
}

/// The kernel's lumped model of a case's oil: supply temperature `supply` (K), carry-over,
/// fresh supply flow, and the fluid's properties.
pub fn lumped(
    fluid: &FluidConfig,
    supply: f64,
    carry_over: f64,
    supply_flow: Option<f64>,
) -> LumpedFilm<f64> {
    LumpedFilm {
        supply_temperature: supply,
        carry_over,
        supply_flow,
        density: fluid.density,
        specific_heat: fluid.specific_heat,
        conductivity: fluid.kernel().conductivity,
    }
}

/// The oil of a case for the 3-D model.
pub fn oil(fluid: &FluidConfig) -> energy::Oil {
    let f = fluid.kernel();
    energy::Oil {
        density: f.density,
        specific_heat: f.specific_heat,
        conductivity: f.conductivity,
        viscosity: f.viscosity,
    }
}

/// The journal's and the bore's sides of a journal film (radius `radius`, m) in the 3-D
/// model `model`: for `"3d"` the shaft with its ends held at `shaft` (K) at the solids'
/// `shaft_end_distance`, and the housing (its thickness by default the radius) giving heat
/// to `housing` (K) through `housing_heat_transfer` (absent temperatures: adiabatic); for
/// `"adiabatic"` two adiabatic walls.
pub fn journal_sides(
    model: crate::config::ThermalModel,
    solids: &crate::config::SolidsConfig,
    radius: f64,
    shaft: Option<f64>,
    housing: Option<f64>,
) -> (energy::Side, energy::Side) {
    use energy::Side;
    if model != crate::config::ThermalModel::ThreeD {
        return (Side::Adiabatic, Side::Adiabatic);
    }
    (
        Side::Shaft {
            conductivity: solids.shaft_conductivity,
            nr: solids.shaft_cells,
            ends: shaft.map(|t| (t, solids.shaft_end_distance)),
        },
        Side::Shell {
            thickness: solids.housing_thickness.unwrap_or(radius),
            conductivity: solids.housing_conductivity,
            nr: solids.housing_cells,
            outside: housing.map(|t| (t, housing_outside(solids))),
        },
    )
}

/// The runner's and the pads' sides of a thrust face whose pads are `pad_width` (m) wide
/// radially, in the 3-D model `model` (`[thermal.solids]` as [`crate::config::SolidsConfig`]
/// maps them): for `"3d"` the runner (spinning) held at `runner` (K) behind its back at the
/// solids' `shaft_end_distance`, and the pads' ring giving heat to `pads` (K) through
/// `housing_heat_transfer` (absent temperatures: adiabatic backs); for `"adiabatic"` two
/// adiabatic walls.
pub fn thrust_sides(
    model: crate::config::ThermalModel,
    solids: &crate::config::SolidsConfig,
    pad_width: f64,
    runner: Option<f64>,
    pads: Option<f64>,
) -> (energy::Side, energy::Side) {
    use energy::Side;
    if model != crate::config::ThermalModel::ThreeD {
        return (Side::Adiabatic, Side::Adiabatic);
    }
    (
        Side::Plate {
            thickness: solids.runner_thickness.unwrap_or(pad_width),
            conductivity: solids.shaft_conductivity,
            nz: solids.shaft_cells,
            spins: true,
            back: runner.map(|t| (t, solids.shaft_end_distance)),
        },
        Side::Plate {
            thickness: solids.housing_thickness.unwrap_or(pad_width),
            conductivity: solids.housing_conductivity,
            nz: solids.housing_cells,
            spins: false,
            back: pads.map(|t| (t, housing_outside(solids))),
        },
    )
}

/// The solids of a floating ring (outer radius `outer_radius`, m) in the 3-D model `model`
/// (`None` for `"adiabatic"`), held as [`journal_sides`] holds a journal's.
pub fn ring_solids(
    model: crate::config::ThermalModel,
    solids: &crate::config::SolidsConfig,
    outer_radius: f64,
    shaft: Option<f64>,
    housing: Option<f64>,
) -> Option<energy::RingSolids> {
    let s = solids;
    (model == crate::config::ThermalModel::ThreeD).then(|| energy::RingSolids {
        shaft: (
            s.shaft_conductivity,
            s.shaft_cells,
            shaft.map(|t| (t, s.shaft_end_distance)),
        ),
        ring: (s.ring_conductivity, s.ring_cells),
        housing: (
            s.housing_thickness.unwrap_or(outer_radius),
            s.housing_conductivity,
            s.housing_cells,
            housing.map(|t| (t, housing_outside(s))),
        ),
    })
}

/// The housing's outer film coefficient `h` as a depth of its own material, `λ/h`, m.
fn housing_outside(s: &crate::config::SolidsConfig) -> f64 {
    s.housing_conductivity / s.housing_heat_transfer
}

/// A kernel error of the lumped balance as an input error naming the film.
fn thermal_error(what: &str, e: ParamError) -> SimError {
    SimError::Numerics(format!("{what}: lumped energy balance: {e}"))
}

/// The thermal clearance law of one film: its clearance as built `clearance` (m) at the
/// reference temperature, the journal radius (m), and the expansion coefficients of its
/// journal and bore (1/K).
#[derive(Clone, Copy, Debug)]
pub struct ClearanceLaw {
    law: ThermalClearance<f64>,
    /// Bore radius R + c, m.
    bore_radius: f64,
    clearance: f64,
}

impl ClearanceLaw {
    /// The law of a film of journal radius `radius` and clearance `clearance` (m) between a
    /// journal and a bore expanding by `journal` and `bore` (1/K) from `reference` (K).
    pub fn new(radius: f64, clearance: f64, journal: f64, bore: f64, reference: f64) -> Self {
        let bore_radius = radius + clearance;
        Self {
            law: ThermalClearance {
                relative_clearance_ref: clearance / bore_radius,
                temperature_ref: reference,
                expansion_bore: bore,
                expansion_journal: journal,
                diameter_ratio: radius / bore_radius,
            },
            bore_radius,
            clearance,
        }
    }

    /// The law of `[thermal.expansion]` for a film whose journal and bore are the solids
    /// `journal` and `bore` of the table (`None`: the table does not give that solid's
    /// coefficient: no law).
    pub fn of(
        e: Option<&ExpansionConfig>,
        radius: f64,
        clearance: f64,
        journal: impl Fn(&ExpansionConfig) -> Option<f64>,
        bore: impl Fn(&ExpansionConfig) -> Option<f64>,
    ) -> Option<Self> {
        let e = e?;
        match (journal(e), bore(e)) {
            (None, None) => None,
            (a, b) => Some(Self::new(
                radius,
                clearance,
                a.unwrap_or(0.0),
                b.unwrap_or(0.0),
                e.reference_temperature,
            )),
        }
    }

    /// The clearance change (m) with the bore at `t_bore` and the journal at `t_journal`
    /// (K): `α_H R_H (T_H − T_ref) − α_S R_S (T_S − T_ref)`.
    pub fn change(&self, t_bore: f64, t_journal: f64) -> f64 {
        self.law.clearance_at(t_bore, t_journal, self.bore_radius) - self.clearance
    }
}

/// A wall of a film: a fixed temperature (K), or adiabatic (`None`).
pub type WallTemperature = Option<f64>;

/// One film's thermal solution.
#[derive(Clone, Copy, Debug)]
pub struct FilmThermal {
    /// The oil's path and the balance's terms.
    pub balance: FilmBalance<f64>,
    /// Journal (shaft, runner) temperature, K.
    pub journal: f64,
    /// Bore (housing, ring, pads) temperature, K.
    pub bore: f64,
}

/// One film alone between its journal and bore (fixed temperatures or adiabatic).
pub fn film_alone(
    model: &LumpedFilm<f64>,
    flows: &FilmFlows<f64>,
    journal: WallTemperature,
    bore: WallTemperature,
    what: &str,
) -> Result<FilmThermal, SimError> {
    let (t, path) = model
        .film_temperature(flows, journal, bore)
        .map_err(|e| thermal_error(what, e))?;
    let gw = model.wall_conductance(flows);
    let walls: Vec<(f64, f64)> = [journal, bore]
        .into_iter()
        .flatten()
        .map(|tw| (tw, gw))
        .collect();
    Ok(FilmThermal {
        balance: model.balance(flows, &path, t, &walls),
        journal: journal.unwrap_or(t),
        bore: bore.unwrap_or(t),
    })
}

/// A floating ring's thermal solution: both films and the ring.
#[derive(Clone, Copy, Debug)]
pub struct RingThermal {
    /// Inner film (journal: the shaft; bore: the ring).
    pub inner: FilmThermal,
    /// Outer film (journal: the ring; bore: the housing).
    pub outer: FilmThermal,
    /// Ring temperature, K.
    pub ring: f64,
}

/// The network of a floating ring: the inner film between the shaft (`shaft`: fixed or
/// adiabatic) and the ring, the outer film between the ring and the housing (`housing`),
/// the ring taking heat only through its films.
pub fn ring_network(
    model: &LumpedFilm<f64>,
    inner: &FilmFlows<f64>,
    outer: &FilmFlows<f64>,
    shaft: WallTemperature,
    housing: WallTemperature,
    what: &str,
) -> Result<RingThermal, SimError> {
    let path = |f: &FilmFlows<f64>, side: &str| -> Result<OilPath<f64>, SimError> {
        model
            .oil_path(f)
            .map_err(|e| thermal_error(&format!("{what} {side} film"), e))
    };
    let (pi, po) = (path(inner, "inner")?, path(outer, "outer")?);
    let (gi, go) = (model.wall_conductance(inner), model.wall_conductance(outer));
    // Nodes: 0 the inner film, 1 the ring, 2 the outer film.
    let mut net = ThermalNetwork::<f64, 3>::new();
    let ts = model.supply_temperature;
    net.to_fixed(0, ts, pi.conductance);
    net.to_fixed(2, ts, po.conductance);
    if let Some(t) = shaft {
        net.to_fixed(0, t, gi);
    }
    if let Some(t) = housing {
        net.to_fixed(2, t, go);
    }
    net.link(0, 1, gi);
    net.link(1, 2, go);
    net.source(0, inner.dissipation);
    net.source(2, outer.dissipation);
    let [ti, tr, to] = net.solve().map_err(|e| thermal_error(what, e))?;
    let mut wi = vec![(tr, gi)];
    wi.extend(shaft.map(|t| (t, gi)));
    let mut wo = vec![(tr, go)];
    wo.extend(housing.map(|t| (t, go)));
    Ok(RingThermal {
        inner: FilmThermal {
            balance: model.balance(inner, &pi, ti, &wi),
            journal: shaft.unwrap_or(ti),
            bore: tr,
        },
        outer: FilmThermal {
            balance: model.balance(outer, &po, to, &wo),
            journal: tr,
            bore: housing.unwrap_or(to),
        },
        ring: tr,
    })
}

/// The thermal figures of one film in `whirl bearing` / `whirl thrust` JSON, SI.
#[derive(Clone, Copy, Debug, Default, Serialize)]
#[allow(non_snake_case)]
pub struct ThermalReport {
    /// Hottest oil temperature of the model, K (the lumped model: the hotter of its inlet
    /// and outlet; the inlet where a cold wall cools the oil).
    pub max_temperature_K: f64,
    /// The film's temperature (viscosity, gas solubility), K: the mean of inlet and outlet.
    pub mean_temperature_K: f64,
    /// Mixed inlet temperature of the oil entering the film, K.
    pub inlet_temperature_K: f64,
    /// Outlet temperature of the oil leaving the film, K.
    pub outlet_temperature_K: f64,
    /// Journal (shaft, runner) temperature, K.
    pub journal_temperature_K: f64,
    /// Bore (housing, ring, pads) temperature, K.
    pub bore_temperature_K: f64,
    /// Heat carried away by the oil, W.
    pub heat_to_oil_W: f64,
    /// Heat conducted into journal and bore, W.
    pub heat_to_solids_W: f64,
    /// |heat to oil + heat to solids − dissipation| / dissipation.
    pub energy_balance_rel_error: f64,
    /// Viscous dissipation, W (shear and pressure-flow work).
    pub dissipation_W: f64,
    /// Mean clearance at the solids' temperatures, m (as built without
    /// `[thermal.expansion]`).
    pub hot_clearance_m: f64,
}

impl ThermalReport {
    /// The report of a film's thermal solution and its hot mean clearance (m).
    pub fn of(t: &FilmThermal, hot_clearance: f64) -> Self {
        let b = &t.balance;
        let temps = &b.temperatures;
        Self {
            max_temperature_K: temps.outlet.max(temps.inlet).max(temps.film),
            mean_temperature_K: temps.film,
            inlet_temperature_K: temps.inlet,
            outlet_temperature_K: temps.outlet,
            journal_temperature_K: t.journal,
            bore_temperature_K: t.bore,
            heat_to_oil_W: b.heat_to_oil,
            heat_to_solids_W: b.heat_to_solids,
            energy_balance_rel_error: b.energy_balance_rel_error,
            dissipation_W: b.dissipation,
            hot_clearance_m: hot_clearance,
        }
    }

    /// An isothermal film at `temperature` (K): every temperature that, the solids too, the
    /// heat terms zero, its dissipation `dissipation` (W).
    pub fn isothermal(temperature: f64, dissipation: f64, clearance: f64) -> Self {
        Self {
            max_temperature_K: temperature,
            mean_temperature_K: temperature,
            inlet_temperature_K: temperature,
            outlet_temperature_K: temperature,
            journal_temperature_K: temperature,
            bore_temperature_K: temperature,
            dissipation_W: dissipation,
            hot_clearance_m: clearance,
            ..Self::default()
        }
    }
}

#[cfg(test)]
mod picard_tests {
    use super::*;

    /// Runs the controlled substitution `t ← t + w (f(t) − t)` from `t0`: the iterate and the
    /// iterations it took, `None` if it did not converge in [`FIXED_POINT_ITERATIONS`].
    fn iterate(f: impl Fn(f64) -> f64, t0: f64) -> Option<(f64, usize, f64)> {
        let mut p = Picard::default();
        let mut t = t0;
        for k in 1..=FIXED_POINT_ITERATIONS {
            let next = f(t);
            if p.converged((next - t).abs(), 0.0, 1.0) {
                return Some((next, k, p.relaxation()));
            }
            t += p.relaxation() * (next - t);
        }
        None
    }

    /// A smooth map whose slope of −1.5 makes plain substitution diverge (hotter oil
    /// dissipates less): the relaxed substitution converges to its fixed point to the
    /// tolerance without the relaxation ever halving.
    #[test]
    fn a_smooth_balance_converges_to_its_fixed_point_at_the_first_relaxation() {
        let f = |t: f64| 400.0 - 1.5 * (t - 400.0);
        let (t, _, w) = iterate(f, 363.15).unwrap();
        assert!((t - 400.0).abs() < FIXED_POINT_TOL, "{t}");
        assert_eq!(w, FIXED_POINT_RELAXATION);
    }

    /// A map whose two branches each point across a jump at 400 K (a film node switching its
    /// row type there: below, the map is 0.05 K above the line through 400 K, above it
    /// 0.05 K below) has no fixed point: the relaxed substitution cycles across the jump at
    /// the first relaxation; the controller halves it until the iterate stops within the
    /// jump's size of 400 K.
    #[test]
    fn a_balance_with_a_jump_ends_at_the_jump() {
        const HALF_JUMP: f64 = 0.05;
        let map = |half: f64| {
            move |t: f64| 400.0 - 0.3 * (t - 400.0) + if t < 400.0 { half } else { -half }
        };
        let (t, k, w) = iterate(map(HALF_JUMP), 363.15).unwrap();
        println!("ended at {t} K after {k} iterations, relaxation {w}");
        assert!((t - 400.0).abs() < 2.0 * HALF_JUMP, "{t}");
        assert!(w < FIXED_POINT_RELAXATION, "{w}");
        // A jump beyond the residual allowed is not hidden.
        assert!(iterate(map(FIXED_POINT_JUMP_TOL), 363.15).is_none());
    }
}
