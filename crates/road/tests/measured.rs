//! Measured CSV profiles: parsing, interpolation through the points, and clear errors.

use kangaroo_road::{MeasuredProfile, Road, RoadError, RoadSpec};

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
    let (line, msg) = line_of("x,z\n0,0\n1,0\n1,0.1\n2,0\n3,0\n");
    assert_eq!(line, 4);
    assert!(msg.contains("does not increase"), "{msg}");
    let (line, msg) = line_of("0,0\n1,0\n2,NaN\n3,0\n");
    assert_eq!(line, 3);
    assert!(msg.contains("finite"), "{msg}");
    let (line, msg) = line_of("0,0\n1,0\n2,0\n");
    assert_eq!(line, 0);
    assert!(msg.contains("at least 4"), "{msg}");
    let (line, msg) = line_of("0,0\n1,0,3\n2,0\n3,0\n");
    assert_eq!(line, 2);
    assert!(msg.contains("2 columns"), "{msg}");
    let (line, msg) = line_of("x,z\n0,0\nabc,1\n2,0\n3,0\n");
    assert_eq!(line, 3);
    assert!(msg.contains("not two numbers"), "{msg}");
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
    std::fs::write(&path, "d,z\n0,0\n1,0.01\n2,0\n3,-0.01\n4,0\n").unwrap();
    let spec = RoadSpec::parse(&format!("measured:file={}", path.display())).unwrap();
    let road = spec.build(2.0).unwrap();
    assert!((road.sample(0.5).z - 0.01).abs() < 1e-15);
    std::fs::remove_file(&path).unwrap();
}
