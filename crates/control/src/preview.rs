//! The road ahead of the tyre as a look-ahead sensor (a camera or lidar on the vehicle, or the
//! front wheel for the rear) reports it: heights on a uniform grid of distances ahead.

/// Road heights ahead of the tyre at one sampling instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RoadPreview<'a> {
    /// Road heights [m] at the distances `start + j · spacing` ahead of the tyre, `j = 0, 1, …`.
    pub heights: &'a [f64],
    /// Distance ahead of the tyre of the first height [m]: 0, or less for a sensor whose
    /// reading is `delay` old (`−v · delay`: the grid has moved past the tyre since).
    pub start: f64,
    /// Distance between two heights [m].
    pub spacing: f64,
    /// The vehicle's speed [m/s], which turns distances ahead into times.
    pub speed: f64,
}

impl RoadPreview<'_> {
    /// `true` without heights.
    pub fn is_empty(&self) -> bool {
        self.heights.is_empty()
    }

    /// Farthest distance ahead of the tyre that the heights reach [m].
    pub fn reach(&self) -> f64 {
        match self.heights.len() {
            0 => f64::NEG_INFINITY,
            n => self.start + (n - 1) as f64 * self.spacing,
        }
    }

    /// The mean road velocities over the next samples of `period` [s] as the tyre meets them,
    /// `(z((i+1) v T) − z(i v T)) / T`, from the height `under` the tyre on, into `out`, as
    /// many as the reading reaches (at most `out.len()`); returns how many.
    pub fn velocities(&self, under: f64, period: f64, out: &mut [f64]) -> usize {
        let step = self.speed * period;
        if self.is_empty() || step.is_nan() || step <= 0.0 {
            return 0;
        }
        let mut z = under;
        for (i, w) in out.iter_mut().enumerate() {
            let Some(next) = self.height_at((i + 1) as f64 * step) else {
                return i;
            };
            *w = (next - z) / period;
            z = next;
        }
        out.len()
    }

    /// The height `distance` ahead of the tyre [m], linear between the grid's points; `None`
    /// outside the grid.
    pub fn height_at(&self, distance: f64) -> Option<f64> {
        let n = self.heights.len();
        if n == 0 || self.spacing.is_nan() || self.spacing <= 0.0 {
            return None;
        }
        let x = (distance - self.start) / self.spacing;
        // Within rounding of the grid's ends counts as on it.
        let last = (n - 1) as f64;
        if !(x >= -1e-9 && x <= last + 1e-9) {
            return None;
        }
        let x = x.clamp(0.0, last);
        let j = (x.floor() as usize).min(n.saturating_sub(2));
        if n == 1 {
            return Some(self.heights[0]);
        }
        let s = x - j as f64;
        Some(self.heights[j] + s * (self.heights[j + 1] - self.heights[j]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_between_the_grid_points_are_interpolated() {
        let h = [0.0, 1.0, 3.0];
        let p = RoadPreview {
            heights: &h,
            start: -0.5,
            spacing: 0.5,
            speed: 1.0,
        };
        assert_eq!(p.reach(), 0.5);
        assert_eq!(p.height_at(-0.5), Some(0.0));
        assert_eq!(p.height_at(0.0), Some(1.0));
        assert_eq!(p.height_at(0.25), Some(2.0));
        assert_eq!(p.height_at(0.5), Some(3.0));
        assert_eq!(p.height_at(0.6), None);
        assert_eq!(p.height_at(-0.6), None);
        assert_eq!(RoadPreview::default().height_at(0.0), None);
    }
}
