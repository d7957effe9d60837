//! Banded LU with partial pivoting (the LAPACK `gbtrf`/`gbtrs` scheme, row-major).
//!
//! Hand-written rather than a sparse-LU crate: the blade's iteration matrix has a small fixed
//! bandwidth (one element couples 16 consecutive unknowns, so 15 sub- and super-diagonals),
//! so a band solve costs `O(n b^2)` to factor and `O(n b)` to solve with no symbolic phase, no
//! allocation after construction and no dependency. The matrix is not symmetric (Coriolis and
//! nonlinear terms), hence LU with row pivoting; the fill of pivoting is kept in `kl` extra
//! super-diagonals.

/// A square band matrix with `kl` sub-diagonals and `ku` super-diagonals, factorizable in place.
#[derive(Clone, Debug)]
pub struct BandMatrix {
    n: usize,
    kl: usize,
    ku: usize,
    width: usize,
    data: Vec<f64>,
    /// Multipliers of L, column by column (`kl` per column), for a contiguous forward solve.
    lower: Vec<f64>,
    pivots: Vec<usize>,
    factored: bool,
}

/// The factorization met an exactly zero pivot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularMatrix {
    pub column: usize,
}

impl BandMatrix {
    pub fn new(n: usize, kl: usize, ku: usize) -> Self {
        let width = 2 * kl + ku + 1;
        Self {
            n,
            kl,
            ku,
            width,
            data: vec![0.0; n * width],
            lower: vec![0.0; n * kl],
            pivots: vec![0; n],
            factored: false,
        }
    }

    pub fn size(&self) -> usize {
        self.n
    }

    pub fn clear(&mut self) {
        self.data.iter_mut().for_each(|v| *v = 0.0);
        self.factored = false;
    }

    #[inline(always)]
    fn idx(&self, i: usize, j: usize) -> usize {
        i * self.width + (j + self.kl - i)
    }

    /// Adds `v` to entry (i, j), which must lie in the band.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(j + self.kl >= i && j <= i + self.ku && !self.factored);
        let k = self.idx(i, j);
        self.data[k] += v;
    }

    /// Entry (i, j) before factorization (0 outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if j + self.kl < i || j > i + self.ku + self.kl {
            0.0
        } else {
            self.data[self.idx(i, j)]
        }
    }

    /// Makes row and column `i` those of the identity (a fixed degree of freedom).
    pub fn fix(&mut self, i: usize) {
        let lo = i.saturating_sub(self.kl);
        let hi = (i + self.ku).min(self.n - 1);
        for j in lo..=hi {
            let k = self.idx(i, j);
            self.data[k] = 0.0;
        }
        let lo = i.saturating_sub(self.ku);
        let hi = (i + self.kl).min(self.n - 1);
        for r in lo..=hi {
            let k = self.idx(r, i);
            self.data[k] = 0.0;
        }
        let k = self.idx(i, i);
        self.data[k] = 1.0;
    }

    /// In-place LU factorization with partial pivoting.
    pub fn factor(&mut self) -> Result<(), SingularMatrix> {
        let (n, kl, ku, w) = (self.n, self.kl, self.ku, self.width);
        debug_assert!(n > 0);
        self.lower.iter_mut().for_each(|v| *v = 0.0);
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let last_col = (k + kl + ku).min(n - 1);
            let mut p = k;
            let mut best = self.data[self.idx(k, k)].abs();
            for i in k + 1..=last_row {
                let v = self.data[self.idx(i, k)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            self.pivots[k] = p;
            if best == 0.0 || !best.is_finite() {
                return Err(SingularMatrix { column: k });
            }
            if p != k {
                for j in k..=last_col {
                    let a = self.idx(k, j);
                    let b = self.idx(p, j);
                    self.data.swap(a, b);
                }
            }
            let pivot = self.data[self.idx(k, k)];
            // Column j of row r sits at r * w + (j + kl - r).
            let kstart = k * w + kl + 1; // column k + 1 of row k
            let len = last_col - k;
            for i in k + 1..=last_row {
                let ik = self.idx(i, k);
                let l = self.data[ik] / pivot;
                self.data[ik] = l;
                self.lower[k * kl + (i - k - 1)] = l;
                if l != 0.0 {
                    let istart = i * w + (k + 1 + kl - i);
                    let (head, tail) = self.data.split_at_mut(istart);
                    let krow = &head[kstart..kstart + len];
                    for (a, b) in tail[..len].iter_mut().zip(krow) {
                        *a -= l * b;
                    }
                }
            }
        }
        self.factored = true;
        Ok(())
    }

    /// Solves `A x = b` in place with the factorization.
    pub fn solve(&self, b: &mut [f64]) {
        debug_assert!(self.factored && b.len() == self.n);
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        for k in 0..n {
            let p = self.pivots[k];
            if p != k {
                b.swap(k, p);
            }
            let bk = b[k];
            if bk != 0.0 {
                let len = (k + kl).min(n - 1) - k;
                let l = &self.lower[k * kl..k * kl + len];
                for (bi, li) in b[k + 1..k + 1 + len].iter_mut().zip(l) {
                    *bi -= li * bk;
                }
            }
        }
        for i in (0..n).rev() {
            let last_col = (i + kl + ku).min(n - 1);
            let row = &self.data[i * self.width..(i + 1) * self.width];
            // Column j at row[j - i + kl], j >= i.
            // Four partial sums break the dependency chain of the dot product.
            let a = &row[kl + 1..kl + 1 + (last_col - i)];
            let x = &b[i + 1..=last_col];
            let mut acc = [0.0; 4];
            let mut ac = a.chunks_exact(4);
            let mut xc = x.chunks_exact(4);
            for (a4, x4) in (&mut ac).zip(&mut xc) {
                for k in 0..4 {
                    acc[k] += a4[k] * x4[k];
                }
            }
            let mut tail = 0.0;
            for (a1, x1) in ac.remainder().iter().zip(xc.remainder()) {
                tail += a1 * x1;
            }
            b[i] = (b[i] - ((acc[0] + acc[1]) + (acc[2] + acc[3])) - tail) / row[kl];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_lu_matches_dense_solution() {
        // A nonsymmetric band matrix that needs pivoting (small diagonal), against nalgebra's dense LU.
        let (n, kl, ku) = (40, 3, 2);
        let mut a = BandMatrix::new(n, kl, ku);
        let mut d = nalgebra::DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                let v = if i == j {
                    1e-3 + (i % 3) as f64
                } else {
                    ((i * 7 + j * 3) % 11) as f64 - 5.0
                };
                a.add(i, j, v);
                d[(i, j)] = v;
            }
        }
        let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut x = b.clone();
        a.factor().unwrap();
        a.solve(&mut x);
        let xd = d.lu().solve(&nalgebra::DVector::from_vec(b)).unwrap();
        for i in 0..n {
            assert!((x[i] - xd[i]).abs() < 1e-9 * (1.0 + xd[i].abs()), "{i}");
        }
    }
}
