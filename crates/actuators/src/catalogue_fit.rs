//! The static force of a Festo DMSP-20 as its catalogue draws it: a six-parameter function of
//! pressure and contraction, fitted by least squares to points of Festo's force–contraction
//! diagram.

use crate::BAR;

/// A point of the DMSP-20 force–contraction diagram: `(gauge pressure [bar], contraction [-],
/// force [N])`.
pub type CataloguePoint = (f64, f64, f64);

/// The points [`CatalogueFit::DMSP20`] is fitted to.
///
/// The 4 and 6 bar points are read off Festo's DMSP-20
/// force–contraction diagram (Fluidic Muscle DMSP datasheet, force against contraction at
/// 0–6 bar): 1500 N at 6 bar and 0 % (the rated force), 1470, 1100, 785 and 300 N at 1, 5, 10
/// and 20 %; 1080 N at 4 bar and 0 %, 450 N at 10 %. The last point says that a muscle without pressure at its
/// nominal length pulls nothing, where every curve of the diagram starts.
pub const DMSP20_POINTS: [CataloguePoint; 8] = [
    (6.0, 0.00, 1500.0),
    (6.0, 0.01, 1470.0),
    (6.0, 0.05, 1100.0),
    (6.0, 0.10, 785.0),
    (6.0, 0.20, 300.0),
    (4.0, 0.00, 1080.0),
    (4.0, 0.10, 450.0),
    (0.0, 0.00, 0.0),
];

/// The catalogue force law, with `p` the gauge pressure in bar and `ε` the contraction:
///
/// ```text
/// F_s(p, ε) = θ1 p + θ2 p² + θ3 p ε + θ4 p (1 − exp(−(ε/ε_k)²)) + θ5 ε      [N]
/// ```
///
/// It is of the kind Sárosi fits to Festo fluidic muscles (an approximation function of
/// pressure and contraction with six parameters, found by least squares against measured or
/// catalogue curves: J. Sárosi, *Elimination of the hysteresis effect of PAM actuator:
/// modelling and experimental studies*, Tehnički vjesnik 22(6), 2015, 1489–1494), with terms
/// chosen for the DMSP-20's diagram: `θ2 p²` bends the force at no contraction under
/// proportionality (1080 N at 4 bar, 1500 N at 6 bar, 0 N at 0 bar), and the Gaussian knee at
/// `ε_k` ≈ 4.7 % gives the curve's flat start (−2 % over the first 1 %) before its steep part
/// (−25 % from 1 to 5 %). `θ5 ε` (negative) is the braid's own resistance to contraction, which
/// leaves a muscle without pressure slack.
///
/// The fit ([`fit`](Self::fit)): for each knee `ε_k` on a grid of 0.0001 from 0.0100 to 0.1000
/// the five θ are the linear least-squares solution over [`DMSP20_POINTS`]; the knee with the
/// smallest sum of squares is kept. The coefficients below are what that gives (the test
/// `catalogue_fit` recomputes them); its largest error is 1.0 % of the point (6 bar, 1 %).
///
/// The force is quadratic in p with `θ2 < 0`, and it rises with pressure over 0–6 bar at every
/// contraction the model allows: `∂F/∂p = θ1 + 2 θ2 p + θ3 ε + θ4 (1 − e^…)` is at least
/// 135.6 N/bar (at 6 bar and 25 %), so it has one inverse ([`pressure_for`](Self::pressure_for)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatalogueFit {
    /// θ1 [N/bar].
    pub theta1: f64,
    /// θ2 [N/bar²].
    pub theta2: f64,
    /// θ3 [N/bar].
    pub theta3: f64,
    /// θ4 [N/bar].
    pub theta4: f64,
    /// θ5 \[N\].
    pub theta5: f64,
    /// The knee ε_k [-].
    pub knee: f64,
}

impl CatalogueFit {
    /// The fit of [`DMSP20_POINTS`].
    pub const DMSP20: Self = Self {
        theta1: 305.370_853_459_622_5,
        theta2: -8.842_713_364_905_949,
        theta3: -84.621_763_778_750_9,
        theta4: -42.480_706_545_740_02,
        theta5: -4_281.015_992_906_83,
        knee: 0.0471,
    };

    /// The five functions the θ multiply, at `p` \[bar\] and `ε`.
    fn basis(knee: f64, p: f64, eps: f64) -> [f64; 5] {
        let k = 1.0 - (-(eps / knee).powi(2)).exp();
        [p, p * p, p * eps, p * k, eps]
    }

    /// `d(basis)/dε` at `p` \[bar\] and `ε`.
    fn basis_slope(knee: f64, p: f64, eps: f64) -> [f64; 5] {
        let u = eps / knee;
        let dk = 2.0 * u / knee * (-u * u).exp();
        [0.0, 0.0, p, p * dk, 1.0]
    }

    fn thetas(&self) -> [f64; 5] {
        [
            self.theta1,
            self.theta2,
            self.theta3,
            self.theta4,
            self.theta5,
        ]
    }

    /// Static force F_s \[N\] at gauge pressure `p` \[Pa\] and contraction `eps`, not clamped.
    pub fn force(&self, eps: f64, p: f64) -> f64 {
        let b = Self::basis(self.knee, p / BAR, eps);
        self.thetas().iter().zip(b).map(|(t, x)| t * x).sum()
    }

    /// `∂F_s/∂ε` \[N\] at gauge pressure `p` \[Pa\].
    pub fn force_slope(&self, eps: f64, p: f64) -> f64 {
        let b = Self::basis_slope(self.knee, p / BAR, eps);
        self.thetas().iter().zip(b).map(|(t, x)| t * x).sum()
    }

    /// `∂F_s/∂p` [N/Pa] at gauge pressure `p` \[Pa\].
    pub fn pressure_slope(&self, eps: f64, p: f64) -> f64 {
        let k = 1.0 - (-(eps / self.knee).powi(2)).exp();
        (self.theta1 + 2.0 * self.theta2 * p / BAR + self.theta3 * eps + self.theta4 * k) / BAR
    }

    /// The gauge pressure \[Pa\] at which the static force is `force` \[N\] at `eps`: the root of
    /// `θ2 x² + g x + h − F = 0` (x in bar, `g = θ1 + θ3 ε + θ4 (1 − e^…)`, `h = θ5 ε`) on the
    /// rising branch, `x = 2 (F − h) / (g + √(g² + 4 θ2 (F − h)))`, which stays exact as θ2 → 0.
    /// NaN where the force is beyond the top of the parabola.
    pub fn pressure_for(&self, eps: f64, force: f64) -> f64 {
        let k = 1.0 - (-(eps / self.knee).powi(2)).exp();
        let g = self.theta1 + self.theta3 * eps + self.theta4 * k;
        let rhs = force - self.theta5 * eps;
        let disc = g * g + 4.0 * self.theta2 * rhs;
        2.0 * rhs / (g + disc.sqrt()) * BAR
    }

    /// The least-squares fit of `points` described on [`CatalogueFit`], with its residuals
    /// (model − point) \[N\] in the order of the points.
    pub fn fit(points: &[CataloguePoint]) -> (Self, Vec<f64>) {
        let mut best: Option<(f64, Self, Vec<f64>)> = None;
        for i in 100..=1000 {
            let knee = f64::from(i) * 1e-4;
            let Some(theta) = least_squares(points, knee) else {
                continue;
            };
            let fit = Self {
                theta1: theta[0],
                theta2: theta[1],
                theta3: theta[2],
                theta4: theta[3],
                theta5: theta[4],
                knee,
            };
            let residuals: Vec<f64> = points
                .iter()
                .map(|&(p, e, f)| fit.force(e, p * BAR) - f)
                .collect();
            let sse: f64 = residuals.iter().map(|r| r * r).sum();
            if best.as_ref().is_none_or(|(s, _, _)| sse < *s) {
                best = Some((sse, fit, residuals));
            }
        }
        let (_, fit, residuals) = best.expect("the grid has knees with a solution");
        (fit, residuals)
    }
}

/// The five θ minimising the sum of squares at `knee`: the normal equations solved by Gaussian
/// elimination with partial pivoting; `None` if they are singular.
fn least_squares(points: &[CataloguePoint], knee: f64) -> Option<[f64; 5]> {
    let mut m = [[0.0; 6]; 5];
    for &(p, e, f) in points {
        let b = CatalogueFit::basis(knee, p, e);
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += b[i] * b[j];
            }
            m[i][5] += b[i] * f;
        }
    }
    for c in 0..5 {
        let pivot = (c..5).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))?;
        m.swap(c, pivot);
        if m[c][c].abs() < 1e-300 {
            return None;
        }
        let pivot_row = m[c];
        for (r, row) in m.iter_mut().enumerate() {
            if r != c {
                let f = row[c] / pivot_row[c];
                for (x, p) in row.iter_mut().zip(pivot_row).skip(c) {
                    *x -= f * p;
                }
            }
        }
    }
    Some(std::array::from_fn(|i| m[i][5] / m[i][i]))
}
