//! The C ABI: null checks, the reset-state check and status codes around the core in
//! [`crate::guidance`]. This is the only module with `unsafe` code.
//!
//! Every entry point reads its inputs into locals before writing anything. An update writes
//! the output message (and the config's telemetry) exactly when its status is
//! `SUNSAFEPOINT_STATUS_OK` or `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR`; on every other
//! status nothing is written.

#![allow(non_snake_case)]

use crate::config::{to_array, SunSafePointConfig, SUNSAFEPOINT_RESET_DONE};
use crate::guidance::{self, Module, Parameters, ResetError, SunHeading, UpdateError};
use crate::messages::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload};
use core::ffi::{c_char, CStr};
use nalgebra::Vector3;

/// Success: the output message (update) or the config (reset) was written.
///
/// The rule for every status of an update: `SUNSAFEPOINT_STATUS_OK` and
/// `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` mean the output message was written (command
/// it); every other status means nothing was written: the output message and the config
/// are exactly as they were.
pub const SUNSAFEPOINT_STATUS_OK: i32 = 0;
/// A pointer argument was NULL. Nothing was read or written.
pub const SUNSAFEPOINT_STATUS_NULL_POINTER: i32 = 1;
/// Update: the config has not been reset successfully (never reset, or the last reset
/// failed). Nothing was written.
pub const SUNSAFEPOINT_STATUS_NOT_RESET: i32 = 2;
/// Reset: `sHatBdyCmd` has a NaN or infinite component, or a norm below 0.1. Update: the
/// unit `sHatBdyCmd` (whenever the sun heading is used) or the unit `eHat180_B`
/// perpendicular to it (where the 180° axis is used) that reset left has been edited since
/// (reset again).
pub const SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS: i32 = 3;
/// Reset: `minUnitMag` or `smallAngle` is negative, NaN or infinite, or `omega_RN_B` or
/// `sunAxisSpinRate` is NaN or infinite. Update: `minUnitMag` or `smallAngle` has been edited
/// to such a value since reset (rates edited to non-finite values surface as
/// `SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT` where they are used).
pub const SUNSAFEPOINT_STATUS_INVALID_PARAMETER: i32 = 4;
/// Update: the sun heading `vehSunPntBdy` was not finite (a NaN or infinite component); the
/// no-sun guidance was written, as for a heading no longer than `minUnitMag` (memo §1.2.2:
/// `sigma_BR` = 0, `omega_RN_B` = the config's search rate, `omega_BR_B` = body rate minus
/// it, `domega_RN_B` = 0; telemetry unchanged). Not a refusal: the output message was
/// written and is safe to command; the status reports the failed sun sensor. (Before
/// release 1.2.0 this status meant the update was refused and nothing was written.)
pub const SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR: i32 = 5;
/// Update: the body rate (`AngVelBody` or `omega_BN_B`) has a NaN or infinite component,
/// whatever the sun heading. Nothing was written.
pub const SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE: i32 = 6;
/// Update: the guidance would not be finite (for example, a rate error that overflows).
/// Nothing was written.
pub const SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT: i32 = 7;
/// A pointer argument was not aligned to its type (8 bytes for every struct of this
/// header). Nothing was read or written. (Since release 1.2.0; a misaligned pointer was
/// undefined behaviour before.)
pub const SUNSAFEPOINT_STATUS_MISALIGNED_POINTER: i32 = 8;

/// The name of a status code, as the constant is spelt in the header (for example
/// `c"SUNSAFEPOINT_STATUS_NOT_RESET"` for 2), or `c"SUNSAFEPOINT_STATUS_UNKNOWN"` for a
/// value that is no status. The Rust API reports errors as [`ResetError`] and
/// [`UpdateError`], which `Display` a description; this names the C status codes.
pub const fn status_name(status: i32) -> &'static CStr {
    match status {
        SUNSAFEPOINT_STATUS_OK => c"SUNSAFEPOINT_STATUS_OK",
        SUNSAFEPOINT_STATUS_NULL_POINTER => c"SUNSAFEPOINT_STATUS_NULL_POINTER",
        SUNSAFEPOINT_STATUS_NOT_RESET => c"SUNSAFEPOINT_STATUS_NOT_RESET",
        SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS => c"SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS",
        SUNSAFEPOINT_STATUS_INVALID_PARAMETER => c"SUNSAFEPOINT_STATUS_INVALID_PARAMETER",
        SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR => c"SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR",
        SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE => c"SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE",
        SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT => c"SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT",
        SUNSAFEPOINT_STATUS_MISALIGNED_POINTER => c"SUNSAFEPOINT_STATUS_MISALIGNED_POINTER",
        _ => c"SUNSAFEPOINT_STATUS_UNKNOWN",
    }
}

fn reset_status(error: ResetError) -> i32 {
    match error {
        ResetError::CommandedAxis => SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS,
        ResetError::Parameter => SUNSAFEPOINT_STATUS_INVALID_PARAMETER,
    }
}

fn update_status(error: UpdateError) -> i32 {
    match error {
        UpdateError::BodyRate => SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE,
        UpdateError::Output => SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT,
        UpdateError::CommandedAxis => SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS,
    }
}

/// Turns a raw pointer into a reference, or returns `SUNSAFEPOINT_STATUS_NULL_POINTER`
/// (NULL) or `SUNSAFEPOINT_STATUS_MISALIGNED_POINTER` (not aligned to its type) from the
/// enclosing function, before anything is read through it.
macro_rules! non_null {
    ($ptr:expr, as_ref) => {{
        let ptr = non_null!(@check $ptr);
        // SAFETY: non-NULL and aligned (checked above); the caller guarantees that it is
        // valid for reads for the duration of the call, as documented on each entry point.
        unsafe { &*ptr }
    }};
    ($ptr:expr, as_mut) => {{
        let ptr = non_null!(@check $ptr);
        // SAFETY: as above, and valid for writes.
        unsafe { &mut *ptr }
    }};
    (@check $ptr:expr) => {{
        let ptr = $ptr;
        if ptr.is_null() {
            return SUNSAFEPOINT_STATUS_NULL_POINTER;
        }
        if !ptr.is_aligned() {
            return SUNSAFEPOINT_STATUS_MISALIGNED_POINTER;
        }
        ptr
    }};
}

/// Validates the parameters, normalises `sHatBdyCmd` in place and computes `eHat180_B`
/// (memo eqs. 8-9). Call before the first update and again after changing any parameter.
///
/// Refused, in this order: a NULL config (`SUNSAFEPOINT_STATUS_NULL_POINTER`) or one not
/// aligned to 8 bytes (`SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`), neither read nor written;
/// `sHatBdyCmd` non-finite or of norm below 0.1 (`SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS`);
/// `minUnitMag` or `smallAngle` negative or non-finite, or `omega_RN_B` or `sunAxisSpinRate`
/// non-finite (`SUNSAFEPOINT_STATUS_INVALID_PARAMETER`). A failed reset changes nothing but
/// `resetState`, which marks the config unusable: updates return
/// `SUNSAFEPOINT_STATUS_NOT_RESET` until a reset succeeds. No heap, no global state, no panic.
///
/// @param config    module configuration, aligned to 8 bytes (`_Alignof(SunSafePointConfig)`);
///                  must be valid for reads and writes, or NULL.
/// @param callTime  `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @return `SUNSAFEPOINT_STATUS_OK`, `SUNSAFEPOINT_STATUS_NULL_POINTER`,
///         `SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`,
///         `SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS` or `SUNSAFEPOINT_STATUS_INVALID_PARAMETER`.
///
/// # Safety
/// `config` is NULL, or misaligned (refused), or points to a valid, writable
/// `SunSafePointConfig` not accessed by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_reset(config: *mut SunSafePointConfig, callTime: u64) -> i32 {
    let _ = callTime;
    let config = non_null!(config, as_mut);
    match guidance::reset(&config.parameters()) {
        Ok(module) => {
            config.store_reset(&module);
            SUNSAFEPOINT_STATUS_OK
        }
        Err(error) => {
            config.resetState = 0;
            reset_status(error)
        }
    }
}

/// One guidance update with the memo's wiring: the body rate comes from the IMU message's
/// `AngVelBody`.
///
/// What was written, by status: on `SUNSAFEPOINT_STATUS_OK` and on
/// `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` the output message `*attGuidanceOutMsg` was
/// written (and the telemetry `sunAngleErr`, `sunMnvrVec` where the branch defines it):
/// command it. On every other status nothing was written: the output message and the config
/// are exactly as they were, so the caller can hold the last good command or go to its
/// fault handling.
///
/// Refused, in this order: a NULL pointer (`SUNSAFEPOINT_STATUS_NULL_POINTER`) or one not
/// aligned to its type (`SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`), each argument in turn;
/// then a config not reset successfully, never or not since a failed reset
/// (`SUNSAFEPOINT_STATUS_NOT_RESET`); thresholds edited in place since the reset to invalid
/// values (`SUNSAFEPOINT_STATUS_INVALID_PARAMETER`); a NaN or infinite component of the body
/// rate (`SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE`), whatever the sun heading; then, where
/// the update uses them, axes edited since the reset
/// (`SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS`); and a result that would not be finite,
/// such as an overflowing rate error (`SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT`).
///
/// A sun heading with a NaN or infinite component is not refused: the update writes the
/// memo's no-sun guidance (§1.2.2), as for a heading no longer than `minUnitMag`, and
/// returns `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` to report the failed sensor.
///
/// Whenever the output was written every component is finite and |sigma_BR| <= 1. A finite
/// sun heading may have any magnitude, subnormal ones included; it counts as available when
/// its true norm exceeds `minUnitMag`. No heap, no global state, no panic.
///
/// @param config             module configuration, reset successfully; aligned to 8 bytes.
/// @param callTime           `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy`; aligned to 8 bytes.
/// @param imuInMsg           body rate in `AngVelBody` [rad/s]; aligned to 8 bytes.
/// @param attGuidanceOutMsg  output guidance message; aligned to 8 bytes.
/// @return `SUNSAFEPOINT_STATUS_OK` or `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` (output
///         written), or one of the refusals (nothing written).
///
/// # Safety
/// Each pointer is NULL, or misaligned (refused), or valid for the access its type implies
/// (the config and output writable) and not written by another thread during the call; the
/// output message does not overlap the config or an input message. Every struct of this
/// header has the alignment of `double` (8 bytes on every supported target): a pointer into
/// a byte buffer must be aligned to it.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_update(
    config: *mut SunSafePointConfig,
    callTime: u64,
    sunDirectionInMsg: *const NavAttMsgPayload,
    imuInMsg: *const IMUSensorBodyMsgPayload,
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let _ = callTime;
    let rate = &non_null!(imuInMsg, as_ref).AngVelBody;
    // SAFETY: the caller's guarantees, passed on.
    unsafe { update_with_rate(config, sunDirectionInMsg, rate, attGuidanceOutMsg) }
}

/// One guidance update with Basilisk's wiring since release 0.3.1: the body rate comes from
/// a navigation attitude message's `omega_BN_B`. Otherwise the same as `SunSafePoint_update`.
///
/// On `SUNSAFEPOINT_STATUS_OK` and `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` the output
/// message was written; on every other status nothing was written.
///
/// @param config             module configuration, reset successfully; aligned to 8 bytes.
/// @param callTime           `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy`; aligned to 8 bytes.
/// @param imuInMsg           body rate in `omega_BN_B` [rad/s]; aligned to 8 bytes.
/// @param attGuidanceOutMsg  output guidance message; aligned to 8 bytes.
/// @return `SUNSAFEPOINT_STATUS_OK` or `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` (output
///         written), or one of the refusals (nothing written).
///
/// # Safety
/// As for `SunSafePoint_update`.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_updateNav(
    config: *mut SunSafePointConfig,
    callTime: u64,
    sunDirectionInMsg: *const NavAttMsgPayload,
    imuInMsg: *const NavAttMsgPayload,
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let _ = callTime;
    let rate = &non_null!(imuInMsg, as_ref).omega_BN_B;
    // SAFETY: the caller's guarantees, passed on.
    unsafe { update_with_rate(config, sunDirectionInMsg, rate, attGuidanceOutMsg) }
}

/// A message vector as a core vector, in place (the layouts are the same, asserted with
/// `module_in`'s): the body rate is read only where the update uses it, at its end, rather
/// than held in registers throughout.
#[inline(always)]
fn vector_in(v: &[f64; 3]) -> &Vector3<f64> {
    // SAFETY: `Vector3<f64>` has the layout of [f64; 3] (nalgebra's `Matrix` is repr(C)
    // over a repr(transparent) `ArrayStorage` of [[f64; 3]; 1]; its size and alignment are
    // asserted below), every bit pattern is a valid f64, and the reference borrows the message.
    unsafe { &*(v as *const [f64; 3]).cast::<Vector3<f64>>() }
}

/// Reads a message vector one component at a time. Callers typically have just written
/// the message, field by field or with a memcpy of their own; a wider load spanning two of
/// those stores cannot be forwarded from the store buffer and stalls the pipeline, so the
/// loads are kept scalar (volatile, which the compiler may not merge).
#[inline(always)]
fn load_vector(v: &[f64; 3]) -> Vector3<f64> {
    // SAFETY: each pointer comes from a reference to an initialised f64.
    unsafe {
        Vector3::new(core::ptr::read_volatile(&v[0]), core::ptr::read_volatile(&v[1]), core::ptr::read_volatile(&v[2]))
    }
}

/// The module state in a config, read in place: the config's first fields are a `Module`'s,
/// in the same order and layout (asserted below), so an update reads each parameter where
/// it uses it instead of copying them all first.
#[inline(always)]
fn module_in(config: &SunSafePointConfig) -> &Module {
    // SAFETY: `Module` (repr(C)) has the layout of the config's first fields (asserted
    // below), every bit pattern is a valid f64, and the reference borrows the config.
    unsafe { &*(config as *const SunSafePointConfig).cast::<Module>() }
}

// The layouts `module_in` and `vector_in` rely on.
const _: () = {
    use core::mem::{align_of, offset_of, size_of};
    type C = SunSafePointConfig;
    assert!(offset_of!(Module, parameters) == 0);
    assert!(offset_of!(Parameters, sHatBdyCmd) == offset_of!(C, sHatBdyCmd));
    assert!(offset_of!(Parameters, minUnitMag) == offset_of!(C, minUnitMag));
    assert!(offset_of!(Parameters, smallAngle) == offset_of!(C, smallAngle));
    assert!(offset_of!(Parameters, omega_RN_B) == offset_of!(C, omega_RN_B));
    assert!(offset_of!(Parameters, sunAxisSpinRate) == offset_of!(C, sunAxisSpinRate));
    assert!(offset_of!(Module, eHat180_B) == offset_of!(C, eHat180_B));
    assert!(size_of::<Vector3<f64>>() == size_of::<[f64; 3]>());
    assert!(align_of::<Vector3<f64>>() == align_of::<[f64; 3]>());
    assert!(size_of::<Module>() == offset_of!(C, eHat180_B) + size_of::<[f64; 3]>());
    assert!(align_of::<Module>() <= align_of::<C>());
};

/// The part both update entry points share, once the body rate has been found. Inlined
/// into each, so that the inputs are read once, straight from the caller's messages.
///
/// # Safety
/// As for the entry points: each pointer is NULL or valid, and the output message does not
/// overlap the config or an input message.
#[inline(always)]
unsafe fn update_with_rate(
    config: *mut SunSafePointConfig,
    sunDirectionInMsg: *const NavAttMsgPayload,
    omega_BN_B: &[f64; 3],
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let sun = &non_null!(sunDirectionInMsg, as_ref).vehSunPntBdy;
    let out = non_null!(attGuidanceOutMsg, as_mut);
    let config = non_null!(config, as_mut);
    if config.resetState != SUNSAFEPOINT_RESET_DONE {
        return SUNSAFEPOINT_STATUS_NOT_RESET;
    }
    // A config edited in place since its reset is checked, not trusted (see `Module`).
    let module = module_in(config);
    if let Err(error) = module.check_reset_state() {
        return reset_status(error);
    }
    match guidance::evaluate(module, &load_vector(sun), vector_in(omega_BN_B)) {
        Ok(update) => {
            let g = &update.guidance;
            *out = AttGuidMsgPayload {
                sigma_BR: to_array(&g.sigma_BR),
                omega_BR_B: to_array(&g.omega_BR_B),
                omega_RN_B: to_array(&g.omega_RN_B),
                domega_RN_B: to_array(&g.domega_RN_B),
            };
            config.store_telemetry(&update);
            // The no-sun guidance of a heading that was not finite is written, and reported.
            if update.sun == SunHeading::NotFinite {
                SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR
            } else {
                SUNSAFEPOINT_STATUS_OK
            }
        }
        Err(error) => update_status(error),
    }
}

/// The name of a status code for logs: the header's constant name as a static,
/// NUL-terminated string (`"SUNSAFEPOINT_STATUS_NOT_RESET"` for 2), or
/// `"SUNSAFEPOINT_STATUS_UNKNOWN"` for any value that is not a `SUNSAFEPOINT_STATUS_*`
/// code. Never NULL; the string must not be written or freed. No heap, no state, no panic.
///
/// @param status  a value returned by `SunSafePoint_reset`, `SunSafePoint_update` or
///                `SunSafePoint_updateNav`, or any other value.
/// @return the constant's name, valid for the life of the program.
#[no_mangle]
pub extern "C" fn SunSafePoint_statusName(status: i32) -> *const c_char {
    status_name(status).as_ptr()
}

/// Parses one decimal component of the crate version at compile time. A component of
/// `limit` or more fails the build: it would make `SUNSAFEPOINT_VERSION` ambiguous.
const fn version_component(digits: &str, limit: u32) -> u32 {
    let digits = digits.as_bytes();
    assert!(!digits.is_empty(), "empty version component");
    let mut value = 0u32;
    let mut i = 0;
    while i < digits.len() {
        assert!(digits[i].is_ascii_digit(), "version component is not decimal");
        value = value * 10 + (digits[i] - b'0') as u32;
        i += 1;
    }
    assert!(value < limit, "version component too large for SUNSAFEPOINT_VERSION");
    value
}

/// `MAJOR * 10000 + MINOR * 100 + PATCH`, from Cargo.toml.
const VERSION: u32 = version_component(env!("CARGO_PKG_VERSION_MAJOR"), 400_000) * 10_000
    + version_component(env!("CARGO_PKG_VERSION_MINOR"), 100) * 100
    + version_component(env!("CARGO_PKG_VERSION_PATCH"), 100);

/// The version of the library linked, as `MAJOR * 10000 + MINOR * 100 + PATCH` (10203 for
/// 1.2.3): the value of `SUNSAFEPOINT_VERSION` in the header of the same release. Compare
/// the two to detect a header and library of different releases.
#[no_mangle]
pub extern "C" fn SunSafePoint_version() -> u32 {
    VERSION
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The version parser run as code (the build evaluates it only at compile time):
    /// decimal components below the limit parse, anything else stops the build.
    /// Verifies: SSP-ABI-3
    #[test]
    fn version_components_parse_or_stop_the_build() {
        assert_eq!(version_component("0", 100), 0);
        assert_eq!(version_component("42", 100), 42);
        assert_eq!(version_component("399999", 400_000), 399_999);
        for (digits, limit) in [("", 100), ("1a", 100), ("-1", 100), ("100", 100)] {
            assert!(std::panic::catch_unwind(|| version_component(digits, limit)).is_err(), "{digits:?} < {limit}");
        }
        assert_eq!(SunSafePoint_version(), VERSION);
    }
}
