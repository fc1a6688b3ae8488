//! The Krylov methods of [`EnergySolver`]: BiCGSTAB (right preconditioned, the solver's
//! method) and restarted GMRES (its first fallback).

use super::*;

impl EnergySolver {
    /// BiCGSTAB, right preconditioned, from `x`; true once converged (the true residual
    /// checked at the end).
    pub(super) fn bicgstab(&mut self, b: &[f64], x: &mut [f64]) -> bool {
        let n = self.n;
        let bn = norm(b);
        if bn == 0.0 {
            x.fill(0.0);
            self.last = SolveStats::default();
            return true;
        }
        let mut work = std::mem::take(&mut self.work);
        let mut y = std::mem::take(&mut self.cwork);
        work.resize(7 * n, 0.0);
        let (r, rest) = work.split_at_mut(n);
        let (r0, rest) = rest.split_at_mut(n);
        let (p, rest) = rest.split_at_mut(n);
        let (v, rest) = rest.split_at_mut(n);
        let (ph, rest) = rest.split_at_mut(n);
        let (sh, t) = rest.split_at_mut(n);
        self.product(x, r);
        for (ri, bi) in r.iter_mut().zip(b) {
            *ri = bi - *ri;
        }
        r0.copy_from_slice(r);
        p.fill(0.0);
        v.fill(0.0);
        let (mut rho, mut alpha, mut omega) = (1.0, 1.0, 1.0);
        let mut iterations = 0;
        let mut rel = norm(r) / bn;
        while rel > TOL && iterations < MAX_ITERATIONS {
            iterations += 1;
            let rho1 = dot(r0, r);
            if rho1 == 0.0 || omega == 0.0 {
                break;
            }
            let beta = rho1 / rho * alpha / omega;
            rho = rho1;
            for ((pi, ri), vi) in p.iter_mut().zip(&*r).zip(&*v) {
                *pi = ri + beta * (*pi - omega * vi);
            }
            ph.copy_from_slice(p);
            self.precondition(ph, &mut y);
            self.product(ph, v);
            let d = dot(r0, v);
            if d == 0.0 {
                break;
            }
            alpha = rho / d;
            // s = r − α v (in r).
            let mut ss = 0.0;
            for (ri, vi) in r.iter_mut().zip(&*v) {
                *ri -= alpha * vi;
                ss += *ri * *ri;
            }
            for (xi, pi) in x.iter_mut().zip(&*ph) {
                *xi += alpha * pi;
            }
            if ss.sqrt() / bn <= TOL {
                break;
            }
            sh.copy_from_slice(r);
            self.precondition(sh, &mut y);
            self.product(sh, t);
            let (mut tt, mut ts) = (0.0, 0.0);
            for (ti, ri) in t.iter().zip(&*r) {
                tt += ti * ti;
                ts += ti * ri;
            }
            omega = if tt > 0.0 { ts / tt } else { 0.0 };
            let mut rr = 0.0;
            for ((xi, si), (ri, ti)) in x.iter_mut().zip(&*sh).zip(r.iter_mut().zip(&*t)) {
                *xi += omega * si;
                *ri -= omega * ti;
                rr += *ri * *ri;
            }
            rel = rr.sqrt() / bn;
        }
        self.product(x, r);
        let e = b.iter().zip(&*r).map(|(b, a)| (b - a).powi(2)).sum::<f64>();
        rel = e.sqrt() / bn;
        self.work = work;
        self.cwork = y;
        self.last = SolveStats {
            iterations,
            residual: rel,
            direct: false,
            fresh: false,
        };
        rel <= TOL
    }

    /// Restarted GMRES, right preconditioned, from `x`; true once converged.
    pub(super) fn gmres(&mut self, b: &[f64], x: &mut [f64]) -> bool {
        let n = self.n;
        let m = RESTART;
        let bn = norm(b);
        if bn == 0.0 {
            x.fill(0.0);
            self.last = SolveStats::default();
            return true;
        }
        let mut basis = std::mem::take(&mut self.basis);
        let mut cy = std::mem::take(&mut self.cwork);
        basis.resize((m + 1) * n, 0.0);
        let mut w = vec![0.0; n];
        let mut z = vec![0.0; n];
        let mut h = vec![0.0; (m + 1) * m];
        let (mut cs, mut sn, mut g) = (vec![0.0; m], vec![0.0; m], vec![0.0; m + 1]);
        let mut iterations = 0;
        let mut converged = false;
        let mut rel = f64::INFINITY;
        while iterations < MAX_ITERATIONS {
            // r = b − A x.
            self.product(x, &mut w);
            for (wi, bi) in w.iter_mut().zip(b) {
                *wi = bi - *wi;
            }
            let beta = norm(&w);
            rel = beta / bn;
            if rel <= TOL {
                converged = true;
                break;
            }
            for (v, wi) in basis[..n].iter_mut().zip(&w) {
                *v = wi / beta;
            }
            g.fill(0.0);
            g[0] = beta;
            let mut k = 0;
            while k < m && iterations < MAX_ITERATIONS {
                iterations += 1;
                // w = A M⁻¹ v_k.
                z.copy_from_slice(&basis[k * n..(k + 1) * n]);
                self.precondition(&mut z, &mut cy);
                self.product(&z, &mut w);
                // Modified Gram-Schmidt.
                for i in 0..=k {
                    let v = &basis[i * n..(i + 1) * n];
                    let hik = dot(&w, v);
                    for (wj, vj) in w.iter_mut().zip(v) {
                        *wj -= hik * vj;
                    }
                    h[i * m + k] = hik;
                }
                let hn = norm(&w);
                h[(k + 1) * m + k] = hn;
                if hn > 0.0 {
                    for (v, wi) in basis[(k + 1) * n..(k + 2) * n].iter_mut().zip(&w) {
                        *v = wi / hn;
                    }
                }
                // Givens rotations.
                for i in 0..k {
                    let (a, c) = (h[i * m + k], h[(i + 1) * m + k]);
                    h[i * m + k] = cs[i] * a + sn[i] * c;
                    h[(i + 1) * m + k] = -sn[i] * a + cs[i] * c;
                }
                let (a, c) = (h[k * m + k], h[(k + 1) * m + k]);
                let d = a.hypot(c);
                if d == 0.0 {
                    break;
                }
                cs[k] = a / d;
                sn[k] = c / d;
                h[k * m + k] = d;
                h[(k + 1) * m + k] = 0.0;
                g[k + 1] = -sn[k] * g[k];
                g[k] *= cs[k];
                k += 1;
                // The estimate stops a little short: the true residual decides.
                if g[k].abs() <= 0.1 * TOL * bn || hn == 0.0 {
                    break;
                }
            }
            if k == 0 {
                break;
            }
            // y = H⁻¹ g, x += M⁻¹ V y.
            let mut y = vec![0.0; k];
            for i in (0..k).rev() {
                let mut s = g[i];
                for j in i + 1..k {
                    s -= h[i * m + j] * y[j];
                }
                y[i] = s / h[i * m + i];
            }
            z.fill(0.0);
            for (i, yi) in y.iter().enumerate() {
                for (zj, vj) in z.iter_mut().zip(&basis[i * n..(i + 1) * n]) {
                    *zj += yi * vj;
                }
            }
            self.precondition(&mut z, &mut cy);
            for (xi, zi) in x.iter_mut().zip(&z) {
                *xi += zi;
            }
        }
        if !converged {
            // The last cycle's update, checked.
            self.product(x, &mut w);
            let r = b.iter().zip(&w).map(|(b, a)| (b - a).powi(2)).sum::<f64>();
            rel = r.sqrt() / bn;
            converged = rel <= TOL;
        }
        self.basis = basis;
        self.cwork = cy;
        self.last = SolveStats {
            iterations,
            residual: rel,
            direct: false,
            fresh: false,
        };
        converged
    }
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(super) fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}
