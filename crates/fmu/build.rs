//! The FMU's shared library stays loaded once a host has loaded it (`-z nodelete`): hosts such
//! as FMPy unload it in `freeInstance`, and a host that calls it again afterwards (the
//! standard's misuse, which must still not crash the host) then finds the functions where they
//! were, and gets the error status of a freed instance instead of a jump into unmapped memory.

fn main() {
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "linux" || os == "android" || os.ends_with("bsd") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}
