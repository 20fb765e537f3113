//! The continuous-time algebraic Riccati equation of the linear-quadratic regulator.
//!
//! For `ẋ = A x + B u` and the cost `∫ (xᵀ Q x + 2 xᵀ N u + uᵀ R u) dt` the optimal feedback is
//! `u = −K x`, `K = R⁻¹ (Bᵀ X + Nᵀ)`, with `X` the stabilising solution of
//!
//! `Aᵀ X + X A − (X B + N) R⁻¹ (Bᵀ X + Nᵀ) + Q = 0`
//!
//! (Kalman 1960; Anderson and Moore, *Optimal Control: Linear Quadratic Methods*, 1990, §2.4,
//! §3.4 for the cross term). With `Ā = A − B R⁻¹ Nᵀ`, `Q̄ = Q − N R⁻¹ Nᵀ`, `G = B R⁻¹ Bᵀ` it is
//! the plain `Āᵀ X + X Ā − X G X + Q̄ = 0`, whose Hamiltonian `H = [[Ā, −G], [−Q̄, −Āᵀ]]` has the
//! graph `[I; X]` of `X` as its stable invariant subspace.
//!
//! Solved in two stages:
//! 1. the matrix sign function of `H` by Newton's iteration `Z ← (cZ + (cZ)⁻¹)/2` with
//!    determinant scaling `c = |det Z|^(−1/2n)` (Roberts 1971; Byers, *Solving the algebraic
//!    Riccati equation with the matrix sign function*, Linear Algebra Appl. 85, 1987); with
//!    `W = sign H`, `X` solves `[W₁₂; W₂₂ + I] X = −[W₁₁ + I; W₂₁]` in least squares;
//! 2. Newton–Kleinman refinement (Kleinman, *On an iterative technique for Riccati equation
//!    computations*, IEEE TAC 13, 1968): with `A_k = Ā − G X_k`, `X_{k+1}` solves the Lyapunov
//!    equation `A_kᵀ X + X A_k + Q̄ + X_k G X_k = 0`, kept while the residual falls.
//!
//! [`kleinman`] runs stage 2 alone from a given stabilising gain, an independent route to the
//! same `X` that the tests compare against.

use crate::ControlError;
use crate::lyapunov::{check_finite, check_square, is_stable, lyapunov};
use nalgebra::DMatrix;

/// The stabilising solution of the Riccati equation and its gain.
#[derive(Debug, Clone, PartialEq)]
pub struct Care {
    /// The solution `X` (symmetric, positive semi-definite for `Q̄ ≥ 0`).
    pub x: DMatrix<f64>,
    /// The optimal gain `K = R⁻¹ (Bᵀ X + Nᵀ)`, `u = −K x`.
    pub k: DMatrix<f64>,
    /// Relative residual `‖Aᵀ X + X A − (XB + N) R⁻¹ (BᵀX + Nᵀ) + Q‖ / (‖Q‖ + ‖Aᵀ X‖)`.
    pub residual: f64,
}

/// The problem data `A, B, Q, R, N` of [`care`], checked.
#[derive(Debug, Clone)]
pub struct Lq<'a> {
    /// State matrix (n × n).
    pub a: &'a DMatrix<f64>,
    /// Input matrix (n × m).
    pub b: &'a DMatrix<f64>,
    /// State weight (n × n, symmetric).
    pub q: &'a DMatrix<f64>,
    /// Input weight (m × m, symmetric positive definite).
    pub r: &'a DMatrix<f64>,
    /// Cross weight (n × m), `None` for zero.
    pub n: Option<&'a DMatrix<f64>>,
}

/// The plain form `(Ā, G, Q̄, R⁻¹, R⁻¹ Nᵀ)` of an [`Lq`] problem.
pub(crate) struct Plain {
    pub(crate) a: DMatrix<f64>,
    pub(crate) g: DMatrix<f64>,
    pub(crate) q: DMatrix<f64>,
    rinv_bt: DMatrix<f64>,
    rinv_nt: DMatrix<f64>,
}

impl Lq<'_> {
    pub(crate) fn plain(&self) -> Result<Plain, ControlError> {
        let n = self.a.nrows();
        let m = self.b.ncols();
        check_square("A", self.a, n)?;
        check_square("Q", self.q, n)?;
        check_square("R", self.r, m)?;
        if self.b.nrows() != n {
            return Err(ControlError::invalid(
                "B",
                format!("{}×{}", self.b.nrows(), m),
                format!("{n} rows, as A"),
                "give matrices of matching sizes",
            ));
        }
        check_finite("B", self.b)?;
        let zero = DMatrix::zeros(n, m);
        let nn = self.n.unwrap_or(&zero);
        if nn.shape() != (n, m) {
            return Err(ControlError::invalid(
                "N",
                format!("{}×{}", nn.nrows(), nn.ncols()),
                format!("a {n}×{m} matrix"),
                "give matrices of matching sizes",
            ));
        }
        check_finite("N", nn)?;
        let rinv = self
            .r
            .clone()
            .cholesky()
            .map(|c| c.inverse())
            .ok_or_else(|| {
                ControlError::invalid(
                    "R",
                    format!("{:?}", self.r.diagonal().as_slice()),
                    "a symmetric positive definite input weight",
                    "give every input a weight > 0",
                )
            })?;
        let rinv_bt = &rinv * self.b.transpose();
        let rinv_nt = &rinv * nn.transpose();
        Ok(Plain {
            a: self.a - self.b * &rinv_nt,
            g: self.b * &rinv_bt,
            q: self.q - nn * &rinv_nt,
            rinv_bt,
            rinv_nt,
        })
    }

    fn finish(&self, p: &Plain, x: DMatrix<f64>) -> Care {
        let k = &p.rinv_bt * &x + &p.rinv_nt;
        let residual = residual(p, &x);
        Care { x, k, residual }
    }
}

/// `‖Āᵀ X + X Ā − X G X + Q̄‖ / (‖Q̄‖ + ‖Āᵀ X‖)`, which equals the residual of the full form.
fn residual(p: &Plain, x: &DMatrix<f64>) -> f64 {
    let ax = p.a.transpose() * x;
    let r = &ax + ax.transpose() - x * &p.g * x + &p.q;
    r.norm() / (p.q.norm() + ax.norm()).max(f64::MIN_POSITIVE)
}

/// Largest relative residual [`care`] accepts as a solution.
pub const CARE_TOLERANCE: f64 = 1e-8;

/// Solves the Riccati equation for the stabilising `X` and the gain `K`.
///
/// Errors: mismatched sizes, non-finite entries, an `R` that is not positive definite, or a
/// problem without a stabilising solution (a mode that is neither controllable nor stable, or
/// an undamped unobservable one), reported with the residual reached.
pub fn care(lq: &Lq<'_>) -> Result<Care, ControlError> {
    let p = lq.plain()?;
    let n = p.a.nrows();
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&p.a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&p.g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&p.q));
    h.view_mut((n, n), (n, n)).copy_from(&(-p.a.transpose()));
    let w = sign(h).ok_or_else(|| no_solution(f64::NAN))?;
    let id = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(w.view((n, n), (n, n)) + &id));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(w.view((0, 0), (n, n)) + &id)));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    let x = lhs
        .svd(true, true)
        .solve(&rhs, 1e-13)
        .map_err(|_| no_solution(f64::NAN))?;
    let x = (&x + x.transpose()) * 0.5;
    let x = refine(&p, x, 6);
    let out = lq.finish(&p, x);
    check(&p, out)
}

/// Newton–Kleinman iteration from the stabilising gain `k0` (m × n) alone: the route of stage 2
/// of [`care`] without the sign function, up to `iterations` steps.
pub fn kleinman(lq: &Lq<'_>, k0: &DMatrix<f64>, iterations: usize) -> Result<Care, ControlError> {
    let p = lq.plain()?;
    // A gain K on the full problem is K − R⁻¹Nᵀ on the plain one; its X solves the Lyapunov
    // equation of the closed loop.
    let kp = k0 - &p.rinv_nt;
    let r = lq.r;
    let ak = &p.a - lq.b * &kp;
    let x = lyapunov(&ak.transpose(), &(&p.q + kp.transpose() * r * &kp))?;
    let x = refine(&p, x, iterations);
    check(&p, lq.finish(&p, x))
}

/// Newton steps from `x`, kept while the residual falls.
fn refine(p: &Plain, mut x: DMatrix<f64>, iterations: usize) -> DMatrix<f64> {
    let mut best = residual(p, &x);
    for _ in 0..iterations {
        let ak = &p.a - &p.g * &x;
        let Ok(next) = lyapunov(&ak.transpose(), &(&p.q + &x * &p.g * &x)) else {
            break;
        };
        let r = residual(p, &next);
        if r.is_nan() || r >= best {
            break;
        }
        let small = best - r < 1e-3 * best;
        x = next;
        best = r;
        if small || best < 1e-15 {
            break;
        }
    }
    x
}

/// The solution if it is one and stabilises: every eigenvalue of `Ā − G X` in the left half-plane.
fn check(p: &Plain, out: Care) -> Result<Care, ControlError> {
    let stable = || is_stable(&(&p.a - &p.g * &out.x));
    if out.residual < CARE_TOLERANCE && out.x.iter().all(|v| v.is_finite()) && stable() {
        Ok(out)
    } else {
        Err(no_solution(out.residual))
    }
}

fn no_solution(residual: f64) -> ControlError {
    ControlError::invalid(
        "riccati: (A, B, Q, R)",
        format!("relative residual {residual:.3e}"),
        "a stabilisable pair (A, B) with every undamped mode seen by the weights",
        "weight every output that the inputs can move, and give the plant no uncontrollable unstable mode",
    )
}

/// The matrix sign function by the scaled Newton iteration; `None` when it does not converge
/// (an eigenvalue on or near the imaginary axis).
fn sign(mut z: DMatrix<f64>) -> Option<DMatrix<f64>> {
    let dim = z.nrows() as f64;
    for _ in 0..100 {
        let lu = z.clone().lu();
        let det = lu.determinant();
        let inv = lu.try_inverse()?;
        let c = if det.is_finite() && det != 0.0 {
            det.abs().powf(-1.0 / dim)
        } else {
            1.0
        };
        let next = (&z * c + inv / c) * 0.5;
        let change = (&next - &z).norm();
        let size = next.norm();
        z = next;
        if !size.is_finite() {
            return None;
        }
        if change <= 1e-13 * size {
            return Some(z);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(r: usize, c: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(r, c, v)
    }

    #[test]
    fn the_scalar_case_has_its_closed_form() {
        // a x' = a x + b u, cost q x² + r u²: X = r (a + √(a² + b² q / r)) / b².
        let (a, b, q, r) = (1.5, 2.0, 3.0, 0.5);
        let lq = Lq {
            a: &m(1, 1, &[a]),
            b: &m(1, 1, &[b]),
            q: &m(1, 1, &[q]),
            r: &m(1, 1, &[r]),
            n: None,
        };
        let s = care(&lq).unwrap();
        let want = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        assert!(
            (s.x[(0, 0)] - want).abs() < 1e-12 * want,
            "{} {want}",
            s.x[(0, 0)]
        );
        assert!((s.k[(0, 0)] - b * want / r).abs() < 1e-11);
    }

    #[test]
    fn the_double_integrator_has_the_textbook_gain() {
        // ẍ = u, cost x² + u²: K = [1, √2], X = [[√2, 1], [1, √2]] (Anderson and Moore §2.4).
        let lq = Lq {
            a: &m(2, 2, &[0.0, 1.0, 0.0, 0.0]),
            b: &m(2, 1, &[0.0, 1.0]),
            q: &m(2, 2, &[1.0, 0.0, 0.0, 0.0]),
            r: &m(1, 1, &[1.0]),
            n: None,
        };
        let s = care(&lq).unwrap();
        let r2 = 2.0_f64.sqrt();
        let want = m(2, 2, &[r2, 1.0, 1.0, r2]);
        assert!((&s.x - want).norm() < 1e-12, "{}", s.x);
        assert!((s.k[(0, 0)] - 1.0).abs() < 1e-12 && (s.k[(0, 1)] - r2).abs() < 1e-12);
    }

    #[test]
    fn a_cross_term_is_the_same_as_completing_the_square() {
        // Cost (x + u)² + u² on ẋ = −x + u: Q = 1, N = 1, R = 2; the plain form has
        // Ā = −1.5, Q̄ = 0.5, G = 0.5, X = (Ā + √(Ā² + G Q̄))/G.
        let lq = Lq {
            a: &m(1, 1, &[-1.0]),
            b: &m(1, 1, &[1.0]),
            q: &m(1, 1, &[1.0]),
            r: &m(1, 1, &[2.0]),
            n: Some(&m(1, 1, &[1.0])),
        };
        let s = care(&lq).unwrap();
        let want = (-1.5 + (2.25_f64 + 0.25).sqrt()) / 0.5;
        assert!((s.x[(0, 0)] - want).abs() < 1e-12, "{}", s.x[(0, 0)]);
        assert!((s.k[(0, 0)] - (want + 1.0) / 2.0).abs() < 1e-12);
    }

    #[test]
    fn random_stabilisable_systems_solve_to_a_small_residual_and_agree_with_kleinman() {
        let mut s = crate::SplitMix64::new(11);
        for trial in 0..20 {
            let n = 3 + trial % 6;
            let mm = 1 + trial % 3;
            let mut g = || s.normal_pair().0;
            // Unstable on purpose: a shift of +0.5 moves most eigenvalues to the right.
            let a = DMatrix::from_fn(n, n, |i, j| g() + if i == j { 0.5 } else { 0.0 });
            let b = DMatrix::from_fn(n, mm, |_, _| g());
            let c = DMatrix::from_fn(n, n, |_, _| g());
            let q = c.transpose() * c;
            let r = DMatrix::from_fn(mm, mm, |i, j| if i == j { 0.5 + g().abs() } else { 0.0 });
            let lq = Lq {
                a: &a,
                b: &b,
                q: &q,
                r: &r,
                n: None,
            };
            let sol = care(&lq).unwrap();
            assert!(sol.residual < 1e-10, "trial {trial}: {}", sol.residual);
            let closed = &a - &b * &sol.k;
            assert!(is_stable(&closed));
            // Kleinman from the (stabilising) LQR gain of a heavier input weight.
            let heavy = &r * 4.0;
            let k0 = care(&Lq {
                r: &heavy,
                ..lq.clone()
            })
            .unwrap()
            .k;
            let kl = kleinman(&lq, &k0, 50).unwrap();
            assert!(
                (&kl.x - &sol.x).norm() < 1e-8 * sol.x.norm(),
                "trial {trial}"
            );
        }
    }

    #[test]
    fn an_uncontrollable_unstable_mode_is_an_error_that_says_so() {
        let lq = Lq {
            a: &m(2, 2, &[1.0, 0.0, 0.0, -1.0]),
            b: &m(2, 1, &[0.0, 1.0]),
            q: &DMatrix::identity(2, 2),
            r: &m(1, 1, &[1.0]),
            n: None,
        };
        let e = care(&lq).unwrap_err().to_string();
        assert!(e.contains("stabilisable"), "{e}");
        let bad_r = m(1, 1, &[0.0]);
        let e = care(&Lq { r: &bad_r, ..lq }).unwrap_err().to_string();
        assert!(e.contains("R") && e.contains("positive definite"), "{e}");
    }
}
