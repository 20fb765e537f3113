//! Validation: defaults pass, and every rejected field is named in the message.

use kangaroo_actuators::{
    ActuatorError, BAR, MuscleParams, Pam, PamParams, PressureLag, RealisationMode,
};

fn message(result: Result<(), ActuatorError>) -> String {
    result.expect_err("should be rejected").to_string()
}

#[test]
fn defaults_are_valid() {
    for p in [
        PamParams::default(),
        PamParams::foot(),
        PamParams::calf(),
        PamParams::thigh(),
    ] {
        p.validate().unwrap();
        RealisationMode::default().validate(&p).unwrap();
    }
    PressureLag::default().validate().unwrap();
    PressureLag::instant().validate().unwrap();
}

#[test]
fn messages_name_the_field() {
    type Edit = fn(&mut PamParams);
    let cases: [(&str, Edit); 12] = [
        ("radius", |p| p.muscle.radius = 0.0),
        ("nominal_length", |p| p.nominal_length = -0.25),
        ("braid_angle_deg", |p| p.muscle.braid_angle_deg = 68.0),
        ("k0", |p| p.muscle.k0 = f64::NAN),
        ("k1", |p| p.muscle.k1 = 0.0),
        ("friction", |p| p.muscle.friction = -1.0),
        ("friction_velocity", |p| {
            p.muscle.friction_velocity = f64::INFINITY
        }),
        ("wall_thickness", |p| p.muscle.wall_thickness = -0.003),
        ("wall_modulus", |p| p.muscle.wall_modulus = f64::NAN),
        ("max_pressure", |p| p.muscle.max_pressure = 8.0 * BAR),
        ("min_contraction", |p| p.muscle.min_contraction = 0.1),
        ("max_contraction", |p| p.muscle.max_contraction = 0.35),
    ];
    for (field, edit) in cases {
        let mut p = PamParams::default();
        edit(&mut p);
        let msg = message(p.validate());
        assert!(msg.contains(&format!("`{field}`")), "{field}: {msg}");
        assert!(msg.contains("allowed range"), "{msg}");
        assert!(Pam::new(p, RealisationMode::default()).is_err());
    }
}

#[test]
fn message_carries_value_unit_and_range() {
    let p = PamParams {
        muscle: MuscleParams {
            braid_angle_deg: 68.0,
            ..MuscleParams::default()
        },
        ..PamParams::default()
    };
    let msg = message(p.validate());
    assert!(msg.contains("68 deg") && msg.contains("(0, 54.7]"), "{msg}");
    assert!(matches!(
        p.validate(),
        Err(ActuatorError::OutOfRange { field: "braid_angle_deg", value, .. }) if value == 68.0
    ));
}

#[test]
fn bias_pressure_and_time_constant_are_checked() {
    let p = PamParams::foot();
    let msg = message(
        RealisationMode::Bias {
            pressure: 7.0 * BAR,
        }
        .validate(&p),
    );
    assert!(msg.contains("`pressure`") && msg.contains("Bias"), "{msg}");
    assert!(Pam::new(p, RealisationMode::Bias { pressure: -1.0 }).is_err());
    let msg = message(
        PressureLag {
            time_constant: -0.03,
        }
        .validate(),
    );
    assert!(msg.contains("`time_constant`"), "{msg}");
}
