//! The Newton system of one film: per-solve face constants and face coefficients (`prepare`),
//! lubricant fractions, the flux residual of a volume, the row decisions (supply, ambient,
//! free-draining edges, cavitated nodes) and the assembly of residual and Jacobian.

use super::build::step_share;
pub(super) use super::faces::{
    FaceViscosity, FedSegment, stepped_couette_slopes, stepped_couette_slopes_w, stepped_couette_w,
    stepped_cube_slopes, stepped_cube_slopes_w, stepped_cube_w,
};
pub(super) use super::storage::{Stage, StorageWeights};
use super::{FilmState, Journal, Kinematics, MAX_CHANNELS, Solver, Transient, east, west};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::SolveError;
use crate::grid::Field;

/// Row kinds of the Newton system (`Flow` first: discriminant 0, see [`Workspace::new`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub(super) enum Row {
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
pub(super) struct FaceConstants<T> {
    /// Circumferential Poiseuille factor Δy/(12 η Δx), 1/(Pa·s) (times h³: m³/(Pa·s)).
    pub(super) kx: T,
    /// Axial Poiseuille factor Δx/(12 η Δy), same unit.
    pub(super) ky: T,
    /// Mean surface speed (ω_J + ω_B) R/2, m/s.
    pub(super) u_half: T,
    /// Axial cell size, m.
    pub(super) dy: T,
    /// Cell area Δx Δy, m².
    pub(super) vol: T,
    /// The transient's storage weights.
    pub(super) storage: StorageWeights<T>,
    /// Viscosity of the constants, Pa·s: at the film temperature, or the temperature
    /// field's reference viscosity ([`Solver::eta_ref`]).
    pub(super) eta: T,
    /// Centrifugal factor `0.3 ρ ω² Δr` of the polar form, Pa/m: times the face radius
    /// `r_{j+½}` the centrifugal pressure `λ_j` of the radial face ([`Journal::prepare`]); 0
    /// without it.
    pub(super) kl: T,
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Viscosity at the film temperature, checked.
    fn viscosity(&self, temperature: T) -> Result<T, SolveError> {
        let eta = self.fluid.viscosity.at(temperature);
        if eta.is_finite() && eta > T::ZERO {
            Ok(eta)
        } else {
            Err(SolveError::NonFinite)
        }
    }

    /// The viscosity of the face constants: at the film temperature, checked; the field's
    /// reference viscosity while the workspace holds a temperature field (each face's
    /// conductance is then scaled to its own viscosity, [`Journal::prepare`]).
    #[inline]
    fn film_viscosity(&self, ws: &Solver<T, NX, NY>, kin: &Kinematics<T>) -> Result<T, SolveError> {
        if ws.field {
            Ok(ws.eta_ref)
        } else {
            self.viscosity(kin.temperature)
        }
    }

    /// The grid's conductance and flux factors at the film temperature (or the workspace's
    /// reference viscosity, [`Journal::film_viscosity`]) and spins, and the transient's
    /// `1/Δt` (zero when quasi-static), checked. Shared by the face coefficients
    /// ([`Journal::prepare`]) and their derivatives ([`Journal::residual_derivatives`]).
    pub(super) fn face_constants(
        &self,
        ws: &Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
        state: &FilmState<T, NX, NY>,
    ) -> Result<FaceConstants<T>, SolveError> {
        let eta = self.film_viscosity(ws, kin)?;
        let r = self.grid.radius;
        let dx = r * self.geometry.dth;
        let dy = self.grid.dy();
        let storage = StorageWeights::of(transient, state)?;
        // The radial flux the runner's rotation drives (polar form): with the runner at
        // ω and the pad at rest, `q_r = ρ ω² r h³/(40 η)` per unit arc (physics notes §4),
        // the Poiseuille flux of a pressure gradient `0.3 ρ ω² r`.
        let kl = if P && self.geometry.centrifugal {
            let w = kin.omega_journal - kin.omega_bushing;
            T::from_f64(0.3) * self.fluid.density * w * w * dy
        } else {
            T::ZERO
        };
        Ok(FaceConstants {
            kx: dy / (T::from_f64(12.0) * eta * dx),
            ky: dx / (T::from_f64(12.0) * eta * dy),
            u_half: (kin.omega_journal + kin.omega_bushing) * r * T::HALF,
            dy,
            vol: dx * dy,
            storage,
            eta,
            kl,
        })
    }

    /// Fills the pose-dependent face coefficients of the workspace.
    ///
    /// Polar form (a thrust face): the conductances, the surface speed and the volume carry
    /// the metric of the row ([`Journal::metric`]), and each radial face the centrifugal flux
    /// `ρ ω² r h³ F/(40 η)` per unit arc: on the face's own conductance `g_y` (the same face
    /// gap as the Poiseuille term), `g_y λ_j F` with the centrifugal pressure
    /// `λ_j = 0.3 ρ ω² r_{j+½} Δr` (`ws.lam`) and the inner node's fraction `F` (upwind: the
    /// flux is outward).
    ///
    /// Poiseuille conductance of a face `k h³`: with `h` at the face (x) or the mean of the
    /// two nodes (y) where the bore is smooth; across a step of the bore (a groove's edge,
    /// [`super::build`]) the exact series conductance of the two parts,
    /// `k / (s/h_a³ + (1 − s)/h_b³)` with the node gaps `h_a`, `h_b` on either side and the
    /// share `s` of the interval on `a`'s side ([`stepped_cube_w`]). The Couette flux across
    /// such an x-face carries the gap `∫h⁻²/∫h⁻³` ([`stepped_couette_w`]: the flux
    /// `q = −h³/(12η) ∂p/∂x + u h/2` is the same all along the interval, so integrating
    /// `∂p/∂x` over both parts gives both coefficients), which is the land's gap beside a
    /// deep groove, not the groove's. (The mean gap of a 0.5 mm
    /// groove beside a 70 µm land conducts ~100x the land's value, which put the land's
    /// first node at the groove's pressure and shortened the land by up to a cell.)
    ///
    /// # Viscosity
    ///
    /// Without a temperature field every face conducts at the viscosity of the film
    /// temperature, the constants `k` of [`Journal::face_constants`]. With one
    /// ([`Workspace::set_temperature_field`](super::Workspace::set_temperature_field): a
    /// viscosity `η` per node), the viscosity is taken constant over each node's half of the
    /// intervals to its neighbours, and a face's conductance is the series resistance of its
    /// two parts:
    ///
    /// - between nodes `a` and `b` on a smooth bore, `h³/(12 η_f)` with
    ///   `η_f = (η_a + η_b)/2` (two half intervals of resistance `η_a` and `η_b`);
    /// - across a step of the bore, each part at its own node's gap and viscosity:
    ///   `k / (s η_a/h_a³ + (1 − s) η_b/h_b³)` with `k` the constant per unit viscosity, in the
    ///   code's normalisation `k(η_ref) / (s (η_a/η_ref)/h_a³ + (1 − s) (η_b/η_ref)/h_b³)`
    ///   ([`stepped_cube_w`] with the weights of [`Solver::step_weights`]); the Couette flux
    ///   across it carries the gap `Σ w η/h² / Σ w η/h³` of the same integral
    ///   ([`stepped_couette_w`]: the viscosities enter here, where the two parts differ in
    ///   both gap and viscosity; with one viscosity they cancel);
    /// - across a supply groove's edge, the land part alone at the land node's viscosity
    ///   (the groove is held at the supply pressure up to its edge).
    ///
    /// Elsewhere the Couette flux `u h F/2` does not depend on the viscosity, nor do the
    /// storage terms. A channel's inflow takes its mouth node's viscosity (`ws.ch_g`). The
    /// faces are first assembled at the field's reference viscosity `η_ref` (the constants
    /// `k`; a stepped face, rare, with its weights), then scaled by `η_ref/η_f` in a
    /// separate pass ([`Journal::apply_viscosity_field`]), so a solve without a field runs
    /// the loop it always ran (but for a test of the flag at a stepped face), and a uniform
    /// field at the film temperature gives its conductances bitwise (every factor is then
    /// exactly 1, every weight exactly `s`, `1 − s`).
    ///
    /// The centrifugal flux of the polar form rides on the face conductance `g_y`, so it
    /// takes the face's viscosity too (`ρ ω² r h³ F/(40 η_f)`).
    pub(super) fn prepare(
        &self,
        ws: &mut Solver<T, NX, NY>,
        state: &FilmState<T, NX, NY>,
        kin: &Kinematics<T>,
        transient: &Transient<T>,
    ) -> Result<(), SolveError> {
        // The boundary is public (validated when the film was built, but a caller may have
        // changed it since): a non-finite pressure would start a cold solve from NaN.
        let b = &self.boundary;
        if !(b.ambient_pressure.is_finite() && b.supply_pressure.is_finite()) {
            return Err(SolveError::NonFinite);
        }
        let FaceConstants {
            kx,
            ky,
            u_half,
            dy,
            vol,
            storage,
            eta,
            kl,
        } = self.face_constants(ws, kin, transient, state)?;
        let pose = &kin.pose;
        for j in 0..NY {
            ws.lam[j] = kl * (self.radius_at(j) + dy * T::HALF);
        }
        for i in 0..NX {
            for j in 0..NY {
                // The row's metric (ones for a journal: the products are exact).
                let (mx, my, mu) = self.metric(j);
                let rim = self.rim_share(j);
                let (kx, ky, u_half) = (kx * mx * rim, ky * my, u_half * mu * rim);
                let h = self.h_node(pose, i, j);
                let hf = self.h_face(pose, i, j);
                if !(h > T::ZERO && hf > T::ZERO) {
                    return Err(SolveError::GapClosed {
                        i: i as u16,
                        j: j as u16,
                    });
                }
                let kx_step = self.geometry.step_x[i][j];
                let kx_fed = self.geometry.fed_x[i][j];
                if kx_fed > 0 {
                    // A supply groove's edge: the land's gap and resistance start there.
                    let seg = self.fed_segment_x(i, j, kx_fed);
                    let (hl, land) = (seg.gap(pose), seg.land);
                    if !(hl > T::ZERO) {
                        return Err(SolveError::GapClosed {
                            i: i as u16,
                            j: j as u16,
                        });
                    }
                    ws.gx[i][j] = kx * hl.cube() / land;
                    ws.cx[i][j] = u_half * hl * dy;
                } else if kx_step > 0 {
                    let he = self.h_node(pose, east::<NX>(i), j);
                    let (wa, wb) = self.step_weights_x(ws, i, j, step_share(kx_step));
                    ws.gx[i][j] = kx * stepped_cube_w(h, he, wa, wb);
                    ws.cx[i][j] = u_half * stepped_couette_w(h, he, wa, wb) * dy;
                } else {
                    ws.gx[i][j] = kx * hf.cube();
                    ws.cx[i][j] = u_half * hf * dy;
                }
                if j + 1 < NY {
                    let hn = self.h_node(pose, i, j + 1);
                    let ky_step = self.geometry.step_y[i][j];
                    let ky_fed = self.geometry.fed_y[i][j];
                    // The face's `h³` (of the land part across a groove's edge, per unit
                    // land share: a conductance).
                    ws.gy[i][j] = ky
                        * if ky_fed > 0 {
                            let seg = self.fed_segment_y(i, j, ky_fed);
                            let hl = seg.gap(pose);
                            if !(hl > T::ZERO) {
                                return Err(SolveError::GapClosed {
                                    i: i as u16,
                                    j: j as u16,
                                });
                            }
                            hl.cube() / seg.land
                        } else if ky_step > 0 {
                            let (wa, wb) = self.step_weights_y(ws, i, j, step_share(ky_step));
                            stepped_cube_w(h, hn, wa, wb)
                        } else {
                            ((h + hn) * T::HALF).cube()
                        };
                } else {
                    ws.gy[i][j] = T::ZERO;
                }
                let hdot = self.hdot_node(&kin.rate, i, j);
                // Storage `sa·F − sb`, the node's `ΔA·s`. Quasi-static: `s = F·ḣ`.
                // History: `s = w h F − b₁ V₋₁ − b₂ V₋₂` ([`StorageWeights`]), so each
                // content follows the scheme's recurrence with its net inflow exactly.
                let vol = vol * mu * self.cell_share(i, j);
                if storage.split {
                    // `F₋₁ ḣ + h (F − F₋₁)/Δt`.
                    let fp = self.fraction_prev_at(state, i, j);
                    ws.sa[i][j] = vol * h * storage.w;
                    ws.sb[i][j] = vol * (h * storage.w - hdot) * fp;
                } else if storage.history() {
                    let (v1, v2) = self.history_at(state, &kin.rate, storage.dt, h, i, j);
                    ws.sa[i][j] = vol * storage.w * h;
                    ws.sb[i][j] = vol * (storage.b1 * v1 + storage.b2 * v2);
                } else {
                    ws.sa[i][j] = vol * hdot;
                    ws.sb[i][j] = T::ZERO;
                }
            }
        }
        ws.g0 = T::TWO * (kx + ky) * self.geometry.c_mean.cube();
        let inv_eta = T::ONE / eta;
        for (g, c) in ws.ch_g.iter_mut().zip(self.channels.iter()) {
            *g = c.k * inv_eta;
        }
        ws.forward = u_half >= T::ZERO;
        ws.centrifugal = kl != T::ZERO;
        if ws.field {
            self.apply_viscosity_field(ws);
        }
        Ok(())
    }

    /// The temperature field's pass of [`Journal::prepare`]: the conductances of the faces
    /// on a smooth bore and across a supply groove's edge, assembled at the reference
    /// viscosity `η_ref`, scaled to each face's viscosity (see there; a stepped face took
    /// its parts' weights in the first pass), and the channels' conductances at their
    /// mouths' viscosities.
    fn apply_viscosity_field(&self, ws: &mut Solver<T, NX, NY>) {
        for i in 0..NX {
            for j in 0..NY {
                if let FaceViscosity::Scaled(r) = self.x_face_viscosity(ws, i, j) {
                    ws.gx[i][j] *= r;
                }
                if j + 1 < NY
                    && let FaceViscosity::Scaled(r) = self.y_face_viscosity(ws, i, j)
                {
                    ws.gy[i][j] *= r;
                }
            }
        }
        let n = self.n_channels as usize;
        for (g, c) in ws.ch_g.iter_mut().zip(self.channels.iter()).take(n) {
            let eta = ws.eta[c.i as usize % NX][c.j as usize % NY];
            *g = c.k * (T::ONE / eta);
        }
    }

    /// The weights of the two parts of the stepped x-face east of node (i, j) (share `s` on
    /// its side): `(s, 1 − s)`, or with a temperature field each part's viscosity relative
    /// to the reference ([`Solver::step_weights`]).
    #[inline]
    fn step_weights_x(&self, ws: &Solver<T, NX, NY>, i: usize, j: usize, s: T) -> (T, T) {
        if ws.field {
            let (i, j) = (i % NX, j.min(NY - 1));
            ws.step_weights(ws.eta[i][j], ws.eta[east::<NX>(i)][j], s)
        } else {
            (s, T::ONE - s)
        }
    }

    /// The same for the stepped y-face north of node (i, j).
    #[inline]
    fn step_weights_y(&self, ws: &Solver<T, NX, NY>, i: usize, j: usize, s: T) -> (T, T) {
        if ws.field {
            let (i, j) = (i % NX, j.min(NY - 1));
            ws.step_weights(ws.eta[i][j], ws.eta[i][(j + 1).min(NY - 1)], s)
        } else {
            (s, T::ONE - s)
        }
    }

    /// How the temperature field's viscosities enter the x-face east of node (i, j)
    /// ([`Journal::prepare`]): a factor `η_ref/η_f` of its conductance at the reference
    /// viscosity (`η_f` the mean of the two nodes' viscosities, or the land node's across a
    /// supply groove's edge), or the weights of its two parts across a step of the bore.
    /// Requires a field in `ws`.
    #[inline]
    pub(super) fn x_face_viscosity(
        &self,
        ws: &Solver<T, NX, NY>,
        i: usize,
        j: usize,
    ) -> FaceViscosity<T> {
        // (The clamps are no-ops that keep every index provably in range.)
        let (i, j) = (i % NX, j.min(NY - 1));
        let g = &self.geometry;
        let ie = east::<NX>(i);
        let (a, b) = (ws.eta[i][j], ws.eta[ie][j]);
        if g.fed_x[i][j] > 0 {
            FaceViscosity::Scaled(ws.face_factor(if g.fed[i][j] { b } else { a }))
        } else if g.step_x[i][j] > 0 {
            let (wa, wb) = ws.step_weights(a, b, step_share(g.step_x[i][j]));
            FaceViscosity::Stepped(wa, wb)
        } else {
            FaceViscosity::Scaled(ws.face_factor((a + b) * T::HALF))
        }
    }

    /// The same for the y-face north of node (i, j) (`j + 1 < NY`).
    #[inline]
    pub(super) fn y_face_viscosity(
        &self,
        ws: &Solver<T, NX, NY>,
        i: usize,
        j: usize,
    ) -> FaceViscosity<T> {
        let (i, j) = (i % NX, j.min(NY - 1));
        let jn = (j + 1).min(NY - 1);
        let g = &self.geometry;
        let (a, b) = (ws.eta[i][j], ws.eta[i][jn]);
        if g.fed_y[i][j] > 0 {
            FaceViscosity::Scaled(ws.face_factor(if g.fed[i][j] { b } else { a }))
        } else if g.step_y[i][j] > 0 {
            let (wa, wb) = ws.step_weights(a, b, step_share(g.step_y[i][j]));
            FaceViscosity::Stepped(wa, wb)
        } else {
            FaceViscosity::Scaled(ws.face_factor((a + b) * T::HALF))
        }
    }

    /// Lubricant fraction and derivative of every node into the workspace, at
    /// `temperature` (K), or at the workspace's temperature field if it holds one (one loop
    /// for each: no test per node).
    pub(super) fn fractions(
        &self,
        ws: &mut Solver<T, NX, NY>,
        p: &Field<T, NX, NY>,
        temperature: T,
        full: bool,
    ) {
        let Solver {
            f, df, temp, field, ..
        } = ws;
        if full {
            for i in 0..NX {
                for j in 0..NY {
                    f[i][j] = T::ONE;
                    df[i][j] = T::ZERO;
                }
            }
        } else if *field {
            for i in 0..NX {
                for j in 0..NY {
                    let fr = self.cavitation.fraction(p[i][j], temp[i][j]);
                    f[i][j] = fr.f;
                    df[i][j] = fr.df_dp;
                }
            }
        } else {
            for i in 0..NX {
                for j in 0..NY {
                    let fr = self.cavitation.fraction(p[i][j], temperature);
                    f[i][j] = fr.f;
                    df[i][j] = fr.df_dp;
                }
            }
        }
    }

    /// Flux imbalance (net outflow + storage) of interior node (i, j), m³/s, and the sum of
    /// the magnitudes of its terms (for scaling). Requires `ws.f`. `p` holds the unknowns;
    /// the Poiseuille and channel terms take their film pressures
    /// ([`Cavitation::film_pressure`]).
    #[inline]
    pub(super) fn flow_residual(
        &self,
        ws: &Solver<T, NX, NY>,
        p: &Field<T, NX, NY>,
        i: usize,
        j: usize,
    ) -> (T, T) {
        self.flow_residual_inlined(ws, p, i, j)
    }

    /// [`Journal::flow_residual`], always inlined: for the flow integrals of
    /// [`Journal::output`], where the optimiser's own choice at `opt-level = "s"` is fragile
    /// (a call there instead cost the firmware's thrust film 5 % more instructions per
    /// solve, for an unrelated change elsewhere in the solver).
    #[inline(always)]
    pub(super) fn flow_residual_inlined(
        &self,
        ws: &Solver<T, NX, NY>,
        p: &Field<T, NX, NY>,
        i: usize,
        j: usize,
    ) -> (T, T) {
        // Interior rows have 1 <= j <= NY - 2 (and i < NX); the clamps are no-ops there and
        // make every index provably in range also where the call is not inlined (no
        // bounds-check panic path: the firmware's panic gate).
        let (i, j) = (i % NX, j.min(NY - 1));
        let (ie, iw) = (east::<NX>(i), west::<NX>(i));
        let (jn, js) = ((j + 1).min(NY - 1), j.saturating_sub(1));
        // Poiseuille terms with the film pressure of the unknowns (identity except JFO).
        let fp = |u: T| self.cavitation.film_pressure(u).0;
        let pc = fp(p[i][j]);
        let t_e = ws.gx[i][j] * (pc - fp(p[ie][j]));
        let t_w = ws.gx[iw][j] * (pc - fp(p[iw][j]));
        let t_n = ws.gy[i][j] * (pc - fp(p[i][jn]));
        let t_s = ws.gy[i][js] * (pc - fp(p[i][js]));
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
        if P && ws.centrifugal {
            // The outward radial flux, upwind (from the inner node) on both faces.
            let q_n = ws.gy[i][j] * ws.lam[j] * ws.f[i][j];
            let q_s = ws.gy[i][js] * ws.lam[js] * ws.f[i][js];
            r += q_n - q_s;
            mag += q_n.abs() + q_s.abs();
        }
        let ch = self.geometry.channel[i][j];
        if ch != 0 {
            let q = self.channel_inflow(ws, ch, pc);
            r -= q;
            mag += q.abs();
        }
        (r, mag)
    }

    /// Decides the row kinds from the current iterate.
    pub(super) fn decide_rows(
        &self,
        ws: &mut Solver<T, NX, NY>,
        p: &Field<T, NX, NY>,
        edges: bool,
    ) {
        let g = &self.geometry;
        let p_amb = self.boundary.ambient_pressure;
        let fp = |u: T| self.cavitation.film_pressure(u).0;
        for i in 0..NX {
            for j in 1..NY - 1 {
                ws.rows[i][j] = if g.fed[i][j] { Row::Supply } else { Row::Flow };
            }
            if edges {
                let drain = self.drains;
                ws.rows[i][0] = if drain && fp(p[i][1]) < p_amb {
                    Row::Drain
                } else {
                    Row::Ambient
                };
                ws.rows[i][NY - 1] = if self.sealed_row(NY - 1) {
                    Row::Flow
                } else if drain && fp(p[i][NY - 2]) < p_amb {
                    Row::Drain
                } else {
                    Row::Ambient
                };
            }
        }
        if C::TREATMENT == Treatment::Complementarity {
            let p_cav = self.cavitation.floor().unwrap_or(T::ZERO);
            // (A sealed outer edge's rows are flow rows too.)
            let top = if self.sealed_row(NY - 1) { NY } else { NY - 1 };
            for i in 0..NX {
                for j in 1..top {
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
    pub(super) fn assemble(
        &self,
        ws: &mut Solver<T, NX, NY>,
        p: &Field<T, NX, NY>,
        jac: bool,
    ) -> (T, T, T) {
        if !jac {
            return self.residual(ws, p);
        }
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
                            // dp/du of the film pressures (1 except in a JFO cavitated zone,
                            // where the Poiseuille terms do not move with the unknown).
                            let dp = |u: T| self.cavitation.film_pressure(u).1;
                            let dc = dp(p[i][j]);
                            let d = &mut ws.sys.diag[i];
                            let g_sum = ge + gw + gn + gs;
                            d[j][j] = g_sum * dc + ws.sa[i][j] * ws.df[i][j];
                            let ch = self.geometry.channel[i][j];
                            if ch != 0 {
                                let k = ws.ch_g[(ch as usize + MAX_CHANNELS - 1) % MAX_CHANNELS];
                                d[j][j] += k * dc;
                            }
                            // (A sealed outer edge has no north face: jn = j, gn = 0.)
                            if !P || jn != j {
                                d[j][jn] = -gn * dp(p[i][jn]);
                            }
                            d[j][js] = -gs * dp(p[i][js]);
                            ws.sys.upper[i][j] = -ge * dp(p[ie][j]);
                            ws.sys.lower[i][j] = -gw * dp(p[iw][j]);
                            if ws.forward {
                                d[j][j] += ws.cx[i][j] * ws.df[i][j];
                                ws.sys.lower[i][j] -= ws.cx[iw][j] * ws.df[iw][j];
                            } else {
                                ws.sys.upper[i][j] += ws.cx[i][j] * ws.df[ie][j];
                                d[j][j] -= ws.cx[iw][j] * ws.df[i][j];
                            }
                            if P && ws.centrifugal {
                                d[j][j] += gn * ws.lam[j] * ws.df[i][j];
                                d[j][js] -= gs * ws.lam[js] * ws.df[i][js];
                            }
                            // A JFO cavitated node (dc = 0) whose outflow does not grow with
                            // its own θ has no usable diagonal: none where there is no Couette
                            // outflow and no storage (quasi-static, no sliding, ∂h/∂t = 0), a
                            // negative one where a quasi-static squeeze closes the gap faster
                            // than the Couette flow carries lubricant away (∂(θ ḣ)/∂θ < 0:
                            // Newton would empty a node its neighbours feed). The Jacobian takes
                            // the full-film diagonal there instead; the residual stays exact.
                            // Where nothing feeds such a node its residual is zero and θ is
                            // held; where its neighbours feed it, the step raises u towards the
                            // full film, the only branch with a solution then. At a converged
                            // state nothing feeds such a node (its balance has no solution
                            // otherwise), and the sensitivities (`coefficients.rs`) stay exact:
                            // without Couette flow its column is zero off the diagonal and its
                            // θ loads nothing; with Couette flow (d < 0) it is empty (θ = 0)
                            // behind empty nodes, whose right-hand sides are all zero.
                            let d = &mut ws.sys.diag[i];
                            if dc == T::ZERO && !(d[j][j] > T::EPSILON * g_sum) {
                                d[j][j] = g_sum;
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

    /// [`Journal::assemble`] without the Jacobian: the residual alone, the same values in the
    /// same order, for the chord steps (without the Jacobian's branches and stores a row
    /// takes a third fewer instructions on the Cortex-M4F).
    fn residual(&self, ws: &mut Solver<T, NX, NY>, p: &Field<T, NX, NY>) -> (T, T, T) {
        let p_amb = self.boundary.ambient_pressure;
        let g0 = ws.g0;
        let mut scale = T::ZERO;
        let mut norm2 = T::ZERO;
        let mut worst = T::ZERO;
        for i in 0..NX {
            for j in 0..NY {
                let r = match ws.rows[i][j] {
                    Row::Flow => {
                        let (r, mag) = self.flow_residual(ws, p, i, j);
                        scale = scale.max(mag);
                        worst = worst.max(r.abs());
                        r
                    }
                    row => self.held_residual(g0, p, i, j, row),
                };
                ws.r[i][j] = r;
                norm2 += r * r;
            }
        }
        let floor = g0 * p_amb * T::EPSILON;
        (worst / scale.max(floor), norm2, scale.max(floor))
    }

    /// Residual of a row that holds a pressure (every row but [`Row::Flow`], which gives 0):
    /// supply, ambient or cavitation pressure, or a drained edge's zero gradient
    /// `3p₀ − 4p₁ + p₂`, scaled by the boundary conductance `g0`.
    #[inline]
    pub(super) fn held_residual(
        &self,
        g0: T,
        p: &Field<T, NX, NY>,
        i: usize,
        j: usize,
        row: Row,
    ) -> T {
        match row {
            Row::Flow => T::ZERO,
            Row::Supply => g0 * (p[i][j] - self.boundary.supply_pressure),
            Row::Ambient => g0 * (p[i][j] - self.boundary.ambient_pressure),
            Row::Cavitated => g0 * (p[i][j] - self.cavitation.floor().unwrap_or(T::ZERO)),
            Row::Drain => {
                let (j1, j2) = if j == 0 { (1, 2) } else { (NY - 2, NY - 3) };
                g0 * (T::from_f64(3.0) * p[i][j] - T::from_f64(4.0) * p[i][j1] + p[i][j2])
            }
        }
    }
}
