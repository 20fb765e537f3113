//! The paper's figures as data panels (Fig. 12 a–j, Fig. 13 a–b and the baseline comparison),
//! and their drawing with plotters; the box plot of `kangaroo ensemble`'s distributions.

pub mod distribution;
pub mod draw;
pub mod fig12;
pub mod fig13;
pub mod panel;
pub mod sensitivity;

pub use panel::{Panel, Series};
