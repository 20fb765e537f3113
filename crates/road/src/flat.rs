//! The flat road: no excitation at all.

use serde::{Deserialize, Serialize};

use crate::{Road, RoadSample};

/// A perfectly flat road, `z(t) = 0`. Used for static equilibrium and free-decay runs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Flat;

impl Road for Flat {
    fn sample(&self, _t: f64) -> RoadSample {
        RoadSample::default()
    }
}
