//! The linear-quadratic regulator on the plant's full state: `u = −K ξ`.
//!
//! `ξ = x − T z_r` is the plant's state relative to its static response to the road height under
//! the tyre (`T`, the road shift of the linearisation), so that the regulator acts on tyre and
//! suspension deflections and not on where the road happens to be. `K` is computed by the
//! simulator from the model's linearisation and the `[lqr]` weights through the Riccati
//! equation ([`crate::care`]); this type only applies it. It reads [`Sensors::state`], the ideal
//! measurement of every state.

use crate::{
    Commands, ControlError, Controller, MAX_PLANT_STATE, PlantState, Sensors, WeightingFeedback,
};

/// A full-state gain and the road shift it is applied with, and, for a cost on a weighted
/// output, the weighting filter's states with their gain ([`WeightingFeedback`]).
#[derive(Debug, Clone, PartialEq)]
pub struct StateFeedback {
    /// `K`, one row per command (foot, calf, thigh) [N per state unit].
    gain: [[f64; MAX_PLANT_STATE]; 3],
    /// `T` [state unit per m of road].
    shift: [f64; MAX_PLANT_STATE],
    nx: usize,
    /// The weighting filter on the measured body acceleration, if the cost is weighted.
    weighting: Option<WeightingFeedback>,
}

impl StateFeedback {
    /// From `K` (3 rows of `nx`) and `T` (`nx`); the error names what does not fit.
    pub fn new(gain: &[Vec<f64>], shift: &[f64]) -> Result<Self, ControlError> {
        let nx = shift.len();
        if nx > MAX_PLANT_STATE || gain.len() != 3 || gain.iter().any(|r| r.len() != nx) {
            return Err(ControlError::invalid(
                "StateFeedback.gain",
                format!(
                    "{} rows × {:?} for {nx} states",
                    gain.len(),
                    gain.first().map(Vec::len)
                ),
                format!("3 rows of as many states as the road shift, at most {MAX_PLANT_STATE}"),
                "build the gain from the same linearisation as the shift",
            ));
        }
        let bad = gain.iter().flatten().chain(shift).find(|v| !v.is_finite());
        if let Some(v) = bad {
            return Err(ControlError::invalid(
                "StateFeedback",
                v,
                "finite gains and shift",
                "check the weights the gain was computed from",
            ));
        }
        let mut g = [[0.0; MAX_PLANT_STATE]; 3];
        let mut t = [0.0; MAX_PLANT_STATE];
        for (row, src) in g.iter_mut().zip(gain) {
            row[..nx].copy_from_slice(src);
        }
        t[..nx].copy_from_slice(shift);
        Ok(Self {
            gain: g,
            shift: t,
            nx,
            weighting: None,
        })
    }

    /// The same, with the weighting filter `w` fed back beside the state.
    pub fn with_weighting(self, w: WeightingFeedback) -> Self {
        Self {
            weighting: Some(w),
            ..self
        }
    }

    /// `−K ξ − K_w x_w` for the state `xi` and the measured body acceleration `acc` [m/s²],
    /// which advances the weighting filter (if any) by one sample.
    pub fn sample(&mut self, xi: &[f64], acc: f64) -> Commands {
        let mut u = self.commands(xi);
        if let Some(w) = &mut self.weighting {
            let uw = w.commands(acc);
            for (u, uw) in u.iter_mut().zip(uw) {
                *u += uw;
            }
        }
        u
    }

    /// Advances the weighting filter (if any) by one sample of the measured body acceleration
    /// `acc` [m/s²] and returns its states (none without one).
    pub fn advance_weighting(&mut self, acc: f64) -> &[f64] {
        match &mut self.weighting {
            Some(w) => w.advance(acc),
            None => &[],
        }
    }

    /// The weighting filter back to rest.
    pub fn reset(&mut self) {
        if let Some(w) = &mut self.weighting {
            w.reset();
        }
    }

    /// The road shift `T` (nx entries).
    pub fn shift(&self) -> &[f64] {
        &self.shift[..self.nx]
    }

    /// Number of states.
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// `ξ = x − T z_r` of the measured `state` and its road height.
    pub fn relative(&self, state: &PlantState) -> [f64; MAX_PLANT_STATE] {
        let mut xi = [0.0; MAX_PLANT_STATE];
        let n = self.nx.min(state.len);
        for ((xi, x), t) in xi.iter_mut().zip(&state.x).zip(&self.shift).take(n) {
            *xi = x - t * state.road_z;
        }
        xi
    }

    /// `−K ξ` for the state `xi` (at least `nx` entries).
    pub fn commands(&self, xi: &[f64]) -> Commands {
        self.gain
            .map(|row| -(0..self.nx).map(|j| row[j] * xi[j]).sum::<f64>())
    }
}

/// The full-state regulator (`lqr` mode).
#[derive(Debug, Clone, PartialEq)]
pub struct Lqr {
    feedback: StateFeedback,
    sample_period: f64,
}

impl Lqr {
    /// The regulator with `feedback`, sampled every `sample_period` [s].
    pub fn new(feedback: StateFeedback, sample_period: f64) -> Result<Self, ControlError> {
        crate::error::positive("Lqr.sample_period", sample_period)?;
        Ok(Self {
            feedback,
            sample_period,
        })
    }

    /// The gain and shift.
    pub fn feedback(&self) -> &StateFeedback {
        &self.feedback
    }
}

impl Controller for Lqr {
    fn update(&mut self, s: &Sensors) -> Commands {
        let xi = self.feedback.relative(&s.state);
        self.feedback.sample(&xi, s.body_acc)
    }

    fn reset(&mut self) {
        self.feedback.reset();
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_is_minus_the_gain_times_the_state_relative_to_the_road() {
        let f = StateFeedback::new(
            &[vec![1.0, 2.0], vec![0.0, -1.0], vec![3.0, 0.0]],
            &[1.0, 0.0],
        )
        .unwrap();
        let mut c = Lqr::new(f, 1e-3).unwrap();
        let mut state = PlantState {
            len: 2,
            road_z: 0.5,
            ..PlantState::default()
        };
        state.x[..2].copy_from_slice(&[1.5, 0.25]);
        // ξ = [1.5 − 0.5, 0.25] = [1, 0.25].
        let u = c.update(&Sensors {
            state,
            ..Sensors::default()
        });
        assert_eq!(u, [-1.5, 0.25, -3.0]);
    }

    #[test]
    fn a_gain_that_does_not_fit_its_shift_is_refused() {
        let e = StateFeedback::new(&[vec![1.0], vec![1.0], vec![1.0]], &[1.0, 0.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("StateFeedback.gain"), "{e}");
        let e = StateFeedback::new(&[vec![f64::NAN], vec![1.0], vec![1.0]], &[1.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("finite"), "{e}");
    }
}
