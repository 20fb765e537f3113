//! A sampled regulator with preview, `u_k = −K x_k − Σ_{i<N} K_i w_{k+i}`, closed around the
//! sampled design plant ([`SampledDesign`]): its stationary RMS values at the sample instants
//! on a random road. This is the linear evaluation behind the frontier with preview.
//!
//! The road velocity is `lqr`'s road model ([`RoadNoise`]): white noise of intensity `W`
//! through a first-order low-pass at `f_c`, whose samples are the first-order autoregression
//! `w_{k+1} = a w_k + e_k` with `a = e^{−2π f_c T}` and variance `σ² = π f_c W` (the held value
//! over a sample is its value at the sample's start: exact as `f_c T → 0`, 5 % of the
//! variance at `f_c T = 0.05`).
//!
//! The loop is linear and time-invariant in `w`, so each output is `y_k = Σ_j h_{k−j} w_j`
//! with `h` its response to one road value, found by running the loop from the sample at
//! which that value enters the look-ahead until the response has died away. Its variance is
//! `Σ_k Σ_l h_k h_l σ² a^{|k−l|}`, summed in one pass each way (`g_k = h_k + a g_{k−1}` and
//! its reverse): no Lyapunov equation of the plant with its look-ahead chain (240 states at
//! 4 m and 60 km/h) is needed.

use crate::linear::closed_loop::RoadNoise;
use crate::linear::sampled_design::SampledDesign;
use kangaroo_control::ControlError;
use nalgebra::{DMatrix, DVector};

/// Most samples a response may take to die away.
pub const MAX_RESPONSE_SAMPLES: usize = 400_000;

/// The road velocity at the sample instants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledRoad {
    /// Variance σ² [m²/s²].
    pub variance: f64,
    /// Correlation from one sample to the next, `a`.
    pub correlation: f64,
}

impl SampledRoad {
    /// `road` sampled every `ts` [s].
    pub fn of(road: &RoadNoise, ts: f64) -> Self {
        let wc = std::f64::consts::TAU * road.cutoff_hz;
        Self {
            variance: 0.5 * wc * road.intensity,
            correlation: (-wc * ts).exp(),
        }
    }
}

/// Stationary RMS of the cost's outputs (acceleration, `Wk`-weighted if the design is, tyre
/// load, deflection) and of the three commands, at the sample instants, of `d` closed by the
/// gain `k` (3 × the design's states) and the preview gains `preview` on `road`.
pub fn sampled_rms(
    d: &SampledDesign,
    k: &DMatrix<f64>,
    preview: &[DVector<f64>],
    road: &SampledRoad,
) -> Result<[f64; 6], ControlError> {
    let lq = &d.lq;
    let (n, m) = (lq.nx(), lq.nu());
    let ac = &lq.phi - &lq.gamma * k;
    let stable = kangaroo_control::eigenvalues(&ac)
        .is_some_and(|ev| ev.iter().all(|z| z.norm() < 1.0 - 1e-12));
    if !stable {
        return Err(ControlError::invalid(
            "sampled loop",
            "a closed loop with an eigenvalue on or outside the unit circle",
            "a stabilising gain",
            "change the weights",
        ));
    }
    let du = d.cost_d.columns(0, m).into_owned();
    let dw = d.cost_d.column(m).into_owned();
    // Outputs [cost outputs; commands] = Cc x + direct terms.
    let mut cc = DMatrix::zeros(6, n);
    cc.rows_mut(0, 3).copy_from(&(&d.cost_c - &du * k));
    cc.rows_mut(3, 3).copy_from(&(-k));
    // One gain per look-ahead sample; without preview a zero one carries the road's own entry.
    let zero = DVector::zeros(m);
    let gains: Vec<&DVector<f64>> = if preview.is_empty() {
        vec![&zero]
    } else {
        preview.iter().collect()
    };
    let chain = gains.len();
    let inject: Vec<DVector<f64>> = gains
        .iter()
        .enumerate()
        .map(|(i, ki)| {
            let b = -(&lq.gamma * *ki);
            if i == 0 { b + lq.gamma_w.column(0) } else { b }
        })
        .collect();
    let direct: Vec<DVector<f64>> = gains
        .iter()
        .enumerate()
        .map(|(i, ki)| {
            let mut v = DVector::zeros(6);
            v.rows_mut(0, 3).copy_from(&(-(&du * *ki)));
            v.rows_mut(3, 3).copy_from(&(-*ki));
            if i == 0 {
                let head = v.rows(0, 3) + &dw;
                v.rows_mut(0, 3).copy_from(&head);
            }
            v
        })
        .collect();
    // The response to a unit road value at sample 0, from sample 1 − chain on.
    let mut h: Vec<[f64; 6]> = Vec::new();
    let mut x = DVector::<f64>::zeros(n);
    let mut largest = 0.0f64;
    let mut step = 0usize;
    loop {
        let i = (chain - 1).checked_sub(step);
        let mut y = &cc * &x;
        let mut next = &ac * &x;
        if let Some(i) = i {
            y += &direct[i];
            next += &inject[i];
        }
        h.push(std::array::from_fn(|j| y[j]));
        x = next;
        let size = x.norm();
        largest = largest.max(size);
        step += 1;
        if i.is_none() && size <= 1e-14 * largest {
            break;
        }
        if step > MAX_RESPONSE_SAMPLES {
            return Err(ControlError::invalid(
                "sampled loop",
                format!("a response still {size:e} after {step} samples"),
                "a loop that settles",
                "change the weights",
            ));
        }
    }
    let a = road.correlation;
    Ok(std::array::from_fn(|j| {
        let len = h.len();
        let mut fwd = vec![0.0; len];
        let mut acc = 0.0;
        for (f, hk) in fwd.iter_mut().zip(&h) {
            acc = hk[j] + a * acc;
            *f = acc;
        }
        let mut back = 0.0;
        let mut sum = 0.0;
        for kk in (0..len).rev() {
            back = h[kk][j] + a * back;
            sum += h[kk][j] * (fwd[kk] + back - h[kk][j]);
        }
        (road.variance * sum).max(0.0).sqrt()
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::closed_loop::{ClosedLoop, LinearLaw};
    use crate::linear::linearise::{DEFLECTION, LinearPlant, TYRE_LOAD};
    use crate::linear::sampled_design::sampled_design;
    use crate::model::model_file::Model;

    /// The passive leg sampled at 0.1 ms on a road cut off at 5 Hz has the RMS values of the
    /// continuous Lyapunov equation (acceleration itself, no filter), within the sampling's
    /// small effect.
    #[test]
    fn the_passive_leg_sampled_finely_has_the_continuous_rms() {
        let mut model = Model::default();
        model.lqr.acc_weighting = crate::model::lqr_settings::AccWeighting::Flat;
        let plant = LinearPlant::of_model(&model, false).unwrap();
        let road = RoadNoise {
            intensity: 8.4e-4,
            cutoff_hz: 5.0,
        };
        let cont = ClosedLoop::new(&plant, &LinearLaw::none(plant.nx()))
            .unwrap()
            .rms(&road)
            .unwrap();
        let ts = 1e-4;
        let d = sampled_design(&plant, &model.lqr, ts).unwrap();
        let k = DMatrix::zeros(3, d.lq.nx());
        let r = sampled_rms(&d, &k, &[], &SampledRoad::of(&road, ts)).unwrap();
        for (i, row) in [(0, 0), (1, TYRE_LOAD), (2, DEFLECTION)] {
            let rel = r[i] / cont[row] - 1.0;
            assert!(rel.abs() < 0.01, "output {row}: {} vs {}", r[i], cont[row]);
        }
    }
}
