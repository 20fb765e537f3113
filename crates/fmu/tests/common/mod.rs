//! What the FMU's tests share: a resources folder holding a model file, the FMI 3.0 logger that
//! collects the messages, and an instance made as a host makes one.

#![allow(dead_code)]

use kangaroo_fmu::{fmi3, instantiation_token};
use kangaroo_sim::Model;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::PathBuf;

/// A resources folder holding `model`'s file (named by `tag` and the process); returns it and
/// the model's instantiation token.
pub fn resources(tag: &str, model: &Model) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("kangaroo-fmu-test-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = model.to_toml();
    std::fs::write(dir.join("model.toml"), &text).unwrap();
    (dir, instantiation_token(&text))
}

/// The FMI 3.0 logger: the environment is a `Vec<String>` the message is pushed to.
pub unsafe extern "C" fn log3(env: *mut c_void, _: i32, _: *const c_char, msg: *const c_char) {
    let log = unsafe { &mut *env.cast::<Vec<String>>() };
    log.push(
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned(),
    );
}

/// An FMI 3.0 co-simulation instance `name` of `model`, logging into `log` (which must not
/// move while the instance lives: box it).
pub fn instantiate3(name: &CStr, tag: &str, model: &Model, log: &mut Vec<String>) -> *mut c_void {
    let (dir, token) = resources(tag, model);
    let path = CString::new(dir.display().to_string()).unwrap();
    let token = CString::new(token).unwrap();
    let env: *mut Vec<String> = log;
    let inst = unsafe {
        fmi3::fmi3InstantiateCoSimulation(
            name.as_ptr(),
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
    inst
}
