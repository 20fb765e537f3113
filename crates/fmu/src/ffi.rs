//! What the FMI 3.0 and 2.0 C layers share: the instance behind the host's pointer, its logger,
//! and calls that catch panics, so that no failure unwinds into or aborts the host.

use crate::instance::{FmuError, Instance, State};
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Logs one error message through the host's callback.
pub(crate) type LogFn = Box<dyn Fn(&str)>;

/// What the host's instance pointer points to.
pub(crate) struct Handle {
    /// The instance.
    pub inst: Instance,
    /// The host's logger.
    pub log: LogFn,
}

/// The text of a panic's payload.
pub(crate) fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// A C string argument, or an error naming it.
///
/// # Safety
/// `p` is null or a NUL-terminated string valid for the call.
pub(crate) unsafe fn c_str(p: *const c_char, what: &str) -> Result<String, FmuError> {
    if p.is_null() {
        return Err(FmuError(format!("{what}: null pointer")));
    }
    // SAFETY: the caller guarantees a NUL-terminated string.
    let s = unsafe { CStr::from_ptr(p) };
    Ok(s.to_string_lossy().into_owned())
}

/// Runs `f` on the instance behind `ptr`; `false` when it failed (the message is logged) or
/// panicked (the instance then refuses every call but reset and free). `what` names the FMI
/// function in the message.
///
/// # Safety
/// `ptr` is null or a pointer returned by this library's instantiate function, not yet freed.
pub(crate) unsafe fn call(
    ptr: *mut c_void,
    what: &str,
    f: impl FnOnce(&mut Instance) -> Result<(), FmuError>,
) -> bool {
    if ptr.is_null() {
        return false;
    }
    // SAFETY: the caller guarantees a live handle; FMI calls on one instance are serialised.
    let h = unsafe { &mut *ptr.cast::<Handle>() };
    if h.inst.state == State::Error {
        (h.log)(&format!(
            "{what}: the instance failed earlier; only reset and free are allowed"
        ));
        return false;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut h.inst))) {
        Ok(Ok(())) => true,
        Ok(Err(e)) => {
            (h.log)(&format!("{what}: {e}"));
            false
        }
        Err(p) => {
            h.inst.state = State::Error;
            (h.log)(&format!(
                "{what}: internal error: {}",
                panic_text(p.as_ref())
            ));
            false
        }
    }
}

fn check_counts(
    vrs: *const u32,
    n_vr: usize,
    values_null: bool,
    n_values: usize,
) -> Result<bool, FmuError> {
    if n_vr != n_values {
        return Err(FmuError(format!(
            "nValues = {n_values} differs from nValueReferences = {n_vr} (every variable is a scalar)"
        )));
    }
    if n_vr > 0 && (vrs.is_null() || values_null) {
        return Err(FmuError("valueReferences or values: null pointer".into()));
    }
    Ok(n_vr > 0)
}

/// Pairs the value references with the host's values, checking the counts.
///
/// # Safety
/// `vrs` holds `n_vr` entries and `values` holds `n_values` entries (each may be null when its
/// count is 0).
pub(crate) unsafe fn pairs<'a, T>(
    vrs: *const u32,
    n_vr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [u32], &'a [T]), FmuError> {
    if !check_counts(vrs, n_vr, values.is_null(), n_values)? {
        return Ok((&[], &[]));
    }
    // SAFETY: the caller guarantees the lengths.
    unsafe {
        Ok((
            std::slice::from_raw_parts(vrs, n_vr),
            std::slice::from_raw_parts(values, n_values),
        ))
    }
}

/// As [`pairs`], for values the call writes.
///
/// # Safety
/// As [`pairs`]; `values` is writable and not aliased during the call.
pub(crate) unsafe fn pairs_mut<'a, T>(
    vrs: *const u32,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [u32], &'a mut [T]), FmuError> {
    if !check_counts(vrs, n_vr, values.is_null(), n_values)? {
        return Ok((&[], &mut []));
    }
    // SAFETY: the caller guarantees the lengths.
    unsafe {
        Ok((
            std::slice::from_raw_parts(vrs, n_vr),
            std::slice::from_raw_parts_mut(values, n_values),
        ))
    }
}

/// Instantiates: reads the resources and wraps the instance for the host, or logs why not
/// (through `log`) and returns null.
pub(crate) fn instantiate(
    resources: Result<String, FmuError>,
    token: Result<String, FmuError>,
    log: LogFn,
) -> *mut c_void {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let dir = resources?;
        Instance::new(std::path::Path::new(&dir), &token?)
    }));
    match made {
        Ok(Ok(inst)) => Box::into_raw(Box::new(Handle { inst, log })).cast(),
        Ok(Err(e)) => {
            log(&format!("instantiate: {e}"));
            std::ptr::null_mut()
        }
        Err(p) => {
            log(&format!(
                "instantiate: internal error: {}",
                panic_text(p.as_ref())
            ));
            std::ptr::null_mut()
        }
    }
}

/// Frees an instance made by [`instantiate`].
///
/// # Safety
/// `ptr` is null or a live pointer from [`instantiate`], not used afterwards.
pub(crate) unsafe fn free(ptr: *mut c_void) {
    if !ptr.is_null() {
        // SAFETY: the caller guarantees ownership is handed back once.
        let h = unsafe { Box::from_raw(ptr.cast::<Handle>()) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(h)));
    }
}

/// A resource location as a directory: FMI 3.0 passes a path, FMI 2.0 a `file:` URI
/// (`file:///dir`, `file:/dir`), percent-encoded.
pub(crate) fn resource_dir(location: &str) -> String {
    let path = location
        .strip_prefix("file://")
        .or_else(|| location.strip_prefix("file:"))
        .unwrap_or(location);
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%'
            && i + 2 < bytes.len()
            && let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}
