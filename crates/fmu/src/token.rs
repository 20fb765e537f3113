//! The instantiation token (FMI 3.0) or GUID (FMI 2.0): a hash of the model file in
//! `resources/`, so that a model description and a model file of different exports are not
//! mixed.

/// 64-bit FNV-1a of `bytes`, continuing from `h`.
fn fnv1a(mut h: u64, bytes: impl Iterator<Item = u8>) -> u64 {
    for b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The token of the FMU whose `resources/model.toml` is `model_text`: 128 bits of FNV-1a over
/// this crate's version and the text, written as a braced GUID.
pub fn instantiation_token(model_text: &str) -> String {
    let text = || {
        env!("CARGO_PKG_VERSION")
            .bytes()
            .chain([0])
            .chain(model_text.bytes())
    };
    let a = fnv1a(0xcbf2_9ce4_8422_2325, text());
    let b = fnv1a(a ^ 0x9e37_79b9_7f4a_7c15, text());
    let x = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..]
    )
}
