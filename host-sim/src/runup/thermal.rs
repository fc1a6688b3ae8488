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
//! which would oscillate once `β ΔT` exceeds 1 (`β = −d ln η/dT`). Over the thermal step
//! that follows, each film's temperature and clearance change move linearly from their
//! values at the update to these targets, set after every accepted step (the clearance
//! change carrying the lubricant fractions across): the films' forces change continuously
//! in time. (Set at once at the update, the change of viscosity kicked the rotor every step
//! and seeded its whirl: the onset moved by 1.1 % between 5 and 2.5 ms steps on the
//! reference turbocharger.) The ramp lags the steady state by about one and a half steps.
//!
//! At the start the thermal state is iterated with the static equilibrium to its fixed
//! point.
//!
//! With a 3-D model (`"adiabatic"`, `"3d"`) the journal films, rings and thrust faces
//! without a temperature table are 3-D energy systems ([`super::energy`]) and take node
//! fields, on the same thermal step and ramp.

use super::Model;
use super::energy::{Group3d, GroupRun, NodeField, apply_field};
use super::state::{Films, State};
use crate::SimError;
use crate::config::{RunUpCase, ThermalModel};
use crate::film::{FilmBearing, table_value};
use crate::thermal::energy::FlowField;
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
    Alone(Box<FilmModel>),
    /// A floating ring: its inner film (shaft, ring), the ring, its outer film (ring,
    /// housing).
    Ring(Box<[FilmModel; 2]>),
}

/// The immutable thermal model of a run-up.
#[derive(Clone, Debug)]
pub(crate) struct RunUpThermal {
    /// Thermal step, s.
    pub(crate) step: f64,
    shaft: Vec<[f64; 2]>,
    housing: Vec<[f64; 2]>,
    groups: Vec<Group>,
    /// The 3-D energy systems (journal films and rings of a 3-D model).
    energy: Vec<Group3d>,
    /// Whether each site is in a 3-D system.
    three_d: Vec<bool>,
}

/// The run's thermal working data (in [`Films`]).
#[derive(Clone, Debug, Default)]
pub(crate) struct ThermalRun {
    /// Time of the next update, s.
    pub(crate) next: f64,
    /// Time integral of each film's flows since the last update.
    pub(super) acc: Vec<FilmFlows<f64>>,
    /// Time integral of each film's temperature since the last update, K·s.
    pub(super) acc_temp: Vec<f64>,
    /// The last update's time, s: the films' state moves from `from` to `to` over the thermal
    /// step that follows it.
    pub(super) since: f64,
    /// Each film's `(T, Δc)` (K, m) at the last update.
    pub(super) from: Vec<(f64, f64)>,
    /// Each film's target `(T, Δc)` of the last update (`None`: not set by the state).
    pub(super) to: Vec<Option<(f64, f64)>>,
    /// The interval they cover, s.
    pub(super) acc_t: f64,
    /// Each film's solids (journal, bore) temperatures at the last update, K.
    pub(crate) solids: Vec<[f64; 2]>,
    /// Updates so far.
    pub(crate) updates: u64,
    /// The largest relative energy-balance error of any film's update so far.
    pub(crate) worst_balance: f64,
    /// Wall time spent in the updates (averaging, balances, applying them to the films), s.
    pub(crate) seconds: f64,
    /// Wall time spent in the 3-D systems' solves (part of `seconds`), s.
    pub(crate) energy_seconds: f64,
    /// Each 3-D group's working data.
    pub(super) energy: Vec<GroupRun>,
    /// Time integral of each 3-D film's flow field since the last update.
    pub(super) acc_field: Vec<Option<FlowField>>,
    /// Each 3-D film's node fields at the last update and its targets.
    pub(super) field_from: Vec<Option<NodeField>>,
    pub(super) field_to: Vec<Option<NodeField>>,
}

impl ThermalRun {
    /// The 3-D systems' solves so far: (solves, Krylov iterations, preconditioner
    /// factorisations), summed over the groups.
    pub(crate) fn energy_counts(&self) -> (u64, u64, u64) {
        let solves = if self.energy.is_empty() {
            0
        } else {
            self.updates * self.energy.len() as u64
        };
        self.energy.iter().fold((solves, 0, 0), |(s, i, f), g| {
            (s, i + g.iterations, f + g.factorisations())
        })
    }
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
        let energy = Group3d::of(case);
        for f in &case.film {
            let g = &f.geometry;
            if th.model.is_3d() {
                site += if f.ring.is_some() { 2 } else { 1 };
                continue;
            }
            match &f.ring {
                None => {
                    let law = ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.bore);
                    groups.push(Group::Alone(Box::new(film_model(site, &f.fluid, law))));
                    site += 1;
                }
                Some(r) => {
                    let inner =
                        ClearanceLaw::of(e, g.radius, g.clearance, |e| e.journal, |e| e.ring);
                    let o = &r.outer;
                    let outer = ClearanceLaw::of(e, o.radius, o.clearance, |e| e.ring, |e| e.bore);
                    groups.push(Group::Ring(Box::new([
                        film_model(site, &f.fluid, inner),
                        film_model(site + 1, &f.fluid, outer),
                    ])));
                    site += 2;
                }
            }
        }
        for t in &case.thrust {
            // A face with a temperature table keeps it (the seed's way for its thrust films);
            // with a 3-D model the others are 3-D groups.
            if t.temperature_table.is_empty() && !th.model.is_3d() {
                groups.push(Group::Alone(Box::new(film_model(site, &t.fluid, None))));
            }
            site += 1;
        }
        let mut three_d = vec![false; site];
        for s in energy.iter().flat_map(Group3d::sites) {
            three_d[s] = true;
        }
        Some(Self {
            step: th.step,
            shaft: th.shaft_temperature.clone(),
            housing: th.housing_temperature.clone(),
            groups,
            energy,
            three_d,
        })
    }

    /// A fresh working state for `n` films, the first update at `t0 + step`.
    pub(crate) fn start(&self, n: usize, t0: f64) -> ThermalRun {
        ThermalRun {
            next: t0 + self.step,
            acc: vec![FilmFlows::default(); n],
            acc_temp: vec![0.0; n],
            since: t0,
            from: Vec::new(),
            to: vec![None; n],
            acc_t: 0.0,
            solids: vec![[0.0; 2]; n],
            updates: 0,
            worst_balance: 0.0,
            seconds: 0.0,
            energy_seconds: 0.0,
            energy: vec![GroupRun::default(); self.energy.len()],
            acc_field: vec![None; n],
            field_from: vec![None; n],
            field_to: vec![None; n],
        }
    }

    /// Solves every 3-D system for the flow fields `fields` (by site) at shaft speed
    /// `omega` (rad/s): its films' targets into `run`.
    fn update_3d(
        &self,
        run: &mut ThermalRun,
        fields: &[Option<FlowField>],
        omega: f64,
    ) -> Result<(), SimError> {
        let clock = std::time::Instant::now();
        let speed = rpm(omega.abs());
        let shaft = table_value(&self.shaft, speed);
        let housing = table_value(&self.housing, speed);
        for (g, r) in self.energy.iter().zip(run.energy.iter_mut()) {
            let (targets, err) = g.update(r, fields, shaft, housing)?;
            run.worst_balance = run.worst_balance.max(err);
            for t in targets {
                run.to[t.site] = Some((t.temperature, t.clearance));
                run.solids[t.site] = t.solids;
                run.field_to[t.site] = Some(t.field);
            }
        }
        run.energy_seconds += clock.elapsed().as_secs_f64();
        Ok(())
    }

    /// The steady temperatures and clearance changes of every group at shaft speed `omega`
    /// (rad/s) from the films' flows `flows` (their time means over the interval, when the
    /// films ran at the mean temperatures `ran_at`, K): into `targets` (per film, `(T, Δc)`,
    /// K and m; `None` for a film the thermal state does not set) and `solids`.
    fn update(
        &self,
        flows: &[FilmFlows<f64>],
        ran_at: &[f64],
        targets: &mut [Option<(f64, f64)>],
        solids: &mut [[f64; 2]],
        worst: &mut f64,
        omega: f64,
    ) -> Result<(), SimError> {
        let speed = rpm(omega.abs());
        let shaft = table_value(&self.shaft, speed);
        let housing = table_value(&self.housing, speed);
        let scaled = |f: &FilmModel, t: f64| {
            let mut q = flows[f.site];
            q.dissipation *= f.viscosity.at(t) / f.viscosity.at(ran_at[f.site]);
            q
        };
        for g in &self.groups {
            match g {
                Group::Alone(f) => {
                    let name = format!("film {}", f.site);
                    let mut t = ran_at[f.site];
                    let mut sol = film_alone(&f.model, &scaled(f, t), shaft, housing, &name)?;
                    for _ in 0..UPDATE_ITERATIONS {
                        let next = sol.balance.temperatures.film;
                        if (next - t).abs() < UPDATE_TOL {
                            break;
                        }
                        t += UPDATE_RELAXATION * (next - t);
                        sol = film_alone(&f.model, &scaled(f, t), shaft, housing, &name)?;
                    }
                    *worst = worst.max(sol.balance.energy_balance_rel_error);
                    let dc = f.law.map_or(0.0, |l| l.change(sol.bore, sol.journal));
                    targets[f.site] = Some((sol.balance.temperatures.film, dc));
                    solids[f.site] = [sol.journal, sol.bore];
                }
                Group::Ring(pair) => {
                    let [fi, fo] = &**pair;
                    let (mut ti, mut to) = (ran_at[fi.site], ran_at[fo.site]);
                    let name = format!("ring of films {} and {}", fi.site, fo.site);
                    let solve = |ti: f64, to: f64| {
                        ring_network(
                            &fi.model,
                            &scaled(fi, ti),
                            &scaled(fo, to),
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
                    *worst = worst
                        .max(sol.inner.balance.energy_balance_rel_error)
                        .max(sol.outer.balance.energy_balance_rel_error);
                    let dci = fi
                        .law
                        .map_or(0.0, |l| l.change(sol.ring, sol.inner.journal));
                    let dco = fo.law.map_or(0.0, |l| l.change(sol.outer.bore, sol.ring));
                    targets[fi.site] = Some((sol.inner.balance.temperatures.film, dci));
                    targets[fo.site] = Some((sol.outer.balance.temperatures.film, dco));
                    solids[fi.site] = [sol.inner.journal, sol.ring];
                    solids[fo.site] = [sol.ring, sol.outer.bore];
                }
            }
        }
        Ok(())
    }
}

/// Sets each film with a target to `(T, Δc)` interpolated between `from` and `to` at the
/// share `u` in [0, 1], and a film with target node fields to theirs (from `field_from`, or
/// in full without); returns the largest temperature change made, K.
fn apply(
    films: &mut [Box<dyn FilmBearing>],
    from: &[(f64, f64)],
    to: &[Option<(f64, f64)>],
    field_from: &[Option<NodeField>],
    field_to: &[Option<NodeField>],
    u: f64,
) -> Result<f64, SimError> {
    let mut moved: f64 = 0.0;
    for (i, ((film, &(t0, c0)), target)) in films.iter_mut().zip(from).zip(to).enumerate() {
        if let Some((t1, c1)) = *target {
            let (t, c) = (t0 + u * (t1 - t0), c0 + u * (c1 - c0));
            moved = moved.max((t - film.temperature()).abs());
            film.set_temperature(t);
            if let Some(f) = &field_to[i] {
                apply_field(film.as_mut(), field_from[i].as_ref(), f, u)?;
            }
            if c != film.clearance_change() {
                film.set_clearance_change(c)?;
            }
        }
    }
    Ok(moved)
}

impl Model {
    /// The step the integrator may take from `t` without passing the next thermal update.
    pub(crate) fn thermal_limit(&self, films: &Films, t: f64) -> f64 {
        match (&self.thermal, &films.thermal) {
            (Some(_), Some(run)) => (run.next - t).max(1e-12),
            _ => f64::INFINITY,
        }
    }

    /// After an accepted step of size `h` ending at `state.t`: the films' flows and
    /// temperatures enter the interval's means, the films move on along their ramp towards
    /// the last update's targets, and at an update the targets move.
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
        for ((a, at), (l, f)) in run
            .acc
            .iter_mut()
            .zip(run.acc_temp.iter_mut())
            .zip(films.last.iter().zip(&films.films))
        {
            *a = a.add_scaled(&l.flows, h);
            *at += h * f.temperature();
        }
        for (i, film) in films.films.iter_mut().enumerate() {
            if th.three_d[i] {
                let f = film.flow_field()?;
                let acc = run.acc_field[i].get_or_insert_with(|| f.zeroed());
                acc.add_scaled(&f, h)?;
            }
        }
        run.acc_t += h;
        let u = ((state.t - run.since) / th.step).clamp(0.0, 1.0);
        let moved = apply(
            &mut films.films,
            &run.from,
            &run.to,
            &run.field_from,
            &run.field_to,
            u,
        );
        if moved.is_err() || state.t < run.next - 1e-9 * th.step {
            run.seconds += clock.elapsed().as_secs_f64();
            return moved.map(|_| ());
        }
        let w = 1.0 / run.acc_t;
        let mean: Vec<FilmFlows<f64>> = run
            .acc
            .iter()
            .map(|a| FilmFlows::default().add_scaled(a, w))
            .collect();
        let ran_at: Vec<f64> = run.acc_temp.iter().map(|t| t * w).collect();
        let omega = self.speed.speed(state.t);
        th.update(
            &mean,
            &ran_at,
            &mut run.to,
            &mut run.solids,
            &mut run.worst_balance,
            omega,
        )?;
        let fields: Vec<Option<FlowField>> = run
            .acc_field
            .iter_mut()
            .map(|a| {
                a.take().map(|mut f| {
                    f.scale(w);
                    f
                })
            })
            .collect();
        // The films are at the last targets' fields now (the ramp's end).
        run.field_from.clone_from(&run.field_to);
        th.update_3d(run, &fields, omega)?;
        run.from = films
            .films
            .iter()
            .map(|f| (f.temperature(), f.clearance_change()))
            .collect();
        run.acc.fill(FilmFlows::default());
        run.acc_temp.fill(0.0);
        run.acc_t = 0.0;
        run.since = state.t;
        run.next = state.t + th.step;
        run.updates += 1;
        run.seconds += clock.elapsed().as_secs_f64();
        Ok(())
    }

    /// The thermal state at the start: iterated with the static equilibrium at the start
    /// speed `omega` (rad/s) to its fixed point, the films set to it.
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
            let ran_at: Vec<f64> = films.films.iter().map(|f| f.temperature()).collect();
            th.update(
                &flows,
                &ran_at,
                &mut run.to,
                &mut run.solids,
                &mut run.worst_balance,
                omega,
            )?;
            let mut fields = vec![None; films.films.len()];
            for (i, film) in films.films.iter_mut().enumerate() {
                if th.three_d[i] {
                    fields[i] = Some(film.flow_field()?);
                }
            }
            th.update_3d(&mut run, &fields, omega)?;
            run.updates += 1;
            let from: Vec<(f64, f64)> = films
                .films
                .iter()
                .map(|f| (f.temperature(), f.clearance_change()))
                .collect();
            let none = vec![None; films.films.len()];
            let mut moved = apply(&mut films.films, &from, &run.to, &none, &run.field_to, 1.0)?;
            for g in &mut run.energy {
                moved = moved.max(g.change());
                g.settle();
            }
            // An outer clearance that shrank may leave a ring resting on its housing outside it:
            // its offset (and the journal's with it, the inner film's pose kept) scaled to the
            // new clearance before the equilibrium.
            for ring in &self.rings {
                let os = ring.outer_site;
                let base = self.sites[os].clearance;
                let (old, new) = (base + from[os].1, base + films.films[os].clearance_change());
                if new < old {
                    for (k, &d) in ring.dofs.iter().enumerate() {
                        let delta = state.z[d] * (new / old - 1.0);
                        state.z[d] += delta;
                        let (shaft, _) = self.sites[ring.inner_site].terms[k][0];
                        state.z[shaft] += delta;
                    }
                }
            }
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
        // The first interval holds the start's state.
        run.from = films
            .films
            .iter()
            .map(|f| (f.temperature(), f.clearance_change()))
            .collect();
        run.field_from.clone_from(&run.field_to);
        films.thermal = Some(run);
        Ok(())
    }
}
