//! Shared by the property tests: value strategies over whole `f64` bit patterns, the input
//! policy (docs/input-policy.md) restated independently of the library, reference geometry computed
//! without the library's numerics, and a tally that reports how many cases ran and what
//! each call returned.

#![allow(dead_code, non_snake_case)]

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::Write;
// The core crate, as the including test names it (`sunsafepoint` in tests/policy_core.rs,
// `sunsafepoint_core` in capi/ffi/tests/policy_c_abi.rs).
use crate::core_crate::guidance::{Parameters, ResetError};

/// Unit roundoff of `f64`.
pub const U: f64 = f64::EPSILON / 2.0;

/// The fixed proptest seed: "SSPR" in ASCII.
const DEFAULT_SEED: u64 = 0x5353_5052;

/// Cases per property: a few thousand, fixed so every run does the same amount of work,
/// from a fixed seed so every run draws the same cases (a failure in CI replays locally).
/// `PROPTEST_CASES` raises the count and `PROPTEST_RNG_SEED` picks other cases for a longer
/// local run.
pub fn runner(default_cases: u32) -> TestRunner {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default_cases);
    let seed = std::env::var("PROPTEST_RNG_SEED").ok().and_then(|v| v.parse().ok()).unwrap_or(DEFAULT_SEED);
    TestRunner::new(Config { cases, failure_persistence: None, rng_seed: RngSeed::Fixed(seed), ..Config::default() })
}

/// Any `f64` bit pattern: NaNs of every payload, both infinities, subnormals, both zeros.
pub fn any_bits() -> BoxedStrategy<f64> {
    any::<u64>().prop_map(f64::from_bits).boxed()
}

/// The values at the policy's edges.
pub const EDGE_VALUES: [f64; 24] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    0.1,
    f64::from_bits(0.1f64.to_bits() - 1), // the double just below 0.1
    -0.1,
    std::f64::consts::PI,
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    f64::MIN_POSITIVE / 2.0, // subnormal
    5e-324,                  // smallest subnormal
    -5e-324,
    1e-300,
    1e300,
    1e155,
];

/// Bit patterns mixed with edge values and ordinary numbers, so that every refusal and
/// every branch is reached often, including components that coincide exactly.
pub fn edgy() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => any_bits(),
        2 => select(&EDGE_VALUES[..]),
        2 => -4.0..4.0f64,
        1 => select(&[-1.0, 0.0, 1.0][..]),
    ]
    .boxed()
}

pub fn vector(component: BoxedStrategy<f64>) -> BoxedStrategy<Vector3<f64>> {
    [component.clone(), component.clone(), component].prop_map(Vector3::from).boxed()
}

/// Parameters with every field drawn from `component`.
pub fn parameters(component: BoxedStrategy<f64>) -> BoxedStrategy<Parameters> {
    (vector(component.clone()), component.clone(), component.clone(), vector(component.clone()), component)
        .prop_map(|(sHatBdyCmd, minUnitMag, smallAngle, omega_RN_B, sunAxisSpinRate)| Parameters {
            sHatBdyCmd,
            minUnitMag,
            smallAngle,
            omega_RN_B,
            sunAxisSpinRate,
        })
        .boxed()
}

/// Parameters drawn as [`parameters`] does, but with the two thresholds' signs cleared, so
/// that most reach an update (NaN thresholds are still refused).
pub fn mostly_valid_parameters(component: BoxedStrategy<f64>) -> BoxedStrategy<Parameters> {
    parameters(component)
        .prop_map(|p| Parameters { minUnitMag: p.minUnitMag.abs(), smallAngle: p.smallAngle.abs(), ..p })
        .boxed()
}

/// A number whose decimal exponent is spread evenly over `[-e, e]`, of either sign.
pub fn wide(e: f64) -> BoxedStrategy<f64> {
    (-e..e, 1.0..10.0f64, any::<bool>())
        .prop_map(|(exponent, mantissa, negative)| {
            let x = mantissa * 10f64.powf(exponent.floor());
            if negative {
                -x
            } else {
                x
            }
        })
        .boxed()
}

/// A uniformly distributed unit vector (Archimedes: z uniform on [-1, 1]).
pub fn unit_vector() -> BoxedStrategy<Vector3<f64>> {
    (-1.0..=1.0f64, 0.0..std::f64::consts::TAU)
        .prop_map(|(z, phi)| {
            let r = (1.0 - z * z).sqrt();
            Vector3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .boxed()
}

/// A uniformly distributed rotation matrix, from a uniform unit quaternion (Shoemake).
pub fn rotation() -> BoxedStrategy<Matrix3<f64>> {
    (0.0..=1.0f64, 0.0..std::f64::consts::TAU, 0.0..std::f64::consts::TAU)
        .prop_map(|(u, a, b)| {
            let (p, q) = ((1.0 - u).sqrt(), u.sqrt());
            let [w, x, y, z] = [p * a.sin(), p * a.cos(), q * b.sin(), q * b.cos()];
            Matrix3::new(
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - w * z),
                2.0 * (x * z + w * y),
                2.0 * (x * y + w * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - w * x),
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                1.0 - 2.0 * (x * x + y * y),
            )
        })
        .boxed()
}

pub fn finite(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

pub fn bits(v: &Vector3<f64>) -> [u64; 3] {
    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
}

/// |v| without over- or underflow (a few ulps; infinite only where |v| exceeds f64::MAX).
pub fn robust_norm(v: &Vector3<f64>) -> f64 {
    let m = v.amax();
    if m == 0.0 {
        0.0
    } else {
        m * (v / m).norm()
    }
}

/// v/|v| for a finite non-zero v, whatever its magnitude.
pub fn direction(v: &Vector3<f64>) -> Vector3<f64> {
    let w = v / v.amax();
    w / w.norm()
}

/// Whether |σ| ≤ 1 as a caller evaluates it (√(σ·σ) in f64), and Σ σᵢ² of the stored
/// doubles, evaluated in double-double arithmetic (error about 1e-32), within rounding of 1.
pub fn sigma_within_unit_ball(v: &Vector3<f64>) -> bool {
    let (mut hi, mut lo) = (0.0f64, 0.0f64);
    for &x in v.iter() {
        let p = x * x;
        let e = x.mul_add(x, -p);
        let s = hi + p;
        let b = s - hi;
        lo += (hi - (s - b)) + (p - b) + e;
        hi = s;
    }
    v.norm() <= 1.0 && hi + lo <= 1.0 + 4.0 * U
}

/// Memo eqs. (8)-(9) for a unit commanded axis, evaluated literally. The second value is
/// false where |ŝc × b1| is too close to the 0.1 switch for the choice to be certain.
pub fn memo_ehat180(c: &Vector3<f64>) -> (Vector3<f64>, bool) {
    let with_b1 = c.cross(&Vector3::x());
    let certain = (with_b1.norm() - 0.1).abs() > 1e-14;
    let e = if with_b1.norm() < 0.1 { c.cross(&Vector3::y()) } else { with_b1 };
    (e / e.norm(), certain)
}

/// The memo's Φ between two directions, as atan2 of the unit vectors' cross and dot
/// products: absolute error a few ulps over [0, π].
pub fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let (a, b) = (direction(a), direction(b));
    a.cross(&b).norm().atan2(a.dot(&b))
}

/// What `reset` may return for these parameters under the input policy (docs/input-policy.md): the one
/// verdict, or two where |sHatBdyCmd| lies within rounding of the 0.1 limit.
pub fn reset_verdicts(p: &Parameters) -> Vec<Result<(), ResetError>> {
    let threshold_ok = |x: f64| x.is_finite() && x >= 0.0;
    let tuning = if threshold_ok(p.minUnitMag)
        && threshold_ok(p.smallAngle)
        && finite(&p.omega_RN_B)
        && p.sunAxisSpinRate.is_finite()
    {
        Ok(())
    } else {
        Err(ResetError::Parameter)
    };
    if !finite(&p.sHatBdyCmd) {
        return vec![Err(ResetError::CommandedAxis)];
    }
    let norm = robust_norm(&p.sHatBdyCmd);
    if (norm - 0.1).abs() <= 4.0 * U * 0.1 {
        vec![Err(ResetError::CommandedAxis), tuning]
    } else if norm < 0.1 {
        vec![Err(ResetError::CommandedAxis)]
    } else {
        vec![tuning]
    }
}

/// Whether the sun heading counts as available (`|s| > minUnitMag` on the true norm), or
/// `None` where |s| is within rounding of the threshold.
pub fn sun_available(sun: &Vector3<f64>, minUnitMag: f64) -> Option<bool> {
    let n = robust_norm(sun);
    if (n - minUnitMag).abs() <= 4.0 * U * minUnitMag {
        None
    } else {
        Some(n > minUnitMag)
    }
}

/// Whether `a − b`, with |b| at most `b_bound` (and a few ulps), can overflow in some
/// component: the only way a finite problem may be refused as a non-finite output.
pub fn rate_error_may_overflow(a: &Vector3<f64>, b_bound: f64) -> bool {
    a.iter().any(|x| x.abs() + b_bound * (1.0 + 8.0 * U) >= f64::MAX * (1.0 - 8.0 * U))
}

pub fn ensure(condition: bool, message: impl FnOnce() -> String) -> Result<(), TestCaseError> {
    if condition {
        Ok(())
    } else {
        Err(TestCaseError::fail(message()))
    }
}

/// Counts the cases a property ran and what the calls returned, and prints them when the
/// property is done. The line is written to the process's stderr directly, past the test
/// harness's output capture, so the figures show in every `cargo test` run.
pub struct Tally {
    name: &'static str,
    cases: RefCell<u64>,
    outcomes: RefCell<BTreeMap<String, u64>>,
}

impl Tally {
    pub fn new(name: &'static str) -> Self {
        Tally { name, cases: RefCell::new(0), outcomes: RefCell::new(BTreeMap::new()) }
    }

    pub fn case(&self) {
        *self.cases.borrow_mut() += 1;
    }

    pub fn record(&self, outcome: impl Into<String>) {
        *self.outcomes.borrow_mut().entry(outcome.into()).or_insert(0) += 1;
    }

    pub fn count(&self, outcome: &str) -> u64 {
        self.outcomes.borrow().get(outcome).copied().unwrap_or(0)
    }

    pub fn report(&self) {
        let outcomes: Vec<String> = self.outcomes.borrow().iter().map(|(k, v)| format!("{k}: {v}")).collect();
        let line = format!("property {}: {} cases; {}\n", self.name, self.cases.borrow(), outcomes.join(", "));
        let _ = std::io::stderr().write_all(line.as_bytes());
    }
}

/// Runs `test` over `strategy`, counting cases in a tally, and prints the tally.
pub fn check<S: Strategy>(
    name: &'static str,
    cases: u32,
    strategy: S,
    test: impl Fn(S::Value, &Tally) -> Result<(), TestCaseError>,
) -> Tally
where
    S::Value: std::fmt::Debug,
{
    let tally = Tally::new(name);
    let result = runner(cases).run(&strategy, |value| {
        tally.case();
        test(value, &tally)
    });
    tally.report();
    if let Err(error) = result {
        panic!("property {name} failed: {error:?}");
    }
    tally
}
