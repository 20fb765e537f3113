//! FMU states through the C functions of both versions: a state set back goes on bit for bit,
//! in the same instance or serialized into another; another FMU's state, a truncated or
//! altered buffer, and a freed, foreign or made-up state pointer are errors with a logged
//! message, never a crash; a failed instance goes on from a state saved before the failure.

mod common;

use kangaroo_fmu::fmi2::{self, CallbackFunctions};
use kangaroo_fmu::fmi3;
use kangaroo_fmu::{Instance, State, variables};
use kangaroo_sim::Model;
use std::ffi::{CStr, CString, c_char, c_void};

const OK: i32 = 0;
const ERROR: i32 = 3;
const H: f64 = 1e-3;

/// The FMI 2.0 logger without its variadic part (see `c_abi.rs`).
unsafe extern "C" fn log2(
    env: *mut c_void,
    _: *const c_char,
    _: i32,
    _: *const c_char,
    msg: *const c_char,
) {
    let log = unsafe { &mut *env.cast::<Vec<String>>() };
    log.push(
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned(),
    );
}

fn vr(name: &str) -> u32 {
    let vars = variables(&Model::default()).unwrap();
    vars.list.iter().find(|v| v.name == name).unwrap().vr
}

/// The outputs read after each step.
const OUTPUTS: [&str; 5] = [
    "body_z_m",
    "body_acc_mps2",
    "tyre_force_n",
    "foot_pam_pressure_bar",
    "time",
];

/// An FMI 3.0 instance with its log.
struct Fmu3 {
    inst: *mut c_void,
    /// Boxed: the FMU logs through a pointer to it.
    #[allow(clippy::box_collection)]
    log: Box<Vec<String>>,
}

impl Fmu3 {
    fn new(tag: &str, model: &Model) -> Self {
        let mut log = Box::new(Vec::new());
        let inst = common::instantiate3(c"leg", &format!("state-{tag}"), model, &mut log);
        Self { inst, log }
    }

    fn init(&self) {
        unsafe {
            assert_eq!(
                fmi3::fmi3EnterInitializationMode(self.inst, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3::fmi3ExitInitializationMode(self.inst), OK);
        }
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi3::fmi3GetFloat64(self.inst, &vr("time"), 1, &mut t, 1) },
            OK
        );
        t
    }

    fn step(&self, t: f64) -> i32 {
        let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
        unsafe { fmi3::fmi3DoStep(self.inst, t, H, true, &mut a, &mut b, &mut c, &mut last) }
    }

    /// `n` steps on a sine road with a varying foot command: the outputs after each, as bits.
    fn run(&self, n: usize) -> Vec<u64> {
        let mut bits = Vec::new();
        for _ in 0..n {
            let t = self.time();
            let w = 2.0 * std::f64::consts::PI * 1.5;
            let road = [
                0.01 * (w * t).sin(),
                0.01 * w * (w * t).cos(),
                -0.01 * w * w * (w * t).sin(),
            ];
            let road_vr = ["road_z_m", "road_vz_mps", "road_acc_mps2"].map(vr);
            let foot = 300.0 * (40.0 * t).sin();
            unsafe {
                assert_eq!(
                    fmi3::fmi3SetFloat64(self.inst, road_vr.as_ptr(), 3, road.as_ptr(), 3),
                    OK
                );
                assert_eq!(
                    fmi3::fmi3SetFloat64(self.inst, &vr("foot_pam_command_n"), 1, &foot, 1),
                    OK
                );
            }
            assert_eq!(self.step(t), OK, "{:?}", self.log);
            let out = OUTPUTS.map(vr);
            let mut v = [0.0; OUTPUTS.len()];
            assert_eq!(
                unsafe {
                    fmi3::fmi3GetFloat64(
                        self.inst,
                        out.as_ptr(),
                        out.len(),
                        v.as_mut_ptr(),
                        v.len(),
                    )
                },
                OK
            );
            bits.extend(v.map(f64::to_bits));
        }
        bits
    }

    fn get_state(&self) -> *mut c_void {
        let mut s = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi3::fmi3GetFMUState(self.inst, &mut s) },
            OK,
            "{:?}",
            self.log
        );
        assert!(!s.is_null());
        s
    }

    fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { fmi3::fmi3SerializedFMUStateSize(self.inst, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi3::fmi3SerializeFMUState(self.inst, s, bytes.as_mut_ptr(), size) },
            OK,
            "{:?}",
            self.log
        );
        bytes
    }

    fn deserialize(&self, bytes: &[u8]) -> (i32, *mut c_void) {
        let mut s = std::ptr::null_mut();
        let status = unsafe {
            fmi3::fmi3DeserializeFMUState(self.inst, bytes.as_ptr(), bytes.len(), &mut s)
        };
        (status, s)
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

#[test]
fn fmi3_a_state_set_back_goes_on_bit_for_bit_here_and_serialized_in_another_instance() {
    let model = Model::default();
    let f = Fmu3::new("same", &model);
    f.init();
    f.run(200);
    let s = f.get_state();
    let first = f.run(1000);
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(f.inst, s) },
        OK,
        "{:?}",
        f.log
    );
    assert!((f.time() - 0.2).abs() < 1e-12);
    assert!(
        f.run(1000) == first,
        "the second second after the state is the first's"
    );
    // Taken again over the same pointer: the pointer stays, its state is the new one.
    let mut again = s;
    assert_eq!(unsafe { fmi3::fmi3GetFMUState(f.inst, &mut again) }, OK);
    assert_eq!(again, s);
    let bytes = f.serialize(s);
    let later = f.run(300);
    let g = Fmu3::new("other", &model);
    let (status, t) = g.deserialize(&bytes);
    assert_eq!(status, OK, "{:?}", g.log);
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(g.inst, t) },
        OK,
        "{:?}",
        g.log
    );
    assert!((g.time() - 1.2).abs() < 1e-12);
    assert!(
        g.run(300) == later,
        "a fresh instance goes on as the one that serialized it"
    );
    let mut s = s;
    assert_eq!(unsafe { fmi3::fmi3FreeFMUState(f.inst, &mut s) }, OK);
    assert!(s.is_null(), "freeing nulls the host's pointer");
}

#[test]
fn fmi3_a_state_from_before_initialization_brings_the_instance_back_there() {
    let f = Fmu3::new("before", &Model::default());
    let s = f.get_state();
    f.init();
    f.run(10);
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(f.inst, s) },
        OK,
        "{:?}",
        f.log
    );
    let mut z = 0.0;
    let body = vr("body_z_m");
    assert_eq!(
        unsafe { fmi3::fmi3GetFloat64(f.inst, &body, 1, &mut z, 1) },
        ERROR,
        "instantiated again: no outputs before initialization"
    );
    assert!(f.last_log().contains("initialization mode"), "{:?}", f.log);
    f.init();
    assert_eq!(f.step(0.0), OK);
}

#[test]
fn fmi3_freed_foreign_and_made_up_state_pointers_are_errors_with_a_message() {
    let model = Model::default();
    let f = Fmu3::new("stale", &model);
    f.init();
    let s = f.get_state();
    let mut freed = s;
    assert_eq!(unsafe { fmi3::fmi3FreeFMUState(f.inst, &mut freed) }, OK);
    let g = Fmu3::new("foreign", &model);
    g.init();
    let foreign = g.get_state();
    for p in [
        s,
        foreign,
        f.inst,
        std::ptr::without_provenance_mut(1),
        std::ptr::without_provenance_mut(0xdead_beef),
    ] {
        let before = f.log.len();
        assert_eq!(unsafe { fmi3::fmi3SetFMUState(f.inst, p) }, ERROR);
        assert!(
            f.log.len() == before + 1 && f.last_log().contains("no live state of this instance"),
            "{:?}",
            f.log
        );
        let mut size = 0;
        assert_eq!(
            unsafe { fmi3::fmi3SerializedFMUStateSize(f.inst, p, &mut size) },
            ERROR
        );
        let mut q = p;
        assert_eq!(unsafe { fmi3::fmi3FreeFMUState(f.inst, &mut q) }, ERROR);
        assert_eq!(q, p, "a failed free leaves the pointer");
        let mut q = p;
        assert_eq!(
            unsafe { fmi3::fmi3GetFMUState(f.inst, &mut q) },
            ERROR,
            "no state is written over a pointer that is none of this instance's"
        );
    }
    assert!(
        f.last_log().starts_with("leg: fmi3GetFMUState: FMUState"),
        "{:?}",
        f.log
    );
    // A null pointer to free is ignored; the instance and the other's state are unharmed.
    let mut null = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3::fmi3FreeFMUState(f.inst, &mut null) }, OK);
    assert_eq!(
        unsafe { fmi3::fmi3FreeFMUState(f.inst, std::ptr::null_mut()) },
        OK
    );
    assert_eq!(f.step(0.0), OK);
    assert_eq!(unsafe { fmi3::fmi3SetFMUState(g.inst, foreign) }, OK);
    // A freed instance's states go with it: its pointer and theirs are dead.
    unsafe { fmi3::fmi3FreeInstance(g.inst) };
    assert_eq!(unsafe { fmi3::fmi3SetFMUState(g.inst, foreign) }, ERROR);
}

#[test]
fn fmi3_another_fmus_or_an_altered_serialized_state_is_refused_naming_what_differs() {
    let f = Fmu3::new("mine", &Model::default());
    f.init();
    f.run(5);
    let s = f.get_state();
    let good = f.serialize(s);
    let stiff = Model::resolve(None, &["leg.tyre.stiffness=250000".to_string()]).unwrap();
    let other = Fmu3::new("stiffer", &stiff);
    other.init();
    let theirs = other.serialize(other.get_state());
    let mut cases: Vec<(Vec<u8>, &str)> = vec![
        (theirs, "instantiation token"),
        (good[..good.len() - 1].to_vec(), "truncated"),
        (good[..10].to_vec(), "truncated"),
        ([&good[..], &[0]].concat(), "bytes after the state"),
        (b"not a state".to_vec(), "do not start with"),
        (Vec::new(), "do not start with"),
    ];
    let mut flipped = good.clone();
    let at = flipped.len() - 100;
    flipped[at] ^= 0x10;
    cases.push((flipped, "CRC-32"));
    let mut version = good.clone();
    version[8] = 9;
    cases.push((version, "format version 9"));
    // The length field: after the magic, the version and the token.
    let at = 8 + 4 + 1 + usize::from(good[12]);
    let mut huge = good.clone();
    huge[at..at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
    cases.push((huge, "truncated"));
    // A byte more inside a payload whose length and CRC say so: not what serialization wrote.
    let mut padded = good.clone();
    padded.push(0);
    let body_len = (padded.len() - at - 12) as u64;
    padded[at..at + 8].copy_from_slice(&body_len.to_le_bytes());
    let crc = crc32fast::hash(&padded[at + 12..]);
    padded[at + 8..at + 12].copy_from_slice(&crc.to_le_bytes());
    cases.push((padded, "bytes after the state inside its payload"));
    for (bytes, says) in cases {
        let (status, t) = f.deserialize(&bytes);
        assert_eq!(status, ERROR, "{says}");
        assert!(t.is_null(), "{says}: no state is made");
        assert!(
            f.last_log()
                .contains("fmi3DeserializeFMUState: serialized state")
                && f.last_log().contains(says),
            "{says}: {:?}",
            f.log
        );
    }
    let mut small = vec![0u8; good.len() - 1];
    assert_eq!(
        unsafe { fmi3::fmi3SerializeFMUState(f.inst, s, small.as_mut_ptr(), small.len()) },
        ERROR
    );
    assert!(
        f.last_log()
            .contains(&format!("the state takes {} bytes", good.len())),
        "{:?}",
        f.log
    );
    let (status, _) = f.deserialize(&good);
    assert_eq!(
        status, OK,
        "the instance's own state still reads: {:?}",
        f.log
    );
}

#[test]
fn fmi3_a_failed_instance_goes_on_from_a_state_saved_before_the_failure() {
    let f = Fmu3::new("recover", &Model::default());
    f.init();
    f.run(20);
    let s = f.get_state();
    let want = f.run(50);
    assert_eq!(unsafe { fmi3::fmi3SetFMUState(f.inst, s) }, OK);
    let road = 5.0;
    assert_eq!(
        unsafe { fmi3::fmi3SetFloat64(f.inst, &vr("road_z_m"), 1, &road, 1) },
        OK
    );
    let t0 = f.time();
    let failed = (0..50)
        .map(|k| f.step(t0 + k as f64 * H))
        .find(|st| *st != OK);
    assert_eq!(failed, Some(ERROR), "a 5 m road step diverges");
    let mut q = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3::fmi3GetFMUState(f.inst, &mut q) }, ERROR);
    assert!(f.last_log().contains("cannot be saved"), "{:?}", f.log);
    assert_eq!(
        unsafe { fmi3::fmi3SetFMUState(f.inst, s) },
        OK,
        "{:?}",
        f.log
    );
    assert!(
        f.run(50) == want,
        "from the saved state as before the failure"
    );
}

/// An FMI 2.0 instance of the paper model, with its log.
fn fmi2_instance(tag: &str, log: &mut Vec<String>) -> (*mut c_void, Box<CallbackFunctions>) {
    let (dir, token) = common::resources(&format!("state-{tag}"), &Model::default());
    let callbacks = Box::new(CallbackFunctions {
        // SAFETY: see `log2`.
        logger: Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char),
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    i32,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(log2)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: (log as *mut Vec<String>).cast(),
    });
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    let guid = CString::new(token).unwrap();
    let c = unsafe {
        fmi2::fmi2Instantiate(
            c"leg".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            &*callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c), OK);
    }
    (c, callbacks)
}

/// `n` FMI 2.0 steps from `t` with a raised road: the body height after each, as bits.
fn fmi2_run(c: *mut c_void, t: f64, n: usize) -> Vec<u64> {
    (0..n)
        .map(|k| unsafe {
            let z = 0.01 * (1.0 - (-(t + k as f64 * H) / 0.05).exp());
            assert_eq!(fmi2::fmi2SetReal(c, &vr("road_z_m"), 1, &z), OK);
            assert_eq!(fmi2::fmi2DoStep(c, t + k as f64 * H, H, 1), OK);
            let mut body = 0.0;
            assert_eq!(fmi2::fmi2GetReal(c, &vr("body_z_m"), 1, &mut body), OK);
            body.to_bits()
        })
        .collect()
}

#[test]
fn fmi2_a_state_set_back_or_serialized_into_another_instance_goes_on_bit_for_bit() {
    let (mut log, mut log_b) = (Vec::new(), Vec::new());
    let (c, _cb) = fmi2_instance("fmi2-a", &mut log);
    let (d, _cb_d) = fmi2_instance("fmi2-b", &mut log_b);
    unsafe {
        fmi2_run(c, 0.0, 100);
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi2::fmi2GetFMUstate(c, &mut s), OK, "{log:?}");
        let want = fmi2_run(c, 0.1, 500);
        assert_eq!(fmi2::fmi2SetFMUstate(c, s), OK);
        assert!(fmi2_run(c, 0.1, 500) == want);
        let mut size = 0;
        assert_eq!(fmi2::fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size),
            OK
        );
        let mut t = std::ptr::null_mut();
        assert_eq!(
            fmi2::fmi2DeSerializeFMUstate(d, bytes.as_ptr(), size, &mut t),
            OK,
            "{log_b:?}"
        );
        assert_eq!(fmi2::fmi2SetFMUstate(d, t), OK);
        assert!(
            fmi2_run(d, 0.1, 500) == want,
            "the other instance goes on as the first"
        );
        let stale = s;
        assert_eq!(fmi2::fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(fmi2::fmi2SetFMUstate(c, stale), ERROR);
        assert!(
            log.last()
                .is_some_and(|m| m.contains("fmi2SetFMUstate: FMUstate")
                    && m.contains("no live state of this instance")
                    && m.contains("fmi2FreeFMUstate")),
            "{log:?}"
        );
        assert_eq!(
            fmi2::fmi2SetFMUstate(c, t),
            ERROR,
            "the other instance's state"
        );
        fmi2::fmi2FreeInstance(c);
        fmi2::fmi2FreeInstance(d);
    }
}

#[test]
fn the_valve_fed_muscles_state_is_saved_and_serialized_with_the_rest() {
    // Valve-fed muscles on pressure set-points, integrated by the adaptive method: the chambers,
    // spools, loop integrators, reservoir and drawn air are states, and the adaptive step size
    // carries from one step to the next.
    let model = Model::resolve(
        None,
        &[
            "pam.dynamics=\"valve\"".to_string(),
            "solver.method=\"dopri5\"".to_string(),
        ],
    )
    .unwrap();
    let (dir, token) = common::resources("state-valve", &model);
    let mut a = Instance::new(&dir, &token).unwrap();
    let actuation = a
        .vars
        .list
        .iter()
        .find(|v| v.name == "actuation")
        .unwrap()
        .vr;
    a.set_enum(actuation, 3).unwrap();
    a.enter_initialization(0.0).unwrap();
    a.exit_initialization().unwrap();
    let foot = a
        .vars
        .list
        .iter()
        .find(|v| v.name == "foot_pam_pressure_command_bar")
        .unwrap()
        .vr;
    let outputs: Vec<u32> = [
        "foot_pam_pressure_bar",
        "supply_pressure_bar",
        "body_acc_mps2",
    ]
    .iter()
    .map(|n| a.vars.list.iter().find(|v| v.name == *n).unwrap().vr)
    .collect();
    let run = |i: &mut Instance, n: usize| -> Vec<u64> {
        let mut bits = Vec::new();
        for _ in 0..n {
            let t = i.time();
            i.set_f64(foot, if t < 0.05 { 3.0 } else { 5.0 }).unwrap();
            i.do_step(t, H).unwrap();
            bits.extend(outputs.iter().map(|vr| i.get_f64(*vr).unwrap().to_bits()));
        }
        bits
    };
    run(&mut a, 60);
    let saved = a.save_state().unwrap();
    assert_eq!(saved.fmi_state(), State::Step);
    assert!((saved.time() - 0.06).abs() < 1e-12);
    let bytes = a.serialize_state(&saved).unwrap();
    let want = run(&mut a, 100);
    a.restore_state(&saved).unwrap();
    assert!(run(&mut a, 100) == want, "restored");
    let mut b = Instance::new(&dir, &token).unwrap();
    let read = b.deserialize_state(&bytes).unwrap();
    b.restore_state(&read).unwrap();
    assert_eq!(b.state, State::Step);
    assert!(
        run(&mut b, 100) == want,
        "deserialized into a fresh instance"
    );
    assert_eq!(
        b.serialize_state(&read).unwrap(),
        bytes,
        "serialized again, the same bytes"
    );
}
