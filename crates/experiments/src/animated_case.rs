//! The run of a reproduction that its report animates: the impulse case's pothole (Table 6: a
//! raised-cosine dip of 0.1 m at 36 km/h) in the paper's fuzzy mode (section 4.2), recorded at
//! every controller sample. It is the reproduction's own run of that case, made again whole:
//! the reproduction keeps only the channels of its tables and figures ([`crate::Trace`]).

use crate::cases::Case;
use crate::error::ExperimentError;
use kangaroo_sim::{Mode, Model, RunError, Scenario, Trajectory, run};

/// The name of the animated run within its case.
pub const ANIMATED_RUN: &str = "pothole";

/// The mode the animated run is made in, where its case runs it (else the case's first mode).
pub const ANIMATED_MODE: Mode = Mode::Fuzzy;

/// A run recorded whole, for an animation.
#[derive(Debug, Clone)]
pub struct AnimatedCase {
    /// The case's label (`impulse`).
    pub case: String,
    /// The run's name within it ([`ANIMATED_RUN`]).
    pub run: String,
    /// The controller mode.
    pub mode: Mode,
    /// The vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Every recorded channel.
    pub trajectory: Trajectory,
}

/// The animated run of `cases` under `model` (`None` when no case has a pothole run).
pub fn animated_case(
    model: &Model,
    cases: &[Case],
) -> Result<Option<AnimatedCase>, ExperimentError> {
    let found = cases.iter().find_map(|c| {
        let (_, spec) = c.runs.iter().find(|(name, _)| name == ANIMATED_RUN)?;
        Some((c, spec))
    });
    let Some((case, spec)) = found else {
        return Ok(None);
    };
    let mode = if case.modes.contains(&ANIMATED_MODE) {
        ANIMATED_MODE
    } else {
        match case.modes.first() {
            Some(&m) => m,
            None => return Ok(None),
        }
    };
    let scenario = Scenario {
        road: spec.clone(),
        speed_kmh: case.speed_kmh,
        duration: case.duration_s,
        record_every: 1,
    };
    let err = |source: RunError| ExperimentError::Run {
        case: format!(
            "{} ({ANIMATED_RUN}), {} mode, animated",
            case.key,
            mode.name()
        ),
        source,
    };
    let mut controller = mode.controller(model).map_err(|e| err(e.into()))?;
    let out = run(model, &scenario, controller.as_mut()).map_err(err)?;
    Ok(Some(AnimatedCase {
        case: case.label.clone(),
        run: ANIMATED_RUN.into(),
        mode,
        speed_kmh: case.speed_kmh,
        trajectory: out.trajectory,
    }))
}
