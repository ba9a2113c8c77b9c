//! Property tests of the input policy through the C ABI: `SunSafePoint_reset`,
//! `SunSafePoint_update` and `SunSafePoint_updateNav` called with raw pointers, NULL
//! included, on configs and messages whose every field is an arbitrary bit pattern, in
//! sequences of resets, updates and in-place edits of the config (as C callers can make).
//!
//! Statuses are predicted from the input policy (docs/input-policy.md) (see `common::reset_verdicts`), and the
//! outputs of written updates (status 0, and since 1.2.0 status 5, the no-sun guidance for a
//! sun heading that is not finite) must equal the Rust core's bit for bit; every other
//! status must leave the output message and the config untouched. Each property prints
//! how many cases and calls it ran and which statuses the calls returned.

#![allow(non_snake_case)]

/// The core crate, as the property helpers shared with tests/policy_core.rs name it.
mod core_crate {
    pub use sunsafepoint_core::guidance;
}
#[path = "../../../tests/common/mod.rs"]
mod common;

use common::*;
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::ptr;
use sunsafepoint_core::guidance::{self, Module, ResetError, SunHeading, UpdateError};
use sunsafepoint_ffi::ffi::*;
use sunsafepoint_ffi::{
    AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload, SunSafePointConfig, SUNSAFEPOINT_RESET_DONE,
};

const CASES: u32 = 4096;

fn status_name(status: i32) -> &'static str {
    match status {
        SUNSAFEPOINT_STATUS_OK => "OK",
        SUNSAFEPOINT_STATUS_NULL_POINTER => "NULL_POINTER",
        SUNSAFEPOINT_STATUS_NOT_RESET => "NOT_RESET",
        SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS => "INVALID_COMMANDED_AXIS",
        SUNSAFEPOINT_STATUS_INVALID_PARAMETER => "INVALID_PARAMETER",
        SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR => "NONFINITE_SUN_VECTOR",
        SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE => "NONFINITE_BODY_RATE",
        SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT => "NONFINITE_OUTPUT",
        SUNSAFEPOINT_STATUS_MISALIGNED_POINTER => "MISALIGNED_POINTER",
        _ => "an undocumented status",
    }
}

fn reset_status(verdict: Result<(), ResetError>) -> i32 {
    match verdict {
        Ok(()) => SUNSAFEPOINT_STATUS_OK,
        Err(ResetError::CommandedAxis) => SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS,
        Err(ResetError::Parameter) => SUNSAFEPOINT_STATUS_INVALID_PARAMETER,
    }
}

/// The config's fields in declaration order (16 doubles, then `resetState`).
const CONFIG_FIELDS: usize = 17;
/// `sunAngleErr` and `sunMnvrVec`: what an accepted update may change in the config.
fn telemetry_fields() -> std::ops::Range<usize> {
    12..16
}

fn config_fields(c: &mut SunSafePointConfig) -> [&mut f64; 16] {
    let [a0, a1, a2] = &mut c.sHatBdyCmd;
    let [r0, r1, r2] = &mut c.omega_RN_B;
    let [e0, e1, e2] = &mut c.eHat180_B;
    let [m0, m1, m2] = &mut c.sunMnvrVec;
    [
        a0,
        a1,
        a2,
        &mut c.minUnitMag,
        &mut c.smallAngle,
        r0,
        r1,
        r2,
        &mut c.sunAxisSpinRate,
        e0,
        e1,
        e2,
        &mut c.sunAngleErr,
        m0,
        m1,
        m2,
    ]
}

fn config_bits(c: &SunSafePointConfig) -> [u64; CONFIG_FIELDS] {
    let mut copy = *c;
    let mut out = [0; CONFIG_FIELDS];
    for (o, f) in out.iter_mut().zip(config_fields(&mut copy)) {
        *o = f.to_bits();
    }
    out[16] = c.resetState as u64;
    out
}

fn config_from(values: [f64; 16], resetState: u32) -> SunSafePointConfig {
    let mut c = SunSafePointConfig { resetState, ..Default::default() };
    for (f, v) in config_fields(&mut c).into_iter().zip(values) {
        *f = v;
    }
    c
}

fn message_bits(m: &AttGuidMsgPayload) -> Vec<u64> {
    [m.sigma_BR, m.omega_BR_B, m.omega_RN_B, m.domega_RN_B].iter().flatten().map(|x| x.to_bits()).collect()
}

fn nav(v: [f64; 10]) -> NavAttMsgPayload {
    NavAttMsgPayload {
        timeTag: v[0],
        sigma_BN: [v[1], v[2], v[3]],
        omega_BN_B: [v[4], v[5], v[6]],
        vehSunPntBdy: [v[7], v[8], v[9]],
    }
}

fn imu(v: [f64; 12]) -> IMUSensorBodyMsgPayload {
    IMUSensorBodyMsgPayload {
        DVFrameBody: [v[0], v[1], v[2]],
        AccelBody: [v[3], v[4], v[5]],
        DRFrameBody: [v[6], v[7], v[8]],
        AngVelBody: [v[9], v[10], v[11]],
    }
}

fn att(v: [f64; 12]) -> AttGuidMsgPayload {
    AttGuidMsgPayload {
        sigma_BR: [v[0], v[1], v[2]],
        omega_BR_B: [v[3], v[4], v[5]],
        omega_RN_B: [v[6], v[7], v[8]],
        domega_RN_B: [v[9], v[10], v[11]],
    }
}

// Steps are generated and consumed one at a time; boxing the large variant buys nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
enum Step {
    Reset {
        null_config: bool,
    },
    Update {
        sun: NavAttMsgPayload,
        imu: IMUSensorBodyMsgPayload,
        nav: NavAttMsgPayload,
        /// What the output message holds before the call (arbitrary bits).
        out: AttGuidMsgPayload,
        through_nav: bool,
        /// NULL instead of: config, sun message, rate message, output message.
        nulls: [bool; 4],
    },
    /// An in-place edit of one config field between calls.
    Edit {
        field: usize,
        value: f64,
    },
}

fn step(component: BoxedStrategy<f64>) -> BoxedStrategy<Step> {
    let null = || prop::bool::weighted(0.08);
    let update = (
        prop::array::uniform10(component.clone()),
        prop::array::uniform12(component.clone()),
        prop::array::uniform10(component.clone()),
        prop::array::uniform12(any_bits()),
        any::<bool>(),
        [null(), null(), null(), null()],
    )
        .prop_map(|(sun, i, n, out, through_nav, nulls)| Step::Update {
            sun: nav(sun),
            imu: imu(i),
            nav: nav(n),
            out: att(out),
            through_nav,
            nulls,
        });
    prop_oneof![
        2 => null().prop_map(|null_config| Step::Reset { null_config }),
        6 => update,
        1 => (0..CONFIG_FIELDS, component).prop_map(|(field, value)| Step::Edit { field, value }),
    ]
    .boxed()
}

/// A config of arbitrary fields (occasionally claiming to be reset already), then a
/// sequence that starts with a reset most of the time.
fn case(component: BoxedStrategy<f64>) -> impl Strategy<Value = (SunSafePointConfig, Vec<Step>)> {
    let reset_state = prop_oneof![4 => any::<u32>(), 1 => Just(SUNSAFEPOINT_RESET_DONE)];
    (
        prop::array::uniform16(component.clone()),
        reset_state,
        prop::bool::weighted(0.85),
        prop::collection::vec(step(component), 1..6),
    )
        .prop_map(|(values, reset_state, starts_with_reset, mut steps)| {
            if starts_with_reset {
                steps.insert(0, Step::Reset { null_config: false });
            }
            (config_from(values, reset_state), steps)
        })
}

/// What the test knows about the config between calls.
enum Model {
    /// `resetState` is not `SUNSAFEPOINT_RESET_DONE`: updates must return NOT_RESET.
    NotReset,
    /// The last reset succeeded with this module state and nothing has been edited since.
    Reset(Module),
    /// A parameter edited in place after a reset, without another reset: the outputs are
    /// no longer the core's for known parameters, but the policy's invariants still hold.
    Edited,
    /// A field the module owns (`eHat180_B`, `resetState`) written by the caller: statuses
    /// and "nothing written on refusal" are still checked, the outputs are not.
    Forged,
}

fn run_sequence((mut config, steps): (SunSafePointConfig, Vec<Step>), tally: &Tally) -> Result<(), TestCaseError> {
    let mut model = if config.resetState == SUNSAFEPOINT_RESET_DONE { Model::Forged } else { Model::NotReset };
    for step in steps {
        match step {
            Step::Reset { null_config } => {
                if null_config {
                    // SAFETY: NULL is a documented argument.
                    let status = unsafe { SunSafePoint_reset(ptr::null_mut(), 0) };
                    tally.record(format!("reset {}", status_name(status)));
                    ensure(status == SUNSAFEPOINT_STATUS_NULL_POINTER, || format!("reset(NULL) gave {status}"))?;
                    continue;
                }
                let before = config;
                let parameters = sunsafepoint_core::guidance::Parameters {
                    sHatBdyCmd: Vector3::from(before.sHatBdyCmd),
                    minUnitMag: before.minUnitMag,
                    smallAngle: before.smallAngle,
                    omega_RN_B: Vector3::from(before.omega_RN_B),
                    sunAxisSpinRate: before.sunAxisSpinRate,
                };
                // SAFETY: a valid, exclusively borrowed config.
                let status = unsafe { SunSafePoint_reset(&mut config, 0) };
                tally.record(format!("reset {}", status_name(status)));
                let allowed: Vec<i32> = reset_verdicts(&parameters).into_iter().map(reset_status).collect();
                ensure(allowed.contains(&status), || format!("reset gave {status}, the policy allows {allowed:?}"))?;
                let (was, now) = (config_bits(&before), config_bits(&config));
                if status != SUNSAFEPOINT_STATUS_OK {
                    ensure(was[..16] == now[..16], || "a failed reset changed more than resetState".into())?;
                    ensure(config.resetState != SUNSAFEPOINT_RESET_DONE, || {
                        "a failed reset left the config usable".into()
                    })?;
                    model = Model::NotReset;
                    continue;
                }
                let module = guidance::reset(&parameters).expect("the core accepts what the C ABI accepts");
                ensure(config.resetState == SUNSAFEPOINT_RESET_DONE, || "reset did not mark the config".into())?;
                ensure(
                    bits(&Vector3::from(config.sHatBdyCmd)) == bits(&module.parameters().sHatBdyCmd)
                        && bits(&Vector3::from(config.eHat180_B)) == bits(&module.eHat180_B()),
                    || "reset stored a different state than the core derived".into(),
                )?;
                ensure(was[3..9] == now[3..9] && was[12..16] == now[12..16], || {
                    "reset changed a parameter or telemetry field".into()
                })?;
                model = Model::Reset(module);
            }
            Step::Edit { field, value } => {
                if field == 16 {
                    config.resetState = value.to_bits() as u32;
                } else {
                    *config_fields(&mut config)[field] = value;
                }
                model = match (field, model) {
                    (_, _) if config.resetState != SUNSAFEPOINT_RESET_DONE => Model::NotReset,
                    (12..=15, unchanged) => unchanged,
                    (0..=8, Model::Reset(_) | Model::Edited) => Model::Edited,
                    (16, Model::Reset(module)) => Model::Reset(module),
                    (16, Model::Edited) => Model::Edited,
                    _ => Model::Forged,
                };
            }
            Step::Update { sun, imu, nav, mut out, through_nav, nulls } => {
                let (config_before, out_before) = (config_bits(&config), message_bits(&out));
                let c: *mut SunSafePointConfig = if nulls[0] { ptr::null_mut() } else { &mut config };
                let s: *const NavAttMsgPayload = if nulls[1] { ptr::null() } else { &sun };
                let o: *mut AttGuidMsgPayload = if nulls[3] { ptr::null_mut() } else { &mut out };
                // SAFETY: each pointer is NULL or points to a live, exclusively used value.
                let status = unsafe {
                    if through_nav {
                        SunSafePoint_updateNav(c, 0, s, if nulls[2] { ptr::null() } else { &nav }, o)
                    } else {
                        SunSafePoint_update(c, 0, s, if nulls[2] { ptr::null() } else { &imu }, o)
                    }
                };
                tally.record(format!("update {}", status_name(status)));
                let rate = Vector3::from(if through_nav { nav.omega_BN_B } else { imu.AngVelBody });
                let sun_vector = Vector3::from(sun.vehSunPntBdy);
                let config_after = config_bits(&config);

                // The rule of the header: 0 and NONFINITE_SUN_VECTOR wrote the output, no other.
                let written = [SUNSAFEPOINT_STATUS_OK, SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR].contains(&status);
                if !written {
                    ensure(config_after == config_before, || format!("status {status} changed the config"))?;
                    ensure(message_bits(&out) == out_before, || format!("status {status} wrote the output"))?;
                } else if !matches!(model, Model::Forged) {
                    let g = &out;
                    let all = message_bits(g).into_iter().map(f64::from_bits).all(f64::is_finite);
                    ensure(all, || format!("status {status} with a non-finite output {g:?}"))?;
                    ensure(sigma_within_unit_ball(&Vector3::from(g.sigma_BR)), || format!("|σ| > 1: {g:?}"))?;
                    ensure(g.domega_RN_B == [0.0; 3], || "domega_RN_B not zero".into())?;
                    ensure((0..12).chain(16..17).all(|i| config_after[i] == config_before[i]), || {
                        "an update changed the config outside the telemetry".into()
                    })?;
                    ensure(
                        telemetry_fields().all(|i| {
                            config_after[i] == config_before[i] || f64::from_bits(config_after[i]).is_finite()
                        }),
                        || "an update stored non-finite telemetry".into(),
                    )?;
                }

                // The statuses the policy names, in the order docs/input-policy.md gives them.
                let expected = if nulls.iter().any(|&n| n) {
                    Some(SUNSAFEPOINT_STATUS_NULL_POINTER)
                } else if matches!(model, Model::NotReset) {
                    Some(SUNSAFEPOINT_STATUS_NOT_RESET)
                } else if !finite(&rate) {
                    // Whatever the sun heading: the rate check wins over a non-finite heading.
                    Some(SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE)
                } else {
                    None
                };
                // A config edited in place since its reset may also be refused as such.
                let edited = matches!(model, Model::Edited | Model::Forged);
                let refused_as_edited = edited
                    && [SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS, SUNSAFEPOINT_STATUS_INVALID_PARAMETER]
                        .contains(&status)
                    && !matches!(expected, Some(SUNSAFEPOINT_STATUS_NULL_POINTER | SUNSAFEPOINT_STATUS_NOT_RESET));
                match (expected, &model) {
                    _ if refused_as_edited => {}
                    (Some(want), _) => ensure(status == want, || format!("status {status}, the policy says {want}"))?,
                    (None, Model::Reset(module)) => {
                        // The C ABI and the core agree to the bit.
                        match guidance::update(module, &sun_vector, &rate) {
                            Ok(u) => {
                                let g = &u.guidance;
                                let want = if u.sun == SunHeading::NotFinite {
                                    SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR
                                } else {
                                    SUNSAFEPOINT_STATUS_OK
                                };
                                ensure(status == want, || format!("status {status}, the core gives {:?}", u.sun))?;
                                ensure((u.sun == SunHeading::NotFinite) != finite(&sun_vector), || {
                                    "a finite sun heading marked not finite, or the reverse".into()
                                })?;
                                ensure(
                                    out.sigma_BR.map(f64::to_bits) == bits(&g.sigma_BR)
                                        && out.omega_BR_B.map(f64::to_bits) == bits(&g.omega_BR_B)
                                        && out.omega_RN_B.map(f64::to_bits) == bits(&g.omega_RN_B),
                                    || "the output message differs from the core's guidance".into(),
                                )?;
                                let angle = u.sunAngleErr().map_or(config_before[12], f64::to_bits);
                                let axis =
                                    u.sunMnvrVec().map_or(config_before[13..16].try_into().unwrap(), |v| bits(&v));
                                ensure(config_after[12] == angle && config_after[13..16] == axis, || {
                                    "telemetry differs from the core's".into()
                                })?;
                            }
                            Err(UpdateError::Output) => ensure(status == SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT, || {
                                format!("status {status}, the core refuses the output as non-finite")
                            })?,
                            Err(e) => {
                                return Err(TestCaseError::fail(format!("the core refused a finite rate: {e:?}")))
                            }
                        }
                    }
                    (None, _) => ensure(
                        [
                            SUNSAFEPOINT_STATUS_OK,
                            SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR,
                            SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT,
                        ]
                        .contains(&status)
                            && (status != SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR || !finite(&sun_vector)),
                        || format!("status {status} for a finite rate on an edited or forged config"),
                    )?,
                }
            }
        }
    }
    Ok(())
}

/// Verifies: SSP-RST-2, SSP-RST-3, SSP-RST-4, SSP-TLM-1, SSP-TLM-2, SSP-POL-1, SSP-POL-2, SSP-POL-3, SSP-ABI-5, SSP-DET-4
#[test]
fn c_abi_policy_on_arbitrary_bit_patterns() {
    let tally = check("c_abi_policy_on_arbitrary_bit_patterns", CASES, case(any_bits()), run_sequence);
    assert!(tally.count("update NULL_POINTER") > 0 && tally.count("update NOT_RESET") > 0);
}

/// Verifies: SSP-RST-1, SSP-RST-2, SSP-RST-4, SSP-POL-1, SSP-POL-2
#[test]
fn c_abi_policy_on_edge_values() {
    let tally = check("c_abi_policy_on_edge_values", CASES, case(edgy()), run_sequence);
    // An overflowing result needs two near-maximal values of opposite sign in one component,
    // too rare here to require; c_tests/memo/check8_bad_input.c forces it, and every status 7
    // drawn here is still checked against the core above.
    for status in [
        "reset OK",
        "reset NULL_POINTER",
        "reset INVALID_COMMANDED_AXIS",
        "reset INVALID_PARAMETER",
        "update OK",
        "update NULL_POINTER",
        "update NOT_RESET",
        "update NONFINITE_SUN_VECTOR",
        "update NONFINITE_BODY_RATE",
    ] {
        assert!(tally.count(status) > 0, "no call returned {status}");
    }
}

/// A failed reset leaves a config that was usable unusable: every later update, however
/// good its inputs, returns NOT_RESET and writes nothing, until a reset succeeds.
/// Verifies: SSP-RST-3
#[test]
fn failed_reset_makes_the_config_unusable_until_a_good_reset() {
    let bad = prop_oneof![
        any_bits().prop_filter("NaN or negative", |x| x.is_nan() || *x < 0.0).prop_map(|x| (3usize, x)),
        // All exponent bits set: an infinity or a NaN of any payload.
        any::<u64>().prop_map(|b| (8usize, f64::from_bits(b | 0x7ff0_0000_0000_0000))),
        (-0.05..0.05f64).prop_map(|x| (0usize, x)),
    ];
    let strategy = (bad, prop::collection::vec((unit_vector(), unit_vector(), any::<bool>()), 1..8));
    check(
        "failed_reset_makes_the_config_unusable_until_a_good_reset",
        CASES,
        strategy,
        |((field, value), updates), tally| {
            let mut config = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], ..Default::default() };
            // SAFETY: a valid, exclusively borrowed config, here and below.
            ensure(unsafe { SunSafePoint_reset(&mut config, 0) } == SUNSAFEPOINT_STATUS_OK, || "good reset".into())?;
            if field == 0 {
                config.sHatBdyCmd = [value, 0.0, 0.0];
            } else {
                *config_fields(&mut config)[field] = value;
            }
            let status = unsafe { SunSafePoint_reset(&mut config, 0) };
            tally.record(format!("bad reset {}", status_name(status)));
            ensure(status != SUNSAFEPOINT_STATUS_OK, || "a bad config was accepted".into())?;
            for (s, w, through_nav) in &updates {
                let sun = NavAttMsgPayload { vehSunPntBdy: (*s).into(), ..Default::default() };
                let rate = NavAttMsgPayload { omega_BN_B: (*w * 0.1).into(), ..Default::default() };
                let imu = IMUSensorBodyMsgPayload { AngVelBody: rate.omega_BN_B, ..Default::default() };
                let mut out = att([f64::NAN; 12]);
                let before = config_bits(&config);
                let status = unsafe {
                    if *through_nav {
                        SunSafePoint_updateNav(&mut config, 0, &sun, &rate, &mut out)
                    } else {
                        SunSafePoint_update(&mut config, 0, &sun, &imu, &mut out)
                    }
                };
                tally.record(format!("later update {}", status_name(status)));
                ensure(status == SUNSAFEPOINT_STATUS_NOT_RESET, || {
                    format!("update after a failed reset gave {status}")
                })?;
                ensure(
                    config_bits(&config) == before && message_bits(&out) == message_bits(&att([f64::NAN; 12])),
                    || "an update after a failed reset wrote something".into(),
                )?;
            }
            config = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], ..config };
            *config_fields(&mut config)[field] = 0.0;
            let status = unsafe { SunSafePoint_reset(&mut config, 0) };
            ensure(status == SUNSAFEPOINT_STATUS_OK, || format!("a good reset after a bad one gave {status}"))
        },
    );
}

/// Configs share nothing: the same sequences give the same statuses and outputs bit for
/// bit whether each config runs alone, or all run at once on their own threads.
/// Verifies: SSP-DET-3, SSP-DET-4
#[test]
fn configs_are_independent_across_threads() {
    const THREADS: usize = 4;
    let parameters =
        (unit_vector(), 0.0..0.5f64, 0.0..0.1f64, [-0.1..0.1f64, -0.1..0.1f64, -0.1..0.1f64], -0.1..0.1f64);
    let inputs = prop::collection::vec((vector(edgy()), vector(edgy())), 64);
    let strategy = prop::collection::vec((parameters, inputs), THREADS);
    check("configs_are_independent_across_threads", 64, strategy, |runs, tally| {
        type Run = ((Vector3<f64>, f64, f64, [f64; 3], f64), Vec<(Vector3<f64>, Vector3<f64>)>);
        let run = |((axis, minUnitMag, smallAngle, omega_RN_B, sunAxisSpinRate), inputs): &Run| {
            let mut config = SunSafePointConfig {
                sHatBdyCmd: (*axis).into(),
                minUnitMag: *minUnitMag,
                smallAngle: *smallAngle,
                omega_RN_B: *omega_RN_B,
                sunAxisSpinRate: *sunAxisSpinRate,
                ..Default::default()
            };
            // SAFETY: a valid config owned by this closure, and local messages.
            let mut record = vec![unsafe { SunSafePoint_reset(&mut config, 0) } as u64];
            for (s, w) in inputs {
                let sun = NavAttMsgPayload { vehSunPntBdy: (*s).into(), ..Default::default() };
                let rate = NavAttMsgPayload { omega_BN_B: (*w).into(), ..Default::default() };
                let mut out = AttGuidMsgPayload::default();
                record.push(unsafe { SunSafePoint_updateNav(&mut config, 0, &sun, &rate, &mut out) } as u64);
                record.extend(message_bits(&out));
                record.extend(config_bits(&config));
            }
            record
        };
        let alone: Vec<Vec<u64>> = runs.iter().map(run).collect();
        let together: Vec<Vec<u64>> = std::thread::scope(|scope| {
            let handles: Vec<_> = runs.iter().map(|r| scope.spawn(move || run(r))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        tally.record(format!("{THREADS} threads × 64 updates"));
        ensure(alone == together, || "a config's results depend on the others".into())
    });
}

/// The safe-mode rule (since 1.2.0): a sun heading with a NaN or infinite component, in
/// any component, through either entry point, writes the memo's no-sun guidance (§1.2.2),
/// bit for bit what a zero-length heading gives, leaves the telemetry of the last good
/// update as it was, and returns NONFINITE_SUN_VECTOR. A non-finite body rate is refused
/// with NONFINITE_BODY_RATE even then, and an overflowing no-sun rate error with
/// NONFINITE_OUTPUT, both writing nothing.
/// Verifies: SSP-SM-1, SSP-SM-2, SSP-SM-3
#[test]
fn nonfinite_sun_heading_writes_the_no_sun_guidance() {
    let omega_RN_B = [0.0, 0.0, 0.1];
    let mut config = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], omega_RN_B, ..Default::default() };
    // SAFETY: valid, exclusively borrowed config and messages, here and below.
    assert_eq!(unsafe { SunSafePoint_reset(&mut config, 0) }, SUNSAFEPOINT_STATUS_OK);
    let rate = [0.01, 0.5, -0.2];
    let update = |config: &mut SunSafePointConfig, s: [f64; 3], w: [f64; 3], through_nav: bool| {
        let sun = NavAttMsgPayload { vehSunPntBdy: s, ..Default::default() };
        let nav = NavAttMsgPayload { omega_BN_B: w, ..Default::default() };
        let imu = IMUSensorBodyMsgPayload { AngVelBody: w, ..Default::default() };
        let mut out = att([f64::NAN; 12]);
        let status = unsafe {
            if through_nav {
                SunSafePoint_updateNav(config, 0, &sun, &nav, &mut out)
            } else {
                SunSafePoint_update(config, 0, &sun, &imu, &mut out)
            }
        };
        (status, out)
    };
    // A good update first, so that the telemetry has values to keep.
    let (status, _) = update(&mut config, [1.0, 0.0, 0.0], rate, false);
    assert_eq!(status, SUNSAFEPOINT_STATUS_OK);
    let telemetry = config_bits(&config);
    let (status, no_sun) = update(&mut config, [0.0; 3], rate, false);
    assert_eq!(status, SUNSAFEPOINT_STATUS_OK);
    assert_eq!(no_sun.sigma_BR, [0.0; 3]);
    assert_eq!(no_sun.omega_RN_B, omega_RN_B);
    assert_eq!(no_sun.omega_BR_B, [rate[0], rate[1], rate[2] - 0.1]);
    assert_eq!(no_sun.domega_RN_B, [0.0; 3]);
    for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for component in 0..3 {
            for through_nav in [false, true] {
                let mut s = [1.0, 0.0, 0.0];
                s[component] = bad;
                let (status, out) = update(&mut config, s, rate, through_nav);
                assert_eq!(status, SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR, "{s:?}");
                assert_eq!(message_bits(&out), message_bits(&no_sun), "{s:?}: not the no-sun guidance");
                assert_eq!(config_bits(&config), telemetry, "{s:?}: the config changed");

                // The rate check wins: nothing written.
                let mut w = rate;
                w[component] = bad;
                let (status, out) = update(&mut config, s, w, through_nav);
                assert_eq!(status, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE, "{s:?}, {w:?}");
                assert_eq!(message_bits(&out), message_bits(&att([f64::NAN; 12])), "{s:?}, {w:?}: written");
                assert_eq!(config_bits(&config), telemetry);
            }
        }
    }
    // A no-sun rate error that overflows: refused, nothing written.
    let mut overflowing =
        SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], omega_RN_B: [-f64::MAX, 0.0, 0.0], ..Default::default() };
    assert_eq!(unsafe { SunSafePoint_reset(&mut overflowing, 0) }, SUNSAFEPOINT_STATUS_OK);
    let before = config_bits(&overflowing);
    let (status, out) = update(&mut overflowing, [f64::NAN, 0.0, 0.0], [f64::MAX, 0.0, 0.0], true);
    assert_eq!(status, SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT);
    assert_eq!(message_bits(&out), message_bits(&att([f64::NAN; 12])));
    assert_eq!(config_bits(&overflowing), before);
    // A config the update cannot use is still refused, whatever the heading.
    let mut never_reset = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], ..Default::default() };
    assert_eq!(update(&mut never_reset, [f64::NAN, 0.0, 0.0], rate, false).0, SUNSAFEPOINT_STATUS_NOT_RESET);
    let mut edited = config;
    edited.minUnitMag = -1.0;
    assert_eq!(update(&mut edited, [f64::NAN, 0.0, 0.0], rate, false).0, SUNSAFEPOINT_STATUS_INVALID_PARAMETER);
}

/// A pointer not aligned to its type (8 bytes) is refused with MISALIGNED_POINTER before
/// anything is read through it or written, each argument of each entry point in turn.
/// Verifies: SSP-ABI-11
#[test]
fn misaligned_pointers_are_refused() {
    #[repr(C, align(8))]
    struct Buffer([u8; 256]);
    let mut buffer = Buffer([0xa5; 256]);
    let base = buffer.0.as_mut_ptr();
    // SAFETY: one byte into an 8-aligned buffer: in bounds, and never aligned to 8.
    let odd = unsafe { base.add(1) };
    let mut config = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], ..Default::default() };
    // SAFETY: valid values, or the misaligned pointer the entry points must refuse unread.
    unsafe {
        assert_eq!(SunSafePoint_reset(odd.cast(), 0), SUNSAFEPOINT_STATUS_MISALIGNED_POINTER);
        assert_eq!(SunSafePoint_reset(&mut config, 0), SUNSAFEPOINT_STATUS_OK);
    }
    let sun = NavAttMsgPayload { vehSunPntBdy: [1.0, 0.0, 0.0], ..Default::default() };
    let nav = NavAttMsgPayload::default();
    let imu = IMUSensorBodyMsgPayload::default();
    let mut out = att([f64::NAN; 12]);
    let before = config_bits(&config);
    for argument in 0..4 {
        for through_nav in [false, true] {
            let c: *mut SunSafePointConfig = if argument == 0 { odd.cast() } else { &mut config };
            let s: *const NavAttMsgPayload = if argument == 1 { odd.cast_const().cast() } else { &sun };
            let o: *mut AttGuidMsgPayload = if argument == 3 { odd.cast() } else { &mut out };
            let status = unsafe {
                if through_nav {
                    SunSafePoint_updateNav(c, 0, s, if argument == 2 { odd.cast_const().cast() } else { &nav }, o)
                } else {
                    SunSafePoint_update(c, 0, s, if argument == 2 { odd.cast_const().cast() } else { &imu }, o)
                }
            };
            assert_eq!(status, SUNSAFEPOINT_STATUS_MISALIGNED_POINTER, "argument {argument}");
        }
    }
    assert!(buffer.0.iter().all(|&b| b == 0xa5), "the misaligned buffer was written");
    assert_eq!(config_bits(&config), before);
    assert_eq!(message_bits(&out), message_bits(&att([f64::NAN; 12])));
    assert_eq!(status_name(SUNSAFEPOINT_STATUS_MISALIGNED_POINTER), "MISALIGNED_POINTER");
}

/// The pointers are checked in argument order (config, sun, rate message, output), the first
/// at fault named: for every pair of faulty arguments, one NULL and one misaligned either
/// way round, the status is the earlier argument's, and nothing is written.
/// Verifies: SSP-POL-2
#[test]
fn pointers_are_checked_in_argument_order() {
    #[repr(C, align(8))]
    struct Buffer([u8; 256]);
    let mut buffer = Buffer([0xa5; 256]);
    // SAFETY: one byte into an 8-aligned buffer: in bounds, and never aligned to 8.
    let odd = unsafe { buffer.0.as_mut_ptr().add(1) };
    let mut config = SunSafePointConfig { sHatBdyCmd: [0.0, 0.0, 1.0], ..Default::default() };
    // SAFETY: a valid, exclusively used config.
    assert_eq!(unsafe { SunSafePoint_reset(&mut config, 0) }, SUNSAFEPOINT_STATUS_OK);
    let sun = NavAttMsgPayload { vehSunPntBdy: [1.0, 0.0, 0.0], ..Default::default() };
    let (nav, imu) = (NavAttMsgPayload::default(), IMUSensorBodyMsgPayload::default());
    let mut out = att([f64::NAN; 12]);
    let before = config_bits(&config);
    let kinds = [
        (SUNSAFEPOINT_STATUS_NULL_POINTER, SUNSAFEPOINT_STATUS_MISALIGNED_POINTER),
        (SUNSAFEPOINT_STATUS_MISALIGNED_POINTER, SUNSAFEPOINT_STATUS_NULL_POINTER),
    ];
    for first in 0..4 {
        for second in first + 1..4 {
            for (first_fault, second_fault) in kinds {
                for through_nav in [false, true] {
                    // The pointer for argument `index`: NULL, misaligned, or `valid`.
                    let fault = |index: usize, valid: *mut u8| -> *mut u8 {
                        let kind = if index == first {
                            first_fault
                        } else if index == second {
                            second_fault
                        } else {
                            0
                        };
                        match kind {
                            SUNSAFEPOINT_STATUS_NULL_POINTER => ptr::null_mut(),
                            SUNSAFEPOINT_STATUS_MISALIGNED_POINTER => odd,
                            _ => valid,
                        }
                    };
                    let c = fault(0, (&raw mut config).cast()).cast();
                    let s = fault(1, (&raw const sun).cast_mut().cast()).cast_const().cast();
                    let o = fault(3, (&raw mut out).cast()).cast();
                    // SAFETY: each pointer is NULL, misaligned (refused unread), or points to a
                    // live, exclusively used value.
                    let status = unsafe {
                        if through_nav {
                            SunSafePoint_updateNav(
                                c,
                                0,
                                s,
                                fault(2, (&raw const nav).cast_mut().cast()).cast_const().cast(),
                                o,
                            )
                        } else {
                            SunSafePoint_update(
                                c,
                                0,
                                s,
                                fault(2, (&raw const imu).cast_mut().cast()).cast_const().cast(),
                                o,
                            )
                        }
                    };
                    assert_eq!(status, first_fault, "arguments {first} and {second}, nav {through_nav}");
                }
            }
        }
    }
    assert!(buffer.0.iter().all(|&b| b == 0xa5), "the misaligned buffer was written");
    assert_eq!(config_bits(&config), before);
    assert_eq!(message_bits(&out), message_bits(&att([f64::NAN; 12])));
}
