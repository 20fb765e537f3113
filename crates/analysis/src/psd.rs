//! Power spectral density estimates.
