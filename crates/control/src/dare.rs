//! The discrete-time algebraic Riccati equation of the sampled linear-quadratic regulator.
//!
//! For `x⁺ = A x + B u` and the cost `Σ (xᵀ Q x + 2 xᵀ N u + uᵀ R u)` the optimal feedback is
//! `u = −K x`, `K = (R + Bᵀ X B)⁻¹ (Bᵀ X A + Nᵀ)`, with `X` the stabilising solution of
//!
//! `X = Aᵀ X A − (Aᵀ X B + N) (R + Bᵀ X B)⁻¹ (Bᵀ X A + Nᵀ) + Q`
//!
//! (Kalman 1960; Anderson and Moore, *Optimal Control: Linear Quadratic Methods*, 1990, §2.4).
//! In the plain form of [`crate::Lq`] (`Ā = A − B R⁻¹ Nᵀ`, `G = B R⁻¹ Bᵀ`, `Q̄ = Q − N R⁻¹ Nᵀ`)
//! it is `X = Āᵀ X (I + G X)⁻¹ Ā + Q̄`, solved by the structure-preserving doubling algorithm
//! (Chu, Fan, Lin and Wang, *Structure-preserving algorithms for periodic discrete-time
//! algebraic Riccati equations*, Int. J. Control 77, 2004; Chu, Fan and Lin, *A
//! structure-preserving doubling algorithm for continuous-time algebraic Riccati equations*,
//! Linear Algebra Appl. 396, 2005):
//!
//! `A₀ = Ā, G₀ = G, H₀ = Q̄`; with `W = I + G_k H_k`,
//! `A_{k+1} = A_k W⁻¹ A_k`, `G_{k+1} = G_k + A_k W⁻¹ G_k A_kᵀ`, `H_{k+1} = H_k + A_kᵀ H_k W⁻¹ A_k`,
//!
//! whose `H_k` converges quadratically to `X`. The answer is accepted only with a small
//! residual and a closed loop `A − B K` whose eigenvalues lie inside the unit circle.

use crate::ControlError;
use crate::Lq;
use crate::lyapunov::eigenvalues;
use nalgebra::DMatrix;

/// The stabilising solution of the discrete Riccati equation and its gain.
#[derive(Debug, Clone, PartialEq)]
pub struct Dare {
    /// The solution `X` (symmetric).
    pub x: DMatrix<f64>,
    /// The optimal gain `K = (R + Bᵀ X B)⁻¹ (Bᵀ X A + Nᵀ)`, `u = −K x`.
    pub k: DMatrix<f64>,
    /// Relative residual `‖Āᵀ X (I + G X)⁻¹ Ā + Q̄ − X‖ / (‖Q̄‖ + ‖X‖)`.
    pub residual: f64,
    /// Doubling steps taken.
    pub iterations: usize,
}

/// Largest relative residual [`dare`] accepts as a solution.
pub const DARE_TOLERANCE: f64 = 1e-9;

/// Most doubling steps [`dare`] takes: step `k` stands for `2ᵏ` steps of the Riccati
/// recursion, so 60 reach any closed loop that settles at all.
pub const DARE_MAX_ITERATIONS: usize = 60;

/// Solves the discrete Riccati equation of `lq` for the stabilising `X` and the gain `K`.
///
/// Errors: mismatched sizes, non-finite entries, an `R` that is not positive definite, or a
/// problem without a stabilising solution, reported with the residual reached.
pub fn dare(lq: &Lq<'_>) -> Result<Dare, ControlError> {
    let p = lq.plain()?;
    let n = p.a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    let (mut a, mut g, mut h) = (p.a.clone(), p.g.clone(), p.q.clone());
    let mut iterations = 0;
    for k in 1..=DARE_MAX_ITERATIONS {
        iterations = k;
        let lu = (&id + &g * &h).lu();
        let (Some(wa), Some(wg)) = (lu.solve(&a), lu.solve(&g)) else {
            return Err(no_solution(f64::NAN));
        };
        let h_next = &h + a.transpose() * &h * &wa;
        let g_next = &g + &a * &wg * a.transpose();
        a = &a * &wa;
        let h_next = (&h_next + h_next.transpose()) * 0.5;
        g = (&g_next + g_next.transpose()) * 0.5;
        let change = (&h_next - &h).norm();
        h = h_next;
        if !change.is_finite() {
            return Err(no_solution(f64::NAN));
        }
        if change <= 1e-14 * h.norm().max(f64::MIN_POSITIVE) {
            break;
        }
    }
    let x = h;
    let s = lq.r + lq.b.transpose() * &x * lq.b;
    let zero = DMatrix::zeros(n, lq.b.ncols());
    let cross = lq.b.transpose() * &x * lq.a + lq.n.unwrap_or(&zero).transpose();
    let k = s
        .cholesky()
        .map(|c| c.solve(&cross))
        .ok_or_else(|| no_solution(f64::NAN))?;
    let residual = {
        let lu = (&id + &p.g * &x).lu();
        let r = lu
            .solve(&p.a)
            .map(|w| p.a.transpose() * &x * w + &p.q - &x)
            .map_or(f64::NAN, |r| r.norm());
        r / (p.q.norm() + x.norm()).max(f64::MIN_POSITIVE)
    };
    let closed = lq.a - lq.b * &k;
    let stable = match eigenvalues(&closed) {
        Some(ev) => ev.iter().all(|z| z.norm() < 1.0),
        None => powers_vanish(&closed),
    };
    if residual < DARE_TOLERANCE && x.iter().all(|v| v.is_finite()) && stable {
        Ok(Dare {
            x,
            k,
            residual,
            iterations,
        })
    } else {
        Err(no_solution(residual))
    }
}

/// Whether the powers of `a` go to zero (its spectral radius is below 1), by repeated squaring
/// of `a` kept at unit norm: where the Schur iteration does not converge, as on a closed loop
/// with exactly repeated eigenvalues (the lags of redundant actuators that no feedback moves).
/// `a^(2^k)` falls below `1e-12` in norm within 64 squarings for a spectral radius up to
/// `1 − 1e-15`, and grows past `1e12` for one above 1.
fn powers_vanish(a: &DMatrix<f64>) -> bool {
    let mut p = a.clone();
    // log ‖a^(2^k)‖ = scale + log ‖p‖.
    let mut scale = 0.0_f64;
    for _ in 0..64 {
        let norm = p.norm();
        if !norm.is_finite() {
            return false;
        }
        if norm == 0.0 {
            return true;
        }
        scale += norm.ln();
        p /= norm;
        if scale < -12.0 * std::f64::consts::LN_10 {
            return true;
        }
        if scale > 12.0 * std::f64::consts::LN_10 {
            return false;
        }
        p = &p * &p;
        scale *= 2.0;
    }
    false
}

fn no_solution(residual: f64) -> ControlError {
    ControlError::invalid(
        "discrete riccati: (A, B, Q, R)",
        format!("relative residual {residual:.3e}"),
        "a stabilisable pair (A, B) with every mode on the unit circle seen by the weights",
        "weight every output that the inputs can move, and give the plant no uncontrollable unstable mode",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The squaring test tells stable from unstable on what it is for: a Jordan block (a
    /// repeated eigenvalue) and a slowly decaying or growing rotation.
    #[test]
    fn powers_vanish_below_a_spectral_radius_of_one_only() {
        let jordan =
            |l: f64| DMatrix::from_row_slice(3, 3, &[l, 1.0, 0.0, 0.0, l, 1.0, 0.0, 0.0, l]);
        assert!(powers_vanish(&jordan(0.99)));
        assert!(powers_vanish(&jordan(-0.5)));
        assert!(!powers_vanish(&jordan(1.0)));
        assert!(!powers_vanish(&jordan(1.001)));
        let rotation = |r: f64| {
            let (s, c) = 0.3f64.sin_cos();
            DMatrix::from_row_slice(2, 2, &[r * c, -r * s, r * s, r * c])
        };
        assert!(powers_vanish(&rotation(0.9999)));
        assert!(!powers_vanish(&rotation(1.0001)));
        assert!(powers_vanish(&DMatrix::zeros(2, 2)));
    }

    /// The scalar equation `x = a² x − (a b x)² / (r + b² x) + q` solved by hand: with
    /// `a = 2, b = 1, q = 1, r = 1` it is `x² − 4x − 1 = 0`, `x = 2 + √5`.
    #[test]
    fn the_scalar_equation_has_its_closed_form_root() {
        let m = |v: f64| DMatrix::from_element(1, 1, v);
        let (a, b, q, r) = (m(2.0), m(1.0), m(1.0), m(1.0));
        let d = dare(&Lq {
            a: &a,
            b: &b,
            q: &q,
            r: &r,
            n: None,
        })
        .unwrap();
        let want = 2.0 + 5f64.sqrt();
        assert!((d.x[(0, 0)] - want).abs() < 1e-12 * want, "{}", d.x);
        // K = a b x / (r + b² x).
        assert!((d.k[(0, 0)] - 2.0 * want / (1.0 + want)).abs() < 1e-12);
    }

    /// The Riccati difference equation iterated to its fixed point is the same `X`, on a
    /// lightly damped two-mass system with a cross weight.
    #[test]
    fn the_riccati_recursion_converges_to_the_same_solution() {
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.99, 0.01, 0.0, 0.0, -0.5, 0.98, 0.1, 0.0, 0.0, 0.0, 0.95, 0.02, 0.2, 0.0, -1.0,
                0.97,
            ],
        );
        let b = DMatrix::from_row_slice(4, 2, &[0.0, 0.0, 0.01, 0.0, 0.0, 0.0, -0.01, 0.02]);
        let c = DMatrix::from_row_slice(2, 4, &[1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0, -0.3]);
        let q = c.transpose() * &c;
        let r = DMatrix::from_row_slice(2, 2, &[1e-3, 1e-4, 1e-4, 2e-3]);
        let n = c.transpose() * DMatrix::from_row_slice(2, 2, &[0.01, 0.0, 0.0, -0.02]);
        let d = dare(&Lq {
            a: &a,
            b: &b,
            q: &q,
            r: &r,
            n: Some(&n),
        })
        .unwrap();
        let mut x = q.clone();
        for _ in 0..200_000 {
            let s = &r + b.transpose() * &x * &b;
            let cross = b.transpose() * &x * &a + n.transpose();
            let k = s.cholesky().unwrap().solve(&cross);
            x = a.transpose() * &x * &a + &q - cross.transpose() * &k;
        }
        let err = (&x - &d.x).norm() / d.x.norm();
        assert!(err < 1e-9, "{err:e}");
        assert!(d.iterations < 30, "{}", d.iterations);
    }

    #[test]
    fn an_uncontrollable_unstable_mode_has_no_solution() {
        let a = DMatrix::from_row_slice(2, 2, &[1.5, 0.0, 0.0, 0.5]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let q = DMatrix::identity(2, 2);
        let r = DMatrix::identity(1, 1);
        let e = dare(&Lq {
            a: &a,
            b: &b,
            q: &q,
            r: &r,
            n: None,
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("discrete riccati"), "{e}");
    }
}
