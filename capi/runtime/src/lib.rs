//! The two items a `no_std` C library needs from Rust and that std would otherwise provide:
//! the panic handler, which the language requires, and the personality routine, which the
//! hosted target's precompiled `core` refers to. Both are off with the `hosted` feature,
//! for builds that link std anyway (see Cargo.toml): a program may hold only one panic
//! handler.

#![no_std]

/// Required by the language in a `no_std` artefact, and never called: the release build's
/// exported functions reach no panic path. If one ever did, a panic must not unwind into C
/// (there is no libc `abort` to call either): the handler traps with an undefined
/// instruction (`trap`).
///
/// In optimised builds (every release build: `cfg(not(debug_assertions))`, on every target)
/// it also calls `sunsafepoint_panic_is_reachable`, a function that nothing defines, so the
/// absence of reachable panics is proved at link time: with `lto` the handler survives only
/// if some code can panic, and then a C program linked with `-Wl,--gc-sections` that calls
/// the exported function concerned fails with an undefined reference to it
/// (tests/cross/run.sh links such programs for five processors; the shared library would
/// name it as an undefined symbol, which tests/no_panic_reachable.py rejects and the
/// dynamic loader refuses). Debug builds (no LTO, overflow checks) keep panic paths by
/// design, so they only trap.
#[cfg(not(feature = "hosted"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    #[cfg(not(debug_assertions))]
    {
        extern "C" {
            /// Defined nowhere, on purpose (see above): a reference to it fails the link.
            fn sunsafepoint_panic_is_reachable();
        }
        // SAFETY: never executed: a program in which this call survives does not link.
        unsafe { sunsafepoint_panic_is_reachable() }
    }
    trap()
}

/// Stops the processor with an undefined (illegal) instruction, which raises the target's
/// fault exception, where the architecture's inline assembly is stable (x86, x86-64, Arm,
/// AArch64, RISC-V); elsewhere (PowerPC, SPARC, ...) it spins in a loop the compiler may not
/// remove.
#[cfg(not(feature = "hosted"))]
#[inline(always)]
fn trap() -> ! {
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    // SAFETY: `ud2` touches no memory or register; it raises an invalid-opcode exception.
    unsafe {
        core::arch::asm!("ud2", options(noreturn, nomem, nostack))
    }
    #[cfg(any(target_arch = "arm", target_arch = "aarch64"))]
    // SAFETY: `udf` (permanently undefined) touches nothing; it raises an undefined-instruction exception.
    unsafe {
        core::arch::asm!("udf #0", options(noreturn, nomem, nostack))
    }
    #[cfg(any(target_arch = "riscv32", target_arch = "riscv64"))]
    // SAFETY: `unimp` touches nothing; it raises an illegal-instruction exception.
    unsafe {
        core::arch::asm!("unimp", options(noreturn, nomem, nostack))
    }
    #[allow(unreachable_code)]
    loop {
        core::hint::spin_loop();
    }
}

// The precompiled `core` of hosted targets (x86_64-unknown-linux-gnu, x86_64-pc-windows-gnu,
// ...) was built with `panic = "unwind"`, so its unwind tables name the personality routine
// `rust_eh_personality` even though this library aborts on panic; an optimised LTO build drops
// those references, an unoptimised one keeps them (a `-Zbuild-std=core` build with this
// workspace's `panic = "abort"` has none). Nothing here unwinds, so the routine is never
// called: an empty symbol satisfies the link. It is defined in assembly because only assembly
// can make it hidden, so that the shared library does not export it (a `#[no_mangle]` Rust
// function would be). Bare-metal targets' `core` is built with `panic = "abort"` and needs
// none. The directives depend on the object format: ELF (Linux, the BSDs, ...), COFF
// (Windows: no visibility, a DLL exports only what rustc's export list names) and Mach-O
// (Apple: a leading underscore, `.private_extern` for hidden).
#[cfg(not(any(feature = "hosted", target_os = "none", windows, target_vendor = "apple")))]
core::arch::global_asm!(
    ".pushsection .text.rust_eh_personality,\"ax\",%progbits",
    ".globl rust_eh_personality",
    ".hidden rust_eh_personality",
    "rust_eh_personality:",
    ".popsection",
);
#[cfg(all(not(feature = "hosted"), windows))]
core::arch::global_asm!(
    ".pushsection .text$rust_eh_personality,\"xr\"",
    ".globl rust_eh_personality",
    ".def rust_eh_personality",
    ".scl 2",
    ".type 32",
    ".endef",
    "rust_eh_personality:",
    ".popsection",
);
#[cfg(all(not(feature = "hosted"), target_vendor = "apple"))]
core::arch::global_asm!(
    ".pushsection __TEXT,__text,regular,pure_instructions",
    ".globl _rust_eh_personality",
    ".private_extern _rust_eh_personality",
    "_rust_eh_personality:",
    ".popsection",
);
