//! Modal reduction of the free rotor: Craig-Bampton (fixed-interface modes plus static
//! constraint modes at the boundary nodes).
//!
//! The boundary nodes (typically the bearing nodes) keep their four physical DOF, so bearing
//! forces, linear or nonlinear, are applied to reduced coordinates without any projection.
//! Rigid-body motion of a free-free rotor is represented exactly: with boundary nodes it lies
//! in the span of the static constraint modes; without boundary nodes the zero-frequency
//! free-free modes are kept among the normal modes.
//!
//! # Indexing convention
//! Reduced coordinates are `[boundary DOF..., modal amplitudes...]`: first the four DOF of
//! each boundary node in increasing node order, then the rotor's axial DOF, then one amplitude
//! per kept fixed-interface mode (lowest frequency first). Physical DOF are recovered with
//! [`ReducedRotor::expand`]: `q = T q_r`.
//!
//! # What the caller provides
//! A built [`Rotor`], the boundary nodes and the number of fixed-interface modes to keep. The
//! reduced matrices are those of the free rotor (no bearings): add bearings at boundary DOF
//! with [`ReducedRotor::reduced_index`] or [`ReducedRotor::add_bearings_into`].

use faer::{Mat, MatMut, MatRef, Side};

use super::assembly::{DOF_PER_NODE, NodeId, Rotor};
use crate::SimError;

/// Reduced model `T^T M T`, `T^T K T`, `T^T G T`, `T^T K_a T` with the basis `T`.
#[derive(Clone, Debug)]
pub struct ReducedRotor {
    basis: Mat<f64>,
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    gyroscopic: Mat<f64>,
    acceleration_stiffness: Mat<f64>,
    boundary_nodes: Vec<NodeId>,
    reduced_of_global: Vec<Option<usize>>,
    axial: usize,
    interior_frequencies: Vec<f64>,
}

impl ReducedRotor {
    /// The unreduced model (`T = I`): every DOF stays physical.
    pub fn full(rotor: &Rotor) -> Self {
        let n = rotor.n_dof();
        let m = rotor.matrices();
        Self {
            basis: Mat::identity(n, n),
            mass: m.mass.clone(),
            stiffness: m.stiffness.clone(),
            gyroscopic: m.gyroscopic.clone(),
            acceleration_stiffness: m.acceleration_stiffness.clone(),
            boundary_nodes: (0..rotor.n_nodes()).map(|i| NodeId(i as u16)).collect(),
            reduced_of_global: (0..n).map(Some).collect(),
            axial: rotor.axial_index(),
            interior_frequencies: Vec::new(),
        }
    }

    /// Craig-Bampton reduction with `boundary` nodes kept physical (all four lateral DOF each,
    /// plus the axial DOF) and the lowest `interior_modes` fixed-interface modes (clamped to the
    /// number of interior DOF).
    pub fn craig_bampton(
        rotor: &Rotor,
        boundary: &[NodeId],
        interior_modes: usize,
    ) -> Result<Self, SimError> {
        let n = rotor.n_dof();
        let mut nodes: Vec<NodeId> = boundary.to_vec();
        nodes.sort();
        nodes.dedup();
        for nd in &nodes {
            if usize::from(nd.0) >= rotor.n_nodes() {
                return Err(SimError::config(
                    "reduction.boundary",
                    format!("node {} out of range", nd.0),
                ));
            }
        }
        let mut is_boundary = vec![false; n];
        let mut b_idx = Vec::new();
        for nd in &nodes {
            for d in rotor.node_dofs(*nd) {
                is_boundary[d] = true;
                b_idx.push(d);
            }
        }
        b_idx.push(rotor.axial_index());
        is_boundary[rotor.axial_index()] = true;
        let i_idx: Vec<usize> = (0..n).filter(|&d| !is_boundary[d]).collect();
        let (nb, ni) = (b_idx.len(), i_idx.len());
        let sys = rotor.matrices();
        let sub = |a: &Mat<f64>, r: &[usize], c: &[usize]| {
            Mat::from_fn(r.len(), c.len(), |i, j| a[(r[i], c[j])])
        };
        let k_ii = sub(&sys.stiffness, &i_idx, &i_idx);
        let m_ii = sub(&sys.mass, &i_idx, &i_idx);
        // Static constraint modes Psi = -K_ii^-1 K_ib.
        let psi = if nodes.is_empty() || ni == 0 {
            Mat::<f64>::zeros(ni, nb)
        } else {
            let k_ib = sub(&sys.stiffness, &i_idx, &b_idx);
            let llt = k_ii.llt(Side::Lower).map_err(|_| {
                SimError::Numerics(
                    "Craig-Bampton reduction: the interior stiffness is singular (the boundary \
                     nodes do not hold the rotor)"
                        .into(),
                )
            })?;
            use faer::linalg::solvers::Solve;
            -llt.solve(&k_ib)
        };
        // Fixed-interface normal modes, mass-normalised.
        let (freqs, phi) = if ni == 0 {
            (Vec::new(), Mat::<f64>::zeros(0, 0))
        } else {
            generalized_symmetric_eigen(m_ii.as_ref(), k_ii.as_ref())?
        };
        let nm = interior_modes.min(ni);
        let nr = nb + nm;
        let mut basis = Mat::<f64>::zeros(n, nr);
        for (c, &g) in b_idx.iter().enumerate() {
            basis[(g, c)] = 1.0;
        }
        for (r, &g) in i_idx.iter().enumerate() {
            for c in 0..nb {
                basis[(g, c)] = psi[(r, c)];
            }
            for m in 0..nm {
                basis[(g, nb + m)] = phi[(r, m)];
            }
        }
        let project = |a: &Mat<f64>| basis.transpose() * a * &basis;
        let mut reduced_of_global = vec![None; n];
        for (c, &g) in b_idx.iter().enumerate() {
            reduced_of_global[g] = Some(c);
        }
        Ok(Self {
            mass: symmetrize(project(&sys.mass)),
            stiffness: symmetrize(project(&sys.stiffness)),
            gyroscopic: project(&sys.gyroscopic),
            acceleration_stiffness: project(&sys.acceleration_stiffness),
            basis,
            boundary_nodes: nodes,
            reduced_of_global,
            axial: nb - 1,
            interior_frequencies: freqs[..nm].to_vec(),
        })
    }

    /// Number of reduced coordinates.
    pub fn n_reduced(&self) -> usize {
        self.basis.ncols()
    }

    /// Basis `T` (`n_dof x n_reduced`), physical `q = T q_r`.
    pub fn basis(&self) -> MatRef<'_, f64> {
        self.basis.as_ref()
    }

    /// Reduced mass matrix `T^T M T`.
    pub fn mass(&self) -> MatRef<'_, f64> {
        self.mass.as_ref()
    }

    /// Reduced stiffness matrix `T^T K T` of the free rotor.
    pub fn stiffness(&self) -> MatRef<'_, f64> {
        self.stiffness.as_ref()
    }

    /// Reduced gyroscopic matrix `T^T G T` (skew-symmetric).
    pub fn gyroscopic(&self) -> MatRef<'_, f64> {
        self.gyroscopic.as_ref()
    }

    /// Reduced angular-acceleration stiffness `T^T K_a T`.
    pub fn acceleration_stiffness(&self) -> MatRef<'_, f64> {
        self.acceleration_stiffness.as_ref()
    }

    /// Boundary nodes (kept physical), sorted.
    pub fn boundary_nodes(&self) -> &[NodeId] {
        &self.boundary_nodes
    }

    /// Reduced index of the axial DOF.
    pub fn axial_index(&self) -> usize {
        self.axial
    }

    /// Natural frequencies of the kept fixed-interface modes, rad/s (empty for [`Self::full`]).
    pub fn interior_frequencies(&self) -> &[f64] {
        &self.interior_frequencies
    }

    /// Reduced index of global DOF `global` if it is a physical (boundary) coordinate.
    pub fn reduced_index(&self, global: usize) -> Option<usize> {
        self.reduced_of_global.get(global).copied().flatten()
    }

    /// Reduced indices of `(x, y, theta_x, theta_y)` of a boundary `node`.
    pub fn node_dofs(&self, node: NodeId) -> Option<[usize; 4]> {
        let base = DOF_PER_NODE * usize::from(node.0);
        let x = self.reduced_index(base)?;
        Some([x, x + 1, x + 2, x + 3])
    }

    /// Physical DOF `T q_r` from reduced coordinates.
    pub fn expand(&self, reduced: &[f64]) -> Vec<f64> {
        let t = &self.basis;
        (0..t.nrows())
            .map(|r| (0..t.ncols()).map(|c| t[(r, c)] * reduced[c]).sum())
            .collect()
    }

    /// Reduced load `T^T f` from a physical load vector.
    pub fn project(&self, load: &[f64]) -> Vec<f64> {
        let t = &self.basis;
        (0..t.ncols())
            .map(|c| (0..t.nrows()).map(|r| t[(r, c)] * load[r]).sum())
            .collect()
    }

    /// Adds the rotor's linear bearings at `speed` (rad/s) into reduced `k` and `c`. Fails if a
    /// bearing sits on a node that is not a boundary node.
    pub fn add_bearings_into(
        &self,
        rotor: &Rotor,
        speed: f64,
        mut k: MatMut<'_, f64>,
        mut c: MatMut<'_, f64>,
    ) -> Result<(), SimError> {
        for (i, b) in rotor.bearings().iter().enumerate() {
            let [x, y, tx, ty] = self.node_dofs(b.node).ok_or_else(|| {
                SimError::config(
                    format!("bearing[{i}].node"),
                    format!(
                        "node {} is not a boundary node of the reduced model",
                        b.node.0
                    ),
                )
            })?;
            let (kb, cb) = b.coefficients(speed);
            let idx = [x, y];
            for r in 0..2 {
                for s in 0..2 {
                    k[(idx[r], idx[s])] += kb[r][s];
                    c[(idx[r], idx[s])] += cb[r][s];
                }
            }
            for t in [tx, ty] {
                k[(t, t)] += b.tilt_stiffness;
                c[(t, t)] += b.tilt_damping;
            }
            k[(self.axial, self.axial)] += b.axial_stiffness;
            c[(self.axial, self.axial)] += b.axial_damping;
        }
        Ok(())
    }
}

/// `(A + A^T) / 2`, removing round-off asymmetry of congruence products.
fn symmetrize(a: Mat<f64>) -> Mat<f64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| 0.5 * (a[(i, j)] + a[(j, i)]))
}

/// Solves `K phi = w^2 M phi` for symmetric `K` and SPD `M`: returns `w` (rad/s, ascending;
/// negative round-off eigenvalues give 0) and the mass-normalised modes as columns.
pub(crate) fn generalized_symmetric_eigen(
    m: MatRef<'_, f64>,
    k: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), SimError> {
    let l_inv = cholesky_inverse_factor(m)?;
    let a = symmetrize(&l_inv * k * l_inv.transpose());
    let (values, vectors) = symmetric_eigen(a.as_ref())?;
    let freqs = values.iter().map(|v| v.max(0.0).sqrt()).collect();
    Ok((freqs, l_inv.transpose() * vectors))
}

/// Eigenvalues (ascending) and orthonormal eigenvectors of a symmetric matrix.
///
/// Always uses faer's implicit QR algorithm on the tridiagonal form: faer 0.23 switches to
/// divide and conquer from dimension 128 on, which lost up to 7 % of the lowest eigenvalue
/// of a 512-DOF Timoshenko beam (eigenvalues-only QR: 1e-12).
pub(crate) fn symmetric_eigen(a: MatRef<'_, f64>) -> Result<(Vec<f64>, Mat<f64>), SimError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self, ComputeEigenvectors, SelfAdjointEvdParams};
    let n = a.nrows();
    let mut params = <SelfAdjointEvdParams as faer::Auto<f64>>::auto();
    params.recursion_threshold = usize::MAX;
    let par = faer::Par::Seq;
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let scratch =
        evd::self_adjoint_evd_scratch::<f64>(n, ComputeEigenvectors::Yes, par, params.into());
    let mut buf = MemBuffer::new(scratch);
    evd::self_adjoint_evd(
        a,
        s.as_mut(),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        params.into(),
    )
    .map_err(|e| SimError::Numerics(format!("symmetric eigen-solution failed: {e:?}")))?;
    let values = (0..n).map(|i| s.column_vector()[i]).collect();
    Ok((values, u))
}

/// `W` with `W M W^T = I` for SPD `M`: `W = L^-1 D`, where `D = diag(M)^(-1/2)` and
/// `D M D = L L^T` (Cholesky). The Jacobi scaling `D` matters: translations (m) and rotations
/// (rad) have inertias many decades apart, and an unscaled factor loses the low frequencies of
/// fine meshes to round-off (`||K|| ||M^-1||` instead of `omega_max^2`).
pub(crate) fn cholesky_inverse_factor(m: MatRef<'_, f64>) -> Result<Mat<f64>, SimError> {
    let n = m.nrows();
    let mut d = vec![0.0; n];
    for (i, di) in d.iter_mut().enumerate() {
        if m[(i, i)].is_nan() || m[(i, i)] <= 0.0 {
            return Err(SimError::Numerics(
                "the mass matrix is not positive definite".into(),
            ));
        }
        *di = 1.0 / m[(i, i)].sqrt();
    }
    let scaled = Mat::from_fn(n, n, |i, j| d[i] * m[(i, j)] * d[j]);
    let llt = scaled
        .llt(Side::Lower)
        .map_err(|_| SimError::Numerics("the mass matrix is not positive definite".into()))?;
    let mut w = Mat::<f64>::from_fn(n, n, |i, j| if i == j { d[i] } else { 0.0 });
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        llt.L(),
        w.as_mut(),
        faer::Par::Seq,
    );
    Ok(w)
}
