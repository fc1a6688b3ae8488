//! Integrals of a converged film: forces and moments, flows and the mass balance, friction
//! torques and power loss; the lubricant fraction field and accepting a time step.

use super::{
    FilmOutput, FilmState, Journal, Kinematics, MAX_CHANNELS, NodeTemperatures, Row, SolveInfo,
    Solver, Workspace, east, west,
};
use crate::Real;
use crate::cavitation::Cavitation;
use crate::grid::Field;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Gauge load pressure of the node whose unknown is `u`, Pa.
    #[inline]
    fn load(&self, u: T) -> T {
        // A drained edge node is an extrapolation that may dip below the floor.
        let u = match self.cavitation.floor() {
            Some(fl) => u.max(fl),
            None => u,
        };
        let p = self.fp(u);
        self.cavitation
            .load_pressure(p - self.boundary.ambient_pressure)
    }

    /// Film pressure of the unknown `u`, Pa ([`Cavitation::film_pressure`]).
    #[inline]
    fn fp(&self, u: T) -> T {
        self.cavitation.film_pressure(u).0
    }

    /// Integrates forces, flows and friction of a converged state. Requires `ws.f` at the
    /// converged pressure (true after `newton`).
    pub(super) fn output(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &mut Solver<T, NX, NY>,
        kin: &Kinematics<T>,
        info: SolveInfo,
    ) -> FilmOutput<T> {
        let p = &state.pressure;
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.geometry.dth;
        // The film's viscosity, or each node's with a temperature field (the shear).
        let field = ws.field;
        let eta = if field {
            ws.eta_ref
        } else {
            self.fluid.viscosity.at(kin.temperature)
        };
        let mut fx = T::ZERO;
        let mut fy = T::ZERO;
        let mut qx = T::ZERO; // ∬ y dF_X
        let mut qy = T::ZERO; // ∬ y dF_Y
        let mut h_min = T::from_f64(f64::MAX);
        let mut p_max = T::ZERO;
        let mut f_min = T::ONE;
        let mut f_min_interior = T::ONE;
        let mut tj = T::ZERO;
        let mut tb = T::ZERO;
        let mut side = T::ZERO;
        // Out through the edges j = 0 and j = NY − 1, m³/s.
        let mut edge_flows = [T::ZERO; 2];
        let mut supply = T::ZERO;
        let mut storage = T::ZERO;
        let mut source = T::ZERO;
        let mut channel_flows = [T::ZERO; MAX_CHANNELS];
        // Viscous dissipation, W; gross flows through the edges, m³/s; ∬ F/h dA, m.
        let mut dissipation = T::ZERO;
        let mut edge_in = T::ZERO;
        let mut edge_out = T::ZERO;
        let mut inverse_gap_area = T::ZERO;
        // The channels' conductances of the solve, at their mouths' viscosities.
        for ((q, c), &k) in channel_flows
            .iter_mut()
            .zip(self.channels.iter())
            .zip(ws.ch_g.iter())
            .take(self.n_channels as usize)
        {
            let (i, j) = (c.i as usize % NX, c.j as usize % NY);
            *q = k * (self.boundary.supply_pressure - self.fp(p[i][j]));
        }
        let channel: T = channel_flows.iter().fold(T::ZERO, |a, &q| a + q);
        for i in 0..NX {
            let (ie, iw) = (east::<NX>(i), west::<NX>(i));
            for j in 0..NY {
                let w = self.grid.y_weight(j);
                // The node's radius: R for a journal, r_j on a thrust face.
                let rj = self.radius_at(j);
                let da = rj * dth * w;
                let pl = self.load(p[i][j]);
                if P {
                    // (F_z, 0, M_X, M_Y) = ∬ p_load (1, 0, r sin θ, −r cos θ) dA: the
                    // generalised forces of (z, β_X, β_Y), on the runner.
                    let dfz = pl * da;
                    fx += dfz;
                    qx += rj * g.sin_c[i] * dfz;
                    qy -= rj * g.cos_c[i] * dfz;
                } else {
                    let dfx = -pl * g.cos_c[i] * da;
                    let dfy = -pl * g.sin_c[i] * da;
                    fx += dfx;
                    fy += dfy;
                    qx += g.y[j] * dfx;
                    qy += g.y[j] * dfy;
                }
                let h = self.h_node(&kin.pose, i, j);
                h_min = h_min.min(h);
                p_max = p_max.max(self.fp(p[i][j]));
                // Flux-balance rows: the interior, and a sealed outer edge's.
                let interior = j > 0 && (j + 1 < NY || self.sealed_row(j));
                // A drained edge whose zero-gradient extrapolation dips below the model's
                // floor is a ghost value outside the model's range, not a film state: it
                // does not count (it would pin the whole film's minimum at 0).
                let ghost = ws.rows[i][j] == Row::Drain
                    && self.cavitation.floor().is_some_and(|fl| p[i][j] < fl);
                if !ghost {
                    f_min = f_min.min(ws.f[i][j]);
                }
                if interior {
                    f_min_interior = f_min_interior.min(ws.f[i][j]);
                }
                // Wall shear: τ_S = η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the journal,
                // τ_H = −η_eff (u_H − u_S)/h − (h/2) ∂p/∂x on the bore.
                let f_shear = if C::SHEAR_SCALES_WITH_FRACTION {
                    ws.f[i][j]
                } else {
                    T::ONE
                };
                let (us, uh) = (kin.omega_journal * rj, kin.omega_bushing * rj);
                let dpdx = (self.load(p[ie][j]) - self.load(p[iw][j])) / (T::TWO * rj * dth);
                let eta = if field { ws.eta[i][j] } else { eta };
                let couette = eta * f_shear * (uh - us) / h;
                tj += rj * (couette - h * T::HALF * dpdx) * da;
                tb += rj * (-couette - h * T::HALF * dpdx) * da;
                // The Couette flow's share of the dissipation, η F (u_H − u_S)²/h per unit
                // area (its Poiseuille share is on the faces, below).
                dissipation += couette * (uh - us) * da;
                inverse_gap_area += ws.f[i][j] / h * da;
                if interior {
                    let (rf, _) = self.flow_residual_inlined(ws, p, i, j);
                    storage += ws.sa[i][j] * ws.f[i][j] - ws.sb[i][j];
                    match ws.rows[i][j] {
                        Row::Supply => supply += rf,
                        Row::Cavitated => source += rf,
                        _ => {}
                    }
                }
            }
            let mut inner = ws.gy[i][0] * (self.fp(p[i][1]) - self.fp(p[i][0]));
            let mut outer = ws.gy[i][NY - 2] * (self.fp(p[i][NY - 2]) - self.fp(p[i][NY - 1]));
            if P && ws.centrifugal {
                // The outward centrifugal flux: in at the inner edge, out at the outer.
                inner -= ws.gy[i][0] * ws.lam[0] * ws.f[i][0];
                outer += ws.gy[i][NY - 2] * ws.lam[NY - 2] * ws.f[i][NY - 2];
            }
            if self.sealed_row(NY - 1) {
                // The face to the rim row is inside the film; nothing crosses the rim.
                outer = T::ZERO;
            }
            for q in [inner, outer] {
                edge_out += q.max(T::ZERO);
                edge_in += (-q).max(T::ZERO);
            }
            edge_flows[0] += inner;
            edge_flows[1] += outer;
            side += inner + outer;
        }
        let (poiseuille, groove_feed, groove_return) = self.face_integrals(ws, p);
        dissipation += poiseuille;
        // The supply grooves' true footprint (see [`Journal::fed_edges`]).
        let p_sup = self.load(self.boundary.supply_pressure);
        // (The clamps are no-ops that keep every index provably in range: the firmware's
        // panic gate.)
        self.fed_edges(|i, j, c0, d| {
            let pl = self.load(p[i % NX][j.min(NY - 1)]);
            fx += p_sup * c0[0] + pl * d[0];
            fy += p_sup * c0[1] + pl * d[1];
            qx += p_sup * c0[2] + pl * d[2];
            qy += p_sup * c0[3] + pl * d[3];
        });
        // The axial profile's curvature ([`Journal::axial_end_corrections`]; a journal's:
        // a thrust face's radial integrals are the trapezoidal rule).
        for i in 0..if P { 0 } else { NX } {
            let w = -r * dth;
            let (c, s) = (g.cos_c[i] * w, g.sin_c[i] * w);
            self.axial_end_corrections(i, |node, wf, wm| {
                let pl = match node {
                    Some(j) => self.load(p[i % NX][j.min(NY - 1)]),
                    None => p_sup,
                };
                fx += c * wf * pl;
                fy += s * wf * pl;
                qx += c * wm * pl;
                qy += s * wm * pl;
            });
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
        let (force, moment) = if P {
            ([fx, T::ZERO], [qx, qy])
        } else {
            ([fx, fy], [-qy, qx])
        };
        FilmOutput {
            force,
            moment,
            edge_flows,
            h_min,
            p_max,
            fraction_min: f_min,
            fraction_min_interior: f_min_interior,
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
            dissipation,
            groove_feed,
            groove_return,
            edge_inflow: edge_in,
            edge_outflow: edge_out,
            inverse_gap_area,
            info,
        }
    }

    /// The Poiseuille flows' dissipation `Σ g Δp²` over every face (W: a face's
    /// `∫ h³|∇p|²/(12η) dA` on its conductance `g`, the pressure drop across it; with the
    /// Couette share of [`Journal::output`] the film's `∬ (η F (u_H − u_S)²/h +
    /// h³|∇p|²/(12η)) dA`, the cross term of the two profiles integrating to zero across the
    /// gap), and the gross exchange of the supply grooves with the lands, m³/s: what the
    /// fed nodes send into their land neighbours (`feed`) and what arrives from them
    /// (`return`, the hot oil a groove receives), over the faces between a fed node and a
    /// land node of the interior (a groove's flow straight out through a film edge is
    /// neither). The radial centrifugal flow of a thrust face enters the exchange but not
    /// the dissipation (its velocity profile is not the Poiseuille parabola; its work is a
    /// correction of the order of the film's inertia, which the model leaves out).
    fn face_integrals(&self, ws: &Solver<T, NX, NY>, p: &Field<T, NX, NY>) -> (T, T, T) {
        let g = &self.geometry;
        let mut diss = T::ZERO;
        let (mut feed, mut ret) = (T::ZERO, T::ZERO);
        // Flow rows of the interior: a land node a groove can feed.
        let land = |i: usize, j: usize| {
            j > 0 && (j + 1 < NY || self.sealed_row(j)) && !g.fed[i % NX][j.min(NY - 1)]
        };
        let mut exchange = |q: T| {
            if q > T::ZERO {
                feed += q;
            } else {
                ret -= q;
            }
        };
        let cf = |on: bool, k: T| if on { k } else { T::ZERO };
        let centrifugal = P && ws.centrifugal;
        for i in 0..NX {
            let (ie, iw) = (east::<NX>(i), west::<NX>(i));
            for j in 0..NY {
                let pc = self.fp(p[i][j]);
                let de = pc - self.fp(p[ie][j]);
                diss += ws.gx[i][j] * de * de;
                if j + 1 < NY {
                    let dn = pc - self.fp(p[i][j + 1]);
                    diss += ws.gy[i][j] * dn * dn;
                }
                if !(g.fed[i][j] && j > 0 && j + 1 < NY) {
                    continue;
                }
                let (fe, fw) = if ws.forward {
                    (ws.f[i][j], ws.f[iw][j])
                } else {
                    (ws.f[ie][j], ws.f[i][j])
                };
                if land(ie, j) {
                    exchange(ws.gx[i][j] * de + ws.cx[i][j] * fe);
                }
                if land(iw, j) {
                    exchange(ws.gx[iw][j] * (pc - self.fp(p[iw][j])) - ws.cx[iw][j] * fw);
                }
                let (jn, js) = ((j + 1).min(NY - 1), j - 1);
                if land(i, jn) {
                    let lam = cf(centrifugal, ws.lam[j] * ws.f[i][j]);
                    exchange(ws.gy[i][j] * (pc - self.fp(p[i][jn]) + lam));
                }
                if land(i, js) {
                    let lam = cf(centrifugal, ws.lam[js] * ws.f[i][js]);
                    exchange(ws.gy[i][js] * (pc - self.fp(p[i][js]) - lam));
                }
            }
        }
        (diss, feed, ret)
    }

    /// The corrections of the force integrals for the edges of the supply grooves.
    ///
    /// The node sums of [`Journal::output`] are the trapezoidal rule between neighbouring
    /// nodes (periodic in θ, with half weights at the edge nodes in y). Across a face where a
    /// groove's edge lies (at its share `s` of the interval, [`super::build`]), the pressure
    /// is the supply pressure up to the edge and linear from there to the land node, which
    /// the trapezoid misses by `s/2 (p_supply − p_land)` of the interval: a first-order
    /// error that jumped as an edge crossed a node (measured ±4 % of the force at 48 × 10
    /// with two axial grooves). For each such face `f(i, j, c0, d)` receives the land node
    /// and the change of the generalised force `(F_X, F_Y, ∬y dF_X, ∬y dF_Y)` per unit gauge
    /// supply pressure (`c0`) and per unit gauge pressure of the land node (`d`), N/Pa and
    /// N·m/Pa: the integral over the two parts (midpoint rule on each part's trigonometric
    /// or axial weight) minus the trapezoid. Linear in the pressures with pose-independent
    /// weights, so the coefficients' force response uses `d` as it is.
    pub(super) fn fed_edges(&self, mut f: impl FnMut(usize, usize, [T; 4], [T; 4])) {
        let g = &self.geometry;
        let r = self.grid.radius;
        let dth = self.geometry.dth;
        let dy = self.grid.dy();
        // Per unit pressure: (constant part, land part) of `∫ p t` over the interval minus
        // the trapezoid, for weights `t` at the first node, the middle of each part and the
        // second node; `len` the interval.
        let rule = |s: T, first_fed: bool, t: [T; 4], len: T| -> (T, T) {
            let (a, b) = (s * len, (T::ONE - s) * len);
            let half = T::HALF;
            if first_fed {
                (
                    a * t[1] + half * b * t[2] - half * len * t[0],
                    half * b * t[2] - half * len * t[3],
                )
            } else {
                (
                    half * a * t[1] + b * t[2] - half * len * t[3],
                    half * a * t[1] - half * len * t[0],
                )
            }
        };
        for i in 0..NX {
            let ie = east::<NX>(i);
            for j in 1..NY - 1 {
                let k = g.fed_x[i][j];
                if k > 0 {
                    let s = super::build::step_share::<T>(k);
                    let first_fed = g.fed[i][j];
                    // The middles of the two parts, off the face's middle θ_i + Δθ/2.
                    let face = (g.sin_f[i], g.cos_f[i]);
                    let (sa, ca) = super::build::rotated(face, (s - T::ONE) * dth * T::HALF);
                    let (sb, cb) = super::build::rotated(face, s * dth * T::HALF);
                    let (c0x, dx_) = rule(s, first_fed, [g.cos_c[i], ca, cb, g.cos_c[ie]], dth);
                    let (c0y, dy_) = rule(s, first_fed, [g.sin_c[i], sa, sb, g.sin_c[ie]], dth);
                    let land = if first_fed { ie } else { i };
                    if P {
                        // (F_z, 0, M_X, M_Y): weights 1, r sin θ, −r cos θ over r dθ dr.
                        let rj = self.radius_at(j);
                        let w = rj * self.grid.y_weight(j);
                        let (c01, d1) = rule(s, first_fed, [T::ONE; 4], dth);
                        let (m, z) = (rj * w, T::ZERO);
                        f(
                            land,
                            j,
                            [w * c01, z, m * c0y, -(m * c0x)],
                            [w * d1, z, m * dy_, -(m * dx_)],
                        );
                    } else {
                        let w = -r * self.grid.y_weight(j);
                        let y = g.y[j];
                        f(
                            land,
                            j,
                            [w * c0x, w * c0y, y * w * c0x, y * w * c0y],
                            [w * dx_, w * dy_, y * w * dx_, y * w * dy_],
                        );
                    }
                }
                let k = g.fed_y[i][j];
                if k > 0 && j + 2 < NY {
                    let s = super::build::step_share::<T>(k);
                    let first_fed = g.fed[i][j];
                    let (y0, y1) = (g.y[j], g.y[j + 1]);
                    let ya = y0 + s * dy * T::HALF;
                    let yb = y0 + (T::ONE + s) * dy * T::HALF;
                    let land = if first_fed { j + 1 } else { j };
                    if P {
                        // ∫ p r dr (force) and ∫ p r² dr (moments) across the edge.
                        let r0 = self.grid.radius;
                        let t1 = [r0 + y0, r0 + ya, r0 + yb, r0 + y1];
                        let (c0, d) = rule(s, first_fed, t1, dy);
                        let (c0m, dm) = rule(s, first_fed, t1.map(|v| v * v), dy);
                        let (ws, wc) = (dth * g.sin_c[i], -(dth * g.cos_c[i]));
                        f(
                            i,
                            land,
                            [dth * c0, T::ZERO, ws * c0m, wc * c0m],
                            [dth * d, T::ZERO, ws * dm, wc * dm],
                        );
                    } else {
                        let (c0, d) = rule(s, first_fed, [T::ONE; 4], dy);
                        let (c0m, dm) = rule(s, first_fed, [y0, ya, yb, y1], dy);
                        let (wx, wy) = (-r * dth * g.cos_c[i], -r * dth * g.sin_c[i]);
                        f(
                            i,
                            land,
                            [wx * c0, wy * c0, wx * c0m, wy * c0m],
                            [wx * d, wy * d, wx * dm, wy * dm],
                        );
                    }
                }
            }
        }
    }

    /// End corrections of the axial (trapezoidal) integrals of column `i`, as extra weights.
    ///
    /// Across the width the pressure of a land is close to a parabola (the short-bearing
    /// profile, the squeeze film's), which the trapezoidal rule under-integrates by
    /// `Σ hₖ³ p''/12`: relative `(Δy/L)²` for a land of length `L` (13 % for the grooved
    /// damper's 8 mm lands at 32 × 8, 4 % at 80 × 13). The first Euler-Maclaurin term
    /// removes it: on each land segment (from a bearing edge or a supply groove's edge to the
    /// next), `−(f'(b) − f'(a))/L · Σ hₖ³/12` with the one-sided quadratic derivatives of
    /// the segment's first and last three points, for `f = p` (force) and `f = y p`
    /// (moment): exact for a parabola, second order otherwise. A segment with fewer than
    /// three points is left as it is. `f(node, w_force, w_moment)` receives each weight
    /// (m and m², per unit gauge pressure) with its point: `Some(j)` a node, `None` a groove
    /// edge at the supply pressure. Linear in the pressures with pose-independent weights.
    pub(super) fn axial_end_corrections(&self, i: usize, mut f: impl FnMut(Option<usize>, T, T)) {
        let g = &self.geometry;
        let dy = self.grid.dy();
        // The points of the current segment: (y, node or `u16::MAX` for a groove edge).
        let mut pts = [(T::ZERO, 0u16); NY];
        let mut n = 0usize;
        let mut emit = |pts: &[(T, u16)]| {
            // Slice patterns: no index can fail (the firmware's panic gate).
            let (&[a0, a1, a2, ..], &[.., b2, b1, b0]) = (pts, pts) else {
                return;
            };
            let (ya, yb) = (a0.0, b0.0);
            let len = yb - ya;
            if !(len > T::ZERO) {
                return;
            }
            let mut cubes = T::ZERO;
            for w in pts.windows(2) {
                cubes += (w[1].0 - w[0].0).cube();
            }
            let k = -cubes / (T::from_f64(12.0) * len);
            // One-sided derivative weights of the quadratic through three points, at the
            // first of them.
            let slope = |y0: T, y1: T, y2: T| -> [T; 3] {
                let (h1, h2) = (y1 - y0, y2 - y0);
                [
                    -(h1 + h2) / (h1 * h2),
                    h2 / (h1 * (h2 - h1)),
                    -h1 / (h2 * (h2 - h1)),
                ]
            };
            let a = slope(a0.0, a1.0, a2.0);
            let b = slope(b0.0, b1.0, b2.0);
            let node = |p: (T, u16)| {
                if p.1 == u16::MAX {
                    None
                } else {
                    Some(p.1 as usize)
                }
            };
            // f'(b) − f'(a) for f = p: Σ b_k p(b_k) − Σ a_k p(a_k); for f = y p:
            // p(b) + y_b p'(b) − p(a) − y_a p'(a).
            for ((&wa, &wb), (pa, pb)) in a.iter().zip(b.iter()).zip([(a0, b0), (a1, b1), (a2, b2)])
            {
                f(node(pa), -k * wa, -k * ya * wa);
                f(node(pb), k * wb, k * yb * wb);
            }
            f(node(a0), T::ZERO, -k);
            f(node(b0), T::ZERO, k);
        };
        for j in 0..NY {
            if g.fed[i][j] {
                if n > 0 {
                    // The segment ends at the groove's edge below this node (or the node).
                    let jb = j.saturating_sub(1);
                    let k = g.fed_y[i][jb];
                    let y = if k > 0 {
                        g.y[jb] + super::build::step_share::<T>(k) * dy
                    } else {
                        g.y[j]
                    };
                    pts[n % NY] = (y, u16::MAX);
                    n += 1;
                    emit(&pts[..n.min(NY)]);
                    n = 0;
                }
                continue;
            }
            if n == 0 && j > 0 {
                // A segment starts at the groove's edge above the fed node j − 1.
                let jb = j - 1;
                let k = g.fed_y[i][jb];
                let y = if k > 0 {
                    g.y[jb] + super::build::step_share::<T>(k) * dy
                } else {
                    g.y[jb]
                };
                pts[0] = (y, u16::MAX);
                n = 1;
            }
            pts[n % NY] = (g.y[j], j as u16);
            n += 1;
        }
        emit(&pts[..n.min(NY)]);
    }

    /// Film pressure field of a solved state, Pa (absolute): the state's unknowns mapped by
    /// [`Cavitation::film_pressure`] (for every model but JFO, [`FilmState::pressure`]
    /// itself; for JFO the pressure, `p_cav` in the cavitated zone).
    pub fn pressure_field(&self, state: &FilmState<T, NX, NY>) -> Field<T, NX, NY> {
        let mut p = state.pressure;
        for v in p.iter_mut().flatten() {
            *v = self.fp(*v);
        }
        p
    }

    /// Lubricant fraction field of a solved state at the uniform film temperature
    /// `temperature` (K), dimensionless. For a film solved with a temperature field:
    /// [`Journal::fraction_field_in`].
    pub fn fraction_field(&self, state: &FilmState<T, NX, NY>, temperature: T) -> Field<T, NX, NY> {
        self.fraction_field_at(state, NodeTemperatures::Uniform(temperature))
    }

    /// [`Journal::fraction_field`] at the temperatures of the workspace `ws`: its
    /// temperature field if it holds one ([`Workspace::set_temperature_field`]), else the
    /// uniform `temperature` (K).
    pub fn fraction_field_in<S>(
        &self,
        state: &FilmState<T, NX, NY>,
        ws: &Workspace<T, NX, NY, S>,
        temperature: T,
    ) -> Field<T, NX, NY> {
        self.fraction_field_at(state, ws.solver.temperatures(temperature))
    }

    fn fraction_field_at(
        &self,
        state: &FilmState<T, NX, NY>,
        temps: NodeTemperatures<'_, T, NX, NY>,
    ) -> Field<T, NX, NY> {
        let mut f = [[T::ONE; NY]; NX];
        for (i, (fi, pi)) in f.iter_mut().zip(state.pressure.iter()).enumerate() {
            for (j, (fv, &pv)) in fi.iter_mut().zip(pi.iter()).enumerate() {
                *fv = self.cavitation.fraction(pv, temps.at(i, j)).f;
            }
        }
        f
    }
}
