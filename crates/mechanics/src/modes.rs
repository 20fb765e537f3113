//! Linearised vibration modes about the static equilibrium.
//!
//! With `x = q_u − q_u,ref` the reduced equations linearise to `M ẍ + C ẋ + K x = 0`, with
//! `K = −∂f_r/∂q_u` and `C = −∂f_r/∂q̇_u` by central differences at rest. Undamped modes solve
//! `K φ = ω² M φ` (through the Cholesky factor of `M`); damped frequencies and ratios come from
//! the eigenvalues `λ` of the state matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]`:
//! `f = |λ|/2π`, `ζ = −Re λ / |λ|` (e.g. Inman, *Engineering Vibration*, §4.6).

use crate::error::MechError;
use crate::system::{External, System};
use nalgebra::{Complex, DMatrix, DVector, Dyn, SymmetricEigen};

/// One mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Mode {
    /// Natural frequency |λ|/2π of the damped mode [Hz] (for a real, overdamped pair, the undamped one).
    pub frequency_hz: f64,
    /// Damping ratio −Re λ/|λ| (negative: a growing oscillation).
    pub damping_ratio: f64,
    /// Undamped natural frequency of the matching undamped mode [Hz] (NaN if K φ = ω² M φ
    /// gives ω² < 0: the posture folds).
    pub undamped_hz: f64,
    /// Undamped mode shape over the independent coordinates, largest entry ±1.
    pub shape: Vec<f64>,
}

/// The linearisation and its modes.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Modes {
    /// Independent coordinate names, in state order.
    pub coords: Vec<String>,
    /// Reduced mass matrix.
    pub mass: Vec<Vec<f64>>,
    /// Reduced stiffness matrix.
    pub stiffness: Vec<Vec<f64>>,
    /// Reduced damping matrix.
    pub damping: Vec<Vec<f64>>,
    /// Eigenvalues of the (symmetrised) stiffness matrix, ascending; a negative one means the
    /// posture folds under load.
    pub stiffness_eigenvalues: Vec<f64>,
    /// State-matrix eigenvalues `(re, im)` [1/s].
    pub eigenvalues: Vec<(f64, f64)>,
    /// Modes, by ascending undamped frequency.
    pub modes: Vec<Mode>,
    /// `true` when every state eigenvalue has a negative real part.
    pub stable: bool,
}

fn to_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

/// Linearises `system` about its reference posture at rest on a flat road.
pub fn modes(system: &System) -> Result<Modes, MechError> {
    let Linear { mass, k, c } = linearise(system)?;
    let ksym = (&k + k.transpose()) * 0.5;
    let mut stiffness_eigenvalues: Vec<f64> = ksym
        .clone()
        .symmetric_eigenvalues()
        .iter()
        .copied()
        .collect();
    stiffness_eigenvalues.sort_by(f64::total_cmp);
    let (linv, eig) = undamped(&mass, &ksym)?;
    let (eigenvalues, stable) = state_eigenvalues(&mass, &k, &c)?;
    let out = pair_modes(&linv, &eig, &eigenvalues, [&mass, &k, &c]);
    let coords = system
        .independent()
        .iter()
        .map(|&k| system.coords[k].name.clone())
        .collect();
    Ok(Modes {
        coords,
        mass: to_rows(&mass),
        stiffness: to_rows(&k),
        damping: to_rows(&c),
        stiffness_eigenvalues,
        eigenvalues,
        modes: out,
        stable,
    })
}

/// The linearised reduced equations `M ẍ + C ẋ + K x = 0`.
struct Linear {
    /// `M`.
    mass: DMatrix<f64>,
    /// `K = −∂f_r/∂q_u`.
    k: DMatrix<f64>,
    /// `C = −∂f_r/∂q̇_u`.
    c: DMatrix<f64>,
}

/// The reduced mass matrix `M` at the reference posture and `K`, `C` by central differences.
fn linearise(system: &System) -> Result<Linear, MechError> {
    let n = system.dof();
    let q0 = system.reference_state();
    let mut ws = system.workspace();
    let ext = External::PASSIVE;
    let zero = vec![0.0; n];
    let (m0, _) = system.reduced(&mut ws, &q0, &zero, &ext)?;
    let mass = DMatrix::from_fn(n, n, |i, j| m0.a[i][j]);
    let mut k = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    for j in 0..n {
        let hq = 1e-6;
        let hv = 1e-4;
        let mut f = |dq: f64, dv: f64| -> Result<Vec<f64>, MechError> {
            let mut q = q0.clone();
            let mut v = zero.clone();
            q[j] += dq;
            v[j] += dv;
            let (_, f) = system.reduced(&mut ws, &q, &v, &ext)?;
            Ok(f[..n].to_vec())
        };
        let (qp, qm) = (f(hq, 0.0)?, f(-hq, 0.0)?);
        let (vp, vm) = (f(0.0, hv)?, f(0.0, -hv)?);
        for i in 0..n {
            k[(i, j)] = -(qp[i] - qm[i]) / (2.0 * hq);
            c[(i, j)] = -(vp[i] - vm[i]) / (2.0 * hv);
        }
    }
    Ok(Linear { mass, k, c })
}

/// The undamped problem `K φ = ω² M φ` as the symmetric eigenproblem of `L⁻¹ K L⁻ᵀ`, with
/// `L` the Cholesky factor of `M`: returns `L⁻¹` and the eigen-decomposition.
fn undamped(
    mass: &DMatrix<f64>,
    ksym: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, SymmetricEigen<f64, Dyn>), MechError> {
    let chol = mass
        .clone()
        .cholesky()
        .ok_or(MechError::Singular { what: "mass" })?;
    let l = chol.l();
    let linv = l
        .clone()
        .try_inverse()
        .ok_or(MechError::Singular { what: "mass" })?;
    let a = &linv * ksym * linv.transpose();
    let eig = nalgebra::SymmetricEigen::new((&a + a.transpose()) * 0.5);
    Ok((linv, eig))
}

/// The eigenvalues `(re, im)` of the state matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]`, by ascending
/// `|im|` then `re`, and whether every one has a negative real part.
fn state_eigenvalues(
    mass: &DMatrix<f64>,
    k: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Result<(Vec<(f64, f64)>, bool), MechError> {
    let n = mass.nrows();
    let minv = mass
        .clone()
        .try_inverse()
        .ok_or(MechError::Singular { what: "mass" })?;
    let mut state = DMatrix::zeros(2 * n, 2 * n);
    state
        .view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    state.view_mut((n, 0), (n, n)).copy_from(&(-&minv * k));
    state.view_mut((n, n), (n, n)).copy_from(&(-&minv * c));
    let lambdas = state.complex_eigenvalues();
    let mut eigenvalues: Vec<(f64, f64)> = lambdas.iter().map(|z| (z.re, z.im)).collect();
    eigenvalues.sort_by(|a, b| a.1.abs().total_cmp(&b.1.abs()).then(a.0.total_cmp(&b.0)));
    let stable = eigenvalues.iter().all(|&(re, _)| re < -1e-9);
    Ok((eigenvalues, stable))
}

/// How near a state eigenvalue's `|λ|` must be to a mode's undamped frequency, as a fraction of
/// it, for the two to be paired by their shapes.
const PAIR_WINDOW: f64 = 0.25;

/// The displacement part of the state eigenvector of `lambda`: the null vector of
/// `λ² M + λ C + K`, the right singular vector of its least singular value; `None` where the
/// matrix is not finite or its decomposition does not converge (no shape to pair by).
fn state_mode(
    lambda: Complex<f64>,
    [m, k, c]: [&DMatrix<f64>; 3],
) -> Option<DVector<Complex<f64>>> {
    let n = m.nrows();
    let a = DMatrix::from_fn(n, n, |i, j| {
        lambda * lambda * m[(i, j)] + lambda * c[(i, j)] + Complex::from(k[(i, j)])
    });
    if !a.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return None;
    }
    // Unordered: the sorted decomposition panics on a NaN singular value.
    let svd = a.try_svd_unordered(false, true, f64::EPSILON, 10_000)?;
    let least = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)?;
    svd.v_t.map(|vt| vt.row(least).adjoint())
}

/// The modal assurance criterion of the real shape `phi` and the complex one `v`, weighted by
/// the mass `m`: `|φᵀ M v|² / (φᵀ M φ · vᴴ M v)`, 1 for one shape, 0 for M-orthogonal ones
/// (Allemang, *The modal assurance criterion – twenty years of use and abuse*, 2003).
fn mac(phi: &DVector<f64>, v: &DVector<Complex<f64>>, m: &DMatrix<f64>) -> f64 {
    let mphi = m * phi;
    let cross: Complex<f64> = mphi.iter().zip(v.iter()).map(|(a, b)| b * *a).sum();
    let vv: f64 = (0..v.len())
        .map(|i| {
            (0..v.len())
                .map(|j| (v[i].conj() * v[j] * m[(i, j)]).re)
                .sum::<f64>()
        })
        .sum();
    let pp = phi.dot(&mphi);
    let d = pp * vv;
    let mac = cross.norm_sqr() / d;
    // Not a number where the shapes are not (a decomposition of huge entries): no likeness.
    if d > 0.0 && mac.is_finite() { mac } else { 0.0 }
}

/// The modes by ascending undamped frequency, each with the damped frequency and ratio of a
/// state eigenvalue. Among the eigenvalues within [`PAIR_WINDOW`] of a mode's undamped
/// frequency, the pairs are taken by the modal assurance criterion of the undamped shape and
/// the state eigenvector's displacements, the closest first, so that two wheel hops of near
/// frequencies and different damping keep their own (by frequency alone they crossed); a mode
/// with none there takes the unused eigenvalue nearest its frequency (upper half-plane or
/// real), which is exact for light, proportional damping and a fair label otherwise.
fn pair_modes(
    linv: &DMatrix<f64>,
    eig: &SymmetricEigen<f64, Dyn>,
    eigenvalues: &[(f64, f64)],
    mkc: [&DMatrix<f64>; 3],
) -> Vec<Mode> {
    let n = linv.nrows();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&x, &y| eig.eigenvalues[x].total_cmp(&eig.eigenvalues[y]));
    let undamped: Vec<f64> = order
        .iter()
        .map(|&i| {
            let w2 = eig.eigenvalues[i];
            if w2 >= 0.0 { w2.sqrt() } else { f64::NAN }
        })
        .collect();
    let phis: Vec<DVector<f64>> = order
        .iter()
        .map(|&i| linv.transpose() * eig.eigenvectors.column(i))
        .collect();
    // The candidates: upper half-plane or real eigenvalues, each with its mode.
    let candidates: Vec<(usize, Option<DVector<Complex<f64>>>)> = (0..eigenvalues.len())
        .filter(|&e| eigenvalues[e].1 >= 0.0)
        .map(|e| {
            let (re, im) = eigenvalues[e];
            (e, state_mode(Complex::new(re, im), mkc))
        })
        .collect();
    let distance = |u: usize, e: usize| {
        let target = if undamped[u].is_nan() {
            0.0
        } else {
            undamped[u]
        };
        (eigenvalues[e].0.hypot(eigenvalues[e].1) - target).abs()
    };
    let mut pairs: Vec<(f64, f64, usize, usize)> = Vec::new();
    for (u, phi) in phis.iter().enumerate() {
        for (c, (e, v)) in candidates.iter().enumerate() {
            let d = distance(u, *e);
            if undamped[u].is_nan() || d > PAIR_WINDOW * undamped[u] {
                continue;
            }
            // MAC rounded so that frequency decides among shapes alike (degenerate modes).
            let score = v
                .as_ref()
                .map_or(0.0, |v| (mac(phi, v, mkc[0]) * 1e6).round() / 1e6);
            pairs.push((score, d, u, c));
        }
    }
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.total_cmp(&b.1)));
    let mut chosen: Vec<Option<usize>> = vec![None; n];
    let mut taken = vec![false; candidates.len()];
    for &(_, _, u, c) in &pairs {
        if chosen[u].is_none() && !taken[c] {
            chosen[u] = Some(candidates[c].0);
            taken[c] = true;
        }
    }
    for u in 0..n {
        if chosen[u].is_some() {
            continue;
        }
        let nearest = (0..candidates.len())
            .filter(|&c| !taken[c])
            .min_by(|&x, &y| distance(u, candidates[x].0).total_cmp(&distance(u, candidates[y].0)));
        if let Some(c) = nearest {
            chosen[u] = Some(candidates[c].0);
            taken[c] = true;
        }
    }
    (0..n)
        .map(|u| {
            let phi = &phis[u];
            let big = phi
                .iter()
                .copied()
                .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m });
            let shape = phi.iter().map(|x| x / big).collect();
            let (freq, zeta) = match chosen[u] {
                Some(e) => {
                    let (re, im) = eigenvalues[e];
                    let r = re.hypot(im);
                    (
                        r / (2.0 * std::f64::consts::PI),
                        if r > 0.0 { -re / r } else { 0.0 },
                    )
                }
                None => (f64::NAN, f64::NAN),
            };
            Mode {
                frequency_hz: freq,
                damping_ratio: zeta,
                undamped_hz: undamped[u] / (2.0 * std::f64::consts::PI),
                shape,
            }
        })
        .collect()
}
