//! The safe Rust API: a sun-safe-point module built from validated parameters.

#![allow(non_snake_case)]

use crate::guidance::{self, Guidance, Module, Parameters, ResetError, SunHeading, UpdateError};
use nalgebra::Vector3;

/// A sun-safe-point guidance module, as flight code holds one: built from parameters that
/// passed [`guidance::reset`], updated once per control cycle.
///
/// ```
/// use nalgebra::Vector3;
/// use sunsafepoint::{Parameters, SunSafePoint};
///
/// let mut module = SunSafePoint::new(Parameters::new(Vector3::z()))?;
/// // Sun along +b1, spacecraft at rest: a 90° error about -b2.
/// let guidance = module.update(&Vector3::x(), &Vector3::zeros())?.guidance;
/// assert!((guidance.sigma_BR - Vector3::new(0.0, -(2f64.sqrt() - 1.0), 0.0)).amax() < 1e-15);
/// assert_eq!(module.sunAngleErr(), std::f64::consts::FRAC_PI_2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunSafePoint {
    module: Module,
    sunAngleErr: f64,
    sunMnvrVec: Vector3<f64>,
}

impl SunSafePoint {
    /// Validates `parameters` and derives the module state, as `SunSafePoint_reset` does.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use sunsafepoint::{Parameters, ResetError, SunSafePoint};
    ///
    /// let too_short = Parameters::new(Vector3::new(0.0, 0.0, 0.05));
    /// assert_eq!(SunSafePoint::new(too_short), Err(ResetError::CommandedAxis));
    /// ```
    pub fn new(parameters: Parameters) -> Result<Self, ResetError> {
        Ok(SunSafePoint { module: guidance::reset(&parameters)?, sunAngleErr: 0.0, sunMnvrVec: Vector3::zeros() })
    }

    /// One guidance update from the sun heading `sun` and the body rate `omega_BN_B`
    /// [rad/s], both in body-frame components, as `SunSafePoint_update` does it.
    ///
    /// The result is the guidance to command, with what became of the sun heading. A heading
    /// with a NaN or infinite component (a failed sun sensor) is not an error: the guidance
    /// is then the memo's no-sun search (§1.2.2: σ_B/R = 0, ω_R/N = `omega_RN_B`), exactly
    /// as for a heading shorter than `minUnitMag`, and [`UpdateOutput::sun`] is
    /// [`SunHeading::NotFinite`] (the C status `SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR`).
    /// On an error (a non-finite body rate, checked first, or a guidance that would not be
    /// finite) nothing is returned and the module's telemetry is left unchanged.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use sunsafepoint::{Parameters, SunHeading, SunSafePoint, UpdateError};
    ///
    /// let mut parameters = Parameters::new(Vector3::z());
    /// parameters.omega_RN_B = Vector3::new(0.0, 0.0, 0.1); // search rate
    /// let mut module = SunSafePoint::new(parameters)?;
    /// let rate = Vector3::new(0.01, 0.5, -0.2);
    /// let nan = Vector3::new(f64::NAN, 0.0, 0.0);
    /// let search = module.update(&nan, &rate)?;
    /// assert_eq!(search.sun, SunHeading::NotFinite);
    /// assert_eq!(search.guidance.sigma_BR, Vector3::zeros());
    /// assert_eq!(search.guidance.omega_RN_B, parameters.omega_RN_B);
    /// assert_eq!(module.update(&nan, &Vector3::new(f64::NAN, 0.0, 0.0)), Err(UpdateError::BodyRate));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn update(&mut self, sun: &Vector3<f64>, omega_BN_B: &Vector3<f64>) -> Result<UpdateOutput, UpdateError> {
        let update = guidance::update(&self.module, sun, omega_BN_B)?;
        if let Some(angle) = update.sunAngleErr() {
            self.sunAngleErr = angle;
        }
        if let Some(axis) = update.sunMnvrVec() {
            self.sunMnvrVec = axis;
        }
        Ok(UpdateOutput { guidance: update.guidance, sun: update.sun })
    }

    /// Changes the tuning parameters `minUnitMag`, `smallAngle`, `omega_RN_B` and
    /// `sunAxisSpinRate` between updates, without a reset: they take effect at the next
    /// update (the rule of docs/input-policy.md, "Editing parameters"). They are checked as
    /// [`SunSafePoint::new`] checks them; on an error nothing changes. The commanded axis
    /// `sHatBdyCmd` takes effect only through a new module ([`SunSafePoint::new`]), and the
    /// one in `tuning` is ignored.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use sunsafepoint::{Parameters, ResetError, SunHeading, SunSafePoint};
    ///
    /// let mut module = SunSafePoint::new(Parameters::new(Vector3::z()))?;
    /// let short_sun = Vector3::new(0.5, 0.0, 0.0);
    /// assert_eq!(module.update(&short_sun, &Vector3::zeros())?.sun, SunHeading::Used);
    /// let mut tuning = *module.parameters();
    /// tuning.minUnitMag = 0.75;
    /// module.set_tuning(&tuning)?;
    /// assert_eq!(module.update(&short_sun, &Vector3::zeros())?.sun, SunHeading::BelowMinUnitMag);
    /// tuning.smallAngle = -1.0;
    /// assert_eq!(module.set_tuning(&tuning), Err(ResetError::Parameter));
    /// assert_eq!(module.parameters().smallAngle, 0.0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn set_tuning(&mut self, tuning: &Parameters) -> Result<(), ResetError> {
        self.module = self.module.with_tuning(tuning)?;
        Ok(())
    }

    /// The parameters in use, with `sHatBdyCmd` normalised.
    pub fn parameters(&self) -> &Parameters {
        &self.module.parameters
    }

    /// [-] The unit eigen-axis used when the sun is opposite the commanded axis (eqs. 8-9).
    pub fn eHat180_B(&self) -> Vector3<f64> {
        self.module.eHat180_B
    }

    /// `[rad]` Angle between the sun heading and the commanded axis at the last update that
    /// had a sun heading (0 before any).
    pub fn sunAngleErr(&self) -> f64 {
        self.sunAngleErr
    }

    /// [-] Unit eigen-axis of the last commanded attitude correction: zero before any, and
    /// after a sun heading exactly along the commanded axis with `smallAngle` = 0; with
    /// `smallAngle` > 0 such a heading is aligned, and the previous axis is kept.
    pub fn sunMnvrVec(&self) -> Vector3<f64> {
        self.sunMnvrVec
    }
}

/// What [`SunSafePoint::update`] returns: the guidance to command, and which branch of the
/// memo it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateOutput {
    /// The attitude guidance message, finite, |σ_B/R| ≤ 1.
    pub guidance: Guidance,
    /// [`SunHeading::Used`] for sun pointing; otherwise the guidance is the no-sun search,
    /// because the heading was too short ([`SunHeading::BelowMinUnitMag`]) or not finite
    /// ([`SunHeading::NotFinite`], a failed sensor worth reporting).
    pub sun: SunHeading,
}

impl Parameters {
    /// Parameters for the commanded axis `sHatBdyCmd`, everything else at Basilisk's
    /// defaults (zero).
    pub fn new(sHatBdyCmd: Vector3<f64>) -> Self {
        Parameters { sHatBdyCmd, minUnitMag: 0.0, smallAngle: 0.0, omega_RN_B: Vector3::zeros(), sunAxisSpinRate: 0.0 }
    }
}

impl core::fmt::Display for ResetError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            ResetError::CommandedAxis => "sHatBdyCmd is non-finite or shorter than 0.1",
            ResetError::Parameter => "a parameter is non-finite, or a threshold is negative",
        })
    }
}

impl core::error::Error for ResetError {}

impl core::fmt::Display for UpdateError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            UpdateError::BodyRate => "the body rate has a NaN or infinite component",
            UpdateError::Output => "the guidance would not be finite",
            UpdateError::CommandedAxis => "the commanded axis is no longer the unit vector reset left",
        })
    }
}

impl core::error::Error for UpdateError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::SunHeading;

    /// Each error is a `std::error::Error` whose description names the input at fault, and no
    /// two errors describe themselves alike, so `?` into a `Box<dyn Error>` keeps the reason.
    /// Verifies: SSP-POL-5
    #[test]
    fn errors_name_the_input_at_fault() {
        let errors: [(Box<dyn std::error::Error>, &str); 5] = [
            (Box::new(ResetError::CommandedAxis), "sHatBdyCmd"),
            (Box::new(ResetError::Parameter), "threshold"),
            (Box::new(UpdateError::BodyRate), "body rate"),
            (Box::new(UpdateError::Output), "guidance"),
            (Box::new(UpdateError::CommandedAxis), "commanded axis"),
        ];
        let descriptions: Vec<String> = errors.iter().map(|(error, _)| error.to_string()).collect();
        for ((_, input), description) in errors.iter().zip(&descriptions) {
            assert!(description.contains(input), "{description:?} does not name {input:?}");
        }
        for (i, description) in descriptions.iter().enumerate() {
            assert!(!descriptions[..i].contains(description), "{description:?} twice");
        }
    }

    /// The parameter rule in Rust: tuning set between updates takes effect at the next one,
    /// is checked as at construction (nothing changes on an error), and leaves the
    /// commanded axis and `eHat180_B` of the construction.
    /// Verifies: SSP-POL-6
    #[test]
    fn tuning_takes_effect_at_the_next_update() {
        let mut module = SunSafePoint::new(Parameters::new(Vector3::new(0.0, 0.0, 2.0))).expect("valid");
        let short_sun = Vector3::new(0.5, 0.0, 0.0);
        assert_eq!(module.update(&short_sun, &Vector3::zeros()).unwrap().sun, SunHeading::Used);
        let mut tuning = Parameters::new(Vector3::x());
        tuning.minUnitMag = 0.75;
        tuning.omega_RN_B = Vector3::new(0.0, 0.0, 0.1);
        module.set_tuning(&tuning).expect("valid tuning");
        let search = module.update(&short_sun, &Vector3::zeros()).unwrap();
        assert_eq!(search.sun, SunHeading::BelowMinUnitMag);
        assert_eq!(search.guidance.omega_RN_B, tuning.omega_RN_B);
        assert_eq!(module.parameters().sHatBdyCmd, Vector3::z());
        assert_eq!(module.eHat180_B(), Vector3::y());
        for bad in [
            Parameters { smallAngle: -1.0, ..tuning },
            Parameters { minUnitMag: f64::NAN, ..tuning },
            Parameters { sunAxisSpinRate: f64::INFINITY, ..tuning },
            Parameters { omega_RN_B: Vector3::new(f64::NAN, 0.0, 0.0), ..tuning },
        ] {
            assert_eq!(module.set_tuning(&bad), Err(ResetError::Parameter));
            assert_eq!(module.parameters(), &Parameters { sHatBdyCmd: Vector3::z(), ..tuning });
        }
    }
}
