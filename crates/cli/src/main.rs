//! The `kangaroo` command line: wires flags to the library crates.
fn main() {}
