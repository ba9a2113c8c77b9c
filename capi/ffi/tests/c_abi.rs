//! `cargo test` exercises the C ABI from C: the memo and input-policy checks in
//! `c_tests/memo/` and the status-name check `c_tests/abi/status_name.c` are compiled with the system C compiler (found by the `cc` crate) against
//! `include/sunsafepoint.h` and the static library, and run through both update entry points.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Builds the static library (the `capi` member) in a target directory of its own, so that
/// this nested cargo does not wait on the lock of the cargo running the tests.
fn static_library(root: &Path) -> PathBuf {
    let target_dir = root.join("target/c-abi-tests");
    let status = Command::new(env!("CARGO"))
        .args(["build", "--locked", "--package", "sunsafepoint-capi", "--lib", "--quiet", "--manifest-path"])
        .arg(root.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&target_dir)
        .status()
        .expect("run cargo build");
    assert!(status.success(), "cargo build of the static library failed");
    target_dir.join("debug/libsunsafepoint.a")
}

/// Verifies: SSP-EQ-1, SSP-EQ-2, SSP-EQ-3, SSP-EQ-4, SSP-EQ-5, SSP-EQ-6, SSP-EQ-7, SSP-EQ-8, SSP-EQ-9, SSP-BR-1, SSP-BR-2, SSP-BR-3, SSP-BR-4, SSP-ABI-5, SSP-ABI-11, SSP-ACC-1
#[test]
fn memo_checks_pass_when_called_from_c() {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let library = static_library(root);
    let out_dir = root.join("target/c-abi-tests/bin");
    std::fs::create_dir_all(&out_dir).unwrap();
    let compiler = cc::Build::new()
        .cargo_metadata(false)
        .opt_level(0)
        .host(env!("TARGET_TRIPLE"))
        .target(env!("TARGET_TRIPLE"))
        .get_compiler();

    let mut checks: Vec<PathBuf> = std::fs::read_dir(root.join("c_tests/memo"))
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "c"))
        .chain([root.join("c_tests/abi/status_name.c")])
        .collect();
    checks.sort();
    assert_eq!(
        checks.len(),
        11,
        "the memo's five checks, Basilisk's two extra cases, the bad-input, parameter-edit and overlap checks and the status names"
    );

    for source in &checks {
        let exe = out_dir.join(source.file_stem().unwrap());
        let status = compiler
            .to_command()
            .args(["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-I"])
            .arg(root.join("include"))
            .arg(source)
            .arg(&library)
            .args(["-lm", "-o"])
            .arg(&exe)
            .status()
            .expect("run the C compiler");
        assert!(status.success(), "compiling {} failed", source.display());
        // The checks run through either update entry point; the status-name check has none.
        let wirings: &[&str] =
            if source.file_stem().unwrap().to_string_lossy().starts_with("check") { &["imu", "nav"] } else { &[""] };
        for &wiring in wirings {
            let mut command = Command::new(&exe);
            if !wiring.is_empty() {
                command.arg(wiring);
            }
            let output = command.output().unwrap();
            assert!(
                output.status.success(),
                "{} {wiring} failed:\n{}",
                exe.display(),
                String::from_utf8_lossy(&output.stderr)
            );
        }
    }
}
