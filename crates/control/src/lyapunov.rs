//! The continuous-time Lyapunov equation `A X + X Aᵀ + Q = 0`.
//!
//! For a stable `A` and white noise of intensity `W` entering as `ẋ = A x + E w`, the stationary
//! state covariance is the solution with `Q = E W Eᵀ` (e.g. Anderson and Moore, *Optimal
//! Control: Linear Quadratic Methods*, 1990, §2.3); with `Aᵀ` in place of `A` the same equation
//! gives a quadratic cost `∫ xᵀ Q x dt`.
//!
//! Solved by the Bartels–Stewart method (Bartels and Stewart, *Solution of the matrix
//! equation AX + XB = C*, Comm. ACM 15, 1972; Golub and Van Loan, *Matrix Computations*,
//! §7.6.3) on the complex Schur form `A = U T Uᴴ` (`T` upper triangular): `T Y + Y Tᴴ = −Uᴴ Q U`
//! is solved entry by entry from the bottom right,
//! `Y_ij = (−C_ij − Σ_{k>i} T_ik Y_kj − Σ_{k>j} Y_ik conj(T_jk)) / (T_ii + conj(T_jj))`, and
//! `X = U Y Uᴴ`: O(n³), where the Kronecker form `(I ⊗ A + A ⊗ I) vec X = −vec Q` (Horn and
//! Johnson, *Topics in Matrix Analysis*, §4.4) costs O(n⁶). The equation has a unique
//! solution unless two eigenvalues of `A` sum to zero (a divisor `T_ii + conj(T_jj)` of zero).
//! The Schur iteration is bounded; should it not converge, a system of at most
//! [`KRONECKER_DIM`] states is solved in the Kronecker form by LU instead.

use crate::ControlError;
use nalgebra::{Complex, DMatrix};

type Complex64 = Complex<f64>;

/// Largest state dimension [`lyapunov`] accepts.
pub const MAX_LYAPUNOV_DIM: usize = 200;

/// Largest state dimension solved in the Kronecker form when the Schur iteration does not
/// converge (its system has n² unknowns).
pub const KRONECKER_DIM: usize = 40;

/// Solves `A X + X Aᵀ + Q = 0` for `X` (symmetric when `Q` is).
///
/// Errors name the argument at fault: non-square or mismatched sizes, non-finite entries, more
/// than [`MAX_LYAPUNOV_DIM`] states, or an `A` with two eigenvalues summing to zero (a marginally
/// stable mode), for which no unique solution exists.
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, ControlError> {
    let n = a.nrows();
    check_square("A", a, n)?;
    check_square("Q", q, n)?;
    if n > MAX_LYAPUNOV_DIM {
        return Err(ControlError::invalid(
            "lyapunov: dimension of A",
            n,
            format!("at most {MAX_LYAPUNOV_DIM} states"),
            "reduce the model (fewer coordinates or no pressure states)",
        ));
    }
    let complex = |m: &DMatrix<f64>| m.map(|v| Complex64::new(v, 0.0));
    let singular = || {
        ControlError::invalid(
            "lyapunov: A",
            "two eigenvalues summing to zero",
            "a matrix with no two eigenvalues summing to zero (e.g. a stable one)",
            "stabilise the system first; a marginally stable mode has no stationary covariance",
        )
    };
    let Some(schur) = complex_schur(a) else {
        if n <= KRONECKER_DIM {
            return kronecker(a, q).map(|x| symmetrise(&x, q));
        }
        return Err(ControlError::invalid(
            "lyapunov: A",
            "no Schur form found",
            "a well-scaled matrix",
            "check the model the matrix was built from",
        ));
    };
    let (u, t) = schur.unpack();
    let c = u.adjoint() * complex(q) * &u;
    // A divisor this small against T's size is an eigenvalue pair summing to zero.
    let tiny = 1e-13 * t.norm().max(f64::MIN_POSITIVE);
    let mut y = DMatrix::<Complex64>::zeros(n, n);
    for j in (0..n).rev() {
        for i in (0..n).rev() {
            let mut s = -c[(i, j)];
            for k in i + 1..n {
                s -= t[(i, k)] * y[(k, j)];
            }
            for k in j + 1..n {
                s -= y[(i, k)] * t[(j, k)].conj();
            }
            let d = t[(i, i)] + t[(j, j)].conj();
            if d.norm() <= tiny {
                return Err(singular());
            }
            y[(i, j)] = s / d;
        }
    }
    let x = (&u * y * u.adjoint()).map(|v| v.re);
    if x.iter().any(|v| !v.is_finite()) {
        return Err(ControlError::invalid(
            "lyapunov: solution",
            "not finite",
            "a well-conditioned A",
            "check that A is stable and well scaled",
        ));
    }
    Ok(symmetrise(&x, q))
}

/// The complex Schur form `A = U T Uᴴ` as `(U, T)`, the iteration bounded; `None` when it
/// does not converge.
fn complex_schur(a: &DMatrix<f64>) -> Option<nalgebra::linalg::Schur<Complex64, nalgebra::Dyn>> {
    a.map(|v| Complex64::new(v, 0.0))
        .try_schur(f64::EPSILON, 10_000)
}

/// The eigenvalues of `a` (the diagonal of its complex Schur form, in the form's order);
/// `None` when the bounded iteration does not converge or `a` is not square and finite.
pub fn eigenvalues(a: &DMatrix<f64>) -> Option<Vec<Complex64>> {
    check_square("A", a, a.nrows()).ok()?;
    let (_, t) = complex_schur(a)?.unpack();
    Some(t.diagonal().iter().copied().collect())
}

/// `A X + X Aᵀ + Q = 0` through its Kronecker form `(I ⊗ A + A ⊗ I) vec X = −vec Q` (Horn and
/// Johnson, *Topics in Matrix Analysis*, §4.4) by LU: O(n⁶), the fallback of [`lyapunov`].
fn kronecker(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, ControlError> {
    let n = a.nrows();
    // Column-major vec: X[(i, j)] is unknown i + n j.
    let mut k = DMatrix::<f64>::zeros(n * n, n * n);
    for j in 0..n {
        for i in 0..n {
            let row = i + n * j;
            for m in 0..n {
                k[(row, m + n * j)] += a[(i, m)];
                k[(row, i + n * m)] += a[(j, m)];
            }
        }
    }
    let rhs = DMatrix::from_fn(n * n, 1, |r, _| -q[(r % n, r / n)]);
    let sol = k.lu().solve(&rhs).ok_or_else(|| {
        ControlError::invalid(
            "lyapunov: A",
            "singular Kronecker sum",
            "a matrix with no two eigenvalues summing to zero (e.g. a stable one)",
            "stabilise the system first; a marginally stable mode has no stationary covariance",
        )
    })?;
    Ok(DMatrix::from_fn(n, n, |i, j| sol[(i + n * j, 0)]))
}

/// `true` when every eigenvalue of `a` has a negative real part: by Lyapunov's theorem, exactly
/// when `A X + X Aᵀ + I = 0` has a positive definite solution. (Unlike an eigenvalue search,
/// this cannot fail to converge.)
pub fn is_stable(a: &DMatrix<f64>) -> bool {
    let n = a.nrows();
    lyapunov(a, &DMatrix::identity(n, n))
        .ok()
        .and_then(|x| x.cholesky())
        .is_some()
}

/// `(X + Xᵀ)/2` when `Q` is symmetric, `X` otherwise.
fn symmetrise(x: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let asym = (q - q.transpose()).norm();
    if asym <= 1e-12 * q.norm().max(f64::MIN_POSITIVE) {
        (x + x.transpose()) * 0.5
    } else {
        x.clone()
    }
}

/// Checks that `m` is `n × n` and finite.
pub(crate) fn check_square(name: &str, m: &DMatrix<f64>, n: usize) -> Result<(), ControlError> {
    if m.nrows() != n || m.ncols() != n {
        return Err(ControlError::invalid(
            name,
            format!("{}×{}", m.nrows(), m.ncols()),
            format!("a {n}×{n} matrix"),
            "give matrices of matching sizes",
        ));
    }
    check_finite(name, m)
}

/// Checks that every entry of `m` is finite.
pub(crate) fn check_finite(name: &str, m: &DMatrix<f64>) -> Result<(), ControlError> {
    match m.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(ControlError::invalid(
            name,
            v,
            "finite entries",
            "check the model the matrix was built from",
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scalar_lag_has_the_textbook_variance() {
        // ẋ = −a x + w, intensity W: variance W/(2a).
        let x = lyapunov(
            &DMatrix::from_element(1, 1, -4.0),
            &DMatrix::from_element(1, 1, 2.0),
        );
        assert!((x.unwrap()[(0, 0)] - 0.25).abs() < 1e-14);
    }

    #[test]
    fn an_oscillator_driven_by_white_force_has_equipartitioned_variances() {
        // ẍ + 2ζω ẋ + ω² x = w: var(ẋ) = W/(4ζω), var(x) = W/(4ζω³), uncorrelated.
        let (w, z, intensity) = (3.0, 0.2, 5.0);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let q = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, intensity]);
        let x = lyapunov(&a, &q).unwrap();
        assert!((x[(1, 1)] - intensity / (4.0 * z * w)).abs() < 1e-12);
        assert!((x[(0, 0)] - intensity / (4.0 * z * w.powi(3))).abs() < 1e-12);
        assert!(x[(0, 1)].abs() < 1e-12);
    }

    #[test]
    fn the_residual_vanishes_on_a_random_stable_system() {
        let mut s = crate::SplitMix64::new(7);
        // Small and large random ones, and one far from normal: eigenvalues −1 … −20 with a
        // strong coupling above the diagonal and a weak random part.
        for (n, shift, normal) in [(9, 6.0, true), (60, 12.0, true), (20, 0.0, false)] {
            let a = DMatrix::from_fn(n, n, |i, j| {
                let r = s.normal_pair().0;
                match (normal, j as i64 - i as i64) {
                    (true, 0) => r - shift,
                    (true, _) => r,
                    (false, 0) => -(i as f64 + 1.0) + 0.01 * r,
                    (false, 1) => 40.0,
                    (false, _) => 0.01 * r,
                }
            });
            // (The non-normal one is stable by construction, its eigenvalues near −1 … −20.)
            assert!(!normal || is_stable(&a), "n = {n}");
            let e = DMatrix::from_fn(n, 2, |_, _| s.normal_pair().0);
            let q = &e * e.transpose();
            let x = lyapunov(&a, &q).unwrap();
            let r = &a * &x + &x * a.transpose() + &q;
            let scale = a.norm() * x.norm() + q.norm();
            assert!(r.norm() < 1e-12 * scale, "n = {n}: {}", r.norm());
            if n <= KRONECKER_DIM {
                let k = kronecker(&a, &q).unwrap();
                assert!((&k - &x).norm() < 1e-8 * x.norm(), "n = {n}");
            }
        }
    }

    #[test]
    fn an_oscillator_s_eigenvalues_are_its_frequency_and_damping() {
        let (w, z) = (3.0, 0.2);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let mut l = eigenvalues(&a).unwrap();
        l.sort_by(|p, q| p.im.total_cmp(&q.im));
        let wd = w * (1.0 - z * z).sqrt();
        for (got, im) in l.iter().zip([-wd, wd]) {
            assert!(
                (got.re + z * w).abs() < 1e-12 && (got.im - im).abs() < 1e-12,
                "{l:?}"
            );
        }
        assert!(eigenvalues(&DMatrix::from_row_slice(1, 2, &[1.0, 2.0])).is_none());
    }

    #[test]
    fn stability_is_the_sign_of_the_eigenvalues() {
        let a = |v: &[f64]| DMatrix::from_row_slice(2, 2, v);
        assert!(is_stable(&a(&[-1.0, 5.0, 0.0, -2.0])));
        assert!(!is_stable(&a(&[-1.0, 5.0, 0.0, 0.5])));
        // An oscillation growing at 0.1/s.
        assert!(!is_stable(&a(&[0.1, 3.0, -3.0, 0.1])));
        assert!(is_stable(&a(&[-0.1, 3.0, -3.0, -0.1])));
        assert!(!is_stable(&a(&[0.0, 1.0, -1.0, 0.0])));
    }

    #[test]
    fn a_marginal_mode_is_refused_by_name() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
        let e = lyapunov(&a, &DMatrix::identity(2, 2))
            .unwrap_err()
            .to_string();
        assert!(e.contains("lyapunov: A"), "{e}");
        let e = lyapunov(&a, &DMatrix::identity(3, 3))
            .unwrap_err()
            .to_string();
        assert!(e.contains("Q") && e.contains("3×3"), "{e}");
    }
}
