//! Small dense linear algebra on fixed-capacity, row-major arrays, for the integration loop.
//!
//! The systems here have at most [`MAX_COORDS`] coordinates, so plain Gaussian elimination on
//! stack arrays is both the fastest choice and allocation-free. Larger, off-line work (modes)
//! uses `nalgebra`.

/// The largest number of coordinates a [`crate::System`] may have.
pub const MAX_COORDS: usize = 8;

/// A square matrix of up to `MAX_COORDS` rows, row-major, with its active size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmallMat {
    /// Active size.
    pub n: usize,
    /// Entries, row-major with stride `MAX_COORDS`.
    pub a: [[f64; MAX_COORDS]; MAX_COORDS],
}

impl SmallMat {
    /// The `n × n` zero matrix.
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            a: [[0.0; MAX_COORDS]; MAX_COORDS],
        }
    }

    /// Solves `A x = b` in place (`b` becomes `x`) by Gaussian elimination with partial
    /// pivoting; `self` is destroyed. Returns `false` if the matrix is singular to working
    /// precision (a pivot below `1e-300` or not finite).
    pub fn solve_in_place(&mut self, b: &mut [f64]) -> bool {
        let n = self.n;
        let a = &mut self.a;
        for k in 0..n {
            let mut p = k;
            for i in k + 1..n {
                if a[i][k].abs() > a[p][k].abs() {
                    p = i;
                }
            }
            let piv = a[p][k];
            if piv.is_nan() || piv.abs() <= 1e-300 || !piv.is_finite() {
                return false;
            }
            if p != k {
                a.swap(p, k);
                b.swap(p, k);
            }
            for i in k + 1..n {
                let f = a[i][k] / piv;
                if f != 0.0 {
                    for j in k..n {
                        a[i][j] -= f * a[k][j];
                    }
                    b[i] -= f * b[k];
                }
            }
        }
        for k in (0..n).rev() {
            let mut s = b[k];
            for j in k + 1..n {
                s -= a[k][j] * b[j];
            }
            b[k] = s / a[k][k];
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        let mut m = SmallMat::zeros(3);
        m.a[0][..3].copy_from_slice(&[0.0, 2.0, 1.0]);
        m.a[1][..3].copy_from_slice(&[1.0, 1.0, 0.0]);
        m.a[2][..3].copy_from_slice(&[3.0, 0.0, 1.0]);
        // x = (1, 2, 3)
        let mut b = [7.0, 3.0, 6.0];
        assert!(m.solve_in_place(&mut b));
        for (x, e) in b.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).abs() < 1e-14);
        }
    }

    #[test]
    fn reports_singular() {
        let mut m = SmallMat::zeros(2);
        m.a[0][..2].copy_from_slice(&[1.0, 2.0]);
        m.a[1][..2].copy_from_slice(&[2.0, 4.0]);
        assert!(!m.solve_in_place(&mut [1.0, 2.0]));
    }
}
