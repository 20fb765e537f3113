//! FMI 2.0 (later).
