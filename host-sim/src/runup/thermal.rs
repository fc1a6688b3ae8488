//! The run-up's thermal state (`[thermal] model = "lumped"`): each film's temperature (its
//! viscosity and gas solubility) and hot clearance, and each floating ring's temperature,
//! updated quasi-statically every thermal step (`thermal.step`, the seed's 5 ms) from the
//! films' mean dissipation and flows over the step ([`crate::thermal`]).
//!
//! # Update
//!
//! The integrator's steps end on the updates. At an update each journal film (between the
//! shaft and the housing), each ring (its two films and the ring) and each thrust face
//! without a temperature table (between the runner and the pads) gets the steady
//! temperatures of its lumped balance with the step's time-mean flows and dissipation, the
//! shaft and housing at their tables' temperatures at the current speed (adiabatic without
//! a table). The dissipation follows the new viscosity within the update, `Φ(T) = Φ̄
//! η(T)/η(T̄)` (at fixed kinematics a film's forces and dissipation scale with η, its flows
//! not): the update is the steady balance at the current motion, not an explicit step of it,
//! which would oscillate once `β ΔT` exceeds 1 (`β = −d ln η/dT`). The films then take the
//! new temperatures and clearance changes (carrying their lubricant fractions across). The
//! state's acceleration is kept: the forces move by one update's change of viscosity and
//! clearance (a few tenths of a per cent), which the next step's Newton iteration absorbs;
//! re-deriving it from quasi-static film solves would drop the films' lubricant storage from
//! it, a larger change in a cavitated film.
//!
//! At the start the thermal state is iterated with the static equilibrium to its fixed
//! point.

use super::Model;
use super::state::{Films, State};
use crate::SimError;
use crate::config::{RunUpCase, ThermalModel};
use crate::film::FilmBearing;
use crate::thermal::{ClearanceLaw, film_alone, ring_network};
use crate::units::rpm;
use whirl_kernel::{FilmFlows, LumpedFilm, Viscosity};

/// Iterations of an update's balance with its viscosity-scaled dissipation.
const UPDATE_ITERATIONS: usize = 200;
/// An update's balance converged when no temperature moves by more than this, K.
const UPDATE_TOL: f64 = 1e-6;
/// Relaxation of an update's inner iteration (as the statics', [`crate::thermal`]).
const UPDATE_RELAXATION: f64 = 0.5;
/// Fixed-point sweeps of the start's thermal state with the static equilibrium.
const START_SWEEPS: usize = 30;
/// The start's thermal state converged when no temperature moves by more than this, K.
const START_TOL: f64 = 1e-3;

/// One film's thermal model.
#[derive(Clone, Debug)]
struct FilmModel {
    site: usize,
    model: LumpedFilm<f64>,
    viscosity: Viscosity<f64>,
    law: Option<ClearanceLaw>,
}

/// What shares one balance.
#[derive(Clone, Debug)]
enum Group {
    /// A film between the shaft (journal) and the housing (bore).
    Alone(FilmModel),
    /// A floating ring: its inner film (shaft, ring), the ring, its outer film (ring,
    /// housing).
    Ring(FilmModel, FilmModel),
}

/// The immutable thermal model of a run-up.
#[derive(Clone, Debug)]
pub(crate) struct RunUpThermal {
    /// Thermal step, s.
    pub(crate) step: f64,
    shaft: Vec<[f64; 2]>,
    housing: Vec<[f64; 2]>,
    groups: Vec<Group>,
}

/// The run's thermal working data (in [`Films`]).
#[derive(Clone, Debug, Default)]
pub(crate) struct ThermalRun {
    /// Time of the next update, s.
    pub(crate) next: f64,
    /// Time integral of each film's flows since the last update.
    acc: Vec<FilmFlows<f64>>,
    /// The interval they cover, s.
    acc_t: f64,
    /// Each film's solids (journal, bore) temperatures at the last update, K.
    pub(crate) solids: Vec<[f64; 2]>,
    /// Updates so far.
    pub(crate) updates: u64,
    /// The largest relative energy-balance error of any film's update so far.
    pub(crate) worst_balance: f64,
    /// Wall time spent in the updates (averaging, balances, applying them to the films), s.
    pub(crate) seconds: f64,
}

/// A `(speed, value)` table's value at `rpm`: linear between points, constant beyond;
/// `None` for an empty table.
fn table_at(table: &[[f64; 2]], x: f64) -> Option<f64> {
    let (first, last) = (table.first()?, table.last()?);
    if x <= first[0] {
        return Some(first[1]);
    }
    if x >= last[0] {
        return Some(last[1]);
    }
    table.windows(2).find(|w| x <= w[1][0]).map(|w| {
        let u = (x - w[0][0]) / (w[1][0] - w[0][0]);
        w[0][1] + u * (w[1][1] - w[0][1])
    })
}

impl RunUpThermal {
    /// The thermal model of `case` (None when isothermal). Sites in the model's order: the
    /// `[[film]]` tables (a ring's inner and outer film), then the `[[thrust]]` faces.
    pub(crate) fn new(case: &RunUpCase) -> Option<Self> {
        let th = &case.thermal;
        if th.model == ThermalModel::Isothermal {
            return None;
        }
        let e = th.expansion.as_ref();
        let film_model = |site: usize, fluid: &crate::config::FluidConfig, law| FilmModel {
            site,
            model: crate::thermal::lumped(
                fluid,
                th.supply_temperature.unwrap_or(fluid.temperature),
                th.carry_over,
                None,
            ),
            viscosity: fluid.kernel().viscosity,
            law,
        };
        let mut groups = Vec::new();
        let mut site = 0;
        for f in &case.film {
            let g = &f.geometry;
            match &f.ring {
                None => {
                    let law = ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.bore);
                    groups.push(Group::Alone(film_model(site, &f.fluid, law)));
                    site += 1;
                }
                Some(r) => {
                    let inner =
                        ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.ring);
                    let o = &r.outer;
                    let outer = ClearanceLaw::of(e, o.radius, o.clearance, |e| e.ring, |e| e.bore);
                    groups.push(Group::Ring(
                        film_model(site, &f.fluid, inner),
                        film_model(site + 1, &f.fluid, outer),
                    ));
                    site += 2;
                }
            }
        }
        for t in &case.thrust {
            // A face with a temperature table keeps it (the seed's way for its thrust films).
            if t.temperature_table.is_empty() {
                groups.push(Group::Alone(film_model(site, &t.fluid, None)));
            }
            site += 1;
        }
        Some(Self {
            step: th.step,
            shaft: th.shaft_temperature.clone(),
            housing: th.housing_temperature.clone(),
            groups,
        })
    }

    /// A fresh working state for `n` films, the first update at `t0 + step`.
    pub(crate) fn start(&self, n: usize, t0: f64) -> ThermalRun {
        ThermalRun {
            next: t0 + self.step,
            acc: vec![FilmFlows::default(); n],
            acc_t: 0.0,
            solids: vec![[0.0; 2]; n],
            updates: 0,
            worst_balance: 0.0,
            seconds: 0.0,
        }
    }

    /// The steady temperatures and clearance changes of every group at shaft speed `omega`
    /// (rad/s) from the films' flows `flows` (their time means), the films at their current
    /// temperatures; applied to the films. Returns the largest temperature change, K.
    fn update(
        &self,
        films: &mut [Box<dyn FilmBearing>],
        flows: &[FilmFlows<f64>],
        solids: &mut [[f64; 2]],
        worst: &mut f64,
        omega: f64,
    ) -> Result<f64, SimError> {
        let speed = rpm(omega.abs());
        let shaft = table_at(&self.shaft, speed);
        let housing = table_at(&self.housing, speed);
        let scaled = |f: &FilmModel, t: f64, t0: f64| {
            let mut q = flows[f.site];
            q.dissipation *= f.viscosity.at(t) / f.viscosity.at(t0);
            q
        };
        let mut moved: f64 = 0.0;
        for g in &self.groups {
            match g {
                Group::Alone(f) => {
                    let film = &mut films[f.site];
                    let t0 = film.temperature();
                    let name = format!("film {}", f.site);
                    let mut t = t0;
                    let mut sol = film_alone(&f.model, &scaled(f, t, t0), shaft, housing, &name)?;
                    for _ in 0..UPDATE_ITERATIONS {
                        let next = sol.balance.temperatures.film;
                        if (next - t).abs() < UPDATE_TOL {
                            break;
                        }
                        t += UPDATE_RELAXATION * (next - t);
                        sol = film_alone(&f.model, &scaled(f, t, t0), shaft, housing, &name)?;
                    }
                    let t = sol.balance.temperatures.film;
                    *worst = worst.max(sol.balance.energy_balance_rel_error);
                    moved = moved.max((t - t0).abs());
                    film.set_temperature(t);
                    if let Some(law) = f.law {
                        film.set_clearance_change(law.change(sol.bore, sol.journal))?;
                    }
                    solids[f.site] = [sol.journal, sol.bore];
                }
                Group::Ring(fi, fo) => {
                    let (ti0, to0) = (films[fi.site].temperature(), films[fo.site].temperature());
                    let (mut ti, mut to) = (ti0, to0);
                    let name = format!("ring of films {} and {}", fi.site, fo.site);
                    let solve = |ti: f64, to: f64| {
                        ring_network(
                            &fi.model,
                            &scaled(fi, ti, ti0),
                            &scaled(fo, to, to0),
                            shaft,
                            housing,
                            &name,
                        )
                    };
                    let mut sol = solve(ti, to)?;
                    for _ in 0..UPDATE_ITERATIONS {
                        let (ni, no) = (
                            sol.inner.balance.temperatures.film,
                            sol.outer.balance.temperatures.film,
                        );
                        if (ni - ti).abs().max((no - to).abs()) < UPDATE_TOL {
                            break;
                        }
                        ti += UPDATE_RELAXATION * (ni - ti);
                        to += UPDATE_RELAXATION * (no - to);
                        sol = solve(ti, to)?;
                    }
                    let (ti, to) = (
                        sol.inner.balance.temperatures.film,
                        sol.outer.balance.temperatures.film,
                    );
                    moved = moved.max((ti - ti0).abs()).max((to - to0).abs());
                    *worst = worst
                        .max(sol.inner.balance.energy_balance_rel_error)
                        .max(sol.outer.balance.energy_balance_rel_error);
                    films[fi.site].set_temperature(ti);
                    films[fo.site].set_temperature(to);
                    if let Some(law) = fi.law {
                        films[fi.site]
                            .set_clearance_change(law.change(sol.ring, sol.inner.journal))?;
                    }
                    if let Some(law) = fo.law {
                        films[fo.site]
                            .set_clearance_change(law.change(sol.outer.bore, sol.ring))?;
                    }
                    solids[fi.site] = [sol.inner.journal, sol.ring];
                    solids[fo.site] = [sol.ring, sol.outer.bore];
                }
            }
        }
        Ok(moved)
    }
}

impl Model {
    /// The step the integrator may take from `t` without passing the next thermal update.
    pub(crate) fn thermal_limit(&self, films: &Films, t: f64) -> f64 {
        match (&self.thermal, &films.thermal) {
            (Some(_), Some(run)) => (run.next - t).max(1e-12),
            _ => f64::INFINITY,
        }
    }

    /// After an accepted step of size `h` ending at `state.t`: the films' flows enter the
    /// step's mean, and at an update the thermal state moves.
    pub(crate) fn thermal_after_step(
        &self,
        state: &State,
        films: &mut Films,
        h: f64,
    ) -> Result<(), SimError> {
        let (Some(th), Some(run)) = (&self.thermal, &mut films.thermal) else {
            return Ok(());
        };
        let clock = std::time::Instant::now();
        for (a, l) in run.acc.iter_mut().zip(&films.last) {
            *a = a.add_scaled(&l.flows, h);
        }
        run.acc_t += h;
        if state.t < run.next - 1e-9 * th.step {
            run.seconds += clock.elapsed().as_secs_f64();
            return Ok(());
        }
        let w = 1.0 / run.acc_t;
        let mean: Vec<FilmFlows<f64>> = run
            .acc
            .iter()
            .map(|a| FilmFlows::default().add_scaled(a, w))
            .collect();
        let mut solids = std::mem::take(&mut run.solids);
        let mut worst = run.worst_balance;
        let omega = self.speed.speed(state.t);
        let result = th.update(&mut films.films, &mean, &mut solids, &mut worst, omega);
        let Some(run) = films.thermal.as_mut() else {
            return Ok(());
        };
        run.solids = solids;
        run.worst_balance = worst;
        result?;
        run.acc.fill(FilmFlows::default());
        run.acc_t = 0.0;
        run.next = state.t + th.step;
        run.updates += 1;
        run.seconds += clock.elapsed().as_secs_f64();
        Ok(())
    }

    /// The thermal state at the start: iterated with the static equilibrium at the start
    /// speed `omega` (rad/s) to its fixed point.
    pub(crate) fn thermal_start(
        &self,
        state: &mut State,
        films: &mut Films,
        omega: f64,
    ) -> Result<(), SimError> {
        let Some(th) = &self.thermal else {
            return Ok(());
        };
        let mut run = th.start(films.films.len(), state.t);
        for sweep in 0..START_SWEEPS {
            let flows: Vec<FilmFlows<f64>> = films.last.iter().map(|l| l.flows).collect();
            let moved = th.update(
                &mut films.films,
                &flows,
                &mut run.solids,
                &mut run.worst_balance,
                omega,
            )?;
            run.updates += 1;
            self.equilibrium_at(state, films, omega)?;
            self.consistent_acceleration(state, films)?;
            if moved < START_TOL {
                break;
            }
            if sweep + 1 == START_SWEEPS {
                return Err(SimError::Numerics(format!(
                    "the start's thermal state did not settle in {START_SWEEPS} sweeps (last change {moved:.3e} K)"
                )));
            }
        }
        films.thermal = Some(run);
        Ok(())
    }
}
