//! Analysis of recorded channels: statistics, spectra, transmissibility.
#![warn(missing_docs)]

pub mod input_file;
pub mod metrics;
pub mod number;
pub mod psd;
pub mod stats;
