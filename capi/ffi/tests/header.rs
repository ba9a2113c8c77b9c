//! The checked-in C header must be exactly what the pinned cbindgen generates.
//! `SUNSAFEPOINT_BLESS_HEADER=1 cargo test -p sunsafepoint-ffi --test header` rewrites it.
//! The version macros come from Cargo.toml through Cargo's `CARGO_PKG_VERSION_*`, since
//! cbindgen cannot evaluate a constant parsed from them.

use std::path::Path;

/// The release version, as Cargo read it: this crate's is the workspace's
/// (`[workspace.package]` in the root Cargo.toml).
fn release_version() -> (u32, u32, u32) {
    let part = |s: &str| s.parse::<u32>().expect("numeric version component");
    (
        part(env!("CARGO_PKG_VERSION_MAJOR")),
        part(env!("CARGO_PKG_VERSION_MINOR")),
        part(env!("CARGO_PKG_VERSION_PATCH")),
    )
}

/// The header's version block: `SUNSAFEPOINT_VERSION_MAJOR/MINOR/PATCH`, the combined
/// `SUNSAFEPOINT_VERSION` (`MAJOR * 10000 + MINOR * 100 + PATCH`) and the string.
fn version_macros() -> String {
    let (major, minor, patch) = release_version();
    let combined = major * 10_000 + minor * 100 + patch;
    [
        "",
        "/**",
        " * Release of this header, from the crate version in Cargo.toml. SUNSAFEPOINT_VERSION is",
        " * MAJOR * 10000 + MINOR * 100 + PATCH (10203 for 1.2.3), usable in `#if`;",
        " * SunSafePoint_version() returns the same number for the library actually linked.",
        " */",
        &format!("#define SUNSAFEPOINT_VERSION_MAJOR {major}"),
        &format!("#define SUNSAFEPOINT_VERSION_MINOR {minor}"),
        &format!("#define SUNSAFEPOINT_VERSION_PATCH {patch}"),
        &format!("#define SUNSAFEPOINT_VERSION {combined}"),
        &format!("#define SUNSAFEPOINT_VERSION_STRING \"{major}.{minor}.{patch}\""),
    ]
    .join("\n")
}

/// Verifies: SSP-ABI-2
#[test]
fn checked_in_header_matches_cbindgen() {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut config = cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).expect("cbindgen.toml");
    config.after_includes = Some(version_macros());
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut generated);
    let generated = String::from_utf8(generated).expect("header is UTF-8");
    let path = crate_dir.join("../../include/sunsafepoint.h");
    if std::env::var_os("SUNSAFEPOINT_BLESS_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write header");
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        checked_in == generated,
        "include/sunsafepoint.h differs from cbindgen's output; regenerate it with \
         SUNSAFEPOINT_BLESS_HEADER=1 cargo test -p sunsafepoint-ffi --test header and review the diff"
    );
}

/// The value of `#define NAME value` in the checked-in header.
fn header_define(header: &str, name: &str) -> String {
    let prefix = format!("#define {name} ");
    header
        .lines()
        .find_map(|line| line.strip_prefix(prefix.as_str()))
        .unwrap_or_else(|| panic!("{name} not defined in include/sunsafepoint.h"))
        .to_string()
}

/// Verifies: SSP-ABI-3
#[test]
fn version_macros_and_function_agree_with_cargo_toml() {
    let root = &Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (major, minor, patch) = release_version();
    let header = std::fs::read_to_string(root.join("include/sunsafepoint.h")).expect("read header");
    assert_eq!(header_define(&header, "SUNSAFEPOINT_VERSION_MAJOR"), major.to_string());
    assert_eq!(header_define(&header, "SUNSAFEPOINT_VERSION_MINOR"), minor.to_string());
    assert_eq!(header_define(&header, "SUNSAFEPOINT_VERSION_PATCH"), patch.to_string());
    let combined = major * 10_000 + minor * 100 + patch;
    assert_eq!(header_define(&header, "SUNSAFEPOINT_VERSION"), combined.to_string());
    assert_eq!(header_define(&header, "SUNSAFEPOINT_VERSION_STRING"), format!("\"{major}.{minor}.{patch}\""));
    assert_eq!(sunsafepoint_ffi::ffi::SunSafePoint_version(), combined);
}
