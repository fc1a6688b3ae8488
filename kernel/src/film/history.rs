//! The lubricant history of a transient film: what a solve reads of the last accepted steps
//! (the contents `V₋₁`, `V₋₂ = h F` per node and the step between them, in the
//! [`FilmState`]), [`Journal::accept`] that stores them, and [`Journal::storage_error`], the
//! local error estimate of the storage's time discretisation for a caller's step control.

use super::assembly::{Stage, StorageWeights};
use super::{FilmState, Journal, Kinematics, NodeTemperatures, Row, Transient, Workspace};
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

/// The content per node (m) at the accepted step before [`FilmState::volume_prev2`]'s, and
/// the step from it to that one (s): the third point of the second-order scheme's error
/// estimate, kept by the caller.
#[derive(Clone, Copy, Debug)]
pub struct EarlierContent<'a, T, const NX: usize, const NY: usize> {
    /// `h F` per node three accepted steps back, m.
    pub volume: &'a Field<T, NX, NY>,
    /// Time from that step to the one of [`FilmState::volume_prev2`], s.
    pub dt: T,
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// The stored contents `(V₋₁, V₋₂)` of node (i, j) (m): the state's, or, for a state that
    /// never accepted a step, a full film at the current gap `h` moved at the current rate
    /// over `dt` (`V₋₁ = h − ḣ Δt`; `V₋₂` unused then).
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
        // (The clamps are no-ops for the nodes of the grid that every caller passes; they
        // keep the indices provably in range where this is not inlined.)
        let (i, j) = (i % NX, j.min(NY - 1));
        if state.depth > 0 {
            (state.volume_prev[i][j], state.volume_prev2[i][j])
        } else {
            (h - self.hdot_node(rate, i, j) * dt, T::ZERO)
        }
    }

    /// The last accepted lubricant fraction of node (i, j): its stored content over its gap
    /// at the stored pose (1, a full film, without a history).
    #[inline]
    pub(super) fn fraction_prev_at(&self, state: &FilmState<T, NX, NY>, i: usize, j: usize) -> T {
        if state.depth > 0 {
            let h = self.h_node(&state.pose_prev, i, j);
            if h > T::ZERO {
                return state.volume_prev[i][j] / h;
            }
        }
        T::ONE
    }

    /// Content `V = h F` (m) of node (i, j) at the state's solution under `kin`, with the
    /// lubricant fraction at the temperatures `temps`.
    fn content(
        &self,
        state: &FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        temps: NodeTemperatures<'_, T, NX, NY>,
        i: usize,
        j: usize,
    ) -> T {
        // (The clamps are no-ops for the nodes of the grid that every caller passes; they
        // keep the indices provably in range where this is not inlined.)
        let (i, j) = (i % NX, j.min(NY - 1));
        let h = self.h_node(&kin.pose, i, j);
        let f = self
            .cavitation
            .fraction(state.pressure[i][j], temps.at(i, j))
            .f;
        h * f
    }

    /// Marks the state's solution, solved at `kin` with `transient`, as the accepted time
    /// step: its content `h F` per node becomes the last of the history (the one before it
    /// moves back a place), for the next [`Transient::History`] solve. After a quasi-static
    /// solve the history restarts from this content alone (the next history step is then
    /// backward Euler). The second stage of a [`TimeScheme::TrBdf2`](super::TimeScheme)
    /// step stores the content's rate at its end instead of the content before it (the
    /// first stage of the next step reads it).
    ///
    /// Call it with the kinematics and transient of the solve that left the state (another
    /// pose would store another film's content). Errors: a non-finite or non-positive Δt.
    ///
    /// The contents take the lubricant fraction at the uniform [`Kinematics::temperature`]:
    /// for a film solved with a temperature field use [`Journal::accept_in`] (the same
    /// contents where the fraction does not depend on the temperature: every model but the
    /// two-phase one).
    pub fn accept(
        &self,
        state: &mut FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        self.accept_at(
            state,
            kin,
            NodeTemperatures::Uniform(kin.temperature),
            transient,
        )
    }

    /// [`Journal::accept`] at the temperatures of the workspace `ws` the state was solved
    /// in: its temperature field if it holds one
    /// ([`Workspace::set_temperature_field`](super::Workspace::set_temperature_field)),
    /// else [`Kinematics::temperature`] (then the same as [`Journal::accept`]).
    pub fn accept_in<S>(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY, S>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        self.accept_at(
            state,
            kin,
            ws.solver.temperatures(kin.temperature),
            transient,
        )
    }

    fn accept_at(
        &self,
        state: &mut FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        temps: NodeTemperatures<'_, T, NX, NY>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        let st = StorageWeights::of(transient, state)?;
        if st.stage == Some(Stage::Second) {
            // The rate at the step's end, `s = w V − b₁ V₋₁ − b₂ V₋₂`: the net inflow per
            // unit area the solve balanced.
            for i in 0..NX {
                for j in 0..NY {
                    let v = self.content(state, kin, temps, i, j);
                    let h = self.h_node(&kin.pose, i, j);
                    let (v1, v2) = self.history_at(state, &kin.rate, st.dt, h, i, j);
                    let b2v2 = if st.b2 == T::ZERO {
                        T::ZERO
                    } else {
                        st.b2 * v2
                    };
                    state.volume_prev2[i][j] = st.w * v - st.b1 * v1 - b2v2;
                    state.volume_prev[i][j] = v;
                }
            }
            state.pose_prev = kin.pose;
            state.dt_prev = st.dt;
            state.depth = 2;
            state.rate = true;
            state.mid_step = false;
            return Ok(());
        }
        let shift = st.history() && state.depth > 0;
        for i in 0..NX {
            for j in 0..NY {
                let v = self.content(state, kin, temps, i, j);
                if shift {
                    state.volume_prev2[i][j] = state.volume_prev[i][j];
                }
                state.volume_prev[i][j] = v;
            }
        }
        state.pose_prev = kin.pose;
        if shift {
            state.dt_prev = st.dt;
            state.depth = 2;
        } else {
            state.dt_prev = T::ZERO;
            state.depth = 1;
        }
        state.rate = false;
        state.mid_step = st.stage == Some(Stage::First);
        Ok(())
    }

    /// The storage's local error estimate over the step just solved (the state's solution
    /// at `kin` with the history `transient`, `ws` the workspace of that solve, whose
    /// temperature field, if any, sets the contents' lubricant fractions), in units of
    /// `tol`: the root mean square over the film's flow nodes of each node's content error
    /// divided by `tol.atol + tol.rtol·|V|`. A step control accepts the step when it is ≤ 1
    /// (as for the motion's own error).
    ///
    /// - Second-order backward difference (two steps stored): `|e| = 2/9·Δt³·|V'''|`, with
    ///   `V'''` six times the third divided difference of the content through this step,
    ///   the two stored ones and `earlier` (zero without it).
    /// - Backward Euler (or its first step): `|e| = Δt²/2·|V''|`, `V''` twice the second
    ///   divided difference through this step and the two stored ones (zero with fewer).
    ///
    /// - TR-BDF2, after a step's second stage (the stored contents are then the step's
    ///   start and its first stage, `earlier` the previous step's first stage):
    ///   `|e| = |C(γ)|·Δt³·|V'''|` of the whole step `Δt`, with the scheme's error
    ///   constant `C(γ) = (−3γ² + 4γ − 2)/(12 (2 − γ))` (−0.0404 at `γ = 2 − √2`) and
    ///   `V'''` from the same third divided difference. After a first stage:
    ///   [`SolveError::SchemeMismatch`] (the error is the whole step's).
    ///
    /// Zero for a quasi-static transient. The RMS, not the largest node: a cavitation front
    /// crossing a node kinks that node's content in time, and one node's kink should not set
    /// the step of the whole film.
    pub fn storage_error<S>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY, S>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        earlier: Option<EarlierContent<'_, T, NX, NY>>,
        tol: StorageTolerance<T>,
    ) -> Result<T, SolveError> {
        let st = StorageWeights::of(transient, state)?;
        if st.stage == Some(Stage::First) {
            return Err(SolveError::SchemeMismatch);
        }
        // (A stored rate is not a content: after TR-BDF2, another scheme's first step has
        // one content only.)
        if !st.history() || state.depth < 2 || state.rate || !(state.dt_prev > T::ZERO) {
            return Ok(T::ZERO);
        }
        let (d0, d1) = (st.dt, state.dt_prev);
        // `|e| = k·V'''`: the backward difference's `2/9·Δt³`, or TR-BDF2's `|C(γ)|·Δt³` of
        // the whole step `Δt = d0 + d1` (its first stage took `γ = d1/Δt` of it).
        let k = if st.stage == Some(Stage::Second) {
            let step = d0 + d1;
            let g = d1 / step;
            let c = (T::from_f64(-3.0) * g * g + T::from_f64(4.0) * g - T::TWO)
                / (T::from_f64(12.0) * (T::TWO - g));
            c.abs() * step * step * step
        } else {
            T::from_f64(2.0 / 9.0) * d0 * d0 * d0
        };
        let earlier = match earlier {
            Some(e) if e.dt > T::ZERO => Some(e),
            _ => None,
        };
        if st.second_order && earlier.is_none() {
            return Ok(T::ZERO);
        }
        let rows = &ws.solver.rows;
        let temps = ws.solver.temperatures(kin.temperature);
        let (mut sum, mut n) = (T::ZERO, T::ZERO);
        for i in 0..NX {
            for j in 0..NY {
                if rows[i][j] != Row::Flow {
                    continue;
                }
                let v = self.content(state, kin, temps, i, j);
                let (v1, v2) = (state.volume_prev[i][j], state.volume_prev2[i][j]);
                // Divided differences through t, t − Δt, t − Δt − Δt₋₁ (and one more).
                let dd1a = (v - v1) / d0;
                let dd1b = (v1 - v2) / d1;
                let dd2a = (dd1a - dd1b) / (d0 + d1);
                let e = match earlier {
                    Some(EarlierContent { volume, dt: d2 }) if st.second_order => {
                        let dd1c = (v2 - volume[i][j]) / d2;
                        let dd2b = (dd1b - dd1c) / (d1 + d2);
                        let dd3 = (dd2a - dd2b) / (d0 + d1 + d2);
                        T::from_f64(6.0) * k * dd3
                    }
                    _ => d0 * d0 * dd2a,
                };
                let w = e / (tol.atol + tol.rtol * v.abs());
                sum += w * w;
                n += T::ONE;
            }
        }
        rms(sum, n)
    }
}

/// `√(sum/n)` of `n` squared errors (zero without any), checked finite.
fn rms<T: Real>(sum: T, n: T) -> Result<T, SolveError> {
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
