//! Status names, from Rust: every `SUNSAFEPOINT_STATUS_*` constant the header defines is
//! named by `status_name` and `SunSafePoint_statusName` exactly as the header spells it,
//! and every other value is named `SUNSAFEPOINT_STATUS_UNKNOWN`.

use std::ffi::CStr;
use std::path::Path;
use sunsafepoint_ffi::ffi::{status_name, SunSafePoint_statusName};

/// `(name, value)` of every `#define SUNSAFEPOINT_STATUS_<NAME> <value>` in the header.
fn header_statuses() -> Vec<(String, i32)> {
    let header = std::fs::read_to_string(
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("include/sunsafepoint.h"),
    )
    .expect("read include/sunsafepoint.h");
    header
        .lines()
        .filter_map(|line| {
            let mut words = line.strip_prefix("#define ")?.split_whitespace();
            let name = words.next()?;
            let value = words.next()?;
            name.starts_with("SUNSAFEPOINT_STATUS_").then(|| (name.to_owned(), value.parse().expect("integer status")))
        })
        .collect()
}

fn c_name(status: i32) -> &'static str {
    let pointer = SunSafePoint_statusName(status);
    assert!(!pointer.is_null());
    // SAFETY: the function returns a pointer to a static NUL-terminated string.
    unsafe { CStr::from_ptr(pointer) }.to_str().expect("ASCII name")
}

/// Verifies: SSP-ABI-6, SSP-ABI-9
#[test]
fn every_header_status_is_named_as_the_header_spells_it() {
    let statuses = header_statuses();
    assert_eq!(statuses.len(), 9, "OK, NONFINITE_SUN_VECTOR (output written) and seven refusals in the header");
    for (name, value) in &statuses {
        assert_eq!(status_name(*value).to_str().unwrap(), name);
        assert_eq!(c_name(*value), name);
        assert_eq!(SunSafePoint_statusName(*value), status_name(*value).as_ptr(), "one static string");
    }
    let mut names: Vec<_> = statuses.iter().map(|(name, _)| name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), statuses.len(), "distinct names");
}

/// Verifies: SSP-ABI-9
#[test]
fn values_that_are_no_status_are_named_unknown() {
    let known: Vec<i32> = header_statuses().iter().map(|&(_, value)| value).collect();
    let others = (-1000..1000).chain([i32::MIN, i32::MIN + 1, i32::MAX - 1, i32::MAX]).filter(|v| !known.contains(v));
    for value in others {
        assert_eq!(c_name(value), "SUNSAFEPOINT_STATUS_UNKNOWN", "status {value}");
        assert_eq!(status_name(value), c"SUNSAFEPOINT_STATUS_UNKNOWN");
    }
    assert!(!known.iter().any(|&value| c_name(value) == "SUNSAFEPOINT_STATUS_UNKNOWN"));
}
