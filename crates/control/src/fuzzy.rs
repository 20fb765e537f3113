//! A two-input (E, EC), three-output fuzzy controller with scaling factors, on any Mamdani system.

use crate::error::{ControlError, finite, positive};
use crate::fis::from_fis;
use crate::mamdani::Mamdani;
use crate::spec::MamdaniSpec;
use crate::surface::Surface;
use crate::{Commands, Controller, Sensors};
use serde::{Deserialize, Serialize};

/// Scaling (quantisation) factors and signal processing around the fuzzy system (Eq. 12).
///
/// The fuzzy system works on quantised universes; the physical signals are mapped as
/// `E_q = K_e · E`, `EC_q = K_ec · EC` and `F_i = K_Fpi · U_i`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FuzzyScaling {
    /// Input scaling factor K_e [s²/m] (Eq. 12: 0.3, mapping E ∈ [−10, 10] m/s² onto [−3, 3]).
    pub k_e: f64,
    /// Input scaling factor K_ec [s³/m] (Eq. 12: 0.5, mapping EC ∈ [−6, 6] onto [−3, 3]).
    pub k_ec: f64,
    /// Output scaling factors K_Fp1, K_Fp2, K_Fp3 [N] (Eq. 12: 250, 66.7, 283.3). A negative factor
    /// reverses that line's sign convention.
    pub k_u: [f64; 3],
    /// Sample period T_s [s] at which `update` is called (default 1 ms).
    pub sample_period: f64,
    /// Time constant of the first-order low-pass filter on EC [s]; 0 = unfiltered (default).
    pub ec_filter_time_constant: f64,
    /// Desired body acceleration [m/s²] (paper: 0).
    pub desired_body_acc: f64,
}

impl Default for FuzzyScaling {
    fn default() -> Self {
        Self {
            k_e: 0.3,
            k_ec: 0.5,
            k_u: [250.0, 66.7, 283.3],
            sample_period: 1e-3,
            ec_filter_time_constant: 0.0,
            desired_body_acc: 0.0,
        }
    }
}

impl FuzzyScaling {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), ControlError> {
        positive("FuzzyScaling.k_e", self.k_e)?;
        positive("FuzzyScaling.k_ec", self.k_ec)?;
        for (i, &k) in self.k_u.iter().enumerate() {
            if !(k.is_finite() && k != 0.0) {
                let f = format!("FuzzyScaling.k_u[{i}]");
                return Err(ControlError::invalid(
                    f,
                    k,
                    "a finite non-zero number [N]",
                    "use e.g. 250",
                ));
            }
        }
        positive("FuzzyScaling.sample_period", self.sample_period)?;
        let tau = finite(
            "FuzzyScaling.ec_filter_time_constant",
            self.ec_filter_time_constant,
        )?;
        if tau < 0.0 {
            let f = "FuzzyScaling.ec_filter_time_constant";
            return Err(ControlError::invalid(
                f,
                tau,
                "≥ 0 s",
                "use 0 for no filter",
            ));
        }
        finite("FuzzyScaling.desired_body_acc", self.desired_body_acc)?;
        Ok(())
    }
}

/// Inputs and outputs a fuzzy system needs to drive the leg: (E, EC) in, (F_p1, F_p2, F_p3) out.
pub const LOOP_SHAPE: (usize, usize) = (2, 3);

/// Checks that `spec` has the shape [`LOOP_SHAPE`] the leg's loop needs; the error says which
/// count differs. Systems of any other shape can still be evaluated with [`Mamdani`].
pub fn check_loop_shape(spec: &MamdaniSpec) -> Result<(), ControlError> {
    let (n_in, n_out) = LOOP_SHAPE;
    for (what, n, want, names) in [
        ("inputs", spec.inputs.len(), n_in, "E, EC"),
        ("outputs", spec.outputs.len(), n_out, "F_p1, F_p2, F_p3"),
    ] {
        if n != want {
            return Err(ControlError::invalid(
                format!("fuzzy system '{}' number of {what}", spec.name),
                n,
                format!("{want} ({what} {names}) to drive the leg's PAM lines"),
                format!("load a system with {n_in} inputs and {n_out} outputs"),
            ));
        }
    }
    Ok(())
}

/// Fuzzy controller of the paper's structure (Fig. 5): E and EC in, three PAM forces out.
///
/// Each sample: `E_k = a_b,k − a_desired`; `EC_k = (E_k − E_{k−1}) / T_s` (0 at the first sample),
/// optionally low-pass filtered, `EC_f,k = EC_f,k−1 + α (EC_k − EC_f,k−1)` with
/// `α = T_s / (τ + T_s)`; then the Mamdani system is evaluated on `(K_e E_k, K_ec EC_f,k)` and
/// its outputs are multiplied by `K_Fpi`. A non-finite acceleration gives zero commands and
/// leaves the state unchanged.
#[derive(Debug, Clone)]
pub struct FuzzyController {
    engine: Mamdani,
    scaling: FuzzyScaling,
    prev_e: Option<f64>,
    ec_filtered: f64,
}

impl FuzzyController {
    /// Wraps an engine with 2 inputs (E, EC) and 3 outputs (F_p1, F_p2, F_p3).
    pub fn new(engine: Mamdani, scaling: FuzzyScaling) -> Result<Self, ControlError> {
        scaling.validate()?;
        check_loop_shape(engine.spec())?;
        Ok(Self {
            engine,
            scaling,
            prev_e: None,
            ec_filtered: 0.0,
        })
    }

    /// Reads a `.fis` text with 2 inputs and 3 outputs and wraps it.
    pub fn from_fis(text: &str, scaling: FuzzyScaling) -> Result<Self, ControlError> {
        Self::new(Mamdani::new(from_fis(text)?)?, scaling)
    }

    /// The fuzzy system.
    pub fn engine(&self) -> &Mamdani {
        &self.engine
    }

    /// The scaling factors.
    pub fn scaling(&self) -> &FuzzyScaling {
        &self.scaling
    }

    /// Stateless evaluation: forces [N] for physical E [m/s²] and EC [m/s³].
    pub fn forces(&mut self, e: f64, ec: f64) -> Commands {
        let s = self.scaling;
        let mut u = [0.0; 3];
        if self
            .engine
            .evaluate(&[s.k_e * e, s.k_ec * ec], &mut u)
            .is_err()
        {
            return [0.0; 3];
        }
        [s.k_u[0] * u[0], s.k_u[1] * u[1], s.k_u[2] * u[2]]
    }

    /// Physical universes of E [m/s²] and EC [m/s³]: the input ranges divided by K_e, K_ec.
    pub fn physical_input_ranges(&self) -> [[f64; 2]; 2] {
        let spec = self.engine.spec();
        let k = [self.scaling.k_e, self.scaling.k_ec];
        [0, 1].map(|i| spec.inputs[i].range.map(|r| r / k[i]))
    }

    /// Control surfaces (Fig. 7): the three forces on an `n_e × n_ec` grid spanning the physical
    /// input universes (each n ≥ 2).
    pub fn surface(&mut self, n_e: usize, n_ec: usize) -> Result<Surface, ControlError> {
        let [re, rec] = self.physical_input_ranges();
        let e = Surface::linspace("n_e", re, n_e)?;
        let ec = Surface::linspace("n_ec", rec, n_ec)?;
        Ok(self.surface_on(e, ec))
    }

    /// Control surfaces on given grids of E [m/s²] and EC [m/s³].
    pub fn surface_on(&mut self, e: Vec<f64>, ec: Vec<f64>) -> Surface {
        let mut forces = Vec::with_capacity(e.len() * ec.len());
        for &x in &e {
            for &y in &ec {
                forces.push(self.forces(x, y));
            }
        }
        Surface { e, ec, forces }
    }
}

impl Controller for FuzzyController {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        let s = self.scaling;
        let e = sensors.body_acc - s.desired_body_acc;
        if !e.is_finite() {
            return [0.0; 3];
        }
        let ec_raw = self.prev_e.map_or(0.0, |p| (e - p) / s.sample_period);
        let alpha = s.sample_period / (s.ec_filter_time_constant + s.sample_period);
        self.ec_filtered += alpha * (ec_raw - self.ec_filtered);
        self.prev_e = Some(e);
        self.forces(e, self.ec_filtered)
    }

    fn reset(&mut self) {
        self.prev_e = None;
        self.ec_filtered = 0.0;
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.scaling.sample_period)
    }
}
