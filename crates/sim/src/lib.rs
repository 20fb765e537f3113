//! Simulation: integrators, the plant, the driver loop and recorded channels.
#![warn(missing_docs)]
