//! The energy system's solver: BiCGSTAB preconditioned by a two-level method (a coarse
//! correction on aggregates of unknowns, then an incomplete LU without fill, ILU(0)), on a
//! compressed-row matrix whose pattern is kept between solves, with restarted GMRES and then
//! faer's sparse LU as the fallbacks.
//!
//! The system is an M-matrix (upwind convection and conduction: positive diagonal,
//! non-positive couplings, each row's sum the cell's heat leaving the system, non-negative),
//! so ILU(0) exists and is stable without pivoting, and so does the Galerkin coarse matrix
//! `Pᵀ A P` (`P` the aggregates' indicator). The sparse LU with partial pivoting ILU(0)
//! replaced cost ~0.5 s at the seed's 14 k unknowns (the shaft's surface cells, coupled to a
//! whole row of columns each, fill it in).
//!
//! Measured (`benches/energy.rs`): ILU(0) alone leaves the conduction's smooth modes (the
//! solids, the gap's layers together) to the Krylov solve: GMRES(40) took ~140 iterations
//! at 14 k unknowns and ~320 at a ring's 30 k, most of their time in the orthogonalisation.
//! BiCGSTAB halves the time (no orthogonalisation, ~65 and ~115 iterations of two products
//! each); a coarse level of ~250 aggregates (a dense LU) halved the iterations again, and
//! one of ~n/8 (a sparse LU: a ring's ~2-4 k aggregates) halves them once more (~25 at
//! 30 k). The coarse correction's `A z` is `(A P) y`, `A P` kept with the factors (a row's
//! couplings summed by aggregate: a fraction of a product). A downwind order of the
//! unknowns did not change ILU(0)'s iterations (143 either way: the assembly's order
//! already follows the rotation), nor did a reverse Cuthill-McKee order help (143 against
//! 120 before the reference shift).
//!
//! The preconditioner is kept between solves while its iterations stay within a quarter
//! of those it took fresh (a run-up's next update, a Picard iterate: the matrix changed a
//! little); BiCGSTAB still meets the tolerance on the current matrix.
//!
//! The pattern (the rows' sorted columns, structurally symmetric) is rebuilt only when an
//! assembly has an entry outside it: a layer's flow turning between two iterates (its
//! convection changing rows) stays in it. (With the assembly's exact pattern, the
//! alternating iterates of the bench rebuilt it, and re-ordered, every solve: 15-40 ms.)

use crate::SimError;
use faer::Mat;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Lu;
use faer::sparse::{SparseColMat, Triplet};

mod krylov;
use krylov::norm;

/// Relative residual of the Krylov solve: `‖b − A x‖₂ ≤ TOL ‖b‖₂`.
const TOL: f64 = 1e-12;
/// Krylov vectors before a restart.
const RESTART: usize = 40;
/// Unknowns per aggregate of the coarse level, at least (its sparse LU is cheap; more
/// aggregates take fewer iterations: at a ring's 30 k unknowns ~250 of them took ~50, ~2000
/// ~25, ~4000 ~20).
const PER_AGGREGATE: usize = 8;
/// Iterations before the direct solve takes over.
const MAX_ITERATIONS: usize = 600;

/// A reusable solver of the energy system: keep one between the solves of a fixed-point
/// iteration or of a run-up (the matrix's pattern, the preconditioner and the work vectors
/// are kept; a new pattern is detected and rebuilt).
///
/// The preconditioner (the incomplete factors and the coarse level's LU) is kept from one
/// solve to the next while the iterations it takes stay near those it took when it was
/// factored (the matrix changed little: a Picard iterate, the next step of a run-up); it is
/// factored again when they grow, when BiCGSTAB fails with it, or each solve after
/// [`EnergySolver::set_reuse`]`(false)`. A stale preconditioner is still a fixed
/// approximation of the inverse: the solve meets the same tolerance on the current matrix.
#[derive(Clone, Debug, Default)]
pub struct EnergySolver {
    n: usize,
    /// Row starts (CSR), `n + 1`.
    row_ptr: Vec<usize>,
    /// Columns, sorted within each row.
    col: Vec<u32>,
    /// The diagonal's position in each row.
    diag: Vec<usize>,
    /// Where each assembled entry lands.
    slot: Vec<usize>,
    /// The (row, column) of each assembled entry the slots were found for: an assembly
    /// with the same sequence fills the matrix without searching.
    slotted: Vec<(u32, u32)>,
    /// The solver's order: unknown `u` is row `inv[u]` (`perm[inv[u]] = u`). The assembly's
    /// own order for now (film columns layer by layer along the rotation, grooves, shaft,
    /// shell): reverse Cuthill-McKee and downwind orders were measured no better for
    /// ILU(0).
    perm: Vec<usize>,
    /// Its inverse.
    inv: Vec<usize>,
    /// Values of the matrix.
    val: Vec<f64>,
    /// Its incomplete factors (L unit lower, U upper: the matrix's pattern).
    ilu: Vec<f64>,
    /// The inverse of U's diagonal.
    dinv: Vec<f64>,
    /// The coarse level: each unknown's aggregate (solver order), empty without one.
    agg: Vec<usize>,
    /// Aggregates.
    nc: usize,
    /// Whether the coarse factorisation succeeded (else ILU(0) alone).
    coarse_ok: bool,
    /// The sparse LU (faer) of the coarse matrix `Pᵀ A P` (`P` the aggregates' indicator).
    coarse_lu: Option<Lu<usize, f64>>,
    /// `A P` (CSR, `n × nc`: each row's couplings summed by aggregate), of the values the
    /// preconditioner was factored from.
    ap_ptr: Vec<usize>,
    /// Its columns (aggregates).
    ap_col: Vec<u32>,
    /// Its values.
    ap_val: Vec<f64>,
    /// Whether the preconditioner holds factors of this pattern.
    factored: bool,
    /// Iterations of the last solve with freshly factored preconditioner.
    fresh_iterations: usize,
    /// Factor the preconditioner each solve (no reuse).
    no_reuse: bool,
    /// Krylov basis, `(RESTART + 1) · n`.
    basis: Vec<f64>,
    /// Work vectors of BiCGSTAB, `7 n`.
    work: Vec<f64>,
    /// The coarse level's work vector, `nc`.
    cwork: Vec<f64>,
    /// Statistics of the last solve.
    last: SolveStats,
    /// Patterns built (a new one each time the assembly's entries moved).
    patterns: usize,
    /// Preconditioners factored.
    factorisations: usize,
}

/// What the last solve did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveStats {
    /// Krylov iterations.
    pub iterations: usize,
    /// Its final relative residual `‖b − A x‖₂ / ‖b‖₂`.
    pub residual: f64,
    /// Whether the direct solve took over.
    pub direct: bool,
    /// Whether the preconditioner was factored for this solve (else kept from an earlier
    /// one).
    pub fresh: bool,
}

impl EnergySolver {
    /// A solver with no pattern yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// What the last solve did.
    pub fn stats(&self) -> SolveStats {
        self.last
    }

    /// Patterns built so far.
    pub fn patterns(&self) -> usize {
        self.patterns
    }

    /// Preconditioners factored so far.
    pub fn factorisations(&self) -> usize {
        self.factorisations
    }

    /// Whether the preconditioner may be kept between solves (the default) or is factored
    /// for each.
    pub fn set_reuse(&mut self, reuse: bool) {
        self.no_reuse = !reuse;
    }

    /// Points each of `entries` at its place in the kept pattern; false (a new pattern is
    /// needed) if one has none. The pattern is structurally symmetric, so a flow that turns
    /// between two assemblies (a layer's convection changing side with the viscosity
    /// profile) stays in it.
    fn reslot(&mut self, n: usize, entries: &[Triplet<usize, usize, f64>]) -> bool {
        self.slotted.clear();
        if self.n != n || self.row_ptr.len() != n + 1 {
            return false;
        }
        self.slot.resize(entries.len(), 0);
        for (e, s) in entries.iter().zip(self.slot.iter_mut()) {
            if e.row >= n || e.col >= n {
                return false;
            }
            let r = self.inv[e.row];
            let (a, b) = (self.row_ptr[r], self.row_ptr[r + 1]);
            match self.col[a..b].binary_search(&(self.inv[e.col] as u32)) {
                Ok(k) => *s = a + k,
                Err(_) => return false,
            }
        }
        self.slotted
            .extend(entries.iter().map(|e| (e.row as u32, e.col as u32)));
        true
    }

    /// Builds the pattern of `entries` in the assembly's order and the coarse level's
    /// aggregates (of the current values: the couplings' strengths).
    fn build(&mut self, n: usize, entries: &[Triplet<usize, usize, f64>]) -> Result<(), SimError> {
        if n > u32::MAX as usize {
            return Err(SimError::Numerics(format!(
                "energy system: {n} unknowns are too many"
            )));
        }
        self.perm = (0..n).collect();
        self.inv = (0..n).collect();
        self.build_in_order(n, entries)?;
        self.agg.clear();
        self.nc = 0;
        self.factored = false;
        self.fill(entries);
        (self.agg, self.nc) = aggregate(
            n,
            &self.row_ptr,
            &self.col,
            &self.val,
            (n / PER_AGGREGATE).max(1),
        );
        Ok(())
    }

    /// The coarse matrix of the current values, factored, and `A P`; false (and no coarse
    /// level) if a pivot is not positive and finite.
    fn factor_coarse(&mut self) -> bool {
        let nc = self.nc;
        self.coarse_ok = false;
        if nc == 0 {
            return false;
        }
        // A P, row by row (a row's few aggregates merged by a linear search).
        self.ap_ptr.clear();
        self.ap_col.clear();
        self.ap_val.clear();
        self.ap_ptr.push(0);
        for i in 0..self.n {
            let start = self.ap_col.len();
            for p in self.row_ptr[i]..self.row_ptr[i + 1] {
                let g = self.agg[self.col[p] as usize] as u32;
                match self.ap_col[start..].iter().position(|&c| c == g) {
                    Some(k) => self.ap_val[start + k] += self.val[p],
                    None => {
                        self.ap_col.push(g);
                        self.ap_val.push(self.val[p]);
                    }
                }
            }
            self.ap_ptr.push(self.ap_col.len());
        }
        self.coarse_lu = None;
        let mut t = Vec::with_capacity(self.ap_col.len());
        for i in 0..self.n {
            let g = self.agg[i];
            for p in self.ap_ptr[i]..self.ap_ptr[i + 1] {
                t.push(Triplet::new(g, self.ap_col[p] as usize, self.ap_val[p]));
            }
        }
        let Ok(m) = SparseColMat::<usize, f64>::try_new_from_triplets(nc, nc, &t) else {
            return false;
        };
        match m.sp_lu() {
            Ok(lu) => self.coarse_lu = Some(lu),
            Err(_) => return false,
        }
        self.cwork.resize(nc, 0.0);
        self.coarse_ok = true;
        true
    }

    /// The matrix's values from `entries` (the pattern built).
    fn fill(&mut self, entries: &[Triplet<usize, usize, f64>]) {
        self.val.fill(0.0);
        for (e, &s) in entries.iter().zip(&self.slot) {
            self.val[s] += e.val;
        }
    }

    /// The matrix's values from `entries` in the kept pattern, an entry's slot searched for
    /// again only where its (row, column) is not the one the slot was found for (a flow
    /// that turned); false (a new pattern is needed) if one is outside it.
    fn refill(&mut self, n: usize, entries: &[Triplet<usize, usize, f64>]) -> bool {
        if self.n != n || self.row_ptr.len() != n + 1 {
            return false;
        }
        self.slot.resize(entries.len(), 0);
        self.slotted.resize(entries.len(), (u32::MAX, u32::MAX));
        self.val.fill(0.0);
        for ((e, s), rc) in entries.iter().zip(&mut self.slot).zip(&mut self.slotted) {
            if e.row != rc.0 as usize || e.col != rc.1 as usize {
                if e.row >= n || e.col >= n {
                    return false;
                }
                let r = self.inv[e.row];
                let (a, b) = (self.row_ptr[r], self.row_ptr[r + 1]);
                match self.col[a..b].binary_search(&(self.inv[e.col] as u32)) {
                    Ok(k) => *s = a + k,
                    Err(_) => {
                        *rc = (u32::MAX, u32::MAX);
                        return false;
                    }
                }
                *rc = (e.row as u32, e.col as u32);
            }
            self.val[*s] += e.val;
        }
        true
    }

    /// Builds the pattern with the unknowns in the order `inv`: each row's columns of
    /// `entries` and of their transposes (structurally symmetric), and the diagonal.
    fn build_in_order(
        &mut self,
        n: usize,
        entries: &[Triplet<usize, usize, f64>],
    ) -> Result<(), SimError> {
        self.n = n;
        let mut pairs = Vec::with_capacity(2 * entries.len() + n);
        for e in entries {
            if e.row >= n || e.col >= n {
                return Err(SimError::Numerics(format!(
                    "energy system: entry ({}, {}) outside {n} unknowns",
                    e.row, e.col
                )));
            }
            let (r, c) = (self.inv[e.row] as u32, self.inv[e.col] as u32);
            pairs.push((r, c));
            pairs.push((c, r));
        }
        // An empty diagonal is kept as an explicit zero (the factorisation reports it).
        pairs.extend((0..n as u32).map(|r| (r, r)));
        pairs.sort_unstable();
        pairs.dedup();
        self.row_ptr.clear();
        self.row_ptr.resize(n + 1, 0);
        for &(r, _) in &pairs {
            self.row_ptr[r as usize + 1] += 1;
        }
        for r in 0..n {
            self.row_ptr[r + 1] += self.row_ptr[r];
        }
        self.col.clear();
        self.col.extend(pairs.iter().map(|p| p.1));
        self.diag.clear();
        for r in 0..n {
            let (a, b) = (self.row_ptr[r], self.row_ptr[r + 1]);
            let k = self.col[a..b]
                .binary_search(&(r as u32))
                .unwrap_or_default();
            self.diag.push(a + k);
        }
        self.val.resize(self.col.len(), 0.0);
        self.ilu.resize(self.col.len(), 0.0);
        self.dinv.resize(n, 0.0);
        self.patterns += 1;
        if !self.reslot(n, entries) {
            return Err(SimError::Numerics(
                "energy system: an entry outside its own pattern".into(),
            ));
        }
        Ok(())
    }

    /// The preconditioner of the current values: the coarse level and ILU(0); false if
    /// ILU(0) failed.
    fn refactor(&mut self) -> bool {
        self.factorisations += 1;
        self.factor_coarse();
        self.factored = self.factor();
        self.factored
    }

    /// Solves `A x = b` (`A` the sum of `entries`), starting from `guess` (the last
    /// iterate; `None`: zero).
    pub(super) fn solve(
        &mut self,
        n: usize,
        entries: &[Triplet<usize, usize, f64>],
        b: &[f64],
        guess: Option<&[f64]>,
    ) -> Result<Vec<f64>, SimError> {
        if !self.refill(n, entries) {
            self.build(n, entries)?;
            self.fill(entries);
        }
        let mut x = match guess {
            Some(g) if g.len() == n && g.iter().all(|v| v.is_finite()) => {
                self.perm.iter().map(|&u| g[u]).collect()
            }
            _ => vec![0.0; n],
        };
        let pb: Vec<f64> = self.perm.iter().map(|&u| b[u]).collect();
        let reuse = self.factored && !self.no_reuse;
        // BiCGSTAB (with the kept preconditioner, then a fresh one if that failed);
        // restarted GMRES from where it stopped if it did not converge (a breakdown); the
        // direct solve if neither did.
        let mut fresh = !reuse;
        let done = if reuse && self.bicgstab(&pb, &mut x) {
            true
        } else {
            let before = if reuse { self.last.iterations } else { 0 };
            if x.iter().any(|v| !v.is_finite()) {
                x.fill(0.0);
            }
            fresh = true;
            let ok = self.refactor()
                && (self.bicgstab(&pb, &mut x) || {
                    let before = self.last.iterations;
                    let ok = self.gmres(&pb, &mut x);
                    self.last.iterations += before;
                    ok
                });
            self.last.iterations += before;
            ok
        };
        self.last.fresh = fresh;
        if done {
            // Factored again next time if the kept one has lost much.
            if fresh {
                self.fresh_iterations = self.last.iterations;
            } else if self.last.iterations > self.fresh_iterations + self.fresh_iterations / 4 + 2 {
                self.factored = false;
            }
            let mut out = vec![0.0; n];
            for (k, &u) in self.perm.iter().enumerate() {
                out[u] = x[k];
            }
            x = out;
        }
        if !done {
            self.factored = false;
            x = direct(n, entries, b)?;
            let px: Vec<f64> = self.perm.iter().map(|&u| x[u]).collect();
            let r = self.residual(&pb, &px);
            self.last = SolveStats {
                residual: r,
                direct: true,
                ..self.last
            };
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimError::Numerics(format!(
                "energy system: unknown {k} is not finite after the solve"
            )));
        }
        Ok(x)
    }

    /// ILU(0) of the matrix into `ilu`; false if a pivot is not positive and finite.
    fn factor(&mut self) -> bool {
        let n = self.n;
        self.ilu.copy_from_slice(&self.val);
        // Position of each column in the current row (`usize::MAX`: not in it).
        let mut at = vec![usize::MAX; n];
        for i in 0..n {
            let (s, e) = (self.row_ptr[i], self.row_ptr[i + 1]);
            for p in s..e {
                at[self.col[p] as usize] = p;
            }
            for p in s..self.diag[i] {
                let k = self.col[p] as usize;
                let l = self.ilu[p] * self.dinv[k];
                self.ilu[p] = l;
                for q in self.diag[k] + 1..self.row_ptr[k + 1] {
                    let t = at[self.col[q] as usize];
                    if t != usize::MAX {
                        self.ilu[t] -= l * self.ilu[q];
                    }
                }
            }
            for p in s..e {
                at[self.col[p] as usize] = usize::MAX;
            }
            let d = self.ilu[self.diag[i]];
            if !(d > 0.0 && d.is_finite()) {
                return false;
            }
            self.dinv[i] = 1.0 / d;
        }
        true
    }

    /// `v ← M⁻¹ v`: the coarse correction `z = P A_c⁻¹ Pᵀ v`, then ILU(0) on what it
    /// leaves: `z + (LU)⁻¹ (v − A z)` (`A z = (A P) y`, `y` the coarse solution).
    fn precondition(&self, v: &mut [f64], y: &mut [f64]) {
        if !self.coarse_ok {
            self.ilu_solve(v);
            return;
        }
        let nc = self.nc;
        y.fill(0.0);
        for (vi, &g) in v.iter().zip(&self.agg) {
            y[g] += vi;
        }
        if let Some(lu) = &self.coarse_lu {
            lu.solve_in_place(faer::MatMut::from_column_major_slice_mut(y, nc, 1));
        }
        for (vi, w) in v.iter_mut().zip(self.ap_ptr.windows(2)) {
            let (c, x) = (&self.ap_col[w[0]..w[1]], &self.ap_val[w[0]..w[1]]);
            *vi -= c
                .iter()
                .zip(x)
                .map(|(&g, a)| a * y[g as usize])
                .sum::<f64>();
        }
        self.ilu_solve(v);
        for (vi, &g) in v.iter_mut().zip(&self.agg) {
            *vi += y[g];
        }
    }

    /// `v ← (LU)⁻¹ v`.
    fn ilu_solve(&self, v: &mut [f64]) {
        let (rp, col, f) = (&self.row_ptr, &self.col, &self.ilu);
        for i in 0..self.n {
            let (a, d) = (rp[i], self.diag[i]);
            let s = col[a..d]
                .iter()
                .zip(&f[a..d])
                .map(|(&j, l)| l * v[j as usize])
                .sum::<f64>();
            v[i] -= s;
        }
        for i in (0..self.n).rev() {
            let (d, e) = (self.diag[i] + 1, rp[i + 1]);
            let s = col[d..e]
                .iter()
                .zip(&f[d..e])
                .map(|(&j, u)| u * v[j as usize])
                .sum::<f64>();
            v[i] = (v[i] - s) * self.dinv[i];
        }
    }

    /// `y ← A x`.
    fn product(&self, x: &[f64], y: &mut [f64]) {
        for (yi, w) in y.iter_mut().zip(self.row_ptr.windows(2)) {
            let (c, a) = (&self.col[w[0]..w[1]], &self.val[w[0]..w[1]]);
            *yi = c.iter().zip(a).map(|(&j, a)| a * x[j as usize]).sum();
        }
    }

    /// `‖b − A x‖₂ / ‖b‖₂`.
    fn residual(&mut self, b: &[f64], x: &[f64]) -> f64 {
        let mut r = vec![0.0; self.n];
        self.product(x, &mut r);
        let num = b.iter().zip(&r).map(|(b, a)| (b - a).powi(2)).sum::<f64>();
        let den = norm(b);
        if den > 0.0 {
            num.sqrt() / den
        } else {
            num.sqrt()
        }
    }
}

/// Aggregates of the unknowns for the coarse level: pairwise matchings, repeated, of each
/// unknown with its most strongly coupled unmatched neighbour (couplings `−a_ij − a_ji`,
/// summed over the pairs' members), until at most `target` aggregates (or the matching
/// stalls). Returns each unknown's aggregate and their number.
fn aggregate(
    n: usize,
    row_ptr: &[usize],
    col: &[u32],
    val: &[f64],
    target: usize,
) -> (Vec<usize>, usize) {
    let merge = |v: &mut Vec<(usize, f64)>| {
        v.sort_unstable_by_key(|e| e.0);
        let mut out: Vec<(usize, f64)> = Vec::with_capacity(v.len());
        for &(j, w) in v.iter() {
            match out.last_mut() {
                Some(last) if last.0 == j => last.1 += w,
                _ => out.push((j, w)),
            }
        }
        *v = out;
    };
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    for i in 0..n {
        for p in row_ptr[i]..row_ptr[i + 1] {
            let j = col[p] as usize;
            if j != i && val[p] < 0.0 {
                adj[i].push((j, -val[p]));
                adj[j].push((i, -val[p]));
            }
        }
    }
    adj.iter_mut().for_each(merge);
    let mut map: Vec<usize> = (0..n).collect();
    let mut m = n;
    while m > target {
        let mut mate = vec![usize::MAX; m];
        let mut next = 0;
        for i in 0..m {
            if mate[i] != usize::MAX {
                continue;
            }
            let best = adj[i]
                .iter()
                .filter(|e| mate[e.0] == usize::MAX && e.0 != i)
                .max_by(|a, b| a.1.total_cmp(&b.1));
            mate[i] = next;
            if let Some(&(j, _)) = best {
                mate[j] = next;
            }
            next += 1;
        }
        if 10 * next > 9 * m {
            break;
        }
        let mut up: Vec<Vec<(usize, f64)>> = vec![Vec::new(); next];
        for (i, row) in adj.iter().enumerate() {
            for &(j, w) in row {
                if mate[j] != mate[i] {
                    up[mate[i]].push((mate[j], w));
                }
            }
        }
        up.iter_mut().for_each(merge);
        adj = up;
        for u in map.iter_mut() {
            *u = mate[*u];
        }
        m = next;
    }
    (map, m)
}

/// The sparse LU with partial pivoting (faer): the fallback.
fn direct(
    n: usize,
    entries: &[Triplet<usize, usize, f64>],
    b: &[f64],
) -> Result<Vec<f64>, SimError> {
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, entries)
        .map_err(|e| SimError::Numerics(format!("energy system: {e:?}")))?;
    let lu = a.sp_lu().map_err(|e| {
        SimError::Numerics(format!(
            "energy system: the sparse LU failed ({e:?}): a cell with no way to lose heat (an adiabatic film without flow?)"
        ))
    })?;
    let mut rhs = Mat::<f64>::zeros(n, 1);
    for (k, v) in b.iter().enumerate() {
        rhs[(k, 0)] = *v;
    }
    let x = lu.solve(&rhs);
    Ok((0..n).map(|k| x[(k, 0)]).collect())
}
