//! The paper's fuzzy controller: scaling, EC computation, surfaces.

use kangaroo_control::{
    Controller, FuzzyScaling, PaperFuzzy, PaperFuzzyParams, Sensors, paper_input_sigma,
};

fn paper() -> PaperFuzzy {
    PaperFuzzy::new(PaperFuzzyParams::default()).unwrap()
}

#[test]
fn defaults_are_equation_12() {
    let s = FuzzyScaling::default();
    assert_eq!((s.k_e, s.k_ec, s.k_u), (0.3, 0.5, [250.0, 66.7, 283.3]));
    let c = paper();
    assert_eq!(c.physical_input_ranges(), [[-10.0, 10.0], [-6.0, 6.0]]);
    // Neighbouring input sets cross at 0.5.
    let s = paper_input_sigma();
    assert!(((-0.125 / (s * s)).exp() - 0.5).abs() < 1e-15);
}

#[test]
fn ec_is_the_backward_difference_of_e() {
    let mut c = paper();
    let mut reference = paper();
    let acc = [0.0, 0.002, 0.005, 0.004, -0.001];
    let mut prev: Option<f64> = None;
    for a in acc {
        let got = c.update(&Sensors {
            body_acc: a,
            ..Sensors::default()
        });
        let ec = prev.map_or(0.0, |p| (a - p) / 1e-3);
        assert_eq!(got, reference.forces(a, ec));
        prev = Some(a);
    }
    c.reset();
    let a = 3.0;
    assert_eq!(
        c.update(&Sensors {
            body_acc: a,
            ..Sensors::default()
        }),
        reference.forces(a, 0.0)
    );
}

#[test]
fn outputs_stay_inside_the_physical_universes() {
    let mut c = paper();
    let s = c.surface(41, 41).unwrap();
    assert_eq!((s.e.len(), s.ec.len(), s.forces.len()), (41, 41, 41 * 41));
    assert_eq!(
        (s.e[0], s.e[40], s.ec[0], s.ec[40]),
        (-10.0, 10.0, -6.0, 6.0)
    );
    for f in &s.forces {
        for (x, k) in f.iter().zip([250.0, 66.7, 283.3]) {
            assert!(x.is_finite() && x.abs() <= 3.0 * k, "{x}");
        }
    }
    // Table 2, E = NB, EC = NB: PM, PB, PB; E = PB, EC = PB: NM, NB, NB.
    let (lo, hi) = (s.at(0, 0).unwrap(), s.at(40, 40).unwrap());
    assert!(
        lo[0] > 250.0 && lo[1] > 2.0 * 66.7 && lo[2] > 2.0 * 283.3,
        "{lo:?}"
    );
    assert!(
        hi[0] < -250.0 && hi[1] < -2.0 * 66.7 && hi[2] < -2.0 * 283.3,
        "{hi:?}"
    );
    let csv = s.to_csv();
    assert_eq!(csv.lines().count(), 1 + 41 * 41);
    assert!(csv.starts_with("e_m_s2,ec_m_s3,f_p1_n,f_p2_n,f_p3_n\n-10,-6,"));
}

#[test]
fn bad_parameters_and_signals() {
    let bad = PaperFuzzyParams {
        scaling: FuzzyScaling {
            k_e: 0.0,
            ..FuzzyScaling::default()
        },
        ..PaperFuzzyParams::default()
    };
    let msg = PaperFuzzy::new(bad).unwrap_err().to_string();
    assert!(msg.contains("k_e"), "{msg}");
    assert!(
        PaperFuzzy::new(PaperFuzzyParams {
            resolution: 0,
            ..Default::default()
        })
        .is_err()
    );
    let mut c = paper();
    assert_eq!(
        c.update(&Sensors {
            body_acc: f64::NAN,
            ..Sensors::default()
        }),
        [0.0; 3]
    );
    assert!(
        c.update(&Sensors {
            body_acc: 1.0,
            ..Sensors::default()
        })
        .iter()
        .all(|x| x.is_finite())
    );
    assert_eq!(c.sample_period(), Some(1e-3));
}
