//! Damped modal analysis of the rotor on its linear bearings at given spin speeds.
//!
//! At speed `Omega` the lateral equation of motion `M q'' + (C + Omega G) q' + K q = 0` is
//! written in first-order form with the unit-mass coordinates `p = L^T q` (`M = L L^T`):
//!
//! ```text
//! d/dt [p; p'] = [[0, I], [-L^-1 K L^-T, -L^-1 (C + Omega G) L^-T]] [p; p']
//! ```
//!
//! and the general (non-symmetric) eigenproblem of that state matrix is solved with faer. Each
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
use faer::{Mat, MatRef, c64, unzip, zip};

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
    /// better than 1e-6 relative on the test rotors (see `tests/rotor_modal.rs`).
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
    /// Lateral reduced coordinates (the axial one left out).
    lateral: Vec<usize>,
    l_inv: Mat<f64>,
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
        let sub = |a: faer::MatRef<'_, f64>| {
            Mat::from_fn(lateral.len(), lateral.len(), |i, j| {
                a[(lateral[i], lateral[j])]
            })
        };
        let l_inv = cholesky_inverse_factor(sub(reduced.mass()).as_ref())?;
        let k_free = &l_inv * sub(reduced.stiffness()) * l_inv.transpose();
        let g = &l_inv * sub(reduced.gyroscopic()) * l_inv.transpose();
        let nl = rotor.n_lateral_dof();
        let basis = reduced.basis();
        let t_lat = Mat::from_fn(nl, lateral.len(), |i, j| basis[(i, lateral[j])]);
        let shape_map = t_lat * l_inv.transpose();
        Ok(Self {
            rotor,
            reduced,
            options: *options,
            lateral,
            l_inv,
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
        let lat = &self.lateral;
        let n = lat.len();
        let sub = |a: &Mat<f64>| Mat::from_fn(n, n, |i, j| a[(lat[i], lat[j])]);
        let k = &self.k_free + &self.l_inv * sub(&kb) * self.l_inv.transpose();
        let c = &self.l_inv * sub(&cb) * self.l_inv.transpose() + speed * &self.g;
        let (a, w_s) = state_matrix(&k, &c);
        let (s, u) = eigen_sequential(a.as_ref()).map_err(|e| {
            SimError::Numerics(format!(
                "damped eigen-solution failed at {:.1} rpm: {e:?}",
                speed * 60.0 / core::f64::consts::TAU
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
        let mut modes = Vec::new();
        for i in 0..2 * n {
            let lambda = s[i];
            if dropped[i] || lambda.im <= 0.0 {
                continue;
            }
            modes.push((i, lambda));
        }
        modes.sort_by(|a, b| a.1.im.total_cmp(&b.1.im));
        // Refine isolated eigenvalues. Members of a degenerate pair keep the solver's value:
        // a semisimple double root is well conditioned, but its computed eigenvectors are not
        // (any basis of the plane, back-substituted through a near-singular triangle).
        let isolated: Vec<bool> = (0..modes.len())
            .map(|j| {
                let near = |o: usize| {
                    let (a, b) = (modes[j].1.im, modes[o].1.im);
                    (a - b).abs() <= DEGENERATE_PAIR * a.abs().max(b.abs())
                };
                let before = j > 0 && near(j - 1);
                let after = j + 1 < modes.len() && near(j + 1);
                !before && !after
            })
            .collect();
        for (j, m) in modes.iter_mut().enumerate().take(self.options.modes) {
            if isolated[j] {
                m.1 = refine(m.1, &u.col(m.0), &k, &c);
            }
        }
        modes.truncate(self.options.modes);
        let mut out: Vec<Mode> = modes
            .iter()
            .map(|&(col, lambda)| self.mode(lambda, &u.col(col)))
            .collect();
        circularize_degenerate_pairs(&mut out);
        Ok(ModalResult {
            speed,
            modes: out,
            rigid_body_modes: rigid,
        })
    }

    fn mode(&self, lambda: c64, v: &faer::ColRef<'_, c64>) -> Mode {
        let n = self.lateral.len();
        let nl = self.shape_map.nrows();
        let mut q = vec![c64::new(0.0, 0.0); nl];
        for (r, qr) in q.iter_mut().enumerate() {
            let mut acc = c64::new(0.0, 0.0);
            for j in 0..n {
                acc += v[j] * self.shape_map[(r, j)];
            }
            *qr = acc;
        }
        let nodes = nl / DOF_PER_NODE;
        let mut shape: Vec<[c64; 4]> = (0..nodes)
            .map(|nd| core::array::from_fn(|d| q[DOF_PER_NODE * nd + d]))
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

/// Eigenvalues and right eigenvectors (columns) of a real square matrix, on the calling thread.
///
/// `Mat::eigen` uses faer's global parallelism (rayon over all cores): at the state-matrix
/// sizes of the modal analysis (~128) the threads cost more than they save, about twice the
/// single-threaded time on two cores, and more when the cores are busy. Same algorithm and
/// parameters as `Mat::eigen` otherwise.
fn eigen_sequential(a: MatRef<'_, f64>) -> Result<(Vec<c64>, Mat<c64>), EvdError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self, ComputeEigenvectors};
    let n = a.nrows();
    let par = faer::Par::Seq;
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u_real = Mat::<f64>::zeros(n, n);
    let scratch = evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    );
    evd::evd_real(
        a,
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u_real.as_mut()),
        par,
        MemStack::new(&mut MemBuffer::new(scratch)),
        Default::default(),
    )?;
    // A complex pair is stored as (re, im) in two columns: eigenvectors re +- i im.
    let (s_re, s_im) = (s_re.column_vector(), s_im.column_vector());
    let mut s = Vec::with_capacity(n);
    let mut u = Mat::<c64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        if s_im[j] == 0.0 || j + 1 == n {
            s.push(c64::new(s_re[j], s_im[j]));
            zip!(u.col_mut(j), u_real.col(j)).for_each(|unzip!(z, r)| *z = c64::new(*r, 0.0));
            j += 1;
        } else {
            s.push(c64::new(s_re[j], s_im[j]));
            s.push(c64::new(s_re[j], -s_im[j]));
            let (re, im) = (u_real.col(j), u_real.col(j + 1));
            zip!(u.col_mut(j), re, im).for_each(|unzip!(z, r, i)| *z = c64::new(*r, *i));
            zip!(u.col_mut(j + 1), re, im).for_each(|unzip!(z, r, i)| *z = c64::new(*r, -*i));
            j += 2;
        }
    }
    Ok((s, u))
}

/// Refines an eigenvalue of the state matrix with the Rayleigh functional of its displacement
/// part `p` (unit-mass coordinates): the root nearest `lambda` of
/// `(p^H p) l^2 + (p^H C p) l + p^H K p = 0`.
///
/// The first-order form spreads round-off like `eps omega_max^2 / omega` over the low modes
/// (2e-4 relative on a cantilever with a very light shaft); for the nearly Hermitian
/// rotor problem (`M`, `K` symmetric, `G` skew, light damping) the Rayleigh functional is
/// stationary, so its error is of the order of the squared eigenvector error.
fn refine(lambda: c64, v: &faer::ColRef<'_, c64>, k: &Mat<f64>, c: &Mat<f64>) -> c64 {
    let n = k.nrows();
    let (mut a, mut b, mut cc) = (0.0, c64::new(0.0, 0.0), c64::new(0.0, 0.0));
    for i in 0..n {
        a += v[i].norm_sqr();
        let (mut kv, mut cv) = (c64::new(0.0, 0.0), c64::new(0.0, 0.0));
        for j in 0..n {
            kv += v[j] * k[(i, j)];
            cv += v[j] * c[(i, j)];
        }
        b += v[i].conj() * cv;
        cc += v[i].conj() * kv;
    }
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
