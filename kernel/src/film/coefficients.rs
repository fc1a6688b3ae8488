//! Linearised coefficients: one factorisation of the Newton Jacobian at the converged state,
//! the analytic residual derivatives `−∂R/∂q` as right-hand sides, one multi-right-hand-side
//! solve, and the force response of the pressure sensitivities.

use super::assembly::{
    FaceViscosity, FedSegment, stepped_couette_slopes, stepped_couette_slopes_w,
    stepped_cube_slopes, stepped_cube_slopes_w,
};
use super::build::step_share;
use super::dynamic::DynamicScratch;
use super::{
    Coefficients, FilmState, Journal, Kinematics, Row, SolveOptions, Solver, Transient, Workspace,
    east, west,
};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::SolveError;
use crate::grid::Field;

/// Right-hand sides, then solutions, of one sensitivity solve of `K` columns, interleaved
/// (`[i][j][k]`: node (i, j), column k): each factor is read once for all columns.
pub(super) type Columns<T, const NX: usize, const NY: usize, const K: usize> = [[[T; K]; NY]; NX];

/// Scratch memory of the linearised coefficients, the default scratch of a [`Workspace`]:
/// the right-hand sides of the sensitivity solves ([`Journal::coefficients`],
/// [`Journal::coefficients_translational`], [`Journal::equilibrium`]) and the vectors of the
/// complex GMRES solve of [`Journal::dynamic_coefficients`], including its Krylov basis.
/// [`CoefficientScratch::FIELDS`] pressure fields of `NX·NY` values, none of them read before
/// a call writes it (a call leaves nothing here that the next one depends on).
pub struct CoefficientScratch<T, const NX: usize, const NY: usize> {
    /// The 8 columns of [`Journal::coefficients`].
    all: Columns<T, NX, NY, 8>,
    /// The 4 of [`Journal::coefficients_translational`].
    translational: Columns<T, NX, NY, 4>,
    /// The 2 of [`Journal::equilibrium`] (`e_X`, `e_Y`) and of each coordinate of
    /// [`Journal::dynamic_coefficients`] (`q`, `q̇`).
    pub(super) pair: Columns<T, NX, NY, 2>,
    pub(super) dynamic: DynamicScratch<T, NX, NY>,
}

impl<T: Real, const NX: usize, const NY: usize> CoefficientScratch<T, NX, NY> {
    /// Size in pressure fields (`NX·NY` values of `T` each).
    pub const FIELDS: usize = 8 + 4 + 2 + DynamicScratch::<T, NX, NY>::FIELDS;

    /// Zeroed scratch (`const`: it can sit in a `static`).
    pub const fn new() -> Self {
        Self {
            all: [[[T::ZERO; 8]; NY]; NX],
            translational: [[[T::ZERO; 4]; NY]; NX],
            pair: [[[T::ZERO; 2]; NY]; NX],
            dynamic: DynamicScratch::new(),
        }
    }
}

impl<T: Real, const NX: usize, const NY: usize> Default for CoefficientScratch<T, NX, NY> {
    fn default() -> Self {
        Self::new()
    }
}

/// The scratch of [`Journal::coefficients_translational_in`] alone: its 4 right-hand sides
/// (4 pressure fields, against the 51 of a [`CoefficientScratch`]), for firmware that
/// linearises a translating journal and nothing else (condition monitoring's stability
/// margin). A [`TranslationalWorkspace`] serves [`Journal::solve`] and that call.
pub struct TranslationalScratch<T, const NX: usize, const NY: usize> {
    translational: Columns<T, NX, NY, 4>,
}

impl<T: Real, const NX: usize, const NY: usize> TranslationalScratch<T, NX, NY> {
    /// Size in pressure fields (`NX·NY` values of `T` each).
    pub const FIELDS: usize = 4;

    /// Zeroed scratch (`const`: it can sit in a `static`).
    pub const fn new() -> Self {
        Self {
            translational: [[[T::ZERO; 4]; NY]; NX],
        }
    }
}

impl<T: Real, const NX: usize, const NY: usize> Default for TranslationalScratch<T, NX, NY> {
    fn default() -> Self {
        Self::new()
    }
}

/// A workspace for [`Journal::solve`] and [`Journal::coefficients_translational_in`]: the
/// Newton memory and a [`TranslationalScratch`].
pub type TranslationalWorkspace<T, const NX: usize, const NY: usize> =
    Workspace<T, NX, NY, TranslationalScratch<T, NX, NY>>;

impl<T: Real, const NX: usize, const NY: usize>
    Workspace<T, NX, NY, TranslationalScratch<T, NX, NY>>
{
    const ZERO: Self = Self {
        solver: Solver::new(),
        scratch: TranslationalScratch::new(),
    };

    /// Zeroed workspace for [`Journal::solve`] and
    /// [`Journal::coefficients_translational_in`] (a [`TranslationalWorkspace`]), `const`
    /// as [`Workspace::new`].
    #[inline(always)]
    pub const fn translational() -> Self {
        Self::ZERO
    }
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// [`Journal::coefficients_translational`] with the slim [`TranslationalWorkspace`]: the
    /// same columns, bitwise the same values.
    pub fn coefficients_translational_in(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut TranslationalWorkspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<Coefficients<T>, SolveError> {
        let Workspace { solver, scratch } = ws;
        let columns = [0, 1, 4, 5];
        self.coefficients_of(
            state,
            solver,
            &mut scratch.translational,
            kin,
            opts,
            columns,
        )
    }

    /// Linearised coefficients at the converged state of the last [`Journal::solve`] with the
    /// same `kin` (sensitivity solves with the Newton Jacobian; row kinds frozen): the
    /// fixed-boundary derivative of the discrete film. How it compares with the derivative of
    /// the re-solved force when the cavitation boundary moves: see [`Coefficients`].
    pub fn coefficients(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<Coefficients<T>, SolveError> {
        let Workspace { solver, scratch } = ws;
        let columns = [0, 1, 2, 3, 4, 5, 6, 7];
        self.coefficients_of(state, solver, &mut scratch.all, kin, opts, columns)
    }

    /// As [`Journal::coefficients`] for a journal that translates only (a parallel gap, or a
    /// rotor model without the bearing's tilt): the columns of the displacement `e_X, e_Y`
    /// and velocity `v_X, v_Y`, all four rows (forces and moments). The tilt columns are
    /// returned as zero. Half the sensitivity solves. The same fixed-boundary derivative as
    /// [`Journal::coefficients`] (see [`Coefficients`]).
    pub fn coefficients_translational(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<Coefficients<T>, SolveError> {
        let Workspace { solver, scratch } = ws;
        let columns = [0, 1, 4, 5];
        self.coefficients_of(
            state,
            solver,
            &mut scratch.translational,
            kin,
            opts,
            columns,
        )
    }

    /// `(K, C)` of the first pose coordinate on the first generalised force alone (the
    /// columns `e_X` and `v_X`; a thrust face's `z`, [`crate::thrust`]): one sensitivity
    /// solve of two columns.
    pub(crate) fn axial_pair(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Workspace<T, NX, NY>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
    ) -> Result<(T, T), SolveError> {
        let Workspace { solver, scratch } = ws;
        let c = self.coefficients_of(state, solver, &mut scratch.pair, kin, opts, [0, 4])?;
        Ok((c.stiffness[0][0], c.damping[0][0]))
    }

    /// The coefficient columns `columns` (indices as [`Journal::residual_derivatives`]):
    /// one factorisation, the analytic right-hand sides and one multi-right-hand-side solve.
    /// The right-hand sides `rhs` are the workspace's scratch for `K` columns.
    fn coefficients_of<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Solver<T, NX, NY>,
        rhs: &mut Columns<T, NX, NY, K>,
        kin: &Kinematics<T>,
        opts: &SolveOptions<T>,
        columns: [usize; K],
    ) -> Result<Coefficients<T>, SolveError> {
        let mut k = [[T::ZERO; 4]; 4];
        let mut c = [[T::ZERO; 4]; 4];
        self.factor_at(state, ws, kin, opts)?;
        let d = self.sensitivities(state, ws, rhs, kin, &opts.transient, &columns)?;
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
    pub(super) fn factor_at(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Solver<T, NX, NY>,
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
    /// all columns in one solve in `rhs`. Leaves `ws` as it is.
    pub(super) fn sensitivities<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Solver<T, NX, NY>,
        rhs: &mut Columns<T, NX, NY, K>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        columns: &[usize; K],
    ) -> Result<[[T; 4]; K], SolveError> {
        self.residual_derivatives(state, ws, kin, transient, columns, rhs)?;
        ws.sys.solve_many(rhs);
        let d = self.force_responses(state, rhs);
        // The film's derivatives can overflow the scalar where its results did not (a
        // stiffness scales with 1/h⁴): no call returns a non-finite coefficient.
        if d.iter().flatten().all(|v| v.is_finite()) {
            Ok(d)
        } else {
            Err(SolveError::NonFinite)
        }
    }

    /// `−∂R/∂q` of the flow rows for each coordinate of `columns` into `out[i][j][k]`
    /// (index 0..4: e_X, e_Y, g_X, g_Y; 4..8 their rates v_X, v_Y, w_X, w_Y), at the state's
    /// pressure with the fractions and row kinds in `ws` (as left by `factor_at`).
    ///
    /// Analytic: the gap is linear in the pose and its rate,
    /// `h = c − (e_X + g_X y) cos θ − (e_Y + g_Y y) sin θ` and `ḣ` the same in the rates, so
    /// with `s = ∂h/∂q` (or `∂ḣ/∂q̇`) the face coefficients change by
    /// `∂(k h³) = 3 k h² s` (Poiseuille), `∂(u h Δy) = u Δy s` (Couette) and the storage
    /// `ΔA (w h F − b₁ V₋₁ − b₂ V₋₂)` (history; without one `V₋₁ = h − ḣΔt`) or
    /// `ΔA F ḣ` (quasi-static) by its linear terms. With a stored history the storage does
    /// not depend on the rates: the squeeze acts through the content's change, `w F s`. (Central differences of the residual cost two coefficient passes per column
    /// and carry a truncation error of ~1e-10.)
    ///
    /// With a temperature field in `ws` each face's constant carries the factor of its
    /// viscosity, and a stepped face the weights of its parts, as the face coefficients of
    /// [`Journal::prepare`] do (the viscosities do not depend on the pose): the exact
    /// derivative of the same discrete residual.
    pub(super) fn residual_derivatives<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        columns: &[usize; K],
        out: &mut Columns<T, NX, NY, K>,
    ) -> Result<(), SolveError> {
        // One loop for each: no test per node without a field.
        if ws.field {
            self.residual_derivatives_at::<true, K>(state, ws, kin, transient, columns, out)
        } else {
            self.residual_derivatives_at::<false, K>(state, ws, kin, transient, columns, out)
        }
    }

    /// [`Journal::residual_derivatives`] with the faces' viscosity factors of the
    /// workspace's temperature field (`FIELD`) or without them.
    fn residual_derivatives_at<const FIELD: bool, const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        columns: &[usize; K],
        out: &mut Columns<T, NX, NY, K>,
    ) -> Result<(), SolveError> {
        let fc = self.face_constants(ws, kin, transient, state)?;
        let (vol, storage) = (fc.vol, fc.storage);
        let g = &self.geometry;
        let three = T::from_f64(3.0);
        let centrifugal = ws.centrifugal;
        // Storage slopes per unit area (`∂s/∂h`, `∂s/∂ḣ`): quasi-static `(0, F)`; history
        // `(w F, 0)`, or without a stored one (`V₋₁ = h − ḣΔt`) `(w F − b₁, b₁ Δt)`.
        // Split: `((F − F₋₁)/Δt, F₋₁)`.
        let storage_slopes = |f: T, i: usize, j: usize| -> (T, T) {
            if storage.split {
                let fp = self.fraction_prev_at(state, i, j);
                ((f - fp) * storage.w, fp)
            } else if !storage.history() {
                (T::ZERO, f)
            } else if state.history_depth() > 0 {
                (storage.w * f, T::ZERO)
            } else {
                (storage.w * f - storage.b1, storage.b1 * storage.dt)
            }
        };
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
                // The row's metric (polar form; ones for a journal).
                let (mx, my, mu) = self.metric(j);
                let rim = self.rim_share(j);
                let kx = fc.kx * mx * rim;
                // (A sealed outer edge's row has no north face.)
                let ky_n = if j + 1 < NY { fc.ky * my } else { T::ZERO };
                let ky_s = fc.ky * self.metric(js).1;
                let kx3 = three * kx;
                let u_dy = fc.u_half * mu * rim * fc.dy;
                // Poiseuille pressure differences: film pressures of the unknowns.
                let pf = |u: T| self.cavitation.film_pressure(u).0;
                let pc = pf(p[i][j]);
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
                // ∂R = a_e s_e + a_w s_w + b_c s_c + b_n s_n + b_s s_s (pose columns) with
                // s at the east/west faces and the node and its north/south neighbours.
                // Faces across a step of the bore ([`stepped_cube_w`], [`stepped_couette_w`]): the
                // slopes split onto the gaps of the two nodes, `(to this node, to the other)`.
                let share = |k: u8| if k > 0 { step_share(k) } else { T::ZERO };
                let (sx_e, sx_w) = (share(g.step_x[i][j]), share(g.step_x[iw][j]));
                let (sy_n, sy_s) = (share(g.step_y[i][j]), share(g.step_y[i][js]));
                // The faces' viscosities (a temperature field): the factor of a face's
                // constant and the weights of a stepped face's parts ([`Journal::prepare`]);
                // without a field the constants as they are and the weights `s`, `1 − s`.
                let face = |v: FaceViscosity<T>, s: T| match v {
                    FaceViscosity::Scaled(r) => (r, (s, T::ONE - s)),
                    FaceViscosity::Stepped(wa, wb) => (T::ONE, (wa, wb)),
                };
                let uniform = |s: T| (T::ONE, (s, T::ONE - s));
                let ((r_e, w_e), (r_w, w_w), (r_n, w_n), (r_s, w_s)) = if FIELD {
                    (
                        face(self.x_face_viscosity(ws, i, j), sx_e),
                        face(self.x_face_viscosity(ws, iw, j), sx_w),
                        face(self.y_face_viscosity(ws, i, j), sy_n),
                        face(self.y_face_viscosity(ws, i, js), sy_s),
                    )
                } else {
                    (uniform(sx_e), uniform(sx_w), uniform(sy_n), uniform(sy_s))
                };
                let scaled = |k: T, r: T| if FIELD { k * r } else { k };
                let (kx_e, kx_w) = (scaled(kx, r_e), scaled(kx, r_w));
                let (ky_n, ky_s) = (scaled(ky_n, r_n), scaled(ky_s, r_s));
                let (kx3_e, kx3_w) = if FIELD {
                    (three * kx_e, three * kx_w)
                } else {
                    (kx3, kx3)
                };
                let (pe, pw) = (pc - pf(p[ie][j]), pc - pf(p[iw][j]));
                let (mut xe, mut xw) = ((T::ZERO, T::ZERO), (T::ZERO, T::ZERO));
                // Faces to a supply groove (a flow row is land; its neighbour across the
                // face is fed): `k h³/land` and `u h Δy` at this node's gap alone.
                // The gap of such a face is the land part's ([`FedSegment`]): its slope
                // `∂R/∂h` goes with the trigonometric and axial weights of that part.
                let mut fed = [(T::ZERO, T::ZERO, T::ZERO, T::ZERO); 4];
                let mut n_fed = 0;
                let mut push = |seg: FedSegment<T>, k: T, dp: T, couette: T| {
                    let h = seg.gap(pose);
                    fed[n_fed % 4] = (
                        k * three * h.sq() / seg.land * dp + couette,
                        seg.cos,
                        seg.sin,
                        seg.y,
                    );
                    n_fed += 1;
                };
                let (fed_e, fed_w) = (g.fed_x[i][j], g.fed_x[iw][j]);
                if fed_e > 0 {
                    push(self.fed_segment_x(i, j, fed_e), kx_e, pe, u_dy * fe);
                }
                if fed_w > 0 {
                    push(self.fed_segment_x(iw, j, fed_w), kx_w, pw, -u_dy * fw);
                }
                let (kf_n, kf_s) = (g.fed_y[i][j], g.fed_y[i][js]);
                // The centrifugal flux `g_y λ F` of the radial faces drives like a pressure
                // difference `λ F` on the same conductance: out of the north face, in
                // through the south.
                let (cf_n, cf_s) = if P && centrifugal {
                    (ws.lam[j] * f, -(ws.lam[js] * ws.f[i][js]))
                } else {
                    (T::ZERO, T::ZERO)
                };
                if kf_n > 0 {
                    push(
                        self.fed_segment_y(i, j, kf_n),
                        ky_n,
                        pc - pf(p[i][jn]) + cf_n,
                        T::ZERO,
                    );
                }
                if kf_s > 0 {
                    push(
                        self.fed_segment_y(i, js, kf_s),
                        ky_s,
                        pc - pf(p[i][js]) + cf_s,
                        T::ZERO,
                    );
                }
                let fed = &fed[..n_fed.min(4)];
                // Stepped faces' slopes, with weighted parts under a field.
                let cube_slopes = |ha: T, hb: T, s: T, w: (T, T)| {
                    if FIELD {
                        stepped_cube_slopes_w(ha, hb, w.0, w.1)
                    } else {
                        stepped_cube_slopes(ha, hb, s)
                    }
                };
                let couette_slopes = |ha: T, hb: T, s: T, w: (T, T)| {
                    if FIELD {
                        stepped_couette_slopes_w(ha, hb, w.0, w.1)
                    } else {
                        stepped_couette_slopes(ha, hb, s)
                    }
                };
                let a_e = if fed_e > 0 {
                    T::ZERO
                } else if sx_e > T::ZERO {
                    let he = self.h_node(pose, ie, j);
                    let (dc, de) = cube_slopes(hc, he, sx_e, w_e);
                    let (uc, ue) = couette_slopes(hc, he, sx_e, w_e);
                    let uf = u_dy * fe;
                    xe = (kx * dc * pe + uf * uc, kx * de * pe + uf * ue);
                    T::ZERO
                } else {
                    kx3_e * hf_e.sq() * pe + u_dy * fe
                };
                let a_w = if fed_w > 0 {
                    T::ZERO
                } else if sx_w > T::ZERO {
                    let hw = self.h_node(pose, iw, j);
                    let (dw, dc) = cube_slopes(hw, hc, sx_w, w_w);
                    let (uw, uc) = couette_slopes(hw, hc, sx_w, w_w);
                    let uf = u_dy * fw;
                    xw = (kx * dc * pw - uf * uc, kx * dw * pw - uf * uw);
                    T::ZERO
                } else {
                    kx3_w * hf_w.sq() * pw - u_dy * fw
                };
                let stepped_x = sx_e > T::ZERO || sx_w > T::ZERO;
                // The radial faces' `∂R/∂h` (to this node, to the neighbour): Poiseuille
                // `k h³ Δp` and the centrifugal outflow `k_c r² h³ F` (north) and inflow
                // (south) of the polar form, on the same face gap.
                let (b_nc, b_nn) = if kf_n > 0 {
                    (T::ZERO, T::ZERO)
                } else if sy_n > T::ZERO {
                    let (dc, dn) = cube_slopes(hc, self.h_node(pose, i, jn), sy_n, w_n);
                    let w = ky_n * (pc - pf(p[i][jn]) + cf_n);
                    (w * dc, w * dn)
                } else {
                    // The half of the mean gap's derivative (s_j + s_n)/2.
                    let b = three * T::HALF * hm_n.sq() * ky_n * (pc - pf(p[i][jn]) + cf_n);
                    (b, b)
                };
                let (b_sc, b_ss) = if kf_s > 0 {
                    (T::ZERO, T::ZERO)
                } else if sy_s > T::ZERO {
                    let (ds, dc) = cube_slopes(self.h_node(pose, i, js), hc, sy_s, w_s);
                    let w = ky_s * (pc - pf(p[i][js]) + cf_s);
                    (w * dc, w * ds)
                } else {
                    let b = three * T::HALF * hm_s.sq() * ky_s * (pc - pf(p[i][js]) + cf_s);
                    (b, b)
                };
                let vol = vol * mu * self.cell_share(i, j);
                let (dsh, dshdot) = storage_slopes(f, i, j);
                let b_c = b_nc + b_sc + vol * dsh;
                // Rate columns: ∂(storage)/∂ḣ.
                let e_c = vol * dshdot;
                let (yc, yn, ys) = (g.y[j], g.y[jn], g.y[js]);
                let node = |q: usize, y: T, k: usize| self.gap_shape(q, y, g.sin_c[k], g.cos_c[k]);
                for (o, &q) in oij.iter_mut().zip(columns.iter()) {
                    // −∂R/∂q = −Σ (∂R/∂h_k) s_k with the gap's shapes s_k = ∂h_k/∂q at the
                    // faces and nodes the row reads ([`Journal::gap_shape`]).
                    let s_c = node(q, yc, i);
                    *o = if q < 4 {
                        let s_e = self.gap_shape(q, yc, g.sin_f[i], g.cos_f[i]);
                        let s_w = self.gap_shape(q, yc, g.sin_f[iw], g.cos_f[iw]);
                        let mut v = a_e * s_e
                            + a_w * s_w
                            + b_c * s_c
                            + b_nn * node(q, yn, i)
                            + b_ss * node(q, ys, i);
                        for &(slope, cos, sin, y) in fed {
                            v += slope * self.gap_shape(q, y, sin, cos);
                        }
                        if stepped_x {
                            // Stepped x-faces: the nodes' own angles.
                            v += (xe.0 + xw.0) * s_c
                                + xe.1 * node(q, yc, ie)
                                + xw.1 * node(q, yc, iw);
                        }
                        -v
                    } else {
                        -(e_c * s_c)
                    };
                }
            }
        }
        Ok(())
    }

    /// [`Journal::force_response`] of each of `K` interleaved pressure perturbations.
    fn force_responses<const K: usize>(
        &self,
        state: &FilmState<T, NX, NY>,
        dp: &Columns<T, NX, NY, K>,
    ) -> [[T; 4]; K] {
        let mut dq = [[T::ZERO; 4]; K];
        self.force_weights(state, |i, j, w| {
            // (`get`: the weights' nodes are the grid's; the checked form keeps the slim
            // workspace's instantiation free of a bounds panic the optimiser left in.)
            let Some(col) = dp.get(i).and_then(|r| r.get(j)) else {
                return;
            };
            for (dqk, &v) in dq.iter_mut().zip(col.iter()) {
                for (q, wk) in dqk.iter_mut().zip(w.iter()) {
                    *q += *wk * v;
                }
            }
        });
        dq
    }

    /// Generalised force change `Σ ∂Q/∂p_k dp_k` of a pressure change `dp` (the force depends
    /// on q only through p).
    pub(super) fn force_response(
        &self,
        state: &FilmState<T, NX, NY>,
        dp: &Field<T, NX, NY>,
    ) -> [T; 4] {
        let mut dq = [T::ZERO; 4];
        self.force_weights(state, |i, j, w| {
            // (`get`: the closure is not always inlined into `force_weights`, whose nodes are
            // on the grid.)
            if let Some(&d) = dp.get(i).and_then(|row| row.get(j)) {
                for (q, wk) in dq.iter_mut().zip(w.iter()) {
                    *q += *wk * d;
                }
            }
        });
        dq
    }

    /// The force integrals of [`Journal::output`] as weights of the nodes' unknowns: the node
    /// sums, then the supply grooves' edges ([`Journal::fed_edges`]) and the axial end
    /// corrections ([`Journal::axial_end_corrections`]). `f(i, j, w)` receives `w`, the change
    /// of the generalised force `(F_X, F_Y, ∬y dF_X, ∬y dF_Y)` per unit change of node
    /// (i, j)'s unknown (its load slope included), N/Pa and N·m/Pa; a node may come more than
    /// once. The indices are in range.
    fn force_weights(&self, state: &FilmState<T, NX, NY>, mut f: impl FnMut(usize, usize, [T; 4])) {
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.geometry.dth;
        let p_amb = self.boundary.ambient_pressure;
        for i in 0..NX {
            for j in 0..NY {
                let a = self.radius_at(j)
                    * dth
                    * self.grid.y_weight(j)
                    * self.load_slope(state, i, j, p_amb);
                if P {
                    // (F_z, 0, M_X, M_Y) = ∬ p (1, 0, r sin θ, −r cos θ) dA.
                    let m = self.radius_at(j) * a;
                    f(i, j, [a, T::ZERO, m * g.sin_c[i], -(m * g.cos_c[i])]);
                } else {
                    let (dfx, dfy) = (-g.cos_c[i] * a, -g.sin_c[i] * a);
                    f(i, j, [dfx, dfy, g.y[j] * dfx, g.y[j] * dfy]);
                }
            }
        }
        // (The clamps are no-ops that keep every index provably in range.)
        self.fed_edges(|i, j, _, d| {
            let (i, j) = (i % NX, j.min(NY - 1));
            let slope = self.load_slope(state, i, j, p_amb);
            f(i, j, d.map(|dk| dk * slope));
        });
        // (A journal's: a thrust face's radial integrals are the trapezoidal rule.)
        for i in 0..if P { 0 } else { NX } {
            let w = -r * dth;
            let (c, s) = (g.cos_c[i] * w, g.sin_c[i] * w);
            self.axial_end_corrections(i, |node, wf, wm| {
                if let Some(j) = node {
                    let j = j.min(NY - 1);
                    let slope = self.load_slope(state, i, j, p_amb);
                    f(i, j, [c * wf, s * wf, c * wm, s * wm].map(|v| v * slope));
                }
            });
        }
    }

    /// ∂p_load/∂u of node (i, j) as a cell weight in [0, 1]. For a clipping model
    /// (half-Sommerfeld) the weight is the part of the cell where the gauge pressure,
    /// interpolated linearly between neighbouring nodes, is positive: counting boundary cells
    /// whole would make the coefficients first-order in Δθ (measured: C_xy 6 % high at
    /// ε = 0.6 with 160 cells).
    fn load_slope(&self, state: &FilmState<T, NX, NY>, i: usize, j: usize, p_amb: T) -> T {
        // `load()` clamps a drained edge node's extrapolated pressure to the model's floor:
        // there the load does not move with the pressure.
        // (`get`: a node of the grid; the checked form keeps a bounds panic out of the
        // instantiations the optimiser does not see through.)
        let Some(&p) = state.pressure.get(i).and_then(|r| r.get(j)) else {
            return T::ZERO;
        };
        if let Some(fl) = self.cavitation.floor()
            && p < fl
        {
            return T::ZERO;
        }
        let clips = self.cavitation.load_pressure(-T::ONE) == T::ZERO;
        if !clips {
            // dp/du of the film pressure: 1, or 0 in a JFO cavitated zone.
            return self.cavitation.film_pressure(p).1;
        }
        let g = p - p_amb;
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
}
