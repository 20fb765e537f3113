//! The FMI 3.0 and 2.0 C functions called as a host calls them: instantiate, set, step, get,
//! and the error status with a logged message naming the variable on bad input.

use kangaroo_fmu::fmi2::{self, CallbackFunctions};
use kangaroo_fmu::fmi3;
use kangaroo_fmu::instantiation_token;
use kangaroo_fmu::variables;
use kangaroo_sim::Model;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::PathBuf;

const OK: i32 = 0;
const ERROR: i32 = 3;

/// A resources folder holding the paper model; returns it and the model's token.
fn resources(tag: &str) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("kangaroo-fmu-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = Model::default().to_toml();
    std::fs::write(dir.join("model.toml"), &text).unwrap();
    (dir, instantiation_token(&text))
}

unsafe extern "C" fn log3(env: *mut c_void, _: i32, _: *const c_char, msg: *const c_char) {
    let log = unsafe { &mut *env.cast::<Vec<String>>() };
    log.push(
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned(),
    );
}

/// The FMI 2.0 logger is C-variadic; Rust cannot define one, so the test's logger takes the
/// fixed arguments only (the FMU passes no variadic ones: its message is the whole text), which
/// the x86-64 and AArch64 C calling conventions pass alike.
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

struct Fmu3 {
    inst: *mut c_void,
    /// Boxed: the FMU logs through a pointer to it, which must not move with `Fmu3`.
    #[allow(clippy::box_collection)]
    log: Box<Vec<String>>,
}

impl Fmu3 {
    fn new(tag: &str) -> Self {
        let (dir, token) = resources(tag);
        let mut log = Box::new(Vec::new());
        let path = CString::new(format!("{}/", dir.display())).unwrap();
        let token = CString::new(token).unwrap();
        let env: *mut Vec<String> = &mut *log;
        let inst = unsafe {
            fmi3::fmi3InstantiateCoSimulation(
                c"leg".as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                env.cast(),
                Some(log3),
                std::ptr::null_mut(),
            )
        };
        assert!(!inst.is_null(), "{log:?}");
        Self { inst, log }
    }
    fn set(&self, name: &str, v: f64) -> i32 {
        unsafe { fmi3::fmi3SetFloat64(self.inst, &vr(name), 1, &v, 1) }
    }
    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi3::fmi3GetFloat64(self.inst, &vr(name), 1, &mut v, 1) },
            OK
        );
        v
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
    fn step(&self, t: f64, h: f64) -> i32 {
        let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
        unsafe { fmi3::fmi3DoStep(self.inst, t, h, true, &mut a, &mut b, &mut c, &mut last) }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3::fmi3FreeInstance(self.inst) }
    }
}

#[test]
fn fmi3_steps_the_leg_on_a_road_and_reports_the_channels() {
    let f = Fmu3::new("steps");
    let line_force = 1i64;
    assert_eq!(
        unsafe { fmi3::fmi3SetInt64(f.inst, &vr("actuation"), 1, &line_force, 1) },
        OK
    );
    f.init();
    assert!(f.get("body_z_m").abs() < 1e-9, "starts at rest");
    let tyre0 = f.get("tyre_force_n");
    assert!(
        tyre0 > 4000.0,
        "the static tyre load carries the leg: {tyre0}"
    );
    assert_eq!(f.set("road_z_m", 0.01), OK);
    assert!(
        f.get("tyre_force_n") > tyre0 + 1000.0,
        "a raised road presses the tyre"
    );
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{:?}", f.log);
    }
    assert!((f.get("time") - 0.1).abs() < 1e-12);
    assert!(f.get("body_z_m") > 1e-4, "the body follows the road up");
    let mut contact = true;
    let stop = vr("theta1_stop_contact");
    assert_eq!(
        unsafe { fmi3::fmi3GetBoolean(f.inst, &stop, 1, &mut contact, 1) },
        OK
    );
    assert!(!contact);
}

#[test]
fn fmi3_nan_input_is_an_error_naming_the_variable() {
    let f = Fmu3::new("nan");
    f.init();
    assert_eq!(f.set("road_vz_mps", f64::NAN), ERROR);
    assert!(
        f.log
            .iter()
            .any(|m| m.contains("road_vz_mps") && m.contains("NaN")),
        "{:?}",
        f.log
    );
    assert_eq!(
        f.step(0.0, 1e-3),
        OK,
        "the instance goes on with its last good input"
    );
}

#[test]
fn fmi3_out_of_range_parameter_is_an_error_naming_the_key_when_initialization_ends() {
    let f = Fmu3::new("param");
    // Kept when set (a value may be valid only with another's new value), checked with the
    // others when initialisation ends: the error names the key, and the host may set it again.
    assert_eq!(f.set("leg.tyre.stiffness", -5.0), OK);
    assert_eq!(f.get("leg.tyre.stiffness"), -5.0);
    unsafe {
        assert_eq!(
            fmi3::fmi3EnterInitializationMode(f.inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3::fmi3ExitInitializationMode(f.inst), ERROR);
    }
    assert!(
        f.log
            .last()
            .is_some_and(|m| m.contains("fmi3ExitInitializationMode")
                && m.contains("leg.tyre.stiffness")
                && m.contains("-5")),
        "{:?}",
        f.log
    );
    assert_eq!(
        f.set("leg.tyre.stiffness", f64::NAN),
        ERROR,
        "never a number"
    );
    assert_eq!(f.set("leg.tyre.stiffness", 250000.0), OK);
    assert_eq!(
        unsafe { fmi3::fmi3ExitInitializationMode(f.inst) },
        OK,
        "{:?}",
        f.log
    );
    assert_eq!(
        f.set("leg.tyre.stiffness", 300000.0),
        ERROR,
        "fixed after initialization"
    );
}

#[test]
fn fmi3_diverging_step_is_an_error_naming_the_coordinate() {
    let f = Fmu3::new("diverge");
    f.init();
    assert_eq!(f.set("road_z_m", 5.0), OK);
    let status = (0..50)
        .map(|k| f.step(k as f64 * 1e-3, 1e-3))
        .find(|s| *s != OK);
    assert_eq!(status, Some(ERROR), "{:?}", f.log);
    assert!(
        f.log
            .iter()
            .any(|m| m.contains("fmi3DoStep") && m.contains("diverged")),
        "{:?}",
        f.log
    );
    assert_eq!(f.step(1.0, 1e-3), ERROR, "no step after a failed one");
    assert_eq!(unsafe { fmi3::fmi3Reset(f.inst) }, OK);
    f.init();
    assert_eq!(f.step(0.0, 1e-3), OK, "reset starts over");
}

#[test]
fn fmi3_wrong_token_and_null_instance_do_not_abort() {
    let (dir, _) = resources("token");
    let path = CString::new(dir.display().to_string()).unwrap();
    let mut log: Vec<String> = Vec::new();
    let env: *mut Vec<String> = &mut log;
    let inst = unsafe {
        fmi3::fmi3InstantiateCoSimulation(
            c"leg".as_ptr(),
            c"{not-this-one}".as_ptr(),
            path.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            env.cast(),
            Some(log3),
            std::ptr::null_mut(),
        )
    };
    assert!(inst.is_null());
    assert!(
        log.iter().any(|m| m.contains("instantiationToken")),
        "{log:?}"
    );
    assert_eq!(
        unsafe { fmi3::fmi3ExitInitializationMode(std::ptr::null_mut()) },
        ERROR
    );
}

#[test]
fn fmi2_instantiates_steps_and_reports_errors() {
    let (dir, token) = resources("fmi2");
    let mut log: Vec<String> = Vec::new();
    let callbacks = CallbackFunctions {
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
        component_environment: (&mut log as *mut Vec<String>).cast(),
    };
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    let guid = CString::new(token).unwrap();
    unsafe {
        let c = fmi2::fmi2Instantiate(
            c"leg".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c), OK);
        let road = vr("road_z_m");
        assert_eq!(fmi2::fmi2SetReal(c, &road, 1, &0.01), OK);
        for k in 0..20 {
            assert_eq!(fmi2::fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 1), OK);
        }
        let mut z = 0.0;
        assert_eq!(fmi2::fmi2GetReal(c, &vr("wheel_z_m"), 1, &mut z), OK);
        assert!(z > 1e-4, "the wheel rises with the road: {z}");
        assert_eq!(
            fmi2::fmi2SetReal(c, &vr("foot_pam_command_n"), 1, &f64::INFINITY),
            ERROR
        );
        assert!(
            log.iter().any(|m| m.contains("foot_pam_command_n")),
            "{log:?}"
        );
        fmi2::fmi2FreeInstance(c);
    }
}
