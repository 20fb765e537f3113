//! The condensed QP of an [`MpcProblem`]: states eliminated, the moves (scaled) and the soft
//! bounds' violations the only variables (Maciejowski, *Predictive Control with Constraints*,
//! 2002, §3.1–3.2).
//!
//! **Prediction.** With `θ = [x₀; w₀ … w_{N−1}; r]`, `x_k = Φᵏ x₀ + Σ_{j<k} Φ^{k−1−j} (Γ u_j +
//! Γ_w w_j)`, so each stage vector is affine in the moves `U = [u₀ … u_{N−1}]`:
//! `[x_k; u_k; w_k] = L_k U + J_k θ`, and `x_N = S_N U + T_N θ`.
//!
//! **Cost.** `Σ_{k<N} [x_k; u_k; w_k]ᵀ M_d [·] + x_Nᵀ X x_N = ½ Uᵀ H U + Uᵀ F θ + const` with
//! `H = 2 (Σ L_kᵀ M_d L_k + S_Nᵀ X S_N)` and `F = 2 (Σ L_kᵀ M_d J_k + S_Nᵀ X T_N)`: `H` and
//! `F` are constant, a sample's linear term is `F θ`. The terminal cost's term in the
//! disturbances known beyond the horizon, `2 x_Nᵀ r` (`r = Σ_j p_j w_{N+j}`, the cost-to-go of
//! the preview regulator, [`crate::PreviewGains::cost_to_go`]), adds `2 S_Nᵀ` on `r` to `F`.
//!
//! **Constraints** (`A z ≤ b`, clarabel's nonnegative cone on `b − A z`): the input box; for
//! each soft bound and step `k = 1 … N` (or every `soft_every`-th and `N`), `y_k − s ≤ upper`,
//! `−y_k − s ≤ −lower`, `s ≥ 0`, with `y_k = g_k U + h_k θ` (at `k = N` the move is the
//! terminal regulator's `u_N = −K x_N`, `K` from `X`, and the disturbance is 0, none being
//! known). `b = b₀ + B_θ θ`.
//!
//! **Move blocking** (Cagienard, Grieder, Kerrigan and Morari, *Move blocking strategies in
//! receding horizon control*, J. Process Control 17, 2007): with the moves held over blocks of
//! steps, `U = B V`, the QP is over `V` with `Bᵀ H B`, `Bᵀ F` and the soft rows `g B`: fewer
//! variables, a much cheaper factorisation.
//!
//! **Scaling.** The leg's forces are ~10³ N and its weights ~10⁻⁹: each move is taken in units
//! of its bound range (`u = σ_u ũ`), each violation in units of its bound's size
//! (`s = σ_s s̃`, the bound's rows divided by `σ_s`), and the cost divided by the largest
//! diagonal entry of the scaled `H`, so that the QP's entries are of order one before the
//! solver's own equilibration. None of it changes the minimiser.

use super::problem::MpcProblem;
use crate::ControlError;
use clarabel::algebra::CscMatrix;
use nalgebra::{DMatrix, DVector};

/// The QP `min ½ zᵀ P z + qᵀ z`, `A z ≤ b`, `q = q₀ + Q_θ θ`, `b = b₀ + B_θ θ`, over
/// `z = [ṽ (nu · blocks); s̃ (soft bounds · steps checked)]`.
pub(super) struct Condensed {
    pub p: CscMatrix<f64>,
    pub q0: Vec<f64>,
    /// `nu · blocks` × `nθ`: the rows of `q` for the moves (the violations' are constant).
    pub q_theta: DMatrix<f64>,
    pub a: CscMatrix<f64>,
    pub b0: Vec<f64>,
    /// Rows from `b_theta_from` on × `nθ` (the input box's rows are constant).
    pub b_theta: DMatrix<f64>,
    pub b_theta_from: usize,
    /// `σ_u` per input.
    pub scale: Vec<f64>,
    /// Number of move variables, nu · blocks.
    pub nv: usize,
    /// The block of each step.
    pub step_block: Vec<usize>,
}

/// The size a bound's interval gives its variable: half its width if finite, else the
/// largest finite end; 1 if that is 0.
fn bound_scale(lo: f64, hi: f64) -> f64 {
    let s = if lo.is_finite() && hi.is_finite() {
        0.5 * (hi - lo)
    } else {
        [lo, hi]
            .iter()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |a, v| a.max(v.abs()))
    };
    if s > 0.0 { s } else { 1.0 }
}

pub(super) fn condense(pr: &MpcProblem) -> Result<Condensed, ControlError> {
    let pl = &pr.plant;
    let (n, m, nh) = (pl.nx(), pl.nu(), pr.horizon);
    // θ = [x₀; w₀ … w_{N−1}; r].
    let (nuv, nt) = (m * nh, n + nh + n);
    let l = n + m + 1;
    let weight = (&pl.weight + pl.weight.transpose()) * 0.5;
    // Prediction: x_k = S_k U + T_k θ, k = 0 … N.
    let mut s_k = DMatrix::<f64>::zeros(n, nuv);
    let mut t_k = DMatrix::<f64>::zeros(n, nt);
    t_k.view_mut((0, 0), (n, n)).fill_with_identity();
    let mut h = DMatrix::<f64>::zeros(nuv, nuv);
    let mut f = DMatrix::<f64>::zeros(nuv, nt);
    let soft: Vec<_> = pr
        .soft
        .iter()
        .filter(|s| s.linear_penalty > 0.0 || s.quadratic_penalty > 0.0)
        .collect();
    let ns = soft.len();
    // y rows of each soft bound at each step k = 1 … N: (g_k, h_k).
    let mut y_rows: Vec<(DVector<f64>, DVector<f64>)> = Vec::with_capacity(ns * nh);
    let terminal_k = if soft.iter().any(|s| s.d.iter().any(|&v| v != 0.0)) {
        Some(terminal_gain(pr)?)
    } else {
        None
    };
    for k in 0..=nh {
        if k > 0 && (k % pr.soft_every == 0 || k == nh) {
            for s in &soft {
                let c = DVector::from_column_slice(&s.c);
                let d = DVector::from_column_slice(&s.d);
                let (mut g, mut hr) = (s_k.tr_mul(&c), t_k.tr_mul(&c));
                if k < nh {
                    for i in 0..m {
                        g[k * m + i] += d[i];
                    }
                    hr[n + k] += s.f;
                } else if let Some(kk) = &terminal_k {
                    // u_N = −K x_N.
                    let ceff = kk.tr_mul(&d);
                    g -= s_k.tr_mul(&ceff);
                    hr -= t_k.tr_mul(&ceff);
                }
                y_rows.push((g, hr));
            }
        }
        if k == nh {
            break;
        }
        // [x_k; u_k; w_k] = L U + J θ.
        let mut lk = DMatrix::<f64>::zeros(l, nuv);
        lk.view_mut((0, 0), (n, nuv)).copy_from(&s_k);
        let mut jk = DMatrix::<f64>::zeros(l, nt);
        jk.view_mut((0, 0), (n, nt)).copy_from(&t_k);
        for i in 0..m {
            lk[(n + i, k * m + i)] = 1.0;
        }
        jk[(n + m, n + k)] = 1.0;
        let ml = &weight * &lk;
        h += lk.tr_mul(&ml) * 2.0;
        f += ml.tr_mul(&jk) * 2.0;
        // x_{k+1} = Φ x_k + Γ u_k + Γ_w w_k.
        s_k = &pl.phi * &s_k;
        s_k.view_mut((0, k * m), (n, m)).copy_from(&pl.gamma);
        t_k = &pl.phi * &t_k;
        t_k.view_mut((0, n + k), (n, 1)).copy_from(&pl.gamma_w);
    }
    let xs = &pr.terminal * &s_k;
    let xs = (&xs + pr.terminal.transpose() * &s_k) * 0.5;
    h += s_k.tr_mul(&xs) * 2.0;
    f += xs.tr_mul(&t_k) * 2.0;
    // 2 x_Nᵀ r = 2 Uᵀ S_Nᵀ r + terms without U.
    f.view_mut((0, n + nh), (nuv, n))
        .copy_from(&(s_k.transpose() * 2.0));
    // Move blocking: u_j = v_{block(j)}, U = B V, H ← Bᵀ H B, F ← Bᵀ F, g ← Bᵀ g.
    let blocks = if pr.move_blocks.is_empty() {
        vec![1; nh]
    } else {
        pr.move_blocks.clone()
    };
    let mut step_block = Vec::with_capacity(nh);
    for (b, &len) in blocks.iter().enumerate() {
        step_block.extend(std::iter::repeat_n(b, len));
    }
    let nv = m * blocks.len();
    let bm = DMatrix::from_fn(nuv, nv, |i, j| {
        f64::from(u8::from(i % m == j % m && step_block[i / m] == j / m))
    });
    let h = bm.tr_mul(&h) * &bm;
    let f = bm.tr_mul(&f);
    let y_rows: Vec<_> = y_rows
        .into_iter()
        .map(|(g, hr)| (bm.tr_mul(&g), hr))
        .collect();
    let nuv = nv;
    // Scaling.
    let scale: Vec<f64> = pr
        .input_bounds
        .iter()
        .map(|&[lo, hi]| bound_scale(lo, hi))
        .collect();
    let su = |j: usize| scale[j % m];
    let mut hs = DMatrix::from_fn(nuv, nuv, |i, j| su(i) * h[(i, j)] * su(j));
    hs = (&hs + hs.transpose()) * 0.5;
    let biggest = hs.diagonal().iter().fold(0.0f64, |a, &v| a.max(v.abs()));
    let cost = if biggest > 0.0 && biggest.is_finite() {
        1.0 / biggest
    } else {
        1.0
    };
    let nz = nuv + y_rows.len();
    let sigma_s: Vec<f64> = soft.iter().map(|s| bound_scale(s.lower, s.upper)).collect();
    // P: the upper triangle, column by column.
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for j in 0..nz {
        if j < nuv {
            for i in 0..=j {
                rowval.push(i);
                nzval.push(cost * hs[(i, j)]);
            }
        } else {
            let b = (j - nuv) % ns;
            rowval.push(j);
            nzval.push(cost * 2.0 * soft[b].quadratic_penalty * sigma_s[b] * sigma_s[b]);
        }
        colptr.push(rowval.len());
    }
    let p = CscMatrix::new(nz, nz, colptr, rowval, nzval);
    let mut q0 = vec![0.0; nz];
    for k in 0..y_rows.len() / ns.max(1) {
        for (b, s) in soft.iter().enumerate() {
            q0[nuv + k * ns + b] = cost * s.linear_penalty * sigma_s[b];
        }
    }
    let q_theta = DMatrix::from_fn(nuv, nt, |i, j| cost * su(i) * f[(i, j)]);
    // A z ≤ b, built as triplets.
    let (mut ri, mut ci, mut vi) = (Vec::new(), Vec::new(), Vec::new());
    let mut b0 = Vec::new();
    let mut row = 0;
    for j in 0..nuv {
        let [lo, hi] = pr.input_bounds[j % m];
        if hi.is_finite() {
            ri.push(row);
            ci.push(j);
            vi.push(1.0);
            b0.push(hi / su(j));
            row += 1;
        }
        if lo.is_finite() {
            ri.push(row);
            ci.push(j);
            vi.push(-1.0);
            b0.push(-lo / su(j));
            row += 1;
        }
    }
    let b_theta_from = row;
    let mut theta_rows: Vec<DVector<f64>> = Vec::new();
    for k in 0..y_rows.len() / ns.max(1) {
        for (b, s) in soft.iter().enumerate() {
            let (g, hr) = &y_rows[k * ns + b];
            let col = nuv + k * ns + b;
            let sg = sigma_s[b];
            for (sign, bound) in [(1.0, s.upper), (-1.0, -s.lower)] {
                if !bound.is_finite() {
                    continue;
                }
                for j in 0..nuv {
                    let v = sign * g[j] * su(j) / sg;
                    if v != 0.0 {
                        ri.push(row);
                        ci.push(j);
                        vi.push(v);
                    }
                }
                ri.push(row);
                ci.push(col);
                vi.push(-1.0);
                b0.push(bound / sg);
                theta_rows.push(hr * (-sign / sg));
                row += 1;
            }
            ri.push(row);
            ci.push(col);
            vi.push(-1.0);
            b0.push(0.0);
            theta_rows.push(DVector::zeros(nt));
            row += 1;
        }
    }
    if row == 0 {
        // No constraint at all: one empty row (0 ≤ 1), clarabel wanting at least one.
        b0.push(1.0);
        row = 1;
    }
    let a = CscMatrix::new_from_triplets(row, nz, ri, ci, vi);
    let b_theta = DMatrix::from_fn(theta_rows.len(), nt, |i, j| theta_rows[i][j]);
    Ok(Condensed {
        p,
        q0,
        q_theta,
        a,
        b0,
        b_theta,
        b_theta_from,
        scale,
        nv,
        step_block,
    })
}

/// `K = (R + Γᵀ X Γ)⁻¹ (Γᵀ X Φ + Nᵀ)`, the regulator whose cost-to-go the terminal `X` is.
fn terminal_gain(pr: &MpcProblem) -> Result<DMatrix<f64>, ControlError> {
    let pl = &pr.plant;
    let (_, cross, r) = pl.state_input_weights();
    let gx = pl.gamma.tr_mul(&pr.terminal);
    let s = &r + &gx * &pl.gamma;
    let rhs = &gx * &pl.phi + cross.transpose();
    s.cholesky().map(|c| c.solve(&rhs)).ok_or_else(|| {
        ControlError::invalid(
            "MpcProblem.terminal",
            "R + ΓᵀXΓ not positive definite",
            "a terminal cost whose regulator exists (the Riccati solution)",
            "give plant.regulator()?.x, or soft bounds with d = 0",
        )
    })
}
