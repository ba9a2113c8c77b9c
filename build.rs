// Chooses how the core takes square roots and exact products (src/numerics.rs, `sqrt` and
// `two_product`): with the processor's instructions where the target has them and the
// compiler lets `core` reach them (`core::f64::math`, unstable: a nightly compiler, or
// RUSTC_BOOTSTRAP=1 as `-Zbuild-std` needs anyway), else the `libm` crate's sqrt and
// Dekker's product. Every choice gives the same bits; only the instruction count differs.
//
// SUNSAFEPOINT_HARDWARE_MATH overrides the probe: `auto` (the default) as above, `on` (the
// build fails unless the compiler accepts `core::f64::math`), `off` (never the
// instructions). The choice is printed as the script's output: `cargo build -vv` shows it.
use std::env;
use std::process::Command;

fn main() {
    println!(
        "cargo::rustc-check-cfg=cfg(sunsafepoint_hardware_double, sunsafepoint_hardware_sqrt, sunsafepoint_hardware_fma, sunsafepoint_fma_sqrt)"
    );
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=RUSTC_BOOTSTRAP");
    println!("cargo::rerun-if-env-changed=SUNSAFEPOINT_HARDWARE_MATH");
    let mode = env::var("SUNSAFEPOINT_HARDWARE_MATH").unwrap_or_default();
    let mode = match mode.as_str() {
        "" | "auto" => "auto",
        "on" | "off" => mode.as_str(),
        other => panic!("SUNSAFEPOINT_HARDWARE_MATH is '{other}'; want auto, on or off"),
    };
    let arch = env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    let features = env::var("CARGO_CFG_TARGET_FEATURE").unwrap_or_default();
    let has = |feature: &str| features.split(',').any(|f| f == feature);
    // Doubles in hardware: which finiteness test is cheaper (`all_finite`).
    // Arm reports VFP features on soft-float targets too (armv7a-none-eabi); PowerPC's SPE
    // cores have no classic FPU (target_abi "spe"). PowerPC and SPARC report no float
    // features: their hard-float targets are assumed (a custom soft-float target gets the
    // same bits through library calls).
    let arm_fpu = has("vfp2") && !has("soft-float");
    let spe = env::var("CARGO_CFG_TARGET_ABI").is_ok_and(|abi| abi == "spe");
    let hardware_double = match arch.as_str() {
        "arm" => arm_fpu,
        "riscv32" | "riscv64" => has("d"),
        "powerpc" | "powerpc64" => !spe,
        "sparc" | "sparc64" => true,
        "x86" | "x86_64" => has("sse2"),
        "aarch64" => has("neon"),
        _ => false,
    };
    if hardware_double {
        println!("cargo::rustc-cfg=sunsafepoint_hardware_double");
    }
    let reachable = mode != "off" && compiler_has_core_float_math();
    if mode == "on" && !reachable {
        panic!(
            "SUNSAFEPOINT_HARDWARE_MATH=on, but this compiler does not accept core::f64::math \
             (#![feature(core_float_math)]): use a nightly compiler or set RUSTC_BOOTSTRAP=1"
        );
    }
    let (sqrt, fma) = if reachable { hardware_sqrt_fma(&arch, &has, spe, arm_fpu) } else { (false, false) };
    let (sqrt_source, fma_source) = match (sqrt, fma) {
        (true, _) => {
            ("the processor's instruction", if fma { "the processor's instruction" } else { "Dekker's product" })
        }
        (false, true) if fma_sqrt(&arch) => {
            ("Newton's iteration on the fused multiply-add", "the processor's instruction")
        }
        (false, true) => ("the libm crate", "the processor's instruction"),
        (false, false) => ("the libm crate", "Dekker's product"),
    };
    let why = match (mode, reachable) {
        ("off", _) => "the instructions not used",
        (_, true) => "core::f64::math reachable",
        (_, false) => "core::f64::math not reachable (a stable compiler without RUSTC_BOOTSTRAP=1)",
    };
    println!("sunsafepoint: target {arch}, SUNSAFEPOINT_HARDWARE_MATH={mode}, {why}");
    println!("sunsafepoint: square root: {sqrt_source}; exact product: {fma_source}");
    if sqrt {
        println!("cargo::rustc-cfg=sunsafepoint_hardware_sqrt");
    }
    if fma {
        println!("cargo::rustc-cfg=sunsafepoint_hardware_fma");
    }
    if fma && !sqrt && fma_sqrt(&arch) {
        println!("cargo::rustc-cfg=sunsafepoint_fma_sqrt");
    }
}

/// The square root and the fused multiply-add the processor has, as `core::f64::math`
/// reaches them.
fn hardware_sqrt_fma(arch: &str, has: &dyn Fn(&str) -> bool, spe: bool, arm_fpu: bool) -> (bool, bool) {
    match arch {
        // Double-precision VFP (vsqrt.f64); a fused multiply-add from VFPv4 on, which every
        // M-profile FPU with doubles has (FPv5: Cortex-M7, M55, M85).
        "arm" => (arm_fpu, arm_fpu && (has("vfp4") || has("fp-armv8") || has("mclass"))),
        // The D extension: fsqrt.d and fmadd.d.
        "riscv32" | "riscv64" => (has("d"), has("d")),
        // fmadd is in every PowerPC FPU (not in the SPE cores); fsqrt is optional (the
        // 750/RAD750 lacks it), so the square root is Newton's, with fmadd.
        "powerpc" | "powerpc64" => (false, !spe),
        // SPARC V8 has fsqrtd, and no fused multiply-add.
        "sparc" | "sparc64" => (true, false),
        // The libm crate already uses sqrtsd; vfmadd only where the build enables FMA.
        "x86" | "x86_64" => (false, has("fma")),
        _ => (false, false),
    }
}

/// Where the square root would be software but the fused multiply-add is there: Newton's
/// iteration on it is several times cheaper than the libm crate's integer square root (x86
/// and AArch64 have the instruction, which libm uses).
fn fma_sqrt(arch: &str) -> bool {
    !matches!(arch, "x86" | "x86_64" | "aarch64")
}

/// Whether this compiler accepts `#![feature(core_float_math)]` with the functions used.
fn compiler_has_core_float_math() -> bool {
    let out_dir = env::var("OUT_DIR").expect("Cargo sets OUT_DIR");
    let probe = format!("{out_dir}/core_float_math_probe.rs");
    let source = "#![no_std]\n#![feature(core_float_math)]\n\
                  pub fn f(x: f64) -> f64 { core::f64::math::mul_add(core::f64::math::sqrt(x), x, x) }\n";
    if std::fs::write(&probe, source).is_err() {
        return false;
    }
    // The compiler as Cargo runs it: through its wrappers and with the build's flags (which
    // may forbid unstable features), for the host (a -Zbuild-std target has no core yet).
    let rustc = env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let wrappers = ["RUSTC_WRAPPER", "RUSTC_WORKSPACE_WRAPPER"].map(|name| env::var(name).unwrap_or_default());
    let mut program = wrappers.iter().filter(|w| !w.is_empty()).cloned().chain([rustc]);
    let mut command = Command::new(program.next().expect("rustc is always there"));
    command.args(program);
    let flags = env::var("CARGO_ENCODED_RUSTFLAGS").unwrap_or_default();
    command.args(flags.split('\x1f').filter(|flag| !flag.is_empty()));
    command.args(["--edition=2021", "--crate-type=lib", "--emit=metadata", "--out-dir", &out_dir, &probe]);
    command.output().map(|output| output.status.success()).unwrap_or(false)
}
