//! The time integrator: the trapezoidal rule with adaptive steps, advancing a [`State`] and
//! its [`Films`] on a [`Model`] (see the module doc of [`crate::runup`] for the method).

use super::Model;
use super::state::{Films, State};
use super::statics::matvec;
use crate::SimError;
use crate::rotor::faer::Mat;
use crate::rotor::faer::linalg::solvers::Solve;
use crate::units::rpm;

/// The step's Newton iteration stops when its last displacement correction on the film nodes
/// is below this fraction of the absolute error tolerance `atol·c`: the iteration error is
/// then two orders below the local truncation error the step is accepted with.
const NEWTON_FRACTION: f64 = 1e-2;
/// Corrector iterations of one step before it is rejected.
const NEWTON_ITERATIONS: usize = 8;
/// A correction larger than this fraction of the previous one makes the next iteration
/// re-linearise the films at the iterate (modified Newton → Newton).
const NEWTON_SLOW_CONTRACTION: f64 = 0.2;
/// Smallest step, s: below it the run stops with [`SimError::StepTooSmall`].
const MIN_STEP: f64 = 1e-10;

/// Counters of a run.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct RunStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Film solves (each a kernel Newton solve).
    pub film_solves: u64,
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
}

/// The step control of a run: counters and the reason of the last rejection.
#[derive(Clone, Debug, Default)]
pub struct Integrator {
    stats: RunStats,
    last_reject: Option<String>,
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
            unsettled_edge_solves: films.unsettled,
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
                .max(1e-12);
            match self.attempt(model, state, films, h)? {
                Ok(err) => {
                    let grow = if err > 0.0 {
                        (0.8 * err.powf(-1.0 / 3.0)).clamp(0.3, 1.5)
                    } else {
                        2.0
                    };
                    state.h = h * grow;
                    films.accept()?;
                    self.stats.steps += 1;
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
        let n = state.z.len();
        let t1 = state.t + h;
        let omega = model.speed.speed(t1);
        // Steps end at the profile's breakpoints: one acceleration per step.
        let alpha = model.speed.acceleration(0.5 * (state.t + t1));
        let zp: Vec<f64> = (0..n)
            .map(|i| state.z[i] + h * state.v[i] + 0.5 * h * h * state.a[i])
            .collect();
        let vp: Vec<f64> = (0..n).map(|i| state.v[i] + h * state.a[i]).collect();
        let dt = if model.opts.film_history {
            Some(h)
        } else {
            None
        };
        // Film linearisation at the predictor.
        let mut kf = Mat::<f64>::zeros(n, n);
        let mut cf = Mat::<f64>::zeros(n, n);
        let mut f = vec![0.0; n];
        if let Some(r) =
            Self::retry(model.forces(films, t1, &zp, &vp, dt, &mut f, Some((&mut kf, &mut cf))))?
        {
            return Ok(Err(Rejected::Film(r)));
        }
        let m = &model.m_all;
        let (k_lin, c_lin) = model.linear_bearings(omega)?;
        let damping = &c_lin + &model.g_all * omega;
        let stiffness = &model.k_all + &k_lin + &model.ka_all * alpha;
        let iteration_matrix = |kf: &Mat<f64>, cf: &Mat<f64>| {
            (m + (&damping + cf) * (0.5 * h) + (&stiffness + kf) * (0.25 * h * h)).partial_piv_lu()
        };
        let mut lu = iteration_matrix(&kf, &cf);
        let mut a1 = state.a.clone();
        let mut z1 = zp.clone();
        let mut v1 = vp.clone();
        let mut converged = false;
        let mut tmp = vec![0.0; n];
        let mut prev_worst = f64::INFINITY;
        let mut refresh = false;
        for k in 0..NEWTON_ITERATIONS {
            for i in 0..n {
                z1[i] = state.z[i] + h * state.v[i] + 0.25 * h * h * (state.a[i] + a1[i]);
                v1[i] = state.v[i] + 0.5 * h * (state.a[i] + a1[i]);
            }
            if k > 0 {
                let jac = if refresh {
                    kf.fill(0.0);
                    cf.fill(0.0);
                    Some((&mut kf, &mut cf))
                } else {
                    None
                };
                if let Some(r) = Self::retry(model.forces(films, t1, &z1, &v1, dt, &mut f, jac))? {
                    return Ok(Err(Rejected::Film(r)));
                }
                if refresh {
                    lu = iteration_matrix(&kf, &cf);
                    self.stats.jacobian_refreshes += 1;
                    refresh = false;
                }
            }
            // r = f − M a − D v − K z.
            let mut r = f.clone();
            matvec(m, &a1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&damping, &v1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            matvec(&stiffness, &z1, &mut tmp);
            for i in 0..n {
                r[i] -= tmp[i];
            }
            let rhs = Mat::from_fn(n, 1, |i, _| r[i]);
            let da = lu.solve(&rhs);
            self.stats.newton_iterations += 1;
            let mut worst: f64 = 0.0;
            for i in 0..n {
                a1[i] += da[(i, 0)];
            }
            for s in &model.sites {
                for &d in &s.watch {
                    worst = worst.max(0.25 * h * h * da[(d, 0)].abs());
                }
            }
            if !a1.iter().all(|x| x.is_finite()) {
                break;
            }
            if worst <= NEWTON_FRACTION * model.opts.atol * model.c_ref {
                converged = true;
                break;
            }
            // Slow contraction: the films' (or contacts') linearisation at the predictor is
            // too far off (a ring squeezing its film near contact): re-linearise at the
            // iterate for the next correction.
            if worst > NEWTON_SLOW_CONTRACTION * prev_worst {
                refresh = true;
            }
            prev_worst = worst;
        }
        if !converged {
            return Ok(Err(Rejected::Newton));
        }
        for i in 0..n {
            z1[i] = state.z[i] + h * state.v[i] + 0.25 * h * h * (state.a[i] + a1[i]);
            v1[i] = state.v[i] + 0.5 * h * (state.a[i] + a1[i]);
        }
        // Local error on the film and record nodes.
        let mut err: f64 = 0.0;
        let mut rows: Vec<usize> = model
            .sites
            .iter()
            .flat_map(|s| s.watch.iter().copied())
            .collect();
        rows.extend(model.record_rows);
        for &d in &rows {
            let tol = model.opts.atol * model.c_ref + model.opts.rtol * z1[d].abs();
            err = err.max((z1[d] - zp[d]).abs() / 3.0 / tol);
        }
        if err > 1.0 {
            return Ok(Err(Rejected::Error(err)));
        }
        // The films' last evaluation is at (z1, v1) only after a corrector pass: make it so,
        // so the accepted lubricant history and the recorded film values belong to the step.
        if let Some(r) = Self::retry(model.forces(films, t1, &z1, &v1, dt, &mut f, None))? {
            return Ok(Err(Rejected::Film(r)));
        }
        // The lubricant history's own local error (the films' storage, trapezoidal like the
        // motion), in the same tolerances: content errors against atol·c + rtol·content.
        // Counted always; it limits the step when `integration.storage_error_control` is set.
        if dt.is_some() {
            let storage = films.storage_error(model.opts.atol * model.c_ref, model.opts.rtol)?;
            self.stats.storage_over_tolerance += u64::from(storage > 1.0);
            if model.opts.storage_error_control {
                self.stats.storage_limited += u64::from(storage > err);
                err = err.max(storage);
                if err > 1.0 {
                    return Ok(Err(Rejected::Error(err)));
                }
            }
        }
        state.t = t1;
        state.z = z1;
        state.v = v1;
        state.a = a1;
        Ok(Ok(err))
    }
}
