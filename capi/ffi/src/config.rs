//! `SunSafePointConfig`: the C-visible module configuration and state (the update reads
//! its parameters field by field, in ffi.rs), and the guidance message from the core's.

#![allow(non_snake_case)]

use crate::messages::AttGuidMsgPayload;
use sunsafepoint_core::guidance::Guidance;
use sunsafepoint_core::Vector3;

/// Value of `SunSafePointConfig::resetState` after a successful `SunSafePoint_reset`.
/// Any other value (zero after `= {0}`, or what a failed reset leaves) means "not reset".
pub const SUNSAFEPOINT_RESET_DONE: u32 = 0x5353_5052;

/// Module configuration and state, one per module instance (Basilisk `sunSafePointConfig`).
///
/// A zero-initialised struct (`SunSafePointConfig c = {0};`) holds Basilisk's defaults: set
/// `sHatBdyCmd` (and any other parameter), then call `SunSafePoint_reset`. All vectors are in
/// body-frame (B) components.
///
/// When a parameter takes effect (the one rule, also in docs/input-policy.md):
/// - `sHatBdyCmd` takes effect only at a reset, which checks it, normalises it in place and
///   derives `eHat180_B` from it. Updates use the unit axis and `eHat180_B` that the reset
///   stored: do not write either between resets. An update refuses with
///   `SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS` an axis that is no longer a unit vector
///   (checked whenever the sun heading is used) and an `eHat180_B` that is no longer a unit
///   vector perpendicular to it (checked where the 180-degree axis is used).
/// - The tuning parameters `minUnitMag`, `smallAngle`, `omega_RN_B` and `sunAxisSpinRate`
///   may be written between updates, without a reset, and take effect at the next update,
///   which checks them: a negative or non-finite threshold is refused with
///   `SUNSAFEPOINT_STATUS_INVALID_PARAMETER`, and a non-finite rate, where the update uses
///   it, with `SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT`; nothing is written on either refusal,
///   and a valid value works again at the next update.
/// - A reset checks all five parameters.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SunSafePointConfig {
    /// [-] REQUIRED. Commanded body axis to point at the sun. Any norm >= 0.1; reset
    /// normalises it in place. Takes effect only at a reset.
    pub sHatBdyCmd: [f64; 3],
    /// [-] The sun heading is used only when its norm is strictly greater. Default 0.
    pub minUnitMag: f64,
    /// `[rad]` Angle within which the sun heading counts as aligned with, or opposed to,
    /// `sHatBdyCmd`. Default 0.
    pub smallAngle: f64,
    /// [rad/s] Body-frame search rate commanded while no sun heading is available. Default 0.
    pub omega_RN_B: [f64; 3],
    /// [rad/s] Spin rate about the sun heading while it is available. Default 0 (come to rest).
    pub sunAxisSpinRate: f64,
    /// [-] State: unit eigen-axis for the sun opposite `sHatBdyCmd`, set by reset.
    pub eHat180_B: [f64; 3],
    /// `[rad]` Telemetry: angle between the sun heading and `sHatBdyCmd` at the last update
    /// that had a sun heading.
    pub sunAngleErr: f64,
    /// [-] Telemetry: unit eigen-axis of the last commanded attitude correction. Zero after a
    /// sun heading exactly along `sHatBdyCmd` with `smallAngle` = 0, where no axis is
    /// defined; with `smallAngle` > 0 such a heading is aligned and the previous axis is kept.
    pub sunMnvrVec: [f64; 3],
    /// State owned by the module: `SUNSAFEPOINT_RESET_DONE` after a successful reset.
    pub resetState: u32,
}

impl From<&Guidance> for AttGuidMsgPayload {
    fn from(g: &Guidance) -> Self {
        AttGuidMsgPayload {
            sigma_BR: to_array(&g.sigma_BR),
            omega_BR_B: to_array(&g.omega_BR_B),
            omega_RN_B: to_array(&g.omega_RN_B),
            domega_RN_B: to_array(&g.domega_RN_B),
        }
    }
}

/// A C vector from a core vector, component by component (a conversion through nalgebra's
/// storage would copy it through memory on the update path).
pub(crate) fn to_array(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}
