//! Control-surface data (the paper's Fig. 7) for plotting or CSV export.

use crate::error::ControlError;

/// The three output forces on a grid of (E, EC), row-major: E outer, EC inner.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// E grid [m/s²].
    pub e: Vec<f64>,
    /// EC grid [m/s³].
    pub ec: Vec<f64>,
    /// Forces [N] (F_p1, F_p2, F_p3) at `(e[i], ec[j])`, stored at index `i * ec.len() + j`.
    pub forces: Vec<[f64; 3]>,
}

impl Surface {
    /// `n` evenly spaced points from `range[0]` to `range[1]` inclusive (n ≥ 2); `field` names
    /// the count in errors.
    pub fn linspace(field: &str, range: [f64; 2], n: usize) -> Result<Vec<f64>, ControlError> {
        if n < 2 {
            return Err(ControlError::invalid(
                field,
                n,
                "at least 2 grid points",
                "use e.g. 41",
            ));
        }
        let step = (range[1] - range[0]) / (n - 1) as f64;
        Ok((0..n)
            .map(|i| {
                if i + 1 == n {
                    range[1]
                } else {
                    range[0] + step * i as f64
                }
            })
            .collect())
    }

    /// Forces at grid node `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> Option<[f64; 3]> {
        self.forces
            .get(i * self.ec.len() + j)
            .copied()
            .filter(|_| j < self.ec.len())
    }

    /// Long-format CSV: header `e_m_s2,ec_m_s3,f_p1_n,f_p2_n,f_p3_n`, one line per grid node.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("e_m_s2,ec_m_s3,f_p1_n,f_p2_n,f_p3_n\n");
        for (i, &e) in self.e.iter().enumerate() {
            for (j, &ec) in self.ec.iter().enumerate() {
                let f = self.forces[i * self.ec.len() + j];
                s.push_str(&format!("{e},{ec},{},{},{}\n", f[0], f[1], f[2]));
            }
        }
        s
    }
}
