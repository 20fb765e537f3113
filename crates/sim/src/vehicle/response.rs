//! The passive half car's frequency response to one road under both wheels: bounce and pitch
//! transmissibility, exact for the linearised half car ([`VehicleLinear`]).
//!
//! The rear wheel meets the road the front met `τ = L/v` earlier, so a road height `R e^{jωt}`
//! under the rear is `R e^{jω(t + τ)}` under the front. Per wheel `i`, the state's response to
//! its road is `x_i(ω) = T_i + (jωI − A)⁻¹ E_i jω` per metre (the static shift `T` and the
//! dynamic part of `ξ̇ = A ξ + E w`, `w = jω z`), and the vehicle's is
//! `x(ω) = x_f(ω) e^{jωτ} + x_r(ω)`. Heave and pitch are the body's coordinates; the seat's
//! vertical acceleration and the tyre loads are the linearisation's outputs `C ξ + F w`. The
//! wheelbase filters the body: for a half car whose ends decouple (dynamic index 1) the heave
//! is `|cos(ωτ/2)|` times an end's and vanishes where `ωτ = π`, and the pitch where `ωτ = 2π`
//! (Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, §5 "wheelbase filtering").

use crate::error::ModelError;
use crate::linear::linearise::Complex64;
use crate::model::model_file::Model;
use crate::vehicle::assemble::build_vehicle;
use crate::vehicle::plant::VehiclePlant;
use crate::vehicle::probe::Seat;
use crate::vehicle::regulator::VehicleLinear;
use nalgebra::DMatrix;
use serde::Serialize;

/// The columns of a half car's response, per metre of road height: heave at the CG [m/m],
/// pitch [rad/m], the seat's vertical acceleration [m/s² per m], the front and rear dynamic
/// tyre loads [N/m], and heave and pitch to the front and the rear wheel's road alone.
pub const VEHICLE_RESPONSE_COLUMNS: [&str; 10] = [
    "f_hz",
    "heave_m_per_m",
    "pitch_rad_per_m",
    "seat_acc_z_mps2_per_m",
    "front_tyre_load_n_per_m",
    "rear_tyre_load_n_per_m",
    "heave_front_road_m_per_m",
    "heave_rear_road_m_per_m",
    "pitch_front_road_rad_per_m",
    "pitch_rear_road_rad_per_m",
];

/// One frequency of the response: the magnitudes in the order of
/// [`VEHICLE_RESPONSE_COLUMNS`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VehicleResponseRow(pub [f64; VEHICLE_RESPONSE_COLUMNS.len()]);

/// The passive half car of `model` at `speed_mps` (the seat `seat`) at each of `freqs` [Hz].
pub fn vehicle_response(
    model: &Model,
    speed_mps: f64,
    seat: Seat,
    freqs: &[f64],
) -> Result<Vec<VehicleResponseRow>, ModelError> {
    crate::model::scenario::Scenario {
        road: kangaroo_road::RoadSpec::default(),
        speed_kmh: speed_mps * 3.6,
        duration: 1.0,
        record_every: 1,
    }
    .validate(model.control.sample_period.min(0.5))?;
    if let Some(bad) = freqs.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(ModelError::Invalid {
            key: "--freqs".into(),
            value: bad.to_string(),
            allowed: "frequencies > 0 [Hz]".into(),
        });
    }
    let build = build_vehicle(model)?;
    let road = kangaroo_road::Flat;
    let tau = build.params.wheelbase / speed_mps;
    let mut plant = VehiclePlant::new(&build.car, &road, tau);
    let lin = VehicleLinear::of(&mut plant, seat)?;
    let s = &build.car.system;
    let index = |name: &str| {
        s.independent()
            .iter()
            .position(|&k| s.coords[k].name == name)
            .unwrap_or(0)
    };
    let (heave, pitch) = (index("z_body"), index("pitch"));
    let nx = lin.nx();
    let c = |m: &DMatrix<f64>| m.map(|v| Complex64::new(v, 0.0));
    let (a, e, t, cc, f) = (c(&lin.a), c(&lin.e), c(&lin.t), c(&lin.c), c(&lin.f));
    freqs
        .iter()
        .map(|&hz| {
            let w = std::f64::consts::TAU * hz;
            let jw = Complex64::new(0.0, w);
            let m = DMatrix::<Complex64>::identity(nx, nx) * jw - &a;
            let xi = m
                .lu()
                .solve(&(&e * jw))
                .ok_or_else(|| ModelError::Invalid {
                    key: "vehicle".into(),
                    value: format!("its response at {hz} Hz"),
                    allowed: "a half car without an undamped mode at a frequency asked for".into(),
                })?;
            // Per wheel (columns front, rear): the state and the outputs per metre of road.
            let x = &xi + &t;
            let y = &cc * &xi + &f * jw;
            let lead = Complex64::from_polar(1.0, w * tau);
            let both = |row: Complex64, rear: Complex64| (row * lead + rear).norm();
            let mut r = [0.0; VEHICLE_RESPONSE_COLUMNS.len()];
            r[0] = hz;
            r[1] = both(x[(heave, 0)], x[(heave, 1)]);
            r[2] = both(x[(pitch, 0)], x[(pitch, 1)]);
            r[3] = both(y[(0, 0)], y[(0, 1)]);
            r[4] = both(y[(2, 0)], y[(2, 1)]);
            r[5] = both(y[(3, 0)], y[(3, 1)]);
            r[6] = x[(heave, 0)].norm();
            r[7] = x[(heave, 1)].norm();
            r[8] = x[(pitch, 0)].norm();
            r[9] = x[(pitch, 1)].norm();
            Ok(VehicleResponseRow(r))
        })
        .collect()
}

/// Writes `rows` as CSV: a header of [`VEHICLE_RESPONSE_COLUMNS`], then a line per frequency.
pub fn write_vehicle_response_csv(
    rows: &[VehicleResponseRow],
    w: impl std::io::Write,
) -> std::io::Result<()> {
    crate::io::trajectory::write_csv_rows(
        w,
        &VEHICLE_RESPONSE_COLUMNS,
        rows.iter().map(|r| &r.0[..]),
    )
}
