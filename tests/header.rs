//! The checked-in C header must be exactly what the pinned cbindgen generates.
//! `SUNSAFEPOINT_BLESS_HEADER=1 cargo test --test header` rewrites it.

use std::path::Path;

#[test]
fn checked_in_header_matches_cbindgen() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(root)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut generated);
    let generated = String::from_utf8(generated).expect("header is UTF-8");
    let path = root.join("include/sunsafepoint.h");
    if std::env::var_os("SUNSAFEPOINT_BLESS_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write header");
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        checked_in == generated,
        "include/sunsafepoint.h differs from cbindgen's output; regenerate it with \
         SUNSAFEPOINT_BLESS_HEADER=1 cargo test --test header and review the diff"
    );
}
