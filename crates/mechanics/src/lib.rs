//! Planar multibody mechanics in minimal coordinates.
#![warn(missing_docs)]
