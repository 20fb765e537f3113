//! Measured CSV profiles: parsing, interpolation through the points, and clear errors.

use kangaroo_road::{Extend, MeasuredProfile, Road, RoadError, RoadSpec};

#[test]
fn passes_through_the_points_with_a_header_and_comments() {
    let csv = "# a measured road\ndistance [m],elevation [m]\n0,0\n1.0;0.01\n2.5\t-0.02\n\n4 0.0\n5,0.005\n";
    let p = MeasuredProfile::from_csv(csv, "t.csv").unwrap();
    assert_eq!(p.len(), 5);
    assert_eq!(p.length(), 5.0);
    for (x, z) in [
        (0.0, 0.0),
        (1.0, 0.01),
        (2.5, -0.02),
        (4.0, 0.0),
        (5.0, 0.005),
    ] {
        assert!((p.at_distance(x).0 - z).abs() < 1e-15);
    }
    // Natural end condition: no curvature at the ends; beyond them the road holds its level.
    assert!(p.at_distance(1e-9).2.abs() < 1e-6);
    assert_eq!(p.at_distance(7.0), (0.005, 0.0, 0.0));
}

fn line_of(csv: &str) -> (usize, String) {
    match MeasuredProfile::from_csv(csv, "bad.csv") {
        Err(RoadError::Profile { line, message, .. }) => (line, message),
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_files_name_the_line() {
    let (line, msg) = line_of("x_m,z_m\n0,0\n1,0\n1,0.1\n2,0\n3,0\n");
    assert_eq!(line, 4);
    assert!(msg.contains("does not increase"), "{msg}");
    let (line, msg) = line_of("0,0\n1,0\n2,NaN\n3,0\n");
    assert_eq!(line, 3);
    assert!(msg.contains("finite"), "{msg}");
    match MeasuredProfile::from_csv("0,0\n1,0\n2,0\n", "bad.csv") {
        Err(e @ RoadError::ProfileTooShort { points: 3, .. }) => {
            let msg = e.to_string();
            assert!(
                msg.contains("at least 4") && !msg.contains("line 0"),
                "{msg}"
            );
        }
        other => panic!("{other:?}"),
    }
    let (line, msg) = line_of("0,0\n1,0,3\n2,0\n3,0\n");
    assert_eq!(line, 2);
    assert!(msg.contains("2 columns"), "{msg}");
    let (line, msg) = line_of("x_m,z_m\n0,0\nabc,1\n2,0\n3,0\n");
    assert_eq!(line, 3);
    assert!(msg.contains("not 2 numbers"), "{msg}");
    let text = RoadError::Profile {
        source_name: "bad.csv".into(),
        line: 3,
        message: "m".into(),
    }
    .to_string();
    assert!(text.contains("bad.csv") && text.contains("line 3"));
}

#[test]
fn spec_builds_from_a_file() {
    let path =
        std::env::temp_dir().join(format!("kangaroo_road_measured_{}.csv", std::process::id()));
    std::fs::write(&path, "x_m,z_m\n0,0\n1,0.01\n2,0\n3,-0.01\n4,0\n").unwrap();
    let spec = RoadSpec::parse(&format!("measured:file={}", path.display())).unwrap();
    let road = spec.build(2.0).unwrap();
    assert!((road.sample(0.5).z - 0.01).abs() < 1e-15);
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn header_units_scale_the_columns() {
    // Was: an `elevation_mm` column read as metres.
    for (header, z) in [
        ("x_m,z_mm", 1e-3),
        ("distance [m],elevation [mm]", 1e-3),
        ("x_mm,z_m", 1.0),
        ("s_km;h_cm", 0.01),
    ] {
        let x_scale = if header.starts_with("x_mm") {
            1e-3
        } else if header.starts_with("s_km") {
            1e3
        } else {
            1.0
        };
        let sep = if header.contains(';') { ";" } else { "," };
        let csv = format!("{header}\n0{sep}0\n1{sep}10\n2{sep}0\n3{sep}-10\n4{sep}0\n");
        let p = MeasuredProfile::from_csv(&csv, "u.csv").unwrap();
        assert!((p.length() - 4.0 * x_scale).abs() < 1e-12, "{header}");
        assert!(
            (p.at_distance(x_scale).0 - 10.0 * z).abs() < 1e-12,
            "{header}"
        );
    }
}

#[test]
fn the_profile_kangaroo_road_writes_reads_back() {
    let csv =
        "t_s,x_m,z_m,vz_mps,az_mps2\n0,0,0,0,0\n0.1,1,0.01,0,0\n0.2,2,0,0,0\n0.3,3,-0.01,0,0\n";
    let p = MeasuredProfile::from_csv(csv, "road.csv").unwrap();
    assert_eq!(p.len(), 4);
    assert!((p.at_distance(1.0).0 - 0.01).abs() < 1e-15);
}

#[test]
fn headers_without_units_or_with_unknown_ones_are_refused() {
    for (header, words) in [
        ("x,z", vec!["no unit", "x_m"]),
        ("x_m,elevation_in", vec!["unit `in`", "mm"]),
        ("x_m,grade_pct", vec!["not a profile column", "x_m,z_mm"]),
        ("x_m,z_m,z_mm", vec!["more than one elevation"]),
        (
            "x_m,t_s",
            vec!["needs a distance column", "and an elevation column"],
        ),
    ] {
        let (line, msg) = line_of(&format!("{header}\n0,0\n1,0\n2,0\n3,0\n"));
        assert_eq!(line, 1, "{header}");
        for w in words {
            assert!(msg.contains(w), "{header}: `{w}` missing from {msg}");
        }
    }
}

#[test]
fn a_run_past_the_end_is_refused_unless_the_spec_says_what_follows() {
    use kangaroo_road::Extend;
    let csv = "x_m,z_m\n0,0\n1,0.01\n2,0\n3,-0.01\n4,0.02\n";
    let p = MeasuredProfile::from_csv(csv, "e.csv").unwrap();
    match p.clone().drive(2.0, Extend::Error, 2.5) {
        Err(e @ RoadError::ProfileEnds { .. }) => {
            let msg = e.to_string();
            assert!(
                msg.contains("covers 4 m") && msg.contains("at most 2"),
                "{msg}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(p.clone().drive(2.0, Extend::Error, 2.0).is_ok());
    let hold = p.clone().drive(2.0, Extend::Hold, 10.0).unwrap();
    assert_eq!(hold.sample(3.0).z, 0.02);
    let repeat = p.drive(2.0, Extend::Repeat, 10.0).unwrap();
    assert!(
        (repeat.sample(2.5).z - 0.01).abs() < 1e-15,
        "x = 5 m is x = 1 m again"
    );
}

#[test]
fn a_byte_order_mark_before_the_header_is_ignored() {
    let csv = "\u{feff}x_m,z_mm\n0,0\n1,10\n2,0\n3,-10\n";
    let p = MeasuredProfile::from_csv(csv, "bom.csv").unwrap();
    assert!((p.at_distance(1.0).0 - 0.01).abs() < 1e-15);
}

#[test]
fn points_too_close_for_the_spline_name_the_line() {
    // 1e-300 m apart and 0.45 m higher: the curvature overflows.
    let csv = "x_m,z_m\n0,0\n1e-300,0\n2e-300,0\n3e-300,0.45\n";
    let (line, msg) = line_of(csv);
    assert!((3..=5).contains(&line), "{line}: {msg}");
    assert!(
        (msg.contains("overflows") && msg.contains("drop or merge"))
            || (msg.contains("closer than") && msg.contains("merge the points")),
        "{msg}"
    );
    // Spaced 1 m apart, the same heights are a road.
    assert!(MeasuredProfile::from_csv("x_m,z_m\n0,0\n1,0\n2,0\n3,0.45\n", "ok.csv").is_ok());
}

#[test]
fn a_speed_at_which_a_steep_profile_overflows_is_refused() {
    let p = MeasuredProfile::from_csv("0,0\n1,1e4\n2,0\n3,0\n", "steep.csv").unwrap();
    let err = p.clone().drive(1e300, Extend::Hold, 1.0).unwrap_err();
    assert!(err.to_string().contains("`speed`"), "{err}");
    let road = p.drive(1.0, Extend::Hold, 1.0).unwrap();
    let s = road.sample(0.5);
    assert!(
        s.z.is_finite() && s.vz.is_finite() && s.az.is_finite(),
        "{s:?}"
    );
}
