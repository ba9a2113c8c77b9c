//! # sunsafepoint
//!
//! Sun-safe-pointing attitude guidance: Basilisk's `sunSafePoint` module (technical memo
//! "Basilisk-sunSafePoint", rev 1.3) as a Rust library with a C ABI.
//!
//! Given a sun heading `s` in body axes (any norm) and the body rate ω_B/N, it outputs the
//! attitude guidance message that aligns the commanded body axis ŝc with the sun: the MRP
//! attitude error σ_B/R, the rate error ω_B/R, and the reference rate and acceleration.
//! Without a usable sun heading (too short, or with a NaN or infinite component) it commands
//! a body-fixed search rate instead.
//!
//! This crate is pure, safe Rust (`no_std`, no `unsafe`, no C types):
//! - [`guidance`]: the memo's equations, safe Rust over `nalgebra::Vector3`, and the input
//!   policy (docs/input-policy.md).
//! - `numerics` (private): the float toolbox under them (correctly rounded square roots,
//!   exact products, the arctangent), each guarantee tested on its own.
//! - [`SunSafePoint`]: the safe Rust API over the same core.
//!
//! The C ABI (`SunSafePoint_reset`, `SunSafePoint_update`, `SunSafePoint_updateNav`,
//! `SunSafePoint_statusName`, `SunSafePoint_version`), Basilisk's message payloads, the
//! `SunSafePointConfig` struct and the header `include/sunsafepoint.h` belong to the C
//! crate in `capi/` (docs/source-layout.md), which builds `libsunsafepoint.a` and
//! `libsunsafepoint.so` over this one.
//!
//! ## From C
//! ```c
//! #include "sunsafepoint.h"
//! SunSafePointConfig config = {0};             /* Basilisk's defaults */
//! config.sHatBdyCmd[2] = 1.0;                  /* point +b3 at the sun */
//! if (SunSafePoint_reset(&config, 0) != SUNSAFEPOINT_STATUS_OK) { /* fault */ }
//! NavAttMsgPayload sun = {0};  sun.vehSunPntBdy[0] = 1.0;
//! IMUSensorBodyMsgPayload imu = {0};
//! AttGuidMsgPayload guidance;
//! int32_t status = SunSafePoint_update(&config, 0, &sun, &imu, &guidance);
//! ```
//!
//! ## From Rust
//! ```
//! use nalgebra::Vector3;
//! use sunsafepoint::{Parameters, SunSafePoint};
//!
//! let mut parameters = Parameters::new(Vector3::z()); // point +b3 at the sun
//! parameters.omega_RN_B = Vector3::new(0.0, 0.0, 0.1); // search rate without sun
//! let mut module = SunSafePoint::new(parameters)?;
//! let guidance = module.update(&Vector3::x(), &Vector3::new(0.01, 0.5, -0.2))?.guidance;
//! // A 90° error about -b2: σ = tan(π/8) (0, -1, 0).
//! assert!((guidance.sigma_BR.y + (std::f64::consts::PI / 8.0).tan()).abs() < 1e-15);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![deny(missing_docs)]
// No std, no alloc: the library needs only `core` (its unit tests use std).
#![cfg_attr(not(test), no_std)]
#![forbid(unsafe_code)]
// core's square root and fused multiply-add, where build.rs found the processor has them.
#![cfg_attr(
    any(sunsafepoint_hardware_sqrt, sunsafepoint_hardware_fma, sunsafepoint_fma_sqrt),
    feature(core_float_math)
)]

pub mod api;
pub mod guidance;
mod numerics;

pub use api::{SunSafePoint, UpdateOutput};
pub use guidance::{Guidance, Parameters, ResetError, SunHeading, UpdateError};
/// The vector type of the Rust API, re-exported so that callers need not depend on the
/// same `nalgebra` release themselves.
pub use nalgebra::Vector3;
