//! Compressed air: the free air the muscles draw from the supply, what the compressor spends to
//! deliver it, and (with valve-fed muscles) the valves' mass flow, saturation and the supply's
//! lowest pressure.
//!
//! The air drawn is counted per muscle, so that air one muscle vents is not netted against
//! another's filling:
//! - with valve-fed muscles it is the free-air volume of the mass that has flowed through the
//!   supply paths of the valves, which the caller integrates exactly
//!   ([`ValveSample::drawn_free_air_l`]);
//! - with an ideal or lagged pressure it is every increase of a muscle's free-air content
//!   (`p_abs V / p_atm`, isothermal) from one sample to the next, summed over the muscles.
//!
//! The ideal compressor power is the isothermal work of compressing that free air to the
//! supply's pressure, `p_atm Q_free ln((p_s + p_atm)/p_atm)` ([`AirPricing::ideal_j_per_l`]);
//! the shaft power divides it by the compressor's isothermal efficiency; the energy per km is
//! the shaft power over the speed. The valve and reservoir metrics are absent (NaN, written as
//! `null` and an empty CSV cell) without valve-fed muscles ([`ABSENT_WITHOUT_VALVES`]).

/// What the compressed air costs: the supply's isothermal work per litre of free air, the
/// compressor's efficiency and the vehicle's speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirPricing {
    /// Isothermal work of compressing one litre of free air to the supply pressure [J/l].
    pub ideal_j_per_l: f64,
    /// Isothermal efficiency of the compressor, ideal over shaft power [-].
    pub compressor_efficiency: f64,
    /// Forward speed [km/h], for the energy per km (none at or below 0).
    pub speed_kmh: f64,
}

impl Default for AirPricing {
    /// An 8 bar supply (`p_atm ln(9.01325/1.01325)` = 221.4 J/l) at an efficiency of 0.58 and
    /// 60 km/h.
    fn default() -> Self {
        let p_atm: f64 = 101_325.0;
        Self {
            ideal_j_per_l: 1e-3 * p_atm * ((8e5 + p_atm) / p_atm).ln(),
            compressor_efficiency: 0.58,
            speed_kmh: 60.0,
        }
    }
}

/// What valve-fed muscles measure at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ValveSample {
    /// Free air drawn from the supply since the start of the run [l].
    pub drawn_free_air_l: f64,
    /// Mass flow drawn from the supply by all valves now [kg/s].
    pub supply_mass_flow_kgps: f64,
    /// Whether each muscle's pressure loop asks for more than its valve can open (foot, calf,
    /// thigh).
    pub saturated: [bool; 3],
    /// Reservoir gauge pressure [Pa].
    pub supply_gauge_pa: f64,
}

/// The metrics that are absent (NaN) without valve-fed muscles.
pub const ABSENT_WITHOUT_VALVES: [&str; 6] = [
    "peak_mass_flow_kgps",
    "valve_saturated_fraction",
    "foot_valve_saturated_fraction",
    "calf_valve_saturated_fraction",
    "thigh_valve_saturated_fraction",
    "supply_pressure_min_pa",
];

/// The compressed-air accumulator.
#[derive(Debug, Clone)]
pub(crate) struct CompressedAir {
    pricing: AirPricing,
    dt: f64,
    time_s: f64,
    /// Free-air content of each muscle at the last sample [l].
    last_content: Option<[f64; 3]>,
    /// Air drawn, counted from the content increases [l].
    drawn_from_content_l: f64,
    /// The first and the last valve sample's drawn air [l].
    valve_drawn: Option<(f64, f64)>,
    peak_flow: f64,
    saturated_s: [f64; 3],
    supply_min: f64,
}

impl CompressedAir {
    pub(crate) fn new(pricing: AirPricing, dt: f64) -> Self {
        Self {
            pricing,
            dt,
            time_s: 0.0,
            last_content: None,
            drawn_from_content_l: 0.0,
            valve_drawn: None,
            peak_flow: 0.0,
            saturated_s: [0.0; 3],
            supply_min: f64::INFINITY,
        }
    }

    /// Takes each muscle's free-air content [l] and, with valve-fed muscles, their valves'
    /// sample.
    pub(crate) fn push(&mut self, content_l: [f64; 3], valve: Option<&ValveSample>) {
        let first = self.last_content.is_none();
        if let Some(last) = self.last_content {
            self.drawn_from_content_l += (0..3)
                .map(|i| (content_l[i] - last[i]).max(0.0))
                .sum::<f64>();
            self.time_s += self.dt;
        }
        self.last_content = Some(content_l);
        if let Some(v) = valve {
            let drawn = v.drawn_free_air_l;
            self.valve_drawn = Some(self.valve_drawn.map_or((drawn, drawn), |(a, _)| (a, drawn)));
            self.peak_flow = self.peak_flow.max(v.supply_mass_flow_kgps);
            self.supply_min = self.supply_min.min(v.supply_gauge_pa);
            if !first {
                for (s, &sat) in self.saturated_s.iter_mut().zip(&v.saturated) {
                    if sat {
                        *s += self.dt;
                    }
                }
            }
        }
    }

    /// The metrics so far, appended to `out`.
    pub(crate) fn write(&self, out: &mut Vec<(String, f64)>) {
        let per_s = |x: f64| {
            if self.time_s > 0.0 {
                x / self.time_s
            } else {
                0.0
            }
        };
        let drawn = match self.valve_drawn {
            Some((first, last)) => last - first,
            None => self.drawn_from_content_l,
        };
        let lps = per_s(drawn);
        let ideal = lps * self.pricing.ideal_j_per_l;
        let shaft = ideal / self.pricing.compressor_efficiency;
        let per_km = if self.pricing.speed_kmh > 0.0 {
            shaft / self.pricing.speed_kmh
        } else {
            f64::NAN
        };
        for (name, v) in [
            ("air_drawn_l", drawn),
            ("air_drawn_lps", lps),
            ("compressor_power_ideal_w", ideal),
            ("compressor_power_w", shaft),
            ("energy_per_km_wh", per_km),
        ] {
            out.push((name.into(), v));
        }
        let valve = self.valve_drawn.is_some();
        let or_absent = |x: f64| if valve { x } else { f64::NAN };
        let fraction = self.saturated_s.map(|s| or_absent(per_s(s)));
        let values = [
            or_absent(self.peak_flow),
            or_absent(fraction.iter().copied().fold(0.0, f64::max)),
            fraction[0],
            fraction[1],
            fraction[2],
            or_absent(self.supply_min),
        ];
        for (name, v) in ABSENT_WITHOUT_VALVES.iter().zip(values) {
            out.push(((*name).into(), v));
        }
    }
}
