//! Thrust bearings (physics notes §4): the film between a rotating collar face (the runner)
//! and a fixed ring of sector pads, each tapered over part of its arc and flat over the rest,
//! separated by feed grooves at the supply pressure.
//!
//! # Model
//!
//! The thrust film is the journal film's solver in polar form: the same finite volumes,
//! cavitation models, lubricant history, row logic, Newton iteration and periodic block
//! solver ([`Journal`]), on a grid of one pad pitch (`NX` cells from the middle of groove 0
//! to the middle of groove 1, periodic across the groove) whose `y` runs across the pad from
//! the inner radius `r_i` (node `j = 0`) to the outer `r_o` (`j = NY − 1`), `r = R + y` with
//! the mean radius `R = (r_i + r_o)/2`. The feed groove is a supply region (its edges located
//! to 1/256 of a cell, as a journal's grooves); inner and outer radius carry the edge
//! conditions of the [`Boundary`] (ambient, or free-draining for the mass-conserving models).
//!
//! The grooves hold the supply pressure across the whole pad width, so the pads do not
//! exchange lubricant except through them: each pad is its own film, and the bearing is the
//! sum of its pads. All pads have one profile, so one grid serves them all: pad `k`, turned
//! by `θ_k = k·360°/N` from pad 0, is pad 0 with the runner's tilt turned by `−θ_k`, and its
//! moments are turned back by `+θ_k`. The caller keeps one [`FilmState`] per pad (its warm
//! start and lubricant history) and one [`Workspace`] of one pad's size for all of them: at
//! the seed's 8 pads of 30 × 12 that is 8 states of 360 nodes. A temperature field in that
//! workspace ([`Workspace::set_temperature_field`]) is one pad's grid and serves every pad
//! alike: pad `k`'s node (i, j) takes the field's (i, j).
//!
//! Gap: `h = C(θ) + z + r (β_X sin θ − β_Y cos θ)`, with `C` the pads' profile
//! ([`ThrustPads`]: the land gap plus the taper), `z` the runner's axial displacement away
//! from the pads and `β` its tilt relative to the pads, signed so that a positive `β_X`
//! opens the gap at +Y (θ = 90°). The runner rotates from +X towards +Y at `ω`.
//!
//! Fluxes per unit length (liquid density divided out), the pads at rest, `u = ω r`:
//!
//! - circumferential: `q_θ = −h³/(12 η r) ∂p/∂θ + u h F/2`;
//! - radial: `q_r = −h³/(12 η) ∂p/∂r + ρ ω² r h³ F/(40 η)`.
//!
//! The second term of `q_r` is the centrifugal flow. Derivation: the radial momentum
//! balance of the thin film with the fluid's inertia kept in its centripetal term only is
//! `η ∂²u_r/∂z² = ∂p/∂r − ρ v_θ²/r`, with the circumferential velocity of the Couette flow
//! `v_θ = ω r ζ/h` (`ζ` across the film, 0 at the pad, `h` at the runner). With `u_r = 0`
//! on both surfaces, `u_r = (∂p/∂r)(ζ² − ζh)/(2η) − ρ ω² r (ζ⁴ − ζ h³)/(12 η h²)`, and
//! `∫₀ʰ u_r dζ = −h³/(12η) ∂p/∂r + ρ ω² r h³ (1/2 − 1/5)/(12 η) = … + ρ ω² r h³/(40 η)`. In a
//! cavitated zone the term carries the lubricant fraction `F` as the Couette flux does (the
//! physics notes' form): upwind, from the inner node.
//!
//! # Results and signs
//!
//! Forces and moments act **on the runner**, about the bearing centre: `F_z = ∬ p dA`
//! (positive pushes the runner away from the pads), `M_X = ∬ p r sin θ dA`,
//! `M_Y = −∬ p r cos θ dA`: the generalised forces of `(z, β_X, β_Y)`. A tilt `β_X > 0`
//! opens the gap at +Y, so a restoring `M_X` is negative. Stiffness and damping
//! `K_ab = −∂Q_a/∂q_b` in the order `(z, β_X, β_Y)`.

use crate::Real;
use crate::cavitation::Cavitation;
use crate::error::{ParamError, SolveError, in_range, positive};
use crate::film::{
    Boundary, EarlierContent, FilmFluxes, FilmOutput, FilmState, Journal, Kinematics, SolveInfo,
    SolveOptions, StorageTolerance, Transient, Workspace,
};
use crate::fluid::Fluid;
use crate::gap::{Gap, Pose, PoseRate};
use crate::grid::{Field, Grid};

/// The pads of a thrust bearing: `pads` equal segments around the collar, each a feed groove
/// then a pad; groove `k` is centred at `k·360°/N` from +X, so pad `k` starts (its leading
/// edge, where the runner's surface enters it) at `k·360°/N + groove/2`.
///
/// Profile of a pad, `ψ` from its leading edge: `C = h_land + d (1 − ψ/(τ ψ_pad))` on the
/// taper (`ψ < τ ψ_pad`), `C = h_land` on the flat; `C = h_land + d_groove` in a groove,
/// which is held at the supply pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ThrustPads<T> {
    /// Number of pads N (2..=255).
    pub pads: u8,
    /// Angular width of each groove, rad (0 < groove < 360°/N).
    pub groove: T,
    /// Share τ of the pad arc that is tapered, dimensionless (0 ≤ τ ≤ 1).
    pub taper_fraction: T,
    /// Taper depth d: extra gap at the pad's leading edge, m (≥ 0).
    pub taper_depth: T,
    /// Land gap h_land: the film at the flat land for the runner at `z = 0` untilted, m.
    pub land_gap: T,
    /// Groove depth d_groove below the land, m (sets the groove's shear; the groove's
    /// pressure is the supply pressure).
    pub groove_depth: T,
}

impl<T: Real> ThrustPads<T> {
    /// Validated pads.
    pub fn new(
        pads: u8,
        groove: T,
        taper_fraction: T,
        taper_depth: T,
        land_gap: T,
        groove_depth: T,
    ) -> Result<Self, ParamError> {
        if pads < 2 {
            return Err(ParamError::OutOfRange("number of pads (2..=255)"));
        }
        let pitch = T::TAU / T::from_usize(pads as usize);
        positive(groove, "groove angular width (rad)")?;
        if !(groove < pitch) {
            return Err(ParamError::OutOfRange(
                "groove angular width (rad, less than the pad pitch 360 deg/N)",
            ));
        }
        in_range(taper_fraction, T::ZERO, T::ONE, "taper fraction (-)")?;
        in_range(taper_depth, T::ZERO, T::from_f64(1.0), "taper depth (m)")?;
        positive(land_gap, "land gap (m)")?;
        positive(groove_depth, "groove depth (m)")?;
        Ok(Self {
            pads,
            groove,
            taper_fraction,
            taper_depth,
            land_gap,
            groove_depth,
        })
    }
    /// Angle between neighbouring grooves, 360°/N in rad.
    pub fn pitch(&self) -> T {
        T::TAU / T::from_usize(self.pads as usize)
    }
    /// Arc of one pad, rad (the pitch less a groove).
    pub fn pad_arc(&self) -> T {
        self.pitch() - self.groove
    }
    /// Angle of pad `k`'s leading edge, rad.
    pub fn pad_start(&self, k: usize) -> T {
        T::from_usize(k) * self.pitch() + self.groove * T::HALF
    }
    /// `ψ`: the angle from the leading edge of the pad whose segment holds `theta` (rad),
    /// in `[0, pitch)`; the groove is `ψ ≥` [`ThrustPads::pad_arc`].
    fn local(&self, theta: T) -> T {
        let pitch = self.pitch();
        let d = (theta - self.groove * T::HALF).to_f64() / pitch.to_f64();
        let frac = d - libm::floor(d);
        T::from_f64(frac) * pitch
    }
}

impl<T: Real> Gap<T> for ThrustPads<T> {
    fn clearance(&self, theta: T, _y: T) -> T {
        let psi = self.local(theta);
        let arc = self.pad_arc();
        if psi >= arc {
            return self.land_gap + self.groove_depth;
        }
        let taper = self.taper_fraction * arc;
        if psi < taper {
            self.land_gap + self.taper_depth * (T::ONE - psi / taper)
        } else {
            self.land_gap
        }
    }
    fn fed(&self, theta: T, _y: T) -> bool {
        self.local(theta) >= self.pad_arc()
    }
}

/// Kinematic state of a thrust film: the runner relative to the pads.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ThrustKinematics<T> {
    /// Axial displacement z of the runner away from the pads, m (the flat-land film is
    /// `h_land + z`).
    pub axial: T,
    /// Tilt `[β_X, β_Y]` of the runner relative to the pads, rad (β_X > 0 opens the gap at
    /// +Y).
    pub tilt: [T; 2],
    /// dz/dt, m/s.
    pub axial_rate: T,
    /// dβ/dt, rad/s.
    pub tilt_rate: [T; 2],
    /// Runner spin ω, rad/s (from +X towards +Y).
    pub omega: T,
    /// Film temperature, K (as [`Kinematics::temperature`]: unused for the viscosity and
    /// the solubility while the workspace holds a temperature field).
    pub temperature: T,
}

impl<T: Real> ThrustKinematics<T> {
    /// A runner at axial displacement `axial` (m), untilted, at rest except for its spin
    /// `omega` (rad/s), at `temperature` (K).
    pub fn steady(axial: T, omega: T, temperature: T) -> Self {
        Self {
            axial,
            omega,
            temperature,
            ..Self::default()
        }
    }
    /// The film solver's kinematics: the internal pose `(e_X, g_X, g_Y) = (z, β_X, β_Y)`.
    fn film(&self) -> Kinematics<T> {
        Kinematics {
            pose: Pose {
                ex: self.axial,
                ey: T::ZERO,
                gx: self.tilt[0],
                gy: self.tilt[1],
            },
            rate: PoseRate {
                vx: self.axial_rate,
                vy: T::ZERO,
                wx: self.tilt_rate[0],
                wy: self.tilt_rate[1],
            },
            omega_journal: self.omega,
            omega_bushing: T::ZERO,
            temperature: self.temperature,
        }
    }
}

/// Results of a thrust film solve. Forces and moments act on the runner.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ThrustOutput<T> {
    /// Axial force F_z on the runner, N (positive pushes it away from the pads: the load the
    /// film carries).
    pub axial_force: T,
    /// Moments `[M_X, M_Y]` on the runner about the bearing centre, N·m.
    pub moment: [T; 2],
    /// Torque the film exerts against the runner's spin, N·m (about −z for ω > 0: the drive
    /// supplies it; positive for a braking film).
    pub friction_torque: T,
    /// Friction power of the film, W (the runner's torque times its spin).
    pub power_loss: T,
    /// Viscous dissipation of the film, W ([`FilmOutput::dissipation`]: the Couette and
    /// Poiseuille flows' work; what heats the oil).
    pub dissipation: T,
    /// Gross flow from the grooves into the pads, m³/s ([`FilmOutput::groove_feed`]).
    pub groove_feed: T,
    /// Gross flow from the pads into the grooves, m³/s ([`FilmOutput::groove_return`]).
    pub groove_return: T,
    /// Gross flow drawn in through the inner and outer radius, m³/s.
    pub edge_inflow: T,
    /// Gross flow out through the inner and outer radius, m³/s.
    pub edge_outflow: T,
    /// `∬ F/h dA` over the pads, m ([`FilmOutput::inverse_gap_area`]).
    pub inverse_gap_area: T,
    /// Minimum film thickness, m.
    pub min_film: T,
    /// Maximum absolute pressure, Pa.
    pub max_pressure: T,
    /// Minimum lubricant fraction over the whole film (edge nodes included; see
    /// [`FilmOutput::fraction_min`]), dimensionless.
    pub min_fraction: T,
    /// Minimum lubricant fraction over the interior nodes, dimensionless.
    pub min_fraction_interior: T,
    /// Volume flow out through the inner radius, m³/s (negative: drawn in).
    pub inner_flow: T,
    /// Volume flow out through the outer radius, m³/s.
    pub outer_flow: T,
    /// Volume flow supplied by the grooves, m³/s.
    pub supply_flow: T,
    /// Rate of change of the film's lubricant volume, m³/s.
    pub storage_flow: T,
    /// Relative closure error of supply = inner + outer + storage, dimensionless.
    pub mass_balance_error: T,
    /// Solver diagnostics.
    pub info: SolveInfo,
}

impl<T: Real> ThrustOutput<T> {
    /// Two sets of pads together: forces, torques and flows add, extremes are the extremes of
    /// both, the diagnostics as [`Thrust::solve`] says.
    fn plus(&self, o: &Self) -> Self {
        let (a, b) = (&self.info, &o.info);
        Self {
            axial_force: self.axial_force + o.axial_force,
            moment: [self.moment[0] + o.moment[0], self.moment[1] + o.moment[1]],
            friction_torque: self.friction_torque + o.friction_torque,
            power_loss: self.power_loss + o.power_loss,
            dissipation: self.dissipation + o.dissipation,
            groove_feed: self.groove_feed + o.groove_feed,
            groove_return: self.groove_return + o.groove_return,
            edge_inflow: self.edge_inflow + o.edge_inflow,
            edge_outflow: self.edge_outflow + o.edge_outflow,
            inverse_gap_area: self.inverse_gap_area + o.inverse_gap_area,
            min_film: self.min_film.min(o.min_film),
            max_pressure: self.max_pressure.max(o.max_pressure),
            min_fraction: self.min_fraction.min(o.min_fraction),
            min_fraction_interior: self.min_fraction_interior.min(o.min_fraction_interior),
            inner_flow: self.inner_flow + o.inner_flow,
            outer_flow: self.outer_flow + o.outer_flow,
            supply_flow: self.supply_flow + o.supply_flow,
            storage_flow: self.storage_flow + o.storage_flow,
            mass_balance_error: self.mass_balance_error.max(o.mass_balance_error),
            info: SolveInfo {
                iterations: a.iterations.max(b.iterations),
                residual: a.residual.max(b.residual),
                cavitated_nodes: a.cavitated_nodes.saturating_add(b.cavitated_nodes),
                draining_edges: a.draining_edges.saturating_add(b.draining_edges),
                unsettled_edges: a.unsettled_edges.saturating_add(b.unsettled_edges),
            },
        }
    }

    fn of(out: &FilmOutput<T>, omega: T) -> Self {
        let torque = -out.torque_journal;
        Self {
            axial_force: out.force[0],
            moment: out.moment,
            friction_torque: if omega < T::ZERO { -torque } else { torque },
            power_loss: out.power_loss,
            dissipation: out.dissipation,
            groove_feed: out.groove_feed,
            groove_return: out.groove_return,
            edge_inflow: out.edge_inflow,
            edge_outflow: out.edge_outflow,
            inverse_gap_area: out.inverse_gap_area,
            min_film: out.h_min,
            max_pressure: out.p_max,
            min_fraction: out.fraction_min,
            min_fraction_interior: out.fraction_min_interior,
            inner_flow: out.edge_flows[0],
            outer_flow: out.edge_flows[1],
            supply_flow: out.supply_flow,
            storage_flow: out.storage_flow,
            mass_balance_error: out.mass_balance_error,
            info: out.info,
        }
    }
}

/// Linearised thrust film coefficients in `(z, β_X, β_Y)`: `stiffness[a][b] = −∂Q_a/∂q_b`,
/// `damping[a][b] = −∂Q_a/∂q̇_b` with `Q = (F_z, M_X, M_Y)`; N/m, N/rad, N·m/m, N·m/rad
/// (damping per unit rate). The fixed-boundary derivative of the discrete film, as the
/// journal's [`Coefficients`](crate::Coefficients).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrustCoefficients<T> {
    /// Stiffness K.
    pub stiffness: [[T; 3]; 3],
    /// Damping C.
    pub damping: [[T; 3]; 3],
}

impl<T: Real> ThrustCoefficients<T> {
    /// The sum of two sets of coefficients (two pads', two faces').
    pub fn plus(&self, o: &Self) -> Self {
        let mut out = *self;
        for a in 0..3 {
            for b in 0..3 {
                out.stiffness[a][b] += o.stiffness[a][b];
                out.damping[a][b] += o.damping[a][b];
            }
        }
        out
    }
}

/// The internal coordinates of `(z, β_X, β_Y)` in the film's pose columns.
const COLUMNS: [usize; 3] = [0, 2, 3];

/// A thrust film: the pads of one bearing face against the runner. Built once, solved many
/// times (`&self`); one [`FilmState`] per pad and one [`Workspace`] (as for a journal film,
/// of one pad's grid: `NX` cells over a pad pitch, `NY` nodes from the inner to the outer
/// radius).
#[derive(Clone, Copy, Debug)]
pub struct Thrust<T, C, const NX: usize, const NY: usize> {
    film: Journal<T, C, NX, NY, true>,
    /// The pads.
    pub pads: ThrustPads<T>,
    /// Inner radius r_i of the pads, m.
    pub inner_radius: T,
    /// Outer radius r_o of the pads, m.
    pub outer_radius: T,
}

/// `(sin, cos)` of pad `k`'s turn `θ_k` and the runner's kinematics in its frame.
fn pad_frame<T: Real>(kin: &ThrustKinematics<T>, turn: T) -> ((T, T), Kinematics<T>) {
    let (s, c) = turn.sin_cos();
    // β' = R(−θ_k) β: the tilt as pad 0 sees it.
    let rot = |b: [T; 2]| [c * b[0] + s * b[1], c * b[1] - s * b[0]];
    let k = ThrustKinematics {
        tilt: rot(kin.tilt),
        tilt_rate: rot(kin.tilt_rate),
        ..*kin
    };
    ((s, c), k.film())
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize> Thrust<T, C, NX, NY> {
    /// Builds a thrust film: pads from `inner_radius` to `outer_radius` (m), the fluid and
    /// the boundary pressures (the grooves at the supply pressure, inner and outer radius at
    /// the edge condition), with or without the centrifugal flux (`centrifugal`).
    pub fn new(
        inner_radius: T,
        outer_radius: T,
        pads: ThrustPads<T>,
        cavitation: C,
        fluid: Fluid<T>,
        boundary: Boundary<T>,
        centrifugal: bool,
    ) -> Result<Self, ParamError> {
        positive(inner_radius, "inner radius of the pads (m)")?;
        positive(outer_radius, "outer radius of the pads (m)")?;
        if !(outer_radius > inner_radius) {
            return Err(ParamError::OutOfRange(
                "outer radius of the pads (m, larger than the inner radius)",
            ));
        }
        let grid = Grid::new(
            (inner_radius + outer_radius) * T::HALF,
            outer_radius - inner_radius,
        )?;
        let film = Journal::build(
            grid,
            &pads,
            cavitation,
            fluid,
            boundary,
            &[],
            Some(crate::film::Polar {
                centrifugal,
                sector: pads.pitch(),
            }),
        )?;
        if film.fed_nodes() == 0 {
            return Err(ParamError::OutOfRange(
                "groove angular width (rad): narrower than a cell of the pad grid, it holds no node (refine the grid or widen the groove)",
            ));
        }
        Ok(Self {
            film,
            pads,
            inner_radius,
            outer_radius,
        })
    }

    /// The same face with its outer rim sealed: no oil leaves there (a pad ring closed at
    /// its outer diameter), and the rim's nodes balance their flow over the half cell inside
    /// the rim; the inner rim keeps the [`Boundary`]'s edge condition. Sealing moves the
    /// pressure reference to the grooves and the inner rim.
    pub fn with_sealed_outer_rim(mut self) -> Self {
        self.film.seal_outer_edge();
        self
    }

    /// The film of one pad (pad 0: its grid, cavitation model, fluid and boundary).
    pub fn film(&self) -> &Journal<T, C, NX, NY, true> {
        &self.film
    }

    /// Number of pads (of film states a solve takes).
    pub fn n_pads(&self) -> usize {
        self.pads.pads as usize
    }

    /// Radius of node row `j`, m.
    pub fn radius(&self, j: usize) -> T {
        self.film.grid.radius + self.film.grid.y(j)
    }

    /// Angle of the centre of cell `i` of pad `k`, rad (from +X towards +Y).
    pub fn angle(&self, k: usize, i: usize) -> T {
        self.turn(k) + (T::from_usize(i) + T::HALF) * self.pads.pitch() / T::from_usize(NX)
    }

    fn turn(&self, k: usize) -> T {
        T::from_usize(k) * self.pads.pitch()
    }

    fn check_pad(&self, k: usize) -> Result<(), SolveError> {
        if k < self.n_pads() {
            Ok(())
        } else {
            Err(SolveError::StateCount {
                expected: self.pads.pads as u16,
                given: k.saturating_add(1).min(u16::MAX as usize) as u16,
            })
        }
    }

    fn check(&self, n: usize) -> Result<(), SolveError> {
        if n == self.n_pads() {
            Ok(())
        } else {
            Err(SolveError::StateCount {
                expected: self.pads.pads as u16,
                given: n.min(u16::MAX as usize) as u16,
            })
        }
    }

    /// Solves the pads at `kin`, each warm-starting from its state in `states` (one per pad,
    /// pad `k` at `states[k]`; see [`Journal::solve`]). The diagnostics are the pads'
    /// together: the most iterations and the largest residual of any pad, the cavitated
    /// and draining nodes of all; the mass-balance error is the largest pad's.
    pub fn solve<S>(
        &self,
        states: &mut [FilmState<T, NX, NY>],
        ws: &mut Workspace<T, NX, NY, S>,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<ThrustOutput<T>, SolveError> {
        self.check(states.len())?;
        let mut total: Option<ThrustOutput<T>> = None;
        for (k, state) in states.iter_mut().enumerate() {
            // The workspace's factors are the previous pad's: a chord step on them rarely
            // contracts enough, and the refactorisation after it costs a second iteration
            // (measured: warm solves 2 iterations per pad instead of 1, 919 against 793 us
            // for the 8 pads at 30 x 12). A workspace per pad keeps each pad's own
            // factors: [`Thrust::solve_pad`].
            ws.forget_factors();
            let o = self.solve_pad(k, state, ws, kin, opts)?;
            total = Some(match total {
                None => o,
                Some(t) => t.plus(&o),
            });
        }
        self.total(total)
    }

    /// Solves pad `k` alone at `kin` (the runner in the bearing's frame), warm-starting
    /// from its `state` and, for chord steps, from the factors `ws` holds: give each pad a
    /// workspace of its own and they are that pad's own from its last solve (a pad's
    /// successive solves in a run-up are close, so its old factors contract). Its output
    /// in the bearing's frame; [`Thrust::sum`] adds the pads' in pad order to what
    /// [`Thrust::solve`] returns.
    ///
    /// Errors: [`SolveError::StateCount`] for a `k` beyond the pads, else as
    /// [`Journal::solve`].
    pub fn solve_pad<S>(
        &self,
        k: usize,
        state: &mut FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY, S>,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<ThrustOutput<T>, SolveError> {
        self.check_pad(k)?;
        let ((s, c), pk) = pad_frame(kin, self.turn(k));
        let out = self.film.solve(state, ws, &pk, opts)?;
        let mut o = ThrustOutput::of(&out, kin.omega);
        // M = R(θ_k) M'.
        let m = o.moment;
        o.moment = [c * m[0] - s * m[1], s * m[0] + c * m[1]];
        Ok(o)
    }

    /// The bearing's output from its pads' ([`Thrust::solve_pad`] of every pad, in pad
    /// order): forces, torques and flows added, extremes and diagnostics combined as
    /// [`Thrust::solve`] does. Errors: [`SolveError::StateCount`] unless there is one
    /// output per pad; [`SolveError::NonFinite`] if a sum overflows.
    pub fn sum(&self, pads: &[ThrustOutput<T>]) -> Result<ThrustOutput<T>, SolveError> {
        self.check(pads.len())?;
        let mut total: Option<ThrustOutput<T>> = None;
        for o in pads {
            total = Some(match total {
                None => *o,
                Some(t) => t.plus(o),
            });
        }
        self.total(total)
    }

    /// The summed output, checked: one at all, and finite.
    fn total(&self, total: Option<ThrustOutput<T>>) -> Result<ThrustOutput<T>, SolveError> {
        let total = total.ok_or(SolveError::StateCount {
            expected: self.pads.pads as u16,
            given: 0,
        })?;
        // Each pad's figures are finite (the film solve checks them); their sum can still
        // overflow (f32 dissipation at an absurd axial rate).
        let o = &total;
        let figures = [
            o.axial_force,
            o.moment[0],
            o.moment[1],
            o.friction_torque,
            o.power_loss,
            o.dissipation,
            o.groove_feed,
            o.groove_return,
            o.edge_inflow,
            o.edge_outflow,
            o.inverse_gap_area,
            o.inner_flow,
            o.outer_flow,
            o.supply_flow,
            o.storage_flow,
        ];
        if figures.iter().all(|v| v.is_finite()) {
            Ok(total)
        } else {
            Err(SolveError::NonFinite)
        }
    }

    /// Linearised coefficients at the converged states of the last solve with the same
    /// `kin` ([`Journal::coefficients`] of each pad, turned into the bearing's frame and
    /// summed).
    pub fn coefficients(
        &self,
        states: &[FilmState<T, NX, NY>],
        ws: &mut Workspace<T, NX, NY>,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<ThrustCoefficients<T>, SolveError> {
        self.check(states.len())?;
        let mut out = ThrustCoefficients {
            stiffness: [[T::ZERO; 3]; 3],
            damping: [[T::ZERO; 3]; 3],
        };
        for (k, state) in states.iter().enumerate() {
            out = out.plus(&self.pad_coefficients(k, state, ws, kin, opts)?);
        }
        Ok(out)
    }

    /// Pad `k`'s share of [`Thrust::coefficients`] at its converged `state` of the last
    /// solve with the same `kin`, in the bearing's frame (the pads' shares add up, in pad
    /// order, to the bearing's coefficients). Errors: [`SolveError::StateCount`] for a `k`
    /// beyond the pads, else as [`Journal::coefficients`].
    pub fn pad_coefficients(
        &self,
        k: usize,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<ThrustCoefficients<T>, SolveError> {
        self.check_pad(k)?;
        let mut out = ThrustCoefficients {
            stiffness: [[T::ZERO; 3]; 3],
            damping: [[T::ZERO; 3]; 3],
        };
        let ((s, c), pk) = pad_frame(kin, self.turn(k));
        let cf = self.film.coefficients(state, ws, &pk, opts)?;
        // K = T K' Tᵀ with T = diag(1, R(θ_k)): the pad's (z, β') to the bearing's.
        let t = [
            [T::ONE, T::ZERO, T::ZERO],
            [T::ZERO, c, -s],
            [T::ZERO, s, c],
        ];
        for (m, pad) in [
            (&mut out.stiffness, &cf.stiffness),
            (&mut out.damping, &cf.damping),
        ] {
            let mut local = [[T::ZERO; 3]; 3];
            for (a, &qa) in COLUMNS.iter().enumerate() {
                for (b, &qb) in COLUMNS.iter().enumerate() {
                    // (`get`: the columns are constants on the pad's 4 x 4, which the
                    // optimiser does not always see.)
                    if let Some(&v) = pad.get(qa).and_then(|row| row.get(qb)) {
                        local[a][b] = v;
                    }
                }
            }
            for a in 0..3 {
                for b in 0..3 {
                    let mut v = T::ZERO;
                    for p in 0..3 {
                        for q in 0..3 {
                            v += t[a][p] * local[p][q] * t[b][q];
                        }
                    }
                    m[a][b] = v;
                }
            }
        }
        Ok(out)
    }

    /// The axial stiffness and damping `(K_zz, C_zz)` alone (one sensitivity solve of two
    /// columns per pad), N/m and N·s/m.
    pub fn axial_coefficients(
        &self,
        states: &[FilmState<T, NX, NY>],
        ws: &mut Workspace<T, NX, NY>,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(T, T), SolveError> {
        self.check(states.len())?;
        let (mut k, mut c) = (T::ZERO, T::ZERO);
        for (n, state) in states.iter().enumerate() {
            let (_, pk) = pad_frame(kin, self.turn(n));
            let (kp, cp) = self.film.axial_pair(state, ws, &pk, opts)?;
            k += kp;
            c += cp;
        }
        Ok((k, c))
    }

    /// Marks the states' solutions as the accepted time step ([`Journal::accept`]: at the
    /// uniform film temperature; with a temperature field, [`Thrust::accept_in`]).
    pub fn accept(
        &self,
        states: &mut [FilmState<T, NX, NY>],
        kin: &ThrustKinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        self.check(states.len())?;
        for (k, state) in states.iter_mut().enumerate() {
            let (_, pk) = pad_frame(kin, self.turn(k));
            self.film.accept(state, &pk, transient)?;
        }
        Ok(())
    }

    /// [`Thrust::accept`] at the temperatures of the workspace the pads were solved in
    /// ([`Journal::accept_in`]: its temperature field, the same for every pad, if it holds
    /// one).
    pub fn accept_in<S>(
        &self,
        states: &mut [FilmState<T, NX, NY>],
        ws: &Workspace<T, NX, NY, S>,
        kin: &ThrustKinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        self.check(states.len())?;
        for (k, state) in states.iter_mut().enumerate() {
            let (_, pk) = pad_frame(kin, self.turn(k));
            self.film.accept_in(state, ws, &pk, transient)?;
        }
        Ok(())
    }

    /// The flows of pad `k`'s solved state face by face ([`Journal::fluxes_in`] in the pad's
    /// own frame: pad 0's grid with the runner's tilt turned by `−θ_k`), into `out`. What a
    /// 3-D energy equation convects; the node `(i, j)` of pad `k` is at the angle
    /// [`Thrust::angle`]`(k, i)` and radius [`Thrust::radius`]`(j)`.
    ///
    /// Errors: [`SolveError::StateCount`] for a `k` beyond the pads, else as
    /// [`Journal::fluxes_in`].
    pub fn pad_fluxes_in<S>(
        &self,
        k: usize,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY, S>,
        kin: &ThrustKinematics<T>,
        transient: &Transient<T>,
        out: &mut FilmFluxes<T, NX, NY>,
    ) -> Result<(), SolveError> {
        if k >= self.n_pads() {
            return Err(SolveError::StateCount {
                expected: self.pads.pads as u16,
                given: k.saturating_add(1).min(u16::MAX as usize) as u16,
            });
        }
        let (_, pk) = pad_frame(kin, self.turn(k));
        self.film.fluxes_in(state, ws, &pk, transient, out)
    }

    /// The storage's local error estimate over the step just solved
    /// ([`Journal::storage_error`]): the root mean square over all pads' flow nodes, with
    /// `earlier` the pads' contents one accepted step before the states' second slot and the
    /// step from it (`(contents, Δt)`, pad `k`'s at `contents[k]`; `None`: not that deep).
    /// The flow nodes are those of the workspace's last solve (the last pad's, as
    /// [`Thrust::solve`] leaves it): every pad's rows are alike but for the nodes a
    /// complementarity model (Swift-Stieber, JFO) puts on the cavitation pressure, which the
    /// estimate then counts as the last pad has them.
    pub fn storage_error<S>(
        &self,
        states: &[FilmState<T, NX, NY>],
        ws: &Workspace<T, NX, NY, S>,
        kin: &ThrustKinematics<T>,
        transient: &Transient<T>,
        earlier: Option<(&[Field<T, NX, NY>], T)>,
        tol: StorageTolerance<T>,
    ) -> Result<T, SolveError> {
        self.check(states.len())?;
        let mut sum = T::ZERO;
        for (k, state) in states.iter().enumerate() {
            let (_, pk) = pad_frame(kin, self.turn(k));
            let before = earlier.and_then(|(contents, dt)| {
                contents.get(k).map(|volume| EarlierContent { volume, dt })
            });
            let e = self
                .film
                .storage_error(state, ws, &pk, transient, before, tol)?;
            sum += e * e;
        }
        Ok((sum / T::from_usize(states.len())).sqrt())
    }

    /// Film pressure field of pad `k`'s solved state, Pa (absolute): `[i][j]` at the angle
    /// [`Thrust::angle`]`(k, i)` and radius [`Thrust::radius`]`(j)`.
    pub fn pressure_field(&self, state: &FilmState<T, NX, NY>) -> Field<T, NX, NY> {
        self.film.pressure_field(state)
    }

    /// Lubricant fraction field of a pad's solved state, dimensionless.
    pub fn fraction_field(&self, state: &FilmState<T, NX, NY>, temperature: T) -> Field<T, NX, NY> {
        self.film.fraction_field(state, temperature)
    }

    /// [`Thrust::fraction_field`] at the temperatures of the workspace `ws`
    /// ([`Journal::fraction_field_in`]).
    pub fn fraction_field_in<S>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY, S>,
        temperature: T,
    ) -> Field<T, NX, NY> {
        self.film.fraction_field_in(state, ws, temperature)
    }

    /// Axial equilibrium: the displacement `z` where the film carries the axial `load` (N,
    /// pressing the runner towards the pads; positive), by Newton with the film's axial
    /// stiffness, each step limited to half the minimum film (the film cannot close). Tilt,
    /// spin and temperature come from `kin`, rates are taken as zero. Returns the kinematics
    /// at equilibrium and the output there.
    pub fn equilibrium(
        &self,
        states: &mut [FilmState<T, NX, NY>],
        ws: &mut Workspace<T, NX, NY>,
        load: T,
        kin: &ThrustKinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(ThrustKinematics<T>, ThrustOutput<T>), SolveError> {
        if !(load.is_finite() && load > T::ZERO) {
            return Err(SolveError::NonFinite);
        }
        let mut k = *kin;
        k.axial_rate = T::ZERO;
        k.tilt_rate = [T::ZERO; 2];
        // The force is a smooth function of z: stop at a relative error well above the
        // film's own tolerance.
        let tol = opts.tolerance.sqrt() * T::from_f64(1e-2);
        // The force residual of the last iterate relative to the load (what `NotConverged`
        // reports).
        let mut last = f32::INFINITY;
        for _ in 0..EQUILIBRIUM_ITERATIONS {
            let out = self.solve(states, ws, &k, opts)?;
            let r = out.axial_force - load;
            last = (r.abs() / load).to_f32();
            if r.abs() <= tol * load {
                return Ok((k, out));
            }
            let (kzz, _) = self.axial_coefficients(states, ws, &k, opts)?;
            let limit = out.min_film * T::HALF;
            let step = if kzz > T::ZERO {
                (r / kzz).max(-limit).min(limit)
            } else if r > T::ZERO {
                // No stiffness (a film that carries nothing): open or close by the limit.
                limit
            } else {
                -limit
            };
            k.axial += step;
        }
        Err(SolveError::NotConverged {
            iterations: EQUILIBRIUM_ITERATIONS,
            residual: last,
        })
    }
}

/// Newton steps of [`Thrust::equilibrium`] at most.
const EQUILIBRIUM_ITERATIONS: u16 = 60;
