//! Frequency-dependent coefficients of the mass-conserving film: the complex sensitivity
//! system solved by restarted GMRES, preconditioned with the real Newton factorisation.

use super::{
    Coefficients, FilmState, Journal, Kinematics, Row, SolveOptions, Transient, Workspace,
};
use crate::Real;
use crate::cavitation::{Cavitation, Treatment};
use crate::error::SolveError;
use crate::grid::Field;

/// Krylov dimension of the restarted GMRES of [`Journal::dynamic_coefficients`].
const GMRES_RESTART: usize = 12;
/// Restarts before the complex solve gives up.
const GMRES_CYCLES: usize = 20;
/// ... converged when the preconditioned residual is below this fraction of `‖J⁻¹ b‖`.
const DYNAMIC_TOL: f64 = 1e-11;

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize> Journal<T, C, NX, NY> {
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
}
