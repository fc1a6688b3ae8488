//! The film layer: one abstraction of an oil film for everything above it.
//!
//! A film is a kernel film ([`whirl_kernel::Journal`]) with its state (warm start, lubricant
//! history) and workspace, behind the object-safe trait [`FilmBearing`]: motion in
//! ([`FilmMotion`]), loads and their linearisation out ([`FilmLoad`]), history accepted or
//! rejected, temperature set. `whirl bearing`, floating rings and the run-up all call films
//! through this trait only; the grid size and the cavitation model are chosen once, in
//! [`build_film`] (the journal films' grid x cavitation dispatch; a thrust face's is
//! [`build_thrust`], behind [`ThrustBearing`], and [`ThrustAsFilm`] makes it a run-up film).
//!
//! | file | owns |
//! |---|---|
//! | `mod.rs` | the trait and its value types |
//! | `journal.rs` | the kernel-backed journal / squeeze film: case tables -> kernel film, the grid x cavitation dispatch |
//! | `cavitation.rs` | the one mapping of a `[cavitation]` table onto the kernel's models, for every film kind |
//! | `contact.rs` | the contact law of a film's surfaces (floating rings) |
//! | `equilibrium.rs` | the static equilibrium of one film's journal under a load (the host's one Newton-equilibrium helper) |
//! | `report.rs` | the engineering figures of one film at equilibrium ([`FilmReport`]) |
//! | `thrust.rs` | the kernel-backed thrust film (one state per pad) behind [`ThrustBearing`], its grid x cavitation dispatch |
//!
//! Layer: uses [`crate::config`] and the kernel; used by [`crate::bearing`], [`crate::ring`],
//! [`crate::runup`] and the CLI.

mod cavitation;
mod contact;
mod equilibrium;
mod journal;
pub mod persist;
mod report;
mod thrust;

pub use contact::{Contact, ContactLoad};
pub use equilibrium::{
    EQUILIBRIUM_MAX_STEP, FilmEquilibrium, cap_step, film_equilibrium, start_along,
};
pub use journal::{FilmSpec, build_film};
pub use report::{FilmReport, REYNOLDS_WARNING, modified_reynolds};
pub(crate) use thrust::table_value;
pub use thrust::{ThrustAsFilm, ThrustBearing, ThrustLoad, ThrustMotion, ThrustSpec, build_thrust};

use crate::SimError;

/// Journal kinematics in the film's frame (physics notes §1).
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmMotion {
    /// Journal pose relative to the bore: (e_X, e_Y, g_X, g_Y), m and m/m.
    pub pose: [f64; 4],
    /// Its time derivative, m/s and 1/s.
    pub rate: [f64; 4],
    /// Journal spin, rad/s.
    pub omega: f64,
    /// Bore (bushing) spin, rad/s: a full-floating ring's speed in its outer film's bore
    /// and in the inner film, 0 for a fixed bore.
    pub omega_bushing: f64,
}

/// Film forces and their linearisation at one state.
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmLoad {
    /// Generalised forces on the journal conjugate to the pose: (F_X, F_Y, ∬y dF_X, ∬y dF_Y),
    /// N and N·m.
    pub force: [f64; 4],
    /// Stiffness −∂Q/∂q in the same generalised coordinates (only when requested).
    pub stiffness: [[f64; 4]; 4],
    /// Damping −∂Q/∂q̇.
    pub damping: [[f64; 4]; 4],
    /// Minimum lubricant fraction over the whole film (edges included: the seed's figure).
    pub fraction_min: f64,
    /// Minimum lubricant fraction over the interior (flux-balance) nodes.
    pub fraction_min_interior: f64,
    /// Minimum film thickness, m.
    pub h_min: f64,
    /// Maximum absolute pressure, Pa.
    pub p_max: f64,
    /// Torque of the film on the journal about +Z, N·m.
    pub torque_journal: f64,
    /// Torque of the film on the bore about +Z, N·m.
    pub torque_bushing: f64,
    /// Friction power of the film, W (the spinning surfaces' torques times their speeds).
    pub power_loss: f64,
    /// What the lumped energy balance reads: the viscous dissipation (W, shear and
    /// pressure-flow work: a squeeze film heats too), the grooves' gross feed and return,
    /// the other inflow (edges, channels) and the wall conduction factor ∬F/h dA
    /// ([`whirl_kernel::FilmFlows`]).
    pub flows: whirl_kernel::FilmFlows<f64>,
    /// Net volume flow out over both edges, m³/s.
    pub side_flow: f64,
    /// Volume flow from the grooves held at supply pressure, m³/s.
    pub supply_flow: f64,
    /// Volume flow in through the connecting channels, m³/s.
    pub channel_flow: f64,
    /// Flow of each channel into the film, m³/s (unused entries zero).
    pub channel_flows: [f64; whirl_kernel::MAX_CHANNELS],
    /// Rate of change of the film's lubricant volume, m³/s.
    pub storage_flow: f64,
    /// Relative closure error of the film's oil balance.
    pub mass_balance_error: f64,
    /// Kernel Newton iterations of this solve.
    pub iterations: u16,
    /// Edge nodes whose free-draining condition the kernel left disagreeing with the
    /// converged field (its edge switch frozen against cycling); zero when settled.
    pub unsettled_edges: u16,
}

/// Stiffness and damping in the film's generalised coordinates (as [`FilmLoad`]).
pub type Matrices4 = ([[f64; 4]; 4], [[f64; 4]; 4]);

/// Which linearised coefficients a film solve fills in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linearise {
    /// None: forces and film figures only.
    No,
    /// The displacement and velocity columns (e_X, e_Y, v_X, v_Y) of all four rows: for a
    /// journal without tilt coordinates (a ring's outer film, `tilt = false`). The tilt
    /// columns are left zero; half the kernel's sensitivity work.
    Translation,
    /// All eight columns.
    Full,
}

/// A film bearing of the run-up.
pub trait FilmBearing: Send {
    /// Solves the film at `motion`. `dt` is the time since the last accepted step (history
    /// transient) or `None` (quasi-static). `linearise` says which coefficients are filled in.
    fn evaluate(
        &mut self,
        motion: &FilmMotion,
        dt: Option<f64>,
        linearise: Linearise,
    ) -> Result<FilmLoad, SimError>;
    /// Sets the time scheme of the history solves ([`whirl_kernel::TimeScheme`]; default
    /// `Split`).
    fn set_history_scheme(&mut self, scheme: whirl_kernel::TimeScheme);
    /// Makes the last solution the accepted time step (lubricant history): its lubricant
    /// content and rate per node become the history of the next history solve.
    fn accept(&mut self) -> Result<(), SimError>;
    /// Makes the last solution the history of the next solve without making it the step
    /// [`FilmBearing::reject`] returns to: the first stage of a TR-BDF2 step
    /// ([`whirl_kernel::TimeScheme::TrBdf2`]), whose second stage reads it.
    fn accept_stage(&mut self) -> Result<(), SimError>;
    /// Restores the last accepted step (history and pressure field as warm start),
    /// dropping any stage accepted since.
    fn reject(&mut self);
    /// Local error estimate of the lubricant history over the step of the last solve, in
    /// tolerances (≤ 1: acceptable): the RMS over the film's nodes of the storage's time
    /// discretisation error of each node's lubricant content (m), against `atol` (m) +
    /// `rtol`·content ([`whirl_kernel::Journal::storage_error`]). Zero for a quasi-static
    /// solve.
    fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError>;
    /// Frequency-dependent stiffness and damping at whirl frequency `whirl` (rad/s) about the
    /// film's current (converged, quasi-static) solution at `motion`, with the lubricant
    /// storage of the mass-conserving film ([`whirl_kernel::Journal::dynamic_coefficients`]).
    fn dynamic_coefficients(
        &mut self,
        motion: &FilmMotion,
        whirl: f64,
    ) -> Result<Matrices4, SimError>;
    /// Static equilibrium of the journal under the external `load` (N, on the journal) by the
    /// kernel's Newton ([`whirl_kernel::Journal::equilibrium`]) from the start `motion`
    /// (zero rates, quasi-static); returns the equilibrium motion and the film's load there,
    /// linearised as `linearise` says (coefficients of the converged solution, no re-solve).
    fn equilibrium(
        &mut self,
        load: [f64; 2],
        motion: &FilmMotion,
        linearise: Linearise,
    ) -> Result<(FilmMotion, FilmLoad), SimError>;
    /// Mean clearance of the bore, m.
    fn mean_clearance(&self) -> f64;
    /// Writes everything of the film that its later solves read (kernel states, accepted
    /// history, the workspace's Newton memory, the last solve's kinematics, temperature and
    /// clearance) for a run's checkpoint: [`FilmBearing::restore_state`] on a film built from
    /// the same case continues bit for bit.
    fn save_state(&mut self, out: &mut persist::Encoder);
    /// Reads back what [`FilmBearing::save_state`] wrote (a malformed payload marks the
    /// decoder failed; the caller checks it).
    fn restore_state(&mut self, inp: &mut persist::Decoder<'_>);
    /// A copy of this film with the same kernel state and accepted history and a fresh
    /// workspace (for an analysis that must leave this film as it is).
    fn boxed_clone(&self) -> Box<dyn FilmBearing>;
    /// Film temperature used by the next solves, K.
    fn temperature(&self) -> f64;
    /// Sets the film temperature (viscosity, gas solubility) of the next solves, K.
    fn set_temperature(&mut self, kelvin: f64);
    /// The uniform change of the bore clearance in force, m (0 as built).
    fn clearance_change(&self) -> f64;
    /// Changes the bore clearance uniformly by `change` (m, from the clearance as built;
    /// a thermal clearance change), carrying the lubricant history across with each node's
    /// fraction kept ([`whirl_kernel::Journal::carry_history`]). A thrust face ignores it
    /// (its gap is the runner's axial position; the rotor's axial growth is not modelled).
    fn set_clearance_change(&mut self, change: f64) -> Result<(), SimError>;
    /// The flows of the last solve face by face, with the node viscosities it used (what a
    /// 3-D energy equation convects: [`crate::thermal::energy`]). Errors before any solve,
    /// and for a film kind that does not offer it.
    fn flow_field(&mut self) -> Result<crate::thermal::energy::FlowField, SimError> {
        Err(SimError::Numerics(
            "this film kind offers no flow field for the 3-D thermal model".into(),
        ))
    }
    /// Sets a viscosity (Pa s) and temperature (K) per node for the next solves (row-major
    /// `i·ny + j`, [`whirl_kernel::Workspace::set_viscosity_field`]), or clears them
    /// (`None`: the uniform [`FilmBearing::temperature`] again).
    fn set_viscosity_field(&mut self, field: Option<(&[f64], &[f64])>) -> Result<(), SimError> {
        let _ = field;
        Err(SimError::Numerics(
            "this film kind takes no viscosity field".into(),
        ))
    }
}

/// One value per node of an `NX x NY` grid, boxed.
pub(crate) type NodeGrid<const NX: usize, const NY: usize> = Box<[[f64; NY]; NX]>;

/// Row-major node fields (`eta` Pa s, `temp` K, `NX * NY` each) as the kernel's grids, or an
/// error naming `what` (the film) and the lengths.
pub(crate) fn node_grids<const NX: usize, const NY: usize>(
    what: &str,
    eta: &[f64],
    temp: &[f64],
) -> Result<(NodeGrid<NX, NY>, NodeGrid<NX, NY>), SimError> {
    if eta.len() != NX * NY || temp.len() != NX * NY {
        return Err(SimError::Numerics(format!(
            "{what}: a field of {} viscosities and {} temperatures for {NX} x {NY} nodes",
            eta.len(),
            temp.len()
        )));
    }
    let mut e = Box::new([[0.0; NY]; NX]);
    let mut t = Box::new([[0.0; NY]; NX]);
    for i in 0..NX {
        for j in 0..NY {
            e[i][j] = eta[i * NY + j];
            t[i][j] = temp[i * NY + j];
        }
    }
    Ok((e, t))
}
