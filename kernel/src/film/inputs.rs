//! What a film solve is given: boundary conditions, channels, the transient treatment, the
//! kinematic state and the solver options.

use crate::Real;
use crate::gap::{Pose, PoseRate};

/// Condition at the two bearing edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Edges {
    /// Held at ambient pressure everywhere: a flooded bearing that may draw oil in where the
    /// film pressure is sub-ambient (the classic design-table assumption).
    Ambient,
    /// Non-sealed, free-draining edges (S 21-23): held at ambient where oil flows out, zero
    /// gradient where a held edge would draw fluid in. The mass-conserving models drain
    /// (two-phase and JFO); half-Sommerfeld and Swift-Stieber keep ambient edges. A
    /// free-draining film needs a supply (groove or hole): without one its only steady state
    /// is an empty film.
    FreeDraining,
}

/// Pressures and conditions at the film boundaries.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Boundary<T> {
    /// Ambient pressure p_amb at the edges, Pa (absolute).
    pub ambient_pressure: T,
    /// Supply pressure p_supply in grooves and holes, Pa (absolute).
    pub supply_pressure: T,
    /// Edge condition.
    pub edges: Edges,
}

/// Most connecting channels one film can have.
pub const MAX_CHANNELS: usize = 8;

/// A connecting channel: a radial hole of radius `r_b` through a floating ring's wall
/// (length `L = r_a − r_i`) from the outer film's circumferential supply groove into this
/// film (physics notes §3).
///
/// Hagen-Poiseuille flow `Q = π r_b⁴/(8 η L)·(p_supply − p_node)` (m³/s, into this film) at
/// the film node nearest the mouth: a mass source or sink of that node's volume, in the
/// Newton system with its exact derivative, so the film and its channels are one coupled
/// solve. The outer end opens into a groove held at [`Boundary::supply_pressure`] (the
/// seed's arrangement: the channels sit at the feed holes of the outer groove), which makes
/// the coupling to the outer film exact and one-way: the outer film's groove supplies
/// `Q_outer_groove + Σ Q_channel`. Put the mouth in a shallow local groove of the bore
/// (an [`crate::AxialGroove`] that is not fed is not offered: model it as bore profile) or
/// accept the point source's grid dependence (a logarithmic pressure peak at the node).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Channel<T> {
    /// Angle of the mouth θ (from +X towards +Y, the film's frame), rad.
    pub angle: T,
    /// Axial position of the mouth from mid-width, m.
    pub axial_position: T,
    /// Channel radius r_b, m.
    pub radius: T,
    /// Channel length L (the ring wall thickness), m.
    pub length: T,
}

/// Treatment of the transient term ∂(hF)/∂t.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Transient<T> {
    /// `F·∂h/∂t`: history-free (steady solves, firmware, coefficients).
    QuasiStatic,
    /// The lubricant history: the change of the lubricant content `V = h F` (m, a film
    /// thickness of liquid) against the last accepted time steps
    /// ([`FilmState::volume_prev`](super::FilmState::volume_prev)), by `scheme`.
    History {
        /// Time step Δt since the last accepted step, s.
        dt: T,
        /// Time discretisation of the content's balance.
        scheme: TimeScheme,
    },
}

impl<T> Transient<T> {
    /// The history transient of the second-order backward difference
    /// over `dt` (s).
    pub const fn bdf2(dt: T) -> Self {
        Self::History {
            dt,
            scheme: TimeScheme::Bdf2,
        }
    }
    /// The history transient of backward Euler over `dt` (s).
    pub const fn backward_euler(dt: T) -> Self {
        Self::History {
            dt,
            scheme: TimeScheme::BackwardEuler,
        }
    }
}

/// Time discretisation of the lubricant balance `∂V/∂t = s` (`V = h F` per node, `s` the
/// net inflow per unit area) over the step from the last accepted one.
///
/// The content schemes ([`TimeScheme::Bdf2`], [`TimeScheme::BackwardEuler`],
/// [`TimeScheme::TrBdf2`]) conserve
/// the lubricant exactly: each node's content obeys the scheme's own recurrence with its net
/// inflow and nothing else, for any motion of the surfaces (the previous contents are
/// stored, not rebuilt from the current gap and its rate); summed over the nodes, the film's
/// content obeys the same recurrence with the flow through its boundary. All four are
/// L-stable: the jump of a node's content where a cavitation front reforms (a kink in time)
/// decays at once instead of ringing, which the trapezoidal rule, A-stable only, does not do
/// (measured: a trapezoidal content history took the Jeffcott run-up's deep whip from about
/// 72 000 steps to 358 000).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TimeScheme {
    /// The variable-step second-order backward difference
    /// `(1+2ω)/(1+ω)·V − (1+ω)·V₋₁ + ω²/(1+ω)·V₋₂ = Δt s` (`ω = Δt/Δt₋₁`): second order
    /// once two steps are stored (the first step after a start is backward Euler).
    Bdf2,
    /// `V − V₋₁ = Δt s`: first order.
    BackwardEuler,
    /// The product rule split `s = F₋₁ ḣ + h (F − F₋₁)/Δt`, with the journal's exact rate
    /// `ḣ` for the gap's part and a backward difference for the fraction's (`F₋₁` the last
    /// accepted fraction, the stored content over the gap at the stored pose). First order,
    /// and conservative only up to `F₋₁ (Δh − ḣ Δt)` per step; but in a full film it is the
    /// exact squeeze of the caller's own rate, which couples to a trapezoidal motion
    /// without the lag of the content's backward differences (measured: in the Jeffcott
    /// run-up the second-order backward difference took 172 000 steps against 72 000).
    Split,
    /// The content's share of a TR-BDF2 step of the whole system (Bank et al. 1985): a
    /// step `Δt` is two solves, each accepted. The first stage, over `γΔt`
    /// (`γ = 2 − √2`, [`TR_BDF2_GAMMA`]), is the trapezoidal rule
    /// `V − V₋₁ = γΔt (s + s₋₁)/2` with the rate `s₋₁` the last step stored; the second,
    /// over `(1 − γ)Δt`, is the variable-step second-order backward difference through the
    /// step's start, its first stage and its end, whose rate at the end is stored for the
    /// next step. Second order, L-stable (a reforming node's content jump decays within
    /// the step instead of ringing as under the trapezoidal rule alone), and exactly
    /// conservative like the other content schemes. With `γ = 2 − √2` both stages have the
    /// same storage weight `2/(γΔt)`, so a caller's iteration matrix serves both.
    ///
    /// The stage is the state's ([`FilmState::is_mid_step`](super::FilmState::is_mid_step)):
    /// the caller solves and accepts the first stage with `dt = γΔt`, then the second with
    /// `dt = (1 − γ)Δt`. Without a stored rate (the first step, or after another scheme)
    /// the first stage is backward Euler.
    TrBdf2,
}

/// `γ = 2 − √2` of [`TimeScheme::TrBdf2`]: the share of a step taken by its trapezoidal
/// stage (the value that makes the scheme L-stable with equal iteration matrices).
pub const TR_BDF2_GAMMA: f64 = 2.0 - core::f64::consts::SQRT_2;

/// `|C|` of [`TimeScheme::TrBdf2`]'s local error `|C|·Δt³·|y'''|` at `γ = 2 − √2`:
/// `C(γ) = (−3γ² + 4γ − 2)/(12 (2 − γ)) = 2/3 − √2/2 = −0.040 440 114 519 880 8…` (the
/// trapezoidal rule's is 1/12), to the last digit of an `f64`.
pub const TR_BDF2_ERROR_CONSTANT: f64 = 0.040_440_114_519_880_8;

/// Kinematic state of one film solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Kinematics<T> {
    /// Journal pose relative to the bore centre.
    pub pose: Pose<T>,
    /// Journal velocity relative to the bore.
    pub rate: PoseRate<T>,
    /// Journal spin ω_S, rad/s (u_S = ω_S R).
    pub omega_journal: T,
    /// Bore (bushing) spin ω_H, rad/s (u_H = ω_H R); 0 for a fixed bore.
    pub omega_bushing: T,
    /// Film temperature, K (viscosity and gas solubility), uniform over the film. While the
    /// solve's workspace holds a temperature field
    /// ([`Workspace::set_temperature_field`](super::Workspace::set_temperature_field)) the
    /// field's node temperatures replace it for both, and this one is only checked to be
    /// finite and positive (an absolute temperature; a negative one gave the two-phase
    /// film a lubricant fraction of −0.97).
    pub temperature: T,
}

impl<T: Real> Kinematics<T> {
    /// A journal at `pose`, at rest except for spin `omega_journal` (rad/s), at `temperature` (K).
    pub fn steady(pose: Pose<T>, omega_journal: T, temperature: T) -> Self {
        Self {
            pose,
            rate: PoseRate::default(),
            omega_journal,
            omega_bushing: T::ZERO,
            temperature,
        }
    }
    pub(super) fn is_finite(&self) -> bool {
        let p = &self.pose;
        let r = &self.rate;
        [
            p.ex,
            p.ey,
            p.gx,
            p.gy,
            r.vx,
            r.vy,
            r.wx,
            r.wy,
            self.omega_journal,
            self.omega_bushing,
            self.temperature,
        ]
        .iter()
        .all(|v| v.is_finite())
            && self.temperature > T::ZERO
    }
}

/// Options of a film solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SolveOptions<T> {
    /// Convergence tolerance on the scaled residual (max-norm of the flux imbalance over the
    /// largest flux term), dimensionless.
    pub tolerance: T,
    /// Newton iteration limit.
    pub max_iterations: u16,
    /// Transient term.
    pub transient: Transient<T>,
}

impl<T: Real> Default for SolveOptions<T> {
    /// `1e-10` in f64, `2e-5` in f32 (a few hundred ulps of the flux terms); 50 iterations;
    /// quasi-static.
    fn default() -> Self {
        let tolerance = if T::EPSILON < T::from_f64(1e-10) {
            T::from_f64(1e-10)
        } else {
            T::from_f64(2e-5)
        };
        Self {
            tolerance,
            max_iterations: 50,
            transient: Transient::QuasiStatic,
        }
    }
}
