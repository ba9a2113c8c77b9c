//! The C ABI: null and alignment checks, the reset-state check and status codes around the
//! core crate's [`guidance`]. This is the only module with `unsafe` code.
//!
//! Every entry point works in three steps, and no Rust reference to caller memory exists at
//! any time (only raw-pointer reads and writes of whole fields), so the caller's buffers may
//! overlap:
//! 1. check every pointer (NULL, alignment) before anything is read;
//! 2. read the inputs and the config **by value** into locals;
//! 3. compute with the core, then write the outputs: the output message, then the config's
//!    telemetry (an update), or the config's derived state (a reset), and only where the
//!    status says so. An update writes the output message and telemetry exactly when its
//!    status is `SUNSAFEPOINT_STATUS_OK` or `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR`; on
//!    every other status nothing is written.

#![allow(non_snake_case)]

use crate::config::{to_array, SunSafePointConfig, SUNSAFEPOINT_RESET_DONE};
use crate::messages::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload};
use core::ffi::{c_char, CStr};
use sunsafepoint_core::guidance::{self, Module, Parameters, ResetError, SunHeading, UpdateError};
use sunsafepoint_core::Vector3;

/// [-] The shortest `sHatBdyCmd` a reset accepts, before normalising it (as Basilisk's
/// module: a shorter axis is refused with `SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS`).
pub const SUNSAFEPOINT_MIN_COMMANDED_AXIS_NORM: f64 = 0.1;
const _: () = assert!(SUNSAFEPOINT_MIN_COMMANDED_AXIS_NORM == sunsafepoint_core::guidance::MIN_COMMANDED_AXIS_NORM);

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
/// Reset: `sHatBdyCmd` has a NaN or infinite component, or a norm below
/// `SUNSAFEPOINT_MIN_COMMANDED_AXIS_NORM`. Update: the unit `sHatBdyCmd` (whenever the sun
/// heading is used) or the unit `eHat180_B` perpendicular to it (where the 180° axis is
/// used) that reset left has been edited since (`sHatBdyCmd` takes effect only at a reset:
/// reset again).
pub const SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS: i32 = 3;
/// Reset: `minUnitMag` or `smallAngle` is negative, NaN or infinite, or `omega_RN_B` or
/// `sunAxisSpinRate` is NaN or infinite. Update: `minUnitMag` or `smallAngle` has been edited
/// to such a value since reset (the tuning parameters take effect at the next update; rates
/// edited to non-finite values surface as `SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT` where they
/// are used).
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
/// A pointer argument was not aligned to its type (every struct of this header has the
/// alignment of `double`: 8 bytes, or 4 where the ABI aligns doubles to 4, as on i686).
/// Nothing was read or written.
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

/// `SUNSAFEPOINT_STATUS_NULL_POINTER` for NULL, `SUNSAFEPOINT_STATUS_MISALIGNED_POINTER` for
/// a pointer not aligned to its type, `SUNSAFEPOINT_STATUS_OK` (0) for one that may be read.
/// A sum, not a choice: NULL is aligned, so at most one term is non-zero, and no branch
/// asks whether a misaligned pointer is NULL, which it never is.
fn pointer_status<T>(ptr: *const T) -> i32 {
    i32::from(ptr.is_null()) * SUNSAFEPOINT_STATUS_NULL_POINTER
        + i32::from(!ptr.is_aligned()) * SUNSAFEPOINT_STATUS_MISALIGNED_POINTER
}

/// Validates the parameters, normalises `sHatBdyCmd` in place and computes `eHat180_B`
/// (memo eqs. 8-9). Call before the first update and again after changing `sHatBdyCmd`
/// (the tuning parameters take effect at the next update: see `SunSafePointConfig`).
///
/// Refused, in this order: a NULL config (`SUNSAFEPOINT_STATUS_NULL_POINTER`) or one not
/// aligned to its type (`SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`), neither read nor written;
/// `sHatBdyCmd` non-finite or of norm below `SUNSAFEPOINT_MIN_COMMANDED_AXIS_NORM`
/// (`SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS`);
/// `minUnitMag` or `smallAngle` negative or non-finite, or `omega_RN_B` or `sunAxisSpinRate`
/// non-finite (`SUNSAFEPOINT_STATUS_INVALID_PARAMETER`). A failed reset changes nothing but
/// `resetState`, which marks the config unusable: updates return
/// `SUNSAFEPOINT_STATUS_NOT_RESET` until a reset succeeds. No heap, no global state, no panic.
///
/// @param config    module configuration, aligned to `_Alignof(SunSafePointConfig)`;
///                  must be valid for reads and writes, or NULL.
/// @param callTime  `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @return `SUNSAFEPOINT_STATUS_OK`, `SUNSAFEPOINT_STATUS_NULL_POINTER`,
///         `SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`,
///         `SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS` or `SUNSAFEPOINT_STATUS_INVALID_PARAMETER`.
///
/// # Safety
/// `config` is NULL, or misaligned (refused), or points to a valid, writable
/// `SunSafePointConfig` that no other thread accesses during the call.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_reset(config: *mut SunSafePointConfig, callTime: u64) -> i32 {
    let _ = callTime;
    let status = pointer_status(config);
    if status != SUNSAFEPOINT_STATUS_OK {
        return status;
    }
    // SAFETY: non-NULL and aligned (checked above); the caller guarantees that it points to
    // a valid config that no other thread accesses during the call.
    let parameters = unsafe { parameters_at(config) };
    match guidance::reset(&parameters) {
        Ok(module) => {
            // SAFETY: as above, and valid for writes; whole fields written through the raw
            // pointer.
            unsafe {
                (*config).sHatBdyCmd = to_array(&module.parameters().sHatBdyCmd);
                (*config).eHat180_B = to_array(&module.eHat180_B());
                (*config).resetState = SUNSAFEPOINT_RESET_DONE;
            }
            SUNSAFEPOINT_STATUS_OK
        }
        Err(error) => {
            // SAFETY: as above.
            unsafe { (*config).resetState = 0 };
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
/// aligned to its type (`SUNSAFEPOINT_STATUS_MISALIGNED_POINTER`), the arguments in their
/// order (config, sun message, rate message, output message), the first at fault named;
/// then a config not reset successfully, never or not since a failed reset
/// (`SUNSAFEPOINT_STATUS_NOT_RESET`); thresholds edited in place since the reset to invalid
/// values (`SUNSAFEPOINT_STATUS_INVALID_PARAMETER`: the tuning parameters take effect at the
/// next update, see `SunSafePointConfig`); a NaN or infinite component of the body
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
/// @param config             module configuration, reset successfully; aligned to its type.
/// @param callTime           `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy`; aligned to its type.
/// @param imuInMsg           body rate in `AngVelBody` [rad/s]; aligned to its type.
/// @param attGuidanceOutMsg  output guidance message; aligned to its type.
/// @return `SUNSAFEPOINT_STATUS_OK` or `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` (output
///         written), or one of the refusals (nothing written).
///
/// The buffers may overlap (the output message over an input message, one message passed as
/// both inputs, the config inside a message buffer): every input and the config are read by
/// value before anything is written, so the output is computed from the inputs as they were
/// at the call; then the output message is written, then the config's telemetry.
///
/// # Safety
/// Each pointer is NULL, or misaligned (refused), or valid for the access its type implies
/// (the config and output writable), and no other thread accesses what it points to during
/// the call. Every struct of this header has the alignment of `double` (8 bytes, or 4 where
/// the ABI aligns doubles to 4, as on i686): a pointer into a byte buffer must be aligned to it.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_update(
    config: *mut SunSafePointConfig,
    callTime: u64,
    sunDirectionInMsg: *const NavAttMsgPayload,
    imuInMsg: *const IMUSensorBodyMsgPayload,
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let _ = callTime;
    // SAFETY: called only with `imuInMsg` once checked (non-NULL, aligned); the caller
    // guarantees it is valid for reads. Copies the field: no reference is made.
    let rate_of = |imu: *const IMUSensorBodyMsgPayload| unsafe { (*imu).AngVelBody };
    // SAFETY: the caller's guarantees, passed on.
    unsafe { update_with_rate(config, sunDirectionInMsg, imuInMsg, rate_of, attGuidanceOutMsg) }
}

/// One guidance update with Basilisk's wiring since release 0.3.1: the body rate comes from
/// a navigation attitude message's `omega_BN_B`. Otherwise the same as `SunSafePoint_update`.
///
/// On `SUNSAFEPOINT_STATUS_OK` and `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR` the output
/// message was written; on every other status nothing was written.
///
/// @param config             module configuration, reset successfully; aligned to its type.
/// @param callTime           `[ns]` scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy`; aligned to its type.
/// @param imuInMsg           body rate in `omega_BN_B` [rad/s]; aligned to its type.
/// @param attGuidanceOutMsg  output guidance message; aligned to its type.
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
    // SAFETY: as in `SunSafePoint_update`.
    let rate_of = |imu: *const NavAttMsgPayload| unsafe { (*imu).omega_BN_B };
    // SAFETY: the caller's guarantees, passed on.
    unsafe { update_with_rate(config, sunDirectionInMsg, imuInMsg, rate_of, attGuidanceOutMsg) }
}

/// The user-set parameters of the config at `config`, as the core sees them, read field by
/// field (an update reads only what it uses: no copy of the telemetry).
///
/// # Safety
/// `config` is non-NULL, aligned and valid for reads, and no other thread writes it.
unsafe fn parameters_at(config: *const SunSafePointConfig) -> Parameters {
    // SAFETY: the caller's guarantees; each read copies one field, so no reference to the
    // caller's memory exists.
    unsafe {
        Parameters {
            sHatBdyCmd: Vector3::from((*config).sHatBdyCmd),
            minUnitMag: (*config).minUnitMag,
            smallAngle: (*config).smallAngle,
            omega_RN_B: Vector3::from((*config).omega_RN_B),
            sunAxisSpinRate: (*config).sunAxisSpinRate,
        }
    }
}

/// The part both update entry points share. `rate_of` reads the body rate from the
/// checked rate message pointer (`AngVelBody` or `omega_BN_B`), by value.
///
/// # Safety
/// As for the entry points: each pointer is NULL, misaligned (refused), or valid for the
/// access its type implies, and not accessed by another thread during the call. `rate_of`
/// is called only with the checked `imuInMsg`.
#[inline(always)]
unsafe fn update_with_rate<M>(
    config: *mut SunSafePointConfig,
    sunDirectionInMsg: *const NavAttMsgPayload,
    imuInMsg: *const M,
    rate_of: impl FnOnce(*const M) -> [f64; 3],
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    // 1. Every pointer checked before anything is read: all four at once (the statuses are
    // non-zero only for a refusal), then, on a refusal, the first at fault in argument order
    // (the documented order) named; when the first three are usable it is the fourth.
    let statuses = [
        pointer_status(config),
        pointer_status(sunDirectionInMsg),
        pointer_status(imuInMsg),
        pointer_status(attGuidanceOutMsg),
    ];
    if (statuses[0] | statuses[1] | statuses[2] | statuses[3]) != SUNSAFEPOINT_STATUS_OK {
        if statuses[0] != SUNSAFEPOINT_STATUS_OK {
            return statuses[0];
        }
        if statuses[1] != SUNSAFEPOINT_STATUS_OK {
            return statuses[1];
        }
        if statuses[2] != SUNSAFEPOINT_STATUS_OK {
            return statuses[2];
        }
        return statuses[3];
    }
    // 2. The inputs, by value.
    // SAFETY: each pointer is non-NULL and aligned (checked above) and valid for reads (the
    // caller's guarantee); each read copies one field, so no reference to caller memory
    // exists and the buffers may overlap one another. The telemetry is not read: an update
    // only writes it.
    let (omega_BN_B, sun, reset_state, parameters, eHat180_B) = unsafe {
        (
            rate_of(imuInMsg),
            (*sunDirectionInMsg).vehSunPntBdy,
            (*config).resetState,
            parameters_at(config),
            (*config).eHat180_B,
        )
    };
    if reset_state != SUNSAFEPOINT_RESET_DONE {
        return SUNSAFEPOINT_STATUS_NOT_RESET;
    }
    let module = match Module::from_reset_state(parameters, Vector3::from(eHat180_B)) {
        Ok(module) => module,
        Err(error) => return reset_status(error),
    };
    // 3. The core's update, then the outputs where the status says so.
    match guidance::update(&module, &Vector3::from(sun), &Vector3::from(omega_BN_B)) {
        Ok(update) => {
            // SAFETY: both pointers are non-NULL, aligned and valid for writes (the caller's
            // guarantee); whole values are written through the raw pointers, the message
            // first, so where it overlaps the config the telemetry written after it stands.
            unsafe {
                attGuidanceOutMsg.write(AttGuidMsgPayload::from(&update.guidance));
                if let Some(angle) = update.sunAngleErr() {
                    (*config).sunAngleErr = angle;
                }
                if let Some(axis) = update.sunMnvrVec() {
                    (*config).sunMnvrVec = to_array(&axis);
                }
            }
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

/// One decimal component of the crate version (`CARGO_PKG_VERSION_*`, from the workspace
/// version in the root Cargo.toml), parsed at compile time: anything else stops the build.
/// A macro, not a `const fn`, so that no runtime copy of it exists.
macro_rules! version_component {
    ($digits:expr) => {
        match u32::from_str_radix($digits, 10) {
            Ok(value) => value,
            Err(_) => panic!("version component is not a decimal number"),
        }
    };
}

const VERSION_MAJOR: u32 = version_component!(env!("CARGO_PKG_VERSION_MAJOR"));
const VERSION_MINOR: u32 = version_component!(env!("CARGO_PKG_VERSION_MINOR"));
const VERSION_PATCH: u32 = version_component!(env!("CARGO_PKG_VERSION_PATCH"));

/// `MAJOR * 10000 + MINOR * 100 + PATCH`. A minor or patch of 100 or more would make the
/// number ambiguous, and a major that overflows it would wrap: either stops the build.
const VERSION: u32 = {
    assert!(VERSION_MINOR < 100 && VERSION_PATCH < 100, "version component too large for SUNSAFEPOINT_VERSION");
    match VERSION_MAJOR.checked_mul(10_000) {
        Some(major) => major + VERSION_MINOR * 100 + VERSION_PATCH,
        None => panic!("major version too large for SUNSAFEPOINT_VERSION"),
    }
};

/// The version of the library linked, as `MAJOR * 10000 + MINOR * 100 + PATCH` (10203 for
/// 1.2.3): the value of `SUNSAFEPOINT_VERSION` in the header of the same release. Compare
/// the two to detect a header and library of different releases.
#[no_mangle]
pub extern "C" fn SunSafePoint_version() -> u32 {
    VERSION
}
