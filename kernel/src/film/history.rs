//! The lubricant history of a transient film: what a solve reads of the last accepted step
//! (content `V₀ = h F` and rate `s₀` per node, in the [`FilmState`]), [`Journal::accept`]
//! that stores them, and [`Journal::storage_error`], the local error estimate of the
//! storage's time discretisation for a caller's step control.

use super::assembly::StorageWeights;
use super::{FilmState, Journal, Kinematics, Row, TimeScheme, Transient, Workspace};
use crate::Real;
use crate::cavitation::Cavitation;
use crate::error::SolveError;
use crate::gap::PoseRate;
use crate::grid::Field;

/// Tolerance of [`Journal::storage_error`]: a node's content may be wrong by
/// `atol + rtol·|V|` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StorageTolerance<T> {
    /// Absolute tolerance of the content, m (a film thickness of liquid: a fraction of the
    /// clearance, as the displacement tolerance of the motion).
    pub atol: T,
    /// Relative tolerance of the content, dimensionless.
    pub rtol: T,
}

/// The rate `s` (m/s) at the accepted step before the last one, and the step that led to
/// the last one (s): what the storage's error estimate extrapolates from.
#[derive(Clone, Copy, Debug)]
pub struct EarlierRate<'a, T, const NX: usize, const NY: usize> {
    /// `∂(h F)/∂t` per node at the step before [`FilmState::rate_prev`]'s, m/s.
    pub rate: &'a Field<T, NX, NY>,
    /// Time between that step and the last accepted one, s.
    pub dt: T,
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize> Journal<T, C, NX, NY> {
    /// The history `(V₀, s₀)` of node (i, j) (m, m/s): the state's, or, for a state that
    /// never accepted a step, a full film at the current gap `h` moved at the current rate
    /// over `dt` (`V₀ = h − ḣ Δt`, `s₀ = ḣ`).
    #[inline]
    pub(super) fn history_at(
        &self,
        state: &FilmState<T, NX, NY>,
        rate: &PoseRate<T>,
        dt: T,
        h: T,
        i: usize,
        j: usize,
    ) -> (T, T) {
        if state.history {
            (state.volume_prev[i][j], state.rate_prev[i][j])
        } else {
            let hdot = self.hdot_node(rate, i, j);
            (h - hdot * dt, hdot)
        }
    }

    /// Content `V = h F` (m) and its rate `s` (m/s) of node (i, j) at the state's solution
    /// under `kin` and the transient `st`: the storage the solve balanced.
    fn content_and_rate(
        &self,
        state: &FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        st: &StorageWeights<T>,
        i: usize,
        j: usize,
    ) -> (T, T) {
        let h = self.h_node(&kin.pose, i, j);
        let f = self
            .cavitation
            .fraction(state.pressure[i][j], kin.temperature)
            .f;
        let v = h * f;
        let s = if st.history() {
            let (v0, s0) = self.history_at(state, &kin.rate, st.dt, h, i, j);
            st.w * (v - v0) - st.beta * s0
        } else {
            f * self.hdot_node(&kin.rate, i, j)
        };
        (v, s)
    }

    /// Marks the state's solution, solved at `kin` with `transient`, as the accepted time
    /// step: its content `h F` and rate `∂(h F)/∂t` per node become the history of the next
    /// [`Transient::History`] solve. The rate is the one the solve balanced (the scheme's
    /// `s`; quasi-static: `F ḣ`), so the content telescopes exactly from step to step.
    ///
    /// Call it with the kinematics and transient of the solve that left the state (a
    /// different pose would store another film's content). Errors: a non-finite or
    /// non-positive Δt.
    pub fn accept(
        &self,
        state: &mut FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        let st = StorageWeights::of(transient)?;
        for i in 0..NX {
            for j in 0..NY {
                let (v, s) = self.content_and_rate(state, kin, &st, i, j);
                state.volume_prev[i][j] = v;
                state.rate_prev[i][j] = s;
            }
        }
        state.history = true;
        Ok(())
    }

    /// The storage's local error estimate over the step just solved (the state's solution
    /// at `kin` with the history `transient`, `ws` the workspace of that solve), in units of
    /// `tol`: the root mean square over the film's flow nodes of each node's content error
    /// divided by `tol.atol + tol.rtol·|V|`. A step control accepts the step when it is ≤ 1
    /// (as for the motion's own error).
    ///
    /// - Trapezoidal: `|e| = Δt³/12·|s''|`, with `s''` the second divided difference of the
    ///   rate through `earlier`, the last accepted and this step (twice
    ///   `((s − s₀)/Δt − (s₀ − s₋₁)/Δt₋₁)/(Δt + Δt₋₁)`). Without `earlier` the rate is
    ///   taken constant before the last step (`s₋₁ = s₀`, `Δt₋₁ = Δt`).
    /// - Backward Euler: `|e| = Δt²/2·|ṡ|`, `ṡ = (s − s₀)/Δt`.
    ///
    /// Zero for a quasi-static transient or a state without history (nothing to estimate).
    /// The RMS, not the largest node: a cavitation front crossing a node kinks that node's
    /// rate, and one node's kink should not set the step of the whole film.
    pub fn storage_error<S>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY, S>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        earlier: Option<EarlierRate<'_, T, NX, NY>>,
        tol: StorageTolerance<T>,
    ) -> Result<T, SolveError> {
        let st = StorageWeights::of(transient)?;
        let scheme = match *transient {
            Transient::History { scheme, .. } if state.history => scheme,
            _ => return Ok(T::ZERO),
        };
        let dt = st.dt;
        let rows = &ws.solver.rows;
        let (mut sum, mut n) = (T::ZERO, T::ZERO);
        for i in 0..NX {
            for j in 0..NY {
                if rows[i][j] != Row::Flow {
                    continue;
                }
                let (v, s) = self.content_and_rate(state, kin, &st, i, j);
                let s0 = state.rate_prev[i][j];
                let e = match scheme {
                    TimeScheme::Trapezoidal => {
                        let (sb, dtb) = match earlier {
                            Some(EarlierRate { rate, dt: dtb }) if dtb > T::ZERO => {
                                (rate[i][j], dtb)
                            }
                            _ => (s0, dt),
                        };
                        let second = T::TWO * ((s - s0) / dt - (s0 - sb) / dtb) / (dt + dtb);
                        dt * dt * dt / T::from_f64(12.0) * second
                    }
                    TimeScheme::BackwardEuler => dt * (s - s0) * T::HALF,
                };
                let w = e / (tol.atol + tol.rtol * v.abs());
                sum += w * w;
                n += T::ONE;
            }
        }
        if n > T::ZERO {
            let rms = (sum / n).sqrt();
            if rms.is_finite() {
                Ok(rms)
            } else {
                Err(SolveError::NonFinite)
            }
        } else {
            Ok(T::ZERO)
        }
    }
}
