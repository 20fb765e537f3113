//! Natural cubic interpolating spline: C² through the knots, zero curvature at both ends.
//!
//! On `[x_i, x_{i+1}]` with `h = x_{i+1} − x_i`, `a = (x_{i+1} − x)/h`, `b = 1 − a`
//! (Press et al., *Numerical Recipes*, 3rd ed., §3.3):
//! `S = a y_i + b y_{i+1} + ((a³ − a) M_i + (b³ − b) M_{i+1}) h²/6`,
//! where the knot curvatures `M` solve
//! `h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (Δy_i/h_i − Δy_{i−1}/h_{i−1})`
//! with `M_0 = M_n = 0`. Outside the knots the spline holds its end value (slope and curvature 0).

/// Upper bounds of a spline's |dz/dx| and |d²z/dx²| over its knots' span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bounds {
    /// Bound on the slope |dz/dx| [-].
    pub slope: f64,
    /// Bound on the curvature |d²z/dx²| [1/m].
    pub curvature: f64,
}

/// A natural cubic spline through knots with strictly increasing abscissae.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CubicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    /// `Some(h)` when the knots are equally spaced by `h`: the interval is found by division.
    uniform: Option<f64>,
}

impl CubicSpline {
    /// The spline through `(x, y)`. The caller guarantees `x.len() == y.len() >= 2`, strictly
    /// increasing finite `x` and finite `y`, spaced so that nothing overflows (as [`checked`]
    /// verifies for data it does not make itself).
    ///
    /// [`checked`]: CubicSpline::checked
    pub(crate) fn new(x: Vec<f64>, y: Vec<f64>) -> Self {
        Self::build(x, y).0
    }

    /// The spline through `(x, y)` (same requirements on the knots as [`CubicSpline::new`])
    /// with bounds on its slope and curvature, or the index of the first knot at which its
    /// value, slope or curvature is not finite (knots so close, far apart or high that the
    /// arithmetic overflows).
    pub(crate) fn checked(x: Vec<f64>, y: Vec<f64>) -> (Self, Result<Bounds, usize>) {
        let (spline, bad) = Self::build(x, y);
        let bounds = match bad {
            Some(k) => Err(k),
            None => spline.bounds(),
        };
        (spline, bounds)
    }

    /// Knot `k` as `(x, y)`.
    pub(crate) fn knot(&self, k: usize) -> (f64, f64) {
        (self.x[k], self.y[k])
    }

    /// Bounds on slope and curvature, or the first knot at which they are not finite.
    fn bounds(&self) -> Result<Bounds, usize> {
        let spline = self;
        let (x, y, m) = (&spline.x, &spline.y, &spline.m);
        if let Some(k) = m.iter().position(|m| !m.is_finite()) {
            return Err(k);
        }
        let mut bounds = Bounds {
            slope: 0.0,
            curvature: 0.0,
        };
        for i in 0..x.len() - 1 {
            let h = x[i + 1] - x[i];
            let mm = m[i].abs() + m[i + 1].abs();
            // |S| ≤ |y_i| + |y_{i+1}| + (|M_i| + |M_{i+1}|) h², |S'| ≤ |Δy/h| + (|M_i| + |M_{i+1}|) h
            // and every intermediate of `eval` is below these.
            let value = y[i].abs() + y[i + 1].abs() + mm * h * h;
            let slope = ((y[i + 1] - y[i]) / h).abs() + mm * h;
            if !(h.is_finite() && value.is_finite() && slope.is_finite()) {
                return Err(i + 1);
            }
            bounds.slope = bounds.slope.max(slope);
            bounds.curvature = bounds.curvature.max(mm);
        }
        if !(spline.end() - spline.start()).is_finite() {
            return Err(x.len() - 1);
        }
        Ok(bounds)
    }

    /// The spline, and the first knot whose equation did not stay finite.
    fn build(x: Vec<f64>, y: Vec<f64>) -> (Self, Option<usize>) {
        let n = x.len();
        debug_assert!(n >= 2 && y.len() == n);
        let mut m = vec![0.0; n];
        let mut bad = None;
        if n > 2 {
            // Thomas algorithm on the interior equations i = 1 … n−2.
            let mut c_prime = vec![0.0; n];
            let mut d_prime = vec![0.0; n];
            for i in 1..n - 1 {
                let h0 = x[i] - x[i - 1];
                let h1 = x[i + 1] - x[i];
                let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
                let diag = 2.0 * (h0 + h1) - h0 * c_prime[i - 1];
                c_prime[i] = h1 / diag;
                d_prime[i] = (rhs - h0 * d_prime[i - 1]) / diag;
                let finite = [rhs, diag, c_prime[i], d_prime[i]]
                    .iter()
                    .all(|v| v.is_finite());
                if !finite && bad.is_none() {
                    bad = Some(i);
                }
            }
            for i in (1..n - 1).rev() {
                m[i] = d_prime[i] - c_prime[i] * m[i + 1];
            }
        }
        let h = (x[n - 1] - x[0]) / (n - 1) as f64;
        let uniform = x
            .windows(2)
            .all(|w| ((w[1] - w[0]) - h).abs() <= 1e-9 * h)
            .then_some(h);
        (CubicSpline { x, y, m, uniform }, bad)
    }

    /// First knot abscissa.
    pub(crate) fn start(&self) -> f64 {
        self.x[0]
    }

    /// Last knot abscissa.
    pub(crate) fn end(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// Value, first and second derivative at `x`.
    pub(crate) fn eval(&self, x: f64) -> (f64, f64, f64) {
        let n = self.x.len();
        if x.is_nan() {
            return (f64::NAN, f64::NAN, f64::NAN);
        }
        if x <= self.x[0] {
            return (self.y[0], 0.0, 0.0);
        }
        if x >= self.x[n - 1] {
            return (self.y[n - 1], 0.0, 0.0);
        }
        let i = match self.uniform {
            Some(h) => (((x - self.x[0]) / h) as usize).min(n - 2),
            None => self.x.partition_point(|&xi| xi <= x) - 1,
        };
        // Guard against rounding in the uniform index.
        let i = if x < self.x[i] {
            i.saturating_sub(1)
        } else {
            i
        };
        let i = if i + 1 < n - 1 && x >= self.x[i + 1] {
            i + 1
        } else {
            i
        };
        let h = self.x[i + 1] - self.x[i];
        let a = (self.x[i + 1] - x) / h;
        let b = 1.0 - a;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i], self.m[i + 1]);
        let z = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        let dz =
            (y1 - y0) / h - (3.0 * a * a - 1.0) / 6.0 * h * m0 + (3.0 * b * b - 1.0) / 6.0 * h * m1;
        let d2z = a * m0 + b * m1;
        (z, dz, d2z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_with_zero_end_curvature_exactly_on_a_line() {
        let x: Vec<f64> = (0..5).map(|i| i as f64 * 0.5).collect();
        let y: Vec<f64> = x.iter().map(|v| 2.0 * v - 1.0).collect();
        let s = CubicSpline::new(x, y);
        let (z, dz, d2z) = s.eval(1.3);
        assert!((z - 1.6).abs() < 1e-12 && (dz - 2.0).abs() < 1e-12 && d2z.abs() < 1e-12);
    }

    #[test]
    fn is_continuous_in_value_slope_and_curvature_at_knots() {
        let x = vec![0.0, 0.3, 1.0, 1.2, 2.5, 3.0];
        let y = vec![0.0, 1.0, -0.5, 0.2, 0.7, 0.0];
        let s = CubicSpline::new(x.clone(), y.clone());
        for (k, &xk) in x.iter().enumerate().take(5).skip(1) {
            let l = s.eval(xk - 1e-9);
            let r = s.eval(xk + 1e-9);
            assert!((s.eval(xk).0 - y[k]).abs() < 1e-12);
            assert!((l.0 - r.0).abs() < 1e-7 && (l.1 - r.1).abs() < 1e-6);
            assert!((l.2 - r.2).abs() < 1e-5);
        }
    }
}
