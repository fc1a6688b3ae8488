//! The film solve: damped Newton-Raphson with chord steps, convergence and stall tests, and
//! the solver diagnostics.

use super::{
    FilmOutput, FilmState, Journal, Kinematics, Row, SolveInfo, SolveOptions, Solver, Workspace,
};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::SolveError;
use crate::grid::Field;

/// A chord step (old factors) must cut the scaled residual at least by this factor, else the
/// next step refactors the Jacobian.
const CHORD_CONTRACTION: f64 = 0.1;

/// Sufficient decrease of the residual 2-norm² per unit step length (Armijo).
const ARMIJO: f64 = 1.0e-4;

/// A residual up to this many times the tolerance counts as converged when the Newton step
/// has stalled at round-off ([`STALL_STEP_ULPS`]).
const STALL_RESIDUAL_FACTOR: f64 = 1.0e3;
/// A Newton step below this many ulps of the largest pressure no longer changes the solution.
const STALL_STEP_ULPS: f64 = 1.0e3;
/// A step that still cuts the scaled residual below this factor of the one before is
/// converging, not stalled: in f32, 1e3 ulps is a step of 1.2e-4, which an iteration still
/// converging at a residual near the tolerance takes (measured: a chord step from 1.9e-4 to
/// 3.2e-5, 1.6x the tolerance, ended the firmware's cold film solve with the factors of an
/// iterate 10 % away; the Newton step it skipped reaches 5e-8).
const STALL_CONTRACTION: f64 = 0.5;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Solves the film at the kinematic state `kin`, warm-starting from `state`.
    ///
    /// On success `state.pressure` holds the converged field. On error the state keeps the
    /// last iterate (finite) and is marked cold; an error found before the first iterate (a
    /// non-finite input or boundary pressure, a closed gap, a transient without its
    /// history) leaves the state as it was. Uses the Newton memory of `ws` only, so any
    /// [`Workspace`] serves, a [`SolveWorkspace`](super::SolveWorkspace) too.
    pub fn solve<S>(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY, S>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<FilmOutput<T>, SolveError> {
        let ws = &mut ws.solver;
        if !kin.is_finite() {
            return Err(SolveError::NonFinite);
        }
        self.prepare(ws, state, kin, &opts.transient)?;
        let result = self.newton(state, ws, kin, opts);
        match result {
            Ok(info) => {
                let out = self.output(state, ws, kin, info);
                // A converged film whose integrals overflow the scalar (absurd speeds or
                // squeeze rates: an f32 dissipation beyond 3.4e38 W) has no result to give.
                if !out.is_finite() {
                    state.warm = false;
                    return Err(SolveError::NonFinite);
                }
                state.warm = true;
                Ok(out)
            }
            Err(e) => {
                state.warm = false;
                // The documented promise: a failed solve leaves a finite field (a full step
                // can overflow before the next residual finds it: f32, a bore at 1.7e16
                // rad/s). Then the cold start's field, which the next solve would take.
                if !state.pressure.iter().flatten().all(|v| v.is_finite()) {
                    state.pressure = [[self.boundary.ambient_pressure; NY]; NX];
                }
                Err(e)
            }
        }
    }

    fn newton(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<SolveInfo, SolveError> {
        let temp = kin.temperature;
        let floor = match C::TREATMENT {
            Treatment::Fraction => self.cavitation.floor(),
            _ => None,
        };
        // Cold start: one full-film (linear) step gives the Sommerfeld-like field.
        let mut full = !state.warm || C::TREATMENT != Treatment::Fraction;
        if !state.warm {
            state.pressure = [[self.boundary.ambient_pressure; NY]; NX];
        }
        // The edge switch is re-decided every iteration until half the budget, then frozen
        // (a node that flips between the two edge conditions would otherwise cycle). A
        // converged solve re-checks frozen edges: if one disagrees with the converged field,
        // the edges are freed once more for half the remaining budget; whatever still
        // disagrees after that is counted in `SolveInfo::unsettled_edges`, never dropped.
        let mut freeze_edges_after = (opts.max_iterations / 2).max(1);
        let mut reopened = false;
        let mut iterations: u16 = 0;
        // Largest relative pressure change of the last step.
        let mut last_step = T::ONE;
        // Scaled residual before the last step (zero: no step yet).
        let mut last_res = T::ZERO;
        // The last step was a chord step (old factors).
        let mut last_chord = false;
        // The scaled residual and 2-norm² of the current iterate when the last chord step's
        // trial left its residual in `ws.r` and its fractions in the workspace.
        let mut at_hand: Option<(T, T)> = None;
        loop {
            let known = at_hand.take();
            if known.is_none() {
                self.fractions(ws, &state.pressure, temp, full);
            }
            let old_rows = ws.rows;
            let edges_free = iterations < freeze_edges_after || iterations == 0;
            self.decide_rows(ws, &state.pressure, edges_free);
            let rows_changed = old_rows != ws.rows;
            if rows_changed {
                ws.factored = false;
            }
            // Chord steps (two-phase only): while a factored Jacobian of an earlier iterate or
            // of the previous solve is at hand for these rows, assemble the residual alone;
            // the factorisation is ~2/3 of a Newton iteration. Not for a piecewise-linear
            // model (JFO): a fresh Jacobian solves the current branches exactly in one step,
            // where old factors only contract (a warm JFO solve stopped at the tolerance with
            // a load error 30x the residual: 7e-5 at the f32 tolerance).
            let chord =
                ws.factored && !full && C::TREATMENT == Treatment::Fraction && !C::PIECEWISE_LINEAR;
            // (A chord step means unchanged rows: a change drops the factors.)
            let (res, norm2) = match known {
                Some(known) if chord => known,
                _ => {
                    let (res, norm2, _) = self.assemble(ws, &state.pressure, !chord);
                    (res, norm2)
                }
            };
            if !(res.is_finite() && norm2.is_finite()) {
                return Err(SolveError::NonFinite);
            }
            // Converged: the residual is below the tolerance, or it has stalled at the
            // round-off floor just above it (very thin films: the h³ contrast of the cells
            // lifts the floor of the scaled residual) with a last Newton step that no longer
            // moves the pressure beyond round-off nor reduces the residual.
            let stalled = res <= opts.tolerance * T::from_f64(STALL_RESIDUAL_FACTOR)
                && last_step <= T::EPSILON * T::from_f64(STALL_STEP_ULPS)
                && res >= T::from_f64(STALL_CONTRACTION) * last_res;
            // A chord step converges linearly: the error of its iterate is about ρ/(1 − ρ)
            // times its step (ρ = res/last_res, the step's contraction), where a Newton
            // step's is quadratically small. After a chord step that estimate, relative to
            // the largest pressure as the step, must also be within the tolerance. (Measured
            // on the firmware's warm film case, f32: two chord steps reached a residual of
            // 5e-6 with the force 1.3e-4 off the f64 film, a Newton step 8e-8 and 7e-7; the
            // third chord step 3e-7 and 8e-6.)
            let settled = !last_chord
                || (res < last_res && res * last_step <= opts.tolerance * (last_res - res));
            let converged = !full
                && ((res <= opts.tolerance && settled) || stalled)
                && !rows_changed
                && iterations > 0;
            if converged || (C::TREATMENT == Treatment::Linear && iterations > 0) {
                let unsettled = if edges_free {
                    0
                } else {
                    self.unsettled_edges(ws, &state.pressure)
                };
                if unsettled > 0 && !reopened && iterations < opts.max_iterations {
                    reopened = true;
                    freeze_edges_after =
                        iterations + ((opts.max_iterations - iterations) / 2).max(1);
                    continue;
                }
                let mut info = self.info(ws, iterations, res);
                info.unsettled_edges = unsettled;
                return Ok(info);
            }
            if iterations >= opts.max_iterations {
                return Err(SolveError::NotConverged {
                    iterations,
                    residual: res.to_f32(),
                });
            }
            // Keep the old factors only while they contract the residual fast enough (the
            // first step of a warm solve always tries them); else refactor here.
            let contracting =
                last_res == T::ZERO || res <= T::from_f64(CHORD_CONTRACTION) * last_res;
            if chord && !contracting {
                self.assemble(ws, &state.pressure, true);
            }
            let chord_step = chord && contracting;
            if !chord_step {
                ws.sys.factor()?;
                ws.factored = true;
            }
            last_chord = chord_step;
            last_res = res;
            Self::newton_direction(ws);
            iterations += 1;
            if C::TREATMENT != Treatment::Fraction || full || C::PIECEWISE_LINEAR {
                // Linear in p for the fixed rows (or, for a piecewise-linear model, for the
                // current branches): take the full step. (JFO measured: damped steps stalled
                // at a residual of 1e-2 in 50 iterations where full steps converge in 4-11.)
                for i in 0..NX {
                    for j in 0..NY {
                        let mut v = state.pressure[i][j] + ws.r[i][j];
                        // Project the film unknowns only: a drained edge node is an
                        // extrapolation (S 23), not a film pressure.
                        if let (Some(fl), Row::Flow) = (floor, ws.rows[i][j]) {
                            v = v.max(fl);
                        }
                        state.pressure[i][j] = v;
                    }
                }
                full = false;
                continue;
            }
            if chord_step {
                // A chord step is taken whole, and its trial's residual (assembled into `ws.r`)
                // starts the next iteration: one residual assembly per chord step, not two.
                last_step = self.trial_point(ws, &mut state.pressure, T::ONE, floor, temp, true);
                self.fractions(ws, &state.pressure, temp, false);
                let (res_t, n2_t, _) = self.assemble(ws, &state.pressure, false);
                if !(res_t.is_finite() && n2_t.is_finite()) {
                    state.pressure = ws.trial;
                    return Err(SolveError::NonFinite);
                }
                if n2_t < norm2 * (T::ONE - T::from_f64(ARMIJO)) {
                    at_hand = Some((res_t, n2_t));
                    continue;
                }
                // The old factors do not even reduce the residual: refactor at this iterate
                // and take the damped Newton step instead.
                state.pressure = ws.trial;
                self.fractions(ws, &state.pressure, temp, false);
                self.assemble(ws, &state.pressure, true);
                ws.sys.factor()?;
                ws.factored = true;
                last_chord = false;
                Self::newton_direction(ws);
            }
            // Damped Newton with backtracking on the residual 2-norm.
            let mut lambda = T::ONE;
            let min_lambda = T::from_f64(1.0 / 64.0);
            let mut first = true;
            loop {
                last_step = self.trial_point(ws, &mut state.pressure, lambda, floor, temp, first);
                self.fractions(ws, &state.pressure, temp, false);
                let n2 = self.residual_norm2(ws, &state.pressure);
                if n2 < norm2 * (T::ONE - T::from_f64(ARMIJO) * lambda)
                    || lambda <= min_lambda
                    || !n2.is_finite()
                {
                    if !n2.is_finite() {
                        state.pressure = ws.trial;
                        return Err(SolveError::NonFinite);
                    }
                    break;
                }
                first = false;
                lambda *= T::HALF;
            }
        }
    }

    /// `ws.r ← J⁻¹(−ws.r)` with the factors in `ws.sys`: the Newton (or chord) step.
    fn newton_direction(ws: &mut Solver<T, NX, NY>) {
        for i in 0..NX {
            for j in 0..NY {
                ws.r[i][j] = -ws.r[i][j];
            }
        }
        ws.sys.solve(&mut ws.r);
    }

    /// The trial point: the iterate moved by `lambda` times the step in `ws.r` (flow rows in
    /// the model's universal variable at the node's temperature, `temp` or the workspace's
    /// field, projected on its floor), into `p`. The iterate is `p` itself when `first`
    /// (then kept in `ws.trial`), else `ws.trial` (backtracking). Returns the largest change
    /// relative to the iterate's largest pressure.
    fn trial_point(
        &self,
        ws: &mut Solver<T, NX, NY>,
        p: &mut Field<T, NX, NY>,
        lambda: T,
        floor: Option<T>,
        temp: T,
        first: bool,
    ) -> T {
        // One loop for each source of the temperatures: no test per node.
        if ws.field {
            self.trial_point_at::<true>(ws, p, lambda, floor, temp, first)
        } else {
            self.trial_point_at::<false>(ws, p, lambda, floor, temp, first)
        }
    }

    /// [`Journal::trial_point`] with the temperatures of the field (`FIELD`) or `temp`.
    fn trial_point_at<const FIELD: bool>(
        &self,
        ws: &mut Solver<T, NX, NY>,
        p: &mut Field<T, NX, NY>,
        lambda: T,
        floor: Option<T>,
        temp: T,
        first: bool,
    ) -> T {
        let mut step = T::ZERO;
        let mut scale = T::ZERO;
        for i in 0..NX {
            for j in 0..NY {
                let p0 = if first { p[i][j] } else { ws.trial[i][j] };
                ws.trial[i][j] = p0;
                let dp = ws.r[i][j];
                let v = if ws.rows[i][j] == Row::Flow {
                    // Step in the model's universal variable u(p) (the Newton step δp maps
                    // to δu = u'(p) δp): linear in F in a cavitation zone, so Newton does
                    // not overshoot the saturating F(p).
                    let t = if FIELD { ws.temp[i][j] } else { temp };
                    let (u, du_dp) = self.cavitation.universal(p0, t);
                    let mut v = self.cavitation.pressure_of(u + lambda * du_dp * dp, t);
                    if let Some(fl) = floor {
                        v = v.max(fl);
                    }
                    v
                } else {
                    p0 + lambda * dp
                };
                p[i][j] = v;
                step = step.max((v - p0).abs());
                scale = scale.max(p0.abs());
            }
        }
        if scale > T::ZERO {
            step / scale
        } else {
            T::ONE
        }
    }

    /// 2-norm² of the residual with the current rows (no Jacobian, `ws.r` untouched).
    fn residual_norm2(&self, ws: &Solver<T, NX, NY>, p: &Field<T, NX, NY>) -> T {
        let g0 = ws.g0;
        let mut n2 = T::ZERO;
        for i in 0..NX {
            for j in 0..NY {
                let r = match ws.rows[i][j] {
                    Row::Flow => self.flow_residual(ws, p, i, j).0,
                    row => self.held_residual(g0, p, i, j, row),
                };
                n2 += r * r;
            }
        }
        n2
    }

    fn info(&self, ws: &Solver<T, NX, NY>, iterations: u16, res: T) -> SolveInfo {
        let mut cav = 0u16;
        let mut drain = 0u16;
        for i in 0..NX {
            for j in 0..NY {
                match ws.rows[i][j] {
                    Row::Cavitated => cav += 1,
                    Row::Drain => drain += 1,
                    Row::Flow if ws.f[i][j] < T::ONE => cav += 1,
                    _ => {}
                }
            }
        }
        SolveInfo {
            iterations,
            residual: res.to_f32(),
            cavitated_nodes: cav,
            draining_edges: drain,
            unsettled_edges: 0,
        }
    }

    /// Edge nodes whose (frozen) condition disagrees with the field `p`: a drained edge whose
    /// neighbour is at or above ambient pressure, or a held edge whose neighbour is below it
    /// (free-draining films only).
    fn unsettled_edges(&self, ws: &Solver<T, NX, NY>, p: &Field<T, NX, NY>) -> u16 {
        if !self.drains {
            return 0;
        }
        let p_amb = self.boundary.ambient_pressure;
        // The film pressures of the unknowns, as in `decide_rows`.
        let fp = |u: T| self.cavitation.film_pressure(u).0;
        let mut n = 0u16;
        for i in 0..NX {
            if (fp(p[i][1]) < p_amb) != (ws.rows[i][0] == Row::Drain) {
                n += 1;
            }
            if !self.sealed_row(NY - 1)
                && (fp(p[i][NY - 2]) < p_amb) != (ws.rows[i][NY - 1] == Row::Drain)
            {
                n += 1;
            }
        }
        n
    }
}
