//! Where the half car is read: the seat on its body ([`Seat`]), each wheel carrier's slide and
//! each corner's bump stops ([`Probes`]), and the metrics' sample of an evaluation
//! ([`sample`]).

use crate::vehicle::plant::VehiclePlant;
use kangaroo_analysis::VehicleSample;
use kangaroo_mechanics::{Joint, PointRef};
use serde::Serialize;

/// Where the seat is, in the body: `x` forward of the CG and `z` above it [m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Seat {
    /// Forward of the CG [m].
    pub x_m: f64,
    /// Above the CG [m].
    pub z_m: f64,
}

impl Seat {
    /// The seat `x` forward of the CG and `z` above it [m] (the default's where not given) on the
    /// body of `model`'s half car:
    /// each within ± its wheelbase of the CG, else an error naming `--seat-x` or `--seat-z`.
    pub fn on(
        model: &crate::model::model_file::Model,
        x: Option<f64>,
        z: Option<f64>,
    ) -> Result<Self, crate::error::ModelError> {
        let default = Self::default();
        let (x, z) = (x.unwrap_or(default.x_m), z.unwrap_or(default.z_m));
        let wheelbase = model.vehicle.as_ref().map_or(0.0, |v| v.wheelbase_m);
        for (key, v) in [("--seat-x", x), ("--seat-z", z)] {
            if !(v.is_finite() && v.abs() <= wheelbase) {
                return Err(crate::error::ModelError::Invalid {
                    key: key.into(),
                    value: v.to_string(),
                    allowed: format!(
                        "a seat on the body, within ±vehicle.wheelbase_m = {wheelbase} m of the CG [m]"
                    ),
                });
            }
        }
        Ok(Self { x_m: x, z_m: z })
    }
}

impl Default for Seat {
    /// A front seat: 0.25 m ahead of the CG and 0.3 m above it (`docs/model.md`).
    fn default() -> Self {
        Self {
            x_m: 0.25,
            z_m: 0.3,
        }
    }
}

/// Where a run reads the half car: the seat, each wheel carrier's slide coordinate and each
/// corner's bump stops.
pub(crate) struct Probes {
    seat: PointRef,
    slides: [usize; 2],
    stops: [std::ops::Range<usize>; 2],
}

impl Probes {
    /// The probes of `car` with the seat `seat`.
    pub(crate) fn of(car: &kangaroo_mechanics::HalfCar, seat: Seat) -> Self {
        let slides = car.corners.map(|c| match car.system.bodies[c.wheel].joint {
            Joint::Prismatic { coord, .. } => coord,
            _ => unreachable!("a wheel carrier slides on the body"),
        });
        let stop_end = |i: usize| {
            car.corners
                .get(i + 1)
                .map_or(car.system.stops.len(), |d| d.first_stop)
        };
        Self {
            seat: car.body_point(seat.x_m, seat.z_m),
            slides,
            stops: [
                car.corners[0].first_stop..stop_end(0),
                car.corners[1].first_stop..stop_end(1),
            ],
        }
    }
}

/// The metrics' sample of the plant's last evaluation.
pub(crate) fn sample(plant: &VehiclePlant<'_>, probes: &Probes) -> VehicleSample {
    let (s, ws, car) = (&plant.car.system, &plant.ws, plant.car);
    let acc = |p: &PointRef| {
        let kin = s.point(ws, p);
        let mut a = kin.bias;
        for (k, qdd) in ws.qdd.iter().enumerate().take(s.coords.len()) {
            a[0] += kin.j[0][k] * qdd;
            a[1] += kin.j[1][k] * qdd;
        }
        a
    };
    let pitch_coord = match s.bodies[car.body].joint {
        Joint::Revolute { coord, .. } => coord,
        _ => unreachable!("the body pitches on a pin"),
    };
    let contact =
        |r: &std::ops::Range<usize>| ws.stops[r.clone()].iter().any(|st| st.penetration > 0.0);
    VehicleSample {
        cg_acc_mps2: acc(&car.centroid)[1],
        seat_acc_mps2: acc(&probes.seat),
        pitch_acc_radps2: ws.qdd[pitch_coord],
        tyre_force_n: [ws.tyres[0].force, ws.tyres[1].force],
        deflection_m: [ws.q[probes.slides[0]], ws.q[probes.slides[1]]],
        stop_contact: [contact(&probes.stops[0]), contact(&probes.stops[1])],
    }
}
