//! Every road's `vz` and `az` are the exact time derivatives of its `z`: compared against
//! central finite differences (of `z` for `vz`, of `vz` for `az`) at several instants.

use kangaroo_road::{MeasuredProfile, Road, RoadSpec};

fn check(name: &str, road: &dyn Road, times: &[f64]) {
    let h = 1e-6;
    for &t in times {
        let s = road.sample(t);
        let fd_v = (road.sample(t + h).z - road.sample(t - h).z) / (2.0 * h);
        let fd_a = (road.sample(t + h).vz - road.sample(t - h).vz) / (2.0 * h);
        let tol_v = 1e-5 * (s.vz.abs() + 1e-3);
        let tol_a = 1e-5 * (s.az.abs() + 1e-1);
        assert!(
            (s.vz - fd_v).abs() <= tol_v,
            "{name} t={t}: vz {} vs fd {fd_v}",
            s.vz
        );
        assert!(
            (s.az - fd_a).abs() <= tol_a,
            "{name} t={t}: az {} vs fd {fd_a}",
            s.az
        );
    }
}

#[test]
fn derivatives_are_exact_for_every_kind() {
    let times = [0.5312, 0.5671, 0.5843, 0.6123, 1.2345, 3.3301, 7.7777];
    let specs = [
        "flat",
        "sine:amplitude=0.02,frequency=3.3,phase=0.4",
        "sweep:f_start=0.5,f_end=10,duration=8",
        "sweep:f_start=0.5,f_end=10,duration=8,law=linear",
        "bump",
        "pothole",
        "bump:shape=quintic,length=2",
        "step",
        "step:height=-0.1,shape=quintic",
        "iso8608:class=C",
        "iso8608:class=H,spacing=linear,harmonics=50",
        "iso8608:class=D,method=filtered,duration=10",
    ];
    for spec in specs {
        let road = RoadSpec::parse(spec).unwrap().build(10.0).unwrap();
        // Event flanks end at 0.5 + L/v; keep away from those curvature jumps.
        check(spec, road.as_ref(), &times);
    }
}

#[test]
fn measured_profile_derivatives_follow_the_chain_rule() {
    let csv: String = std::iter::once("distance_m,elevation_m\n".to_string())
        .chain((0..40).map(|i| {
            let x = i as f64 * 0.7 + 0.1 * (i as f64).sin();
            format!("{x},{}\n", 0.02 * (0.9 * x).sin() + 0.005 * (3.1 * x).cos())
        }))
        .collect();
    let profile = MeasuredProfile::from_csv(&csv, "test").unwrap();
    let (z0, dz0, d2z0) = profile.at_distance(3.3);
    let v = 12.0;
    let road = profile.drive(v, kangaroo_road::Extend::Error, 2.0).unwrap();
    let s = road.sample(3.3 / v);
    assert!(
        (s.z - z0).abs() < 1e-15
            && (s.vz - v * dz0).abs() < 1e-12
            && (s.az - v * v * d2z0).abs() < 1e-9
    );
    check("measured", &road, &[0.1234, 0.5678, 1.0101, 2.0202]);
}
