//! Morris elementary effects (Morris 1991, *Technometrics* 33(2) 161–174), for screening: which
//! parameters of a study matter at all.
//!
//! In the unit cube `[0, 1]ᵏ` on a grid of `p` levels `{0, 1/(p−1), …, 1}`, each of `r`
//! trajectories starts at a random grid point and moves one parameter at a time, in a random
//! order, by `Δ = p / (2 (p − 1))` (up where that stays in the cube, else down), so a trajectory
//! is `k + 1` points. Parameter `i`'s elementary effect on a trajectory is
//! `EEᵢ = (y(x + Δ eᵢ) − y(x)) / Δ` (in units of the output per unit range), and over the `r`
//! trajectories
//!
//! - `μ` = mean of `EEᵢ` (signed: effects of opposite sign cancel),
//! - `μ*` = mean of `|EEᵢ|` (Campolongo, Cariboni and Saltelli 2007, *Environ. Model. Softw.*
//!   22(10) 1509–1518: the measure to rank by),
//! - `σ` = standard deviation of `EEᵢ` (n − 1): large for a parameter that acts non-linearly or
//!   through interactions.
//!
//! Discrete choices take the unit coordinates of [`crate::param_space`], so a step of Δ moves a
//! choice by about `Δ · (number of choices)` places.

use crate::error::StudyError;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use serde::Serialize;

/// A Morris design: `trajectories` paths on a grid of `levels` levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct MorrisDesign {
    /// Number of parameters k.
    pub dim: usize,
    /// Trajectories r.
    pub trajectories: usize,
    /// Grid levels p (even, ≥ 2; 4 is the usual choice).
    pub levels: usize,
    /// Seed of the starting points and step orders.
    pub seed: u64,
}

/// One parameter's Morris measures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MorrisIndex {
    /// Mean elementary effect μ.
    pub mu: f64,
    /// Mean absolute elementary effect μ* (Campolongo et al. 2007).
    pub mu_star: f64,
    /// Standard deviation σ of the elementary effects (n − 1; 0 for one).
    pub sigma: f64,
    /// Elementary effects behind the numbers (trajectories whose two points both have a value).
    pub effects: usize,
}

impl MorrisDesign {
    /// A design, checked: at least one trajectory, an even number of levels ≥ 2.
    pub fn new(
        dim: usize,
        trajectories: usize,
        levels: usize,
        seed: u64,
    ) -> Result<Self, StudyError> {
        if trajectories == 0 {
            return Err(StudyError::input(
                "--samples",
                trajectories,
                "Morris needs at least 1 trajectory (10–20 is usual)",
            ));
        }
        if levels < 2 || !levels.is_multiple_of(2) {
            return Err(StudyError::input(
                "--levels",
                levels,
                "an even number of grid levels, at least 2 (4 is usual)",
            ));
        }
        Ok(Self {
            dim,
            trajectories,
            levels,
            seed,
        })
    }

    /// The step Δ = p / (2 (p − 1)) in unit coordinates.
    pub fn delta(&self) -> f64 {
        self.levels as f64 / (2.0 * (self.levels as f64 - 1.0))
    }

    /// Number of points: r (k + 1).
    pub fn len(&self) -> usize {
        self.trajectories * (self.dim + 1)
    }

    /// `true` when the design has no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The points in unit coordinates, trajectory after trajectory, `k + 1` each.
    pub fn points(&self) -> Vec<Vec<f64>> {
        let (k, p, delta) = (self.dim, self.levels, self.delta());
        let step = 1.0 / (p as f64 - 1.0);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut pick = |n: usize| (rng.next_u64() % n as u64) as usize;
        let mut out = Vec::with_capacity(self.len());
        for _ in 0..self.trajectories {
            let mut x: Vec<f64> = (0..k).map(|_| pick(p) as f64 * step).collect();
            let mut order: Vec<usize> = (0..k).collect();
            for i in (1..k).rev() {
                order.swap(i, pick(i + 1));
            }
            out.push(x.clone());
            for &i in &order {
                x[i] = if x[i] + delta <= 1.0 + 1e-12 {
                    x[i] + delta
                } else {
                    x[i] - delta
                };
                out.push(x.clone());
            }
        }
        out
    }

    /// The measures of each parameter from `points` (as [`MorrisDesign::points`] returns) and
    /// the output `y` at each (NaN where a run failed: the effects that need it are left out).
    pub fn indices(&self, points: &[Vec<f64>], y: &[f64]) -> Vec<MorrisIndex> {
        let k = self.dim;
        let mut effects: Vec<Vec<f64>> = vec![Vec::new(); k];
        for t in 0..self.trajectories {
            for j in 0..k {
                let (a, b) = (t * (k + 1) + j, t * (k + 1) + j + 1);
                let Some(i) = (0..k).find(|&i| points[a][i] != points[b][i]) else {
                    continue;
                };
                let ee = (y[b] - y[a]) / (points[b][i] - points[a][i]);
                if ee.is_finite() {
                    effects[i].push(ee);
                }
            }
        }
        effects.iter().map(|e| summarise(e)).collect()
    }
}

fn summarise(e: &[f64]) -> MorrisIndex {
    let n = e.len();
    if n == 0 {
        return MorrisIndex {
            mu: f64::NAN,
            mu_star: f64::NAN,
            sigma: f64::NAN,
            effects: 0,
        };
    }
    let mu = e.iter().sum::<f64>() / n as f64;
    let mu_star = e.iter().map(|v| v.abs()).sum::<f64>() / n as f64;
    let sigma = if n > 1 {
        (e.iter().map(|v| (v - mu).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    MorrisIndex {
        mu,
        mu_star,
        sigma,
        effects: n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(design: &MorrisDesign, f: impl Fn(&[f64]) -> f64) -> Vec<MorrisIndex> {
        let pts = design.points();
        let y: Vec<f64> = pts.iter().map(|x| f(x)).collect();
        design.indices(&pts, &y)
    }

    #[test]
    fn trajectories_stay_on_the_grid_and_move_one_parameter_by_delta() {
        let d = MorrisDesign::new(5, 7, 4, 3).unwrap();
        let pts = d.points();
        assert_eq!(pts.len(), 42);
        for t in 0..7 {
            let mut moved = [false; 5];
            for j in 0..5 {
                let (a, b) = (&pts[t * 6 + j], &pts[t * 6 + j + 1]);
                let changed: Vec<usize> = (0..5).filter(|&i| a[i] != b[i]).collect();
                assert_eq!(changed.len(), 1);
                let i = changed[0];
                assert!(((a[i] - b[i]).abs() - d.delta()).abs() < 1e-12);
                assert!(!moved[i], "each parameter moves once");
                moved[i] = true;
            }
        }
        for x in pts.iter().flatten() {
            assert!((0.0..=1.0).contains(x));
            assert!(
                (x * 3.0 - (x * 3.0).round()).abs() < 1e-9,
                "{x} on the 4-level grid"
            );
        }
        assert_eq!(pts, d.points(), "same seed, same design");
    }

    #[test]
    fn a_linear_function_has_its_slopes_as_mu_star_and_no_spread() {
        let d = MorrisDesign::new(4, 10, 4, 1).unwrap();
        let m = run(&d, |x| 10.0 * x[0] - 5.0 * x[1] + x[2]);
        for (i, want) in [10.0, -5.0, 1.0, 0.0].into_iter().enumerate() {
            assert!((m[i].mu - want).abs() < 1e-9, "{i}: {:?}", m[i]);
            assert!((m[i].mu_star - want.abs()).abs() < 1e-9);
            assert!(m[i].sigma < 1e-9);
            assert_eq!(m[i].effects, 10);
        }
    }

    /// Sobol's g-function, `Π (|4xᵢ − 2| + aᵢ) / (1 + aᵢ)`: the smaller `aᵢ`, the more
    /// parameter `i` matters (Saltelli et al. 2008, *Global Sensitivity Analysis: The Primer*,
    /// §3.5). Its effects are of both signs, so μ ≈ 0 while μ* ranks the parameters.
    #[test]
    fn mu_star_ranks_the_g_function_parameters_and_mu_misses_them() {
        let a = [0.0, 1.0, 4.5, 9.0, 99.0, 99.0];
        let d = MorrisDesign::new(6, 40, 4, 7).unwrap();
        let m = run(&d, |x| {
            x.iter()
                .zip(a)
                .map(|(x, a)| ((4.0 * x - 2.0).abs() + a) / (1.0 + a))
                .product()
        });
        for i in 0..3 {
            assert!(m[i].mu_star > 1.5 * m[i + 1].mu_star, "{i}: {m:?}");
        }
        assert!(m[4].mu_star < 0.05 && m[5].mu_star < 0.05, "{m:?}");
        assert!(m[0].mu.abs() < 0.5 * m[0].mu_star, "{m:?}");
        assert!(m[0].sigma > 0.5, "x0 interacts with the others: {m:?}");
    }

    #[test]
    fn failed_points_drop_only_their_effects() {
        let d = MorrisDesign::new(3, 5, 4, 2).unwrap();
        let pts = d.points();
        let mut y: Vec<f64> = pts.iter().map(|x| 2.0 * x[0] + x[1]).collect();
        y[0] = f64::NAN;
        let m = d.indices(&pts, &y);
        assert_eq!(m.iter().map(|m| m.effects).sum::<usize>(), 14);
        assert!((m[0].mu_star - 2.0).abs() < 1e-9 && (m[1].mu_star - 1.0).abs() < 1e-9);
    }

    #[test]
    fn bad_designs_name_the_flag() {
        assert!(
            MorrisDesign::new(3, 0, 4, 1)
                .unwrap_err()
                .to_string()
                .contains("--samples")
        );
        assert!(
            MorrisDesign::new(3, 5, 3, 1)
                .unwrap_err()
                .to_string()
                .contains("--levels")
        );
    }
}
