//! The time discretisation of a film's lubricant storage: the weights of the storage rate
//! for each scheme and stage ([`StorageWeights`]), read by the Newton system's assembly and
//! by the history's accept and error estimate.

use super::{FilmState, TimeScheme, Transient};
use crate::Real;
use crate::error::SolveError;

/// Weights of the storage rate `s = w·V − b₁·V₋₁ − b₂·V₋₂` of a history transient (`V = h F`
/// now, `V₋₁`, `V₋₂` the stored contents): the second-order backward difference
/// `w = (1+2ω)/((1+ω)Δt)`, `b₁ = (1+ω)/Δt`, `b₂ = −ω²/((1+ω)Δt)` with `ω = Δt/Δt₋₁` once two
/// steps are stored; backward Euler `w = b₁ = 1/Δt`, `b₂ = 0` otherwise; the trapezoidal
/// stage of TR-BDF2 `w = b₁ = 2/Δt` and `b₂ = 1` on the stored rate `V₋₂ = s₋₁` (then
/// dimensionless); all zero when quasi-static.
#[derive(Clone, Copy, Debug)]
pub(super) struct StorageWeights<T> {
    /// Weight of the content now, 1/s.
    pub(super) w: T,
    /// Weight of the last accepted content, 1/s.
    pub(super) b1: T,
    /// Weight of the content before it, 1/s (of the stored rate, 1, for the trapezoidal
    /// stage).
    pub(super) b2: T,
    /// The step Δt, s (0 when quasi-static).
    pub(super) dt: T,
    /// Whether the second-order weights apply (two steps stored).
    pub(super) second_order: bool,
    /// The product-rule split ([`TimeScheme::Split`]): `s = F₋₁ ḣ + h (F − F₋₁)/Δt`.
    pub(super) split: bool,
    /// The TR-BDF2 stage this solve is, if the scheme is [`TimeScheme::TrBdf2`].
    pub(super) stage: Option<Stage>,
}

/// The stage of a [`TimeScheme::TrBdf2`] solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Stage {
    /// The first (trapezoidal, or backward Euler without a stored rate).
    First,
    /// The second (the backward difference through the step's start and first stage).
    Second,
}

impl<T: Real> StorageWeights<T> {
    /// The weights of `transient` for the history `state` holds, with Δt checked (finite,
    /// positive).
    pub(super) fn of<const NX: usize, const NY: usize>(
        transient: &Transient<T>,
        state: &FilmState<T, NX, NY>,
    ) -> Result<Self, SolveError> {
        let (depth, dt_prev) = (state.depth, state.dt_prev);
        match *transient {
            Transient::QuasiStatic => Ok(Self {
                w: T::ZERO,
                b1: T::ZERO,
                b2: T::ZERO,
                dt: T::ZERO,
                second_order: false,
                split: false,
                stage: None,
            }),
            Transient::History { dt, scheme } => {
                if !(dt.is_finite() && dt > T::ZERO) {
                    return Err(SolveError::NonFinite);
                }
                let inv = T::ONE / dt;
                let one = T::ONE;
                let stage = (scheme == TimeScheme::TrBdf2).then_some(if state.mid_step {
                    Stage::Second
                } else {
                    Stage::First
                });
                // The stored second slot: a content `dt_prev` back, or a rate.
                let content2 = depth >= 2 && !state.rate && dt_prev > T::ZERO;
                let bdf2 = match scheme {
                    TimeScheme::Bdf2 => content2,
                    TimeScheme::TrBdf2 => stage == Some(Stage::Second) && content2,
                    _ => false,
                };
                let trapezoid = stage == Some(Stage::First) && depth >= 2 && state.rate;
                if bdf2 {
                    let om = dt / dt_prev;
                    Ok(Self {
                        w: (one + T::TWO * om) / (one + om) * inv,
                        b1: (one + om) * inv,
                        b2: -(om * om) / (one + om) * inv,
                        dt,
                        second_order: true,
                        split: false,
                        stage,
                    })
                } else if trapezoid {
                    Ok(Self {
                        w: T::TWO * inv,
                        b1: T::TWO * inv,
                        b2: one,
                        dt,
                        second_order: true,
                        split: false,
                        stage,
                    })
                } else {
                    Ok(Self {
                        w: inv,
                        b1: inv,
                        b2: T::ZERO,
                        dt,
                        second_order: false,
                        split: scheme == TimeScheme::Split,
                        stage,
                    })
                }
            }
        }
    }
    /// Whether the transient has a history (else quasi-static).
    #[inline]
    pub(super) fn history(&self) -> bool {
        self.dt > T::ZERO
    }
}
