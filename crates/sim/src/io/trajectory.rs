//! Recorded channels: a table of named columns in SI units, written as CSV.

use kangaroo_analysis::ChannelStats;
use std::io::Write;

/// The recorded channels, in column order. Angles in degrees; the unit is in each name.
///
/// Lines and muscles are named by line: `foot`, `calf`, `thigh` (the paper's PAM 1
/// "gastrocnemius", 2 and 3). Per muscle, `<line>_pam_force_n` is the tension it delivers (0 in
/// passive mode), `<line>_pam_command_n` the controller's held command (a change around the bias
/// tension in the `bias` realisation), `<line>_pam_pressure_bar` the actual gauge pressure in
/// bar, `<line>_pam_contraction_pct` the geometric contraction `100 (l0 − l)/l0` of the line in
/// percent (not clamped to the datasheet range). `theta1_deg` … `theta4_deg` are the absolute
/// angles of rods 1–4 from +x (Table 4's θ1…θ4; the bump stops carry the same names).
pub const COLUMNS: &[&str] = &[
    "t_s",
    "road_z_m",
    "road_vz_mps",
    "road_acc_mps2",
    "body_z_m",
    "body_vel_mps",
    "body_acc_mps2",
    "wheel_z_m",
    "theta1_deg",
    "theta2_deg",
    "theta3_deg",
    "theta4_deg",
    "foot_deflection_m",
    "calf_deflection_m",
    "thigh_deflection_m",
    "foot_force_n",
    "calf_force_n",
    "thigh_force_n",
    "foot_pam_force_n",
    "calf_pam_force_n",
    "thigh_pam_force_n",
    "tyre_force_n",
    "suspension_deflection_m",
    "kinetic_energy_j",
    "potential_energy_j",
    "dissipated_energy_j",
    "road_work_j",
    "actuator_work_j",
    "energy_error_j",
    "foot_pam_command_n",
    "calf_pam_command_n",
    "thigh_pam_command_n",
    "foot_pam_pressure_bar",
    "calf_pam_pressure_bar",
    "thigh_pam_pressure_bar",
    "foot_pam_contraction_pct",
    "calf_pam_contraction_pct",
    "thigh_pam_contraction_pct",
    "supply_pressure_bar",
];

/// Index of a column by name.
pub fn column(name: &str) -> Option<usize> {
    COLUMNS.iter().position(|c| *c == name)
}

/// A table of samples, one row per recorded instant.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory {
    data: Vec<f64>,
}

impl Trajectory {
    /// An empty trajectory with room for `rows` rows.
    pub fn with_capacity(rows: usize) -> Self {
        Self {
            data: Vec::with_capacity(rows * COLUMNS.len()),
        }
    }

    /// Appends one row (in [`COLUMNS`] order).
    pub fn push(&mut self, row: &[f64; COLUMNS.len()]) {
        self.data.extend_from_slice(row);
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.data.len() / COLUMNS.len()
    }

    /// `true` when no row was recorded.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// One column, copied out.
    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        let c = column(name)?;
        Some(
            self.data
                .chunks_exact(COLUMNS.len())
                .map(|r| r[c])
                .collect(),
        )
    }

    /// Statistics of every column but time, in column order.
    pub fn stats(&self) -> Vec<(&'static str, ChannelStats)> {
        COLUMNS[1..]
            .iter()
            .filter_map(|&name| Some((name, ChannelStats::of(&self.channel(name)?)?)))
            .collect()
    }

    /// Writes the table as CSV with a header row. Numbers are rounded to
    /// [`SIGNIFICANT_DIGITS`](kangaroo_analysis::SIGNIFICANT_DIGITS) and written in Rust's
    /// shortest round-trip form, so the file is identical on every machine and a time reads
    /// `0.009`.
    pub fn write_csv(&self, w: impl Write) -> std::io::Result<()> {
        write_csv_rows(w, COLUMNS, self.data.chunks_exact(COLUMNS.len()))
    }
}

/// Writes a CSV table: a header of `columns`, then a line per row of `rows`, each number as
/// [`crate::io::output::number`] writes it (the form of every `trajectory.csv`).
pub(crate) fn write_csv_rows<'a>(
    mut w: impl Write,
    columns: &[&str],
    rows: impl Iterator<Item = &'a [f64]>,
) -> std::io::Result<()> {
    writeln!(w, "{}", columns.join(","))?;
    let mut line = String::new();
    for row in rows {
        line.clear();
        for (i, v) in row.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            line.push_str(&crate::io::output::number(*v));
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}
