//! The C ABI: null checks, the reset-state check and status codes around the core in
//! [`crate::guidance`]. This is the only module with `unsafe` code.
//!
//! Every entry point reads its inputs into locals before writing anything, and writes the
//! output message and the config only when the status is `SUNSAFEPOINT_STATUS_OK`.

#![allow(non_snake_case)]

use crate::config::{SunSafePointConfig, SUNSAFEPOINT_RESET_DONE};
use crate::guidance::{self, Module, ResetError, UpdateError};
use crate::messages::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload};
use nalgebra::Vector3;

/// Success: the output message (update) or the config (reset) was written.
pub const SUNSAFEPOINT_STATUS_OK: i32 = 0;
/// A pointer argument was NULL. Nothing was read or written.
pub const SUNSAFEPOINT_STATUS_NULL_POINTER: i32 = 1;
/// Update: the config has not been reset successfully (never reset, or the last reset
/// failed). Nothing was written.
pub const SUNSAFEPOINT_STATUS_NOT_RESET: i32 = 2;
/// Reset: `sHatBdyCmd` has a NaN or infinite component, or a norm below 0.1. Update: the
/// `sHatBdyCmd` or `eHat180_B` that reset left has since been changed (reset again).
pub const SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS: i32 = 3;
/// `minUnitMag` or `smallAngle` is negative, NaN or infinite, or `omega_RN_B` or
/// `sunAxisSpinRate` is NaN or infinite.
pub const SUNSAFEPOINT_STATUS_INVALID_PARAMETER: i32 = 4;
/// Update: the sun heading `vehSunPntBdy` has a NaN or infinite component.
pub const SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR: i32 = 5;
/// Update: the body rate (`AngVelBody` or `omega_BN_B`) has a NaN or infinite component.
pub const SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE: i32 = 6;
/// Update: the guidance would not be finite (for example, a rate error that overflows).
pub const SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT: i32 = 7;

fn reset_status(error: ResetError) -> i32 {
    match error {
        ResetError::CommandedAxis => SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS,
        ResetError::Parameter => SUNSAFEPOINT_STATUS_INVALID_PARAMETER,
    }
}

fn update_status(error: UpdateError) -> i32 {
    match error {
        UpdateError::SunVector => SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR,
        UpdateError::BodyRate => SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE,
        UpdateError::Output => SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT,
    }
}

/// Turns a raw pointer into a reference, or returns `SUNSAFEPOINT_STATUS_NULL_POINTER`
/// from the enclosing function.
macro_rules! non_null {
    ($ptr:expr, $as_ref:ident) => {
        // SAFETY: the caller guarantees that a non-NULL pointer is valid and aligned
        // for the duration of the call, as documented on each entry point.
        match unsafe { $ptr.$as_ref() } {
            Some(reference) => reference,
            None => return SUNSAFEPOINT_STATUS_NULL_POINTER,
        }
    };
}

/// Validates the parameters, normalises `sHatBdyCmd` in place and computes `eHat180_B`
/// (memo eqs. 8-9). Call before the first update and again after changing any parameter.
///
/// On failure only `resetState` changes: the config is marked not reset, and updates
/// return `SUNSAFEPOINT_STATUS_NOT_RESET` until a reset succeeds.
///
/// @param config    module configuration; must be valid for reads and writes, or NULL.
/// @param callTime  [ns] scheduler time; accepted for Basilisk parity, not used.
/// @return `SUNSAFEPOINT_STATUS_OK`, `SUNSAFEPOINT_STATUS_NULL_POINTER`,
///         `SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS` or `SUNSAFEPOINT_STATUS_INVALID_PARAMETER`.
///
/// # Safety
/// `config` is NULL or points to a valid, writable `SunSafePointConfig` not accessed by
/// another thread during the call.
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
/// `AngVelBody`. Writes `*attGuidanceOutMsg` and the telemetry `sunAngleErr` and
/// `sunMnvrVec` only on `SUNSAFEPOINT_STATUS_OK`; on any other status nothing changes.
///
/// @param config             module configuration, reset successfully.
/// @param callTime           [ns] scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy` (any finite norm).
/// @param imuInMsg           body rate in `AngVelBody` [rad/s].
/// @param attGuidanceOutMsg  output guidance message.
/// @return `SUNSAFEPOINT_STATUS_OK` or one of the error statuses.
///
/// # Safety
/// Each pointer is NULL or valid for the access its type implies (the config and output
/// writable) and not written by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn SunSafePoint_update(
    config: *mut SunSafePointConfig,
    callTime: u64,
    sunDirectionInMsg: *const NavAttMsgPayload,
    imuInMsg: *const IMUSensorBodyMsgPayload,
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let _ = callTime;
    let rate = non_null!(imuInMsg, as_ref).AngVelBody;
    update_with_rate(config, sunDirectionInMsg, rate, attGuidanceOutMsg)
}

/// One guidance update with Basilisk's wiring since release 0.3.1: the body rate comes from
/// a navigation attitude message's `omega_BN_B`. Otherwise the same as `SunSafePoint_update`.
///
/// @param config             module configuration, reset successfully.
/// @param callTime           [ns] scheduler time; accepted for Basilisk parity, not used.
/// @param sunDirectionInMsg  sun heading in `vehSunPntBdy` (any finite norm).
/// @param imuInMsg           body rate in `omega_BN_B` [rad/s].
/// @param attGuidanceOutMsg  output guidance message.
/// @return `SUNSAFEPOINT_STATUS_OK` or one of the error statuses.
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
    let rate = non_null!(imuInMsg, as_ref).omega_BN_B;
    update_with_rate(config, sunDirectionInMsg, rate, attGuidanceOutMsg)
}

/// The part both update entry points share, once the body rate has been read.
fn update_with_rate(
    config: *mut SunSafePointConfig,
    sunDirectionInMsg: *const NavAttMsgPayload,
    omega_BN_B: [f64; 3],
    attGuidanceOutMsg: *mut AttGuidMsgPayload,
) -> i32 {
    let sun = non_null!(sunDirectionInMsg, as_ref).vehSunPntBdy;
    let out = non_null!(attGuidanceOutMsg, as_mut);
    let config = non_null!(config, as_mut);
    if config.resetState != SUNSAFEPOINT_RESET_DONE {
        return SUNSAFEPOINT_STATUS_NOT_RESET;
    }
    let module = match Module::from_reset_state(config.parameters(), Vector3::from(config.eHat180_B)) {
        Ok(module) => module,
        Err(error) => return reset_status(error),
    };
    match guidance::update(&module, &Vector3::from(sun), &Vector3::from(omega_BN_B)) {
        Ok(update) => {
            let g = &update.guidance;
            *out = AttGuidMsgPayload {
                sigma_BR: g.sigma_BR.into(),
                omega_BR_B: g.omega_BR_B.into(),
                omega_RN_B: g.omega_RN_B.into(),
                domega_RN_B: g.domega_RN_B.into(),
            };
            config.store_telemetry(&update);
            SUNSAFEPOINT_STATUS_OK
        }
        Err(error) => update_status(error),
    }
}
