//! What a film solve returns: diagnostics, integrated results and linearised coefficients.

use super::MAX_CHANNELS;

/// Diagnostics of a converged solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SolveInfo {
    /// Newton iterations (Jacobian factorisations).
    pub iterations: u16,
    /// Final scaled residual, dimensionless.
    pub residual: f32,
    /// Number of nodes in the cavitation zone (F < 1, or on the cavitation pressure).
    pub cavitated_nodes: u16,
    /// Number of edge nodes draining freely.
    pub draining_edges: u16,
    /// Edge nodes whose condition (drained or held at ambient) still disagrees with the
    /// converged field after the edge switch was frozen to stop it cycling (zero in a settled
    /// solve). The solve is converged for the conditions it reports; a non-zero count says an
    /// edge node sits on the switch between the two.
    pub unsettled_edges: u16,
}

/// Results of a film solve. Forces and torques act **on the journal** unless named otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FilmOutput<T> {
    /// Film force on the journal (F_X, F_Y), N.
    pub force: [T; 2],
    /// Film moment on the journal about its centre (M_X, M_Y), N·m.
    pub moment: [T; 2],
    /// Minimum film thickness, m.
    pub h_min: T,
    /// Maximum absolute pressure, Pa.
    pub p_max: T,
    /// Minimum lubricant fraction over the whole film, edge nodes included, dimensionless:
    /// the figure the seed plots (its Fig. 17: in non-sealed bearings the minimum sits at
    /// the free-draining edges). A drained edge node's pressure is the zero-gradient
    /// extrapolation of its boundary condition, clamped at the model's floor.
    pub fraction_min: T,
    /// Minimum lubricant fraction over the interior (flux-balance) nodes, dimensionless.
    pub fraction_min_interior: T,
    /// Net volume flow out through both edges, m³/s (negative where a held edge draws in).
    pub side_flow: T,
    /// Volume flow supplied by the grooves and holes, m³/s.
    pub supply_flow: T,
    /// Volume flow into the film through its connecting channels, m³/s (negative: out).
    pub channel_flow: T,
    /// Flow of each channel into the film, m³/s, in the order given
    /// ([`Journal::with_channels`](super::Journal::with_channels)); unused entries zero.
    pub channel_flows: [T; MAX_CHANNELS],
    /// Rate of change of the lubricant volume of the film (∬ ∂(hF)/∂t over the interior
    /// volumes), m³/s.
    pub storage_flow: T,
    /// Volume flow the model creates in the cavitation zone, m³/s (Swift-Stieber only;
    /// zero for mass-conserving models).
    pub cavitation_source: T,
    /// Relative closure error of supply + channels + source = side + storage, scaled by the largest of
    /// these flows and the Couette throughput (u_S + u_H)/2·c·B, dimensionless.
    pub mass_balance_error: T,
    /// Torque of the film on the journal about +Z, N·m (negative: brakes a journal spinning
    /// in +Z).
    pub torque_journal: T,
    /// Torque of the film on the bore about +Z, N·m.
    pub torque_bushing: T,
    /// Power dissipated in the film, W (−(T_S ω_S + T_H ω_H)).
    pub power_loss: T,
    /// Solver diagnostics.
    pub info: SolveInfo,
}

/// Linearised film coefficients at a converged state.
///
/// Generalised coordinates `q = (e_X, e_Y, g_X, g_Y)` (m, m, m/m, m/m) and the conjugate
/// generalised forces `Q = (F_X, F_Y, ∬ y dF_X, ∬ y dF_Y)` (N, N, N·m, N·m); note
/// `∬ y dF_X = M_Y` and `∬ y dF_Y = −M_X`. `stiffness[a][b] = −∂Q_a/∂q_b`,
/// `damping[a][b] = −∂Q_a/∂q̇_b`. The translational 2×2 blocks are the classic 8 coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<T> {
    /// Stiffness K, N/m (translational block; tilt entries N·m/rad, N/rad, N·m/m).
    pub stiffness: [[T; 4]; 4],
    /// Damping C, N·s/m (same layout).
    pub damping: [[T; 4]; 4],
}
