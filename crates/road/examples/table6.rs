//! Prints our statistics of the paper's Table 6 road inputs beside the printed values, for both
//! band readings of the harmonic road and for the filtered road:
//! `cargo run --release -p kangaroo-road --example table6`.

use kangaroo_road::{Band, IsoMethod, RoadError, Table6Options, table6_comparison};

fn cell(v: Option<f64>) -> String {
    v.map_or("*".to_string(), |v| format!("{v:.4}"))
}

fn main() -> Result<(), RoadError> {
    let runs = [
        (Band::Paper, IsoMethod::Harmonic),
        (Band::Iso, IsoMethod::Harmonic),
        (Band::Iso, IsoMethod::Filtered),
    ];
    for (band, method) in runs {
        let opts = Table6Options {
            band,
            method,
            ..Table6Options::default()
        };
        println!("{}", opts.describe());
        println!(
            "{:<8} {:>5} | {:>17} | {:>17} | {:>8} | {:>17} | {:>17} | {:>8}",
            "road",
            "km/h",
            "z RMS paper [m]",
            "ours mean ± sd",
            "expected",
            "a RMS paper",
            "ours mean ± sd",
            "expected"
        );
        for row in table6_comparison(&opts)? {
            let e = row.expected_rms.unwrap_or([None, None]);
            println!(
                "{:<8} {:>5} | {:>17} | {:>8.4} ± {:<6.4} | {:>8} | {:>17} | {:>8.2} ± {:<6.2} | {:>8}",
                row.case.label,
                row.case.speed_kmh,
                cell(row.paper.z[2]),
                row.ours.z[2],
                row.sd.z[2],
                cell(e[0]),
                cell(row.paper.a[2]),
                row.ours.a[2],
                row.sd.a[2],
                cell(e[1]),
            );
        }
        println!();
    }
    Ok(())
}
