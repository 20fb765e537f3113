//! Evaluations of the equations of motion: the accelerations of one state, or of one state per
//! lane, chosen at run time for the processor, and the posture or the reduced equations alone.

use crate::error::MechError;
use crate::linalg::{MAX_COORDS, SmallMat};
use crate::real::Real;
use crate::system::external::External;
use crate::system::faults::Faults;
use crate::system::model::System;
use crate::system::workspace::Workspace;

impl System {
    /// Sets the posture from independent coordinates `qu` and rates `qdu`, solving the loop
    /// closures, and leaves frames with velocities in `ws`.
    pub fn set_state(&self, ws: &mut Workspace, qu: &[f64], qdu: &[f64]) -> Result<(), MechError> {
        let mut faults = Faults::new(false);
        let _ = self.set_state_in(ws, qu, qdu, &mut faults);
        faults.into_result()
    }

    /// Sets every coordinate, the dependent ones included, to `q` (in [`System::coords`]
    /// order; rates zero) and leaves the frames of that posture in `ws`, without solving the
    /// loop closures: a posture read back from recorded coordinates. Returns the largest
    /// loop-closure residual there [m], zero without loops.
    pub fn place(&self, ws: &mut Workspace, q: &[f64]) -> f64 {
        let n = self.coords.len();
        ws.q[..n].copy_from_slice(&q[..n]);
        ws.qd[..n].fill(0.0);
        crate::kinematics::bodies(&self.bodies, &ws.q[..n], &ws.qd[..n], &mut ws.frames);
        self.loops
            .iter()
            .map(|lp| {
                let (a, b) = (self.point(ws, &lp.a).p, self.point(ws, &lp.b).p);
                (a[0] - b[0]).hypot(a[1] - b[1])
            })
            .fold(0.0, f64::max)
    }

    /// Evaluates the equations of motion at `(qu, qdu)`: writes the independent accelerations
    /// into `qddu` and leaves every force, state and power in `ws`. Allocation-free.
    pub fn evaluate(
        &self,
        ws: &mut Workspace,
        qu: &[f64],
        qdu: &[f64],
        ext: &External<'_>,
        qddu: &mut [f64],
    ) -> Result<(), MechError> {
        let mut faults = Faults::new(false);
        self.evaluate_lanes(ws, qu, qdu, ext, qddu, &mut faults);
        faults.into_result()
    }

    /// The reduced equations `M_r q̈_u = f_r` at `(qu, qdu)`: returns `(M_r, f_r)` with
    /// `M_r = Sᵀ M S` and `f_r = Sᵀ (Q − h − M s₀)` (just `M` and `Q − h` without loops).
    pub fn reduced(
        &self,
        ws: &mut Workspace,
        qu: &[f64],
        qdu: &[f64],
        ext: &External<'_>,
    ) -> Result<(SmallMat, [f64; MAX_COORDS]), MechError> {
        let mut faults = Faults::new(false);
        let _ = self.reduce(ws, qu, qdu, ext, &mut faults);
        faults.into_result()?;
        Ok((ws.mr, ws.fr))
    }
}

impl<T: Real> System<T> {
    /// [`System::evaluate`] of one independent state per lane: lane `i` of every output is
    /// bit for bit the `f64` evaluation of lane `i` of the inputs (and of the workspace's
    /// history, which predicts the loop closure). Lanes that fail are marked in `faults` with
    /// their error and do not disturb the others; lanes already marked are not evaluated.
    ///
    /// Several lanes on an x86-64 processor with AVX2 are evaluated by the same code compiled
    /// for AVX2 ([`System::evaluate_lanes_avx2`]): the same operations in the same order on
    /// wider registers, so the same bits (nothing is fused into an FMA), on one instruction
    /// per four lanes where the baseline's 128-bit registers take two.
    pub fn evaluate_lanes(
        &self,
        ws: &mut Workspace<T>,
        qu: &[T],
        qdu: &[T],
        ext: &External<'_, T>,
        qddu: &mut [T],
        faults: &mut Faults<T>,
    ) {
        #[cfg(target_arch = "x86_64")]
        if T::LANES > 1 && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2, the only feature the function is compiled for.
            unsafe { self.evaluate_lanes_avx2(ws, qu, qdu, ext, qddu, faults) };
            return;
        }
        self.evaluate_lanes_here(ws, qu, qdu, ext, qddu, faults);
    }

    /// [`System::evaluate_lanes`] compiled for AVX2: everything it calls down to the lanes'
    /// arithmetic is inlined (`#[inline(always)]`), and so compiled for AVX2 too.
    ///
    /// # Safety
    /// The processor must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn evaluate_lanes_avx2(
        &self,
        ws: &mut Workspace<T>,
        qu: &[T],
        qdu: &[T],
        ext: &External<'_, T>,
        qddu: &mut [T],
        faults: &mut Faults<T>,
    ) {
        self.evaluate_lanes_here(ws, qu, qdu, ext, qddu, faults);
    }

    /// [`System::evaluate_lanes`] for the instruction set it is compiled into.
    #[inline(always)]
    fn evaluate_lanes_here(
        &self,
        ws: &mut Workspace<T>,
        qu: &[T],
        qdu: &[T],
        ext: &External<'_, T>,
        qddu: &mut [T],
        faults: &mut Faults<T>,
    ) {
        if self.reduce(ws, qu, qdu, ext, faults).is_err() {
            return;
        }
        let n = self.coords.len();
        let nu = self.indep.len();
        let Workspace { mr, fr, .. } = ws;
        let ok = mr.solve_in_place(&mut fr[..nu]);
        if faults.singular(ok, "mass").is_err() {
            return;
        }
        if self.loops.is_empty() {
            ws.qdd[..n].copy_from_slice(&ws.fr[..n]);
        } else {
            for k in 0..n {
                ws.qdd[k] = ws.s0[k] + (0..nu).map(|c| ws.s[k][c] * ws.fr[c]).sum::<T>();
            }
        }
        for (i, &k) in self.indep.iter().enumerate() {
            qddu[i] = ws.qdd[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{F64x4, LegParams, PreloadMethod, Variant, equilibrium_leg};

    /// Whatever code `evaluate_lanes` chooses for the processor (AVX2 where it has it), it
    /// gives the bits of the baseline code (`evaluate_lanes_here` as compiled for every
    /// x86-64), over a series of evaluations that carries the loop closure's history along.
    #[test]
    fn the_dispatched_lanes_are_the_baseline_lanes_bit_for_bit() {
        for variant in [Variant::default(), Variant::PAPER] {
            let (leg, _) =
                equilibrium_leg(&LegParams::default(), variant, PreloadMethod::JointBalance)
                    .unwrap();
            let sys = &System::lanes([&leg.system; 4]).unwrap();
            let n = sys.dof();
            let reference = sys.reference_state();
            let idle = [F64x4::splat(0.0); 3];
            let ext = External::single(F64x4::splat(0.01), F64x4::splat(0.2), &idle);
            let (mut ws_a, mut ws_b) = (sys.workspace_of::<F64x4>(), sys.workspace_of::<F64x4>());
            for step in 0..50 {
                let d = |l: usize| 1e-4 * step as f64 + 2e-3 * l as f64;
                let q: Vec<F64x4> = (0..n)
                    .map(|i| crate::Lanes(std::array::from_fn(|l| reference[i] + d(l))))
                    .collect();
                let v: Vec<F64x4> = (0..n)
                    .map(|i| crate::Lanes(std::array::from_fn(|l| 0.1 - 10.0 * d(l) + i as f64)))
                    .collect();
                let (mut acc_a, mut acc_b) = (vec![F64x4::zero(); n], vec![F64x4::zero(); n]);
                let (mut fa, mut fb) = (Faults::new([false; 4]), Faults::new([false; 4]));
                sys.evaluate_lanes(&mut ws_a, &q, &v, &ext, &mut acc_a, &mut fa);
                sys.evaluate_lanes_here(&mut ws_b, &q, &v, &ext, &mut acc_b, &mut fb);
                assert!(fa.errors.iter().chain(&fb.errors).all(Option::is_none));
                let bits = |a: &[F64x4]| {
                    a.iter()
                        .flat_map(|x| x.0.map(f64::to_bits))
                        .collect::<Vec<_>>()
                };
                assert_eq!(bits(&acc_a), bits(&acc_b), "{variant:?}, evaluation {step}");
                assert_eq!(bits(&ws_a.q), bits(&ws_b.q));
                assert!(acc_a.iter().all(|x| x.0.iter().all(|a| a.is_finite())));
            }
        }
    }
}
