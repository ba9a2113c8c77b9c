//! The C libraries of sunsafepoint: `libsunsafepoint.a` and `libsunsafepoint.so`, exporting
//! the `SunSafePoint_*` functions of the C API crate `sunsafepoint-ffi` (capi/ffi/) and
//! nothing of Rust's hosted runtime. The libraries are `no_std`, so what a C program links
//! needs only the C compiler's own runtime (`memcpy`, `memmove`, `memset`, `memcmp`/`bcmp`
//! and libgcc).
//!
//! The panic handler and personality routine a `no_std` artefact needs come from
//! `sunsafepoint-c-runtime` (capi/runtime), not from an rlib, because a program may hold
//! only one panic handler: every std program that uses the rlibs (their tests, examples,
//! Rust users) brings std's.

#![cfg_attr(not(test), no_std)]

// Links the C API in; its `#[no_mangle] extern "C"` functions are the exports.
extern crate sunsafepoint_c_runtime;
extern crate sunsafepoint_ffi;
