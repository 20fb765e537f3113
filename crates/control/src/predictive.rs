//! The constrained model predictive controller (`mpc` mode): at each sample the plan of an
//! [`Mpc`] from the measured state of its design plant, `[ξ; x_w]` (the leg's state relative to
//! the road under the tyre, as `lqr` takes it, and the `Wk` filter's states run on the
//! accelerometer as the regulators run them), and the road velocities ahead that the look-ahead
//! sensor reaches ([`crate::RoadPreview::velocities`]); its first move is applied. The road
//! velocities known beyond the plan's horizon enter through the terminal cost, as the preview
//! regulator's cost-to-go values them ([`Mpc::solve_with`]), so that the whole look-ahead is
//! used whatever the horizon.
//!
//! A sample whose QP fails applies the last plan shifted ([`Mpc::solve`]) and says so through
//! [`Controller::fell_back`], so that the run counts it.

use crate::{Commands, ControlError, Controller, Mpc, MpcStats, Sensors, StateFeedback};
use nalgebra::DVector;

/// The `mpc` mode's controller.
#[derive(Debug)]
pub struct Predictive {
    mpc: Mpc,
    /// The road shift and the weighting filter (its gain unused).
    reference: StateFeedback,
    /// The cost-to-go's terms `p_j` in the road velocity `j` samples past the horizon.
    beyond: Vec<DVector<f64>>,
    velocities: Vec<f64>,
    state: Vec<f64>,
    terminal: DVector<f64>,
    sample_period: f64,
    last_fallbacks: u64,
    fell_back: bool,
}

impl Predictive {
    /// The controller of `mpc`, whose state is `reference`'s (the leg's states, relative to
    /// the road by its shift) followed by its weighting filter's, the road velocities past its
    /// horizon valued by `beyond` (`p_j`, [`crate::PreviewGains::cost_to_go`], `mpc.nx()`
    /// each), sampled every `sample_period` [s].
    pub fn new(
        mpc: Mpc,
        reference: StateFeedback,
        beyond: Vec<DVector<f64>>,
        sample_period: f64,
    ) -> Result<Self, ControlError> {
        crate::error::positive("Predictive.sample_period", sample_period)?;
        if let Some(p) = beyond.iter().find(|p| p.len() != mpc.nx()) {
            return Err(ControlError::invalid(
                "Predictive.beyond",
                format!("{} entries", p.len()),
                format!("{} (the plan's states)", mpc.nx()),
                "take the cost-to-go of the same design",
            ));
        }
        Ok(Self {
            velocities: vec![0.0; mpc.horizon() + beyond.len()],
            state: Vec::with_capacity(mpc.nx()),
            terminal: DVector::zeros(mpc.nx()),
            beyond,
            mpc,
            reference,
            sample_period,
            last_fallbacks: 0,
            fell_back: false,
        })
    }

    /// What the solver has done so far.
    pub fn stats(&self) -> MpcStats {
        self.mpc.stats()
    }
}

impl Controller for Predictive {
    fn update(&mut self, s: &Sensors<'_>) -> Commands {
        let xi = self.reference.relative(&s.state);
        let nx = self.reference.nx();
        self.state.clear();
        self.state.extend_from_slice(&xi[..nx]);
        let filter = self.reference.advance_weighting(s.body_acc);
        self.state.extend_from_slice(filter);
        let known = s
            .preview
            .velocities(s.state.road_z, self.sample_period, &mut self.velocities);
        let n = self.mpc.horizon();
        self.terminal.fill(0.0);
        for (p, w) in self
            .beyond
            .iter()
            .zip(self.velocities[..known].iter().skip(n))
        {
            self.terminal.axpy(*w, p, 1.0);
        }
        let u = self.mpc.solve_with(
            &self.state,
            &self.velocities[..known],
            self.terminal.as_slice(),
        );
        let fallbacks = self.mpc.stats().fallbacks;
        self.fell_back = fallbacks > self.last_fallbacks;
        self.last_fallbacks = fallbacks;
        std::array::from_fn(|i| u.get(i).copied().unwrap_or(0.0))
    }

    fn reset(&mut self) {
        self.mpc.reset();
        self.reference.reset();
        self.last_fallbacks = 0;
        self.fell_back = false;
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }

    fn fell_back(&self) -> Option<bool> {
        Some(self.fell_back)
    }
}
