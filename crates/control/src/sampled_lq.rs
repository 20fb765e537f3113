//! The sampled linear-quadratic problem with a previewed disturbance: the plant held between
//! samples, a disturbance `w` (the road velocity) known some samples ahead, and the optimal
//! preview control of Tomizuka (*Optimal continuous finite preview problem*, IEEE TAC 20,
//! 1975; *Optimum linear preview control with application to vehicle suspension — revisited*,
//! ASME J. Dyn. Syst. Meas. Control 98, 1976) and Hać (*Optimal linear preview control of
//! active vehicle suspension*, Vehicle System Dynamics 21, 1992).
//!
//! **Sampling** ([`SampledLq::from_continuous`]). `ẋ = A x + B u + E w` with `u` and `w` held
//! over each sample `T` and the cost `∫ [x; u; w]ᵀ M [x; u; w] dt` become
//! `x⁺ = Φ x + Γ u + Γ_w w` and the stage cost `[x; u; w]ᵀ M_d [x; u; w]`, both from one
//! exponential (Van Loan, *Computing integrals involving the matrix exponential*, IEEE TAC 23,
//! 1978; Franklin, Powell and Workman, *Digital Control of Dynamic Systems*, 3rd ed., §9.4.4):
//! with `F = [A B E; 0 0 0]`, `exp([−Fᵀ M; 0 F] T) = [· G₁₂; 0 G₂₂]`, `e^{F T} = G₂₂` and
//! `M_d = G₂₂ᵀ G₁₂`. The sampled cost is the continuous one exactly, inter-sample ripple
//! included.
//!
//! **Preview** ([`SampledLq::preview`]). With `w_k … w_{k+N−1}` known at sample `k` and
//! nothing known beyond (white, zero mean), the plant augmented with the shift register of the
//! known values is an LQ problem whose gain on `x` is the regulator's own, `K` of the discrete
//! Riccati solution `X` ([`crate::dare`]), and whose gains on the register follow from its
//! shift structure without solving the larger equation. Writing the stage cost's blocks
//! `Q_xw`, `N_uw`, `Q_ww` (the `x`–`w`, `u`–`w` and `w`–`w` parts of `M_d`, cost
//! `… + 2 xᵀ Q_xw w + 2 uᵀ N_uw w + Q_ww w²`), `S = R + Γᵀ X Γ` and `A_c = Φ − Γ K`:
//!
//! - `u_k = −K x_k − Σ_{i<N} K_i w_{k+i}`;
//! - `K₀ = S⁻¹ (Γᵀ X Γ_w + N_uw)`;
//! - `p₀ = Q_xw − Kᵀ N_uw + A_cᵀ X Γ_w`, `K_i = S⁻¹ Γᵀ p_{i−1}`, `p_i = A_cᵀ p_{i−1}`.
//!
//! (Bellman's equation for `V(x, w) = xᵀ X x + 2 xᵀ Σ p_i w_{i+1} + …`; without the cross terms
//! `K_i = S⁻¹ Γᵀ (A_cᵀ)ⁱ X Γ_w`, Tomizuka's and Hać's form.) The expected cost per sample for
//! white `w` of unit variance is `Q_ww + Γ_wᵀ X Γ_w` with no preview, less `K_iᵀ S K_i` for
//! every sample previewed: it falls monotonically with the preview and levels off as `A_c`
//! forgets, `K_i` decaying like `A_cⁱ` ([`PreviewGains::cost_per_sample`]).

use crate::ControlError;
use crate::Lq;
use crate::dare::{Dare, dare};
use nalgebra::{DMatrix, DVector};

/// `x⁺ = Φ x + Γ u + Γ_w w` with the stage cost `[x; u; w]ᵀ M_d [x; u; w]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledLq {
    /// `Φ` (n × n).
    pub phi: DMatrix<f64>,
    /// `Γ` (n × m).
    pub gamma: DMatrix<f64>,
    /// `Γ_w` (n × 1).
    pub gamma_w: DMatrix<f64>,
    /// `M_d` ((n + m + 1) × (n + m + 1), symmetric), over `[x; u; w]`.
    pub weight: DMatrix<f64>,
}

/// The preview regulator of a [`SampledLq`].
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewGains {
    /// The regulator on the state: `K` (m × n) and the Riccati solution `X`.
    pub regulator: Dare,
    /// `K₀ … K_{N−1}` (m each): `u = −K x − Σ K_i w_i`.
    pub preview: Vec<DVector<f64>>,
    /// Expected cost per sample without preview, for white `w` of unit variance.
    pub blind_cost: f64,
    /// What each previewed sample takes off it, `K_iᵀ S K_i` (≥ 0).
    pub reductions: Vec<f64>,
    /// `p_0 … p_{N−1}` (n each): the cost-to-go's terms in the known disturbances,
    /// `V(x, w) = xᵀ X x + 2 xᵀ Σ p_j w_j + …` (`w_j` the value `j` samples ahead), what a
    /// finite plan's terminal cost needs of the look-ahead beyond its horizon.
    pub cost_to_go: Vec<DVector<f64>>,
}

impl PreviewGains {
    /// Expected cost per sample for white `w` of unit variance with the first `samples`
    /// preview gains in use (0: none).
    pub fn cost_per_sample(&self, samples: usize) -> f64 {
        self.blind_cost - self.reductions.iter().take(samples).sum::<f64>()
    }
}

impl SampledLq {
    /// `ẋ = A x + B u + E w` held over `ts` with the cost `∫ [x; u; w]ᵀ M [x; u; w] dt`,
    /// sampled exactly (module doc).
    pub fn from_continuous(
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        e: &DMatrix<f64>,
        weight: &DMatrix<f64>,
        ts: f64,
    ) -> Result<Self, ControlError> {
        let (n, m) = (a.nrows(), b.ncols());
        let l = n + m + 1;
        if a.ncols() != n || b.nrows() != n || e.shape() != (n, 1) || weight.shape() != (l, l) {
            return Err(ControlError::invalid(
                "SampledLq",
                format!(
                    "A {:?}, B {:?}, E {:?}, M {:?}",
                    a.shape(),
                    b.shape(),
                    e.shape(),
                    weight.shape()
                ),
                "A n × n, B n × m, E n × 1 and M (n + m + 1) square",
                "build the matrices from one plant",
            ));
        }
        if !(ts > 0.0 && ts.is_finite()) {
            return Err(ControlError::invalid(
                "SampledLq.ts",
                ts,
                "a sample period > 0",
                "give the controller's sample period",
            ));
        }
        let mut f = DMatrix::zeros(l, l);
        f.view_mut((0, 0), (n, n)).copy_from(a);
        f.view_mut((0, n), (n, m)).copy_from(b);
        f.view_mut((0, n + m), (n, 1)).copy_from(e);
        let mut big = DMatrix::zeros(2 * l, 2 * l);
        big.view_mut((0, 0), (l, l)).copy_from(&(-f.transpose()));
        big.view_mut((0, l), (l, l)).copy_from(weight);
        big.view_mut((l, l), (l, l)).copy_from(&f);
        let ex = (big * ts).exp();
        let g12 = ex.view((0, l), (l, l)).into_owned();
        let g22 = ex.view((l, l), (l, l)).into_owned();
        let md = g22.transpose() * g12;
        let md = (&md + md.transpose()) * 0.5;
        if !md.iter().chain(g22.iter()).all(|v| v.is_finite()) {
            return Err(ControlError::invalid(
                "SampledLq",
                "a non-finite exponential",
                "a plant and cost of finite size over one sample",
                "shorten the sample period",
            ));
        }
        Ok(Self {
            phi: g22.view((0, 0), (n, n)).into_owned(),
            gamma: g22.view((0, n), (n, m)).into_owned(),
            gamma_w: g22.view((0, n + m), (n, 1)).into_owned(),
            weight: md,
        })
    }

    /// Number of states.
    pub fn nx(&self) -> usize {
        self.phi.nrows()
    }

    /// Number of inputs.
    pub fn nu(&self) -> usize {
        self.gamma.ncols()
    }

    /// The stage cost's `(Q, N, R)` blocks over `[x; u]`.
    pub fn state_input_weights(&self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (n, m) = (self.nx(), self.nu());
        let w = &self.weight;
        (
            w.view((0, 0), (n, n)).into_owned(),
            w.view((0, n), (n, m)).into_owned(),
            w.view((n, n), (m, m)).into_owned(),
        )
    }

    /// The regulator without preview: the discrete Riccati solution and `K`.
    pub fn regulator(&self) -> Result<Dare, ControlError> {
        let (q, n, r) = self.state_input_weights();
        dare(&Lq {
            a: &self.phi,
            b: &self.gamma,
            q: &q,
            r: &r,
            n: Some(&n),
        })
    }

    /// The optimal preview regulator with `samples` values of `w` known (module doc).
    pub fn preview(&self, samples: usize) -> Result<PreviewGains, ControlError> {
        let regulator = self.regulator()?;
        let (n, m) = (self.nx(), self.nu());
        let (x, k) = (&regulator.x, &regulator.k);
        let (_, _, r) = self.state_input_weights();
        let q_xw = self.weight.view((0, n + m), (n, 1)).into_owned();
        let n_uw = self.weight.view((n, n + m), (m, 1)).into_owned();
        let q_ww = self.weight[(n + m, n + m)];
        let s = &r + self.gamma.transpose() * x * &self.gamma;
        let chol = s.clone().cholesky().ok_or_else(|| {
            ControlError::invalid(
                "SampledLq",
                "R + ΓᵀXΓ",
                "a positive definite input weight",
                "give every input a weight > 0",
            )
        })?;
        let ac_t = (&self.phi - &self.gamma * k).transpose();
        let blind_cost = q_ww + (self.gamma_w.transpose() * x * &self.gamma_w)[(0, 0)];
        let mut preview = Vec::with_capacity(samples);
        let mut reductions = Vec::with_capacity(samples);
        let mut push = |ki: DMatrix<f64>| {
            reductions.push((ki.transpose() * &s * &ki)[(0, 0)]);
            preview.push(DVector::from_column_slice(ki.as_slice()));
        };
        if samples > 0 {
            push(chol.solve(&(self.gamma.transpose() * x * &self.gamma_w + &n_uw)));
        }
        let mut p = &q_xw - k.transpose() * &n_uw + &ac_t * x * &self.gamma_w;
        let mut cost_to_go = Vec::with_capacity(samples);
        for i in 0..samples {
            if i > 0 {
                push(chol.solve(&(self.gamma.transpose() * &p)));
                p = &ac_t * &p;
            }
            cost_to_go.push(DVector::from_column_slice(p.as_slice()));
        }
        Ok(PreviewGains {
            regulator,
            preview,
            blind_cost,
            reductions,
            cost_to_go,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mass on a spring and damper over a moving base, its force the input and the base
    /// velocity the disturbance, the cost on acceleration, deflection and force.
    fn plant(ts: f64) -> SampledLq {
        let (k, c, mass) = (100.0, 4.0, 1.0);
        // x = [z − z_b, ż]: (z − z_b)' = ż − w, ż' = (−k (z − z_b) − c (ż − w) + u) / m.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / mass, -c / mass]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0 / mass]);
        let e = DMatrix::from_row_slice(2, 1, &[-1.0, c / mass]);
        // z = [acc, deflection] = C x + D u + F w.
        let cz = DMatrix::from_row_slice(2, 4, &[-k, -c, 1.0, c, 30.0, 0.0, 0.0, 0.0]);
        let mut m = cz.transpose() * cz;
        m[(2, 2)] += 1e-3;
        SampledLq::from_continuous(&a, &b, &e, &m, ts).unwrap()
    }

    /// The shift-register gains are the augmented problem's: the plant with the register of
    /// the known `w` values as states, solved by the discrete Riccati equation whole.
    #[test]
    fn the_preview_gains_are_those_of_the_augmented_riccati_equation() {
        let sys = plant(0.01);
        let samples = 6;
        let g = sys.preview(samples).unwrap();
        let (n, m) = (sys.nx(), sys.nu());
        // Augmented state [x; w_0 … w_{N−1}]: x⁺ = Φ x + Γ u + Γ_w w_0, w_i⁺ = w_{i+1}.
        let na = n + samples;
        let mut a = DMatrix::zeros(na, na);
        a.view_mut((0, 0), (n, n)).copy_from(&sys.phi);
        a.view_mut((0, n), (n, 1)).copy_from(&sys.gamma_w);
        for i in 0..samples - 1 {
            a[(n + i, n + i + 1)] = 1.0;
        }
        let mut b = DMatrix::zeros(na, m);
        b.view_mut((0, 0), (n, m)).copy_from(&sys.gamma);
        // Stage cost over [x; w_0] and u.
        let w = &sys.weight;
        let mut q = DMatrix::zeros(na, na);
        let mut cross = DMatrix::zeros(na, m);
        let idx = |i: usize| if i < n { i } else { n + m };
        for i in 0..=n {
            for j in 0..=n {
                q[(i, j)] = w[(idx(i), idx(j))];
            }
            for j in 0..m {
                cross[(i, j)] = w[(idx(i), n + j)];
            }
        }
        let r = w.view((n, n), (m, m)).into_owned();
        let full = dare(&Lq {
            a: &a,
            b: &b,
            q: &q,
            r: &r,
            n: Some(&cross),
        })
        .unwrap();
        for j in 0..n {
            let err = (full.k[(0, j)] - g.regulator.k[(0, j)]).abs();
            assert!(
                err < 1e-8 * g.regulator.k[(0, j)].abs().max(1.0),
                "K[{j}]: {err:e}"
            );
        }
        for (i, ki) in g.preview.iter().enumerate() {
            let want = full.k[(0, n + i)];
            assert!(
                (ki[0] - want).abs() < 1e-8 * want.abs().max(1e-6),
                "K_{i}: {} vs {want}",
                ki[0]
            );
        }
    }

    #[test]
    fn the_cost_falls_with_the_preview_and_levels_off() {
        let g = plant(0.01).preview(400).unwrap();
        let costs: Vec<f64> = (0..=400).map(|n| g.cost_per_sample(n)).collect();
        assert!(costs.windows(2).all(|c| c[1] <= c[0]), "{costs:?}");
        assert!(
            costs[400] < 0.9 * costs[0],
            "{} vs {}",
            costs[400],
            costs[0]
        );
        // The mass settles in about a second: beyond 2 s of preview nothing is left to gain.
        let late = costs[200] - costs[400];
        assert!(late < 1e-6 * (costs[0] - costs[400]), "{late:e}");
    }

    /// As the sample period falls, the sampled regulator's gain tends to the continuous one.
    #[test]
    fn the_sampled_regulator_tends_to_the_continuous_one() {
        let (k, c) = (100.0, 4.0);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k, -c]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let cz = DMatrix::from_row_slice(2, 3, &[-k, -c, 1.0, 30.0, 0.0, 0.0]);
        let mut m3 = cz.transpose() * &cz;
        m3[(2, 2)] += 1e-3;
        let (q, n, r) = (
            m3.view((0, 0), (2, 2)).into_owned(),
            m3.view((0, 2), (2, 1)).into_owned(),
            m3.view((2, 2), (1, 1)).into_owned(),
        );
        let kc = crate::care(&Lq {
            a: &a,
            b: &b,
            q: &q,
            r: &r,
            n: Some(&n),
        })
        .unwrap()
        .k;
        let err = |ts: f64| {
            let kd = plant(ts).regulator().unwrap().k;
            (&kd - &kc).norm() / kc.norm()
        };
        let (coarse, fine) = (err(1e-2), err(1e-4));
        assert!(fine < 1e-2 && fine < 0.05 * coarse, "{coarse:e} {fine:e}");
    }
}
