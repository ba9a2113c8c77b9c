//! The memo's algorithm (Basilisk technical memo "Basilisk-sunSafePoint", rev 1.3) in safe
//! Rust over `nalgebra::Vector3`: [`reset`] derives what the memo computes once, [`update`]
//! evaluates eqs. (1)-(7) with the aligned, opposed and no-sun branches of §1.2.2-1.2.3.
//!
//! All vectors are in body-frame (B) components. The input policy (what is refused, and
//! why) lives here too, so the C ABI and the Rust API refuse exactly the same inputs.
//!
//! Numerics. The memo writes Φ = acos(s·ŝc/|s|) and σ = tan(Φ/4) ê. Evaluated literally,
//! acos loses half the digits near 0 and π, and |s| over- or underflows for components
//! beyond about 1e±154. Here instead:
//! - `s` is first scaled by an exact power of two so its largest component lies in [1, 2);
//!   σ, Φ and ê do not depend on |s|, and the availability test uses the true norm.
//! - `s × ŝc` uses a fused multiply-add difference of products, accurate to a few ulps of
//!   each component even when the vectors are nearly parallel, where the axis near π needs it.
//! - Φ = atan2(|s × ŝc|, s·ŝc), accurate over the whole of [0, π].
//! - tan(Φ/4) comes from half-angle identities without trigonometry (see [`tan_quarter_angle`]).

#![allow(non_snake_case)]

use core::f64::consts::PI;
use nalgebra::Vector3;

/// Smallest accepted norm of the commanded axis `sHatBdyCmd` before normalisation.
pub const MIN_COMMANDED_AXIS_NORM: f64 = 0.1;

/// Below this norm of `ŝc × b1`, eq. (8) is ill-conditioned and eq. (9) is used instead.
const EHAT180_MIN_CROSS_NORM: f64 = 0.1;

/// How far `|sHatBdyCmd|²` may sit from 1 after reset's normalisation (a few ulps).
const UNIT_NORM_SQUARED_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// The parameters a user sets (memo §7.2). All zero except the axis are Basilisk's defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// [-] Commanded body axis ŝc to align with the sun heading; need not be normalised.
    pub sHatBdyCmd: Vector3<f64>,
    /// [-] The sun heading is used only when `|s| > minUnitMag` (strict). Default 0.
    pub minUnitMag: f64,
    /// [rad] Angle within which `s` counts as aligned with, or opposed to, ŝc. Default 0.
    pub smallAngle: f64,
    /// [rad/s] Body-frame search rate commanded while no sun heading is available. Default 0.
    pub omega_RN_B: Vector3<f64>,
    /// [rad/s] Spin rate θ̇ about the sun heading while the sun is available. Default 0.
    pub sunAxisSpinRate: f64,
}

/// What [`reset`] derives from valid [`Parameters`]: the module's state between updates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Module {
    /// The parameters, with `sHatBdyCmd` normalised to a unit vector.
    pub parameters: Parameters,
    /// [-] Unit eigen-axis used when `s ≈ -ŝc` (memo eqs. 8-9).
    pub eHat180_B: Vector3<f64>,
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
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UpdateError {
    /// The sun heading vector has a NaN or infinite component.
    SunVector,
    /// The body rate has a NaN or infinite component.
    BodyRate,
    /// The guidance would not be finite (for example, a rate error that overflows).
    Output,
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

/// One update's guidance and telemetry. Telemetry that a branch does not define is `None`,
/// and the caller keeps its previous value (as Basilisk does).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Update {
    /// The guidance message.
    pub guidance: Guidance,
    /// [rad] Φ, the angle between `s` and ŝc; `None` when no sun heading is available.
    pub sunAngleErr: Option<f64>,
    /// [-] The unit eigen-axis ê of σ; `None` when no rotation is commanded
    /// (no sun heading, or `s` within `smallAngle` of ŝc). Zero where `s` is exactly ŝc.
    pub sunMnvrVec: Option<Vector3<f64>>,
}

/// Validates the parameters and derives the module state (memo §1.2.3, eqs. 8-9).
pub fn reset(parameters: &Parameters) -> Result<Module, ResetError> {
    let axis = parameters.sHatBdyCmd;
    if !all_finite(&axis) || axis.norm() < MIN_COMMANDED_AXIS_NORM {
        return Err(ResetError::CommandedAxis);
    }
    check_tuning(parameters)?;
    let sHatBdyCmd = axis / axis.norm();
    Ok(Module {
        parameters: Parameters { sHatBdyCmd, ..*parameters },
        eHat180_B: eigen_axis_180(&sHatBdyCmd),
    })
}

impl Module {
    /// Rebuilds a module from state that a successful [`reset`] produced and that may since
    /// have been edited in place (as C callers can): the tuning is checked again, and the
    /// commanded axis must still be the unit vector reset left, with a finite `eHat180_B`.
    pub fn from_reset_state(parameters: Parameters, eHat180_B: Vector3<f64>) -> Result<Self, ResetError> {
        let axis = parameters.sHatBdyCmd;
        if !all_finite(&axis)
            || (axis.norm_squared() - 1.0).abs() > UNIT_NORM_SQUARED_TOLERANCE
            || !all_finite(&eHat180_B)
        {
            return Err(ResetError::CommandedAxis);
        }
        check_tuning(&parameters)?;
        Ok(Module { parameters, eHat180_B })
    }
}

fn check_tuning(p: &Parameters) -> Result<(), ResetError> {
    let threshold_ok = |x: f64| x.is_finite() && x >= 0.0;
    if threshold_ok(p.minUnitMag)
        && threshold_ok(p.smallAngle)
        && all_finite(&p.omega_RN_B)
        && p.sunAxisSpinRate.is_finite()
    {
        Ok(())
    } else {
        Err(ResetError::Parameter)
    }
}

/// Memo eqs. (8)-(9): ê180 = ŝc × b1 normalised, or ŝc × b2 where ŝc is close to b1.
fn eigen_axis_180(sHatBdyCmd: &Vector3<f64>) -> Vector3<f64> {
    let with_b1 = sHatBdyCmd.cross(&Vector3::x());
    let e = if with_b1.norm() < EHAT180_MIN_CROSS_NORM {
        sHatBdyCmd.cross(&Vector3::y())
    } else {
        with_b1
    };
    e / e.norm()
}

/// One guidance update (memo §1.2): `sun` is the sun heading `s`, `omega_BN_B` the body rate.
pub fn update(module: &Module, sun: &Vector3<f64>, omega_BN_B: &Vector3<f64>) -> Result<Update, UpdateError> {
    if !all_finite(sun) {
        return Err(UpdateError::SunVector);
    }
    if !all_finite(omega_BN_B) {
        return Err(UpdateError::BodyRate);
    }
    let p = &module.parameters;
    let scale = unit_range_scale(sun);
    let s = scale.apply_vector(sun);
    let n = s.norm();

    // §1.2.2: the heading is used only if its true norm exceeds minUnitMag (strictly);
    // scaling both sides by the same power of two keeps the comparison exact.
    let result = if n > scale.apply(p.minUnitMag) {
        let (sigma_BR, sunMnvrVec, sunAngleErr) = attitude_error(module, &s, n);
        // Eq. (4): ω_R/N = ŝ θ̇, about the unit sun heading.
        let omega_RN_B = s * (p.sunAxisSpinRate / n);
        Update {
            guidance: rate_errors(sigma_BR, omega_BN_B, omega_RN_B),
            sunAngleErr: Some(sunAngleErr),
            sunMnvrVec,
        }
    } else {
        Update {
            guidance: rate_errors(Vector3::zeros(), omega_BN_B, p.omega_RN_B),
            sunAngleErr: None,
            sunMnvrVec: None,
        }
    };
    let g = &result.guidance;
    if all_finite(&g.omega_BR_B) && all_finite(&g.omega_RN_B) && all_finite(&g.sigma_BR) {
        Ok(result)
    } else {
        Err(UpdateError::Output)
    }
}

/// Eqs. (5)-(7): ω_B/R = ω_B/N − ω_R/N, and dω_R/N = 0 (eq. 6).
fn rate_errors(sigma_BR: Vector3<f64>, omega_BN_B: &Vector3<f64>, omega_RN_B: Vector3<f64>) -> Guidance {
    Guidance {
        sigma_BR,
        omega_BR_B: omega_BN_B - omega_RN_B,
        omega_RN_B,
        domega_RN_B: Vector3::zeros(),
    }
}

/// Eqs. (1)-(3) with the collinear cases of §1.2.3, for a sun heading `s` of norm `n` in
/// [1, 2√3). Returns σ_B/R, the eigen-axis ê where one is commanded, and Φ.
fn attitude_error(module: &Module, s: &Vector3<f64>, n: f64) -> (Vector3<f64>, Option<Vector3<f64>>, f64) {
    let p = &module.parameters;
    let c = &p.sHatBdyCmd;
    let cross = accurate_cross(s, c); // s × ŝc, eq. (1) numerator
    let w = cross.norm();
    let d = s.dot(c);
    let phi = w.atan2(d); // eq. (2), as atan2 to stay accurate near 0 and π

    if phi < p.smallAngle {
        // §1.2.3, s ≈ ŝc: pointing is good enough, no correction.
        return (Vector3::zeros(), None, phi);
    }
    let t = tan_quarter_angle(n, d, w);
    // §1.2.3, s ≈ −ŝc: ê is the fixed axis of eqs. (8)-(9). Exact opposition has no
    // cross-product axis at all, so it takes this branch whatever smallAngle is.
    let eHat = if PI - phi < p.smallAngle || (w == 0.0 && d < 0.0) {
        module.eHat180_B
    } else if w == 0.0 {
        // s exactly along ŝc: Φ = 0 and no axis is defined; σ = 0.
        return (Vector3::zeros(), Some(Vector3::zeros()), phi);
    } else {
        cross / w // eq. (1)
    };
    (onto_principal_set(eHat * t), Some(eHat), phi) // eq. (3)
}

/// tan(Φ/4) from n = |s|, d = s·ŝc = n cos Φ and w = |s × ŝc| = n sin Φ, without
/// trigonometry and without cancellation. With P = n + d and M = n − d (so P·M = w²):
/// tan(Φ/4) = w / (P + √(2nP)) is well conditioned for d ≥ 0, and, with P = w²/M,
/// tan(Φ/4) = 1 / (w/M + √(2n/M)) for d < 0. Clamped to [0, 1], the range for Φ ∈ [0, π].
fn tan_quarter_angle(n: f64, d: f64, w: f64) -> f64 {
    let t = if d >= 0.0 {
        let p = n + d;
        w / (p + (2.0 * n * p).sqrt())
    } else {
        let m = n - d;
        1.0 / (w / m + (2.0 * n / m).sqrt())
    };
    t.min(1.0)
}

/// Keeps σ on the |σ| ≤ 1 set. For Φ ∈ [0, π], |σ| = tan(Φ/4) ≤ 1 already; only rounding in
/// |ê| can put it a few ulps above 1, at Φ ≈ π. There the shadow set −σ/|σ|² describes the
/// same 180° rotation but would flip the sign on rounding noise, so σ is scaled back instead.
fn onto_principal_set(sigma: Vector3<f64>) -> Vector3<f64> {
    let s2 = sigma.norm_squared();
    if s2 > 1.0 {
        // The (1 + 2⁻⁵¹) factor outweighs the rounding of the norm, the product and the
        // quotient, so the result's norm is at most 1.
        sigma / (s2.sqrt() * (1.0 + 2.0 * f64::EPSILON))
    } else {
        sigma
    }
}

/// `a × b`, each component as a fused multiply-add difference of products (Kahan's
/// algorithm): within 2 ulps even when `a` and `b` are nearly parallel.
fn accurate_cross(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        difference_of_products(a.y, b.z, a.z, b.y),
        difference_of_products(a.z, b.x, a.x, b.z),
        difference_of_products(a.x, b.y, a.y, b.x),
    )
}

/// `a·b − c·d` with the rounding error of `c·d` recovered by a fused multiply-add.
fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let cd_error = (-c).mul_add(d, cd);
    a.mul_add(b, -cd) + cd_error
}

/// An exact power-of-two scaling, applied as up to three factors so that none leaves the
/// normal range. Products overflow to infinity or underflow below the normal range only
/// where the comparison or direction they feed cannot change.
#[derive(Debug, Clone, Copy)]
struct PowerOfTwoScale {
    factors: [f64; 3],
}

impl PowerOfTwoScale {
    fn apply(&self, x: f64) -> f64 {
        x * self.factors[0] * self.factors[1] * self.factors[2]
    }

    fn apply_vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        v.map(|x| self.apply(x))
    }
}

/// The scaling that brings the largest component magnitude of `v` into [1, 2). Components
/// more than about 2^1022 times smaller than the largest lose precision, too little to
/// move the direction. A zero vector gets the identity.
fn unit_range_scale(v: &Vector3<f64>) -> PowerOfTwoScale {
    let largest = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if largest == 0.0 {
        return PowerOfTwoScale { factors: [1.0; 3] };
    }
    // Subnormal magnitudes have no exponent to read; lift them into the normal range first.
    let lift = if largest < f64::MIN_POSITIVE { power_of_two(54) } else { 1.0 };
    let exponent = (((largest * lift).to_bits() >> 52) & 0x7ff) as i32 - 1023;
    // 2^-exponent in two halves, each within the normal range for exponent in [-1020, 1023].
    let half = -exponent / 2;
    PowerOfTwoScale { factors: [lift, power_of_two(half), power_of_two(-exponent - half)] }
}

/// 2^k for k in the normal exponent range [-1022, 1023].
fn power_of_two(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

fn all_finite(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}
