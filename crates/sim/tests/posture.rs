//! The leg's posture read back from recorded rows (`LegFigure`): the reference points of the
//! model at rest in closed form, the rods' lengths and the lines' recorded deflections kept in
//! every row of a run, the unrecorded slide of a `free_x` leg, stop contacts, and rows that
//! no run of the model could have recorded refused.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{LegFigure, Model, Posture, RecordedPose, RunOutput, Scenario, run};

const TOL: f64 = 1e-9;

fn close(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
}

fn polar(from: [f64; 2], length: f64, deg: f64) -> [f64; 2] {
    let r = deg.to_radians();
    [from[0] + length * r.cos(), from[1] + length * r.sin()]
}

fn rest_pose(m: &Model) -> RecordedPose {
    let p = &m.leg;
    RecordedPose {
        wheel_z_m: 0.0,
        body_z_m: 0.0,
        theta_deg: [
            p.metatarsal.angle_deg,
            p.tibia.angle_deg,
            p.femur.angle_deg,
            p.body.angle_deg,
        ],
    }
}

fn pothole(model: &Model) -> RunOutput {
    let scenario = Scenario {
        road: RoadSpec::parse("pothole").unwrap(),
        duration: 1.5,
        ..Scenario::default()
    };
    run(model, &scenario, &mut kangaroo_control::Passive).unwrap()
}

fn poses(out: &RunOutput) -> Vec<RecordedPose> {
    let ch = |n: &str| out.trajectory.channel(n).unwrap();
    let (w, b) = (ch("wheel_z_m"), ch("body_z_m"));
    let th: Vec<Vec<f64>> = (1..=4).map(|k| ch(&format!("theta{k}_deg"))).collect();
    (0..w.len())
        .map(|i| RecordedPose {
            wheel_z_m: w[i],
            body_z_m: b[i],
            theta_deg: [th[0][i], th[1][i], th[2][i], th[3][i]],
        })
        .collect()
}

fn length(s: [[f64; 2]; 2]) -> f64 {
    (s[1][0] - s[0][0]).hypot(s[1][1] - s[0][1])
}

#[test]
fn at_rest_every_point_is_the_models_reference_point() {
    let m = Model::default();
    let p = &m.leg;
    let mut fig = LegFigure::new(&m).unwrap();
    let pose = rest_pose(&m);
    let got = fig.posture(&pose, "rest").unwrap();
    let [t1, t2, t3, t4] = pose.theta_deg;
    let o = [0.0, 0.0];
    let heel = polar(o, p.metatarsal.length, t1);
    let ankle = polar(o, p.ankle_ratio * p.metatarsal.length, t1);
    let knee = polar(ankle, p.tibia.length, t2);
    let hip = polar(knee, p.femur.length, t3);
    let front = polar(hip, p.body.length, t4);
    assert!(close(got.wheel, o, TOL));
    assert!(close(got.rods[0][0], o, TOL) && close(got.rods[0][1], heel, TOL));
    assert!(close(got.ankle, ankle, TOL));
    assert!(close(got.rods[1][0], ankle, TOL) && close(got.rods[1][1], knee, TOL));
    assert!(close(got.rods[2][0], knee, TOL) && close(got.rods[2][1], hip, TOL));
    assert!(close(got.body[0], hip, TOL) && close(got.body[1], front, TOL));
    let centroid = polar(hip, p.body.length / 2.0, t4);
    assert!(close(got.body_centroid, centroid, TOL));
    // Table 4's lines: heel b to the middle of rod 2, middles of rods 2 and 3, knee to the
    // front end of the body.
    let mid2 = polar(ankle, p.tibia.length / 2.0, t2);
    let mid3 = polar(knee, p.femur.length / 2.0, t3);
    let want = [[heel, mid2], [mid2, mid3], [knee, front]];
    for (g, w) in got.lines.iter().zip(want) {
        assert!(
            close(g[0], w[0], TOL) && close(g[1], w[1], TOL),
            "{g:?} {w:?}"
        );
    }
    assert!(got.stops.iter().all(|s| !s.contact));
}

/// The checks of one posture against the model and the run's recorded channels.
fn check_row(m: &Model, got: &Posture, out: &RunOutput, i: usize) {
    let p = &m.leg;
    let lengths = [p.metatarsal.length, p.tibia.length, p.femur.length];
    for (rod, l) in got.rods.iter().zip(lengths) {
        assert!((length(*rod) - l).abs() < TOL, "row {i}: rod length");
    }
    assert!((length(got.body) - p.body.length).abs() < TOL);
    let along = [
        got.rods[0][0][0] + p.ankle_ratio * (got.rods[0][1][0] - got.rods[0][0][0]),
        got.rods[0][0][1] + p.ankle_ratio * (got.rods[0][1][1] - got.rods[0][0][1]),
    ];
    assert!(close(got.ankle, along, TOL) && close(got.rods[1][0], got.ankle, TOL));
    assert!(close(got.rods[1][1], got.rods[2][0], TOL));
    assert!(close(got.rods[2][1], got.body[0], 1e-7), "row {i}: hip");
    let ch = |n: &str| out.trajectory.channel(n).unwrap()[i];
    assert!((got.wheel[1] - ch("wheel_z_m")).abs() < TOL);
    // Each line's length is its static length plus the recorded deflection.
    let mut fig = LegFigure::new(m).unwrap();
    let rest = fig.posture(&rest_pose(m), "rest").unwrap();
    for (k, name) in ["foot", "calf", "thigh"].iter().enumerate() {
        let d = length(got.lines[k]) - length(rest.lines[k]);
        let want = ch(&format!("{name}_deflection_m"));
        assert!((d - want).abs() < 1e-8, "row {i}: {name} {d} vs {want}");
    }
    for s in &got.stops {
        let t = match s.name.as_str() {
            "theta1" => &p.stops.theta1,
            "theta2" => &p.stops.theta2,
            _ => &p.stops.theta3,
        };
        let angle = ch(&format!("{}_deg", s.name));
        assert_eq!(s.contact, angle < t.min_deg || angle > t.max_deg, "row {i}");
    }
}

#[test]
fn every_row_of_a_pothole_run_keeps_the_rods_and_the_lines_deflections() {
    let m = Model::default();
    let out = pothole(&m);
    let mut fig = LegFigure::new(&m).unwrap();
    let mut contacts = 0;
    for (i, pose) in poses(&out).iter().enumerate() {
        let got = fig.posture(pose, &format!("row {i}")).unwrap();
        check_row(&m, &got, &out, i);
        contacts += got.stops.iter().filter(|s| s.contact).count();
    }
    let recorded: u64 = out.events.bump_stops.iter().map(|s| s.contacts).sum();
    assert!(recorded > 0 && contacts > 0, "the pothole reaches a stop");
}

#[test]
fn a_free_x_leg_finds_its_wheel_slide_from_the_closed_loop() {
    let sets = ["variant.wheel=free_x", "variant.metatarsal=revolute"].map(String::from);
    let m = Model::resolve(None, &sets).unwrap();
    let out = pothole(&m);
    let mut fig = LegFigure::new(&m).unwrap();
    let rest = fig.posture(&rest_pose(&m), "rest").unwrap();
    let mut moved: f64 = 0.0;
    for (i, pose) in poses(&out).iter().enumerate() {
        let got = fig.posture(pose, &format!("row {i}")).unwrap();
        // The body slides vertically: the hip keeps its x.
        assert!(
            (got.rods[2][1][0] - rest.rods[2][1][0]).abs() < 1e-7,
            "row {i}"
        );
        moved = moved.max(got.wheel[0].abs());
    }
    assert!(moved > 1e-5, "the wheel slides in x: {moved}");
}

#[test]
fn a_row_no_run_of_the_model_records_is_refused() {
    let m = Model::default();
    let mut other = m.clone();
    other.leg.femur.angle_deg += 3.0;
    let mut fig = LegFigure::new(&other).unwrap();
    let e = fig
        .posture(&rest_pose(&m), "trajectory.csv row 2")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("trajectory.csv row 2") && e.contains("summary.json"),
        "{e}"
    );
    let mut fig = LegFigure::new(&m).unwrap();
    let mut pose = rest_pose(&m);
    pose.theta_deg[2] = f64::NAN;
    let e = fig.posture(&pose, "row 7").unwrap_err().to_string();
    assert!(e.contains("row 7") && e.contains("NaN"), "{e}");
}
