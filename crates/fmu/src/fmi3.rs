//! The FMI 3.0 C API (co-simulation), as `fmi3Functions.h` declares it. Every function catches
//! panics and returns `fmi3Error` with a logged message naming the variable; the FMU state is
//! saved, restored and serialized (`state_handles.rs`); model exchange, scheduled execution,
//! clocks and the types the model does not use answer `fmi3Error` ("not supported").
#![allow(clippy::missing_safety_doc)]
// Every function's safety contract is the FMI 3.0 standard's: the host passes the pointers and
// array lengths it describes, and calls one instance from one thread at a time.

use crate::ffi::{self, c_str, call, pairs, pairs_mut, with_handle};
use crate::instance::{FmuError, Instance, State};
use crate::state_handles::{self, FMI3};
use std::ffi::{CString, c_char, c_void};

type Status = i32;
const OK: Status = 0;
const ERROR: Status = 3;

/// The host's logger: `(instanceEnvironment, status, category, message)`.
pub type LogMessage =
    Option<unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char)>;

fn status(ok: bool) -> Status {
    if ok { OK } else { ERROR }
}

/// A logger calling `cb` with `env`, as category `logStatusError`.
fn logger(cb: LogMessage, env: *mut c_void, name: String) -> ffi::LogFn {
    Box::new(move |msg: &str| {
        if let Some(cb) = cb {
            let text =
                CString::new(format!("{name}: {msg}").replace('\0', " ")).unwrap_or_default();
            // SAFETY: the host gave this callback and environment for the instance's lifetime.
            unsafe { cb(env, ERROR, c"logStatusError".as_ptr(), text.as_ptr()) };
        }
    })
}

/// `fmi3GetVersion` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: *mut c_void,
    _logging_on: bool,
    _n: usize,
    _categories: *const *const c_char,
) -> Status {
    status(with_handle(instance, |_| ()).is_some())
}

/// `fmi3InstantiateCoSimulation` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _event_mode_used: bool,
    _early_return_allowed: bool,
    _required: *const u32,
    _n_required: usize,
    env: *mut c_void,
    log: LogMessage,
    _intermediate: *mut c_void,
) -> *mut c_void {
    // SAFETY: strings from the host, per the standard.
    let name = unsafe { c_str(instance_name, "instanceName") }.unwrap_or_default();
    let resources = unsafe { c_str(resource_path, "resourcePath") };
    let token = unsafe { c_str(token, "instantiationToken") };
    ffi::instantiate(
        resources.map(|r| ffi::resource_dir(&r)),
        token,
        logger(log, env, name),
    )
}

/// `fmi3InstantiateModelExchange` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: *const c_char,
    _token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    env: *mut c_void,
    log: LogMessage,
) -> *mut c_void {
    let name = unsafe { c_str(instance_name, "instanceName") }.unwrap_or_default();
    logger(log, env, name)("model exchange is not supported: use co-simulation");
    std::ptr::null_mut()
}

/// `fmi3InstantiateScheduledExecution` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _env: *mut c_void,
    _log: LogMessage,
    _clock_update: *mut c_void,
    _lock: *mut c_void,
    _unlock: *mut c_void,
) -> *mut c_void {
    std::ptr::null_mut()
}

/// `fmi3FreeInstance` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: *mut c_void) {
    ffi::free(instance)
}

/// `fmi3EnterInitializationMode` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> Status {
    status(call(instance, "fmi3EnterInitializationMode", |i| {
        i.enter_initialization(start_time)
    }))
}

/// `fmi3ExitInitializationMode` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: *mut c_void) -> Status {
    status(call(instance, "fmi3ExitInitializationMode", |i| {
        i.exit_initialization()
    }))
}

/// `fmi3Terminate` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: *mut c_void) -> Status {
    status(call(instance, "fmi3Terminate", |i| i.terminate()))
}

/// `fmi3Reset` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: *mut c_void) -> Status {
    let reset = with_handle(instance, |h| {
        h.inst.state = State::Instantiated;
        h.inst.reset();
    });
    status(reset.is_some())
}

/// A getter of one type over arrays, through `f(instance, vr) -> value`.
macro_rules! getter {
    ($name:ident, $t:ty, $f:expr) => {
        #[doc = concat!("`", stringify!($name), "` of the FMI 3.0 standard.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: *mut c_void,
            vrs: *const u32,
            n_vr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> Status {
            status(unsafe {
                call(instance, stringify!($name), |inst| {
                    let (vrs, values) = pairs_mut(vrs, n_vr, values, n_values)?;
                    for (vr, v) in vrs.iter().zip(values.iter_mut()) {
                        *v = $f(inst, *vr)?;
                    }
                    Ok(())
                })
            })
        }
    };
}

/// A setter of one type over arrays, through `f(instance, vr, value)`.
macro_rules! setter {
    ($name:ident, $t:ty, $f:expr) => {
        #[doc = concat!("`", stringify!($name), "` of the FMI 3.0 standard.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: *mut c_void,
            vrs: *const u32,
            n_vr: usize,
            values: *const $t,
            n_values: usize,
        ) -> Status {
            status(unsafe {
                call(instance, stringify!($name), |inst| {
                    let (vrs, values) = pairs(vrs, n_vr, values, n_values)?;
                    for (vr, v) in vrs.iter().zip(values) {
                        $f(inst, *vr, *v)?;
                    }
                    Ok(())
                })
            })
        }
    };
}

getter!(fmi3GetFloat64, f64, Instance::get_f64);
getter!(fmi3GetBoolean, bool, Instance::get_bool);
getter!(fmi3GetInt64, i64, |i: &mut Instance, vr| i.get_enum(vr));
setter!(fmi3SetFloat64, f64, Instance::set_f64);
setter!(fmi3SetInt64, i64, Instance::set_enum);

/// A function for a type or feature this FMU does not have: logs and returns `fmi3Error`.
macro_rules! unsupported {
    ($($name:ident($($arg:ty),*);)*) => {$(
        #[doc = concat!("`", stringify!($name), "` of the FMI 3.0 standard.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: *mut c_void, $(_: $arg),*) -> Status {
            call(instance, stringify!($name), |_| Err(FmuError(
                "not supported: this FMU is co-simulation only, with Float64 variables, Boolean stop-contact outputs and (the leg's) the Int64 enumerations actuation and pam.dynamics".into()
            )));
            ERROR
        }
    )*};
}

unsupported! {
    fmi3EnterEventMode();
    fmi3GetFloat32(*const u32, usize, *mut f32, usize);
    fmi3GetInt8(*const u32, usize, *mut i8, usize);
    fmi3GetUInt8(*const u32, usize, *mut u8, usize);
    fmi3GetInt16(*const u32, usize, *mut i16, usize);
    fmi3GetUInt16(*const u32, usize, *mut u16, usize);
    fmi3GetInt32(*const u32, usize, *mut i32, usize);
    fmi3GetUInt32(*const u32, usize, *mut u32, usize);
    fmi3GetUInt64(*const u32, usize, *mut u64, usize);
    fmi3GetString(*const u32, usize, *mut *const c_char, usize);
    fmi3GetBinary(*const u32, usize, *mut usize, *mut *const u8, usize);
    fmi3GetClock(*const u32, usize, *mut bool);
    fmi3SetFloat32(*const u32, usize, *const f32, usize);
    fmi3SetInt8(*const u32, usize, *const i8, usize);
    fmi3SetUInt8(*const u32, usize, *const u8, usize);
    fmi3SetInt16(*const u32, usize, *const i16, usize);
    fmi3SetUInt16(*const u32, usize, *const u16, usize);
    fmi3SetInt32(*const u32, usize, *const i32, usize);
    fmi3SetUInt32(*const u32, usize, *const u32, usize);
    fmi3SetUInt64(*const u32, usize, *const u64, usize);
    fmi3SetBoolean(*const u32, usize, *const bool, usize);
    fmi3SetString(*const u32, usize, *const *const c_char, usize);
    fmi3SetBinary(*const u32, usize, *const usize, *const *const u8, usize);
    fmi3SetClock(*const u32, usize, *const bool);
    fmi3GetNumberOfVariableDependencies(u32, *mut usize);
    fmi3GetVariableDependencies(u32, *mut usize, *mut u32, *mut usize, *mut i32, usize);
    fmi3GetDirectionalDerivative(*const u32, usize, *const u32, usize, *const f64, usize, *mut f64, usize);
    fmi3GetAdjointDerivative(*const u32, usize, *const u32, usize, *const f64, usize, *mut f64, usize);
    fmi3EnterConfigurationMode();
    fmi3ExitConfigurationMode();
    fmi3GetIntervalDecimal(*const u32, usize, *mut f64, *mut i32);
    fmi3GetIntervalFraction(*const u32, usize, *mut u64, *mut u64, *mut i32);
    fmi3GetShiftDecimal(*const u32, usize, *mut f64);
    fmi3GetShiftFraction(*const u32, usize, *mut u64, *mut u64);
    fmi3SetIntervalDecimal(*const u32, usize, *const f64);
    fmi3SetIntervalFraction(*const u32, usize, *const u64, *const u64);
    fmi3SetShiftDecimal(*const u32, usize, *const f64);
    fmi3SetShiftFraction(*const u32, usize, *const u64, *const u64);
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(*mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64);
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(bool, *mut bool, *mut bool);
    fmi3SetTime(f64);
    fmi3SetContinuousStates(*const f64, usize);
    fmi3GetContinuousStateDerivatives(*mut f64, usize);
    fmi3GetEventIndicators(*mut f64, usize);
    fmi3GetContinuousStates(*mut f64, usize);
    fmi3GetNominalsOfContinuousStates(*mut f64, usize);
    fmi3GetNumberOfEventIndicators(*mut usize);
    fmi3GetNumberOfContinuousStates(*mut usize);
    fmi3EnterStepMode();
    fmi3GetOutputDerivatives(*const u32, usize, *const i32, *mut f64, usize);
    fmi3ActivateModelPartition(u32, f64);
}

/// `fmi3DoStep` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: *mut c_void,
    current: f64,
    step: f64,
    _no_set_prior: bool,
    event_handling_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    let mut reached = current;
    let ok = call(instance, "fmi3DoStep", |i| {
        let r = i.do_step(current, step);
        if r.is_err() {
            i.state = State::Error;
        } else {
            reached = current + step;
        }
        r
    });
    // SAFETY: out-arguments from the host, each null or valid.
    unsafe {
        for (p, v) in [
            (event_handling_needed, false),
            (terminate, !ok),
            (early_return, false),
        ] {
            if !p.is_null() {
                *p = v;
            }
        }
        if !last_successful_time.is_null() {
            *last_successful_time = reached;
        }
    }
    status(ok)
}

/// `fmi3GetFMUState` of the FMI 3.0 standard: a new state when `*FMUState` is null, else over
/// the live state `*FMUState`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: *mut c_void, state: *mut *mut c_void) -> Status {
    status(unsafe { state_handles::get(instance, state, &FMI3) })
}

/// `fmi3SetFMUState` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: *mut c_void, state: *mut c_void) -> Status {
    status(state_handles::set(instance, state, &FMI3))
}

/// `fmi3FreeFMUState` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: *mut c_void,
    state: *mut *mut c_void,
) -> Status {
    status(unsafe { state_handles::free(instance, state, &FMI3) })
}

/// `fmi3SerializedFMUStateSize` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    status(unsafe { state_handles::size(instance, state, size, &FMI3) })
}

/// `fmi3SerializeFMUState` of the FMI 3.0 standard.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: *mut c_void,
    state: *mut c_void,
    serialized: *mut u8,
    size: usize,
) -> Status {
    status(unsafe { state_handles::serialize(instance, state, serialized, size, &FMI3) })
}

/// `fmi3DeserializeFMUState` of the FMI 3.0 standard: a new state when `*FMUState` is null,
/// else over the live state `*FMUState`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: *mut c_void,
    serialized: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    status(unsafe { state_handles::deserialize(instance, serialized, size, state, &FMI3) })
}
