//! Heap-free solver for periodic block-tridiagonal systems with diagonal off-diagonal blocks.
//!
//! The film Jacobian, ordered width-first (one θ-column of `NY` unknowns per block), is
//!
//! ```text
//! L_i x_{i-1} + A_i x_i + U_i x_{i+1} = b_i,   i = 0..NX-1 (indices mod NX)
//! ```
//!
//! with dense `A_i` (`NY × NY`) and diagonal `L_i`, `U_i` (a node couples to the same axial
//! index of the neighbouring columns only). The periodic corners are handled by expressing
//! `x_0..x_{NX-2}` in terms of the last block `x_{NX-1}`:
//!
//! 1. forward elimination over blocks `0..NX-2`, carrying the fill `E_i` in the last block
//!    column (`E_0 = L_0`);
//! 2. backward recursion `x_i = y_i − Z_i x_{NX-1}`;
//! 3. the Schur complement `S = A_{NX-1} − L_{NX-1} Z_{NX-2} − U_{NX-1} Z_0` gives `x_{NX-1}`.
//!
//! Factorisation costs about `7 NX NY³` flops; each further right-hand side (sensitivity
//! solves for the linearised coefficients) costs `O(NX NY²)`. Each diagonal block is factored
//! by LU with partial pivoting.

use crate::Real;
use crate::error::SolveError;
use crate::grid::Field;

/// Dense `NY × NY` block, row-major.
pub(crate) type Block<T, const NY: usize> = [[T; NY]; NY];

/// Storage of the factorisation. Lives inside the film `Workspace`.
pub(crate) struct BlockCyclic<T, const NX: usize, const NY: usize> {
    /// On input: diagonal blocks `A_i`. After `factor`: LU factors of `D_i` (i < NX-1) and
    /// of the Schur complement (i = NX-1), `U`'s diagonal as reciprocals ([`lu_factor`]).
    pub(crate) diag: [Block<T, NY>; NX],
    /// Sub-diagonal `L_i` (coefficient of `x_{i-1}` in row block i).
    pub(crate) lower: Field<T, NX, NY>,
    /// Super-diagonal `U_i` (coefficient of `x_{i+1}` in row block i).
    pub(crate) upper: Field<T, NX, NY>,
    /// Fill of the last block column, then `Z_i` after `factor`.
    pub(crate) fill: [Block<T, NY>; NX],
    /// Row permutations of the LU factors.
    pub(crate) pivots: [[u8; NY]; NX],
}

impl<T: Real, const NX: usize, const NY: usize> BlockCyclic<T, NX, NY> {
    pub(crate) const fn new() -> Self {
        const {
            assert!(
                NX >= 3 && NY >= 1 && NY <= 255,
                "block-cyclic shape out of range"
            )
        }
        Self {
            diag: [[[T::ZERO; NY]; NY]; NX],
            lower: [[T::ZERO; NY]; NX],
            upper: [[T::ZERO; NY]; NX],
            fill: [[[T::ZERO; NY]; NY]; NX],
            pivots: [[0; NY]; NX],
        }
    }

    /// Factors the assembled system in place.
    pub(crate) fn factor(&mut self) -> Result<(), SolveError> {
        let last = NX - 1;
        // E_0 = L_0 (row block 0 couples to x_{NX-1}).
        set_diag(&mut self.fill[0], &self.lower[0]);
        if last == 1 {
            add_diag(&mut self.fill[0], &self.upper[0]);
        }
        lu_factor(&mut self.diag[0], &mut self.pivots[0])?;
        let mut x: Block<T, NY> = [[T::ZERO; NY]; NY];
        for i in 1..last {
            // X = D_{i-1}^{-1} [diag(U_{i-1}) | E_{i-1}] column by column;
            // D_i = A_i − diag(L_i) D_{i-1}^{-1} diag(U_{i-1});
            // E_i = −diag(L_i) D_{i-1}^{-1} E_{i-1} (+ U_{NX-2} on the last eliminated row).
            let (done, rest) = self.diag.split_at_mut(i);
            let (dprev, pprev) = (&done[i - 1], &self.pivots[i - 1]);
            let di = &mut rest[0];
            let li = &self.lower[i];
            let uprev = &self.upper[i - 1];
            // All NY right-hand sides at once (row operations over contiguous rows; the same
            // operations in the same order per entry as column-by-column solves).
            set_diag(&mut x, uprev);
            lu_solve_block(dprev, pprev, &mut x);
            for j in 0..NY {
                for k in 0..NY {
                    di[j][k] -= li[j] * x[j][k];
                }
            }
            let (fdone, frest) = self.fill.split_at_mut(i);
            let eprev = &fdone[i - 1];
            let ei = &mut frest[0];
            x = *eprev;
            lu_solve_block(dprev, pprev, &mut x);
            for j in 0..NY {
                for k in 0..NY {
                    ei[j][k] = -li[j] * x[j][k];
                }
            }
            if i == last - 1 {
                add_diag(ei, &self.upper[i]);
            }
            lu_factor(di, &mut self.pivots[i])?;
        }
        // Z_{NX-2} = D^{-1} E_{NX-2}; Z_i = D_i^{-1} (E_i − diag(U_i) Z_{i+1}).
        for i in (0..last).rev() {
            x = self.fill[i];
            if i + 1 < last {
                for j in 0..NY {
                    for k in 0..NY {
                        x[j][k] -= self.upper[i][j] * self.fill[i + 1][j][k];
                    }
                }
            }
            lu_solve_block(&self.diag[i], &self.pivots[i], &mut x);
            self.fill[i] = x;
        }
        // Schur complement of the last block.
        for j in 0..NY {
            for k in 0..NY {
                self.diag[last][j][k] -= self.lower[last][j] * self.fill[last - 1][j][k]
                    + self.upper[last][j] * self.fill[0][j][k];
            }
        }
        lu_factor(&mut self.diag[last], &mut self.pivots[last])
    }

    /// Solves the factored system; `b` is overwritten with the solution.
    pub(crate) fn solve(&self, b: &mut Field<T, NX, NY>) {
        let last = NX - 1;
        // r_i = D_i^{-1} g_i, g_i = b_i − L_i ⊙ r_{i-1}.
        lu_solve(&self.diag[0], &self.pivots[0], &mut b[0]);
        for i in 1..last {
            let (done, rest) = b.split_at_mut(i);
            let bi = &mut rest[0];
            for j in 0..NY {
                bi[j] -= self.lower[i][j] * done[i - 1][j];
            }
            lu_solve(&self.diag[i], &self.pivots[i], bi);
        }
        // y_i = r_i − D_i^{-1} (U_i ⊙ y_{i+1}).
        for i in (0..last.saturating_sub(1)).rev() {
            let mut t = [T::ZERO; NY];
            for j in 0..NY {
                t[j] = self.upper[i][j] * b[i + 1][j];
            }
            lu_solve(&self.diag[i], &self.pivots[i], &mut t);
            for j in 0..NY {
                b[i][j] -= t[j];
            }
        }
        // S x_last = b_last − L_last ⊙ y_{last-1} − U_last ⊙ y_0.
        let mut xl = [T::ZERO; NY];
        for j in 0..NY {
            xl[j] =
                b[last][j] - self.lower[last][j] * b[last - 1][j] - self.upper[last][j] * b[0][j];
        }
        lu_solve(&self.diag[last], &self.pivots[last], &mut xl);
        b[last] = xl;
        for i in 0..last {
            for j in 0..NY {
                let mut s = T::ZERO;
                for k in 0..NY {
                    s += self.fill[i][j][k] * xl[k];
                }
                b[i][j] -= s;
            }
        }
    }
}

impl<T: Real, const NX: usize, const NY: usize> BlockCyclic<T, NX, NY> {
    /// Solves the factored system for `K` right-hand sides at once, stored interleaved
    /// (`b[i][j][k]`: block `i`, row `j`, right-hand side `k`); `b` is overwritten with the
    /// solutions. Entry by entry the same operations in the same order as [`Self::solve`] on
    /// each right-hand side (bitwise the same results), but each factor is read once for all
    /// `K` and the `K` independent chains of the triangular solves run side by side (the
    /// sensitivity solves of the linearised coefficients).
    pub(crate) fn solve_many<const K: usize>(&self, b: &mut [[[T; K]; NY]; NX]) {
        let last = NX - 1;
        if let Some(b0) = b.first_mut() {
            lu_solve_block(&self.diag[0], &self.pivots[0], b0);
        }
        for i in 1..last {
            let (done, rest) = b.split_at_mut(i);
            let (Some(prev), Some(bi)) = (done.last(), rest.first_mut()) else {
                continue;
            };
            for ((row, prow), &l) in bi.iter_mut().zip(prev.iter()).zip(self.lower[i].iter()) {
                for (v, &w) in row.iter_mut().zip(prow.iter()) {
                    *v -= l * w;
                }
            }
            lu_solve_block(&self.diag[i], &self.pivots[i], bi);
        }
        for i in (0..last.saturating_sub(1)).rev() {
            let (head, tail) = b.split_at_mut(i + 1);
            let (Some(bi), Some(next)) = (head.last_mut(), tail.first()) else {
                continue;
            };
            let mut t = [[T::ZERO; K]; NY];
            for ((trow, nrow), &u) in t.iter_mut().zip(next.iter()).zip(self.upper[i].iter()) {
                for (v, &w) in trow.iter_mut().zip(nrow.iter()) {
                    *v = u * w;
                }
            }
            lu_solve_block(&self.diag[i], &self.pivots[i], &mut t);
            for (row, trow) in bi.iter_mut().zip(t.iter()) {
                for (v, &w) in row.iter_mut().zip(trow.iter()) {
                    *v -= w;
                }
            }
        }
        let mut xl = [[T::ZERO; K]; NY];
        for j in 0..NY {
            for k in 0..K {
                xl[j][k] = b[last][j][k]
                    - self.lower[last][j] * b[last - 1][j][k]
                    - self.upper[last][j] * b[0][j][k];
            }
        }
        lu_solve_block(&self.diag[last], &self.pivots[last], &mut xl);
        b[last] = xl;
        for (bi, fi) in b.iter_mut().zip(self.fill.iter()).take(last) {
            for (row, frow) in bi.iter_mut().zip(fi.iter()) {
                let mut s = [T::ZERO; K];
                for (&f, xrow) in frow.iter().zip(xl.iter()) {
                    for (sv, &x) in s.iter_mut().zip(xrow.iter()) {
                        *sv += f * x;
                    }
                }
                for (v, sv) in row.iter_mut().zip(s.iter()) {
                    *v -= *sv;
                }
            }
        }
    }
}

fn set_diag<T: Real, const NY: usize>(m: &mut Block<T, NY>, d: &[T; NY]) {
    for (j, row) in m.iter_mut().enumerate() {
        for (k, v) in row.iter_mut().enumerate() {
            *v = if j == k { d[j] } else { T::ZERO };
        }
    }
}

fn add_diag<T: Real, const NY: usize>(m: &mut Block<T, NY>, d: &[T; NY]) {
    for (j, row) in m.iter_mut().enumerate() {
        row[j] += d[j];
    }
}

/// In-place LU with partial pivoting (Doolittle, unit lower triangle). The diagonal of `U`
/// is stored as its reciprocal: the solves multiply instead of dividing (a division is an
/// order of magnitude slower than a multiplication, and the solves are the hot path).
fn lu_factor<T: Real, const NY: usize>(
    a: &mut Block<T, NY>,
    piv: &mut [u8; NY],
) -> Result<(), SolveError> {
    // Scale for the singularity test: the entry-wise 1-norm of the block, summed in one lane
    // per column (vectorises; a NaN or infinity anywhere carries through to the sum). It is
    // at most NY² times the largest entry, which the ε² margin below does not notice.
    let mut lanes = [T::ZERO; NY];
    for row in a.iter() {
        for (l, v) in lanes.iter_mut().zip(row.iter()) {
            *l += v.abs();
        }
    }
    let mut scale = T::ZERO;
    for l in lanes {
        scale += l;
    }
    if !scale.is_finite() {
        return Err(SolveError::NonFinite);
    }
    let tiny = scale * T::EPSILON * T::EPSILON;
    for k in 0..NY {
        let mut p = k;
        let mut best = a[k][k].abs();
        for r in (k + 1)..NY {
            let v = a[r][k].abs();
            if v > best {
                best = v;
                p = r;
            }
        }
        if !(best > tiny) {
            return Err(SolveError::Singular);
        }
        piv[k] = p as u8;
        if p != k {
            a.swap(p, k);
        }
        let inv = T::ONE / a[k][k];
        let pivot_row = a[k];
        for row in a.iter_mut().skip(k + 1) {
            let m = row[k] * inv;
            row[k] = m;
            if m != T::ZERO {
                for c in (k + 1)..NY {
                    row[c] -= m * pivot_row[c];
                }
            }
        }
        a[k][k] = inv;
    }
    Ok(())
}

/// Solves `A x = b` with the factors of [`lu_factor`] (reciprocal diagonal); `b` is
/// overwritten.
fn lu_solve<T: Real, const NY: usize>(lu: &Block<T, NY>, piv: &[u8; NY], b: &mut [T; NY]) {
    for k in 0..NY {
        let p = piv[k] as usize;
        if p != k && p < NY {
            b.swap(p, k);
        }
    }
    for r in 1..NY {
        let mut s = b[r];
        for c in 0..r {
            s -= lu[r][c] * b[c];
        }
        b[r] = s;
    }
    for r in (0..NY).rev() {
        let mut s = b[r];
        for c in (r + 1)..NY {
            s -= lu[r][c] * b[c];
        }
        b[r] = s * lu[r][r];
    }
}

/// Solves `A X = B` for the `K` columns of `B` (row-major, `B[row][rhs]`) with the factors
/// of [`lu_factor`]; `B` is overwritten. Entry by entry the same operations in the same
/// order as [`lu_solve`] on each column, done as row operations on contiguous rows.
fn lu_solve_block<T: Real, const NY: usize, const K: usize>(
    lu: &Block<T, NY>,
    piv: &[u8; NY],
    b: &mut [[T; K]; NY],
) {
    for k in 0..NY {
        let p = piv[k] as usize;
        if p != k && p < NY {
            b.swap(p, k);
        }
    }
    for r in 1..NY {
        let (done, rest) = b.split_at_mut(r);
        let row = &mut rest[0];
        // Zipped, not indexed: no bounds-check panic path (the firmware's panic gate).
        for (&m, bc) in lu[r].iter().zip(done.iter()) {
            for (v, &w) in row.iter_mut().zip(bc.iter()) {
                *v -= m * w;
            }
        }
    }
    for r in (0..NY).rev() {
        let (head, tail) = b.split_at_mut(r + 1);
        let row = &mut head[r];
        for (&m, bc) in lu[r].iter().skip(r + 1).zip(tail.iter()) {
            for (v, &w) in row.iter_mut().zip(bc.iter()) {
                *v -= m * w;
            }
        }
        // The factor holds the reciprocal of U's diagonal.
        let d = lu[r].get(r).copied().unwrap_or(T::ONE);
        for v in row.iter_mut() {
            *v *= d;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic pseudo-random numbers in [-1, 1).
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// The periodic solver against a dense Gaussian elimination of the same system.
    fn check<const NX: usize, const NY: usize>(seed0: u64) {
        let mut seed = seed0;
        let mut s = BlockCyclic::<f64, NX, NY>::new();
        let n = NX * NY;
        let mut dense = std::vec![std::vec![0.0; n]; n];
        for i in 0..NX {
            for j in 0..NY {
                for k in 0..NY {
                    // Diagonally heavy, but with a BC-like row that needs pivoting.
                    let v = lcg(&mut seed) + if j == k { 6.0 } else { 0.0 };
                    s.diag[i][j][k] = v;
                    dense[i * NY + j][i * NY + k] = v;
                }
                s.lower[i][j] = lcg(&mut seed);
                s.upper[i][j] = lcg(&mut seed);
                dense[i * NY + j][((i + NX - 1) % NX) * NY + j] += s.lower[i][j];
                dense[i * NY + j][((i + 1) % NX) * NY + j] += s.upper[i][j];
            }
            // A zero pivot in row 0 forces a row swap.
            s.diag[i][0][0] = 0.0;
            dense[i * NY][i * NY] = 0.0;
        }
        let mut b = [[0.0; NY]; NX];
        let mut rhs = std::vec![0.0; n];
        for i in 0..NX {
            for j in 0..NY {
                b[i][j] = lcg(&mut seed);
                rhs[i * NY + j] = b[i][j];
            }
        }
        s.factor().unwrap();
        s.solve(&mut b);
        // Residual of the dense system with the computed solution.
        let mut worst: f64 = 0.0;
        for r in 0..n {
            let mut acc = -rhs[r];
            for c in 0..n {
                acc += dense[r][c] * b[c / NY][c % NY];
            }
            worst = worst.max(acc.abs());
        }
        // Backward-stable: the residual is a few ulps of |A|·|x| (random blocks can be
        // ill-conditioned, so the error of x itself is not the measure).
        const REL_RESIDUAL: f64 = 1e-13;
        let xmax = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        let amax = dense
            .iter()
            .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        assert!(
            worst <= REL_RESIDUAL * amax * xmax,
            "residual {worst} vs |A| {amax} |x| {xmax}"
        );
    }

    /// `solve_many` against `solve` column by column: bitwise the same.
    fn check_many<const NX: usize, const NY: usize, const K: usize>(seed0: u64) {
        let mut seed = seed0;
        let mut s = BlockCyclic::<f64, NX, NY>::new();
        for i in 0..NX {
            for j in 0..NY {
                for k in 0..NY {
                    s.diag[i][j][k] = lcg(&mut seed) + if j == k { 6.0 } else { 0.0 };
                }
                s.lower[i][j] = lcg(&mut seed);
                s.upper[i][j] = lcg(&mut seed);
            }
            s.diag[i][0][0] = 0.0;
        }
        s.factor().unwrap();
        let mut many = [[[0.0; K]; NY]; NX];
        for blk in many.iter_mut() {
            for row in blk.iter_mut() {
                for v in row.iter_mut() {
                    *v = lcg(&mut seed);
                }
            }
        }
        let mut one: std::vec::Vec<[[f64; NY]; NX]> = std::vec::Vec::new();
        for k in 0..K {
            let mut b = [[0.0; NY]; NX];
            for i in 0..NX {
                for j in 0..NY {
                    b[i][j] = many[i][j][k];
                }
            }
            s.solve(&mut b);
            one.push(b);
        }
        s.solve_many(&mut many);
        for (k, b) in one.iter().enumerate() {
            for i in 0..NX {
                for j in 0..NY {
                    assert_eq!(
                        many[i][j][k].to_bits(),
                        b[i][j].to_bits(),
                        "rhs {k} at ({i}, {j})"
                    );
                }
            }
        }
    }

    #[test]
    fn solve_many_is_solve_per_column() {
        check_many::<8, 3, 1>(5);
        check_many::<12, 5, 4>(9);
        check_many::<40, 13, 8>(11);
    }

    #[test]
    fn matches_dense_solve() {
        check::<8, 3>(1);
        check::<12, 5>(7);
        check::<40, 13>(3);
    }
}
