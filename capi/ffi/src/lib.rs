//! The C API of sunsafepoint: what `libsunsafepoint.a` and `libsunsafepoint.so` export
//! (built by the `sunsafepoint-capi` package in capi/, which links this crate), and the
//! header `include/sunsafepoint.h`, generated from this crate by cbindgen (cbindgen.toml).
//!
//! This crate owns everything C sees: Basilisk's message payloads ([`messages`]), the module
//! configuration [`SunSafePointConfig`] ([`config`]), and the entry points with their status
//! codes ([`ffi`], the only `unsafe` code of the project besides the C runtime). It
//! knows no maths: every entry point checks its pointers, reads its inputs by value, calls
//! the pure-Rust core crate `sunsafepoint` (src/, here `sunsafepoint_core`) and writes the
//! output message and telemetry at the end, only where the status says so.
//!
//! The crate is `no_std` and has no panic handler: the C artefacts take theirs from
//! `sunsafepoint-c-runtime` (capi/runtime), and the std programs that link this rlib (its
//! tests) bring std's.

#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]

pub mod config;
pub mod ffi;
pub mod messages;

pub use config::{SunSafePointConfig, SUNSAFEPOINT_RESET_DONE};
pub use messages::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload};
