//! Building a [`Journal`]: parameter validation, the bore sampled on the grid (node and face
//! clearances, trigonometry, supply grooves), the channel map, and the pose-dependent gap
//! evaluated from that precomputed geometry.

use super::Boundary;
use super::{Channel, Edges, FilmState, Journal, MAX_CHANNELS};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::{ParamError, positive};
use crate::fluid::Fluid;
use crate::gap::{Gap, Pose, PoseRate};
use crate::grid::{Field, Grid};

/// A channel mapped onto the grid: node and `π r_b⁴/(8 L)` (m³, divided by η at the solve).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct ChannelNode<T> {
    pub(super) i: u16,
    pub(super) j: u16,
    pub(super) k: T,
}

/// Per-solve sampled geometry of a journal (independent of the pose).
#[derive(Clone, Copy, Debug)]
pub(super) struct Geometry<T, const NX: usize, const NY: usize> {
    pub(super) cos_c: [T; NX],
    pub(super) sin_c: [T; NX],
    pub(super) cos_f: [T; NX],
    pub(super) sin_f: [T; NX],
    /// Bore clearance at node (i, j).
    pub(super) c_node: Field<T, NX, NY>,
    /// Bore clearance at the x-face between cells i and i+1, axial index j.
    pub(super) c_face: Field<T, NX, NY>,
    /// A step of the bore (a groove's edge) between nodes i and i+1 at axial index j: the
    /// share of the face interval on node i's side in 256ths, 1..=255; 0 where the bore has
    /// no step there ([`face_step`]). (Bytes: the firmware keeps its film on the stack.)
    pub(super) step_x: [[u8; NY]; NX],
    /// The same between nodes j and j+1 at angle index i (the last row unused).
    pub(super) step_y: [[u8; NY]; NX],
    pub(super) fed: [[bool; NY]; NX],
    /// The edge of a supply groove (a `fed` region) between interior nodes i and i+1 at axial
    /// index j: the share of the face interval on node i's side with node i's status
    /// (inside or outside the groove) in 256ths, 1..=255; 0 where both nodes share a status
    /// ([`fed_edge`]). The fed region is held at the supply pressure up to this edge, not
    /// just at its nodes: the land's resistance starts there ([`Journal::prepare`]) and the
    /// force integrates the supply pressure over the groove's true footprint.
    pub(super) fed_x: [[u8; NY]; NX],
    /// The same between interior nodes j and j+1 at angle index i (faces to an edge node
    /// keep the node-based rule: an edge node carries its boundary condition).
    pub(super) fed_y: [[u8; NY]; NX],
    /// 0, or 1 + the index of the channel whose mouth is node (i, j).
    pub(super) channel: [[u8; NY]; NX],
    pub(super) y: [T; NY],
    pub(super) c_mean: T,
    /// The uniform clearance change applied since the bore was sampled, m
    /// ([`Journal::set_clearance_change`]).
    pub(super) dc: T,
    /// The polar form's centrifugal radial flux is on ([`Polar`]).
    pub(super) centrifugal: bool,
    /// The polar form's outer edge (`j = NY − 1`) is sealed: no flow crosses it, and its
    /// nodes are flux-balance rows of half a cell ([`Journal::seal_outer_edge`]).
    pub(super) sealed: bool,
    /// Cell angle Δθ, rad: `2π/NX` around a journal; a polar form's sector over `NX`.
    pub(super) dth: T,
}

/// The polar form of a film (`Journal<…, true>`): a thrust face on a collar, θ around the
/// axis, y radial from the mean radius R (`r = R + y`), the runner's axial position and tilt
/// as the pose: `h = C + z + r (β_X sin θ − β_Y cos θ)` with the internal pose
/// `(e_X, g_X, g_Y) = (z, β_X, β_Y)` ([`Journal::h_node`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Polar<T> {
    /// Include the centrifugal radial flux of the rotating runner.
    pub(crate) centrifugal: bool,
    /// The angle the grid spans, rad (`2π` for the whole face; one pad's pitch for a grid of
    /// one pad, periodic across its groove): cell `i` is centred at `(i + ½)·sector/NX`.
    pub(crate) sector: T,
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
        Self::build(grid, gap, cavitation, fluid, boundary, channels, None)
    }
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Builds a film of either form (`polar` given exactly when `P`): see
    /// [`Journal::with_channels`].
    pub(crate) fn build(
        grid: Grid<T, NX, NY>,
        gap: &impl Gap<T>,
        cavitation: C,
        fluid: Fluid<T>,
        boundary: Boundary<T>,
        channels: &[Channel<T>],
        polar: Option<Polar<T>>,
    ) -> Result<Self, ParamError> {
        if polar.is_some() != P {
            return Err(ParamError::OutOfRange(
                "film form (a polar film needs its sector, a journal none)",
            ));
        }
        positive(boundary.ambient_pressure, "ambient pressure (Pa, absolute)")?;
        positive(boundary.supply_pressure, "supply pressure (Pa, absolute)")?;
        positive(fluid.density, "fluid density (kg/m^3)")?;
        cavitation.validate()?;
        // The boundary rows hold the unknown at these pressures: they must be film pressures
        // of the model (for JFO at or above the cavitation pressure; always true otherwise).
        for (p, name) in [
            (
                boundary.ambient_pressure,
                "ambient pressure below the cavitation pressure (Pa, absolute)",
            ),
            (
                boundary.supply_pressure,
                "supply pressure below the cavitation pressure (Pa, absolute)",
            ),
        ] {
            if cavitation.film_pressure(p).0 != p {
                return Err(ParamError::OutOfRange(name));
            }
        }
        let dth = match polar {
            None => grid.dtheta(),
            Some(Polar { sector, .. }) => {
                if !(sector > T::ZERO && sector <= T::TAU * (T::ONE + T::EPSILON)) {
                    return Err(ParamError::OutOfRange(
                        "angular sector of the film grid (rad, 0 < sector <= 2 pi)",
                    ));
                }
                sector / T::from_usize(NX)
            }
        };
        let theta = |i: usize| (T::from_usize(i) + T::HALF) * dth;
        let mut g = Geometry {
            cos_c: [T::ZERO; NX],
            sin_c: [T::ZERO; NX],
            cos_f: [T::ZERO; NX],
            sin_f: [T::ZERO; NX],
            c_node: [[T::ZERO; NY]; NX],
            c_face: [[T::ZERO; NY]; NX],
            step_x: [[0; NY]; NX],
            step_y: [[0; NY]; NX],
            fed: [[false; NY]; NX],
            fed_x: [[0; NY]; NX],
            fed_y: [[0; NY]; NX],
            channel: [[0; NY]; NX],
            y: [T::ZERO; NY],
            c_mean: T::ZERO,
            dc: T::ZERO,
            centrifugal: false,
            sealed: false,
            dth,
        };
        for j in 0..NY {
            g.y[j] = grid.y(j);
        }
        if let Some(Polar { centrifugal, .. }) = polar {
            // An annulus from R − B/2 to R + B/2: the inner radius must be positive.
            if !(grid.width * T::HALF < grid.radius) {
                return Err(ParamError::OutOfRange(
                    "inner radius of the thrust face (m, positive: mean radius > width/2)",
                ));
            }
            g.centrifugal = centrifugal;
        }
        let mut sum = T::ZERO;
        for i in 0..NX {
            let th = theta(i);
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
        let dy = grid.dy();
        for i in 0..NX {
            let th = theta(i);
            let ie = super::east::<NX>(i);
            for j in 0..NY {
                let y = g.y[j];
                g.step_x[i][j] = face_step(
                    |t| gap.clearance(th + dth * t, y),
                    g.c_node[i][j],
                    g.c_node[ie][j],
                );
                if j + 1 < NY {
                    g.step_y[i][j] = face_step(
                        |t| gap.clearance(th, y + dy * t),
                        g.c_node[i][j],
                        g.c_node[i][j + 1],
                    );
                }
                let interior = j > 0 && j + 1 < NY;
                if interior && g.fed[i][j] != g.fed[ie][j] {
                    g.fed_x[i][j] = fed_edge(|t| gap.fed(th + dth * t, y), g.fed[i][j]);
                }
                if interior && j + 2 < NY && g.fed[i][j] != g.fed[i][j + 1] {
                    g.fed_y[i][j] = fed_edge(|t| gap.fed(th, y + dy * t), g.fed[i][j]);
                }
            }
        }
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

    /// Radius of node row `j`, m: `R + y_j` in the polar form, the film radius R for a
    /// journal.
    #[inline]
    pub(super) fn radius_at(&self, j: usize) -> T {
        if P {
            self.grid.radius + self.geometry.y[j % NY]
        } else {
            self.grid.radius
        }
    }

    /// The metric of node row `j` in the polar form, relative to the mean radius R:
    /// `(R/r_j, r_{j+½}/R, r_j/R)`, the factors of the circumferential conductance, of the
    /// radial conductance of the face to row `j + 1`, and of the surface speed and the
    /// volume. `(1, 1, 1)` for a journal (products with them are exact).
    #[inline]
    pub(super) fn metric(&self, j: usize) -> (T, T, T) {
        if P {
            let r0 = self.grid.radius;
            let r = self.radius_at(j);
            let rf = r + self.grid.dy() * T::HALF;
            (r0 / r, rf / r0, r / r0)
        } else {
            (T::ONE, T::ONE, T::ONE)
        }
    }

    /// Seals the outer edge of a polar film (a thrust face's sealed outer rim): no oil
    /// crosses it; its nodes become flux-balance rows of the half cell inside the rim, their
    /// outward face closed (no Poiseuille, no centrifugal flux). No effect on a journal.
    pub(crate) fn seal_outer_edge(&mut self) {
        self.geometry.sealed = P;
    }

    /// Whether row `j` is a sealed outer edge's (a flux-balance row of half a cell).
    #[inline]
    pub(super) fn sealed_row(&self, j: usize) -> bool {
        P && self.geometry.sealed && j + 1 == NY
    }

    /// The share of a cell's circumferential faces and Couette flux that row `j`'s volume
    /// spans: ½ on a sealed outer edge, 1 elsewhere.
    #[inline]
    pub(super) fn rim_share(&self, j: usize) -> T {
        if self.sealed_row(j) { T::HALF } else { T::ONE }
    }

    /// Number of interior nodes held at the supply pressure (in supply grooves).
    pub fn fed_nodes(&self) -> usize {
        self.geometry.fed.iter().flatten().filter(|&&f| f).count()
    }

    /// Number of connecting channels.
    pub fn n_channels(&self) -> usize {
        self.n_channels as usize
    }

    /// Inflow of channel node `ch` (1-based) at pressure `pc`, m³/s, with the channels'
    /// conductances `π r_b⁴/(8 η L)` of the solve (`ws.ch_g`, [`Journal::prepare`]).
    #[inline]
    pub(super) fn channel_inflow(&self, ws: &super::Solver<T, NX, NY>, ch: u8, pc: T) -> T {
        let k = ws.ch_g[(ch as usize + MAX_CHANNELS - 1) % MAX_CHANNELS];
        k * (self.boundary.supply_pressure - pc)
    }

    /// Mean bore clearance of the centred journal, m.
    pub fn mean_clearance(&self) -> T {
        self.geometry.c_mean
    }

    /// The uniform clearance change in force, m ([`Journal::set_clearance_change`]).
    pub fn clearance_change(&self) -> T {
        self.geometry.dc
    }

    /// Changes the bore's clearance uniformly by `change` (m; positive opens the gap) from
    /// the clearance it was built with: a thermal clearance change, which is uniform round
    /// the circumference (S 32; a thrust face: its gap at every point). Grooves keep their
    /// depth below the land. Errors (the film unchanged): a non-finite change, or one that
    /// closes the bore anywhere or makes the mean clearance reach the radius. The film
    /// states' histories hold lubricant contents of the old gap: carry them across with
    /// [`Journal::carry_history`].
    pub fn set_clearance_change(&mut self, change: T) -> Result<(), ParamError> {
        crate::error::finite(change, "clearance change (m)")?;
        let g = &mut self.geometry;
        let delta = change - g.dc;
        let smallest = g
            .c_node
            .iter()
            .flatten()
            .chain(g.c_face.iter().flatten())
            .fold(T::from_f64(f64::MAX), |m, &c| m.min(c));
        if !(smallest + delta > T::ZERO) {
            return Err(ParamError::OutOfRange(
                "clearance change closes the bore (m)",
            ));
        }
        if g.c_mean + delta >= self.grid.radius {
            return Err(ParamError::OutOfRange(
                "clearance must be smaller than the radius (m)",
            ));
        }
        for c in g.c_node.iter_mut().flatten() {
            *c += delta;
        }
        for c in g.c_face.iter_mut().flatten() {
            *c += delta;
        }
        g.c_mean += delta;
        g.dc = change;
        Ok(())
    }

    /// Carries a film state's lubricant history across a clearance change from `old_change`
    /// (m, what [`Journal::clearance_change`] was when the history was stored) to the
    /// current one: each node keeps its lubricant fraction `F = V/h` at the pose of the last
    /// accepted step, so its content becomes `V h_new/h_old` (the earlier content, or the
    /// content's rate, scaled by the same factor: exact for the rate of a fraction that
    /// holds still, first order in the motion otherwise). A film heated at fixed content
    /// would instead see its gap widen over an empty step and draw gas in; with the fraction
    /// kept, the outgassing that the heating causes shows through the history term (the
    /// two-phase fraction of the new temperature against the carried one).
    pub fn carry_history(&self, state: &mut FilmState<T, NX, NY>, old_change: T) {
        if state.history_depth() == 0 {
            return;
        }
        let pose = state.pose_prev;
        self.carry_content(&mut state.volume_prev, &pose, old_change);
        if state.history_depth() >= 2 {
            self.carry_content(&mut state.volume_prev2, &pose, old_change);
        }
    }

    /// Carries one field of lubricant contents (m; or their rates) stored at the journal
    /// pose `pose` across a clearance change from `old_change` to the current one, each node's
    /// lubricant fraction kept ([`Journal::carry_history`]): for a caller that keeps contents
    /// of its own (an error estimate's older content).
    pub fn carry_content(&self, content: &mut Field<T, NX, NY>, pose: &Pose<T>, old_change: T) {
        let delta = self.geometry.dc - old_change;
        if delta == T::ZERO || !delta.is_finite() {
            return;
        }
        for (i, row) in content.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let h_new = self.h_node(pose, i % NX, j % NY);
                let h_old = h_new - delta;
                if h_old > T::ZERO && h_new > T::ZERO {
                    *v *= h_new / h_old;
                }
            }
        }
    }

    /// Gap h at node (i, j) for `pose`, m.
    #[inline]
    pub(super) fn h_node(&self, pose: &Pose<T>, i: usize, j: usize) -> T {
        // (The clamps are no-ops for the nodes of the grid that every caller passes; they
        // keep the indices provably in range where this is not inlined.)
        let (i, j) = (i % NX, j.min(NY - 1));
        let g = &self.geometry;
        if P {
            let r = self.radius_at(j);
            return g.c_node[i][j] + pose_gap_polar(pose, r, g.sin_c[i], g.cos_c[i]);
        }
        let y = g.y[j];
        g.c_node[i][j] - (pose.ex + pose.gx * y) * g.cos_c[i] - (pose.ey + pose.gy * y) * g.sin_c[i]
    }

    /// Gap h at the x-face east of cell i, m.
    #[inline]
    pub(super) fn h_face(&self, pose: &Pose<T>, i: usize, j: usize) -> T {
        // (The clamps are no-ops for the faces of the grid that every caller passes; they
        // keep the indices provably in range where this is not inlined.)
        let (i, j) = (i % NX, j.min(NY - 1));
        let g = &self.geometry;
        if P {
            let r = self.radius_at(j);
            return g.c_face[i][j] + pose_gap_polar(pose, r, g.sin_f[i], g.cos_f[i]);
        }
        let y = g.y[j];
        g.c_face[i][j] - (pose.ex + pose.gx * y) * g.cos_f[i] - (pose.ey + pose.gy * y) * g.sin_f[i]
    }

    /// dh/dt at node (i, j), m/s.
    #[inline]
    pub(super) fn hdot_node(&self, rate: &PoseRate<T>, i: usize, j: usize) -> T {
        // (The clamps are no-ops for the nodes of the grid that every caller passes; they
        // keep the indices provably in range where this is not inlined.)
        let (i, j) = (i % NX, j.min(NY - 1));
        let g = &self.geometry;
        if P {
            let r = self.radius_at(j);
            return rate.vx + r * (rate.wx * g.sin_c[i] - rate.wy * g.cos_c[i]);
        }
        let y = g.y[j];
        -(rate.vx + rate.wx * y) * g.cos_c[i] - (rate.vy + rate.wy * y) * g.sin_c[i]
    }

    /// `∂h/∂q` of the pose coordinate `q` (0..4: e_X, e_Y, g_X, g_Y; for the polar form
    /// z, unused, β_X, β_Y; 4..8 their rates, the same shapes) at the grid's `y` (axial; polar:
    /// radial from the mean radius) and angle `(sin, cos)`.
    #[inline]
    pub(super) fn gap_shape(&self, q: usize, y: T, sin: T, cos: T) -> T {
        if P {
            let r = self.grid.radius + y;
            match q % 4 {
                0 => T::ONE,
                1 => T::ZERO,
                2 => r * sin,
                _ => -(r * cos),
            }
        } else {
            let t = if q.is_multiple_of(2) { cos } else { sin };
            let w = if q % 4 >= 2 { y } else { T::ONE };
            -(w * t)
        }
    }
}

/// The pose's part of a thrust face's gap, `z + r (β_X sin θ − β_Y cos θ)` with the
/// internal pose `(e_X, g_X, g_Y) = (z, β_X, β_Y)` ([`Geometry::polar`]), m.
#[inline]
pub(super) fn pose_gap_polar<T: Real>(pose: &Pose<T>, r: T, sin: T, cos: T) -> T {
    pose.ex + r * (pose.gx * sin - pose.gy * cos)
}

/// A bore clearance change between two neighbouring nodes larger than this fraction of the
/// smaller clearance can be a step (a groove's edge) rather than the smooth variation of a
/// lobed bore.
const STEP_MIN_JUMP: f64 = 0.1;
/// ... and it is a step when the clearance halfway between the nodes equals one end's to
/// this fraction of the jump (a smooth profile passes near the mean there).
const STEP_MIDPOINT_TOL: f64 = 0.01;
/// Resolution of a step's position: 256ths of a cell (`u8` shares, 8 bisections).
const STEP_BISECTIONS: usize = 8;

/// Where a supply groove's edge crosses the interval between two nodes of different status
/// (`fed(t)`, `t` from 0 at the first node to 1 at the second; `first` the first node's
/// status): the share of the interval with the first node's status in 256ths, kept in
/// 1..=255 (bisection, as [`face_step`]).
fn fed_edge<T: Real>(fed: impl Fn(T) -> bool, first: bool) -> u8 {
    let (mut lo, mut hi) = (0u16, 256u16);
    for _ in 0..STEP_BISECTIONS {
        let m = (lo + hi) / 2;
        if fed(step_share(m as u8)) == first {
            lo = m;
        } else {
            hi = m;
        }
    }
    // A fed region that does not reach 1/256 of the interval beyond its node (a supply
    // hole at a node) keeps the node-based rule: 0, no edge.
    if (first && lo == 0) || (!first && lo >= 255) {
        return 0;
    }
    lo.clamp(1, 255) as u8
}

/// The share of a face interval on its first node's side, from its 256ths ([`face_step`]).
#[inline]
pub(super) fn step_share<T: Real>(k: u8) -> T {
    T::from_usize(usize::from(k)) * T::from_f64(1.0 / 256.0)
}

/// Terms of [`rotated`]'s series at most: enough for `|φ| ≤ π/3` (half a cell at `NX = 3`)
/// in f64, whose tenth term is below its rounding there.
const ROTATION_TERMS: usize = 12;

/// `(sin, cos)` of `θ + φ` from `(sin θ, cos θ)`, for `|φ|` up to half a cell: the angle
/// addition theorem with `sin φ` and `cos φ` from their Taylor series, summed until a term no
/// longer changes them (3 to 4 terms at 32 cells in f32). The supply grooves' edges, whose
/// places on an x-face are pose-independent but not stored, take it off the face's middle
/// ([`Geometry::sin_f`]): on the Cortex-M4F libm's `sincosf` computes in f64, in software,
/// 2,400 instructions a call, and a film solve with three axial grooves at 32 × 8 made 36.
#[inline]
pub(super) fn rotated<T: Real>((sin0, cos0): (T, T), phi: T) -> (T, T) {
    let x2 = phi * phi;
    let (mut sin, mut cos) = (phi, T::ONE);
    let (mut ts, mut tc) = (phi, T::ONE);
    // The (2k − 1)th and 2kth factorial's last factors.
    let mut n = T::ONE;
    for _ in 0..ROTATION_TERMS {
        tc = -tc * x2 / (n * (n + T::ONE));
        ts = -ts * x2 / ((n + T::ONE) * (n + T::TWO));
        let (s1, c1) = (sin + ts, cos + tc);
        if s1 == sin && c1 == cos {
            break;
        }
        (sin, cos) = (s1, c1);
        n += T::TWO;
    }
    (sin0 * cos + cos0 * sin, cos0 * cos - sin0 * sin)
}

/// Where a piecewise-constant bore steps between two nodes: `c(t)` is the bore clearance at
/// the fraction `t` in [0, 1] of the way from the first node (clearance `ca`) to the second
/// (`cb`). Returns the share of the interval at `ca` in 256ths, 1..=255, or 0 when the bore
/// does not step there (equal ends, or a smooth change). The face's conductance then
/// integrates `1/h³` over the two parts (see [`Journal::prepare`]), exact for a gap that is
/// constant on each side of the step: a groove's footprint on the faces is right to 1/256 of
/// a cell.
fn face_step<T: Real>(c: impl Fn(T) -> T, ca: T, cb: T) -> u8 {
    let jump = (ca - cb).abs();
    if !(jump > T::from_f64(STEP_MIN_JUMP) * ca.min(cb)) {
        return 0;
    }
    let tol = T::from_f64(STEP_MIDPOINT_TOL) * jump;
    let mid = c(T::HALF);
    if !((mid - ca).abs() <= tol || (mid - cb).abs() <= tol) {
        return 0;
    }
    // The step lies in [lo, hi] 256ths: c(lo) on a's side, c(hi) on b's.
    let (mut lo, mut hi) = (0u16, 256u16);
    for _ in 0..STEP_BISECTIONS {
        let m = (lo + hi) / 2;
        let cm = c(step_share(m as u8));
        if (cm - ca).abs() <= (cm - cb).abs() {
            lo = m;
        } else {
            hi = m;
        }
    }
    // After 8 halvings hi = lo + 1: the share lo/256 is within 1/256 of the step (kept inside
    // (0, 1): a step at a node is a step of the next face).
    lo.clamp(1, 255) as u8
}
