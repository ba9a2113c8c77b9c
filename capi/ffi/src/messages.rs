//! Basilisk's message payloads, laid out exactly as Basilisk's C headers declare them
//! (field names, order and types), so C callers can pass Basilisk's own structs.
//!
//! Each payload carries `#[cfg(not(basilisk_header = "<guard>"))]`, naming the include
//! guard of Basilisk's header for the same typedef. Rust builds never set `basilisk_header`,
//! so the cfg always holds here; cbindgen turns it into `#if !defined(<guard>)` in
//! `sunsafepoint.h`, which declares the payload only when Basilisk's header has not, and
//! the header's trailer then defines the guards, so Basilisk's headers and ours can be
//! included in one translation unit in either order.

#![allow(non_snake_case)]

/// Navigation attitude message (Basilisk `NavAttMsgPayload`).
///
/// The module reads `vehSunPntBdy` from the sun direction message and, through
/// `SunSafePoint_updateNav`, `omega_BN_B` from the rate message.
#[cfg(not(basilisk_header = "NAV_ATT_MESSAGE_H"))]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct NavAttMsgPayload {
    /// `[s]` Time tag of the measurements.
    pub timeTag: f64,
    /// [-] Attitude of the body B relative to inertial N (MRPs).
    pub sigma_BN: [f64; 3],
    /// [rad/s] Angular velocity of B relative to N, in body-frame (B) components.
    pub omega_BN_B: [f64; 3],
    /// [-] Sun heading vector in body-frame (B) components; need not be normalised.
    pub vehSunPntBdy: [f64; 3],
}

/// IMU sensor message in body axes (Basilisk `IMUSensorBodyMsgPayload`).
///
/// `SunSafePoint_update` reads the body rate from `AngVelBody`, as the memo wires it.
#[cfg(not(basilisk_header = "_IMU_SENSOR_BODY_MESSAGE_H"))]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct IMUSensorBodyMsgPayload {
    /// [m/s] Accumulated delta-V in body-frame (B) components.
    pub DVFrameBody: [f64; 3],
    /// [m/s^2] Apparent acceleration in body-frame (B) components.
    pub AccelBody: [f64; 3],
    /// `[rad]` Accumulated delta-angles in body-frame (B) components.
    pub DRFrameBody: [f64; 3],
    /// [rad/s] Angular velocity of the body relative to inertial, in body-frame (B) components.
    pub AngVelBody: [f64; 3],
}

/// Attitude guidance message (Basilisk `AttGuidMsgPayload`): the module's output.
#[cfg(not(basilisk_header = "ATT_GUID_MESSAGE_H"))]
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AttGuidMsgPayload {
    /// [-] Attitude tracking error of B relative to the reference R (MRPs, |sigma_BR| <= 1).
    pub sigma_BR: [f64; 3],
    /// [rad/s] Rate tracking error of B relative to R, in body-frame (B) components.
    pub omega_BR_B: [f64; 3],
    /// [rad/s] Reference rate of R relative to N, in body-frame (B) components.
    pub omega_RN_B: [f64; 3],
    /// [rad/s^2] Reference acceleration of R relative to N, in body-frame (B) components (always zero).
    pub domega_RN_B: [f64; 3],
}
