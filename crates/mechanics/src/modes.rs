//! Linearised vibration modes about the static equilibrium.
//!
//! With `x = q_u − q_u,ref` the reduced equations linearise to `M ẍ + C ẋ + K x = 0`, with
//! `K = −∂f_r/∂q_u` and `C = −∂f_r/∂q̇_u` by central differences at rest. Undamped modes solve
//! `K φ = ω² M φ` (through the Cholesky factor of `M`); damped frequencies and ratios come from
//! the eigenvalues `λ` of the state matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]`:
//! `f = |λ|/2π`, `ζ = −Re λ / |λ|` (e.g. Inman, *Engineering Vibration*, §4.6).

use crate::error::MechError;
use crate::system::{External, System};
use nalgebra::{DMatrix, Dyn, SymmetricEigen};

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
    let out = pair_modes(&linv, &eig, &eigenvalues);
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

/// The modes by ascending undamped frequency, each with the damped frequency and ratio of its
/// state eigenvalue.
fn pair_modes(
    linv: &DMatrix<f64>,
    eig: &SymmetricEigen<f64, Dyn>,
    eigenvalues: &[(f64, f64)],
) -> Vec<Mode> {
    let n = linv.nrows();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&x, &y| eig.eigenvalues[x].total_cmp(&eig.eigenvalues[y]));
    // Pair each undamped mode with the state eigenvalue nearest its frequency (upper half-plane
    // or real), which is exact for light, proportional damping and a fair label otherwise.
    let mut used = vec![false; eigenvalues.len()];
    let mut out = Vec::with_capacity(n);
    for &i in &order {
        let w2 = eig.eigenvalues[i];
        let undamped = if w2 >= 0.0 { w2.sqrt() } else { f64::NAN };
        let psi = eig.eigenvectors.column(i);
        let phi = linv.transpose() * psi;
        let big = phi
            .iter()
            .copied()
            .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m });
        let shape = phi.iter().map(|x| x / big).collect();
        let target = if undamped.is_nan() { 0.0 } else { undamped };
        let best = (0..eigenvalues.len())
            .filter(|&e| !used[e] && eigenvalues[e].1 >= 0.0)
            .min_by(|&x, &y| {
                let d = |e: usize| (eigenvalues[e].0.hypot(eigenvalues[e].1) - target).abs();
                d(x).total_cmp(&d(y))
            });
        let (freq, zeta) = match best {
            Some(e) => {
                used[e] = true;
                let (re, im) = eigenvalues[e];
                let r = re.hypot(im);
                (
                    r / (2.0 * std::f64::consts::PI),
                    if r > 0.0 { -re / r } else { 0.0 },
                )
            }
            None => (f64::NAN, f64::NAN),
        };
        out.push(Mode {
            frequency_hz: freq,
            damping_ratio: zeta,
            undamped_hz: undamped / (2.0 * std::f64::consts::PI),
            shape,
        });
    }
    out
}
