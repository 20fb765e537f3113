//! Prints our statistics of the paper's Table 6 road inputs beside the printed values,
//! for both ISO 8608 generation methods: `cargo run -p kangaroo-road --example table6`.

use kangaroo_road::{IsoMethod, RoadError, Table6Options, table6_comparison};

fn cell(v: Option<f64>) -> String {
    v.map_or("*".to_string(), |v| format!("{v:.4}"))
}

fn main() -> Result<(), RoadError> {
    for method in [IsoMethod::Harmonic, IsoMethod::Filtered] {
        let opts = Table6Options {
            method,
            ..Table6Options::default()
        };
        println!("method = {}", method.name());
        println!(
            "{:<8} {:>5} | {:>26} | {:>26} | {:>30} | {:>30}",
            "road",
            "km/h",
            "z min/max/rms paper [m]",
            "z min/max/rms ours [m]",
            "a min/max/rms paper [m/s2]",
            "a min/max/rms ours [m/s2]"
        );
        for row in table6_comparison(&opts)? {
            let p = &row.paper;
            let o = &row.ours;
            println!(
                "{:<8} {:>5} | {:>8} {:>8} {:>8} | {:>8.4} {:>8.4} {:>8.4} | {:>9} {:>9} {:>9} | {:>9.2} {:>9.2} {:>9.2}",
                row.case.label,
                row.case.speed_kmh,
                cell(p.z[0]),
                cell(p.z[1]),
                cell(p.z[2]),
                o.z[0],
                o.z[1],
                o.z[2],
                cell(p.a[0]),
                cell(p.a[1]),
                cell(p.a[2]),
                o.a[0],
                o.a[1],
                o.a[2]
            );
        }
        println!();
    }
    Ok(())
}
