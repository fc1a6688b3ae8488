//! Damped modal analysis of the rotor on its linear bearings at given spin speeds.
//!
//! At speed `Omega` the lateral equation of motion `M q'' + (C + Omega G) q' + K q = 0` is
//! written in first-order form with the unit-mass coordinates `p = L^T q` (`M = L L^T`):
//!
//! ```text
//! d/dt [p; p'] = [[0, I], [-L^-1 K L^-T, -L^-1 (C + Omega G) L^-T]] [p; p']
//! ```
//!
//! and the eigenvalues of that general (non-symmetric) state matrix are computed with faer. The
//! eigenvector of each reported mode follows by inverse iteration on the quadratic form
//! `lambda^2 I + lambda L^-1 (C + Omega G) L^-T + L^-1 K L^-T` at its eigenvalue. Each
//! complex pair `lambda = sigma +- i omega_d` gives one mode: damped natural frequency
//! `omega_d / 2 pi` (Hz), logarithmic decrement `-2 pi sigma / omega_d`, and the mode shape.
//! Real eigenvalues (overdamped motion) and rigid-body zero modes (see
//! [`rigid_body_modes`]) are left out. At speed, the rigid tilting of a free rotor turns
//! into a forward nutation mode at `Omega I_p / I_d`, which is reported like any other mode.
//!
//! Whirl direction: with the shape `(X, Y)` of the translations (`x = Re(X e^{i omega t})`),
//! the forward (co-rotating, from +x towards +y) circular component is `(X + i Y) / 2` and the
//! backward one `(X - i Y) / 2`. A mode whirls forward when `sum |X + i Y|^2 > sum |X - i Y|^2`
//! over all nodes. The two members of a degenerate pair (isotropic supports at zero speed) are
//! replaced by their circular forward and backward combinations.
//!
//! The axial DOF is decoupled from the lateral motion and is not part of this analysis.

use faer::linalg::evd::EvdError;
use faer::{Accum, Col, ColRef, Mat, MatRef, Par, c64, unzip, zip};

use super::assembly::{DOF_PER_NODE, Rotor};
use super::reduction::{ReducedRotor, cholesky_inverse_factor, generalized_symmetric_eigen};
use crate::SimError;

/// A rigid-body mode's double root of the state matrix lies at `~ sqrt(eps) omega_max`
/// (1.5e-8 omega_max, round-off); roots below `RIGID_BODY_TOLERANCE omega_max` may be left
/// out as rigid-body modes, and only as many as the supports leave free (see
/// [`rigid_body_modes`]). The nutation of a free rotor at speed is above this and reported.
pub const RIGID_BODY_TOLERANCE: f64 = 1e-5;

/// Number of rigid-body modes of the lateral motion on the linear bearings at `speed` (rad/s):
/// `4 - rank(R^T K_b R)`, where `R` holds the four rigid motions (translations in x and y,
/// rotations about x and y through the centre of mass) that the free shaft's stiffness does not
/// resist, and `K_b` the symmetric part of the bearings' stiffness. This is exact and does not
/// depend on how stiff or light the shaft is.
pub fn rigid_body_modes(rotor: &Rotor, speed: f64) -> Result<usize, SimError> {
    let zc = rotor.center_of_mass();
    let mut q = Mat::<f64>::zeros(4, 4);
    for b in rotor.bearings() {
        let z = rotor.node_positions()[usize::from(b.node.0)] - zc;
        let (k, _) = b.coefficients(speed);
        let ks = [
            [k[0][0], 0.5 * (k[0][1] + k[1][0])],
            [0.5 * (k[0][1] + k[1][0]), k[1][1]],
        ];
        // (x, y) of the node for the rigid motions [x-trans, y-trans, rot y, rot x]:
        // rotation about y moves x by z, rotation about x moves y by -z.
        let disp = [[1.0, 0.0], [0.0, 1.0], [z, 0.0], [0.0, -z]];
        for i in 0..4 {
            for j in 0..4 {
                let mut v = 0.0;
                for r in 0..2 {
                    for c in 0..2 {
                        v += disp[i][r] * ks[r][c] * disp[j][c];
                    }
                }
                q[(i, j)] += v;
            }
        }
        // Tilt stiffness acts on the rotations (theta_y for rot y, theta_x for rot x).
        q[(2, 2)] += b.tilt_stiffness;
        q[(3, 3)] += b.tilt_stiffness;
    }
    // Scale rotations by the rotor length so all entries are N/m.
    let len = rotor.node_positions().last().copied().unwrap_or(1.0);
    let sc = [1.0, 1.0, 1.0 / len, 1.0 / len];
    let qs = Mat::from_fn(4, 4, |i, j| sc[i] * q[(i, j)] * sc[j]);
    let ev = qs
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|e| SimError::Numerics(format!("rigid-body check failed: {e:?}")))?;
    let top = ev.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if top == 0.0 {
        return Ok(4);
    }
    Ok(ev.iter().filter(|&&v| v <= 1e-12 * top).count())
}

/// Two modes whose frequencies differ by less than this fraction are a degenerate pair.
const DEGENERATE_PAIR: f64 = 1e-5;

/// How the lateral model is condensed before the eigen-solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reduction {
    /// No reduction: the state matrix has `8 n_nodes` rows (exact, slow for fine meshes).
    Full,
    /// Craig-Bampton with the bearing nodes as boundary and this many fixed-interface modes
    /// (see [`ReducedRotor::craig_bampton`]).
    CraigBampton {
        /// Fixed-interface modes kept.
        interior_modes: usize,
    },
}

/// Options of the modal analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalOptions {
    /// Number of modes to report per speed (lowest damped frequencies first).
    pub modes: usize,
    /// Model condensation.
    pub reduction: Reduction,
}

impl ModalOptions {
    /// `modes` modes per speed with a Craig-Bampton reduction keeping `4 modes + 24`
    /// fixed-interface modes: the reported frequencies then agree with [`Reduction::Full`] to
    /// better than 1e-6 relative on the test rotors (see `host-sim/tests/host/rotor_modal.rs`).
    pub fn new(modes: usize) -> Self {
        Self {
            modes,
            reduction: Reduction::CraigBampton {
                interior_modes: 4 * modes + 24,
            },
        }
    }
}

impl Default for ModalOptions {
    /// Eight modes, default reduction ([`ModalOptions::new`]).
    fn default() -> Self {
        Self::new(8)
    }
}

/// Whirl direction of a mode relative to the spin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// The orbit turns with the spin (from +x towards +y).
    Forward,
    /// The orbit turns against the spin.
    Backward,
}

/// One damped mode at one speed.
#[derive(Clone, Debug)]
pub struct Mode {
    /// Eigenvalue `lambda = sigma + i omega_d`, 1/s (`omega_d > 0`).
    pub eigenvalue: c64,
    /// Damped natural frequency `omega_d / 2 pi`, Hz.
    pub frequency_hz: f64,
    /// Logarithmic decrement `-2 pi sigma / omega_d`, dimensionless (positive: stable).
    pub log_dec: f64,
    /// Damping ratio `-sigma / |lambda|`, dimensionless.
    pub damping_ratio: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Fraction of the translational motion in the forward circular component, 0..=1.
    pub forward_fraction: f64,
    /// Mode shape per node, `(x, y, theta_x, theta_y)`, scaled so that the largest
    /// translation is 1 (real).
    pub shape: Vec<[c64; 4]>,
}

/// Modes at one speed.
#[derive(Clone, Debug)]
pub struct ModalResult {
    /// Spin speed, rad/s.
    pub speed: f64,
    /// Modes sorted by frequency, rigid-body and overdamped modes left out.
    pub modes: Vec<Mode>,
    /// Number of rigid-body modes ([`rigid_body_modes`]); their zero roots are left out.
    pub rigid_body_modes: usize,
}

/// Reusable solver: the reduction and the mass factor are computed once, then
/// [`ModalSolver::solve`] is called per speed.
#[derive(Clone, Debug)]
pub struct ModalSolver<'r> {
    rotor: &'r Rotor,
    reduced: ReducedRotor,
    options: ModalOptions,
    /// Reduced indices of the DOF the bearings act on (lateral, in the order of `w_b`).
    bearing_dofs: Vec<usize>,
    /// Columns of `L^-1` at `bearing_dofs`: `L^-1 K_b L^-T = W_b K_bb W_b^T`.
    w_b: Mat<f64>,
    /// `L^-1 K L^-T` of the free rotor, lateral.
    k_free: Mat<f64>,
    /// `L^-1 G L^-T`, lateral.
    g: Mat<f64>,
    /// Lateral rows of the basis times `L^-T`: physical shape from unit-mass coordinates.
    shape_map: Mat<f64>,
}

impl<'r> ModalSolver<'r> {
    /// Prepares the solver for `rotor`.
    pub fn new(rotor: &'r Rotor, options: &ModalOptions) -> Result<Self, SimError> {
        let reduced = match options.reduction {
            Reduction::Full => ReducedRotor::full(rotor),
            Reduction::CraigBampton { interior_modes } => {
                let nodes: Vec<_> = rotor.bearings().iter().map(|b| b.node).collect();
                ReducedRotor::craig_bampton(rotor, &nodes, interior_modes)?
            }
        };
        let lateral: Vec<usize> = (0..reduced.n_reduced())
            .filter(|&i| i != reduced.axial_index())
            .collect();
        let sub = |a: MatRef<'_, f64>| select(a, &lateral, &lateral);
        let l_inv = cholesky_inverse_factor(sub(reduced.mass()).as_ref())?;
        let k_free = &l_inv * sub(reduced.stiffness()) * l_inv.transpose();
        let g = &l_inv * sub(reduced.gyroscopic()) * l_inv.transpose();
        let nl = rotor.n_lateral_dof();
        let all_lateral: Vec<usize> = (0..nl).collect();
        let t_lat = select(reduced.basis(), &all_lateral, &lateral);
        let shape_map = t_lat * l_inv.transpose();
        // Lateral DOF of the bearing nodes (the axial one is left out of this analysis).
        let mut bearing_dofs: Vec<usize> = Vec::new();
        for b in rotor.bearings() {
            // A bearing off the boundary is reported by `add_bearings_into` in `solve`.
            if let Some(dofs) = reduced.node_dofs(b.node) {
                bearing_dofs.extend(dofs);
            }
        }
        bearing_dofs.sort_unstable();
        bearing_dofs.dedup();
        let position = |r: usize| lateral.iter().position(|&l| l == r);
        let w_cols: Vec<usize> = bearing_dofs.iter().filter_map(|&r| position(r)).collect();
        let all_rows: Vec<usize> = (0..lateral.len()).collect();
        let w_b = select(l_inv.as_ref(), &all_rows, &w_cols);
        Ok(Self {
            rotor,
            reduced,
            options: *options,
            bearing_dofs,
            w_b,
            k_free,
            g,
            shape_map,
        })
    }

    /// The reduced model used.
    pub fn reduced(&self) -> &ReducedRotor {
        &self.reduced
    }

    /// Damped modes at `speed` (rad/s).
    pub fn solve(&self, speed: f64) -> Result<ModalResult, SimError> {
        let nr = self.reduced.n_reduced();
        let mut kb = Mat::<f64>::zeros(nr, nr);
        let mut cb = Mat::<f64>::zeros(nr, nr);
        self.reduced
            .add_bearings_into(self.rotor, speed, kb.as_mut(), cb.as_mut())?;
        // The bearings act on `bearing_dofs` only, so `L^-1 K_b L^-T = W_b K_bb W_b^T`.
        let bd = &self.bearing_dofs;
        let w = self.w_b.as_ref();
        let k = &self.k_free + congruence(w, select(kb.as_ref(), bd, bd).as_ref());
        let c = congruence(w, select(cb.as_ref(), bd, bd).as_ref()) + speed * &self.g;
        let n = k.nrows();
        let (a, w_s) = state_matrix(&k, &c);
        let s = eigenvalues_sequential(a.as_ref()).map_err(|e| {
            SimError::Numerics(format!(
                "damped eigen-solution failed at {:.1} rpm: {e:?}",
                crate::units::rpm(speed)
            ))
        })?;
        let rigid = rigid_body_modes(self.rotor, speed)?;
        // Drop the 2 x rigid state eigenvalues of smallest |lambda| (a double zero root per
        // rigid-body DOF), as long as they are below the tolerance.
        let mut order: Vec<usize> = (0..2 * n).collect();
        order.sort_by(|&a, &b| s[a].norm().total_cmp(&s[b].norm()));
        let mut dropped = vec![false; 2 * n];
        for &i in order.iter().take(2 * rigid) {
            if s[i].norm() <= RIGID_BODY_TOLERANCE * w_s {
                dropped[i] = true;
            }
        }
        let mut modes: Vec<c64> = (0..2 * n)
            .filter(|&i| !dropped[i] && s[i].im > 0.0)
            .map(|i| s[i])
            .collect();
        modes.sort_by(|a, b| a.im.total_cmp(&b.im));
        // Refine isolated eigenvalues. Members of a degenerate pair keep the solver's value:
        // a semisimple double root is well conditioned, but its eigenvectors are not (any
        // basis of the plane).
        let isolated: Vec<bool> = (0..modes.len())
            .map(|j| {
                let near = |o: usize| {
                    let (a, b) = (modes[j].im, modes[o].im);
                    (a - b).abs() <= DEGENERATE_PAIR * a.abs().max(b.abs())
                };
                let before = j > 0 && near(j - 1);
                let after = j + 1 < modes.len() && near(j + 1);
                !before && !after
            })
            .collect();
        modes.truncate(self.options.modes);
        // Displacement parts of the eigenvectors of the kept modes, real and imaginary parts.
        let m = modes.len();
        let mut p_re = Mat::<f64>::zeros(n, m);
        let mut p_im = Mat::<f64>::zeros(n, m);
        for (j, &lambda) in modes.iter().enumerate() {
            let p = null_vector(lambda, &k, &c, j);
            zip!(p_re.col_mut(j), p_im.col_mut(j), p.as_ref())
                .for_each(|unzip!(r, i, z)| (*r, *i) = (z.re, z.im));
        }
        for (j, lambda) in modes.iter_mut().enumerate() {
            if isolated[j] {
                *lambda = refine(*lambda, p_re.col(j), p_im.col(j), &k, &c);
            }
        }
        let (q_re, q_im) = (
            mul(self.shape_map.as_ref(), p_re.as_ref()),
            mul(self.shape_map.as_ref(), p_im.as_ref()),
        );
        let mut out: Vec<Mode> = modes
            .iter()
            .enumerate()
            .map(|(j, &lambda)| Self::mode(lambda, q_re.col(j), q_im.col(j)))
            .collect();
        circularize_degenerate_pairs(&mut out);
        Ok(ModalResult {
            speed,
            modes: out,
            rigid_body_modes: rigid,
        })
    }

    /// The mode of eigenvalue `lambda` with the physical lateral shape `q_re + i q_im`.
    fn mode(lambda: c64, q_re: ColRef<'_, f64>, q_im: ColRef<'_, f64>) -> Mode {
        let nodes = q_re.nrows() / DOF_PER_NODE;
        let mut shape: Vec<[c64; 4]> = (0..nodes)
            .map(|nd| {
                core::array::from_fn(|d| {
                    let r = DOF_PER_NODE * nd + d;
                    c64::new(q_re[r], q_im[r])
                })
            })
            .collect();
        normalize(&mut shape);
        let mut mode = Mode {
            eigenvalue: lambda,
            frequency_hz: lambda.im / core::f64::consts::TAU,
            log_dec: -core::f64::consts::TAU * lambda.re / lambda.im,
            damping_ratio: -lambda.re / lambda.norm(),
            whirl: Whirl::Forward,
            forward_fraction: 0.5,
            shape,
        };
        classify(&mut mode);
        mode
    }
}

/// `a[rows, cols]`.
fn select(a: MatRef<'_, f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// `a b`, on the calling thread.
fn mul(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(a.nrows(), b.ncols());
    faer::linalg::matmul::matmul(out.as_mut(), Accum::Replace, a, b, 1.0, Par::Seq);
    out
}

/// `w a w^T`, on the calling thread.
fn congruence(w: MatRef<'_, f64>, a: MatRef<'_, f64>) -> Mat<f64> {
    mul(mul(w, a).as_ref(), w.transpose())
}

/// First-order state matrix of `q'' + C q' + K q = 0` (unit-mass coordinates, or `K`, `C`
/// premultiplied by `M⁻¹`) and its frequency scale `w_s`.
///
/// State z = [q; q' / w_s] with w_s ~ the highest natural frequency: both blocks of the state
/// matrix then scale like w_s instead of I and w_s², which keeps the round-off of the low
/// eigenvalues at ~eps w_s instead of ~eps w_s².
pub(crate) fn state_matrix(k: &Mat<f64>, c: &Mat<f64>) -> (Mat<f64>, f64) {
    let n = k.nrows();
    let w_s = (0..n)
        .map(|i| k[(i, i)].abs())
        .fold(0.0, f64::max)
        .sqrt()
        .max(1.0);
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = w_s;
        for j in 0..n {
            a[(n + i, j)] = -k[(i, j)] / w_s;
            a[(n + i, n + j)] = -c[(i, j)];
        }
    }
    (a, w_s)
}

/// Eigenvalues of a real square matrix (faer's real Schur form), on the calling thread.
///
/// `Mat::eigenvalues` and `Mat::eigen` use faer's global parallelism (rayon over all cores):
/// at the state-matrix sizes of the modal analysis (~128) the threads cost more than they
/// save, about twice the single-threaded time on two cores, and more when the cores are busy.
/// Same algorithm and parameters otherwise; the eigenvalues are those of `Mat::eigen`, without
/// the Schur vectors and the back-substitution for all `n` eigenvectors, which cost about a
/// third more when only the few reported modes need one (see [`null_vector`]).
fn eigenvalues_sequential(a: MatRef<'_, f64>) -> Result<Vec<c64>, EvdError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self, ComputeEigenvectors};
    let n = a.nrows();
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let scratch = evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::No,
        Par::Seq,
        Default::default(),
    );
    evd::evd_real(
        a,
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        None,
        Par::Seq,
        MemStack::new(&mut MemBuffer::new(scratch)),
        Default::default(),
    )?;
    let (s_re, s_im) = (s_re.column_vector(), s_im.column_vector());
    Ok((0..n).map(|j| c64::new(s_re[j], s_im[j])).collect())
}

/// Unit null vector `p` of `Q(lambda) = lambda^2 I + lambda C + K` (unit-mass coordinates):
/// the displacement part of the state matrix's eigenvector `[p; lambda p / w_s]` for its
/// eigenvalue `lambda`, by inverse iteration (two steps) with an LU factor of `Q(lambda)`.
///
/// `lambda` is a computed eigenvalue, so `Q(lambda)` is singular up to round-off: one step
/// amplifies the start vector's component along the eigenvector over the others by about
/// (distance to the next eigenvalue) / (error of `lambda`), and the second step removes what
/// is left of the others. The error that remains is that of the LU solve, backward stable for
/// the quadratic problem itself. Different
/// `seed`s give different start vectors, so the two members of a degenerate pair (the same
/// `lambda` to round-off) get two independent vectors spanning their plane.
fn null_vector(lambda: c64, k: &Mat<f64>, c: &Mat<f64>, seed: usize) -> Col<c64> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::lu::partial_pivoting::{factor, solve};
    let n = k.nrows();
    // Deterministic start vector with generic (pseudo-random) entries in [0.5, 1.5).
    let mut state = 0x9e37_79b9_7f4a_7c15_u64 ^ (seed as u64).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let start = Col::<c64>::from_fn(n, |_| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        c64::new(0.5 + (state >> 11) as f64 / (1u64 << 53) as f64, 0.0)
    });
    let unit = |x: &mut Col<c64>| {
        let norm = x.norm_l2();
        let ok = norm.is_finite() && norm > 0.0;
        if ok {
            zip!(x.as_mut()).for_each(|unzip!(z)| *z /= norm);
        }
        ok
    };
    let mut shift = lambda;
    for _ in 0..3 {
        let mut q = Mat::<c64>::zeros(n, n);
        zip!(q.as_mut(), k.as_ref(), c.as_ref())
            .for_each(|unzip!(q, k, c)| *q = c64::new(*k + shift.re * *c, shift.im * *c));
        let l2 = shift * shift;
        for i in 0..n {
            q[(i, i)] += l2;
        }
        let mut perm = vec![0usize; n];
        let mut perm_inv = vec![0usize; n];
        let mut buf = MemBuffer::new(
            factor::lu_in_place_scratch::<usize, c64>(n, n, Par::Seq, Default::default())
                .or(solve::solve_in_place_scratch::<usize, c64>(n, 1, Par::Seq)),
        );
        let stack = MemStack::new(&mut buf);
        let (_, perm) = factor::lu_in_place(
            q.as_mut(),
            &mut perm,
            &mut perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        let mut x = start.clone();
        let mut ok = true;
        for _ in 0..2 {
            solve::solve_in_place(
                q.as_ref(),
                q.as_ref(),
                perm,
                x.as_mat_mut(),
                Par::Seq,
                stack,
            );
            ok = ok && unit(&mut x);
        }
        if ok {
            return x;
        }
        // An exactly singular pivot (the eigenvalue exact in floating point): move the shift
        // by a few ulps of |lambda| and factor again.
        shift += c64::new(
            0.0,
            8.0 * f64::EPSILON * lambda.norm().max(f64::MIN_POSITIVE),
        );
    }
    let mut x = start;
    unit(&mut x);
    x
}

/// Refines an eigenvalue of the state matrix with the Rayleigh functional of its displacement
/// part `p` (unit-mass coordinates): the root nearest `lambda` of
/// `(p^H p) l^2 + (p^H C p) l + p^H K p = 0`.
///
/// The first-order form spreads round-off like `eps omega_max^2 / omega` over the low modes
/// (2e-4 relative on a cantilever with a very light shaft); for the nearly Hermitian
/// rotor problem (`M`, `K` symmetric, `G` skew, light damping) the Rayleigh functional is
/// stationary, so its error is of the order of the squared eigenvector error.
fn refine(
    lambda: c64,
    p_re: ColRef<'_, f64>,
    p_im: ColRef<'_, f64>,
    k: &Mat<f64>,
    c: &Mat<f64>,
) -> c64 {
    // p^H A p for real A and p = p_re + i p_im.
    let form = |m: &Mat<f64>| {
        let (ar, ai) = (m * p_re, m * p_im);
        let (rr, ii) = (p_re.transpose() * &ar, p_im.transpose() * &ai);
        let (ri, ir) = (p_re.transpose() * &ai, p_im.transpose() * &ar);
        c64::new(rr + ii, ri - ir)
    };
    let a = p_re.squared_norm_l2() + p_im.squared_norm_l2();
    let (b, cc) = (form(c), form(k));
    if a.is_nan() || a <= 0.0 {
        return lambda;
    }
    let disc = (b * b - cc * (4.0 * a)).sqrt();
    let r1 = (-b + disc) / (2.0 * a);
    let r2 = (-b - disc) / (2.0 * a);
    let best = if (r1 - lambda).norm() <= (r2 - lambda).norm() {
        r1
    } else {
        r2
    };
    // Keep the solver's value if the functional is far off (defective or clustered modes).
    if best.is_finite() && (best - lambda).norm() <= 1e-3 * lambda.norm() {
        best
    } else {
        lambda
    }
}

/// Forward and backward content `(sum |X + iY|^2, sum |X - iY|^2)` of a shape.
fn whirl_content(shape: &[[c64; 4]]) -> (f64, f64) {
    let i = c64::new(0.0, 1.0);
    shape.iter().fold((0.0, 0.0), |(f, b), n| {
        (
            f + (n[0] + i * n[1]).norm_sqr(),
            b + (n[0] - i * n[1]).norm_sqr(),
        )
    })
}

/// Sets `whirl` and `forward_fraction` from the shape.
fn classify(mode: &mut Mode) {
    let (fw, bw) = whirl_content(&mode.shape);
    mode.forward_fraction = if fw + bw > 0.0 { fw / (fw + bw) } else { 0.5 };
    mode.whirl = if fw > bw {
        Whirl::Forward
    } else {
        Whirl::Backward
    };
}

/// Scales a shape so that its largest translation is 1 (real).
fn normalize(shape: &mut [[c64; 4]]) {
    let mut big = c64::new(0.0, 0.0);
    for n in shape.iter() {
        for z in &n[..2] {
            if z.norm() > big.norm() {
                big = *z;
            }
        }
    }
    if big.norm() > 0.0 {
        let inv = c64::new(1.0, 0.0) / big;
        for n in shape.iter_mut() {
            for z in n.iter_mut() {
                *z *= inv;
            }
        }
    }
}

/// A degenerate pair (equal frequencies: isotropic supports at zero speed, or a mode without
/// gyroscopic coupling such as a disk at mid-span) spans a plane in which the solver returns
/// any basis. Replace it by the combinations with the most forward and the most backward
/// content, i.e. the circular forward and backward modes, so labels and tracking are defined.
fn circularize_degenerate_pairs(modes: &mut [Mode]) {
    let i = c64::new(0.0, 1.0);
    let mut k = 0;
    while k + 1 < modes.len() {
        let (a, b) = (modes[k].frequency_hz, modes[k + 1].frequency_hz);
        if (b - a).abs() > DEGENERATE_PAIR * a.abs().max(b.abs()) {
            k += 1;
            continue;
        }
        // Hermitian 2x2 forms of the forward content F and the total content T = F + B in the
        // basis (u, v) of the pair; maximise and minimise c^H F c / c^H T c.
        let (u, v) = (&modes[k].shape, &modes[k + 1].shape);
        let mut f = [[c64::new(0.0, 0.0); 2]; 2];
        let mut t = [[c64::new(0.0, 0.0); 2]; 2];
        for (nu, nv) in u.iter().zip(v.iter()) {
            let fp = [nu[0] + i * nu[1], nv[0] + i * nv[1]];
            let bp = [nu[0] - i * nu[1], nv[0] - i * nv[1]];
            for r in 0..2 {
                for c in 0..2 {
                    f[r][c] += fp[r].conj() * fp[c];
                    t[r][c] += fp[r].conj() * fp[c] + bp[r].conj() * bp[c];
                }
            }
        }
        // det(F - mu T) = 0: a mu^2 + b mu + c = 0 with real a, b, c.
        let det = |m: &[[c64; 2]; 2]| (m[0][0] * m[1][1] - m[0][1] * m[1][0]).re;
        let qa = det(&t);
        let qb =
            -(f[0][0] * t[1][1] + f[1][1] * t[0][0] - f[0][1] * t[1][0] - f[1][0] * t[0][1]).re;
        let qc = det(&f);
        let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
        if qa.abs() < f64::MIN_POSITIVE {
            k += 2;
            continue;
        }
        let combos: Vec<[c64; 2]> = [(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)]
            .iter()
            .map(|&mu| {
                let m = [
                    [f[0][0] - t[0][0] * mu, f[0][1] - t[0][1] * mu],
                    [f[1][0] - t[1][0] * mu, f[1][1] - t[1][1] * mu],
                ];
                // A null vector of the singular 2x2 matrix m, from its larger row.
                if m[0][0].norm() + m[0][1].norm() >= m[1][0].norm() + m[1][1].norm() {
                    [m[0][1], -m[0][0]]
                } else {
                    [m[1][1], -m[1][0]]
                }
            })
            .collect();
        let combine = |c: &[c64; 2]| -> Vec<[c64; 4]> {
            u.iter()
                .zip(v.iter())
                .map(|(a, b)| core::array::from_fn(|d| c[0] * a[d] + c[1] * b[d]))
                .collect()
        };
        let (mut fw_shape, mut bw_shape) = (combine(&combos[0]), combine(&combos[1]));
        if whirl_content(&fw_shape).0 + whirl_content(&fw_shape).1 == 0.0
            || whirl_content(&bw_shape).0 + whirl_content(&bw_shape).1 == 0.0
        {
            k += 2;
            continue;
        }
        normalize(&mut fw_shape);
        normalize(&mut bw_shape);
        // The member that already whirls more forward keeps its eigenvalue for the forward mode.
        let (ifw, ibw) = if modes[k].forward_fraction >= modes[k + 1].forward_fraction {
            (k, k + 1)
        } else {
            (k + 1, k)
        };
        modes[ifw].shape = fw_shape;
        modes[ibw].shape = bw_shape;
        classify(&mut modes[ifw]);
        classify(&mut modes[ibw]);
        // Keep the list sorted by frequency with the pair in (lower, higher) order.
        if modes[k].frequency_hz > modes[k + 1].frequency_hz {
            modes.swap(k, k + 1);
        }
        k += 2;
    }
}

/// Damped modes of `rotor` at one `speed` (rad/s).
pub fn modal(rotor: &Rotor, speed: f64, options: &ModalOptions) -> Result<ModalResult, SimError> {
    ModalSolver::new(rotor, options)?.solve(speed)
}

/// Undamped natural frequencies (rad/s, ascending, rigid-body modes as 0) of the non-rotating
/// rotor on the symmetric part of its bearings' stiffness at zero speed, with the lateral DOF
/// in `fixed` (global indices, e.g. from [`Rotor::index`]) held at zero (pinned or clamped
/// supports). Solves `K phi = omega^2 M phi` on the lateral DOF without reduction.
pub fn undamped_frequencies(rotor: &Rotor, fixed: &[usize]) -> Result<Vec<f64>, SimError> {
    let n = rotor.n_dof();
    let mut k = rotor.matrices().stiffness.clone();
    let mut c = Mat::<f64>::zeros(n, n);
    rotor.add_bearings_into(0.0, k.as_mut(), c.as_mut());
    let keep: Vec<usize> = (0..rotor.n_lateral_dof())
        .filter(|d| !fixed.contains(d))
        .collect();
    let m = &rotor.matrices().mass;
    let mk = Mat::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])]);
    let kk = Mat::from_fn(keep.len(), keep.len(), |i, j| {
        0.5 * (k[(keep[i], keep[j])] + k[(keep[j], keep[i])])
    });
    Ok(generalized_symmetric_eigen(mk.as_ref(), kk.as_ref())?.0)
}
