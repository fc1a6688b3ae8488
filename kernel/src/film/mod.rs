//! Journal and squeeze films: the Reynolds equation (S 19) by finite volumes with a choice of
//! cavitation model, solved by Newton-Raphson with a heap-free periodic block solver.
//!
//! # Indexing convention
//!
//! See [`crate::grid`]: cells `i` around (periodic), nodes `j` across the width with the
//! edge nodes `j = 0, NY − 1` carrying boundary conditions. Interior nodes inside supply
//! grooves (the [`Gap`](crate::gap::Gap)'s `fed` points) are held at the supply pressure.
//!
//! # What the caller provides / owns
//!
//! The caller owns a [`Journal`] (built once: geometry sampled, parameters validated), one
//! [`FilmState`] per film (pressure field for warm starts, lubricant field of the last accepted
//! time step) and a [`Workspace`] (Jacobian blocks and scratch, reusable across films of the
//! same shape; a [`SolveWorkspace`] when only [`Journal::solve`] is called). [`Journal::solve`]
//! mutates the state and the workspace only. Nothing allocates, and no call keeps a field on
//! the stack: on the host box the state and workspace (they are `O(NX·NY²)`).
//!
//! # Discretisation (physics notes §2)
//!
//! Mass flux per unit length, liquid density divided out (`F_D·p = F`):
//! `q_x = −h³/(12η)·∂p/∂x + (u_S + u_H)/2·h·F`, `q_y = −h³/(12η)·∂p/∂y`, and the balance
//! `∇·q + ∂(hF)/∂t = 0`. Poiseuille fluxes use the face gap (`h` at the x-face, the mean of
//! the nodes at y-faces); the Couette flux uses the face gap times the **upwind** lubricant
//! fraction. Transient term: `F·∂h/∂t` ([`Transient::QuasiStatic`], history-free) or the
//! lubricant history ([`Transient::History`]): the node's content `V = h F` against the
//! contents of the last accepted steps (or the last content and its rate), stored in the
//! [`FilmState`], by the stages of TR-BDF2, the second-order backward difference or
//! backward Euler ([`TimeScheme`]); the storage term of the balance
//! is the scheme's rate `s`. Each content follows the scheme's recurrence with its net
//! inflow and nothing else: mass conserving exactly in time, for any motion (a clearance
//! that changes with temperature too).
//!
//! # Viscosity and temperature
//!
//! A solve runs at one film temperature ([`Kinematics::temperature`]), or, when its workspace
//! holds one, at a temperature field per node ([`Workspace::set_temperature_field`], e.g.
//! from a thermal model): the nodes' viscosities (from the fluid's law, once, when the field
//! is set) enter the Poiseuille conductances (a face at the mean of its two nodes'
//! viscosities: piecewise-constant viscosity in series; across a bore step each part at its
//! own; across a supply groove's edge the land node's), the channel inflows (the mouth's),
//! the shear, torques and dissipation (the node's); the node temperatures enter the gas
//! solubility (the two-phase lubricant fraction) wherever it is evaluated. Without a field
//! the solver runs exactly as it did before fields existed (the field's terms are a
//! separate pass or loop, selected once per call).
//!
//! # Boundary conditions (S 21-23)
//!
//! Supply grooves: `p = p_supply`. Edges: `p = p_amb`, except for models with free-draining
//! edges (two-phase, JFO) where an edge whose neighbouring interior node is below ambient
//! pressure gets `3p₀ − 4p₁ + p₂ = 0` (zero gradient, no air drawn in; for JFO in its
//! universal variable, so a cavity at the edge draws neither air nor oil). The physics notes phrase the
//! switch as "F < 1 at the edge node"; with `p_amb < p_sat` (the usual case) an edge held at
//! ambient always has `F < 1`, so that literal test would drain every edge and remove the
//! film's pressure reference. We therefore test the flow direction: an edge drains freely
//! where a held edge would draw fluid in. When `p_sat = p_amb` both tests coincide. The
//! switch is re-decided every Newton iteration and frozen after half the iteration budget; a
//! converged solve re-checks frozen edges (freeing them once more if one disagrees) and
//! counts what stays unsettled in [`SolveInfo::unsettled_edges`].
//!
//! # Supply grooves' edges
//!
//! A supply groove (the [`Gap`](crate::gap::Gap)'s `fed` region) is held at the supply
//! pressure up to its edge, located between the nodes to 1/256 of a cell: a face across the
//! edge conducts through its land part alone (at that part's gap), the land node's volume
//! ends halfway to the edge, and the force integrals take the supply pressure over the
//! groove's true footprint. Across the width the force integrals add the first
//! Euler-Maclaurin correction of each land (exact for the parabolic axial profile).
//!
//! # Forces and sign conventions
//!
//! `F_X = −∬ p_load cos θ R dθ dy`, `F_Y = −∬ p_load sin θ R dθ dy` with the gauge load
//! pressure of the model (physics notes §2): the force **on the journal**. Moments about the
//! film centre: `M_X = −∬ y dF_Y`, `M_Y = +∬ y dF_X` (right-handed, Z along the axis).
//!
//! # Where the code lives
//!
//! This file holds the core types ([`Journal`], [`FilmState`], [`Workspace`]) and the
//! stencil's periodic neighbours; each concern of the solver has its own file, all of them
//! `impl` blocks of [`Journal`] (their public items are re-exported here):
//!
//! - `inputs.rs`: what a solve is given: [`Edges`], [`Boundary`], [`Channel`],
//!   [`Transient`], [`Kinematics`], [`SolveOptions`];
//! - `outputs.rs`: what it returns: [`SolveInfo`], [`FilmOutput`], [`Coefficients`];
//! - `build.rs`: [`Journal::new`], [`Journal::with_channels`]: validation, the bore sampled on
//!   the grid (the pose-independent geometry), the channel map; the gap and its rate of a pose;
//! - `assembly.rs`: the Newton system: face constants and coefficients, lubricant fractions,
//!   the flux residual of a volume, the row decisions, residual and Jacobian assembly;
//! - `newton.rs`: [`Journal::solve`]: damped Newton with chord steps (full steps for the
//!   piecewise-linear JFO model), the residual norm of the line search, the diagnostics;
//! - `integration.rs`: forces, moments, flows and friction of a converged film;
//!   [`Journal::fraction_field`];
//! - `fluxes.rs`: [`Journal::fluxes_in`]: a converged film's flows face by face (what an
//!   energy equation convects);
//! - `faces.rs`: the faces across a groove's edge or a bore step: land parts, land volumes,
//!   series conductances;
//! - `storage.rs`: the storage weights of each time scheme and stage;
//! - `history.rs`: the lubricant history: [`Journal::accept`], [`Journal::storage_error`];
//! - `coefficients.rs`: [`Journal::coefficients`], [`Journal::coefficients_translational`]:
//!   factorisation at the state, analytic residual derivatives, force responses;
//! - `dynamic.rs`: [`Journal::dynamic_coefficients`]: the complex sensitivity system by
//!   restarted GMRES;
//! - `equilibrium.rs`: [`Journal::equilibrium`];
//! - `block.rs`: the periodic block-tridiagonal LU of the Jacobian;
//! - `tests.rs`: unit tests.

mod block;

use crate::Real;
use crate::error::{ParamError, positive};
use crate::fluid::Fluid;
use crate::gap::Pose;
use crate::grid::{Field, Grid};
use block::BlockCyclic;

/// Where a call takes the film temperature of each node from (the gas solubility).
#[derive(Clone, Copy)]
pub(super) enum NodeTemperatures<'a, T, const NX: usize, const NY: usize> {
    /// One temperature, K: the kinematics'.
    Uniform(T),
    /// The workspace's field, K.
    Field(&'a Field<T, NX, NY>),
}

impl<T: Copy, const NX: usize, const NY: usize> NodeTemperatures<'_, T, NX, NY> {
    /// The temperature of node (i, j), K (the indices clamped into range: no panic path).
    #[inline]
    pub(super) fn at(&self, i: usize, j: usize) -> T {
        match self {
            Self::Uniform(t) => *t,
            Self::Field(f) => f[i % NX][j % NY],
        }
    }
}

mod assembly;
mod build;
mod coefficients;
mod dynamic;
mod equilibrium;
mod faces;
mod fluxes;
mod history;
mod inputs;
mod integration;
mod newton;
mod outputs;
mod persist;
mod storage;

use assembly::Row;
pub(crate) use build::Polar;
use build::{ChannelNode, Geometry};
pub use coefficients::{CoefficientScratch, TranslationalScratch, TranslationalWorkspace};
pub use fluxes::{FilmFluxes, NodeKind};
pub use history::{EarlierContent, StorageTolerance};
pub use inputs::{
    Boundary, Channel, Edges, Kinematics, MAX_CHANNELS, SolveOptions, TR_BDF2_ERROR_CONSTANT,
    TR_BDF2_GAMMA, TimeScheme, Transient,
};
pub use outputs::{Coefficients, FilmOutput, SolveInfo};
pub use persist::StateVisitor;

/// A film between a journal and a bore: geometry, cavitation model, fluid and boundary
/// pressures. Built once, solved many times (`&self`).
///
/// `P` selects the polar form of a thrust face ([`crate::thrust`]; `false`, the default: a
/// journal): a type parameter, so a journal's solver carries none of the polar form's terms.
#[derive(Clone, Copy, Debug)]
pub struct Journal<T, C, const NX: usize, const NY: usize, const P: bool = false> {
    /// Grid (radius, width).
    pub grid: Grid<T, NX, NY>,
    /// Cavitation model.
    pub cavitation: C,
    /// Lubricant.
    pub fluid: Fluid<T>,
    /// Boundary pressures.
    pub boundary: Boundary<T>,
    geometry: Geometry<T, NX, NY>,
    drains: bool,
    channels: [ChannelNode<T>; MAX_CHANNELS],
    n_channels: u8,
}

/// Mutable state of one film: pressure (warm start) and the lubricant of the last accepted
/// time steps (transient history).
///
/// The history is the lubricant content `V = h F` per node (m: the liquid's film thickness)
/// at the last two accepted steps and the step between them, as [`Journal::accept`] left
/// them. A state that never accepted a step has no history: a [`Transient::History`] solve
/// then starts from a full film at the current gap, moved at the current rate
/// (`V₋₁ = h − ḣ Δt`, one backward-Euler step).
#[derive(Clone, Copy, Debug)]
pub struct FilmState<T, const NX: usize, const NY: usize> {
    /// The film's unknowns at the nodes, Pa: the absolute pressure, except for the JFO model
    /// ([`ElrodAdams`](crate::ElrodAdams)), whose unknown is its universal variable (the
    /// pressure in the full film, `p_cav − P_s (1 − θ)` in the cavitated zone). The film
    /// pressure of any model is [`Journal::pressure_field`].
    pub pressure: Field<T, NX, NY>,
    /// Lubricant content `h F` of the last accepted time step, m (meaningful when
    /// [`FilmState::history_depth`] ≥ 1).
    pub volume_prev: Field<T, NX, NY>,
    /// Lubricant content of the accepted step before it, m (depth 2); or, when
    /// [`FilmState::holds_rate`], the content's rate `dV/dt` at the last accepted step, m/s
    /// (the net inflow per unit area there: what the trapezoidal stage of
    /// [`TimeScheme::TrBdf2`] reads).
    pub volume_prev2: Field<T, NX, NY>,
    /// Time between those two steps, s (depth 2).
    pub dt_prev: T,
    /// Journal pose of the last accepted step (the gap its content was stored in).
    pub pose_prev: Pose<T>,
    depth: u8,
    /// `volume_prev2` holds the content's rate, not a content ([`TimeScheme::TrBdf2`]
    /// after its second stage).
    rate: bool,
    /// The last accepted solve was the first stage of a [`TimeScheme::TrBdf2`] step: the
    /// next such solve is the step's second stage.
    mid_step: bool,
    warm: bool,
}

impl<T: Real, const NX: usize, const NY: usize> FilmState<T, NX, NY> {
    /// A cold state: ambient pressure, no history. The first solve starts from the
    /// full-film (linear) solution. `const`, so firmware can place a state in a `static`.
    pub const fn new(ambient_pressure: T) -> Self {
        Self {
            pressure: [[ambient_pressure; NY]; NX],
            volume_prev: [[T::ZERO; NY]; NX],
            volume_prev2: [[T::ZERO; NY]; NX],
            dt_prev: T::ZERO,
            pose_prev: Pose {
                ex: T::ZERO,
                ey: T::ZERO,
                gx: T::ZERO,
                gy: T::ZERO,
            },
            depth: 0,
            rate: false,
            mid_step: false,
            warm: false,
        }
    }
    /// Forgets the warm start (the next solve starts cold); the history stays.
    pub fn reset(&mut self) {
        self.warm = false;
    }
    /// Whether the next solve warm-starts from [`FilmState::pressure`].
    pub fn is_warm(&self) -> bool {
        self.warm
    }
    /// Accepted steps the history holds: 0 (none), 1 ([`FilmState::volume_prev`]) or 2
    /// (and [`FilmState::volume_prev2`], [`FilmState::dt_prev`]).
    pub fn history_depth(&self) -> u8 {
        self.depth
    }
    /// Whether [`FilmState::volume_prev2`] holds the content's rate at the last accepted
    /// step (m/s) rather than the content before it: set by the second stage of a
    /// [`TimeScheme::TrBdf2`] step, the first stage of the next reads it.
    pub fn holds_rate(&self) -> bool {
        self.rate && self.depth >= 2
    }
    /// Whether the last accepted solve was the first stage of a [`TimeScheme::TrBdf2`] step
    /// (the next TR-BDF2 solve is then its second stage).
    pub fn is_mid_step(&self) -> bool {
        self.mid_step
    }
    /// Sets the history directly (a restart, or a film whose clearance was rebuilt): the
    /// last accepted content `volume` (m) per node at the journal pose `pose` and,
    /// optionally, the one before it with the step between them, `(content, Δt)` (m, s; a
    /// non-positive Δt is ignored).
    pub fn set_history(
        &mut self,
        volume: &Field<T, NX, NY>,
        pose: Pose<T>,
        before: Option<(&Field<T, NX, NY>, T)>,
    ) {
        self.volume_prev = *volume;
        self.pose_prev = pose;
        self.depth = 1;
        self.dt_prev = T::ZERO;
        self.rate = false;
        self.mid_step = false;
        if let Some((v2, dt)) = before
            && dt > T::ZERO
        {
            self.volume_prev2 = *v2;
            self.dt_prev = dt;
            self.depth = 2;
        }
    }
    /// Sets the history of a step boundary of [`TimeScheme::TrBdf2`] directly (a restart):
    /// the last accepted content `volume` (m) per node at the journal pose `pose` and its
    /// rate `rate` (m/s) there.
    pub fn set_history_with_rate(
        &mut self,
        volume: &Field<T, NX, NY>,
        rate: &Field<T, NX, NY>,
        pose: Pose<T>,
    ) {
        self.volume_prev = *volume;
        self.volume_prev2 = *rate;
        self.pose_prev = pose;
        self.depth = 2;
        self.dt_prev = T::ZERO;
        self.rate = true;
        self.mid_step = false;
    }
    /// Forgets the history (the next history solve starts from a full film).
    pub fn clear_history(&mut self) {
        self.depth = 0;
        self.rate = false;
        self.mid_step = false;
    }
}

/// Caller-owned memory of the film solver: the Newton system's memory, which every solve
/// needs, and the scratch `S` of the linearised coefficients.
///
/// All kernel memory that scales with `NX·NY` lives here or in the [`FilmState`], never on
/// the stack (the largest stack temporary is one `NY × NY` block of the factorisation), and
/// a caller puts the workspace wherever suits it (a `static` on firmware, a `Box` on the
/// host).
///
/// - `Workspace<T, NX, NY>` (the default `S` = [`CoefficientScratch`]) serves every call:
///   [`Journal::solve`], [`Journal::coefficients`], [`Journal::coefficients_translational`],
///   [`Journal::dynamic_coefficients`] and [`Journal::equilibrium`]. Built by
///   [`Workspace::new`].
/// - [`SolveWorkspace`] (`S` = [`SolveOnly`]) holds the Newton memory alone and serves
///   [`Journal::solve`] only: for firmware that never linearises, whose RAM then does not pay
///   for the coefficient scratch. Built by [`Workspace::solve_only`].
///
/// Sizes (a field is `NX·NY` values of `T`): the Newton memory is `2·NX·NY²` values (the
/// block factors) plus 13 fields (two of them the temperature field and its viscosities,
/// [`Workspace::set_temperature_field`]; and two fields of bytes); the coefficient scratch is
/// [`CoefficientScratch::FIELDS`] fields more (51: at 32 × 8 in `f32` 51 KiB, at 160 × 26 in
/// `f64` 1.6 MiB). The type, not a run-time size, says which calls a workspace can serve, so
/// a missing scratch is a compile error, not a run-time one.
pub struct Workspace<T, const NX: usize, const NY: usize, S = CoefficientScratch<T, NX, NY>> {
    solver: Solver<T, NX, NY>,
    scratch: S,
}

/// A workspace for [`Journal::solve`] alone (no coefficient scratch): see [`Workspace`].
pub type SolveWorkspace<T, const NX: usize, const NY: usize> = Workspace<T, NX, NY, SolveOnly>;

/// The empty scratch of a [`SolveWorkspace`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolveOnly;

// The constructors return a constant, inlined: `Box::new(Workspace::new())` then compiles to
// an allocation and a memset, with no workspace-sized temporary on the caller's stack (a
// nested struct literal returned by value kept one, megabytes at the host's finer grids,
// even at opt-level 2).
impl<T: Real, const NX: usize, const NY: usize> Workspace<T, NX, NY> {
    const ZERO: Self = Self {
        solver: Solver::new(),
        scratch: CoefficientScratch::new(),
    };

    /// Zeroed workspace for every call of the solver. `const`, so firmware can place it in a
    /// `static` (no stack frame has to hold it); on the host, box it.
    #[inline(always)]
    pub const fn new() -> Self {
        Self::ZERO
    }
}

impl<T: Real, const NX: usize, const NY: usize> Workspace<T, NX, NY, SolveOnly> {
    const ZERO: Self = Self {
        solver: Solver::new(),
        scratch: SolveOnly,
    };

    /// Zeroed workspace for [`Journal::solve`] only (a [`SolveWorkspace`]), `const` as
    /// [`Workspace::new`].
    #[inline(always)]
    pub const fn solve_only() -> Self {
        Self::ZERO
    }
}

impl<T: Real, const NX: usize, const NY: usize, S> Workspace<T, NX, NY, S> {
    /// Forgets the factorisation the workspace holds: the next solve factors its own
    /// Jacobian instead of trying chord steps on these factors (which belong to another
    /// film when one workspace serves several, as a thrust bearing's pads).
    pub(crate) fn forget_factors(&mut self) {
        self.solver.factored = false;
    }

    /// Sets a film temperature per node, K (`temperatures[i][j]` at node (i, j) of the
    /// grid, [`crate::grid`]), in place of the uniform [`Kinematics::temperature`]: the
    /// viscosity of every node is computed here, once, from `fluid`'s law (pass the film's
    /// own fluid, [`Journal::fluid`]), and each solve's face conductances, channel inflows,
    /// shear, torques and dissipation take the node viscosities, its gas solubility (the
    /// two-phase lubricant fraction) the node temperatures. A face between two nodes
    /// conducts `h³/(12 η_f)` with the mean `η_f` of their viscosities (the series
    /// resistance of two half intervals of constant viscosity); a face across a step of the
    /// bore, its two parts in series, each at its own node's viscosity; a face across a
    /// supply groove's edge, its land part at the land node's. A channel's inflow takes the
    /// viscosity of its mouth's node.
    ///
    /// The field belongs to the workspace, not to a film: every call that uses this
    /// workspace sees it ([`Journal::solve`], [`Journal::coefficients`],
    /// [`Journal::coefficients_translational`], [`Journal::dynamic_coefficients`],
    /// [`Journal::equilibrium`], [`Journal::storage_error`], [`Journal::accept_in`],
    /// [`Journal::fraction_field_in`]), until [`Workspace::clear_temperature_field`] or the
    /// next call of this one. A workspace shared by several films gives them all the same
    /// field: a thrust bearing's pads, which share one ([`crate::thrust`]), then all run at
    /// the same field on their own grids (pad `k`'s node (i, j) at the temperature of
    /// `temperatures[i][j]`).
    ///
    /// While a field is set, [`Kinematics::temperature`] is not used for the viscosity nor
    /// for the solubility: a solve still checks that it is finite (a NaN there is still
    /// [`SolveError::NonFinite`](crate::SolveError::NonFinite)), and that is all it does.
    /// The calls that take no workspace ([`Journal::accept`], [`Journal::fraction_field`])
    /// know nothing of the field: for a film solved with one, use
    /// [`Journal::accept_in`] and [`Journal::fraction_field_in`].
    ///
    /// Errors: a temperature that is not finite or not positive, one outside the range of
    /// the viscosity law ([`crate::fluid::Viscosity::validate_at`]), or a viscosity that is
    /// not finite or not positive. On an error the workspace is left without a field (as
    /// after [`Workspace::clear_temperature_field`]). Setting or clearing a field drops the
    /// factorisation the workspace holds (it belongs to other viscosities).
    pub fn set_temperature_field(
        &mut self,
        fluid: &Fluid<T>,
        temperatures: &Field<T, NX, NY>,
    ) -> Result<(), ParamError> {
        self.solver.set_field(fluid, temperatures)
    }

    /// Sets a viscosity and a temperature per node directly (Pa·s and K, indexed as
    /// [`Workspace::set_temperature_field`]), for a thermal model whose node viscosity is not
    /// the law's value at one node temperature: a 3-D energy equation averages the
    /// viscosity across the gap, not the temperature (physics notes §5). The temperatures
    /// set the gas solubility; everything else is as [`Workspace::set_temperature_field`].
    ///
    /// Errors: a viscosity or temperature that is not finite or not positive (the workspace
    /// is then left without a field).
    pub fn set_viscosity_field(
        &mut self,
        viscosities: &Field<T, NX, NY>,
        temperatures: &Field<T, NX, NY>,
    ) -> Result<(), ParamError> {
        self.solver.set_field_direct(viscosities, temperatures)
    }

    /// Forgets the temperature field: the solves take [`Kinematics::temperature`] again,
    /// bitwise as a workspace that never had a field.
    pub fn clear_temperature_field(&mut self) {
        self.solver.field = false;
        self.solver.factored = false;
    }

    /// Whether the workspace holds a temperature field
    /// ([`Workspace::set_temperature_field`]).
    pub fn has_temperature_field(&self) -> bool {
        self.solver.field
    }

    /// The temperature field the workspace holds, K (`None` without one).
    pub fn temperature_field(&self) -> Option<&Field<T, NX, NY>> {
        self.solver.field.then_some(&self.solver.temp)
    }

    /// The node viscosities of the temperature field the workspace holds, Pa·s (`None`
    /// without one).
    pub fn viscosity_field(&self) -> Option<&Field<T, NX, NY>> {
        self.solver.field.then_some(&self.solver.eta)
    }
}

impl<T: Real, const NX: usize, const NY: usize> Default for Workspace<T, NX, NY> {
    fn default() -> Self {
        Self::new()
    }
}

/// Memory of the Newton solve (Jacobian blocks, residual, face coefficients): the part of a
/// [`Workspace`] that every call uses.
struct Solver<T, const NX: usize, const NY: usize> {
    sys: BlockCyclic<T, NX, NY>,
    /// x-face Poiseuille conductance (east face of cell i), m³/(s·Pa).
    gx: Field<T, NX, NY>,
    /// y-face Poiseuille conductance (between j and j+1), m³/(s·Pa).
    gy: Field<T, NX, NY>,
    /// x-face Couette coefficient (u_S + u_H)/2·h·Δy, m³/s.
    cx: Field<T, NX, NY>,
    /// Storage: `sa·F − sb` is the node's ∬ ∂(hF)/∂t, m³/s.
    sa: Field<T, NX, NY>,
    sb: Field<T, NX, NY>,
    f: Field<T, NX, NY>,
    df: Field<T, NX, NY>,
    r: Field<T, NX, NY>,
    trial: Field<T, NX, NY>,
    rows: [[Row; NY]; NX],
    /// Conductance that scales the boundary rows, m³/(s·Pa).
    g0: T,
    /// Conductance `π r_b⁴/(8 η L)` of each channel at its mouth's viscosity, m³/(s·Pa)
    /// (the film's channels in order; unused entries zero).
    ch_g: [T; MAX_CHANNELS],
    /// Viscosity of each node, Pa·s, while `field` (the caller's temperature field through
    /// the fluid's law, [`Workspace::set_temperature_field`]).
    eta: Field<T, NX, NY>,
    /// Temperature of each node, K, while `field`.
    temp: Field<T, NX, NY>,
    /// The viscosity the face constants take while `field`, Pa·s: the midpoint of the
    /// field's smallest and largest viscosity (each face's conductance is scaled from it to
    /// its own viscosity; for a uniform field it is that field's viscosity, exactly).
    eta_ref: T,
    /// `eta` and `temp` hold a field: the solves use them instead of the kinematics'
    /// uniform temperature.
    field: bool,
    /// Centrifugal pressure of the y-face between j and j+1 (polar form), Pa: the face's
    /// centrifugal flux is `gy·λ·F` with the inner node's lubricant fraction `F`
    /// ([`Journal::prepare`]).
    lam: [T; NY],
    /// Couette velocity sign (true: u_S + u_H ≥ 0).
    forward: bool,
    /// `cy` is in use (a polar form with the centrifugal flux, spinning).
    centrifugal: bool,
    /// `sys` holds a valid factorisation (of an earlier iterate, or of the previous solve)
    /// for the current rows: chord steps may reuse it.
    factored: bool,
}

impl<T: Real, const NX: usize, const NY: usize> Solver<T, NX, NY> {
    /// [`Workspace::set_temperature_field`]: no field unless every node passes.
    fn set_field(
        &mut self,
        fluid: &Fluid<T>,
        temperatures: &Field<T, NX, NY>,
    ) -> Result<(), ParamError> {
        self.field = false;
        self.factored = false;
        let (mut lo, mut hi) = (T::ZERO, T::ZERO);
        for (i, ti) in temperatures.iter().enumerate() {
            for (j, &t) in ti.iter().enumerate() {
                positive(t, "temperature field (K)")?;
                fluid.viscosity.validate_at(t)?;
                let eta = positive(
                    fluid.viscosity.at(t),
                    "viscosity of the temperature field (Pa s)",
                )?;
                if i == 0 && j == 0 {
                    (lo, hi) = (eta, eta);
                }
                lo = lo.min(eta);
                hi = hi.max(eta);
                self.temp[i][j] = t;
                self.eta[i][j] = eta;
            }
        }
        // Exact for a uniform field: (η + η)/2 = η.
        self.eta_ref = (lo + hi) * T::HALF;
        self.field = true;
        Ok(())
    }

    /// [`Workspace::set_viscosity_field`]: no field unless every node passes.
    fn set_field_direct(
        &mut self,
        viscosities: &Field<T, NX, NY>,
        temperatures: &Field<T, NX, NY>,
    ) -> Result<(), ParamError> {
        self.field = false;
        self.factored = false;
        let (mut lo, mut hi) = (T::ZERO, T::ZERO);
        for i in 0..NX {
            for j in 0..NY {
                let t = positive(temperatures[i][j], "temperature field (K)")?;
                let eta = positive(viscosities[i][j], "viscosity field (Pa s)")?;
                if i == 0 && j == 0 {
                    (lo, hi) = (eta, eta);
                }
                lo = lo.min(eta);
                hi = hi.max(eta);
                self.temp[i][j] = t;
                self.eta[i][j] = eta;
            }
        }
        self.eta_ref = (lo + hi) * T::HALF;
        self.field = true;
        Ok(())
    }

    /// Where a call takes each node's temperature from: the field, or `uniform` (the
    /// kinematics' temperature) without one.
    #[inline]
    pub(super) fn temperatures(&self, uniform: T) -> NodeTemperatures<'_, T, NX, NY> {
        if self.field {
            NodeTemperatures::Field(&self.temp)
        } else {
            NodeTemperatures::Uniform(uniform)
        }
    }

    /// The factor of a face's conductance at the reference viscosity (`eta_ref`, that of
    /// the face constants while a field is set) for a face of viscosity `eta`:
    /// `η_ref/η`.
    #[inline]
    pub(super) fn face_factor(&self, eta: T) -> T {
        self.eta_ref / eta
    }

    /// The weights `(s η_a/η_ref, (1 − s) η_b/η_ref)` of the two parts of a face across a
    /// bore step (share `s` at viscosity `eta_a`, the rest at `eta_b`), for
    /// [`assembly::stepped_cube_w`] and [`assembly::stepped_couette_w`]. `(s, 1 − s)`
    /// exactly for equal viscosities at `eta_ref`.
    #[inline]
    pub(super) fn step_weights(&self, eta_a: T, eta_b: T, s: T) -> (T, T) {
        (
            s * (eta_a / self.eta_ref),
            (T::ONE - s) * (eta_b / self.eta_ref),
        )
    }

    const fn new() -> Self {
        let z = [[T::ZERO; NY]; NX];
        Self {
            sys: BlockCyclic::new(),
            gx: z,
            gy: z,
            cx: z,
            lam: [T::ZERO; NY],
            sa: z,
            sb: z,
            f: z,
            df: z,
            r: z,
            trial: z,
            rows: [[Row::Flow; NY]; NX],
            // `g0` and `ch_g` are set by every solve before use. All fields zero: a `static`
            // workspace goes to zero-initialised memory (.bss), not into the flash image.
            g0: T::ZERO,
            ch_g: [T::ZERO; MAX_CHANNELS],
            eta: z,
            temp: z,
            eta_ref: T::ZERO,
            // No field: a zeroed workspace solves at the kinematics' temperature.
            field: false,
            forward: false,
            centrifugal: false,
            factored: false,
        }
    }
}

#[inline]
fn east<const NX: usize>(i: usize) -> usize {
    // A remainder: the result is < NX for every input, which lets the compiler drop the
    // bounds checks of the indexing that uses it (the firmware's panic gate). NX is a
    // constant, so this is a multiply and a shift, not a division.
    (i + 1) % NX
}
#[inline]
fn west<const NX: usize>(i: usize) -> usize {
    (i + NX - 1) % NX
}

#[cfg(test)]
mod tests;
