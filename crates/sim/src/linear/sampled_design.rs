//! The leg's linearisation sampled at the controller's period, with the `lqr` cost: the plant
//! that `preview-lqr` and `mpc` are designed on.
//!
//! The continuous problem is `lqr`'s ([`crate::linear::lqr_design`]): the weighted outputs
//! `z = W^½ [a, F_t, s]` of `y = C ξ + D u + F w`, the acceleration through the ISO 2631-1
//! `Wk` filter when `acc_weighting = "wk"` (the plant augmented with it), and the cost
//! `∫ zᵀ z + r uᵀ u dt`. Here the road velocity `w` is an input like the commands, so that the
//! cost keeps its terms in `w` (the tyre's damping puts it straight into the tyre load), and
//! the whole is sampled exactly with `u` and `w` held over each sample
//! ([`SampledLq::from_continuous`]). `w` held is the mean road velocity over the sample: the
//! difference of the road heights at its two ends over the period.

use crate::linear::linearise::{DEFLECTION, LinearPlant, TYRE_LOAD};
use crate::linear::lqr_design::{StateSpace, WEIGHTED, weighting_filter};
use crate::model::lqr_settings::LqrSettings;
use kangaroo_control::{ControlError, SampledLq};
use nalgebra::DMatrix;

/// The sampled design plant: the leg's states `ξ` first, then the weighting filter's.
#[derive(Debug, Clone)]
pub struct SampledDesign {
    /// The sampled problem over `[ξ; x_w]`, the three commands and the road velocity.
    pub lq: SampledLq,
    /// Number of the leg's states `ξ` (the rest are the filter's).
    pub nx: usize,
    /// The weighting filter on the body acceleration, if the cost is weighted.
    pub filter: Option<StateSpace>,
    /// The continuous plant `[ξ; x_w]` with inputs `[u; w]` and the outputs of
    /// [`crate::linear::linearise::OUTPUTS`] (the filter's states not in them).
    pub continuous: StateSpace,
    /// The unweighted outputs of the cost, `[a or a_w, F_t, s] = C_z [ξ; x_w] + D_z [u; w]`:
    /// `C_z`.
    pub cost_c: DMatrix<f64>,
    /// `D_z`.
    pub cost_d: DMatrix<f64>,
}

/// The leg `plant` with the weights of `s` sampled every `ts` [s].
pub fn sampled_design(
    plant: &LinearPlant,
    s: &LqrSettings,
    ts: f64,
) -> Result<SampledDesign, ControlError> {
    let nx = plant.nx();
    let nu = plant.b.ncols();
    // Inputs [u; w].
    let cat = |a: &DMatrix<f64>, b: &DMatrix<f64>| {
        let mut m = DMatrix::zeros(a.nrows(), a.ncols() + b.ncols());
        m.columns_mut(0, a.ncols()).copy_from(a);
        m.columns_mut(a.ncols(), b.ncols()).copy_from(b);
        m
    };
    let rows =
        |m: &DMatrix<f64>, r: &[usize]| DMatrix::from_fn(r.len(), m.ncols(), |i, j| m[(r[i], j)]);
    let base = StateSpace {
        a: plant.a.clone(),
        b: cat(&plant.b, &plant.e),
        c: plant.c.clone(),
        d: cat(&plant.d, &plant.f),
    };
    let weighted = StateSpace {
        c: rows(&base.c, &WEIGHTED),
        d: rows(&base.d, &WEIGHTED),
        ..base.clone()
    };
    let filter = s.acc_weighting.weighting().map(weighting_filter);
    // The weighted outputs [a or a_w, F_t, s] of the (augmented) plant.
    let (aug, z_c, z_d) = match &filter {
        None => (base.clone(), weighted.c.clone(), weighted.d.clone()),
        Some(f) => {
            let w = weighted.with_output_filter(0, f);
            let last = WEIGHTED.len();
            let pick = [last, 1, 2];
            let aug = StateSpace {
                a: w.a.clone(),
                b: w.b.clone(),
                c: cat(&base.c, &DMatrix::zeros(base.c.nrows(), f.a.nrows())),
                d: base.d.clone(),
            };
            (aug, rows(&w.c, &pick), rows(&w.d, &pick))
        }
    };
    debug_assert_eq!(WEIGHTED[1], TYRE_LOAD);
    debug_assert_eq!(WEIGHTED[2], DEFLECTION);
    let wt = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        s.acc_weight,
        s.tyre_load_weight,
        s.deflection_weight,
    ]));
    let n = aug.a.nrows();
    let zc = cat(&z_c, &z_d);
    let mut m = zc.transpose() * &wt * &zc;
    for i in 0..nu {
        m[(n + i, n + i)] += s.force_weight;
    }
    let (cost_c, cost_d) = (z_c, z_d);
    let lq = SampledLq::from_continuous(
        &aug.a,
        &aug.b.columns(0, nu).into_owned(),
        &aug.b.columns(nu, 1).into_owned(),
        &m,
        ts,
    )?;
    Ok(SampledDesign {
        lq,
        nx,
        filter,
        continuous: aug,
        cost_c,
        cost_d,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::lqr_design::gains;
    use crate::model::model_file::Model;

    /// The sampled regulator's gain on the leg tends to the continuous `lqr`'s as the period
    /// falls, at first order: 19 % apart at the paper's 1 ms (the regulator's fastest poles
    /// are not slow beside 1 kHz), 2 % at 0.1 ms.
    #[test]
    fn the_sampled_leg_regulator_tends_to_lqr() {
        let model = Model::default();
        let plant = LinearPlant::of_model(&model, true).unwrap();
        let s = model.lqr;
        let g = gains(&plant, &s).unwrap();
        let mut kc = g.k.clone();
        if let Some((_, kw)) = &g.weighting {
            let nx = kc.ncols();
            kc = kc.resize_horizontally(nx + kw.ncols(), 0.0);
            kc.columns_mut(nx, kw.ncols()).copy_from(kw);
        }
        let err = |ts: f64| {
            let d = sampled_design(&plant, &s, ts).unwrap();
            let kd = d.lq.regulator().unwrap().k;
            (&kd - &kc).norm() / kc.norm()
        };
        let (coarse, fine) = (err(1e-3), err(1e-4));
        assert!(fine < 0.03 && fine < 0.15 * coarse, "{coarse:e} {fine:e}");
        // docs/model.md quotes the two as the code computes them.
        let quote = format!(
            "its gain is {:.0} % from the continuous `lqr`'s at 1 ms ({:.0} % at 0.1 ms",
            100.0 * coarse,
            100.0 * fine
        );
        let doc =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/model.md"))
                .unwrap();
        assert!(doc.contains(&quote), "docs/model.md should quote `{quote}`");
    }
}
