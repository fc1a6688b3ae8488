//! What a film solve returns: diagnostics, integrated results and linearised coefficients.

use super::MAX_CHANNELS;

/// Diagnostics of a converged solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SolveInfo {
    /// Newton iterations (steps, chord steps with old factors included).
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
    /// extrapolation of its boundary condition; where that dips below the model's floor
    /// (p < 0) it is a ghost value, not a film state, and the node does not count.
    pub fraction_min: T,
    /// Minimum lubricant fraction over the interior (flux-balance) nodes, dimensionless.
    pub fraction_min_interior: T,
    /// Net volume flow out through both edges, m³/s (negative where a held edge draws in).
    pub side_flow: T,
    /// The same through each edge, m³/s: `[j = 0, j = NY − 1]` (a journal's `y = −B/2` and
    /// `+B/2` edges; a thrust face's inner and outer radius).
    pub edge_flows: [T; 2],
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
    /// Friction power of the film, W: the power the spinning surfaces put in against their
    /// torques, −(T_S ω_S + T_H ω_H) (zero for a squeeze film, whose surfaces do not spin).
    pub power_loss: T,
    /// Power dissipated in the film by viscous shear, W: `∬ (η F_s (u_H − u_S)²/h +
    /// h³|∇p|²/(12η)) dA` (`F_s` the lubricant fraction where the model's shear scales with
    /// it, else 1), the Couette and the Poiseuille flows' work; what heats the oil. For a
    /// spinning journal close to [`FilmOutput::power_loss`] (they differ by the pressure
    /// work of the flows through the film's boundaries); a squeeze film dissipates the work
    /// of its force on the moving journal. With a temperature field
    /// ([`Workspace::set_temperature_field`](super::Workspace::set_temperature_field)) the
    /// Couette share takes each node's viscosity (as the shear of the torques does), the
    /// Poiseuille share each face's.
    pub dissipation: T,
    /// Gross flow from the supply grooves into their neighbouring land volumes, m³/s (fresh
    /// and recirculated oil entering the lands).
    pub groove_feed: T,
    /// Gross flow from the lands into the supply grooves, m³/s (the film's oil that a groove
    /// receives, carried in by the Couette flow); `groove_feed − groove_return` is the net
    /// groove supply of the lands.
    pub groove_return: T,
    /// Gross flow drawn in through the film's edges, m³/s (≥ 0).
    pub edge_inflow: T,
    /// Gross flow out through the film's edges, m³/s (≥ 0; `edge_outflow − edge_inflow`
    /// is [`FilmOutput::side_flow`]).
    pub edge_outflow: T,
    /// `∬ F/h dA` over the film, m: times `6 k` (the oil's conductivity) the heat
    /// conductance of each wall from the film's mean temperature, W/K, for the parabolic
    /// temperature profile of uniform dissipation across the gap (the lumped thermal
    /// model's, [`crate::thermal`]); the liquid share `F` conducts.
    pub inverse_gap_area: T,
    /// Solver diagnostics.
    pub info: SolveInfo,
}

impl<T: crate::Real> FilmOutput<T> {
    /// Whether every figure is finite (the solve's last check: an integral may overflow the
    /// scalar at absurd kinematics although the film itself converged).
    pub(crate) fn is_finite(&self) -> bool {
        let scalars = [
            self.h_min,
            self.p_max,
            self.fraction_min,
            self.fraction_min_interior,
            self.side_flow,
            self.supply_flow,
            self.channel_flow,
            self.storage_flow,
            self.cavitation_source,
            self.mass_balance_error,
            self.torque_journal,
            self.torque_bushing,
            self.power_loss,
            self.dissipation,
            self.groove_feed,
            self.groove_return,
            self.edge_inflow,
            self.edge_outflow,
            self.inverse_gap_area,
        ];
        scalars
            .iter()
            .chain(self.force.iter())
            .chain(self.moment.iter())
            .chain(self.edge_flows.iter())
            .chain(self.channel_flows.iter())
            .all(|v| v.is_finite())
            && self.info.residual.is_finite()
    }
}

/// Linearised film coefficients at a converged state.
///
/// Generalised coordinates `q = (e_X, e_Y, g_X, g_Y)` (m, m, m/m, m/m) and the conjugate
/// generalised forces `Q = (F_X, F_Y, ∬ y dF_X, ∬ y dF_Y)` (N, N, N·m, N·m); note
/// `∬ y dF_X = M_Y` and `∬ y dF_Y = −M_X`. `stiffness[a][b] = −∂Q_a/∂q_b`,
/// `damping[a][b] = −∂Q_a/∂q̇_b`. The translational 2×2 blocks are the classic 8 coefficients.
///
/// # Which derivative these are
///
/// The fixed-boundary derivative of the discrete film: the sensitivity of the converged state
/// with every row kind held (a Swift-Stieber node on the cavitation pressure stays there, an
/// edge stays draining or held, a supply node stays fed), the two-phase lubricant fraction
/// entering with its slope ∂F/∂p (one-sided, from below, at saturation), and the
/// half-Sommerfeld clip weighting each cell the clip line crosses by its positive share
/// (interpolated between nodes). Except for half-Sommerfeld this is the exact derivative of the
/// force [`Journal::solve`](super::Journal::solve) reports, for perturbations that switch no
/// node (central differences agree to 1e-9); the reported half-Sommerfeld force clips whole
/// nodes, so at that scale its derivative differs from these by an amount first order in Δθ
/// (2 % of C at 160 × 25, ε = 0.8).
///
/// With the cavitation boundary free to move (perturbations that shift the rupture line, the
/// saturation front, the clip line or the drained edges by several nodes) nothing is left out
/// in the continuum limit: a Swift-Stieber rupture boundary has `p = p_cav` and `∂p/∂n = 0`,
/// so its motion changes the force at second order; the two-phase F(p) is continuous, with
/// its slope in the Jacobian; the clipped pressure is zero on the clip line. The discrete force is only piecewise smooth (a kink where a node
/// switches kind, a small step where an edge switches between held and draining), so the
/// coefficients and the trend of the re-solved force differ by a discretisation error.
/// Measured against free-boundary central differences (plain, two-axial-groove and three-lobe
/// bores at ε = 0.2 to 0.8, all models, `tests/kernel/film_coefficient_check.rs`), relative to
/// the largest entry of the 2×2 block: within 2 % at 80 × 13 (1.9 % at worst), except
/// half-Sommerfeld on the three-lobe bore (2.2 %; within 0.7 % at 160 × 13) and the pose of
/// the next paragraph; the worst
/// two-phase and Swift-Stieber cases within 0.4 % on 160 × 25, where small perturbations
/// resolve the derivative and still move the boundary.
///
/// They are the derivative at the pose: where the cavitation zone is about to change its
/// topology (a cavitated pocket closing), the force bends within a small amplitude, and a
/// secant over larger ones differs (the two-groove bore at ε = 0.4: the damping force bends
/// beyond a squeeze velocity of ~0.005·c·ω, and a secant over ±0.08·c·ω differs by about 2 %
/// on any grid).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<T> {
    /// Stiffness K, N/m (translational block; tilt entries N·m/rad, N/rad, N·m/m).
    pub stiffness: [[T; 4]; 4],
    /// Damping C, N·s/m (same layout).
    pub damping: [[T; 4]; 4],
}
