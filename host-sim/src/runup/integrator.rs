//! The time integrator: TR-BDF2 or the trapezoidal rule with adaptive steps, advancing a [`State`] and
//! its [`Films`] on a [`Model`] (see the module doc of [`crate::runup`] for the method).

use super::Model;
use super::state::{Films, SolveCounts, SolveKind, State};
use super::statics::matvec;
use crate::SimError;
use crate::config::IntegrationMethod;
use crate::rotor::faer::Mat;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::units::rpm;
use whirl_kernel::{TR_BDF2_ERROR_CONSTANT, TR_BDF2_GAMMA};

/// The step's Newton iteration stops when its last displacement correction on the film nodes
/// is below this fraction of the absolute error tolerance `atol·c`: the iteration error is
/// then two orders below the local truncation error the step is accepted with.
const NEWTON_FRACTION: f64 = 1e-2;
/// Corrector iterations of one step before it is rejected.
const NEWTON_ITERATIONS: usize = 8;
/// A correction larger than this fraction of the previous one makes the next iteration
/// re-linearise the films at the iterate (modified Newton → Newton).
const NEWTON_SLOW_CONTRACTION: f64 = 0.2;
/// The films' linearisation (`K_f`, `C_f`: their sensitivity solves, half the cost of a
/// step at the seed preset) is kept for the next accepted step, and made afresh for the
/// step after: a step iterates with a linearisation at most this many accepted steps old
/// (and a correction that contracts slowly re-linearises at once, as always). Measured on
/// the reference turbocharger (docs/performance.md): every second step saves 15 % of the
/// seed preset's step cost and 7 % of the quick preset's; older linearisations (8 steps)
/// cost more Newton iterations and re-linearisations than they save in the whip.
const JACOBIAN_MAX_AGE: u32 = 2;

/// Smallest step, s: below it the run stops with [`SimError::StepTooSmall`].
const MIN_STEP: f64 = 1e-10;

/// A stage's motion `(z₁, ż₁)` from its end acceleration `z̈₁`: `motion(a1, z1, v1)`.
type StageMotion<'a> = dyn Fn(&[f64], &mut [f64], &mut [f64]) + 'a;

/// The linear part of the equations of motion at one time: `C_b + Ω G` and
/// `K + K_b + Ω̇ K_a`.
struct LinearPart {
    damping: Mat<f64>,
    stiffness: Mat<f64>,
}

impl LinearPart {
    fn at(model: &Model, omega: f64, alpha: f64) -> Result<Self, SimError> {
        let (k_lin, c_lin) = model.linear_bearings(omega)?;
        Ok(Self {
            damping: &c_lin + &model.g_all * omega,
            stiffness: &model.k_all + &k_lin + &model.ka_all * alpha,
        })
    }
}

/// The converged end of a trapezoidal stage: its state, its predictor, the forces at its
/// last iterate and the iteration it ran with.
struct StageEnd {
    z: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    zp: Vec<f64>,
    f: Vec<f64>,
    it: Iteration,
}

/// The films' linearisation and the LU of the iteration matrix
/// `M + c_v (D + C_f) + c_z (K + K_f)` a corrector iterates with.
struct Iteration {
    kf: Mat<f64>,
    cf: Mat<f64>,
    lu: crate::rotor::faer::linalg::solvers::PartialPivLu<f64>,
    /// `∂ż/∂z̈` and `∂z/∂z̈` of the stage.
    cv: f64,
    cz: f64,
    /// Accepted steps since the films were linearised for `kf`, `cf` (0: in this step).
    age: u32,
}

impl Iteration {
    fn new(
        stats: &mut RunStats,
        model: &Model,
        lin: &LinearPart,
        kf: Mat<f64>,
        cf: Mat<f64>,
        cv: f64,
        cz: f64,
    ) -> Self {
        let lu = Self::factor(stats, model, lin, &kf, &cf, cv, cz);
        Self {
            kf,
            cf,
            lu,
            cv,
            cz,
            age: 0,
        }
    }
    /// The LU of the iteration matrix (counted and timed in `stats`).
    fn factor(
        stats: &mut RunStats,
        model: &Model,
        lin: &LinearPart,
        kf: &Mat<f64>,
        cf: &Mat<f64>,
        cv: f64,
        cz: f64,
    ) -> crate::rotor::faer::linalg::solvers::PartialPivLu<f64> {
        let start = std::time::Instant::now();
        let lu =
            (&model.m_all + (&lin.damping + cf) * cv + (&lin.stiffness + kf) * cz).partial_piv_lu();
        stats.factorisations += 1;
        stats.factor_seconds += start.elapsed().as_secs_f64();
        lu
    }
}

/// Counters of a run.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct RunStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Film solves (each a kernel Newton solve).
    pub film_solves: u64,
    /// The film solves by what they were for (index: [`SolveKind`]'s value): solves, kernel
    /// iterations and wall time.
    pub film_solves_by_kind: [SolveCounts; SolveKind::COUNT],
    /// The film solves by film (site order), `wall_s` their CPU time.
    pub film_solves_by_film: Vec<SolveCounts>,
    /// LU factorisations of the step's iteration matrix (`M + c_v (…) + c_z (…)`).
    pub factorisations: u64,
    /// Wall time of those factorisations (the matrix's assembly included), s.
    pub factor_seconds: f64,
    /// Film solves that converged with an edge node's free-draining condition unsettled
    /// (frozen against cycling while it disagreed with the field): a sign of a film whose
    /// edge sits on the switch.
    pub unsettled_edge_solves: u64,
    /// Newton iterations of the step equations.
    pub newton_iterations: u64,
    /// Re-linearisations of the films inside a step's Newton iteration.
    pub jacobian_refreshes: u64,
    /// Step attempts (accepted or rejected) whose local error was set by the films' lubricant
    /// history (storage) rather than by the motion (`integration.storage_error_control`).
    pub storage_limited: u64,
    /// Step attempts that passed the motion's error test with a film's storage error above
    /// its tolerance (counted whether or not that error controls the step).
    pub storage_over_tolerance: u64,
    /// Updates of the thermal state (any `[thermal] model` but `"isothermal"`; the start's
    /// sweeps included).
    pub thermal_updates: u64,
    /// The largest relative energy-balance error of any film in any thermal update
    /// (heat to oil + heat to solids against the dissipation).
    pub thermal_balance_error: f64,
    /// Wall time spent in the thermal state's bookkeeping and updates, s.
    pub thermal_seconds: f64,
    /// Of it, the 3-D energy systems' solves (`"adiabatic"`, `"3d"`), s.
    pub thermal_energy_seconds: f64,
    /// The 3-D energy systems' solves, their Krylov iterations and their preconditioner
    /// factorisations (summed over the films' groups).
    pub thermal_energy_counts: (u64, u64, u64),
}

/// The step control of a run: counters and the reason of the last rejection.
#[derive(Clone, Debug, Default)]
pub struct Integrator {
    pub(super) stats: RunStats,
    pub(super) last_reject: Option<String>,
    /// The films' linearisation the last accepted step iterated with, kept for the next
    /// steps' iteration matrices ([`FilmJacobian`]).
    pub(super) jacobian: Option<FilmJacobian>,
    /// The linearisation of the step attempt under way (kept if it is accepted).
    pending: Option<FilmJacobian>,
}

/// The films' stiffness and damping `K_f`, `C_f` an accepted step iterated with, and how
/// many accepted steps ago the films were linearised for it.
#[derive(Clone, Debug)]
pub(super) struct FilmJacobian {
    pub(super) kf: Mat<f64>,
    pub(super) cf: Mat<f64>,
    pub(super) age: u32,
}

/// Why a step attempt ended without an accepted step.
enum Rejected {
    /// A film could not be solved at the predictor or an iterate (the reason).
    Film(String),
    /// The corrector did not converge.
    Newton,
    /// The local error (in tolerances, > 1) was too large.
    Error(f64),
}

impl Integrator {
    /// Counters; `films` supplies the film-solve count.
    pub fn stats(&self, films: &Films) -> RunStats {
        RunStats {
            film_solves: films.solves,
            film_solves_by_kind: films.by_kind,
            film_solves_by_film: films.by_film.clone(),
            unsettled_edge_solves: films.unsettled,
            thermal_updates: films.thermal.as_ref().map_or(0, |t| t.updates),
            thermal_balance_error: films.thermal.as_ref().map_or(0.0, |t| t.worst_balance),
            thermal_seconds: films.thermal.as_ref().map_or(0.0, |t| t.seconds),
            thermal_energy_seconds: films.thermal.as_ref().map_or(0.0, |t| t.energy_seconds),
            thermal_energy_counts: films
                .thermal
                .as_ref()
                .map_or((0, 0, 0), |t| t.energy_counts()),
            ..self.stats
        }
    }

    /// Advances `state` by one accepted step (rejected attempts are retried with smaller
    /// steps).
    pub fn step(
        &mut self,
        model: &Model,
        state: &mut State,
        films: &mut Films,
    ) -> Result<(), SimError> {
        loop {
            let h = state
                .h
                .min(model.max_step)
                .min(model.speed.next_break(state.t) - state.t)
                .min(model.thermal_limit(films, state.t))
                .max(1e-12);
            let attempt = match model.opts.method {
                IntegrationMethod::Trapezoidal => self.attempt(model, state, films, h)?,
                IntegrationMethod::TrBdf2 => self.attempt_tr_bdf2(model, state, films, h)?,
            };
            match attempt {
                Ok(err) => {
                    let grow = if err > 0.0 {
                        (0.8 * err.powf(-1.0 / 3.0)).clamp(0.3, 1.5)
                    } else {
                        2.0
                    };
                    state.h = h * grow;
                    self.jacobian = self.pending.take().map(|j| FilmJacobian {
                        age: j.age + 1,
                        ..j
                    });
                    films.accept()?;
                    self.stats.steps += 1;
                    model.thermal_after_step(state, films, h)?;
                    return Ok(());
                }
                Err(why) => {
                    state.h = match why {
                        Rejected::Error(err) => h * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 0.9),
                        Rejected::Film(r) => {
                            self.last_reject = Some(r);
                            h * 0.25
                        }
                        Rejected::Newton => {
                            self.last_reject =
                                Some("the step's Newton iteration did not converge".into());
                            h * 0.25
                        }
                    };
                    self.stats.rejected_steps += 1;
                    // The retry linearises afresh (the kept linearisation may be what
                    // failed).
                    self.jacobian = None;
                    self.pending = None;
                    films.reject();
                    if state.h < MIN_STEP {
                        return Err(SimError::StepTooSmall {
                            time: state.t,
                            speed_rpm: rpm(model.speed.speed(state.t)),
                            step: state.h,
                            reason: self
                                .last_reject
                                .clone()
                                .unwrap_or_else(|| "local error".into()),
                        });
                    }
                }
            }
        }
    }

    /// Keeps the linearisation `it` iterated with as the attempt's (the next steps' if the
    /// attempt is accepted).
    fn keep_linearisation(&mut self, it: &Iteration) {
        self.pending = Some(FilmJacobian {
            kf: it.kf.clone(),
            cf: it.cf.clone(),
            age: it.age,
        });
    }

    /// Film failures that a smaller step can cure (a predictor or iterate outside the
    /// clearance, a poor warm start) become `Ok(Some(reason))`: the step is rejected. Other
    /// errors pass through.
    fn retry(r: Result<(), SimError>) -> Result<Option<String>, SimError> {
        match r {
            Ok(()) => Ok(None),
            Err(
                e @ SimError::Film {
                    source:
                        whirl_kernel::SolveError::GapClosed { .. }
                        | whirl_kernel::SolveError::NotConverged { .. },
                    ..
                },
            ) => Ok(Some(e.to_string())),
            Err(e) => Err(e),
        }
    }

    /// The corrector of one stage ending at `t1`: Newton on the end acceleration `a1` (from
    /// its guess in `a1`) of `f(z1, v1) − M a1 − D v1 − K z1 = 0`, the stage's motion
    /// `(z1, v1) = motion(a1)` affine in `a1` with the slopes of `it`. `f` holds the forces
    /// at the guess when `f_ready`. Film linearisations are refreshed on slow contraction.
    /// `Ok(Ok(()))` converged (z1, v1 at a1), `Ok(Err(why))` rejected.
    #[allow(clippy::too_many_arguments)]
    fn corrector(
        &mut self,
        model: &Model,
        films: &mut Films,
        t1: f64,
        dt: Option<f64>,
        lin: &LinearPart,
        it: &mut Iteration,
        motion: &StageMotion<'_>,
        f: &mut [f64],
        f_ready: bool,
        (a1, z1, v1): (&mut [f64], &mut [f64], &mut [f64]),
    ) -> Result<Result<(), Rejected>, SimError> {
        let n = a1.len();
        let m = &model.m_all;
        let mut tmp = vec![0.0; n];
        let mut prev_worst = f64::INFINITY;
        let mut refresh = false;
        for k in 0..NEWTON_ITERATIONS {
            motion(a1, z1, v1);
            if k > 0 || !f_ready {
                let kind = if refresh {
                    SolveKind::Relinearise
                } else {
                    SolveKind::Iterate
                };
                let jac = if refresh {
                    it.kf.fill(0.0);
                    it.cf.fill(0.0);
                    Some((&mut it.kf, &mut it.cf))
                } else {
                    None
                };
                if let Some(r) = Self::retry(model.forces(kind, films, t1, z1, v1, dt, f, jac))? {
                    return Ok(Err(Rejected::Film(r)));
                }
                if refresh {
                    it.lu = Iteration::factor(
                        &mut self.stats,
                        model,
                        lin,
                        &it.kf,
                        &it.cf,
                        it.cv,
                        it.cz,
                    );
                    self.stats.jacobian_refreshes += 1;
                    it.age = 0;
                    refresh = false;
                }
            }
            // r = f − M a − D v − K z.
            let mut r = f.to_vec();
            matvec(m, a1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&lin.damping, v1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&lin.stiffness, z1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
            let da = it.lu.solve(&rhs);
            self.stats.newton_iterations += 1;
            let mut worst: f64 = 0.0;
            for i in 0..n {
                a1[i] += da[(i, 0)];
            }
            for s in &model.sites {
                for &d in &s.watch {
                    worst = worst.max(it.cz * da[(d, 0)].abs());
                }
            }
            if !a1.iter().all(|x| x.is_finite()) {
                break;
            }
            if worst <= NEWTON_FRACTION * model.opts.atol * model.c_ref {
                motion(a1, z1, v1);
                return Ok(Ok(()));
            }
            // Slow contraction: the films' (or contacts') linearisation at the predictor is
            // too far off (a ring squeezing its film near contact): re-linearise at the
            // iterate for the next correction.
            if worst > NEWTON_SLOW_CONTRACTION * prev_worst {
                refresh = true;
            }
            prev_worst = worst;
        }
        Ok(Err(Rejected::Newton))
    }

    /// The rows of the error control: the film sites' watched DOFs and the record node.
    fn error_rows(model: &Model) -> Vec<usize> {
        let mut rows: Vec<usize> = model
            .sites
            .iter()
            .flat_map(|s| s.watch.iter().copied())
            .collect();
        rows.extend(model.record_rows);
        rows
    }

    /// The films' storage error over the step just solved (counted; with
    /// `integration.storage_error_control` it raises `err`).
    fn storage_check(
        &mut self,
        model: &Model,
        films: &Films,
        err: &mut f64,
    ) -> Result<(), SimError> {
        let storage = films.storage_error(model.opts.atol * model.c_ref, model.opts.rtol)?;
        self.stats.storage_over_tolerance += u64::from(storage > 1.0);
        if model.opts.storage_control() {
            self.stats.storage_limited += u64::from(storage > *err);
            *err = err.max(storage);
        }
        Ok(())
    }

    /// A trapezoidal stage of length `d` from `state` to `t_end = state.t + d`, the films'
    /// history over `dt`: the second-order Taylor predictor, the films linearised there, the
    /// iteration matrix `M + d/2 (…) + d²/4 (…)` and the corrector. `Ok(Ok(end))` converged.
    #[allow(clippy::too_many_arguments)]
    fn trapezoidal_stage(
        &mut self,
        model: &Model,
        state: &State,
        films: &mut Films,
        d: f64,
        alpha: f64,
        dt: Option<f64>,
    ) -> Result<Result<StageEnd, Rejected>, SimError> {
        let n = state.z.len();
        let t_end = state.t + d;
        let zp: Vec<f64> = (0..n)
            .map(|i| state.z[i] + d * state.v[i] + 0.5 * d * d * state.a[i])
            .collect();
        let vp: Vec<f64> = (0..n).map(|i| state.v[i] + d * state.a[i]).collect();
        // The films' linearisation: the last step's while it is young enough, else at the
        // predictor.
        let mut f = vec![0.0; n];
        let reuse = self
            .jacobian
            .as_ref()
            .filter(|j| j.age < JACOBIAN_MAX_AGE && j.kf.nrows() == n)
            .map(|j| (j.kf.clone(), j.cf.clone(), j.age));
        let fresh = reuse.is_none();
        let (mut kf, mut cf, age) =
            reuse.unwrap_or_else(|| (Mat::zeros(n, n), Mat::zeros(n, n), 0));
        let jac = fresh.then_some((&mut kf, &mut cf));
        if let Some(r) = Self::retry(model.forces(
            SolveKind::Predictor,
            films,
            t_end,
            &zp,
            &vp,
            dt,
            &mut f,
            jac,
        ))? {
            return Ok(Err(Rejected::Film(r)));
        }
        let lin = LinearPart::at(model, model.speed.speed(t_end), alpha)?;
        let cv = 0.5 * d;
        let mut it = Iteration::new(&mut self.stats, model, &lin, kf, cf, cv, cv * cv);
        it.age = age;
        let (z0, v0, a0) = (&state.z, &state.v, &state.a);
        let motion = |a1: &[f64], z1: &mut [f64], v1: &mut [f64]| {
            for i in 0..a1.len() {
                z1[i] = z0[i] + d * v0[i] + 0.25 * d * d * (a0[i] + a1[i]);
                v1[i] = v0[i] + 0.5 * d * (a0[i] + a1[i]);
            }
        };
        let mut a = state.a.clone();
        let (mut z, mut v) = (zp.clone(), vp);
        if let Err(why) = self.corrector(
            model,
            films,
            t_end,
            dt,
            &lin,
            &mut it,
            &motion,
            &mut f,
            true,
            (&mut a, &mut z, &mut v),
        )? {
            return Ok(Err(why));
        }
        self.keep_linearisation(&it);
        Ok(Ok(StageEnd { z, v, a, zp, f, it }))
    }

    /// One trapezoidal step of size h: `Ok(Ok(err))` if accepted (state advanced, except its
    /// next step size), `Ok(Err(why))` if rejected (state unchanged). [`Integrator::step`]
    /// sets the next step size from either.
    fn attempt(
        &mut self,
        model: &Model,
        state: &mut State,
        films: &mut Films,
        h: f64,
    ) -> Result<Result<f64, Rejected>, SimError> {
        let t1 = state.t + h;
        // Steps end at the profile's breakpoints: one acceleration per step.
        let alpha = model.speed.acceleration(0.5 * (state.t + t1));
        let dt = model.opts.film_history.then_some(h);
        let mut end = match self.trapezoidal_stage(model, state, films, h, alpha, dt)? {
            Ok(end) => end,
            Err(why) => return Ok(Err(why)),
        };
        // Milne's device: corrector minus predictor, over 3.
        let local: Vec<f64> = (0..end.z.len())
            .map(|i| (end.z[i] - end.zp[i]).abs() / 3.0)
            .collect();
        let StageEnd { z, v, a, f, .. } = &mut end;
        let (z, v, a) = (std::mem::take(z), std::mem::take(v), std::mem::take(a));
        self.conclude(model, state, films, t1, dt, (z, v, a), f, &local)
    }

    /// The end of a step attempt whose corrector converged to `(z1, v1, a1)` at `t1`: the
    /// local error from each DOF's estimate `local` (m) on the film and record nodes, the
    /// films' last solve at the step's end (so the accepted lubricant history and the
    /// recorded film values belong to it), their storage error, and on success the state
    /// advanced. Results as [`Integrator::attempt`].
    #[allow(clippy::too_many_arguments)]
    fn conclude(
        &mut self,
        model: &Model,
        state: &mut State,
        films: &mut Films,
        t1: f64,
        dt: Option<f64>,
        (z1, v1, a1): (Vec<f64>, Vec<f64>, Vec<f64>),
        f: &mut [f64],
        local: &[f64],
    ) -> Result<Result<f64, Rejected>, SimError> {
        let mut err: f64 = 0.0;
        for d in Self::error_rows(model) {
            let tol = model.opts.atol * model.c_ref + model.opts.rtol * z1[d].abs();
            err = err.max(local[d] / tol);
        }
        if err > 1.0 {
            return Ok(Err(Rejected::Error(err)));
        }
        if let Some(r) =
            Self::retry(model.forces(SolveKind::StageEnd, films, t1, &z1, &v1, dt, f, None))?
        {
            return Ok(Err(Rejected::Film(r)));
        }
        // The lubricant history's own local error (the films' storage), in the same
        // tolerances: content errors against atol·c + rtol·content.
        if dt.is_some() {
            self.storage_check(model, films, &mut err)?;
            if err > 1.0 {
                return Ok(Err(Rejected::Error(err)));
            }
        }
        state.t = t1;
        state.z = z1;
        state.v = v1;
        state.a = a1;
        Ok(Ok(err))
    }

    /// One TR-BDF2 step of size h (Bank et al. 1985; `integration.method = "tr-bdf2"`),
    /// results as [`Integrator::attempt`]. Stage 1: the trapezoidal rule over `γh`
    /// (`γ = 2 − √2`) to `(z_γ, ż_γ, z̈_γ)`, its films accepted as a stage. Stage 2: the
    /// variable-step second-order backward difference through `t`, `t + γh`, `t + h` for
    /// `z` and `ż`, `w ż₁ = z̈₁ + b₁ ż_γ + b₂ ż₀` and `w z₁ = ż₁ + b₁ z_γ + b₂ z₀`, the films'
    /// contents by the same difference ([`whirl_kernel::TimeScheme::TrBdf2`]). With this
    /// `γ`, `1/w = γh/2`: both stages share the iteration matrix
    /// `M + γh/2 (D + C_f) + (γh/2)² (K + K_f)` (one factorisation a step). Local error
    /// `|C| h² |z̈₁ − z̈₀|` ([`TR_BDF2_ERROR_CONSTANT`], with `z''' ≈ (z̈₁ − z̈₀)/h`) on the
    /// same rows and tolerances as the trapezoidal rule's.
    fn attempt_tr_bdf2(
        &mut self,
        model: &Model,
        state: &mut State,
        films: &mut Films,
        h: f64,
    ) -> Result<Result<f64, Rejected>, SimError> {
        let n = state.z.len();
        let hg = TR_BDF2_GAMMA * h;
        let (tg, t1) = (state.t + hg, state.t + h);
        // Steps end at the profile's breakpoints: one acceleration per step.
        let alpha = model.speed.acceleration(0.5 * (state.t + t1));
        let history = model.opts.film_history;
        let (dt1, dt2) = (history.then_some(hg), history.then_some(h - hg));
        // Stage 1: the trapezoidal rule over γh.
        let StageEnd {
            z: zg,
            v: vg,
            a: ag,
            mut f,
            mut it,
            ..
        } = match self.trapezoidal_stage(model, state, films, hg, alpha, dt1)? {
            Ok(end) => end,
            Err(why) => return Ok(Err(why)),
        };
        let (z0, v0, a0) = (&state.z, &state.v, &state.a);
        // The films' last solve at the stage's end, accepted as the stage (the caller's
        // rejection drops it).
        if let Some(r) =
            Self::retry(model.forces(SolveKind::StageEnd, films, tg, &zg, &vg, dt1, &mut f, None))?
        {
            return Ok(Err(Rejected::Film(r)));
        }
        if history {
            films.accept_stage()?;
        }
        // Stage 2: the backward difference through t, t + γh, t + h.
        let d0 = h - hg;
        let om = d0 / hg;
        let w = (1.0 + 2.0 * om) / ((1.0 + om) * d0);
        let b1 = (1.0 + om) / d0;
        let b2 = -om * om / ((1.0 + om) * d0);
        let bdf2 = |a1: &[f64], z1: &mut [f64], v1: &mut [f64]| {
            for i in 0..a1.len() {
                v1[i] = (a1[i] + b1 * vg[i] + b2 * v0[i]) / w;
                z1[i] = (v1[i] + b1 * zg[i] + b2 * z0[i]) / w;
            }
        };
        let lin = LinearPart::at(model, model.speed.speed(t1), alpha)?;
        // `1/w = γh/2` to round-off: the stage-1 matrix serves (set the slopes exactly).
        (it.cv, it.cz) = (1.0 / w, 1.0 / (w * w));
        // Guess: z̈ extrapolated linearly from the step's start and its first stage.
        let mut a1: Vec<f64> = (0..n).map(|i| ag[i] + om * (ag[i] - a0[i])).collect();
        let (mut z1, mut v1) = (vec![0.0; n], vec![0.0; n]);
        if let Err(why) = self.corrector(
            model,
            films,
            t1,
            dt2,
            &lin,
            &mut it,
            &bdf2,
            &mut f,
            false,
            (&mut a1, &mut z1, &mut v1),
        )? {
            return Ok(Err(why));
        }
        self.keep_linearisation(&it);
        let local: Vec<f64> = (0..n)
            .map(|i| TR_BDF2_ERROR_CONSTANT * h * h * (a1[i] - a0[i]).abs())
            .collect();
        self.conclude(model, state, films, t1, dt2, (z1, v1, a1), &mut f, &local)
    }
}
