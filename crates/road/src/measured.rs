//! Measured road profiles: elevation against distance, read from a CSV file.
//!
//! The file has two columns, distance [m] and elevation [m], separated by a comma (or
//! semicolon, tab or spaces). The first line may be a header; lines that are empty or start
//! with `#` are skipped. Distances must increase strictly; at least 4 points are needed.
//! The profile is a natural cubic spline in distance (C²), met at `x = x_first + v t`:
//! `ż = v dz/dx` and `z̈ = v² d²z/dx²` exactly. Before the first and after the last point the
//! road holds the end elevation.

use crate::error::check_speed;
use crate::spline::CubicSpline;
use crate::{Road, RoadError, RoadSample};

/// Fewest points a profile may have.
pub const MIN_POINTS: usize = 4;

/// A measured profile, elevation against distance.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    spline: CubicSpline,
    points: usize,
}

impl MeasuredProfile {
    /// Reads and parses the CSV file at `path`.
    pub fn from_file(path: &str) -> Result<Self, RoadError> {
        let text = std::fs::read_to_string(path).map_err(|e| RoadError::Io {
            path: path.to_string(),
            message: e.to_string(),
        })?;
        Self::from_csv(&text, path)
    }

    /// Parses CSV `text`; `source_name` (e.g. the path) is used in error messages.
    pub fn from_csv(text: &str, source_name: &str) -> Result<Self, RoadError> {
        let err = |line: usize, message: String| RoadError::Profile {
            source_name: source_name.to_string(),
            line,
            message,
        };
        let mut xs: Vec<f64> = Vec::new();
        let mut ys: Vec<f64> = Vec::new();
        let mut first_content = true;
        for (idx, raw) in text.lines().enumerate() {
            let line_no = idx + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line
                .split([',', ';', '\t', ' '])
                .filter(|f| !f.is_empty())
                .collect();
            let parsed: Option<Vec<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
            let is_header = first_content && parsed.is_none();
            first_content = false;
            if is_header {
                continue;
            }
            let values = match parsed {
                Some(v) if v.len() == 2 => v,
                Some(v) => {
                    return Err(err(
                        line_no,
                        format!(
                            "expected 2 columns (distance [m], elevation [m]), found {}",
                            v.len()
                        ),
                    ));
                }
                None => return Err(err(line_no, format!("`{line}` is not two numbers"))),
            };
            let (x, y) = (values[0], values[1]);
            if !x.is_finite() || !y.is_finite() {
                return Err(err(
                    line_no,
                    "distance and elevation must be finite (no NaN or inf)".into(),
                ));
            }
            if let Some(&prev) = xs.last().filter(|&&prev| x <= prev) {
                return Err(err(
                    line_no,
                    format!("distance {x} m does not increase (previous point is at {prev} m)"),
                ));
            }
            xs.push(x);
            ys.push(y);
        }
        if xs.len() < MIN_POINTS {
            return Err(err(
                0,
                format!("{} data points, at least {MIN_POINTS} are needed", xs.len()),
            ));
        }
        let points = xs.len();
        Ok(MeasuredProfile {
            spline: CubicSpline::new(xs, ys),
            points,
        })
    }

    /// Number of data points.
    pub fn len(&self) -> usize {
        self.points
    }

    /// Always false: a profile has at least [`MIN_POINTS`] points.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Covered distance, last minus first point [m].
    pub fn length(&self) -> f64 {
        self.spline.end() - self.spline.start()
    }

    /// `(z, dz/dx, d²z/dx²)` at distance `x` [m] from the first point.
    pub fn at_distance(&self, x: f64) -> (f64, f64, f64) {
        self.spline.eval(self.spline.start() + x)
    }

    /// This profile driven at `speed` [m/s].
    pub fn at_speed(self, speed: f64) -> Result<MeasuredRoad, RoadError> {
        check_speed(speed)?;
        Ok(MeasuredRoad {
            profile: self,
            speed,
        })
    }
}

/// A [`MeasuredProfile`] driven at a fixed speed.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRoad {
    /// The profile.
    pub profile: MeasuredProfile,
    /// Vehicle speed v [m/s].
    pub speed: f64,
}

impl Road for MeasuredRoad {
    fn sample(&self, t: f64) -> RoadSample {
        let v = self.speed;
        let (z, dz, d2z) = self.profile.at_distance(v * t);
        RoadSample {
            z,
            vz: v * dz,
            az: v * v * d2z,
        }
    }
}
