//! Property tests of the input policy and the geometry on the Rust core
//! (`sunsafepoint::guidance`) and the safe API (`SunSafePoint`).
//!
//! The expectations come from the input policy (docs/input-policy.md) and the memo's equations, restated in
//! `common` without the library's numerics: a robustly scaled norm, atan2 of unit vectors,
//! and eqs. (8)-(9) evaluated literally. Each property prints how many cases it ran and
//! what the calls returned.

#![allow(non_snake_case)]

/// The core crate, as the helpers shared with capi/ffi/tests name it.
mod core_crate {
    pub use sunsafepoint::guidance;
}
mod common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::TestCaseError;
use std::f64::consts::PI;
use sunsafepoint::guidance::{self, Module, Parameters, ResetError, SunHeading, Update, UpdateError};
use sunsafepoint::SunSafePoint;

const POLICY_CASES: u32 = 4096;
const GEOMETRY_CASES: u32 = 2048;

fn reset_outcome(result: &Result<Module, ResetError>) -> String {
    match result {
        Ok(_) => "reset ok".into(),
        Err(e) => format!("reset refused {e:?}"),
    }
}

fn update_outcome(result: &Result<Update, UpdateError>) -> String {
    match result {
        Ok(u) if u.sunAngleErr().is_some() => "update ok (sun)".into(),
        Ok(u) if u.sun == SunHeading::NotFinite => "update ok (no sun: heading not finite)".into(),
        Ok(_) => "update ok (no sun)".into(),
        Err(e) => format!("update refused {e:?}"),
    }
}

/// Everything a `SunSafePoint` holds, as bits.
fn api_state(m: &SunSafePoint) -> Vec<u64> {
    let p = m.parameters();
    let mut state = Vec::new();
    state.extend(bits(&p.sHatBdyCmd));
    state.extend([p.minUnitMag.to_bits(), p.smallAngle.to_bits(), p.sunAxisSpinRate.to_bits()]);
    state.extend(bits(&p.omega_RN_B));
    state.extend(bits(&m.eHat180_B()));
    state.push(m.sunAngleErr().to_bits());
    state.extend(bits(&m.sunMnvrVec()));
    state
}

fn guidance_bits(g: &guidance::Guidance) -> Vec<u64> {
    [g.sigma_BR, g.omega_BR_B, g.omega_RN_B, g.domega_RN_B].iter().flat_map(bits).collect()
}

/// Reset refuses exactly what the policy names, with the named reason; what it accepts
/// is normalised, gets the memo's eigen-axis, and is usable by later updates.
fn check_reset(p: Parameters, tally: &Tally) -> Result<(), TestCaseError> {
    let got = guidance::reset(&p);
    tally.record(reset_outcome(&got));
    let verdict = got.as_ref().map(|_| ()).map_err(|e| *e);
    ensure(reset_verdicts(&p).contains(&verdict), || format!("reset gave {verdict:?}"))?;
    ensure(SunSafePoint::new(p).map(|_| ()) == verdict, || "the Rust API disagrees with the core".into())?;
    let Ok(module) = got else { return Ok(()) };

    let c = module.parameters().sHatBdyCmd;
    let want = direction(&p.sHatBdyCmd);
    ensure((c - want).amax() <= 4.0 * U, || format!("sHatBdyCmd normalised to {c:?}, want {want:?}"))?;
    let q = &module.parameters();
    ensure(
        [q.minUnitMag, q.smallAngle, q.sunAxisSpinRate].map(f64::to_bits)
            == [p.minUnitMag, p.smallAngle, p.sunAxisSpinRate].map(f64::to_bits)
            && bits(&q.omega_RN_B) == bits(&p.omega_RN_B),
        || "reset changed a parameter other than sHatBdyCmd".into(),
    )?;
    let e = module.eHat180_B();
    ensure((e.norm() - 1.0).abs() <= 4.0 * U && e.dot(&c).abs() <= 4.0 * U, || {
        format!("eHat180_B {e:?} is not a unit vector perpendicular to sHatBdyCmd {c:?}")
    })?;
    let (memo, certain) = memo_ehat180(&c);
    ensure(!certain || (e - memo).amax() <= 8.0 * U, || format!("eHat180_B {e:?}, memo eqs. 8-9 give {memo:?}"))?;
    // Usable: with the sun available and no aligned zone, a sun heading 90° from ŝc gives
    // |σ| = tan(π/8).
    let untuned = guidance::reset(&Parameters { minUnitMag: 0.0, smallAngle: 0.0, ..*module.parameters() })
        .map_err(|e| TestCaseError::fail(format!("reset of the held parameters failed: {e:?}")))?;
    let sigma = guidance::update(&untuned, &c.cross(&e), &Vector3::zeros()).map(|u| u.guidance.sigma_BR);
    let want = (PI / 8.0).tan();
    ensure(sigma.is_ok_and(|s| (s.norm() - want).abs() <= 1e-15), || {
        format!("a sun heading 90° from sHatBdyCmd gives σ = {sigma:?}, want |σ| = {want}")
    })
}

/// Verifies: SSP-EQ-8, SSP-RST-1, SSP-RST-2, SSP-POL-5
#[test]
fn reset_policy_on_arbitrary_bit_patterns() {
    check("reset_policy_on_arbitrary_bit_patterns", POLICY_CASES, parameters(any_bits()), check_reset);
}

/// Verifies: SSP-EQ-8, SSP-EQ-9, SSP-RST-1, SSP-RST-2
#[test]
fn reset_policy_on_edge_values() {
    check("reset_policy_on_edge_values", POLICY_CASES, parameters(edgy()), check_reset);
}

/// The commanded-axis limit is |sHatBdyCmd| ≥ 0.1 exactly (a single component has an exact
/// norm), and any finite axis above it works, however long.
/// Verifies: SSP-RST-2
#[test]
fn commanded_axis_limit_is_exact() {
    let below = f64::from_bits(0.1f64.to_bits() - 1);
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let along = |x: f64| Vector3::from_fn(|i, _| if i == axis { sign * x } else { 0.0 });
            assert!(guidance::reset(&Parameters::new(along(0.1))).is_ok());
            assert_eq!(guidance::reset(&Parameters::new(along(below))), Err(ResetError::CommandedAxis));
            for long in [1e154, 1e200, f64::MAX] {
                let module = guidance::reset(&Parameters::new(along(long))).expect("a long axis is valid");
                assert_eq!(bits(&module.parameters().sHatBdyCmd), bits(&along(1.0)), "|sHatBdyCmd| = {long:e}");
            }
        }
    }
}

/// On any update: a refusal names the first bad input and leaves the module as it was;
/// success gives finite outputs with |σ_BR| ≤ 1 that follow the memo's branches. A sun
/// heading with a NaN or infinite component is no refusal (since 1.2.0): it gives the no-sun
/// guidance, marked `SunHeading::NotFinite`, unless the body rate is refused first.
fn check_update((p, sun, rate): (Parameters, Vector3<f64>, Vector3<f64>), tally: &Tally) -> Result<(), TestCaseError> {
    let Ok(module) = guidance::reset(&p) else {
        tally.record("reset refused");
        return Ok(());
    };
    let mut api = SunSafePoint::new(p).expect("the API accepts what the core accepts");
    let before = api_state(&api);
    let got = guidance::update(&module, &sun, &rate);
    let api_got = api.update(&sun, &rate);
    tally.record(update_outcome(&got));
    match (&got, &api_got) {
        (Ok(u), Ok(g)) => ensure(guidance_bits(&u.guidance) == guidance_bits(&g.guidance) && u.sun == g.sun, || {
            "API output differs".into()
        })?,
        (Err(a), Err(b)) => ensure(a == b, || "API status differs".into())?,
        _ => return Err(TestCaseError::fail("the Rust API and the core disagree")),
    }
    let q = &module.parameters();
    match got {
        Err(error) => {
            ensure(api_state(&api) == before, || "a refused update changed the module".into())?;
            let want = if !finite(&rate) { UpdateError::BodyRate } else { UpdateError::Output };
            ensure(error == want, || format!("refused with {error:?}, the policy says {want:?}"))?;
            if error == UpdateError::Output {
                let no_sun_overflows = !finite(&(rate - q.omega_RN_B));
                let plausible = match sun_available(&sun, q.minUnitMag) {
                    _ if !finite(&sun) => no_sun_overflows,
                    Some(false) => no_sun_overflows,
                    Some(true) => rate_error_may_overflow(&rate, q.sunAxisSpinRate.abs()),
                    None => no_sun_overflows || rate_error_may_overflow(&rate, q.sunAxisSpinRate.abs()),
                };
                ensure(plausible, || "refused as non-finite output, but no output can overflow".into())?;
            }
            Ok(())
        }
        Ok(update) => check_accepted(&module, &sun, &rate, &update),
    }
}

/// What the policy and the memo say about an accepted update.
fn check_accepted(module: &Module, sun: &Vector3<f64>, rate: &Vector3<f64>, u: &Update) -> Result<(), TestCaseError> {
    let g = &u.guidance;
    let q = &module.parameters();
    ensure(finite(&g.sigma_BR) && finite(&g.omega_BR_B) && finite(&g.omega_RN_B), || format!("{g:?}"))?;
    ensure(sigma_within_unit_ball(&g.sigma_BR), || format!("|sigma_BR| > 1: {:?}", g.sigma_BR))?;
    ensure(g.domega_RN_B == Vector3::zeros(), || "domega_RN_B is not zero (eq. 6)".into())?;
    ensure(bits(&g.omega_BR_B) == bits(&(rate - g.omega_RN_B)), || "omega_BR_B is not eq. (5)".into())?;
    ensure(u.sunAngleErr().is_none_or(f64::is_finite), || "sunAngleErr not finite".into())?;
    ensure(u.sunMnvrVec().as_ref().is_none_or(finite), || "sunMnvrVec not finite".into())?;

    let available = u.sunAngleErr().is_some();
    ensure(available == u.sun.is_used(), || "sunAngleErr defined where the heading was not used".into())?;
    // A non-finite heading gives the no-sun guidance, marked as such; a finite one never is.
    ensure(finite(sun) != (u.sun == SunHeading::NotFinite), || format!("heading {sun:?} marked {:?}", u.sun))?;
    if !finite(sun) {
        ensure(!available, || "a non-finite sun heading was used".into())?;
    } else if let Some(want) = sun_available(sun, q.minUnitMag) {
        ensure(available == want, || format!("sun available: {available}, |s| > minUnitMag says {want}"))?;
    }
    if !available {
        // §1.2.2: no attitude error, the search rate as reference.
        ensure(g.sigma_BR == Vector3::zeros() && u.sunMnvrVec().is_none(), || {
            "no-sun branch commands a rotation".into()
        })?;
        return ensure(bits(&g.omega_RN_B) == bits(&q.omega_RN_B), || "no-sun reference rate is not omega_RN_B".into());
    }

    let c = q.sHatBdyCmd;
    let s_hat = direction(sun);
    let spin = s_hat * q.sunAxisSpinRate;
    // A few ulps; rates below 1e-150 rad/s (which are zero for any purpose) may lose
    // digits to underflow.
    let spin_tolerance = 8.0 * U * q.sunAxisSpinRate.abs().max(1e-150);
    ensure((g.omega_RN_B - spin).amax() <= spin_tolerance, || "omega_RN_B is not eq. (4)".into())?;
    let phi = angle(sun, &c);
    let got_phi = u.sunAngleErr().unwrap();
    ensure((got_phi - phi).abs() <= 32.0 * U, || format!("sunAngleErr {got_phi}, want {phi}"))?;

    let margin = 64.0 * U;
    let sa = q.smallAngle;
    if (phi - sa).abs() <= margin || (PI - phi - sa).abs() <= margin {
        return Ok(()); // within rounding of a branch threshold: either branch is right
    }
    if phi < sa {
        // §1.2.3, aligned: no correction and no eigen-axis.
        return ensure(g.sigma_BR == Vector3::zeros() && u.sunMnvrVec().is_none(), || "aligned, yet σ ≠ 0".into());
    }
    let t = (phi / 4.0).tan();
    if PI - phi < sa {
        // §1.2.3, opposed: the fixed axis of eqs. (8)-(9).
        let want = module.eHat180_B() * t;
        ensure(u.sunMnvrVec() == Some(module.eHat180_B()), || "opposed, yet ê is not eHat180_B".into())?;
        return ensure((g.sigma_BR - want).amax() <= margin, || format!("σ {:?}, want {want:?}", g.sigma_BR));
    }
    // Eqs. (1)-(3). ê is ill-conditioned near 180°, by 1/sin Φ.
    let cross = s_hat.cross(&c);
    let sin = cross.norm();
    if sin == 0.0 {
        return Ok(());
    }
    let want = cross / sin * t;
    let tolerance = margin * (1.0 + 1.0 / sin);
    ensure((g.sigma_BR - want).amax() <= tolerance, || format!("σ {:?}, want {want:?}", g.sigma_BR))
}

/// Verifies: SSP-EQ-1, SSP-EQ-3, SSP-EQ-6, SSP-POL-2, SSP-POL-3, SSP-POL-5
#[test]
fn update_policy_on_arbitrary_bit_patterns() {
    let strategy = (mostly_valid_parameters(any_bits()), vector(any_bits()), vector(any_bits()));
    check("update_policy_on_arbitrary_bit_patterns", POLICY_CASES, strategy, check_update);
}

/// Verifies: SSP-EQ-1, SSP-EQ-2, SSP-EQ-3, SSP-EQ-4, SSP-EQ-5, SSP-EQ-7, SSP-BR-2, SSP-TLM-1, SSP-TLM-2, SSP-POL-2, SSP-POL-3, SSP-POL-5
#[test]
fn update_policy_on_edge_values() {
    let strategy = (mostly_valid_parameters(edgy()), vector(edgy()), vector(edgy()));
    check("update_policy_on_edge_values", POLICY_CASES, strategy, check_update);
}

/// Valid parameters (so that most cases reach the update): a commanded axis of norm in
/// [0.1, 100], a threshold spread over many decades, any smallAngle up to π/2.
fn valid_parameters() -> BoxedStrategy<Parameters> {
    (
        unit_vector(),
        0.1..100.0f64,
        prop_oneof![Just(0.0), wide(300.0).prop_map(f64::abs)],
        prop_oneof![Just(0.0), 0.0..PI / 2.0],
        vector(wide(3.0)),
        prop_oneof![Just(0.0), wide(3.0)],
    )
        .prop_map(|(axis, norm, minUnitMag, smallAngle, omega_RN_B, sunAxisSpinRate)| Parameters {
            sHatBdyCmd: axis * norm,
            minUnitMag,
            smallAngle,
            omega_RN_B,
            sunAxisSpinRate,
        })
        .boxed()
}

fn finite_bits() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => any_bits().prop_filter("finite", |x| x.is_finite()),
        1 => select(&EDGE_VALUES[..]).prop_filter("finite", |x| x.is_finite()),
        1 => select(&[-1.0, 0.0, 1.0][..]),
    ]
    .boxed()
}

/// `x · 2^j` in steps of at most 2^±1000, each a normal number. The steps move
/// monotonically towards the result, so none rounds unless the result does.
fn times_power_of_two(mut x: f64, mut j: i32) -> f64 {
    let pow2 = |k: i32| f64::from_bits(((k + 1023) as u64) << 52);
    while j.abs() > 1000 {
        let step = 1000 * j.signum();
        x *= pow2(step);
        j -= step;
    }
    x * pow2(j)
}

/// Exponent of the lowest set bit of a finite non-zero x.
fn lowest_bit_exponent(x: f64) -> i32 {
    let b = x.to_bits();
    let exponent = ((b >> 52) & 0x7ff) as i32;
    let mantissa = b & ((1 << 52) - 1);
    let (m, e) = if exponent == 0 { (mantissa, -1074) } else { (mantissa | (1 << 52), exponent - 1075) };
    e + m.trailing_zeros() as i32
}

/// Multiplying the sun heading (and minUnitMag with it) by an exact power of two changes
/// no output value, down to subnormal and up to the largest finite magnitudes (outputs that
/// are themselves subnormal excepted: they may differ below 2⁻¹⁰²²).
/// Verifies: SSP-POL-4, SSP-ACC-5
#[test]
fn sigma_is_invariant_under_power_of_two_scaling() {
    let strategy = (valid_parameters(), vector(finite_bits()), vector(wide(3.0)), 0.0..1.0f64);
    check("sigma_is_invariant_under_power_of_two_scaling", GEOMETRY_CASES, strategy, |(p, sun, rate, t), tally| {
        let nonzero: Vec<f64> = sun.iter().copied().chain([p.minUnitMag]).filter(|x| *x != 0.0).collect();
        if nonzero.is_empty() {
            tally.record("skipped: zero sun and threshold");
            return Ok(());
        }
        // The exponents j that keep every scaled value finite and exact.
        let highest = nonzero.iter().map(|x| ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023).max().unwrap();
        let lowest = nonzero.iter().map(|x| lowest_bit_exponent(*x)).min().unwrap();
        let (lo, hi) = (-1074 - lowest, 1023 - highest.max(-1022));
        if lo > hi {
            tally.record("skipped: no exact scaling");
            return Ok(());
        }
        let j = lo + ((hi - lo) as f64 * t) as i32;
        let scaled = sun.map(|x| times_power_of_two(x, j));
        let scaled_p = Parameters { minUnitMag: times_power_of_two(p.minUnitMag, j), ..p };
        ensure(scaled.map(|x| times_power_of_two(x, -j)) == sun, || "scaling not exact".into())?;
        let module = guidance::reset(&p).unwrap();
        let scaled_module = guidance::reset(&scaled_p).unwrap();
        let a = guidance::update(&module, &sun, &rate).expect("moderate inputs");
        let b = guidance::update(&scaled_module, &scaled, &rate).expect("moderate inputs");
        tally.record(if a.sunAngleErr().is_some() { "identical (sun)" } else { "identical (no sun)" });
        // Equal, except where an output component falls below the normal range: a
        // subnormal result has fewer digits, and may round (or keep the sign of its zero)
        // differently.
        let values = |u: &Update| -> Vec<f64> {
            let g = &u.guidance;
            let mut v: Vec<f64> =
                [g.sigma_BR, g.omega_BR_B, g.omega_RN_B, g.domega_RN_B].iter().flatten().copied().collect();
            v.extend(u.sunAngleErr());
            v.extend(u.sunMnvrVec().iter().flatten());
            v
        };
        let (va, vb) = (values(&a), values(&b));
        let same = va.len() == vb.len() && va.iter().zip(&vb).all(|(x, y)| x == y || (x - y).abs() < f64::MIN_POSITIVE);
        ensure(same, || format!("×2^{j}: {a:?} vs {b:?}"))
    });
}

/// Skips a case within rounding of a branch threshold, where either branch is right.
fn near_threshold(phi: f64, smallAngle: f64, margin: f64) -> bool {
    (phi - smallAngle).abs() <= margin || (PI - phi - smallAngle).abs() <= margin
}

/// Multiplying the sun heading by any positive factor rounds each component once (a
/// relative change of at most 2⁻⁵³), so σ moves by at most a few ulps, scaled by 1/sin Φ
/// where the eigen-axis is ill-conditioned.
/// Verifies: SSP-EQ-2, SSP-ACC-5
#[test]
fn sigma_is_invariant_under_positive_scaling() {
    let component = prop_oneof![1 => Just(0.0), 4 => wide(100.0)].boxed();
    let strategy = (valid_parameters(), vector(component), vector(wide(3.0)), wide(150.0).prop_map(f64::abs));
    check("sigma_is_invariant_under_positive_scaling", GEOMETRY_CASES, strategy, |(p, sun, rate, k), tally| {
        let p = Parameters { minUnitMag: 0.0, ..p };
        if sun == Vector3::zeros() {
            tally.record("skipped: zero sun");
            return Ok(());
        }
        let module = guidance::reset(&p).unwrap();
        let phi = angle(&sun, &module.parameters().sHatBdyCmd);
        if near_threshold(phi, p.smallAngle, 1e-12) {
            tally.record("skipped: near a branch threshold");
            return Ok(());
        }
        let a = guidance::update(&module, &sun, &rate).expect("moderate inputs");
        let b = guidance::update(&module, &(sun * k), &rate).expect("moderate inputs");
        tally.record("compared");
        let tolerance = 64.0 * U * (1.0 + 1.0 / phi.sin());
        let (ga, gb) = (&a.guidance, &b.guidance);
        ensure((ga.sigma_BR - gb.sigma_BR).amax() <= tolerance, || format!("×{k:e}: σ {ga:?} vs {gb:?}"))?;
        let rate_tolerance = 16.0 * U * p.sunAxisSpinRate.abs();
        ensure((ga.omega_RN_B - gb.omega_RN_B).amax() <= rate_tolerance, || "omega_RN_B moved".into())?;
        ensure((ga.omega_BR_B - gb.omega_BR_B).amax() <= rate_tolerance + 4.0 * U * rate.amax(), || {
            "omega_BR_B moved".into()
        })?;
        ensure((a.sunAngleErr().unwrap() - b.sunAngleErr().unwrap()).abs() <= 32.0 * U, || "sunAngleErr moved".into())
    });
}

/// Rotating the whole problem (commanded axis, sun heading, body rate and search rate) by
/// R rotates σ_BR, ω_BR and ω_RN by R. Cases in or near the 180° branch are left out: its
/// axis is tied to the body axes b1, b2, so it does not rotate with the problem.
/// Verifies: SSP-ACC-5
#[test]
fn outputs_rotate_with_the_problem() {
    let strategy = (
        rotation(),
        valid_parameters(),
        unit_vector(),
        wide(200.0).prop_map(f64::abs),
        prop_oneof![Just(None), (0.0..2.0f64).prop_map(Some)],
        vector(wide(3.0)),
    );
    check("outputs_rotate_with_the_problem", GEOMETRY_CASES, strategy, |(r, p, s_hat, n, threshold, rate), tally| {
        let sun = s_hat * n;
        // minUnitMag either at 0 or a fraction of |s| either side of it, away from the switch.
        let minUnitMag = threshold.map_or(0.0, |f| f * n);
        if threshold.is_some_and(|f| (f - 1.0).abs() < 1e-9) {
            tally.record("skipped: near minUnitMag");
            return Ok(());
        }
        let p = Parameters { minUnitMag, ..p };
        let rotated_p = Parameters { sHatBdyCmd: r * p.sHatBdyCmd, omega_RN_B: r * p.omega_RN_B, ..p };
        let module = guidance::reset(&p).unwrap();
        let phi = angle(&sun, &p.sHatBdyCmd);
        let available = n > minUnitMag;
        if available && near_threshold(phi, p.smallAngle, 1e-12) {
            tally.record("skipped: near a branch threshold");
            return Ok(());
        }
        if available && PI - phi < p.smallAngle {
            tally.record("skipped: 180° branch");
            return Ok(());
        }
        let a = guidance::update(&module, &sun, &rate).expect("moderate inputs");
        let b = guidance::update(&guidance::reset(&rotated_p).unwrap(), &(r * sun), &(r * rate)).expect("moderate");
        tally.record(match (available, phi < p.smallAngle) {
            (false, _) => "rotated (no sun)",
            (true, true) => "rotated (aligned)",
            (true, false) => "rotated (eqs. 1-3)",
        });
        let rotate = |v: &Vector3<f64>| -> Vector3<f64> { r * v };
        let (ga, gb) = (&a.guidance, &b.guidance);
        let sigma_tolerance = 128.0 * U * (1.0 + 1.0 / phi.sin());
        let rate_scale = rate.amax() + p.sunAxisSpinRate.abs() + p.omega_RN_B.amax();
        ensure((rotate(&ga.sigma_BR) - gb.sigma_BR).amax() <= sigma_tolerance, || format!("σ {ga:?} vs {gb:?}"))?;
        ensure((rotate(&ga.omega_RN_B) - gb.omega_RN_B).amax() <= 64.0 * U * rate_scale, || "ω_RN".into())?;
        ensure((rotate(&ga.omega_BR_B) - gb.omega_BR_B).amax() <= 64.0 * U * rate_scale, || "ω_BR".into())?;
        let angles = (a.sunAngleErr(), b.sunAngleErr());
        ensure(
            match angles {
                (Some(x), Some(y)) => (x - y).abs() <= 64.0 * U,
                (None, None) => true,
                _ => false,
            },
            || format!("sunAngleErr {angles:?}"),
        )
    });
}

/// A unit vector perpendicular to `c`, from a random direction `d` not parallel to it.
fn perpendicular(c: &Vector3<f64>, d: &Vector3<f64>) -> Option<Vector3<f64>> {
    let p = d - c * c.dot(d);
    (p.norm() > 0.1).then(|| p.normalize())
}

/// The aligned and opposed branches switch exactly at smallAngle: a sun heading θ from ŝc
/// (or from −ŝc) is inside its branch when smallAngle is a hair above θ, and outside when
/// it is a hair below.
/// Verifies: SSP-BR-2, SSP-BR-3
#[test]
fn aligned_and_opposed_branches_switch_at_small_angle() {
    let strategy = (
        unit_vector(),
        0.1..100.0f64,
        unit_vector(),
        (-6.0..0.0f64).prop_map(|e| 10f64.powf(e)),
        wide(100.0).prop_map(f64::abs),
        any::<bool>(),
        any::<bool>(),
    );
    let tally = check(
        "aligned_and_opposed_branches_switch_at_small_angle",
        GEOMETRY_CASES,
        strategy,
        |(axis, norm, d, theta, n, opposed, inside), tally| {
            let Some(perp) = perpendicular(&axis, &d) else {
                tally.record("skipped: degenerate direction");
                return Ok(());
            };
            let base = if opposed { -axis } else { axis };
            let sun = (base * theta.cos() + perp * theta.sin()) * n;
            let smallAngle = theta * if inside { 1.0 + 1e-6 } else { 1.0 - 1e-6 };
            let p = Parameters { smallAngle, ..Parameters::new(axis * norm) };
            let module = guidance::reset(&p).unwrap();
            let u = guidance::update(&module, &sun, &Vector3::zeros()).expect("moderate inputs");
            let phi = if opposed { PI - theta } else { theta };
            let got = u.guidance.sigma_BR;
            let c = module.parameters().sHatBdyCmd;
            tally.record(match (opposed, inside) {
                (false, true) => "aligned: σ = 0",
                (false, false) => "just outside aligned: eq. (3)",
                (true, true) => "opposed: eHat180 axis",
                (true, false) => "just outside opposed: eq. (3)",
            });
            ensure((u.sunAngleErr().unwrap() - phi).abs() <= 1e-12, || "sunAngleErr".into())?;
            match (opposed, inside) {
                (false, true) => ensure(got == Vector3::zeros() && u.sunMnvrVec().is_none(), || format!("{got:?}")),
                (true, true) => {
                    let (e180, _) = memo_ehat180(&c);
                    let want = e180 * (phi / 4.0).tan();
                    ensure((got - want).amax() <= 1e-12, || format!("σ {got:?}, want {want:?}"))
                }
                (_, false) => {
                    let e = direction(&sun).cross(&c).normalize();
                    let want = e * (phi / 4.0).tan();
                    ensure((got - want).amax() <= 1e-12 / phi.sin(), || format!("σ {got:?}, want {want:?}"))
                }
            }
        },
    );
    for branch in
        ["aligned: σ = 0", "just outside aligned: eq. (3)", "opposed: eHat180 axis", "just outside opposed: eq. (3)"]
    {
        assert!(tally.count(branch) > 100, "{branch} reached only {} times", tally.count(branch));
    }
}

/// A sun heading exactly opposite an axis-aligned ŝc has no cross-product axis: it takes
/// the eHat180_B branch whatever smallAngle is, with |σ| = tan(π/4) = 1. For a general ŝc,
/// rounding leaves some perpendicular axis, still with |σ| = 1.
/// Verifies: SSP-BR-3
#[test]
fn exact_opposition_is_a_half_turn() {
    let strategy =
        (select(&[0usize, 1, 2][..]), any::<bool>(), unit_vector(), -3i32..60, prop_oneof![Just(0.0), 0.0..1.0f64]);
    check("exact_opposition_is_a_half_turn", GEOMETRY_CASES, strategy, |(axis, negative, general, j, sa), tally| {
        let sign = if negative { -1.0 } else { 1.0 };
        let aligned = Vector3::from_fn(|i, _| if i == axis { sign } else { 0.0 });
        for (c, exact) in [(aligned, true), (general, false)] {
            let p = Parameters { smallAngle: sa, ..Parameters::new(c * 2f64.powi(j)) };
            let module = guidance::reset(&p).unwrap();
            let sun = -p.sHatBdyCmd * 2f64.powi(-j);
            let g = guidance::update(&module, &sun, &Vector3::zeros()).expect("finite").guidance;
            tally.record(if exact { "exact: eHat180" } else { "rounded: some perpendicular axis" });
            ensure((g.sigma_BR.norm() - 1.0).abs() <= 8.0 * U, || format!("|σ| = {}", g.sigma_BR.norm()))?;
            ensure(g.sigma_BR.dot(&module.parameters().sHatBdyCmd).abs() <= 8.0 * U, || "σ not ⊥ ŝc".into())?;
            if exact {
                let (e180, _) = memo_ehat180(&c);
                ensure((g.sigma_BR - e180).amax() <= 4.0 * U, || format!("σ {:?}, want {e180:?}", g.sigma_BR))?;
            }
        }
        Ok(())
    });
}

/// Availability is `|s| > minUnitMag` on the true norm, exactly, for any magnitude: with
/// a sun heading whose norm is exact (one component, or (3, 4, 0)·2^k), minUnitMag = |s|
/// means no sun, and the double just below it means sun.
/// Verifies: SSP-BR-1, SSP-POL-4
#[test]
fn sun_availability_switches_exactly_at_min_unit_mag() {
    let strategy = (
        prop_oneof![
            any_bits().prop_filter("finite, non-zero", |x| x.is_finite() && *x != 0.0).prop_map(|x| (x, 0.0)),
            (-1074i32..1020).prop_map(|k| (times_power_of_two(3.0, k), times_power_of_two(4.0, k))),
        ],
        select(&[0usize, 1, 2][..]),
        any::<bool>(),
        any::<bool>(),
    );
    check(
        "sun_availability_switches_exactly_at_min_unit_mag",
        POLICY_CASES,
        strategy,
        |((a, b), axis, flip_a, flip_b), tally| {
            let mut sun = Vector3::zeros();
            sun[axis] = if flip_a { -a } else { a };
            sun[(axis + 1) % 3] = if flip_b { -b } else { b };
            let norm = if b == 0.0 { a.abs() } else { a / 3.0 * 5.0 };
            if a.abs() < f64::MIN_POSITIVE {
                tally.record("subnormal");
            }
            let params = Parameters { omega_RN_B: Vector3::new(0.0, 0.0, 0.1), ..Parameters::new(Vector3::z()) };
            let thresholds = [(norm, false), (norm.next_down(), true), (norm.next_up(), false)];
            for (minUnitMag, want) in thresholds.into_iter().filter(|(m, _)| m.is_finite()) {
                let module = guidance::reset(&Parameters { minUnitMag, ..params }).unwrap();
                let u = guidance::update(&module, &sun, &Vector3::zeros()).expect("finite");
                tally.record(if want { "sun" } else { "no sun" });
                ensure(u.sunAngleErr().is_some() == want, || format!("|s| = {norm:e}, minUnitMag = {minUnitMag:e}"))?;
            }
            Ok(())
        },
    );
}

/// Verifies: SSP-ACC-5
#[test]
fn rotation_strategy_gives_rotations() {
    let mut runner = runner(64);
    runner
        .run(&rotation(), |r: Matrix3<f64>| {
            ensure(
                (r.transpose() * r - Matrix3::identity()).amax() < 1e-14 && (r.determinant() - 1.0).abs() < 1e-14,
                || format!("{r:?}"),
            )
        })
        .unwrap();
}

/// The safe-mode rule (since 1.2.0) in the core and the Rust API: a sun heading with a NaN
/// or infinite component gives bit for bit the no-sun guidance of a heading too short to
/// use (§1.2.2: σ = 0, ω_R/N = the search rate, ω_B/R = ω_B/N − ω_R/N, dω_R/N = 0), marked
/// `SunHeading::NotFinite`, and leaves the telemetry as it was; the body rate is still
/// checked first, and an overflowing no-sun rate error is still refused.
/// Verifies: SSP-SM-1, SSP-SM-2, SSP-SM-3
#[test]
fn nonfinite_sun_heading_gives_the_no_sun_guidance() {
    let parameters =
        Parameters { omega_RN_B: Vector3::new(0.0, 0.0, 0.1), minUnitMag: 0.1, ..Parameters::new(Vector3::z()) };
    let module = guidance::reset(&parameters).unwrap();
    let rate = Vector3::new(0.01, 0.5, -0.2);
    let short = guidance::update(&module, &Vector3::new(0.05, 0.0, 0.0), &rate).unwrap();
    assert_eq!(short.sun, SunHeading::BelowMinUnitMag);
    assert_eq!(short.guidance.sigma_BR, Vector3::zeros());
    assert_eq!(short.guidance.omega_RN_B, parameters.omega_RN_B);
    assert_eq!(short.guidance.omega_BR_B, rate - parameters.omega_RN_B);
    assert_eq!(short.guidance.domega_RN_B, Vector3::zeros());
    let mut api = SunSafePoint::new(parameters).unwrap();
    let good = api.update(&Vector3::x(), &rate).unwrap();
    assert_eq!(good.sun, SunHeading::Used);
    let telemetry = api_state(&api);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for component in 0..3 {
            // Large and tiny headings go through the scaled path, ordinary ones not.
            for size in [1.0, 1e-200, 1e200] {
                let mut sun = Vector3::x() * size;
                sun[component] = bad;
                let u = guidance::update(&module, &sun, &rate).unwrap();
                assert_eq!(u.sun, SunHeading::NotFinite);
                assert_eq!(guidance_bits(&u.guidance), guidance_bits(&short.guidance), "{sun:?}");
                assert_eq!((u.sunAngleErr(), u.sunMnvrVec()), (None, None));
                let out = api.update(&sun, &rate).unwrap();
                assert_eq!(
                    (guidance_bits(&out.guidance), out.sun),
                    (guidance_bits(&short.guidance), SunHeading::NotFinite)
                );
                assert_eq!(api_state(&api), telemetry, "the telemetry changed");
                let mut nan_rate = rate;
                nan_rate[component] = bad;
                assert_eq!(guidance::update(&module, &sun, &nan_rate), Err(UpdateError::BodyRate));
                assert_eq!(api.update(&sun, &nan_rate), Err(UpdateError::BodyRate));
            }
        }
    }
    let overflowing =
        guidance::reset(&Parameters { omega_RN_B: Vector3::new(-f64::MAX, 0.0, 0.0), ..Parameters::new(Vector3::z()) })
            .unwrap();
    let nan = Vector3::new(f64::NAN, 0.0, 0.0);
    assert_eq!(guidance::update(&overflowing, &nan, &Vector3::new(f64::MAX, 0.0, 0.0)), Err(UpdateError::Output));
    assert!(!SunHeading::NotFinite.is_used() && !SunHeading::BelowMinUnitMag.is_used() && SunHeading::Used.is_used());
}
