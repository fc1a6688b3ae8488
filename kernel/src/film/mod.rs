//! Journal and squeeze films: the Reynolds equation (S 19) by finite volumes with a choice of
//! cavitation model, solved by Newton-Raphson with a heap-free periodic block solver.
//!
//! # Indexing convention
//!
//! See [`crate::grid`]: cells `i` around (periodic), nodes `j` across the width with the
//! edge nodes `j = 0, NY − 1` carrying boundary conditions. Interior nodes inside supply
//! grooves (the [`Gap`]'s `fed` points) are held at the supply pressure.
//!
//! # What the caller provides / owns
//!
//! The caller owns a [`Journal`] (built once: geometry sampled, parameters validated), one
//! [`FilmState`] per film (pressure field for warm starts, lubricant field of the last accepted
//! time step) and a [`Workspace`] (Jacobian blocks and scratch, reusable across films of the
//! same shape). [`Journal::solve`] mutates the state and the workspace only. Nothing
//! allocates; on the host box the state and workspace (they are `O(NX·NY²)`).
//!
//! # Discretisation (physics notes §2)
//!
//! Mass flux per unit length, liquid density divided out (`F_D·p = F`):
//! `q_x = −h³/(12η)·∂p/∂x + (u_S + u_H)/2·h·F`, `q_y = −h³/(12η)·∂p/∂y`, and the balance
//! `∇·q + ∂(hF)/∂t = 0`. Poiseuille fluxes use the face gap (`h` at the x-face, the mean of
//! the nodes at y-faces); the Couette flux uses the face gap times the **upwind** lubricant
//! fraction. Transient term: `F·∂h/∂t` ([`Transient::QuasiStatic`], history-free) or
//! `F_prev·∂h/∂t + h·(F − F_prev)/Δt` ([`Transient::History`], the discrete change of `h F`
//! against the field of the last accepted step: mass conserving exactly in time).
//!
//! # Boundary conditions (S 21-23)
//!
//! Supply grooves: `p = p_supply`. Edges: `p = p_amb`, except for models with free-draining
//! edges (two-phase) where an edge whose neighbouring interior node is below ambient pressure
//! gets `3p₀ − 4p₁ + p₂ = 0` (zero gradient, no air drawn in). The physics notes phrase the
//! switch as "F < 1 at the edge node"; with `p_amb < p_sat` (the usual case) an edge held at
//! ambient always has `F < 1`, so that literal test would drain every edge and remove the
//! film's pressure reference. We therefore test the flow direction: an edge drains freely
//! where a held edge would draw fluid in. When `p_sat = p_amb` both tests coincide. The
//! switch is re-decided every Newton iteration and frozen after half the iteration budget.
//!
//! # Forces and sign conventions
//!
//! `F_X = −∬ p_load cos θ R dθ dy`, `F_Y = −∬ p_load sin θ R dθ dy` with the gauge load
//! pressure of the model (physics notes §2): the force **on the journal**. Moments about the
//! film centre: `M_X = −∬ y dF_Y`, `M_Y = +∬ y dF_X` (right-handed, Z along the axis).

mod block;

use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::{ParamError, SolveError, positive};
use crate::fluid::Fluid;
use crate::gap::{Gap, Pose, PoseRate};
use crate::grid::{Field, Grid};
use block::BlockCyclic;

/// Condition at the two bearing edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Edges {
    /// Held at ambient pressure everywhere: a flooded bearing that may draw oil in where the
    /// film pressure is sub-ambient (the classic design-table assumption).
    Ambient,
    /// Non-sealed, free-draining edges (S 21-23): held at ambient where oil flows out, zero
    /// gradient where a held edge would draw fluid in. Only the two-phase model drains
    /// (the others have no gas to release and keep ambient edges). A free-draining film
    /// needs a supply (groove or hole): without one its only steady state is an empty film.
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

/// A channel mapped onto the grid: node and `π r_b⁴/(8 L)` (m³, divided by η at the solve).
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChannelNode<T> {
    i: u16,
    j: u16,
    k: T,
}

/// Treatment of the transient term ∂(hF)/∂t.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Transient<T> {
    /// `F·∂h/∂t`: history-free (steady solves, firmware, coefficients).
    QuasiStatic,
    /// `F·∂h/∂t + h·(F − F_prev)/dt` against [`FilmState::fraction_prev`].
    History {
        /// Time step Δt since the last accepted step, s.
        dt: T,
    },
}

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
    /// Film temperature, K (viscosity and gas solubility).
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
    fn is_finite(&self) -> bool {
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
    }
}

/// Krylov dimension of the restarted GMRES of [`Journal::dynamic_coefficients`].
const GMRES_RESTART: usize = 12;
/// Restarts before the complex solve gives up.
const GMRES_CYCLES: usize = 20;
/// ... converged when the preconditioned residual is below this fraction of `‖J⁻¹ b‖`.
const DYNAMIC_TOL: f64 = 1e-11;

/// A chord step (old factors) must cut the scaled residual at least by this factor, else the
/// next step refactors the Jacobian.
const CHORD_CONTRACTION: f64 = 0.1;

/// A residual up to this many times the tolerance counts as converged when the Newton step
/// has stalled at round-off ([`STALL_STEP_ULPS`]).
const STALL_RESIDUAL_FACTOR: f64 = 1.0e3;
/// A Newton step below this many ulps of the largest pressure no longer changes the solution.
const STALL_STEP_ULPS: f64 = 1.0e3;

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
    /// Minimum lubricant fraction over the interior nodes, dimensionless.
    pub fraction_min: T,
    /// Net volume flow out through both edges, m³/s (negative where a held edge draws in).
    pub side_flow: T,
    /// Volume flow supplied by the grooves and holes, m³/s.
    pub supply_flow: T,
    /// Volume flow into the film through its connecting channels, m³/s (negative: out).
    pub channel_flow: T,
    /// Flow of each channel into the film, m³/s, in the order given
    /// ([`Journal::with_channels`]); unused entries zero.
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

/// Row kinds of the Newton system (`Flow` first: discriminant 0, see [`Workspace::new`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Row {
    /// Flux balance of an interior volume.
    Flow,
    /// Held at supply pressure.
    Supply,
    /// Edge held at ambient pressure.
    Ambient,
    /// Edge with zero gradient (free draining).
    Drain,
    /// On the cavitation pressure (complementarity models).
    Cavitated,
}

/// Per-solve constants of the face coefficients ([`Journal::face_constants`]).
#[derive(Clone, Copy)]
struct FaceConstants<T> {
    /// Circumferential Poiseuille factor Δy/(12 η Δx), 1/(Pa·s) (times h³: m³/(Pa·s)).
    kx: T,
    /// Axial Poiseuille factor Δx/(12 η Δy), same unit.
    ky: T,
    /// Mean surface speed (ω_J + ω_B) R/2, m/s.
    u_half: T,
    /// Axial cell size, m.
    dy: T,
    /// Cell area Δx Δy, m².
    vol: T,
    /// 1/Δt of the history transient, 1/s; zero when quasi-static.
    inv_dt: T,
    /// Viscosity at the film temperature, Pa·s.
    eta: T,
}

/// Per-solve sampled geometry of a journal (independent of the pose).
#[derive(Clone, Copy, Debug)]
struct Geometry<T, const NX: usize, const NY: usize> {
    cos_c: [T; NX],
    sin_c: [T; NX],
    cos_f: [T; NX],
    sin_f: [T; NX],
    /// Bore clearance at node (i, j).
    c_node: Field<T, NX, NY>,
    /// Bore clearance at the x-face between cells i and i+1, axial index j.
    c_face: Field<T, NX, NY>,
    fed: [[bool; NY]; NX],
    /// 0, or 1 + the index of the channel whose mouth is node (i, j).
    channel: [[u8; NY]; NX],
    y: [T; NY],
    c_mean: T,
}

/// A film between a journal and a bore: geometry, cavitation model, fluid and boundary
/// pressures. Built once, solved many times (`&self`).
#[derive(Clone, Copy, Debug)]
pub struct Journal<T, C, const NX: usize, const NY: usize> {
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

/// Mutable state of one film: pressure (warm start) and lubricant field of the last accepted
/// time step (transient history).
#[derive(Clone, Copy, Debug)]
pub struct FilmState<T, const NX: usize, const NY: usize> {
    /// Absolute pressure at the nodes, Pa.
    pub pressure: Field<T, NX, NY>,
    /// Lubricant fraction of the last accepted time step, dimensionless.
    pub fraction_prev: Field<T, NX, NY>,
    warm: bool,
}

impl<T: Real, const NX: usize, const NY: usize> FilmState<T, NX, NY> {
    /// A cold state: ambient pressure, full film history. The first solve starts from the
    /// full-film (linear) solution. `const`, so firmware can place a state in a `static`.
    pub const fn new(ambient_pressure: T) -> Self {
        Self {
            pressure: [[ambient_pressure; NY]; NX],
            fraction_prev: [[T::ONE; NY]; NX],
            warm: false,
        }
    }
    /// Forgets the warm start (the next solve starts cold).
    pub fn reset(&mut self) {
        self.warm = false;
    }
    /// Whether the next solve warm-starts from [`FilmState::pressure`].
    pub fn is_warm(&self) -> bool {
        self.warm
    }
}

/// Scratch memory of the film solver (Jacobian blocks, residual, face coefficients).
pub struct Workspace<T, const NX: usize, const NY: usize> {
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
    /// 1/η at the solve's temperature, 1/(Pa·s) (channel conductances).
    inv_eta: T,
    /// Couette velocity sign (true: u_S + u_H ≥ 0).
    forward: bool,
    /// `sys` holds a valid factorisation (of an earlier iterate, or of the previous solve)
    /// for the current rows: chord steps may reuse it.
    factored: bool,
}

impl<T: Real, const NX: usize, const NY: usize> Workspace<T, NX, NY> {
    /// Zeroed workspace. `const`, so firmware can place it in a `static` (it is tens of KiB:
    /// no stack frame has to hold it).
    pub const fn new() -> Self {
        let z = [[T::ZERO; NY]; NX];
        Self {
            sys: BlockCyclic::new(),
            gx: z,
            gy: z,
            cx: z,
            sa: z,
            sb: z,
            f: z,
            df: z,
            r: z,
            trial: z,
            rows: [[Row::Flow; NY]; NX],
            // Both set by every solve before use. All fields zero: a `static` workspace goes
            // to zero-initialised memory (.bss), not into the flash image.
            g0: T::ZERO,
            inv_eta: T::ZERO,
            forward: false,
            factored: false,
        }
    }
}

impl<T: Real, const NX: usize, const NY: usize> Default for Workspace<T, NX, NY> {
    fn default() -> Self {
        Self::new()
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

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize> Journal<T, C, NX, NY> {
    /// Builds a film: validates the parameters and samples the bore profile `gap` on the grid.
    pub fn new(
        grid: Grid<T, NX, NY>,
        gap: &impl Gap<T>,
        cavitation: C,
        fluid: Fluid<T>,
        boundary: Boundary<T>,
    ) -> Result<Self, ParamError> {
        Self::with_channels(grid, gap, cavitation, fluid, boundary, &[])
    }

    /// Builds a film fed (also) through connecting channels ([`Channel`]): at most
    /// [`MAX_CHANNELS`], each mouth at a distinct interior node that is not in a supply
    /// groove.
    pub fn with_channels(
        grid: Grid<T, NX, NY>,
        gap: &impl Gap<T>,
        cavitation: C,
        fluid: Fluid<T>,
        boundary: Boundary<T>,
        channels: &[Channel<T>],
    ) -> Result<Self, ParamError> {
        positive(boundary.ambient_pressure, "ambient pressure (Pa, absolute)")?;
        positive(boundary.supply_pressure, "supply pressure (Pa, absolute)")?;
        positive(fluid.density, "fluid density (kg/m^3)")?;
        let dth = grid.dtheta();
        let mut g = Geometry {
            cos_c: [T::ZERO; NX],
            sin_c: [T::ZERO; NX],
            cos_f: [T::ZERO; NX],
            sin_f: [T::ZERO; NX],
            c_node: [[T::ZERO; NY]; NX],
            c_face: [[T::ZERO; NY]; NX],
            fed: [[false; NY]; NX],
            channel: [[0; NY]; NX],
            y: [T::ZERO; NY],
            c_mean: T::ZERO,
        };
        for j in 0..NY {
            g.y[j] = grid.y(j);
        }
        let mut sum = T::ZERO;
        for i in 0..NX {
            let th = grid.theta(i);
            let thf = th + dth * T::HALF;
            (g.sin_c[i], g.cos_c[i]) = th.sin_cos();
            (g.sin_f[i], g.cos_f[i]) = thf.sin_cos();
            for j in 0..NY {
                let c = gap.clearance(th, g.y[j]);
                let cf = gap.clearance(thf, g.y[j]);
                positive(c, "bore clearance (m)")?;
                positive(cf, "bore clearance (m)")?;
                g.c_node[i][j] = c;
                g.c_face[i][j] = cf;
                g.fed[i][j] = j > 0 && j + 1 < NY && gap.fed(th, g.y[j]);
                sum += c;
            }
        }
        g.c_mean = sum / T::from_usize(NX * NY);
        if g.c_mean >= grid.radius {
            return Err(ParamError::OutOfRange(
                "clearance must be smaller than the radius (m)",
            ));
        }
        if channels.len() > MAX_CHANNELS {
            return Err(ParamError::OutOfRange("number of channels (at most 8)"));
        }
        let mut nodes = [ChannelNode {
            i: 0,
            j: 0,
            k: T::ZERO,
        }; MAX_CHANNELS];
        for (n, (ch, node)) in channels.iter().zip(nodes.iter_mut()).enumerate() {
            positive(ch.radius, "channel radius (m)")?;
            positive(ch.length, "channel length (m)")?;
            if !ch.angle.is_finite() {
                return Err(ParamError::NonFinite("channel angle (rad)"));
            }
            if !(ch.axial_position.abs() < grid.width * T::HALF) {
                return Err(ParamError::OutOfRange(
                    "channel axial position (m, from mid-width, inside the film)",
                ));
            }
            // Nearest cell centre θ_i = (i + 1/2)Δθ and nearest node y_j.
            let turns = ch.angle.to_f64() / core::f64::consts::TAU;
            let frac = turns - libm::floor(turns);
            let i = (libm::floor(frac * NX as f64) as usize) % NX;
            let jf = ((ch.axial_position + grid.width * T::HALF) / grid.dy()).to_f64() + 0.5;
            let j = (libm::floor(jf) as usize).clamp(1, NY - 2);
            if g.fed[i][j] {
                return Err(ParamError::OutOfRange(
                    "channel mouth inside a supply groove (the groove already holds the supply pressure)",
                ));
            }
            if g.channel[i][j] != 0 {
                return Err(ParamError::OutOfRange(
                    "two channel mouths on one grid node (refine the grid or move a channel)",
                ));
            }
            g.channel[i][j] = (n + 1) as u8;
            let r2 = ch.radius * ch.radius;
            *node = ChannelNode {
                i: i as u16,
                j: j as u16,
                k: T::PI * r2 * r2 / (T::from_f64(8.0) * ch.length),
            };
        }
        let drains = boundary.edges == Edges::FreeDraining && C::TREATMENT == Treatment::Fraction;
        if drains && !g.fed.iter().flatten().any(|&f| f) && channels.is_empty() {
            return Err(ParamError::OutOfRange(
                "free-draining edges need a supply groove, hole or channel (or use ambient edges)",
            ));
        }
        Ok(Self {
            grid,
            cavitation,
            fluid,
            boundary,
            geometry: g,
            drains,
            channels: nodes,
            n_channels: channels.len() as u8,
        })
    }

    /// Number of connecting channels.
    pub fn n_channels(&self) -> usize {
        self.n_channels as usize
    }

    /// Inflow of channel node `ch` (1-based) at pressure `pc`, m³/s, with 1/η = `inv_eta`.
    #[inline]
    fn channel_inflow(&self, ch: u8, pc: T, inv_eta: T) -> T {
        let k = self.channels[(ch as usize + MAX_CHANNELS - 1) % MAX_CHANNELS].k;
        k * inv_eta * (self.boundary.supply_pressure - pc)
    }

    /// Mean bore clearance of the centred journal, m.
    pub fn mean_clearance(&self) -> T {
        self.geometry.c_mean
    }

    /// Gap h at node (i, j) for `pose`, m.
    #[inline]
    fn h_node(&self, pose: &Pose<T>, i: usize, j: usize) -> T {
        let g = &self.geometry;
        let y = g.y[j];
        g.c_node[i][j] - (pose.ex + pose.gx * y) * g.cos_c[i] - (pose.ey + pose.gy * y) * g.sin_c[i]
    }

    /// Gap h at the x-face east of cell i, m.
    #[inline]
    fn h_face(&self, pose: &Pose<T>, i: usize, j: usize) -> T {
        let g = &self.geometry;
        let y = g.y[j];
        g.c_face[i][j] - (pose.ex + pose.gx * y) * g.cos_f[i] - (pose.ey + pose.gy * y) * g.sin_f[i]
    }

    /// dh/dt at node (i, j), m/s.
    #[inline]
    fn hdot_node(&self, rate: &PoseRate<T>, i: usize, j: usize) -> T {
        let g = &self.geometry;
        let y = g.y[j];
        -(rate.vx + rate.wx * y) * g.cos_c[i] - (rate.vy + rate.wy * y) * g.sin_c[i]
    }

    /// Viscosity at the film temperature, checked.
    fn viscosity(&self, temperature: T) -> Result<T, SolveError> {
        let eta = self.fluid.viscosity.at(temperature);
        if eta.is_finite() && eta > T::ZERO {
            Ok(eta)
        } else {
            Err(SolveError::NonFinite)
        }
    }

    /// The grid's conductance and flux factors at the film temperature and spins, and the
    /// transient's `1/Δt` (zero when quasi-static), checked. Shared by the face coefficients
    /// ([`Journal::prepare`]) and their derivatives ([`Journal::residual_derivatives`]).
    fn face_constants(
        &self,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<FaceConstants<T>, SolveError> {
        let eta = self.viscosity(kin.temperature)?;
        let r = self.grid.radius;
        let dx = r * self.grid.dtheta();
        let dy = self.grid.dy();
        let inv_dt = match *transient {
            Transient::QuasiStatic => T::ZERO,
            Transient::History { dt } => {
                if !(dt.is_finite() && dt > T::ZERO) {
                    return Err(SolveError::NonFinite);
                }
                T::ONE / dt
            }
        };
        Ok(FaceConstants {
            kx: dy / (T::from_f64(12.0) * eta * dx),
            ky: dx / (T::from_f64(12.0) * eta * dy),
            u_half: (kin.omega_journal + kin.omega_bushing) * r * T::HALF,
            dy,
            vol: dx * dy,
            inv_dt,
            eta,
        })
    }

    /// Fills the pose-dependent face coefficients of the workspace.
    fn prepare(
        &self,
        ws: &mut Workspace<T, NX, NY>,
        state: &FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        let FaceConstants {
            kx,
            ky,
            u_half,
            dy,
            vol,
            inv_dt,
            eta,
        } = self.face_constants(kin, transient)?;
        let pose = &kin.pose;
        for i in 0..NX {
            for j in 0..NY {
                let h = self.h_node(pose, i, j);
                let hf = self.h_face(pose, i, j);
                if !(h > T::ZERO && hf > T::ZERO) {
                    return Err(SolveError::GapClosed {
                        i: i as u16,
                        j: j as u16,
                    });
                }
                ws.gx[i][j] = kx * hf.cube();
                ws.cx[i][j] = u_half * hf * dy;
                if j + 1 < NY {
                    let hn = self.h_node(pose, i, j + 1);
                    ws.gy[i][j] = ky * ((h + hn) * T::HALF).cube();
                } else {
                    ws.gy[i][j] = T::ZERO;
                }
                let hdot = self.hdot_node(&kin.rate, i, j);
                // Storage `sa·F − sb`. Quasi-static: `F·ḣ`. History:
                // `F_prev·ḣ + h·(F − F_prev)/Δt = (h F − (h − ḣΔt) F_prev)/Δt`, the discrete
                // change of the lubricant volume `∬ h F` over the step (with `ḣΔt = Δh`), so
                // the stored volume telescopes exactly from step to step. (`F·ḣ` here would
                // add the product `Δh·ΔF/Δt`: a first-order-in-Δt mass defect.)
                if inv_dt > T::ZERO {
                    ws.sa[i][j] = vol * h * inv_dt;
                    ws.sb[i][j] = vol * (h * inv_dt - hdot) * state.fraction_prev[i][j];
                } else {
                    ws.sa[i][j] = vol * hdot;
                    ws.sb[i][j] = T::ZERO;
                }
            }
        }
        ws.g0 = T::TWO * (kx + ky) * self.geometry.c_mean.cube();
        ws.inv_eta = T::ONE / eta;
        ws.forward = u_half >= T::ZERO;
        Ok(())
    }

    /// Lubricant fraction and derivative of every node into the workspace.
    fn fractions(
        &self,
        ws: &mut Workspace<T, NX, NY>,
        p: &Field<T, NX, NY>,
        temperature: T,
        full: bool,
    ) {
        for i in 0..NX {
            for j in 0..NY {
                if full {
                    ws.f[i][j] = T::ONE;
                    ws.df[i][j] = T::ZERO;
                } else {
                    let fr = self.cavitation.fraction(p[i][j], temperature);
                    ws.f[i][j] = fr.f;
                    ws.df[i][j] = fr.df_dp;
                }
            }
        }
    }

    /// Flux imbalance (net outflow + storage) of interior node (i, j), m³/s, and the sum of
    /// the magnitudes of its terms (for scaling). Requires `ws.f`.
    #[inline]
    fn flow_residual(
        &self,
        ws: &Workspace<T, NX, NY>,
        p: &Field<T, NX, NY>,
        i: usize,
        j: usize,
    ) -> (T, T) {
        let (ie, iw) = (east::<NX>(i), west::<NX>(i));
        // Interior rows have 1 <= j <= NY - 2; the clamps are no-ops there and make every
        // index provably in range (no bounds-check panic path).
        let (jn, js) = ((j + 1).min(NY - 1), j.saturating_sub(1));
        let pc = p[i][j];
        let t_e = ws.gx[i][j] * (pc - p[ie][j]);
        let t_w = ws.gx[iw][j] * (pc - p[iw][j]);
        let t_n = ws.gy[i][j] * (pc - p[i][jn]);
        let t_s = ws.gy[i][js] * (pc - p[i][js]);
        let (fe, fw) = if ws.forward {
            (ws.f[i][j], ws.f[iw][j])
        } else {
            (ws.f[ie][j], ws.f[i][j])
        };
        let q_e = ws.cx[i][j] * fe;
        let q_w = ws.cx[iw][j] * fw;
        let st = ws.sa[i][j] * ws.f[i][j] - ws.sb[i][j];
        let mut r = t_e + t_w + t_n + t_s + q_e - q_w + st;
        let mut mag =
            t_e.abs() + t_w.abs() + t_n.abs() + t_s.abs() + q_e.abs() + q_w.abs() + st.abs();
        let ch = self.geometry.channel[i][j];
        if ch != 0 {
            let q = self.channel_inflow(ch, pc, ws.inv_eta);
            r -= q;
            mag += q.abs();
        }
        (r, mag)
    }

    /// Decides the row kinds from the current iterate.
    fn decide_rows(&self, ws: &mut Workspace<T, NX, NY>, p: &Field<T, NX, NY>, edges: bool) {
        let g = &self.geometry;
        let p_amb = self.boundary.ambient_pressure;
        for i in 0..NX {
            for j in 1..NY - 1 {
                ws.rows[i][j] = if g.fed[i][j] { Row::Supply } else { Row::Flow };
            }
            if edges {
                let drain = self.drains;
                ws.rows[i][0] = if drain && p[i][1] < p_amb {
                    Row::Drain
                } else {
                    Row::Ambient
                };
                ws.rows[i][NY - 1] = if drain && p[i][NY - 2] < p_amb {
                    Row::Drain
                } else {
                    Row::Ambient
                };
            }
        }
        if C::TREATMENT == Treatment::Complementarity {
            let p_cav = self.cavitation.floor().unwrap_or(T::ZERO);
            for i in 0..NX {
                for j in 1..NY - 1 {
                    if ws.rows[i][j] != Row::Flow {
                        continue;
                    }
                    let (r, _) = self.flow_residual(ws, p, i, j);
                    let diag =
                        ws.gx[i][j] + ws.gx[west::<NX>(i)][j] + ws.gy[i][j] + ws.gy[i][j - 1];
                    // Semi-smooth Newton on min(p − p_cav, R/J_ii): the node sits on the
                    // cavitation pressure when that branch is the smaller one.
                    if p[i][j] - p_cav < r / diag {
                        ws.rows[i][j] = Row::Cavitated;
                    }
                }
            }
        }
    }

    /// Residual of every row into `ws.r` (and the Jacobian into `ws.sys` when `jac`).
    /// Returns (max |scaled flow residual|, 2-norm² of all rows, scale).
    fn assemble(
        &self,
        ws: &mut Workspace<T, NX, NY>,
        p: &Field<T, NX, NY>,
        jac: bool,
    ) -> (T, T, T) {
        let p_amb = self.boundary.ambient_pressure;
        let p_sup = self.boundary.supply_pressure;
        let p_cav = self.cavitation.floor().unwrap_or(T::ZERO);
        let g0 = ws.g0;
        let mut scale = T::ZERO;
        let mut norm2 = T::ZERO;
        let mut worst = T::ZERO;
        if jac {
            // The Jacobian overwrites the factors.
            ws.factored = false;
        }
        for i in 0..NX {
            if jac {
                for row in ws.sys.diag[i].iter_mut() {
                    for v in row.iter_mut() {
                        *v = T::ZERO;
                    }
                }
                ws.sys.lower[i] = [T::ZERO; NY];
                ws.sys.upper[i] = [T::ZERO; NY];
            }
            for j in 0..NY {
                let row = ws.rows[i][j];
                let r = match row {
                    Row::Flow => {
                        let (r, mag) = self.flow_residual(ws, p, i, j);
                        scale = scale.max(mag);
                        if jac {
                            let iw = west::<NX>(i);
                            let ie = east::<NX>(i);
                            // Flow rows are interior (1 <= j <= NY - 2): the clamps are
                            // no-ops that keep every index provably in range.
                            let (jn, js) = ((j + 1).min(NY - 1), j.saturating_sub(1));
                            let (ge, gw, gn, gs) =
                                (ws.gx[i][j], ws.gx[iw][j], ws.gy[i][j], ws.gy[i][js]);
                            let d = &mut ws.sys.diag[i];
                            d[j][j] = ge + gw + gn + gs + ws.sa[i][j] * ws.df[i][j];
                            let ch = self.geometry.channel[i][j];
                            if ch != 0 {
                                let k = self.channels
                                    [(ch as usize + MAX_CHANNELS - 1) % MAX_CHANNELS]
                                    .k;
                                d[j][j] += k * ws.inv_eta;
                            }
                            d[j][jn] = -gn;
                            d[j][js] = -gs;
                            ws.sys.upper[i][j] = -ge;
                            ws.sys.lower[i][j] = -gw;
                            if ws.forward {
                                d[j][j] += ws.cx[i][j] * ws.df[i][j];
                                ws.sys.lower[i][j] -= ws.cx[iw][j] * ws.df[iw][j];
                            } else {
                                ws.sys.upper[i][j] += ws.cx[i][j] * ws.df[ie][j];
                                d[j][j] -= ws.cx[iw][j] * ws.df[i][j];
                            }
                        }
                        r
                    }
                    Row::Supply | Row::Ambient | Row::Cavitated => {
                        let target = match row {
                            Row::Supply => p_sup,
                            Row::Ambient => p_amb,
                            _ => p_cav,
                        };
                        if jac {
                            ws.sys.diag[i][j][j] = g0;
                        }
                        g0 * (p[i][j] - target)
                    }
                    Row::Drain => {
                        let (j1, j2) = if j == 0 { (1, 2) } else { (NY - 2, NY - 3) };
                        if jac {
                            let d = &mut ws.sys.diag[i];
                            d[j][j] = T::from_f64(3.0) * g0;
                            d[j][j1] = T::from_f64(-4.0) * g0;
                            d[j][j2] = g0;
                        }
                        g0 * (T::from_f64(3.0) * p[i][j] - T::from_f64(4.0) * p[i][j1] + p[i][j2])
                    }
                };
                ws.r[i][j] = r;
                norm2 += r * r;
                if row == Row::Flow {
                    worst = worst.max(r.abs());
                }
            }
        }
        // A film with nothing moving has no flux scale: fall back to the boundary rows' scale.
        let floor = g0 * p_amb * T::EPSILON;
        let scale = scale.max(floor);
        (worst / scale, norm2, scale)
    }

    /// Solves the film at the kinematic state `kin`, warm-starting from `state`.
    ///
    /// On success `state.pressure` holds the converged field. On error the state keeps the
    /// last iterate (finite) and is marked cold.
    pub fn solve(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<FilmOutput<T>, SolveError> {
        if !kin.is_finite() {
            return Err(SolveError::NonFinite);
        }
        self.prepare(ws, state, kin, &opts.transient)?;
        let result = self.newton(state, ws, kin, opts);
        match result {
            Ok(info) => {
                state.warm = true;
                Ok(self.output(state, ws, kin, info))
            }
            Err(e) => {
                state.warm = false;
                Err(e)
            }
        }
    }

    fn newton(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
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
        let freeze_edges_after = opts.max_iterations / 2;
        let mut iterations: u16 = 0;
        // Largest relative pressure change of the last damped Newton step.
        let mut last_step = T::ONE;
        // Scaled residual before the last step (zero: no step yet).
        let mut last_res = T::ZERO;
        loop {
            self.fractions(ws, &state.pressure, temp, full);
            let old_rows = ws.rows;
            self.decide_rows(
                ws,
                &state.pressure,
                iterations < freeze_edges_after.max(1) || iterations == 0,
            );
            let rows_changed = old_rows != ws.rows;
            if rows_changed {
                ws.factored = false;
            }
            // Chord steps (two-phase only): while a factored Jacobian of an earlier iterate or
            // of the previous solve is at hand for these rows, assemble the residual alone;
            // the factorisation is ~2/3 of a Newton iteration.
            let chord = ws.factored && !full && C::TREATMENT == Treatment::Fraction;
            let (res, norm2, _) = self.assemble(ws, &state.pressure, !chord);
            if !(res.is_finite() && norm2.is_finite()) {
                return Err(SolveError::NonFinite);
            }
            // Converged: the residual is below the tolerance, or it has stalled at the
            // round-off floor just above it (very thin films: the h³ contrast of the cells
            // lifts the floor of the scaled residual) with a last Newton step that no longer
            // moves the pressure beyond round-off.
            let stalled = res <= opts.tolerance * T::from_f64(STALL_RESIDUAL_FACTOR)
                && last_step <= T::EPSILON * T::from_f64(STALL_STEP_ULPS);
            let converged =
                !full && (res <= opts.tolerance || stalled) && !rows_changed && iterations > 0;
            if converged || (C::TREATMENT == Treatment::Linear && iterations > 0) {
                return Ok(self.info(ws, iterations, res));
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
            if !(chord && contracting) {
                ws.sys.factor()?;
                ws.factored = true;
            }
            last_res = res;
            for i in 0..NX {
                for j in 0..NY {
                    ws.r[i][j] = -ws.r[i][j];
                }
            }
            ws.sys.solve(&mut ws.r);
            iterations += 1;
            if C::TREATMENT != Treatment::Fraction || full {
                // Linear in p for the fixed rows: take the full step.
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
            // Damped Newton with backtracking on the residual 2-norm.
            let mut lambda = T::ONE;
            let min_lambda = T::from_f64(1.0 / 64.0);
            loop {
                let mut step = T::ZERO;
                let mut scale = T::ZERO;
                for i in 0..NX {
                    for j in 0..NY {
                        let p0 = state.pressure[i][j];
                        let dp = ws.r[i][j];
                        ws.trial[i][j] = if ws.rows[i][j] == Row::Flow {
                            // Step in the model's universal variable u(p) (the Newton step
                            // δp maps to δu = u'(p) δp): linear in F in a cavitation zone,
                            // so Newton does not overshoot the saturating F(p).
                            let (u, du_dp) = self.cavitation.universal(p0, temp);
                            let mut v = self.cavitation.pressure_of(u + lambda * du_dp * dp, temp);
                            if let Some(fl) = floor {
                                v = v.max(fl);
                            }
                            v
                        } else {
                            p0 + lambda * dp
                        };
                        step = step.max((ws.trial[i][j] - p0).abs());
                        scale = scale.max(p0.abs());
                    }
                }
                last_step = if scale > T::ZERO {
                    step / scale
                } else {
                    T::ONE
                };
                let trial = ws.trial;
                self.fractions(ws, &trial, temp, false);
                let n2 = self.residual_norm2(ws, &trial);
                if n2 < norm2 * (T::ONE - T::from_f64(1e-4) * lambda)
                    || lambda <= min_lambda
                    || !n2.is_finite()
                {
                    if !n2.is_finite() {
                        return Err(SolveError::NonFinite);
                    }
                    state.pressure = trial;
                    break;
                }
                lambda *= T::HALF;
            }
        }
    }

    /// 2-norm² of the residual with the current rows (no Jacobian, `ws.r` untouched).
    fn residual_norm2(&self, ws: &Workspace<T, NX, NY>, p: &Field<T, NX, NY>) -> T {
        let p_amb = self.boundary.ambient_pressure;
        let p_sup = self.boundary.supply_pressure;
        let p_cav = self.cavitation.floor().unwrap_or(T::ZERO);
        let g0 = ws.g0;
        let mut n2 = T::ZERO;
        for i in 0..NX {
            for j in 0..NY {
                let r = match ws.rows[i][j] {
                    Row::Flow => self.flow_residual(ws, p, i, j).0,
                    Row::Supply => g0 * (p[i][j] - p_sup),
                    Row::Ambient => g0 * (p[i][j] - p_amb),
                    Row::Cavitated => g0 * (p[i][j] - p_cav),
                    Row::Drain => {
                        let (j1, j2) = if j == 0 { (1, 2) } else { (NY - 2, NY - 3) };
                        g0 * (T::from_f64(3.0) * p[i][j] - T::from_f64(4.0) * p[i][j1] + p[i][j2])
                    }
                };
                n2 += r * r;
            }
        }
        n2
    }

    fn info(&self, ws: &Workspace<T, NX, NY>, iterations: u16, res: T) -> SolveInfo {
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
        }
    }

    /// Gauge load pressure of node (i, j), Pa.
    #[inline]
    fn load(&self, p: T) -> T {
        // A drained edge node is an extrapolation that may dip below the floor.
        let p = match self.cavitation.floor() {
            Some(fl) => p.max(fl),
            None => p,
        };
        self.cavitation
            .load_pressure(p - self.boundary.ambient_pressure)
    }

    /// Integrates forces, flows and friction of a converged state. Requires `ws.f` at the
    /// converged pressure (true after `newton`).
    fn output(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        info: SolveInfo,
    ) -> FilmOutput<T> {
        let p = &state.pressure;
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.grid.dtheta();
        let dx = r * dth;
        let eta = self.fluid.viscosity.at(kin.temperature);
        let (us, uh) = (kin.omega_journal * r, kin.omega_bushing * r);
        let mut fx = T::ZERO;
        let mut fy = T::ZERO;
        let mut qx = T::ZERO; // ∬ y dF_X
        let mut qy = T::ZERO; // ∬ y dF_Y
        let mut h_min = T::from_f64(f64::MAX);
        let mut p_max = T::ZERO;
        let mut f_min = T::ONE;
        let mut tj = T::ZERO;
        let mut tb = T::ZERO;
        let mut side = T::ZERO;
        let mut supply = T::ZERO;
        let mut storage = T::ZERO;
        let mut source = T::ZERO;
        let mut channel_flows = [T::ZERO; MAX_CHANNELS];
        let inv_eta = T::ONE / eta;
        for (q, c) in channel_flows
            .iter_mut()
            .zip(self.channels.iter())
            .take(self.n_channels as usize)
        {
            let (i, j) = (c.i as usize % NX, c.j as usize % NY);
            *q = c.k * inv_eta * (self.boundary.supply_pressure - p[i][j]);
        }
        let channel: T = channel_flows.iter().fold(T::ZERO, |a, &q| a + q);
        for i in 0..NX {
            let (ie, iw) = (east::<NX>(i), west::<NX>(i));
            for j in 0..NY {
                let w = self.grid.y_weight(j);
                let da = r * dth * w;
                let pl = self.load(p[i][j]);
                let dfx = -pl * g.cos_c[i] * da;
                let dfy = -pl * g.sin_c[i] * da;
                fx += dfx;
                fy += dfy;
                qx += g.y[j] * dfx;
                qy += g.y[j] * dfy;
                let h = self.h_node(&kin.pose, i, j);
                h_min = h_min.min(h);
                p_max = p_max.max(p[i][j]);
                let interior = j > 0 && j + 1 < NY;
                if interior {
                    f_min = f_min.min(ws.f[i][j]);
                }
                // Wall shear: τ_S = η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the journal,
                // τ_H = −η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the bore.
                let f_shear = if C::SHEAR_SCALES_WITH_FRACTION {
                    ws.f[i][j]
                } else {
                    T::ONE
                };
                let dpdx = (self.load(p[ie][j]) - self.load(p[iw][j])) / (T::TWO * dx);
                let couette = eta * f_shear * (uh - us) / h;
                tj += r * (couette - h * T::HALF * dpdx) * da;
                tb += r * (-couette - h * T::HALF * dpdx) * da;
                if interior {
                    let (rf, _) = self.flow_residual(ws, p, i, j);
                    storage += ws.sa[i][j] * ws.f[i][j] - ws.sb[i][j];
                    match ws.rows[i][j] {
                        Row::Supply => supply += rf,
                        Row::Cavitated => source += rf,
                        _ => {}
                    }
                }
            }
            side += ws.gy[i][0] * (p[i][1] - p[i][0])
                + ws.gy[i][NY - 2] * (p[i][NY - 2] - p[i][NY - 1]);
        }
        // Σ(outflow + storage) over all interior volumes = side + storage; the flow rows sum
        // to zero, so supply + channels + source = side + storage. Scale: the Couette
        // throughput.
        let couette = (kin.omega_journal + kin.omega_bushing).abs()
            * r
            * T::HALF
            * self.geometry.c_mean
            * self.grid.width;
        let denom = supply
            .abs()
            .max(channel.abs())
            .max(side.abs())
            .max(storage.abs())
            .max(source.abs())
            .max(couette);
        let imbalance = supply + channel + source - side - storage;
        let mass_balance_error = if denom > T::ZERO {
            imbalance.abs() / denom
        } else {
            T::ZERO
        };
        FilmOutput {
            force: [fx, fy],
            moment: [-qy, qx],
            h_min,
            p_max,
            fraction_min: f_min,
            side_flow: side,
            supply_flow: supply,
            channel_flow: channel,
            channel_flows,
            storage_flow: storage,
            cavitation_source: source,
            mass_balance_error,
            torque_journal: tj,
            torque_bushing: tb,
            power_loss: -(tj * kin.omega_journal + tb * kin.omega_bushing),
            info,
        }
    }

    /// Lubricant fraction field of a solved state, dimensionless.
    pub fn fraction_field(&self, state: &FilmState<T, NX, NY>, temperature: T) -> Field<T, NX, NY> {
        let mut f = [[T::ONE; NY]; NX];
        for (fi, pi) in f.iter_mut().zip(state.pressure.iter()) {
            for (fv, &pv) in fi.iter_mut().zip(pi.iter()) {
                *fv = self.cavitation.fraction(pv, temperature).f;
            }
        }
        f
    }

    /// Marks the current solution as the accepted time step: its lubricant field becomes the
    /// history of the next [`Transient::History`] solve.
    pub fn accept(&self, state: &mut FilmState<T, NX, NY>, temperature: T) {
        state.fraction_prev = self.fraction_field(state, temperature);
    }

    /// Linearised coefficients at the converged state of the last [`Journal::solve`] with the
    /// same `kin` (sensitivity solves with the Newton Jacobian; row kinds frozen).
    pub fn coefficients(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<Coefficients<T>, SolveError> {
        self.coefficients_of(state, ws, kin, opts, [0, 1, 2, 3, 4, 5, 6, 7])
    }

    /// As [`Journal::coefficients`] for a journal that translates only (a parallel gap, or a
    /// rotor model without the bearing's tilt): the columns of the displacement `e_X, e_Y`
    /// and velocity `v_X, v_Y`, all four rows (forces and moments). The tilt columns are
    /// returned as zero. Half the sensitivity solves.
    pub fn coefficients_translational(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<Coefficients<T>, SolveError> {
        self.coefficients_of(state, ws, kin, opts, [0, 1, 4, 5])
    }

    /// The coefficient columns `columns` (indices as [`Journal::residual_derivatives`]):
    /// one factorisation, the analytic right-hand sides and one multi-right-hand-side solve.
    /// Stack: `K` pressure fields.
    fn coefficients_of<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
        columns: [usize; K],
    ) -> Result<Coefficients<T>, SolveError> {
        let mut k = [[T::ZERO; 4]; 4];
        let mut c = [[T::ZERO; 4]; 4];
        self.factor_at(state, ws, kin, opts)?;
        let d = self.sensitivities(state, ws, kin, &opts.transient, &columns)?;
        for (dq, &q) in d.iter().zip(columns.iter()) {
            for a in 0..4 {
                if q < 4 {
                    k[a][q] = -dq[a]
                } else if q < 8 {
                    c[a][q - 4] = -dq[a]
                }
            }
        }
        Ok(Coefficients {
            stiffness: k,
            damping: c,
        })
    }

    /// Assembles and factors the Jacobian at the state's pressure with the frozen rows.
    fn factor_at(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(), SolveError> {
        if !state.warm {
            return Err(SolveError::NotConverged {
                iterations: 0,
                residual: f32::INFINITY,
            });
        }
        self.prepare(ws, state, kin, &opts.transient)?;
        let full = C::TREATMENT != Treatment::Fraction;
        self.fractions(ws, &state.pressure, kin.temperature, full);
        self.assemble(ws, &state.pressure, true);
        ws.sys.factor()?;
        ws.factored = true;
        Ok(())
    }

    /// dQ/dq of the generalised forces for each coordinate of `columns` (indices as
    /// [`Journal::residual_derivatives`]): `J dp/dq = −∂R/∂q` with the factored Jacobian,
    /// all columns in one solve. Leaves `ws` as it is.
    fn sensitivities<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        columns: &[usize; K],
    ) -> Result<[[T; 4]; K], SolveError> {
        let mut rhs = [[[T::ZERO; K]; NY]; NX];
        self.residual_derivatives(state, ws, kin, transient, columns, &mut rhs)?;
        ws.sys.solve_many(&mut rhs);
        Ok(self.force_responses(state, &rhs))
    }

    /// `−∂R/∂q` of the flow rows for each coordinate of `columns` into `out[i][j][k]`
    /// (index 0..4: e_X, e_Y, g_X, g_Y; 4..8 their rates v_X, v_Y, w_X, w_Y), at the state's
    /// pressure with the fractions and row kinds in `ws` (as left by `factor_at`).
    ///
    /// Analytic: the gap is linear in the pose and its rate,
    /// `h = c − (e_X + g_X y) cos θ − (e_Y + g_Y y) sin θ` and `ḣ` the same in the rates, so
    /// with `s = ∂h/∂q` (or `∂ḣ/∂q̇`) the face coefficients change by
    /// `∂(k h³) = 3 k h² s` (Poiseuille), `∂(u h Δy) = u Δy s` (Couette) and the storage
    /// `ΔA (h F − (h − ḣΔt) F_prev)/Δt` (history) or `ΔA F ḣ` (quasi-static) by its linear
    /// terms. (Central differences of the residual cost two coefficient passes per column
    /// and carry a truncation error of ~1e-10.)
    fn residual_derivatives<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        columns: &[usize; K],
        out: &mut [[[T; K]; NY]; NX],
    ) -> Result<(), SolveError> {
        let fc = self.face_constants(kin, transient)?;
        let (vol, inv_dt) = (fc.vol, fc.inv_dt);
        let g = &self.geometry;
        let three = T::from_f64(3.0);
        let kx3 = three * fc.kx;
        // The half of the mean gap's derivative (s_j + s_n)/2 is folded in here.
        let ky3h = three * fc.ky * T::HALF;
        let u_dy = fc.u_half * fc.dy;
        let history = inv_dt > T::ZERO;
        let pose = &kin.pose;
        let p = &state.pressure;
        for (i, oi) in out.iter_mut().enumerate() {
            let (ie, iw) = (east::<NX>(i), west::<NX>(i));
            for (j, oij) in oi.iter_mut().enumerate() {
                if ws.rows[i][j] != Row::Flow {
                    *oij = [T::ZERO; K];
                    continue;
                }
                // Flow rows are interior (1 <= j <= NY - 2); the clamps keep every index
                // provably in range.
                let (jn, js) = ((j + 1).min(NY - 1), j.saturating_sub(1));
                let pc = p[i][j];
                let hf_e = self.h_face(pose, i, j);
                let hf_w = self.h_face(pose, iw, j);
                let hc = self.h_node(pose, i, j);
                let hm_n = (hc + self.h_node(pose, i, jn)) * T::HALF;
                let hm_s = (self.h_node(pose, i, js) + hc) * T::HALF;
                let (fe, fw) = if ws.forward {
                    (ws.f[i][j], ws.f[iw][j])
                } else {
                    (ws.f[ie][j], ws.f[i][j])
                };
                let f = ws.f[i][j];
                let fp = state.fraction_prev[i][j];
                // ∂R = a_e s_e + a_w s_w + b_c s_c + b_n s_n + b_s s_s (pose columns) with
                // s at the east/west faces and the node and its north/south neighbours.
                let a_e = kx3 * hf_e.sq() * (pc - p[ie][j]) + u_dy * fe;
                let a_w = kx3 * hf_w.sq() * (pc - p[iw][j]) - u_dy * fw;
                let b_n = ky3h * hm_n.sq() * (pc - p[i][jn]);
                let b_s = ky3h * hm_s.sq() * (pc - p[i][js]);
                let b_c = b_n + b_s + vol * inv_dt * (f - fp);
                // Rate columns: ∂(storage)/∂ḣ.
                let e_c = vol * if history { fp } else { f };
                let (yc, yn, ys) = (g.y[j], g.y[jn], g.y[js]);
                for (o, &q) in oij.iter_mut().zip(columns.iter()) {
                    let tilt = q % 4 >= 2;
                    let (wc, wn, ws_) = if tilt {
                        (yc, yn, ys)
                    } else {
                        (T::ONE, T::ONE, T::ONE)
                    };
                    let (tf_e, tf_w, tc) = if q % 2 == 0 {
                        (g.cos_f[i], g.cos_f[iw], g.cos_c[i])
                    } else {
                        (g.sin_f[i], g.sin_f[iw], g.sin_c[i])
                    };
                    // s = −w·trig, so −∂R = w·trig·(…).
                    *o = if q < 4 {
                        wc * (a_e * tf_e + a_w * tf_w + b_c * tc) + (wn * b_n + ws_ * b_s) * tc
                    } else {
                        wc * e_c * tc
                    };
                }
            }
        }
        Ok(())
    }

    /// Solves `(J + i W) x = b_r + i b_i` (W = diag(`w`), J factored in `ws.sys`) by
    /// GMRES(GMRES_RESTART) on the left-preconditioned system `(I + i J⁻¹W) x = J⁻¹ b`.
    fn complex_solve(
        &self,
        ws: &mut Workspace<T, NX, NY>,
        w: &Field<T, NX, NY>,
        br: &Field<T, NX, NY>,
        bi: &Field<T, NX, NY>,
    ) -> Result<(Field<T, NX, NY>, Field<T, NX, NY>), SolveError> {
        type C<T, const NX: usize, const NY: usize> = [Field<T, NX, NY>; 2];
        let zero = [[T::ZERO; NY]; NX];
        let dot = |a: &C<T, NX, NY>, b: &C<T, NX, NY>| -> (T, T) {
            // <a, b> = Σ conj(a) b.
            let (mut re, mut im) = (T::ZERO, T::ZERO);
            for i in 0..NX {
                for j in 0..NY {
                    let (ar, ai, b_r, b_i) = (a[0][i][j], a[1][i][j], b[0][i][j], b[1][i][j]);
                    re += ar * b_r + ai * b_i;
                    im += ar * b_i - ai * b_r;
                }
            }
            (re, im)
        };
        let norm = |a: &C<T, NX, NY>| dot(a, a).0.sqrt();
        // y ↦ y + i J⁻¹(W y).
        let apply = |ws: &mut Workspace<T, NX, NY>, y: &C<T, NX, NY>| -> C<T, NX, NY> {
            let mut zr = zero;
            let mut zi = zero;
            for i in 0..NX {
                for j in 0..NY {
                    zr[i][j] = w[i][j] * y[0][i][j];
                    zi[i][j] = w[i][j] * y[1][i][j];
                }
            }
            ws.sys.solve(&mut zr);
            ws.sys.solve(&mut zi);
            let mut out = *y;
            for i in 0..NX {
                for j in 0..NY {
                    out[0][i][j] -= zi[i][j];
                    out[1][i][j] += zr[i][j];
                }
            }
            out
        };
        let mut rhs: C<T, NX, NY> = [*br, *bi];
        ws.sys.solve(&mut rhs[0]);
        ws.sys.solve(&mut rhs[1]);
        let target = norm(&rhs) * T::from_f64(DYNAMIC_TOL);
        let mut x: C<T, NX, NY> = rhs; // J⁻¹ b: the solution without storage
        for _ in 0..GMRES_CYCLES {
            let ax = apply(ws, &x);
            let mut r = rhs;
            for k in 0..2 {
                for i in 0..NX {
                    for j in 0..NY {
                        r[k][i][j] -= ax[k][i][j];
                    }
                }
            }
            let beta = norm(&r);
            if !beta.is_finite() {
                return Err(SolveError::NonFinite);
            }
            if beta <= target {
                return Ok((x[0], x[1]));
            }
            let mut v = [[zero; 2]; GMRES_RESTART + 1];
            let inv = T::ONE / beta;
            for k in 0..2 {
                for i in 0..NX {
                    for j in 0..NY {
                        v[0][k][i][j] = r[k][i][j] * inv;
                    }
                }
            }
            // Hessenberg (complex) and Givens rotations.
            let mut h = [[(T::ZERO, T::ZERO); GMRES_RESTART]; GMRES_RESTART + 1];
            let mut cs = [(T::ZERO, T::ZERO); GMRES_RESTART];
            let mut sn = [(T::ZERO, T::ZERO); GMRES_RESTART];
            let mut g = [(T::ZERO, T::ZERO); GMRES_RESTART + 1];
            g[0] = (beta, T::ZERO);
            let mul = |a: (T, T), b: (T, T)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
            let conj = |a: (T, T)| (a.0, -a.1);
            let mut used = 0;
            for m in 0..GMRES_RESTART {
                let mut wv = apply(ws, &v[m]);
                for (l, hl) in h.iter_mut().enumerate().take(m + 1) {
                    let c = dot(&v[l], &wv);
                    hl[m] = c;
                    for k in 0..2 {
                        for i in 0..NX {
                            for j in 0..NY {
                                // wv −= c v_l (complex).
                                let (vr, vi) = (v[l][0][i][j], v[l][1][i][j]);
                                if k == 0 {
                                    wv[0][i][j] -= c.0 * vr - c.1 * vi;
                                } else {
                                    wv[1][i][j] -= c.0 * vi + c.1 * vr;
                                }
                            }
                        }
                    }
                }
                let hn = norm(&wv);
                h[m + 1][m] = (hn, T::ZERO);
                if hn > T::ZERO {
                    let inv = T::ONE / hn;
                    for k in 0..2 {
                        for i in 0..NX {
                            for j in 0..NY {
                                v[m + 1][k][i][j] = wv[k][i][j] * inv;
                            }
                        }
                    }
                }
                // Apply the previous rotations to column m, then a new one.
                for l in 0..m {
                    let (a, b) = (h[l][m], h[l + 1][m]);
                    h[l][m] = (
                        mul(conj(cs[l]), a).0 + mul(conj(sn[l]), b).0,
                        mul(conj(cs[l]), a).1 + mul(conj(sn[l]), b).1,
                    );
                    let t1 = mul(sn[l], a);
                    let t2 = mul(cs[l], b);
                    h[l + 1][m] = (t2.0 - t1.0, t2.1 - t1.1);
                }
                let (a, b) = (h[m][m], h[m + 1][m]);
                let na = (a.0 * a.0 + a.1 * a.1).sqrt();
                let nb = (b.0 * b.0 + b.1 * b.1).sqrt();
                let den = (na * na + nb * nb).sqrt();
                if den == T::ZERO {
                    used = m;
                    break;
                }
                // c = a/den, s = b/den: the rotation [[c̄, s̄], [−s, c]] zeroes b.
                cs[m] = (a.0 / den, a.1 / den);
                sn[m] = (b.0 / den, b.1 / den);
                h[m][m] = (den, T::ZERO);
                h[m + 1][m] = (T::ZERO, T::ZERO);
                let gm = g[m];
                g[m] = mul(conj(cs[m]), gm);
                let t = mul(sn[m], gm);
                g[m + 1] = (-t.0, -t.1);
                used = m + 1;
                let res = (g[m + 1].0 * g[m + 1].0 + g[m + 1].1 * g[m + 1].1).sqrt();
                if res <= target || hn == T::ZERO {
                    break;
                }
            }
            // Back-substitution H y = g, x += V y.
            let mut y = [(T::ZERO, T::ZERO); GMRES_RESTART];
            for l in (0..used).rev() {
                let mut acc = g[l];
                for (q, yq) in y.iter().enumerate().take(used).skip(l + 1) {
                    let t = mul(h[l][q], *yq);
                    acc = (acc.0 - t.0, acc.1 - t.1);
                }
                let d = h[l][l];
                let dd = d.0 * d.0 + d.1 * d.1;
                if dd == T::ZERO {
                    return Err(SolveError::NonFinite);
                }
                // acc / d.
                y[l] = (
                    (acc.0 * d.0 + acc.1 * d.1) / dd,
                    (acc.1 * d.0 - acc.0 * d.1) / dd,
                );
            }
            for (l, yl) in y.iter().enumerate().take(used) {
                for i in 0..NX {
                    for j in 0..NY {
                        let (vr, vi) = (v[l][0][i][j], v[l][1][i][j]);
                        x[0][i][j] += yl.0 * vr - yl.1 * vi;
                        x[1][i][j] += yl.0 * vi + yl.1 * vr;
                    }
                }
            }
        }
        Err(SolveError::NotConverged {
            iterations: (GMRES_CYCLES * GMRES_RESTART) as u16,
            residual: f32::INFINITY,
        })
    }

    /// Generalised force change `Σ ∂Q/∂p_k dp_k` of a pressure change `dp` (the force depends
    /// on q only through p).
    /// [`Journal::force_response`] of each of `K` interleaved pressure perturbations.
    fn force_responses<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        dp: &[[[T; K]; NY]; NX],
    ) -> [[T; 4]; K] {
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.grid.dtheta();
        let mut dq = [[T::ZERO; 4]; K];
        let p_amb = self.boundary.ambient_pressure;
        for (i, dpi) in dp.iter().enumerate() {
            for (j, dpij) in dpi.iter().enumerate() {
                let w = r * dth * self.grid.y_weight(j) * self.load_slope(state, i, j, p_amb);
                for (d, &v) in dq.iter_mut().zip(dpij.iter()) {
                    let da = w * v;
                    let dfx = -g.cos_c[i] * da;
                    let dfy = -g.sin_c[i] * da;
                    d[0] += dfx;
                    d[1] += dfy;
                    d[2] += g.y[j] * dfx;
                    d[3] += g.y[j] * dfy;
                }
            }
        }
        dq
    }

    fn force_response(&self, state: &FilmState<T, NX, NY>, dp: &Field<T, NX, NY>) -> [T; 4] {
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.grid.dtheta();
        let mut dq = [T::ZERO; 4];
        let p_amb = self.boundary.ambient_pressure;
        for i in 0..NX {
            for j in 0..NY {
                let slope = self.load_slope(state, i, j, p_amb);
                let da = r * dth * self.grid.y_weight(j) * slope * dp[i][j];
                let dfx = -g.cos_c[i] * da;
                let dfy = -g.sin_c[i] * da;
                dq[0] += dfx;
                dq[1] += dfy;
                dq[2] += g.y[j] * dfx;
                dq[3] += g.y[j] * dfy;
            }
        }
        dq
    }

    /// Frequency-dependent coefficients at the whirl frequency `whirl` (rad/s): the dynamic
    /// stiffness `K(ω)` and damping `C(ω)` of small harmonic motion `q = Re(q̂ e^{iωt})` about
    /// the converged state of the last quasi-static [`Journal::solve`] with `kin`, such that
    /// the complex impedance is `Z(ω) = K(ω) + iω C(ω)` (same layout as [`Coefficients`]).
    ///
    /// The quasi-static coefficients linearise `F ∂h/∂t`; this adds the lubricant storage
    /// `h ∂F/∂t = h F'(p) ∂p/∂t` of the mass-conserving film (the gas-laden film's
    /// compressibility, which [`Transient::History`] integrates in time):
    /// `(J + iω S) p̂ = −(∂R/∂q + iω ∂R/∂q̇) q̂`, `S = diag(ΔA·h·F'(p))` on the flow rows.
    /// The complex system is solved with the real factorisation of `J` as preconditioner by
    /// restarted GMRES on `(I + iω J⁻¹S) x = J⁻¹ b` (heap-free: the Krylov basis lives on the
    /// stack, 2·(GMRES_RESTART + 1) fields). Models without storage (`F ≡ 1` or
    /// complementarity) return the quasi-static coefficients.
    pub fn dynamic_coefficients(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
        whirl: T,
    ) -> Result<Coefficients<T>, SolveError> {
        let qs = SolveOptions {
            transient: Transient::QuasiStatic,
            ..*opts
        };
        if C::TREATMENT != Treatment::Fraction || whirl == T::ZERO {
            return self.coefficients(state, ws, kin, &qs);
        }
        if !whirl.is_finite() {
            return Err(SolveError::NonFinite);
        }
        self.factor_at(state, ws, kin, &qs)?;
        // Storage weights S = ΔA·h·F'(p) of the flow rows (ws.df is F' at the state).
        let dx = self.grid.radius * self.grid.dtheta();
        let vol = dx * self.grid.dy();
        let mut s = [[T::ZERO; NY]; NX];
        for i in 0..NX {
            for j in 0..NY {
                if ws.rows[i][j] == Row::Flow {
                    s[i][j] = whirl * vol * self.h_node(&kin.pose, i, j) * ws.df[i][j];
                }
            }
        }
        let mut k = [[T::ZERO; 4]; 4];
        let mut c = [[T::ZERO; 4]; 4];
        let mut br = [[T::ZERO; NY]; NX];
        let mut bi = [[T::ZERO; NY]; NX];
        let mut both = [[[T::ZERO; 2]; NY]; NX];
        for q in 0..4 {
            self.residual_derivatives(state, ws, kin, &qs.transient, &[q, q + 4], &mut both)?;
            for ((r, i), b) in br.iter_mut().zip(bi.iter_mut()).zip(both.iter()) {
                for ((vr, vi), &[dq, dv]) in r.iter_mut().zip(i.iter_mut()).zip(b.iter()) {
                    *vr = dq;
                    *vi = whirl * dv;
                }
            }
            let (xr, xi) = self.complex_solve(ws, &s, &br, &bi)?;
            let fr = self.force_response(state, &xr);
            let fi = self.force_response(state, &xi);
            for a in 0..4 {
                k[a][q] = -fr[a];
                c[a][q] = -fi[a] / whirl;
            }
        }
        Ok(Coefficients {
            stiffness: k,
            damping: c,
        })
    }

    /// ∂p_load/∂p of node (i, j) as a cell weight in [0, 1]. For a clipping model
    /// (half-Sommerfeld) the weight is the part of the cell where the gauge pressure,
    /// interpolated linearly between neighbouring nodes, is positive: counting boundary cells
    /// whole would make the coefficients first-order in Δθ (measured: C_xy 6 % high at
    /// ε = 0.6 with 160 cells).
    fn load_slope(&self, state: &FilmState<T, NX, NY>, i: usize, j: usize, p_amb: T) -> T {
        // `load()` clamps a drained edge node's extrapolated pressure to the model's floor:
        // there the load does not move with the pressure.
        if let Some(fl) = self.cavitation.floor()
            && state.pressure[i][j] < fl
        {
            return T::ZERO;
        }
        let clips = self.cavitation.load_pressure(-T::ONE) == T::ZERO;
        if !clips {
            return T::ONE;
        }
        let g = state.pressure[i][j] - p_amb;
        let half = |gn: T| -> T {
            if (g > T::ZERO) == (gn > T::ZERO) {
                if g > T::ZERO { T::ONE } else { T::ZERO }
            } else {
                // Zero crossing at t node spacings from this node; this half cell is 0.5.
                let share = (g / (g - gn) * T::TWO).min(T::ONE);
                if g > T::ZERO { share } else { T::ONE - share }
            }
        };
        let gw = state.pressure[west::<NX>(i)][j] - p_amb;
        let ge = state.pressure[east::<NX>(i)][j] - p_amb;
        (half(gw) + half(ge)) * T::HALF
    }

    /// Static equilibrium: finds the journal position (e_X, e_Y) where the film carries the
    /// external `load` (N, on the journal), by Newton with the film stiffness. Tilt, spin and
    /// temperature come from `kin`; velocities are taken as zero. Returns the kinematics at
    /// equilibrium and the film output there.
    pub fn equilibrium(
        &self,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        load: [T; 2],
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(Kinematics<T>, FilmOutput<T>), SolveError> {
        let w = (load[0].sq() + load[1].sq()).sqrt();
        if !w.is_finite() || !kin.is_finite() {
            return Err(SolveError::NonFinite);
        }
        let c = self.geometry.c_mean;
        let mut k = *kin;
        k.rate = PoseRate::default();
        let tol = opts.tolerance.sqrt() * T::from_f64(1e-2);
        let e_max = T::from_f64(0.995) * self.min_clearance_centred();
        let max_outer = 60;
        for it in 0..max_outer {
            let out = self.solve(state, ws, &k, opts)?;
            let rx = out.force[0] + load[0];
            let ry = out.force[1] + load[1];
            let resid = (rx.sq() + ry.sq()).sqrt();
            if resid <= tol * w.max(T::EPSILON) && it > 0 {
                return Ok((k, out));
            }
            self.factor_at(state, ws, &k, opts)?;
            let [dx, dy] = self.sensitivities(state, ws, &k, &opts.transient, &[0, 1])?;
            // F(e + δ) ≈ F + J δ with J = dF/de; solve J δ = −(F + W).
            let (a, b2, c2, d) = (dx[0], dy[0], dx[1], dy[1]);
            let det = a * d - b2 * c2;
            if !(det.abs() > T::ZERO) || !det.is_finite() {
                return Err(SolveError::Singular);
            }
            let mut sx = -(d * rx - b2 * ry) / det;
            let mut sy = -(-c2 * rx + a * ry) / det;
            // Limit the step to a fraction of the clearance and stay inside the bore.
            let smax = T::from_f64(0.2) * c;
            let sn = (sx.sq() + sy.sq()).sqrt();
            if sn > smax {
                sx = sx * smax / sn;
                sy = sy * smax / sn;
            }
            let mut nx = k.pose.ex + sx;
            let mut ny = k.pose.ey + sy;
            let en = (nx.sq() + ny.sq()).sqrt();
            if en > e_max {
                // Halfway to the wall along the step.
                let target = (k.pose.ex.sq() + k.pose.ey.sq()).sqrt() * T::HALF + e_max * T::HALF;
                nx = nx * target / en;
                ny = ny * target / en;
            }
            k.pose.ex = nx;
            k.pose.ey = ny;
        }
        Err(SolveError::NotConverged {
            iterations: max_outer,
            residual: f32::NAN,
        })
    }

    /// Smallest bore clearance of the centred journal, m.
    fn min_clearance_centred(&self) -> T {
        let mut m = T::from_f64(f64::MAX);
        for i in 0..NX {
            for j in 0..NY {
                m = m.min(self.geometry.c_node[i][j]);
            }
        }
        m
    }
}

#[cfg(test)]
mod tests;
