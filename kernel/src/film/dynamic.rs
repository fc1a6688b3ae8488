//! Frequency-dependent coefficients of the mass-conserving film: the complex sensitivity
//! system solved by restarted GMRES, preconditioned with the real Newton factorisation.

use super::block::BlockCyclic;
use super::{
    CoefficientScratch, Coefficients, FilmState, Journal, Kinematics, Row, SolveOptions, Transient,
    Workspace,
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

/// A complex pressure field: real and imaginary parts.
type Complex<T, const NX: usize, const NY: usize> = [Field<T, NX, NY>; 2];

/// Scratch of [`Journal::dynamic_coefficients`], part of a [`CoefficientScratch`]: the
/// storage weights, the right-hand side, the iterate and residual of the complex solve, the
/// two vectors of the operator `y ↦ y + i J⁻¹(W y)` and the Krylov basis of the restarted
/// GMRES (`GMRES_RESTART + 1` complex fields).
pub(super) struct DynamicScratch<T, const NX: usize, const NY: usize> {
    /// Storage weights `W = ω·ΔA·h·F'(p)` of the flow rows.
    weights: Field<T, NX, NY>,
    /// Right-hand side `b`, then `J⁻¹ b`.
    rhs: Complex<T, NX, NY>,
    /// Iterate, the solution on success.
    x: Complex<T, NX, NY>,
    /// Residual of the preconditioned system.
    r: Complex<T, NX, NY>,
    /// Operator applied to the iterate, or to the newest basis vector.
    ax: Complex<T, NX, NY>,
    /// `W y`, then `J⁻¹ W y`, inside the operator.
    wy: Complex<T, NX, NY>,
    /// Orthonormal Krylov basis of one GMRES cycle.
    basis: [Complex<T, NX, NY>; GMRES_RESTART + 1],
}

impl<T: Real, const NX: usize, const NY: usize> DynamicScratch<T, NX, NY> {
    /// Size in pressure fields.
    pub(super) const FIELDS: usize = 1 + 2 * 5 + 2 * (GMRES_RESTART + 1);

    pub(super) const fn new() -> Self {
        let z = [[T::ZERO; NY]; NX];
        Self {
            weights: z,
            rhs: [z; 2],
            x: [z; 2],
            r: [z; 2],
            ax: [z; 2],
            wy: [z; 2],
            basis: [[z; 2]; GMRES_RESTART + 1],
        }
    }
}

/// `out = y + i J⁻¹(W y)` (`W = diag(w)`, `J` factored in `sys`), `wy` scratch.
fn apply<T: Real, const NX: usize, const NY: usize>(
    sys: &BlockCyclic<T, NX, NY>,
    w: &Field<T, NX, NY>,
    y: &Complex<T, NX, NY>,
    wy: &mut Complex<T, NX, NY>,
    out: &mut Complex<T, NX, NY>,
) {
    let [zr, zi] = wy;
    for i in 0..NX {
        for j in 0..NY {
            zr[i][j] = w[i][j] * y[0][i][j];
            zi[i][j] = w[i][j] * y[1][i][j];
        }
    }
    sys.solve(zr);
    sys.solve(zi);
    *out = *y;
    for i in 0..NX {
        for j in 0..NY {
            out[0][i][j] -= zi[i][j];
            out[1][i][j] += zr[i][j];
        }
    }
}

impl<T: Real, C: Cavitation<T>, const NX: usize, const NY: usize, const P: bool>
    Journal<T, C, NX, NY, P>
{
    /// Solves `(J + i W) x = b_r + i b_i` (W = diag(`d.weights`), `b = d.rhs`, J factored in
    /// `sys`) by GMRES(GMRES_RESTART) on the left-preconditioned system
    /// `(I + i J⁻¹W) x = J⁻¹ b`; the solution is left in `d.x`.
    fn complex_solve(
        &self,
        sys: &BlockCyclic<T, NX, NY>,
        d: &mut DynamicScratch<T, NX, NY>,
    ) -> Result<(), SolveError> {
        type C<T, const NX: usize, const NY: usize> = Complex<T, NX, NY>;
        let DynamicScratch {
            weights: w,
            rhs,
            x,
            r,
            ax,
            wy,
            basis: v,
        } = d;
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
        sys.solve(&mut rhs[0]);
        sys.solve(&mut rhs[1]);
        let target = norm(rhs) * T::from_f64(DYNAMIC_TOL);
        *x = *rhs; // J⁻¹ b: the solution without storage
        for _ in 0..GMRES_CYCLES {
            apply(sys, w, x, wy, ax);
            *r = *rhs;
            for k in 0..2 {
                for i in 0..NX {
                    for j in 0..NY {
                        r[k][i][j] -= ax[k][i][j];
                    }
                }
            }
            let beta = norm(r);
            if !beta.is_finite() {
                return Err(SolveError::NonFinite);
            }
            if beta <= target {
                return Ok(());
            }
            // A fresh basis every cycle (as if newly allocated).
            for vl in v.iter_mut() {
                *vl = [zero; 2];
            }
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
                apply(sys, w, &v[m], wy, ax);
                let wv = &mut *ax;
                for (l, hl) in h.iter_mut().enumerate().take(m + 1) {
                    let c = dot(&v[l], wv);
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
                let hn = norm(wv);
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
            // Back-substitution H y = g, x += V y. (`used` is at most GMRES_RESTART, so
            // every `get` below is `Some`; the optimiser does not always see it.)
            let mut y = [(T::ZERO, T::ZERO); GMRES_RESTART];
            for l in (0..used).rev() {
                let (Some(&gl), Some(hl)) = (g.get(l), h.get(l)) else {
                    break;
                };
                let mut acc = gl;
                for (hq, yq) in hl.iter().zip(y.iter()).take(used).skip(l + 1) {
                    let t = mul(*hq, *yq);
                    acc = (acc.0 - t.0, acc.1 - t.1);
                }
                let Some(&d) = hl.get(l) else {
                    break;
                };
                let dd = d.0 * d.0 + d.1 * d.1;
                if dd == T::ZERO {
                    return Err(SolveError::NonFinite);
                }
                // acc / d.
                if let Some(yl) = y.get_mut(l) {
                    *yl = (
                        (acc.0 * d.0 + acc.1 * d.1) / dd,
                        (acc.1 * d.0 - acc.0 * d.1) / dd,
                    );
                }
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
    /// compressibility, or the JFO cavity's `h ∂θ/∂t` with `F'` taken in its universal
    /// variable, which [`Transient::History`] integrates in time):
    /// `(J + iω S) p̂ = −(∂R/∂q + iω ∂R/∂q̇) q̂`, `S = diag(ΔA·h·F'(p))` on the flow rows.
    /// The complex system is solved with the real factorisation of `J` as preconditioner by
    /// restarted GMRES on `(I + iω J⁻¹S) x = J⁻¹ b` (heap-free: the Krylov basis,
    /// 2·(GMRES_RESTART + 1) fields, lives in the workspace's [`CoefficientScratch`]). Models
    /// without storage (`F ≡ 1` or complementarity) return the quasi-static coefficients.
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
        let Workspace {
            solver: ws,
            scratch:
                CoefficientScratch {
                    pair: both,
                    dynamic: d,
                    ..
                },
        } = ws;
        self.factor_at(state, ws, kin, &qs)?;
        // Storage weights S = ΔA·h·F'(p) of the flow rows (ws.df is F' at the state).
        let dx = self.grid.radius * self.geometry.dth;
        let vol = dx * self.grid.dy();
        for i in 0..NX {
            for j in 0..NY {
                d.weights[i][j] = if ws.rows[i][j] == Row::Flow {
                    whirl
                        * vol
                        * self.metric(j).2
                        * self.cell_share(i, j)
                        * self.h_node(&kin.pose, i, j)
                        * ws.df[i][j]
                } else {
                    T::ZERO
                };
            }
        }
        let mut k = [[T::ZERO; 4]; 4];
        let mut c = [[T::ZERO; 4]; 4];
        for q in 0..4 {
            self.residual_derivatives(state, ws, kin, &qs.transient, &[q, q + 4], both)?;
            let [br, bi] = &mut d.rhs;
            for ((r, i), b) in br.iter_mut().zip(bi.iter_mut()).zip(both.iter()) {
                for ((vr, vi), &[dq, dv]) in r.iter_mut().zip(i.iter_mut()).zip(b.iter()) {
                    *vr = dq;
                    *vi = whirl * dv;
                }
            }
            self.complex_solve(&ws.sys, d)?;
            let fr = self.force_response(state, &d.x[0]);
            let fi = self.force_response(state, &d.x[1]);
            for a in 0..4 {
                k[a][q] = -fr[a];
                c[a][q] = -fi[a] / whirl;
            }
        }
        if !k.iter().chain(c.iter()).flatten().all(|v| v.is_finite()) {
            return Err(SolveError::NonFinite);
        }
        Ok(Coefficients {
            stiffness: k,
            damping: c,
        })
    }
}
