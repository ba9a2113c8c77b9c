//! The memo's algorithm (Basilisk technical memo "Basilisk-sunSafePoint", rev 1.3) in safe
//! Rust over `nalgebra::Vector3`: [`reset`] derives what the memo computes once, [`update`]
//! evaluates eqs. (1)-(7) with the aligned, opposed and no-sun branches of §1.2.2-1.2.3.
//!
//! All vectors are in body-frame (B) components. The input policy (what is refused, and
//! why) lives here too, so the C ABI and the Rust API refuse exactly the same inputs. A sun
//! heading with a NaN or infinite component is no refusal: it is a sun heading that is not
//! available, and the update gives the no-sun guidance of §1.2.2, marked
//! [`SunHeading::NotFinite`] so that callers can tell a failed sensor from a dark one.
//!
//! The equations, each where it is evaluated:
//!
//! | memo | what | here |
//! |---|---|---|
//! | (1) | ê = s × ŝc / \|s × ŝc\| | `eigen_axis`, from the cross product of `angles_to_commanded_axis` |
//! | (2) | Φ = acos(s·ŝc / \|s\|) | `angles_to_commanded_axis` (as 2 atan of a half-angle ratio) |
//! | (3) | σ_B/R = tan(Φ/4) ê | `attitude_error`, `Angles::tan_quarter_phi` |
//! | (4) | ω_R/N = ŝ θ̇ | [`update`] |
//! | (5), (7) | ω_B/R = ω_B/N − ω_R/N | `rate_errors` |
//! | (6) | dω_R/N = 0 | `rate_errors` |
//! | §1.2.2 | no sun heading: σ_B/R = 0, ω_R/N = `omega_RN_B` | [`update`] |
//! | §1.2.3 | Φ < `smallAngle`: σ_B/R = 0; π − Φ < `smallAngle`: ê = ê180 | `attitude_error`, `eigen_axis` |
//! | (8), (9) | ê180 = ŝc × b1 (or × b2) normalised | `eigen_axis_180` at reset, `checked_eHat180` at update |
//!
//! Numerics. The memo writes Φ = acos(s·ŝc/|s|) and σ = tan(Φ/4) ê. Evaluated literally,
//! acos loses half the digits near 0 and π, and |s| over- or underflows for components
//! beyond about 1e±154. Here instead, with the float toolbox of `crate::numerics` (square
//! roots, exact products, the arctangent; what each guarantees is stated and tested there):
//! - A sun heading with |s| in [2^-32, 2^32] is used as given; any other finite one is
//!   first scaled by an exact power of two, its largest component into [1, 2), so nothing
//!   over- or underflows. σ, Φ and ê do not depend on |s|, and the availability test still
//!   compares the true norm.
//! - s × ŝc, the numerator of eq. (1), is computed as u × ŝc with u = s ∓ |s| ŝc, which is
//!   equal but has no cancellation near ±ŝc, where the plain cross product loses its
//!   accuracy (as 1/sin Φ ulps); |s| ŝc is formed exactly. Its norm gives Φ, its direction
//!   ê. Within about 1e-14 rad of ±ŝc, s × ŝc itself is formed from exact products.
//! - Φ and tan(Φ/4) come from half-angle identities of |s|, s·ŝc and |s × ŝc| (see
//!   `angles_to_commanded_axis`), accurate over the whole of [0, π]; the one arctangent
//!   is a short series after a table reduction, not a library call.
//!
//! The instruction counts per update are measured by `benches/run_instruction_counts.sh`
//! and `benches/cross/run.sh` (docs/performance.md, docs/targets.md); some of the shapes
//! below exist for the code the compiler makes of them, and say so.

#![allow(non_snake_case)]

use crate::numerics::{
    all_finite, atan_of_ratio, cross_from_exact_products, cross_with_axis, inverse_binade, largest_magnitude, length,
    norm_of_small, pi_minus, sqrt, unit_vector, NEAR_COLLINEAR_SQUARED,
};
use core::f64::consts::PI;
use nalgebra::Vector3;

/// Smallest accepted norm of the commanded axis `sHatBdyCmd` before normalisation.
pub const MIN_COMMANDED_AXIS_NORM: f64 = 0.1;

/// Below this norm of `ŝc × b1`, eq. (8) is ill-conditioned and eq. (9) is used instead.
const EHAT180_MIN_CROSS_NORM: f64 = 0.1;

/// The parameters a user sets (memo §7.2). All zero except the axis are Basilisk's defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// [-] Commanded body axis ŝc to align with the sun heading; need not be normalised.
    pub sHatBdyCmd: Vector3<f64>,
    /// [-] The sun heading is used only when `|s| > minUnitMag` (strict). Default 0.
    pub minUnitMag: f64,
    /// `[rad]` Angle within which `s` counts as aligned with, or opposed to, ŝc. Default 0.
    pub smallAngle: f64,
    /// [rad/s] Body-frame search rate commanded while no sun heading is available. Default 0.
    pub omega_RN_B: Vector3<f64>,
    /// [rad/s] Spin rate θ̇ about the sun heading while the sun is available. Default 0.
    pub sunAxisSpinRate: f64,
}

/// What [`reset`] derives from valid [`Parameters`]: the module's state between updates.
/// Made by [`reset`] and [`Module::with_tuning`], which check what [`update`] relies on, so
/// [`update`]'s guarantees cannot be bypassed from safe Rust.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Module {
    pub(crate) parameters: Parameters,
    pub(crate) eHat180_B: Vector3<f64>,
}

impl Module {
    /// The parameters, with `sHatBdyCmd` normalised to a unit vector.
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// [-] Unit eigen-axis used when `s ≈ -ŝc` (memo eqs. 8-9).
    pub fn eHat180_B(&self) -> Vector3<f64> {
        self.eHat180_B
    }

    /// This module with the tuning parameters (`minUnitMag`, `smallAngle`, `omega_RN_B`,
    /// `sunAxisSpinRate`) of `tuning`, checked as [`reset`] checks them; the commanded axis
    /// and `eHat180_B` stay those of the reset (`tuning.sHatBdyCmd` is ignored).
    pub fn with_tuning(&self, tuning: &Parameters) -> Result<Module, ResetError> {
        check_tuning(tuning)?;
        let parameters = Parameters { sHatBdyCmd: self.parameters.sHatBdyCmd, ..*tuning };
        Ok(Module { parameters, eHat180_B: self.eHat180_B })
    }

    /// The module state from what a successful [`reset`] returned and the caller stored
    /// (the C config keeps it between calls): `parameters` with the unit `sHatBdyCmd`, and
    /// `eHat180_B`. The tuning parameters may have been edited since (docs/input-policy.md,
    /// "Editing parameters"), so only what is cheap and needed is checked, each where it
    /// is cheapest:
    /// - here, the thresholds `minUnitMag` and `smallAngle`: non-negative and finite, else
    ///   [`ResetError::Parameter`];
    /// - by [`update`], the rates `omega_RN_B` and `sunAxisSpinRate`, through the finiteness
    ///   of the guidance ([`UpdateError::Output`]), and the axes where it uses them:
    ///   `sHatBdyCmd` still a unit vector whenever the sun heading is used, `eHat180_B` still
    ///   a unit vector perpendicular to it where the 180° axis is used
    ///   ([`UpdateError::CommandedAxis`]).
    ///
    /// So no stored state can make an update succeed with a non-finite value or |σ| > 1.
    ///
    /// Not part of the Rust API (hidden, outside the crate's semantic versioning): the C
    /// crate's path from a config to the core, which Rust callers do not need.
    #[doc(hidden)]
    #[inline(always)]
    pub fn from_reset_state(parameters: Parameters, eHat180_B: Vector3<f64>) -> Result<Module, ResetError> {
        if both_non_negative_and_finite(parameters.minUnitMag, parameters.smallAngle) {
            Ok(Module { parameters, eHat180_B })
        } else {
            Err(ResetError::Parameter)
        }
    }
}

/// Why a reset refused its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResetError {
    /// `sHatBdyCmd` has a non-finite component or a norm below [`MIN_COMMANDED_AXIS_NORM`].
    CommandedAxis,
    /// `minUnitMag` or `smallAngle` is negative or non-finite, or `omega_RN_B` or
    /// `sunAxisSpinRate` is non-finite.
    Parameter,
}

/// Why an update refused its inputs. The module's state and output are left untouched.
/// (A sun heading with a NaN or infinite component is not refused: since release 1.2.0 the
/// update gives the no-sun guidance, with [`SunHeading::NotFinite`].)
///
/// A word wide: `Result<Update, UpdateError>` keeps the error in the bytes of σ's first
/// component, and one byte there makes 32-bit processors move that double byte by byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum UpdateError {
    /// The body rate has a NaN or infinite component.
    BodyRate,
    /// The guidance would not be finite (for example, a rate error that overflows).
    Output,
    /// The commanded axis, or `eHat180_B` where the update needs it, is no longer the unit
    /// vector reset left (only a C config edited in place since its reset can do this).
    CommandedAxis,
}

/// The attitude guidance of one update (the fields of `AttGuidMsgPayload`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guidance {
    /// [-] Attitude tracking error σ_B/R (MRPs, |σ| ≤ 1).
    pub sigma_BR: Vector3<f64>,
    /// [rad/s] Rate tracking error ω_B/R.
    pub omega_BR_B: Vector3<f64>,
    /// [rad/s] Reference rate ω_R/N.
    pub omega_RN_B: Vector3<f64>,
    /// [rad/s²] Reference acceleration dω_R/N, zero by eq. (6).
    pub domega_RN_B: Vector3<f64>,
}

/// What an update made of the sun heading: which branch of the memo its guidance is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SunHeading {
    /// The heading was used: its norm exceeds `minUnitMag` (§1.2.1, §1.2.3).
    Used,
    /// No sun heading was available: its norm is at most `minUnitMag`, so the guidance is
    /// the no-sun search of §1.2.2 (σ_B/R = 0, ω_R/N = `omega_RN_B`).
    BelowMinUnitMag,
    /// The heading had a NaN or infinite component (a failed sensor or estimator): the
    /// guidance is the same no-sun search of §1.2.2. The C ABI reports it with
    /// `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR`, the output message written.
    NotFinite,
}

impl SunHeading {
    /// The heading was used (not the no-sun guidance).
    pub fn is_used(self) -> bool {
        self == SunHeading::Used
    }
}

/// One update's guidance and telemetry. Telemetry that a branch does not define is `None`,
/// and the caller keeps its previous value (as Basilisk does).
///
/// The telemetry is held as plain values with what defines them, and read as options
/// ([`Update::sunAngleErr`], [`Update::sunMnvrVec`]): an `Option<f64>` carried through the
/// branches is moved byte by byte on 32-bit processors, a plain double is not.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Update {
    /// The guidance message.
    pub guidance: Guidance,
    /// Which branch the guidance is: the sun heading used, or the no-sun guidance because
    /// the heading was too short or not finite.
    pub sun: SunHeading,
    /// Φ where the heading was used, else 0.
    angle: f64,
    /// ê where a rotation is commanded (`rotation`), else zero.
    axis: Vector3<f64>,
    rotation: bool,
}

impl Update {
    /// `[rad]` Φ, the angle between `s` and ŝc; `None` when no sun heading is available.
    pub fn sunAngleErr(&self) -> Option<f64> {
        if self.sun.is_used() {
            Some(self.angle)
        } else {
            None
        }
    }

    /// [-] The unit eigen-axis ê of σ; `None` when no rotation is commanded (no sun heading,
    /// or `s` within `smallAngle` of ŝc). Zero where `s` is exactly ŝc.
    pub fn sunMnvrVec(&self) -> Option<Vector3<f64>> {
        if self.rotation {
            Some(self.axis)
        } else {
            None
        }
    }
}

/// Validates the parameters and derives the module state (memo §1.2.3, eqs. 8-9).
pub fn reset(parameters: &Parameters) -> Result<Module, ResetError> {
    let axis = parameters.sHatBdyCmd;
    if !all_finite(&[&axis]) {
        return Err(ResetError::CommandedAxis);
    }
    // Scaled by a power of two first, so that |axis| neither overflows nor underflows; the
    // limit is scaled alike and the result is the same as unscaled wherever that is finite.
    let scale = inverse_binade(largest_magnitude(&axis));
    let scaled = axis * scale;
    let norm = length(&scaled);
    if norm < MIN_COMMANDED_AXIS_NORM * scale {
        return Err(ResetError::CommandedAxis);
    }
    check_tuning(parameters)?;
    let sHatBdyCmd = scaled / norm;
    Ok(Module { parameters: Parameters { sHatBdyCmd, ..*parameters }, eHat180_B: eigen_axis_180(&sHatBdyCmd) })
}

/// Thresholds non-negative and finite, rates finite.
fn check_tuning(p: &Parameters) -> Result<(), ResetError> {
    let rates = [&p.omega_RN_B, &Vector3::repeat(p.sunAxisSpinRate)];
    if both_non_negative_and_finite(p.minUnitMag, p.smallAngle) && all_finite(&rates) {
        Ok(())
    } else {
        Err(ResetError::Parameter)
    }
}

/// Both `a` and `b` non-negative and finite (±0 included): the rule for the thresholds
/// `minUnitMag` and `smallAngle`. Decided in the usual case from the high words alone: a
/// double's high word is below that of +∞ exactly when the double is +0 or positive and
/// finite, and the OR of two words is at least either. Only −0 and pairs of large values
/// whose words OR to +∞'s or above take the comparison, which is the rule itself.
#[inline(always)]
fn both_non_negative_and_finite(a: f64, b: f64) -> bool {
    let high_word = |x: f64| (x.to_bits() >> 32) as u32;
    if (high_word(a) | high_word(b)) < high_word(f64::INFINITY) {
        return true;
    }
    non_negative_and_finite(a) && non_negative_and_finite(b)
}

#[inline(always)]
fn non_negative_and_finite(x: f64) -> bool {
    (0.0..=f64::MAX).contains(&x)
}

/// Memo eqs. (8)-(9): ê180 = ŝc × b1 normalised, or ŝc × b2 where ŝc is close to b1.
fn eigen_axis_180(sHatBdyCmd: &Vector3<f64>) -> Vector3<f64> {
    let with_b1 = sHatBdyCmd.cross(&Vector3::x());
    let e = if length(&with_b1) < EHAT180_MIN_CROSS_NORM { sHatBdyCmd.cross(&Vector3::y()) } else { with_b1 };
    e / length(&e)
}

/// One guidance update (memo §1.2): `sun` is the sun heading `s`, `omega_BN_B` the body rate.
#[inline(always)]
pub fn update(module: &Module, sun: &Vector3<f64>, omega_BN_B: &Vector3<f64>) -> Result<Update, UpdateError> {
    let p = &module.parameters;
    // A heading of ordinary size is used as given. |s|² in that range also proves every
    // component finite (a NaN or infinite one makes it NaN or infinite), so the usual case
    // needs no separate check; any other heading is checked and scaled (`scale_of_sun`). A
    // heading that is not finite is no heading at all (`None`).
    let sun_n2 = sun.norm_squared();
    let heading = if (UNSCALED_MIN_NORM_SQUARED..=UNSCALED_MAX_NORM_SQUARED).contains(&sun_n2) {
        Some((*sun, sun_n2, p.minUnitMag))
    } else {
        scale_of_sun(sun).map(|scale| {
            let s = sun * scale;
            (s, s.norm_squared(), p.minUnitMag * scale)
        })
    };

    // §1.2.2: the heading is used only if it is finite and its norm exceeds minUnitMag
    // (strictly); otherwise the no-sun guidance, whichever the reason.
    let result = match heading.map(|(s, n2, min_norm)| (s, n2, sqrt(n2), min_norm)) {
        Some((s, n2, n, min_norm)) if n > min_norm => {
            // A refusal of the axes comes after one of the body rate, as for any input.
            let attitude = attitude_error(module, &s, n, n2).map_err(|error| {
                if all_finite(&[omega_BN_B]) {
                    error
                } else {
                    UpdateError::BodyRate
                }
            })?;
            // Eq. (4): ω_R/N = ŝ θ̇, about the unit sun heading ŝ = s/|s| (its components, each
            // a correctly rounded quotient, are at most 1, so ω_R/N is finite for any finite θ̇);
            // zero, without a division, in the default case of no spin.
            let omega_RN_B = if p.sunAxisSpinRate == 0.0 { Vector3::zeros() } else { (s / n) * p.sunAxisSpinRate };
            Update {
                guidance: rate_errors(attitude.sigma_BR, omega_BN_B, omega_RN_B),
                sun: SunHeading::Used,
                angle: attitude.phi,
                axis: attitude.sunMnvrVec,
                rotation: attitude.rotation,
            }
        }
        heading => Update {
            guidance: rate_errors(Vector3::zeros(), omega_BN_B, p.omega_RN_B),
            sun: if heading.is_some() { SunHeading::BelowMinUnitMag } else { SunHeading::NotFinite },
            angle: 0.0,
            axis: Vector3::zeros(),
            rotation: false,
        },
    };
    // σ, Φ and ê are finite by construction (a checked unit axis times tan(Φ/4) ≤ 1). A
    // non-finite component of ω_B/N or ω_R/N makes that of ω_B/R = ω_B/N − ω_R/N non-finite
    // too, as does an overflow, so checking ω_B/R alone covers the body rate, a non-finite
    // rate edited into a C config since its reset, and the output.
    if all_finite(&[&result.guidance.omega_BR_B]) {
        Ok(result)
    } else {
        Err(if all_finite(&[omega_BN_B]) { UpdateError::Output } else { UpdateError::BodyRate })
    }
}

/// |s|² range in which a sun heading is used unscaled, |s| in [2^-32, 2^32]: every product
/// the update forms then stays far inside the normal range (the one exception, a cross
/// product too short to square, is rescaled where it is used).
const UNSCALED_MIN_NORM_SQUARED: f64 = 5.421010862427522e-20; // 2^-64
const UNSCALED_MAX_NORM_SQUARED: f64 = 1.8446744073709552e19; // 2^64

/// For a sun heading of any other size, the power of two to scale it by, or `None` if it is
/// not finite. Scaling changes no digit of σ, Φ or ê, and the minUnitMag limit is scaled
/// alike, so the §1.2.2 test still compares the true |s|: the product is exact, or overflows
/// to infinity, or falls below the normal range only where n ≥ 1 exceeds it anyway.
#[inline(always)]
fn scale_of_sun(sun: &Vector3<f64>) -> Option<f64> {
    if all_finite(&[sun]) {
        Some(inverse_binade(largest_magnitude(sun)))
    } else {
        None
    }
}

/// Eqs. (5)-(7): ω_B/R = ω_B/N − ω_R/N, and dω_R/N = 0 (eq. 6).
#[inline(always)]
fn rate_errors(sigma_BR: Vector3<f64>, omega_BN_B: &Vector3<f64>, omega_RN_B: Vector3<f64>) -> Guidance {
    Guidance { sigma_BR, omega_BR_B: omega_BN_B - omega_RN_B, omega_RN_B, domega_RN_B: Vector3::zeros() }
}

/// What eqs. (1)-(3) give (the names of the telemetry in brackets).
struct AttitudeError {
    /// σ_B/R.
    sigma_BR: Vector3<f64>,
    /// Φ (`sunAngleErr`).
    phi: f64,
    /// The eigen-axis ê (`sunMnvrVec`) where a rotation is commanded, zero where s is
    /// exactly ŝc (no axis exists); also zero where s is within `smallAngle` of ŝc, and then
    /// `rotation` is false (§1.2.3: no correction is commanded, and the telemetry keeps its
    /// previous axis).
    sunMnvrVec: Vector3<f64>,
    /// Whether a rotation is commanded (`sunMnvrVec` defined).
    rotation: bool,
}

/// Eqs. (1)-(3) with the collinear cases of §1.2.3, for a sun heading `s` of norm `n`,
/// `n2` = n² (in a range where its square is safe). Returns σ_B/R, the eigen-axis ê where
/// one is commanded, and Φ.
#[inline(always)]
fn attitude_error(module: &Module, s: &Vector3<f64>, n: f64, n2: f64) -> Result<AttitudeError, UpdateError> {
    let angles = angles_to_commanded_axis(s, &module.parameters.sHatBdyCmd, n, n2)?;
    let phi = angles.phi;
    if phi < module.parameters.smallAngle {
        // §1.2.3, s ≈ ŝc: pointing is good enough, no correction.
        return Ok(AttitudeError { sigma_BR: Vector3::zeros(), phi, sunMnvrVec: Vector3::zeros(), rotation: false });
    }
    let eHat = eigen_axis(module, &angles)?;
    // Eq. (3). For d ≥ 0, Φ ≤ π/2 and |σ| ≤ tan(π/8): only the d < 0 side can round past 1.
    let sigma = eHat * angles.tan_quarter_phi(n);
    let sigma_BR = if angles.d < 0.0 { onto_principal_set(sigma) } else { sigma };
    Ok(AttitudeError { sigma_BR, phi, sunMnvrVec: eHat, rotation: true })
}

/// The angle between s and ŝc, as the half-angle identities need it (see
/// [`angles_to_commanded_axis`]).
struct Angles {
    /// d = s·ŝc = n cos Φ.
    d: f64,
    /// w = |s × ŝc| = n sin Φ.
    w: f64,
    /// Q = n + |d|.
    q: f64,
    /// Φ ∈ [0, π] (eq. 2).
    phi: f64,
    /// s × ŝc, from [`cross_with_axis`].
    cross: Vector3<f64>,
}

impl Angles {
    /// tan(Φ/4) = w/(Q + √(2nQ)) for d ≥ 0, Q/(w + √(2nQ)) for d < 0; at most 1 on [0, π],
    /// the clamp only removes rounding.
    #[inline(always)]
    fn tan_quarter_phi(&self, n: f64) -> f64 {
        let (numerator, rest_of_denominator) = if self.d >= 0.0 { (self.w, self.q) } else { (self.q, self.w) };
        (numerator / (rest_of_denominator + sqrt(2.0 * n * self.q))).min(1.0)
    }
}

/// Φ and the terms of the half-angle identities, for a sun heading `s` of norm `n` (`n2` =
/// n²), after checking that ŝc is still the unit vector reset left (else
/// [`UpdateError::CommandedAxis`]).
///
/// With d = s·ŝc = n cos Φ, w = |s × ŝc| = n sin Φ and Q = n + |d| (never a cancellation),
/// the half-angle identities give, on either side of Φ = π/2:
/// tan(Φ/2) = w/Q and tan(Φ/4) = w/(Q + √(2nQ)) for d ≥ 0;
/// cot(Φ/2) = w/Q and tan(Φ/4) = Q/(w + √(2nQ)) for d < 0.
/// w is the norm of the accurate cross product that also gives the axis ([`cross_with_axis`]).
#[inline(always)]
fn angles_to_commanded_axis(s: &Vector3<f64>, c: &Vector3<f64>, n: f64, n2: f64) -> Result<Angles, UpdateError> {
    let d = s.dot(c);
    let lambda = if d >= 0.0 { n } else { -n };
    let cross = cross_with_axis(s, c, lambda);
    let w2 = cross.norm_squared();
    // |s × ŝc|² + (s·ŝc)² = |s|² |ŝc|²: a check, from values at hand, that ŝc is still the
    // unit vector reset left (a NaN, from an axis edited to one, fails the comparison).
    let axis_is_unit = (w2 + d * d - n2).abs() <= UNIT_AXIS_IDENTITY_TOLERANCE * n2;
    if !axis_is_unit {
        return Err(UpdateError::CommandedAxis);
    }
    // Within about 1e-14 rad of ±ŝc even u × ŝc is not accurate enough (nor exactly zero
    // where s is exactly along ŝc): there s × ŝc from exact products.
    let (cross, w) = if w2 < NEAR_COLLINEAR_SQUARED * n2 {
        let exact = cross_from_exact_products(s, c);
        (exact, norm_of_small(&exact))
    } else {
        (cross, sqrt(w2))
    };
    // Eq. (2): β = 2 atan(w/Q) ∈ [0, π/2] is the angle from s to the nearer of ±ŝc.
    let q = n + d.abs();
    let beta = 2.0 * atan_of_ratio(w, q);
    let phi = if d >= 0.0 { beta } else { pi_minus(beta) };
    Ok(Angles { d, w, q, phi, cross })
}

/// Relative tolerance of the identity |s × ŝc|² + (s·ŝc)² = |s|² for a unit ŝc: it covers
/// the rounding of all three squares.
const UNIT_AXIS_IDENTITY_TOLERANCE: f64 = 32.0 * f64::EPSILON;

/// The eigen-axis ê of eq. (1) for s outside `smallAngle` of ŝc: the fixed axis of eqs.
/// (8)-(9) within `smallAngle` of −ŝc or exactly opposite, zero where s is exactly along ŝc
/// (Φ = 0, no axis, so σ = 0), else s × ŝc normalised.
#[inline(always)]
fn eigen_axis(module: &Module, angles: &Angles) -> Result<Vector3<f64>, UpdateError> {
    if PI - angles.phi < module.parameters.smallAngle {
        // §1.2.3, s ≈ −ŝc: ê is the fixed axis of eqs. (8)-(9).
        checked_eHat180(module)
    } else if angles.w != 0.0 {
        Ok(unit_vector(&angles.cross, angles.w))
    } else if angles.d >= 0.0 {
        Ok(Vector3::zeros())
    } else {
        // Exactly opposite: no axis from eq. (1); eqs. (8)-(9) give it, whatever smallAngle is.
        checked_eHat180(module)
    }
}

/// How far |eHat180_B|² may be from 1, and eHat180_B·ŝc from 0: a few roundings of the
/// normalisation in eqs. (8)-(9) and of the check itself.
const EHAT180_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// `eHat180_B`, if it is still the unit vector perpendicular to ŝc that eqs. (8)-(9) gave.
#[inline(always)]
fn checked_eHat180(module: &Module) -> Result<Vector3<f64>, UpdateError> {
    let e = module.eHat180_B;
    let tolerance = EHAT180_TOLERANCE;
    if (e.norm_squared() - 1.0).abs() <= tolerance && e.dot(&module.parameters.sHatBdyCmd).abs() <= tolerance {
        Ok(e)
    } else {
        Err(UpdateError::CommandedAxis)
    }
}

/// Keeps σ on the |σ| ≤ 1 set. For Φ ∈ [0, π], |σ| = tan(Φ/4) ≤ 1 already; only rounding in
/// |ê| can put it a few ulps above 1, at Φ ≈ π. There the shadow set −σ/|σ|² describes the
/// same 180° rotation but would flip the sign on rounding noise, so σ is scaled back instead.
#[inline(always)]
fn onto_principal_set(sigma: Vector3<f64>) -> Vector3<f64> {
    let s2 = sigma.norm_squared();
    if s2 > 1.0 {
        // The (1 + 2⁻⁵¹) factor outweighs the rounding of the norm, the product and the
        // quotient, so the result's norm is at most 1.
        sigma / (sqrt(s2) * (1.0 + 2.0 * f64::EPSILON))
    } else {
        sigma
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::tests::draw;

    fn module(sHatBdyCmd: Vector3<f64>, smallAngle: f64) -> Module {
        reset(&Parameters { smallAngle, ..Parameters::new(sHatBdyCmd) }).expect("valid parameters")
    }

    /// With smallAngle = 0 a sun heading exactly along ŝc is not in the aligned branch, yet
    /// eq. (1) has no axis: σ = 0, Φ = 0 and the telemetry axis is zero.
    /// Verifies: SSP-BR-2, SSP-TLM-2
    #[test]
    fn exact_alignment_without_small_angle_commands_no_rotation() {
        let u = update(&module(Vector3::z(), 0.0), &Vector3::new(0.0, 0.0, 2.5), &Vector3::new(0.1, 0.0, 0.0))
            .expect("accepted");
        assert_eq!(u.guidance.sigma_BR, Vector3::zeros());
        assert_eq!(u.sunAngleErr(), Some(0.0));
        assert_eq!(u.sunMnvrVec(), Some(Vector3::zeros()));
        assert_eq!(u.guidance.omega_BR_B, Vector3::new(0.1, 0.0, 0.0));
    }

    /// A sun heading exactly along any ŝc, not only a body axis (where |s| ŝc rounds, so u
    /// is not zero), and exactly parallel to it at other lengths: σ = 0, Φ = 0, a zero axis.
    /// Verifies: SSP-BR-2, SSP-TLM-2
    #[test]
    fn exact_alignment_with_any_axis_has_a_zero_axis() {
        let mut state = 0x6A09_E667_F3BC_C908u64;
        // An axis for which |s| ŝc rounds (the last bit of |s| is off), then random ones.
        let first = Vector3::new(-0.2770690485193966, -0.42010754450699406, 0.09314206261974156);
        let random =
            (0..100_000).map(|_| Vector3::new(draw(&mut state) - 0.5, draw(&mut state) - 0.5, draw(&mut state) - 0.5));
        for raw in core::iter::once(first).chain(random) {
            let Ok(module) = reset(&Parameters::new(raw)) else { continue };
            let c = module.parameters.sHatBdyCmd;
            for s in [c, c * 4.0, c * 0.125] {
                let u = update(&module, &s, &Vector3::zeros()).expect("accepted");
                assert_eq!(
                    (u.sunMnvrVec(), u.sunAngleErr()),
                    (Some(Vector3::zeros()), Some(0.0)),
                    "ŝc = {c:?}, s = {s:?}"
                );
                assert_eq!(u.guidance.sigma_BR, Vector3::zeros());
            }
        }
    }

    /// With smallAngle = 0 a sun heading exactly opposite ŝc = b3 leaves eq. (1) no axis:
    /// σ = tan(π/4) eHat180_B = ŝc × b1 = b2 (eq. 8). An eHat180_B edited since the reset (no
    /// longer unit, or no longer perpendicular to ŝc) is refused, not used.
    /// Verifies: SSP-EQ-8, SSP-BR-3, SSP-POL-2
    #[test]
    fn exact_opposition_without_small_angle_uses_the_checked_eHat180() {
        let good = module(Vector3::z(), 0.0);
        let u = update(&good, &Vector3::new(0.0, 0.0, -3.0), &Vector3::zeros()).expect("accepted");
        assert_eq!(u.guidance.sigma_BR, Vector3::y());
        assert_eq!(u.sunMnvrVec(), Some(Vector3::y()));
        assert_eq!(u.sunAngleErr(), Some(PI));
        for edited in [Vector3::new(0.0, 2.0, 0.0), Vector3::z(), Vector3::new(0.0, f64::NAN, 0.0)] {
            let module = Module { parameters: good.parameters, eHat180_B: edited };
            assert_eq!(
                update(&module, &Vector3::new(0.0, 0.0, -3.0), &Vector3::zeros()),
                Err(UpdateError::CommandedAxis)
            );
        }
    }

    /// A commanded axis edited since the reset to NaN components of any bit pattern (one
    /// with every bit set included, whose bits overflow the split's rounding add) is refused
    /// with `CommandedAxis`, in debug builds too.
    /// Verifies: SSP-POL-2
    #[test]
    fn axis_edited_to_any_nan_is_refused() {
        let good = module(Vector3::z(), 0.0);
        for bits in [u64::MAX, 0xFFF8_0000_0000_0000, 0x7FF8_0000_0000_0001, 0x7FFF_FFFF_FFFF_FFFF] {
            let nan = f64::from_bits(bits);
            for component in 0..3 {
                let mut parameters = good.parameters;
                parameters.sHatBdyCmd[component] = nan;
                let module = Module { parameters, eHat180_B: good.eHat180_B };
                for sun in [Vector3::x(), Vector3::z(), -Vector3::z()] {
                    assert_eq!(update(&module, &sun, &Vector3::zeros()), Err(UpdateError::CommandedAxis), "{bits:x}");
                }
            }
        }
    }

    /// A σ that rounding put above |σ| = 1 is scaled back onto the principal set, keeping its
    /// direction, rather than switched to its shadow set; one within it is returned as is.
    /// Verifies: SSP-POL-3
    #[test]
    fn rounding_above_the_unit_sphere_is_scaled_back() {
        let directions = [Vector3::x(), Vector3::new(0.6, -0.8, 0.0), Vector3::new(1.0, 2.0, -2.0) / 3.0];
        for direction in directions {
            for ulps in 1..=64 {
                let sigma = direction * (1.0 + ulps as f64 * f64::EPSILON);
                assert!(sigma.norm_squared() > 1.0);
                let scaled = onto_principal_set(sigma);
                assert!(scaled.norm() <= 1.0, "{scaled:?}");
                assert!((scaled - direction).amax() <= 4.0 * f64::EPSILON, "{scaled:?} from {sigma:?}");
            }
            let inside = direction * 0.75;
            assert_eq!(onto_principal_set(inside), inside);
        }
    }

    /// The high-word test of the two thresholds decides exactly as the plain comparison of
    /// each, on every pair of edge values: ±0, subnormals, powers of two up to the largest
    /// (pairs whose high words OR to +∞'s), ±∞ and NaNs of both signs.
    /// Verifies: SSP-POL-6
    #[test]
    fn thresholds_high_word_test_is_the_comparison() {
        let mut values = vec![0.0, -0.0, f64::MIN_POSITIVE, 5e-324, f64::MAX, f64::INFINITY, f64::NAN, 1.0, 0.1];
        values.extend((-1074..=1023).step_by(7).map(|e| 2f64.powi(e)));
        values.extend([1.5e308, 8.98846567431158e307, 1.7976931348623155e308]);
        let with_signs: Vec<f64> = values.iter().flat_map(|&x| [x, -x]).collect();
        for &a in &with_signs {
            for &b in &with_signs {
                let rule = |x: f64| x.is_finite() && x >= 0.0;
                assert_eq!(both_non_negative_and_finite(a, b), rule(a) && rule(b), "{a:e}, {b:e}");
            }
        }
    }
}
