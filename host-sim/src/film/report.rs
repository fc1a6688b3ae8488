//! The engineering figures of one film at a static equilibrium, SI: what `whirl bearing`
//! reports for a journal film and for each film of a floating ring.

use super::FilmEquilibrium;
use serde::Serialize;

/// Above this modified Reynolds number the film's fluid inertia, which the Reynolds equation
/// neglects, is no longer small (it is of the order of the viscous forces).
pub const REYNOLDS_WARNING: f64 = 1.0;

/// The modified (squeeze / reduced) Reynolds number `Re* = ρ Ω c² / η` of a film of density
/// `density` (kg/m³), radial clearance `clearance` (m) and viscosity `viscosity` (Pa·s) on a
/// rotor spinning at `omega` (rad/s): the ratio of the fluid's inertia to its viscous forces
/// in a gap of that clearance. `Ω` is the shaft speed for every film — the spin a journal
/// film shears at, and the (synchronous) whirl a squeeze film is driven at — the largest
/// frequency a film sees short of supersynchronous whirl; the Reynolds equation holds for
/// `Re* ≪ 1`.
pub fn modified_reynolds(density: f64, omega: f64, clearance: f64, viscosity: f64) -> f64 {
    density * omega.abs() * clearance * clearance / viscosity
}

/// One film at a static equilibrium, SI: a `whirl bearing` journal film, or either film of a
/// floating ring.
#[derive(Clone, Debug, Serialize)]
#[allow(non_snake_case)]
pub struct FilmReport {
    /// |e|/c (S 33) with the clearance given to [`FilmReport::new`]: journal relative to its
    /// bore (the ring's bore for a ring's inner film, the housing for its outer film).
    pub eccentricity_ratio: f64,
    /// Journal position relative to its bore, m.
    pub position_m: [f64; 2],
    /// Film force on the journal (shaft for the inner film, ring for the outer), N.
    pub force_N: [f64; 2],
    /// Contact force on the journal, N.
    pub contact_force_N: [f64; 2],
    /// Minimum film thickness, m.
    pub min_film_m: f64,
    /// Maximum absolute pressure, Pa.
    pub max_pressure_Pa: f64,
    /// Minimum lubricant fraction over the whole film, edge nodes included (the seed's
    /// figure: in a free-draining bearing the minimum sits at the edges), dimensionless.
    pub min_fraction: f64,
    /// Minimum lubricant fraction over the interior nodes, dimensionless.
    pub min_fraction_interior: f64,
    /// Edge nodes the kernel left with an unsettled draining condition (0: settled).
    pub unsettled_edges: u16,
    /// Film torque on the journal about +Z, N·m.
    pub torque_journal_Nm: f64,
    /// Film torque on the bore about +Z, N·m.
    pub torque_bore_Nm: f64,
    /// Power dissipated, W.
    pub power_loss_W: f64,
    /// Side leakage over both edges, m³/s.
    pub side_flow_m3_s: f64,
    /// Flow from grooves held at supply pressure, m³/s.
    pub supply_flow_m3_s: f64,
    /// Flow in through the channels, m³/s.
    pub channel_flow_m3_s: f64,
    /// Linearised stiffness [[kxx, kxy], [kyx, kyy]] of the film, N/m.
    pub stiffness_N_per_m: [[f64; 2]; 2],
    /// Linearised damping of the film, N·s/m.
    pub damping_N_s_per_m: [[f64; 2]; 2],
    /// Oil-balance closure of the film solve, dimensionless.
    pub mass_balance_rel_error: f64,
    /// Modified Reynolds number ρ Ω c²/η at the shaft speed Ω ([`modified_reynolds`]),
    /// dimensionless: fluid inertia (neglected) matters above 1.
    pub modified_reynolds: f64,
}

impl FilmReport {
    /// The figures of the film at `e`; `clearance` (m) scales the eccentricity ratio.
    /// `modified_reynolds` is the film's [`modified_reynolds`] number.
    pub fn new(e: &FilmEquilibrium, clearance: f64, modified_reynolds: f64) -> Self {
        let l = &e.load;
        let k2 = |m: [[f64; 4]; 4]| [[m[0][0], m[0][1]], [m[1][0], m[1][1]]];
        Self {
            eccentricity_ratio: (e.position[0].powi(2) + e.position[1].powi(2)).sqrt() / clearance,
            position_m: e.position,
            force_N: [l.force[0], l.force[1]],
            contact_force_N: e.contact,
            min_film_m: l.h_min,
            max_pressure_Pa: l.p_max,
            min_fraction: l.fraction_min,
            min_fraction_interior: l.fraction_min_interior,
            unsettled_edges: l.unsettled_edges,
            torque_journal_Nm: l.torque_journal,
            torque_bore_Nm: l.torque_bushing,
            power_loss_W: l.power_loss,
            side_flow_m3_s: l.side_flow,
            supply_flow_m3_s: l.supply_flow,
            channel_flow_m3_s: l.channel_flow,
            stiffness_N_per_m: k2(l.stiffness),
            damping_N_s_per_m: k2(l.damping),
            mass_balance_rel_error: l.mass_balance_error,
            modified_reynolds,
        }
    }
}
