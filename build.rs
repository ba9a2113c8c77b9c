// Chooses the code variant of the core's float toolbox (src/numerics/): how it takes square
// roots (`sqrt`), exact products (`two_product`) and tests finiteness (`all_finite`), from the
// target and SUNSAFEPOINT_HARDWARE_MATH alone, so that one target and setting give one
// object whichever way `core` was obtained:
//   auto (the default)  the processor's square root and fused multiply-add where the target
//                       has them, else the libm crate's square root and Dekker's product;
//   off                 never the instructions.
// The instructions are reached through `core::f64::math`, unstable: a target that has them
// needs a nightly compiler or RUSTC_BOOTSTRAP=1 (the CMake build sets it), and the build
// fails, saying so, rather than take another variant. The target's features are read from
// rustc itself (`--print cfg`, unstable ones included), not from what Cargo was given, which
// leaves the unstable ones out on a stable compiler.
//
// SUNSAFEPOINT_MATH_VARIANT, when set (by the CMake build's configure,
// cmake/SunsafepointCargo.cmake), is the variant configure announced: the build fails if this
// script chooses another. The choice is printed as the script's output (`cargo build -vv`).
use std::env;
use std::process::Command;

fn main() {
    println!(
        "cargo::rustc-check-cfg=cfg(sunsafepoint_hardware_double, sunsafepoint_hardware_sqrt, sunsafepoint_hardware_fma, sunsafepoint_fma_sqrt)"
    );
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=RUSTC_BOOTSTRAP");
    println!("cargo::rerun-if-env-changed=SUNSAFEPOINT_HARDWARE_MATH");
    println!("cargo::rerun-if-env-changed=SUNSAFEPOINT_MATH_VARIANT");
    let mode = env::var("SUNSAFEPOINT_HARDWARE_MATH").unwrap_or_default();
    let hardware_math = match mode.as_str() {
        "" | "auto" => true,
        "off" => false,
        other => panic!("SUNSAFEPOINT_HARDWARE_MATH is '{other}'; want auto or off"),
    };
    let target = Target::of_this_build();
    let variant = target.variant(hardware_math);
    println!("sunsafepoint: target {}, SUNSAFEPOINT_HARDWARE_MATH={}: {variant}", target.arch, mode_name(&mode));
    if let Ok(announced) = env::var("SUNSAFEPOINT_MATH_VARIANT") {
        if !announced.is_empty() && announced != variant.to_string() {
            panic!("configure announced the code variant '{announced}', build.rs chose '{variant}'");
        }
    }
    if variant.needs_core_float_math() && !compiler_has_core_float_math() {
        panic!(
            "the code variant for target {} is '{variant}', which reaches the processor's instructions \
             through core::f64::math (unstable, #![feature(core_float_math)]): build with \
             RUSTC_BOOTSTRAP=1 or a nightly compiler, or set SUNSAFEPOINT_HARDWARE_MATH=off for the \
             variant without them",
            target.arch
        );
    }
    if variant.hardware_double {
        println!("cargo::rustc-cfg=sunsafepoint_hardware_double");
    }
    match variant.sqrt {
        Sqrt::Instruction => println!("cargo::rustc-cfg=sunsafepoint_hardware_sqrt"),
        Sqrt::Newton => println!("cargo::rustc-cfg=sunsafepoint_fma_sqrt"),
        Sqrt::Libm => {}
    }
    if variant.fma {
        println!("cargo::rustc-cfg=sunsafepoint_hardware_fma");
    }
}

fn mode_name(mode: &str) -> &str {
    if mode.is_empty() {
        "auto"
    } else {
        mode
    }
}

/// The target's architecture and features, as rustc enables them.
struct Target {
    arch: String,
    abi: String,
    features: Vec<String>,
}

impl Target {
    /// This build's target: `rustc --print cfg` with the build's codegen flags, with
    /// RUSTC_BOOTSTRAP=1 for this query so that the unstable features are listed too.
    fn of_this_build() -> Target {
        let rustc = env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
        let triple = env::var("TARGET").expect("Cargo sets TARGET");
        let flags = env::var("CARGO_ENCODED_RUSTFLAGS").unwrap_or_default();
        let output = Command::new(&rustc)
            .env("RUSTC_BOOTSTRAP", "1")
            .args(["--print", "cfg", "--target", &triple])
            .args(flags.split('\x1f').filter(|flag| !flag.is_empty()))
            .output()
            .unwrap_or_else(|error| panic!("{rustc} --print cfg: {error}"));
        assert!(output.status.success(), "{rustc} --print cfg --target {triple} failed");
        let cfg = String::from_utf8_lossy(&output.stdout);
        let value = |line: &str, key: &str| {
            line.strip_prefix(key).and_then(|v| v.strip_prefix("=\"")?.strip_suffix('"')).map(String::from)
        };
        Target {
            arch: cfg.lines().find_map(|line| value(line, "target_arch")).unwrap_or_default(),
            abi: cfg.lines().find_map(|line| value(line, "target_abi")).unwrap_or_default(),
            features: cfg.lines().filter_map(|line| value(line, "target_feature")).collect(),
        }
    }

    fn has(&self, feature: &str) -> bool {
        self.features.iter().any(|f| f == feature)
    }

    /// The code variant: the instructions the processor has (where `hardware_math`), and the
    /// finiteness test its doubles favour.
    fn variant(&self, hardware_math: bool) -> Variant {
        // Arm reports VFP features on soft-float targets too (armv7a-none-eabi); PowerPC's SPE
        // cores have no classic FPU (target_abi "spe"). PowerPC and SPARC report no float
        // features: their hard-float targets are assumed (a custom soft-float target gets the
        // same bits through library calls).
        let arm_fpu = self.has("vfp2") && !self.has("soft-float");
        let spe = self.abi == "spe";
        let hardware_double = match self.arch.as_str() {
            "arm" => arm_fpu,
            "riscv32" | "riscv64" => self.has("d"),
            "powerpc" | "powerpc64" => !spe,
            "sparc" | "sparc64" => true,
            "x86" | "x86_64" => self.has("sse2"),
            "aarch64" => self.has("neon"),
            _ => false,
        };
        let (sqrt, fma) = if hardware_math {
            match self.arch.as_str() {
                // Double-precision VFP (vsqrt.f64); a fused multiply-add from VFPv4 on, which
                // every M-profile FPU with doubles has (FPv5: Cortex-M7, M55, M85).
                "arm" => (arm_fpu, arm_fpu && (self.has("vfp4") || self.has("fp-armv8") || self.has("mclass"))),
                // The D extension: fsqrt.d and fmadd.d.
                "riscv32" | "riscv64" => (self.has("d"), self.has("d")),
                // fmadd is in every PowerPC FPU (not in the SPE cores); fsqrt is optional (the
                // 750/RAD750 lacks it), so the square root is Newton's, with fmadd.
                "powerpc" | "powerpc64" => (false, !spe),
                // SPARC V8 has fsqrtd, and no fused multiply-add.
                "sparc" | "sparc64" => (true, false),
                // The libm crate already uses sqrtsd; vfmadd only where the build enables FMA.
                "x86" | "x86_64" => (false, self.has("fma")),
                _ => (false, false),
            }
        } else {
            (false, false)
        };
        // Where the square root would be software but the fused multiply-add is there,
        // Newton's iteration on it is several times cheaper than the libm crate's integer
        // square root (x86 and AArch64 have the instruction, which libm uses).
        let sqrt = match (sqrt, fma) {
            (true, _) => Sqrt::Instruction,
            (false, true) if !matches!(self.arch.as_str(), "x86" | "x86_64" | "aarch64") => Sqrt::Newton,
            _ => Sqrt::Libm,
        };
        Variant { sqrt, fma, hardware_double }
    }
}

#[derive(PartialEq)]
enum Sqrt {
    Instruction,
    Newton,
    Libm,
}

/// The code variant, written as configure announces it (cmake/SunsafepointRustTarget.cmake,
/// sunsafepoint_math_variant): `sqrt=…,product=…,finite=…`.
struct Variant {
    sqrt: Sqrt,
    fma: bool,
    hardware_double: bool,
}

impl Variant {
    fn needs_core_float_math(&self) -> bool {
        self.sqrt != Sqrt::Libm || self.fma
    }
}

impl std::fmt::Display for Variant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sqrt = match self.sqrt {
            Sqrt::Instruction => "instruction",
            Sqrt::Newton => "newton",
            Sqrt::Libm => "libm",
        };
        let product = if self.fma { "fma" } else { "dekker" };
        let finite = if self.hardware_double { "product" } else { "class" };
        write!(f, "sqrt={sqrt},product={product},finite={finite}")
    }
}

/// Whether this compiler, as Cargo runs it, accepts `#![feature(core_float_math)]` with the
/// functions used.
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
