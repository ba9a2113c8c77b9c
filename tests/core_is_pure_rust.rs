//! The core crate (src/) is pure Rust: the C ABI and its types belong to the C API crate
//! (capi/ffi/). This reads the core's sources and manifest and fails on anything of C that
//! has crept back in. `unsafe` code and the unsafe attributes `#[no_mangle]` and
//! `#[export_name]` are rejected by the compiler (`#![forbid(unsafe_code)]` in src/lib.rs),
//! so not scanned for here.

use std::path::Path;

/// Code tokens (outside comments) that only a C interface needs.
const FORBIDDEN_WORDS: [&str; 2] = ["c_char", "c_void"];
const FORBIDDEN_TEXT: [&str; 4] = ["repr(C", "extern \"C\"", "core::ffi", "std::ffi"];

/// The line without its `//` comment (the core has no `//` inside string literals).
fn code_of(line: &str) -> &str {
    line.find("//").map_or(line, |comment| &line[..comment])
}

fn violations(source: &str) -> Vec<String> {
    let mut found = Vec::new();
    for (number, line) in source.lines().enumerate() {
        let code = code_of(line);
        let words = code.split(|c: char| !(c.is_alphanumeric() || c == '_'));
        for word in words.filter(|w| FORBIDDEN_WORDS.contains(w)) {
            found.push(format!("line {}: `{word}` in {line:?}", number + 1));
        }
        for text in FORBIDDEN_TEXT.iter().filter(|t| code.contains(*t)) {
            found.push(format!("line {}: `{text}` in {line:?}", number + 1));
        }
    }
    found
}

/// Verifies: SSP-BLD-7
#[test]
fn core_sources_hold_no_c_interface() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut found = Vec::new();
    let mut files = 0;
    for entry in std::fs::read_dir(&src).expect("read src/") {
        let path = entry.expect("entry of src/").path();
        if path.extension().is_some_and(|e| e == "rs") {
            files += 1;
            let source = std::fs::read_to_string(&path).expect("read a source file");
            found.extend(violations(&source).into_iter().map(|v| format!("{}: {v}", path.display())));
        }
    }
    assert!(files >= 3, "expected the core's sources in {}", src.display());
    assert!(found.is_empty(), "the core crate must stay pure Rust:\n{}", found.join("\n"));
}

/// The core's manifest names no C crate in any dependency section.
/// Verifies: SSP-BLD-7
#[test]
fn core_manifest_depends_on_no_c_crate() {
    let manifest =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml")).expect("read Cargo.toml");
    for line in manifest.lines().map(code_of_toml) {
        for c_crate in ["sunsafepoint-c-runtime", "sunsafepoint-ffi", "sunsafepoint-capi"] {
            assert!(!line.contains(c_crate), "Cargo.toml depends on {c_crate}: {line}");
        }
    }
}

fn code_of_toml(line: &str) -> &str {
    line.find('#').map_or(line, |comment| &line[..comment])
}

/// The scan itself: each forbidden item is found in code and ignored in comments.
/// Verifies: SSP-BLD-7
#[test]
fn the_scan_finds_each_forbidden_item() {
    for code in ["#[repr(C)]", "pub extern \"C\" fn f() {}", "use core::ffi::CStr;", "let p: *const c_char;"] {
        assert_eq!(violations(code).len(), 1, "{code}");
        assert!(violations(&format!("// {code}")).is_empty(), "{code} in a comment");
    }
    assert!(violations("let c_char_count = 0;").is_empty(), "a word that contains a forbidden one");
}
