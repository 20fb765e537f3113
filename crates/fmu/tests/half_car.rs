//! A half car's FMU through the FMI 3.0 C functions: its inputs reach the wheel and the
//! actuator they name (the FMU goes on bit for bit as the half car's co-simulation driven
//! directly), it stays put at rest, a bump under the front wheel pitches it nose up, a state
//! set back or serialized into another instance goes on bit for bit, a leg's state is
//! refused, and a bad vehicle key is an error naming it.

mod common;

use kangaroo_fmu::fmi3;
use kangaroo_fmu::variables;
use kangaroo_road::RoadSample;
use kangaroo_sim::{Model, VehicleCoSim};
use std::ffi::c_void;

const OK: i32 = 0;
const ERROR: i32 = 3;
const H: f64 = 1e-3;

fn half_car(sets: &[&str]) -> Model {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Model::resolve_vehicle(None, &sets, true).unwrap()
}

/// An FMI 3.0 instance of `model` with its log.
struct Fmu3 {
    inst: *mut c_void,
    model: Model,
    /// Boxed: the FMU logs through a pointer to it.
    #[allow(clippy::box_collection)]
    log: Box<Vec<String>>,
}

impl Fmu3 {
    fn new(tag: &str, model: &Model) -> Self {
        let mut log = Box::new(Vec::new());
        let inst = common::instantiate3(c"car", &format!("half-car-{tag}"), model, &mut log);
        Self {
            inst,
            model: model.clone(),
            log,
        }
    }

    fn vr(&self, name: &str) -> u32 {
        let vars = variables(&self.model).unwrap();
        vars.list
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    fn init(&self) -> i32 {
        unsafe {
            let s = fmi3::fmi3EnterInitializationMode(self.inst, false, 0.0, 0.0, false, 0.0);
            if s != OK {
                return s;
            }
            fmi3::fmi3ExitInitializationMode(self.inst)
        }
    }

    fn set(&self, name: &str, v: f64) -> i32 {
        unsafe { fmi3::fmi3SetFloat64(self.inst, &self.vr(name), 1, &v, 1) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        let s = unsafe { fmi3::fmi3GetFloat64(self.inst, &self.vr(name), 1, &mut v, 1) };
        assert_eq!(s, OK, "{name}: {:?}", self.log);
        v
    }

    fn step(&self) -> i32 {
        let t = self.get("time");
        let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
        unsafe { fmi3::fmi3DoStep(self.inst, t, H, true, &mut a, &mut b, &mut c, &mut last) }
    }

    fn last_log(&self) -> &str {
        self.log.last().map_or("", String::as_str)
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3::fmi3FreeInstance(self.inst) }
    }
}

/// A 20 mm raised-cosine bump 0.1 s long starting at `t0`, as the road input of a wheel.
fn bump(t: f64, t0: f64) -> RoadSample {
    let (h, len) = (0.02, 0.1);
    if t < t0 || t > t0 + len {
        return RoadSample::default();
    }
    let w = 2.0 * std::f64::consts::PI / len;
    let p = w * (t - t0);
    RoadSample {
        z: 0.5 * h * (1.0 - p.cos()),
        vz: 0.5 * h * w * p.sin(),
        az: 0.5 * h * w * w * p.cos(),
    }
}

const ROADS: [[&str; 3]; 2] = [
    ["front_road_z_m", "front_road_vz_mps", "front_road_acc_mps2"],
    ["rear_road_z_m", "rear_road_vz_mps", "rear_road_acc_mps2"],
];

/// Sets wheel `w`'s road input.
fn set_road(f: &Fmu3, w: usize, r: RoadSample) {
    for (name, v) in ROADS[w].iter().zip([r.z, r.vz, r.az]) {
        assert_eq!(f.set(name, v), OK, "{:?}", f.log);
    }
}

/// `n` steps from the FMU's time with the front wheel over a bump at 0.05 s, the rear over it
/// `lead` later, and a varying command on each actuator: each output after each step, as bits.
fn drive(f: &Fmu3, n: usize, lead: f64, outputs: &[String], commands: &[String]) -> Vec<u64> {
    let mut bits = Vec::new();
    for _ in 0..n {
        let t = f.get("time");
        set_road(f, 0, bump(t, 0.05));
        set_road(f, 1, bump(t, 0.05 + lead));
        for (i, c) in commands.iter().enumerate() {
            assert_eq!(f.set(c, 200.0 * (30.0 * t + i as f64).sin()), OK);
        }
        assert_eq!(f.step(), OK, "{:?}", f.log);
        bits.extend(outputs.iter().map(|o| f.get(o).to_bits()));
    }
    bits
}

#[test]
fn each_input_reaches_its_wheel_and_actuator_as_in_the_co_simulation_driven_directly() {
    let model = half_car(&[]);
    let f = Fmu3::new("direct", &model);
    assert_eq!(f.init(), OK);
    let mut sim = VehicleCoSim::new(&model, 0.0).unwrap();
    let channels = sim.channels().to_vec();
    let commands: Vec<String> = channels[kangaroo_sim::VEHICLE_COLUMNS.len()..]
        .iter()
        .map(|c| c.replace("_force_n", "_command_n"))
        .collect();
    assert_eq!(commands.len(), 6, "three muscles on each kangaroo corner");
    let lead = 0.15;
    let mut worst = 0.0_f64;
    for _ in 0..400 {
        let t = sim.time();
        sim.set_road(0, bump(t, 0.05));
        sim.set_road(1, bump(t, 0.05 + lead));
        let held: Vec<f64> = (0..commands.len())
            .map(|i| 200.0 * (30.0 * t + i as f64).sin())
            .collect();
        sim.set_commands(&held);
        sim.step(H).unwrap();
        let want = sim.outputs().unwrap().to_vec();
        let got = drive(&f, 1, lead, &[], &commands);
        assert!(got.is_empty());
        for (c, name) in channels.iter().enumerate() {
            if name == "t_s" || name.ends_with("_road_z_m") {
                continue;
            }
            assert_eq!(
                f.get(name).to_bits(),
                want[c].to_bits(),
                "{name} at {t} s: the FMU is the co-simulation it wraps"
            );
            worst = worst.max(want[c].abs());
        }
        assert!((f.get("time") - sim.time()).abs() < 1e-12);
    }
    assert!(worst > 0.0);
}

#[test]
fn at_rest_it_stays_put_and_a_front_bump_pitches_it_nose_up_before_the_rear_one_pitches_it_down() {
    let model = half_car(&[]);
    let f = Fmu3::new("bump", &model);
    assert_eq!(f.init(), OK);
    let (z0, p0) = (f.get("body_z_m"), f.get("pitch_deg"));
    for _ in 0..200 {
        assert_eq!(f.step(), OK);
    }
    assert!(
        (f.get("body_z_m") - z0).abs() < 1e-9 && (f.get("pitch_deg") - p0).abs() < 1e-7,
        "at rest: {} m, {} deg from the start",
        f.get("body_z_m") - z0,
        f.get("pitch_deg") - p0
    );
    // The front wheel over a 20 mm bump at 0.2 s, the rear 0.3 s later.
    let (mut up, mut down) = (f64::MIN, f64::MAX);
    for _ in 0..500 {
        let t = f.get("time");
        set_road(&f, 0, bump(t, 0.2));
        set_road(&f, 1, bump(t, 0.5));
        assert_eq!(f.step(), OK, "{:?}", f.log);
        let p = f.get("pitch_deg") - p0;
        match f.get("time") < 0.5 {
            true => up = up.max(p),
            false => down = down.min(p),
        }
    }
    assert!(up > 0.05, "the front bump lifts the nose: {up} deg");
    assert!(down < -0.05, "the rear bump lifts the tail: {down} deg");
    assert!(
        f.get("front_road_z_m").abs() < 1e-12,
        "the road input reads back"
    );
}

#[test]
fn a_state_set_back_or_serialized_into_another_instance_goes_on_bit_for_bit() {
    let model = half_car(&[]);
    let f = Fmu3::new("state", &model);
    assert_eq!(f.init(), OK);
    let outputs: Vec<String> = [
        "body_z_m",
        "pitch_deg",
        "rear_tyre_force_n",
        "front_calf_force_n",
    ]
    .map(String::from)
    .to_vec();
    let commands = vec!["front_calf_command_n".to_string()];
    drive(&f, 80, 0.15, &outputs, &commands);
    let mut s = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3::fmi3GetFMUState(f.inst, &mut s) },
        OK,
        "{:?}",
        f.log
    );
    let first = drive(&f, 300, 0.15, &outputs, &commands);
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(f.inst, s) },
        OK,
        "{:?}",
        f.log
    );
    assert!((f.get("time") - 0.08).abs() < 1e-12);
    assert!(drive(&f, 300, 0.15, &outputs, &commands) == first);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi3::fmi3SerializedFMUStateSize(f.inst, s, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi3::fmi3SerializeFMUState(f.inst, s, bytes.as_mut_ptr(), size) },
        OK
    );
    let g = Fmu3::new("state-other", &model);
    let mut t = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3::fmi3DeserializeFMUState(g.inst, bytes.as_ptr(), size, &mut t) },
        OK,
        "{:?}",
        g.log
    );
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(g.inst, t) },
        OK,
        "{:?}",
        g.log
    );
    assert!(drive(&g, 300, 0.15, &outputs, &commands) == first);
    // A leg's state is another FMU's.
    let leg = Fmu3::new("state-leg", &Model::default());
    assert_eq!(leg.init(), OK);
    let mut l = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3::fmi3GetFMUState(leg.inst, &mut l) }, OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi3::fmi3SerializedFMUStateSize(leg.inst, l, &mut size) },
        OK
    );
    let mut theirs = vec![0u8; size];
    assert_eq!(
        unsafe { fmi3::fmi3SerializeFMUState(leg.inst, l, theirs.as_mut_ptr(), size) },
        OK
    );
    let mut u = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3::fmi3DeserializeFMUState(g.inst, theirs.as_ptr(), size, &mut u) },
        ERROR
    );
    assert!(u.is_null());
    assert!(g.last_log().contains("instantiation token"), "{:?}", g.log);
}

#[test]
fn a_conventional_rear_has_one_strut_command_and_a_bad_vehicle_key_is_named() {
    let model = half_car(&["vehicle.rear.kind=\"conventional\""]);
    let vars = variables(&model).unwrap();
    let inputs: Vec<&str> = vars
        .list
        .iter()
        .filter(|v| v.name.ends_with("_command_n"))
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(
        inputs,
        [
            "front_foot_command_n",
            "front_calf_command_n",
            "front_thigh_command_n",
            "rear_strut_command_n"
        ]
    );
    let f = Fmu3::new("strut", &model);
    // A strut's force is unlimited: 1 kN commanded is 1 kN after seven time constants.
    assert_eq!(f.init(), OK);
    assert_eq!(f.set("rear_strut_command_n", 1000.0), OK);
    let lag = model.pam.pressure_time_constant;
    while f.get("time") < 7.0 * lag {
        assert_eq!(f.step(), OK);
    }
    let force = f.get("rear_strut_force_n");
    assert!((force - 1000.0).abs() < 2.0, "{force} N");
    // 100 kN pulls the wheel up into the body: the run stops once the strut has closed past
    // where its model holds, rather than turn it inside out.
    assert_eq!(f.set("rear_strut_command_n", 1e5), OK);
    let mut status = OK;
    for _ in 0..2000 {
        status = f.step();
        if status != OK {
            break;
        }
    }
    assert_eq!(status, ERROR, "{:?}", f.log);
    assert!(f.last_log().contains("closed the strut"), "{:?}", f.log);
    // So within one long communication step: the state is checked every sample period.
    let long = Fmu3::new("strut-long", &model);
    assert_eq!(long.init(), OK);
    assert_eq!(long.set("rear_strut_command_n", 5000.0), OK);
    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
    let status = unsafe {
        fmi3::fmi3DoStep(
            long.inst, 0.0, 0.5, true, &mut e, &mut term, &mut early, &mut last,
        )
    };
    assert_eq!(status, ERROR, "{:?}", long.log);
    assert!(
        long.last_log().contains("closed the strut"),
        "{:?}",
        long.log
    );
    // The parameters are checked together when initialisation ends, so a host may set them
    // in any order: a CG behind the old wheelbase, then the longer wheelbase, is a car.
    let g = Fmu3::new("order", &half_car(&[]));
    assert_eq!(g.set("vehicle.cg_to_front_m", 3.0), OK);
    assert_eq!(g.set("vehicle.wheelbase_m", 4.0), OK);
    assert_eq!(g.init(), OK, "{:?}", g.log);
    assert!(g.get("rear_tyre_force_n") > g.get("front_tyre_force_n"));
    // A negative wheelbase is an error there, naming the key.
    let h = Fmu3::new("bad-key", &half_car(&[]));
    assert_eq!(h.set("vehicle.wheelbase_m", -1.0), OK);
    assert_eq!(h.init(), ERROR);
    assert!(h.last_log().contains("vehicle.wheelbase_m"), "{:?}", h.log);
    // The keys a half car ignores are no parameters of it.
    let names: Vec<String> = variables(&half_car(&[]))
        .unwrap()
        .list
        .into_iter()
        .map(|v| v.name)
        .collect();
    for ignored in ["leg.body.mass", "pam.valve.", "vehicle.front.stiffness"] {
        assert!(!names.iter().any(|n| n.starts_with(ignored)), "{ignored}");
    }
    assert!(names.iter().any(|n| n == "vehicle.wheelbase_m"));
}

/// The size of `model`'s serialized state after initialisation [kB], as docs/fmu.md quotes it.
fn state_kb(tag: &str, model: &Model) -> String {
    let f = Fmu3::new(tag, model);
    assert_eq!(f.init(), OK);
    let mut s = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3::fmi3GetFMUState(f.inst, &mut s) }, OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi3::fmi3SerializedFMUStateSize(f.inst, s, &mut size) },
        OK
    );
    format!("{:.1} kB", size as f64 / 1e3)
}

#[test]
fn docs_fmu_md_quotes_the_serialized_states_sizes_and_a_command_range() {
    let valve = Model::resolve(None, &["pam.dynamics=\"valve\"".to_string()]).unwrap();
    let text = format!(
        "the state ({} for the paper model after initialisation, {} under `valve`, {} for the embedded half car)",
        state_kb("size-leg", &Model::default()),
        state_kb("size-valve", &valve),
        state_kb("size-car", &half_car(&[])),
    );
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/fmu.md")).unwrap();
    assert!(
        doc.contains(&text),
        "docs/fmu.md should quote `{text}` (what the FMU serializes now)"
    );
    let [lo, hi] = VehicleCoSim::new(&half_car(&[]), 0.0)
        .unwrap()
        .command_range()[0];
    let range = format!("(−{:.0} to {:.0} N on the paper's foot)", -lo, hi);
    assert!(
        doc.contains(&range),
        "docs/fmu.md should quote `{range}` (the front foot's command range now)"
    );
}
