//! The optimal linear preview regulator (`preview-lqr` mode): `lqr`'s state feedback from the
//! discrete Riccati solution at the sample period, plus feedforward of the road ahead,
//! `u = −K ξ − Σ_{i<N} K_i w_i` ([`crate::SampledLq::preview`]).
//!
//! `w_i` is the mean road velocity over the `i`-th sample ahead: the heights at the two ends of
//! the tyre's travel in that sample, `(z((i+1) v T) − z(i v T)) / T`, the first one the height
//! under the tyre (the road height the state is taken relative to, [`crate::PlantState::road_z`])
//! and the others the look-ahead sensor's ([`crate::RoadPreview`]), linear between its points.
//! A height beyond the sensor's reach is taken as the last one seen: no velocity is assumed
//! where nothing is known, as the design assumes. The gains do not depend on how far the sensor
//! sees (`K_i` is the same whatever the chain's length) nor on the speed, which only sets where
//! the `i`-th sample lies ahead: one regulator serves every look-ahead and speed, and uses the
//! gains the reading reaches.
//!
//! Summed by parts, the feedforward is on the heights themselves, `Σ (K_i − K_{i−1}) z_i / T`
//! plus its two ends: noise on a height is weighted by how fast the gains change along the
//! chain, not by `1/T`.

use crate::{Commands, ControlError, Controller, Sensors, StateFeedback};

/// The preview regulator.
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewLqr {
    feedback: StateFeedback,
    /// `K_i` on the road velocity `i` samples ahead [N per m/s].
    gains: Vec<Commands>,
    /// The road velocities ahead of the last sample (a workspace, one per gain).
    velocities: Vec<f64>,
    sample_period: f64,
}

impl PreviewLqr {
    /// The regulator with `feedback` (`K` on the state, the road shift and the weighting
    /// filter) and the preview gains `gains` (`K_0 …`), sampled every `sample_period` [s].
    pub fn new(
        feedback: StateFeedback,
        gains: Vec<Commands>,
        sample_period: f64,
    ) -> Result<Self, ControlError> {
        crate::error::positive("PreviewLqr.sample_period", sample_period)?;
        if let Some(v) = gains.iter().flatten().find(|v| !v.is_finite()) {
            return Err(ControlError::invalid(
                "PreviewLqr.gains",
                v,
                "finite preview gains",
                "check the weights the gains were computed from",
            ));
        }
        Ok(Self {
            velocities: vec![0.0; gains.len()],
            feedback,
            gains,
            sample_period,
        })
    }

    /// The state feedback.
    pub fn feedback(&self) -> &StateFeedback {
        &self.feedback
    }

    /// The preview gains `K_0 …` [N per m/s].
    pub fn gains(&self) -> &[Commands] {
        &self.gains
    }
}

impl Controller for PreviewLqr {
    fn update(&mut self, s: &Sensors<'_>) -> Commands {
        let xi = self.feedback.relative(&s.state);
        let mut u = self.feedback.sample(&xi, s.body_acc);
        let known = s
            .preview
            .velocities(s.state.road_z, self.sample_period, &mut self.velocities);
        for (k, w) in self.gains.iter().zip(&self.velocities[..known]) {
            for (u, k) in u.iter_mut().zip(k) {
                *u -= k * w;
            }
        }
        u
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
    use crate::{PlantState, RoadPreview};

    #[test]
    fn the_road_ahead_is_fed_forward_as_velocities_per_sample() {
        let f = StateFeedback::new(&[vec![1.0], vec![0.0], vec![0.0]], &[1.0]).unwrap();
        // Two gains, 10 m/s, 0.1 s: the velocities over [0, 1] m and [1, 2] m ahead.
        let gains = vec![[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 5.0]];
        let mut c = PreviewLqr::new(f, gains, 0.1).unwrap();
        let heights = [0.1, 0.2, 0.4, 0.5, 0.7];
        let mut state = PlantState {
            len: 1,
            road_z: 0.1,
            ..PlantState::default()
        };
        state.x[0] = 0.1;
        let s = Sensors {
            state,
            preview: RoadPreview {
                heights: &heights,
                start: 0.0,
                spacing: 0.5,
                speed: 10.0,
            },
            ..Sensors::default()
        };
        let u = c.update(&s);
        // ξ = 0; the heights 1 m and 2 m ahead are 0.4 and 0.7: w_0 = (0.4 − 0.1)/0.1 = 3,
        // w_1 = (0.7 − 0.4)/0.1 = 3; 3 m ahead is beyond the reading, so K_2 is not used.
        assert!(
            (u[0] + 6.0).abs() < 1e-12 && (u[1] + 9.0).abs() < 1e-12,
            "{u:?}"
        );
        assert_eq!(u[2], 0.0);
        // Without a preview the road ahead is taken as level.
        let u = c.update(&Sensors {
            state,
            ..Sensors::default()
        });
        assert_eq!(u, [0.0; 3]);
    }
}
