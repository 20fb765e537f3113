//! Pneumatic artificial muscles (Festo DMSP-20) acting along the leg's force lines.
#![warn(missing_docs)]
