//! Coverage-guided fuzzing of `SunSafePoint_reset`, `SunSafePoint_update` and
//! `SunSafePoint_updateNav` over arbitrary bytes. The bytes become a config (every field a
//! double), then a sequence of resets, updates and in-place config edits, with NULL for
//! any pointer. Each call is checked against the input policy (docs/input-policy.md); a violation aborts, and
//! libFuzzer saves the input. Written updates (status 0, and status 5: since 1.2.0 a sun
//! heading that is not finite gets the no-sun guidance) are also compared, bit for bit,
//! with the Rust API on the same parameters; every other status must write nothing.
//!
//! At exit the target prints how many calls it made and which statuses they returned.

#![no_main]
#![allow(non_snake_case)]

use libfuzzer_sys::fuzz_target;
use nalgebra::Vector3;
use std::ptr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Once;
use sunsafepoint::{Parameters, SunHeading, SunSafePoint, UpdateError};
use sunsafepoint_ffi::ffi::*;
use sunsafepoint_ffi::{
    AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload, SunSafePointConfig, SUNSAFEPOINT_RESET_DONE,
};

/// Values at the policy's edges, reachable with two bytes instead of eight.
const SPECIAL: [f64; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.1,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    f64::MIN_POSITIVE,
    5e-324,
    1e-300,
    1e300,
    std::f64::consts::PI,
    0.5,
];

/// Reads the input: past its end every read gives zero bytes.
struct Input<'a>(&'a [u8]);

impl Input<'_> {
    fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    /// A double: a raw bit pattern, an edge value, a small integer or a small fraction.
    fn f64(&mut self) -> f64 {
        match self.byte() % 4 {
            0 => f64::from_bits(u64::from_le_bytes(std::array::from_fn(|_| self.byte()))),
            1 => SPECIAL[(self.byte() % 16) as usize],
            2 => self.byte() as i8 as f64,
            _ => self.byte() as i8 as f64 / 64.0,
        }
    }

    fn vector(&mut self) -> [f64; 3] {
        std::array::from_fn(|_| self.f64())
    }
}

/// Calls per status: row 0 resets, row 1 updates; column = status (8 = undocumented).
static CALLS: [[AtomicU64; 10]; 2] = [const { [const { AtomicU64::new(0) }; 10] }; 2];

extern "C" {
    fn atexit(callback: extern "C" fn()) -> i32;
}

extern "C" fn report() {
    let names = [
        "OK",
        "NULL_POINTER",
        "NOT_RESET",
        "INVALID_COMMANDED_AXIS",
        "INVALID_PARAMETER",
        "NONFINITE_SUN_VECTOR",
        "NONFINITE_BODY_RATE",
        "NONFINITE_OUTPUT",
        "MISALIGNED_POINTER",
        "undocumented",
    ];
    for (row, call) in ["reset", "update"].iter().enumerate() {
        let counts: Vec<String> = (0..10)
            .filter_map(|i| match CALLS[row][i].load(Ordering::Relaxed) {
                0 => None,
                n => Some(format!("{}: {n}", names[i])),
            })
            .collect();
        let total: u64 = CALLS[row].iter().map(|c| c.load(Ordering::Relaxed)).sum();
        eprintln!("fuzz {call} calls: {total} ({})", counts.join(", "));
    }
}

fn record(row: usize, status: i32) {
    CALLS[row][status.clamp(0, 9) as usize].fetch_add(1, Ordering::Relaxed);
}

fn config_bits(c: &SunSafePointConfig) -> [u64; 17] {
    let mut out = [0; 17];
    let fields = c
        .sHatBdyCmd
        .iter()
        .chain([&c.minUnitMag, &c.smallAngle])
        .chain(&c.omega_RN_B)
        .chain([&c.sunAxisSpinRate])
        .chain(&c.eHat180_B)
        .chain([&c.sunAngleErr])
        .chain(&c.sunMnvrVec);
    for (o, f) in out.iter_mut().zip(fields) {
        *o = f.to_bits();
    }
    out[16] = c.resetState as u64;
    out
}

fn message_bits(m: &AttGuidMsgPayload) -> [u64; 12] {
    let mut out = [0; 12];
    for (o, x) in out.iter_mut().zip(m.sigma_BR.iter().chain(&m.omega_BR_B).chain(&m.omega_RN_B).chain(&m.domega_RN_B))
    {
        *o = x.to_bits();
    }
    out
}

fn parameters(c: &SunSafePointConfig) -> Parameters {
    Parameters {
        sHatBdyCmd: Vector3::from(c.sHatBdyCmd),
        minUnitMag: c.minUnitMag,
        smallAngle: c.smallAngle,
        omega_RN_B: Vector3::from(c.omega_RN_B),
        sunAxisSpinRate: c.sunAxisSpinRate,
    }
}

fn finite(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn edit(config: &mut SunSafePointConfig, field: u8, value: f64) {
    let slot = match field % 17 {
        i @ 0..=2 => &mut config.sHatBdyCmd[i as usize],
        3 => &mut config.minUnitMag,
        4 => &mut config.smallAngle,
        i @ 5..=7 => &mut config.omega_RN_B[i as usize - 5],
        8 => &mut config.sunAxisSpinRate,
        i @ 9..=11 => &mut config.eHat180_B[i as usize - 9],
        12 => &mut config.sunAngleErr,
        i @ 13..=15 => &mut config.sunMnvrVec[i as usize - 13],
        _ => {
            config.resetState = if value.is_sign_negative() { SUNSAFEPOINT_RESET_DONE } else { value.to_bits() as u32 };
            return;
        }
    };
    *slot = value;
}

fuzz_target!(|data: &[u8]| {
    static REPORT: Once = Once::new();
    // SAFETY: registers a plain function; libFuzzer exits through exit(), which runs it.
    REPORT.call_once(|| unsafe {
        atexit(report);
    });

    let mut input = Input(data);
    let mut config = SunSafePointConfig {
        sHatBdyCmd: input.vector(),
        minUnitMag: input.f64(),
        smallAngle: input.f64(),
        omega_RN_B: input.vector(),
        sunAxisSpinRate: input.f64(),
        eHat180_B: input.vector(),
        sunAngleErr: input.f64(),
        sunMnvrVec: input.vector(),
        resetState: if input.byte() & 1 == 1 { SUNSAFEPOINT_RESET_DONE } else { 0 },
    };
    // The Rust API on the parameters of the last successful reset, while the config has
    // not been edited since.
    let mut api: Option<SunSafePoint> = None;
    // Whether the caller has written a field the module owns (eHat180_B, or resetState set
    // to "reset" by hand): then only statuses and "nothing written on refusal" are checked.
    let mut forged = config.resetState == SUNSAFEPOINT_RESET_DONE;

    for _ in 0..16 {
        if input.0.is_empty() {
            break;
        }
        let op = input.byte();
        match op % 8 {
            0 | 1 => {
                let null = op & 0x80 != 0;
                let before = config_bits(&config);
                let p = parameters(&config);
                // SAFETY: a valid, exclusively borrowed config, or NULL.
                let status = unsafe { SunSafePoint_reset(if null { ptr::null_mut() } else { &mut config }, 0) };
                record(0, status);
                let after = config_bits(&config);
                if null {
                    assert_eq!(status, SUNSAFEPOINT_STATUS_NULL_POINTER);
                    assert_eq!(before, after);
                    continue;
                }
                let core = SunSafePoint::new(p);
                assert_eq!(status == SUNSAFEPOINT_STATUS_OK, core.is_ok(), "C ABI and Rust API disagree on reset");
                if status == SUNSAFEPOINT_STATUS_OK {
                    assert_eq!(config.resetState, SUNSAFEPOINT_RESET_DONE);
                    assert!(finite(&config.sHatBdyCmd) && finite(&config.eHat180_B));
                    assert_eq!(before[3..9], after[3..9], "reset changed a parameter");
                    assert_eq!(before[12..16], after[12..16], "reset changed the telemetry");
                } else {
                    assert!(matches!(
                        status,
                        SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS | SUNSAFEPOINT_STATUS_INVALID_PARAMETER
                    ));
                    assert_eq!(before[..16], after[..16], "a failed reset changed more than resetState");
                    assert_ne!(config.resetState, SUNSAFEPOINT_RESET_DONE);
                }
                api = core.ok();
                forged = false;
            }
            7 => {
                let field = input.byte();
                let value = input.f64();
                let was_reset = config.resetState == SUNSAFEPOINT_RESET_DONE;
                edit(&mut config, field, value);
                match field % 17 {
                    12..=15 => {}
                    9..=11 => {
                        forged = true;
                        api = None;
                    }
                    16 if !was_reset => forged = true,
                    16 => {}
                    _ => api = None,
                }
            }
            _ => {
                let nulls = input.byte();
                let through_nav = op & 0x80 != 0;
                let sun = NavAttMsgPayload { vehSunPntBdy: input.vector(), ..Default::default() };
                let rate = input.vector();
                let imu = IMUSensorBodyMsgPayload { AngVelBody: rate, ..Default::default() };
                let nav = NavAttMsgPayload { omega_BN_B: rate, ..Default::default() };
                let fill = f64::from_bits(0x7ff8_dead_beef_0000 | input.byte() as u64);
                let mut out = AttGuidMsgPayload {
                    sigma_BR: [fill; 3],
                    omega_BR_B: [fill; 3],
                    omega_RN_B: [fill; 3],
                    domega_RN_B: [fill; 3],
                };
                let (before, out_before) = (config_bits(&config), message_bits(&out));
                let null = |bit: u8| nulls & (1 << bit) != 0 && nulls & 0xf0 == 0;
                let c: *mut SunSafePointConfig = if null(0) { ptr::null_mut() } else { &mut config };
                let s: *const NavAttMsgPayload = if null(1) { ptr::null() } else { &sun };
                let o: *mut AttGuidMsgPayload = if null(3) { ptr::null_mut() } else { &mut out };
                // SAFETY: each pointer is NULL or points to a live, exclusively used value.
                let status = unsafe {
                    if through_nav {
                        SunSafePoint_updateNav(c, 0, s, if null(2) { ptr::null() } else { &nav }, o)
                    } else {
                        SunSafePoint_update(c, 0, s, if null(2) { ptr::null() } else { &imu }, o)
                    }
                };
                record(1, status);
                let after = config_bits(&config);
                let any_null = (0..4).any(null);
                let reset_done = before[16] == SUNSAFEPOINT_RESET_DONE as u64;
                let expected = if any_null {
                    Some(SUNSAFEPOINT_STATUS_NULL_POINTER)
                } else if !reset_done {
                    Some(SUNSAFEPOINT_STATUS_NOT_RESET)
                } else if !finite(&rate) {
                    // Whatever the sun heading: the rate is refused first.
                    Some(SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE)
                } else {
                    None
                };
                // Since 1.2.0 a non-finite sun heading is no refusal: the no-sun guidance is
                // written with NONFINITE_SUN_VECTOR, and only then.
                let sun_finite = finite(&sun.vehSunPntBdy);
                let written = matches!(status, SUNSAFEPOINT_STATUS_OK | SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR);
                // A config edited in place since its reset may also be refused as such.
                let refused_as_edited = api.is_none()
                    && matches!(
                        status,
                        SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS | SUNSAFEPOINT_STATUS_INVALID_PARAMETER
                    )
                    && !matches!(expected, Some(SUNSAFEPOINT_STATUS_NULL_POINTER | SUNSAFEPOINT_STATUS_NOT_RESET));
                match expected {
                    _ if refused_as_edited => {}
                    Some(want) => assert_eq!(status, want),
                    None if sun_finite => {
                        assert!(matches!(status, SUNSAFEPOINT_STATUS_OK | SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT))
                    }
                    None => assert!(matches!(
                        status,
                        SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR | SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT
                    )),
                }
                if !written {
                    assert_eq!(before, after, "status {status} changed the config");
                    assert_eq!(out_before, message_bits(&out), "status {status} wrote the output");
                } else if !forged {
                    assert!(message_bits(&out).iter().all(|b| f64::from_bits(*b).is_finite()), "non-finite output");
                    let sigma = Vector3::from(out.sigma_BR);
                    assert!(sigma.norm() <= 1.0, "|sigma_BR| > 1: {sigma:?}");
                    assert_eq!(out.domega_RN_B, [0.0; 3]);
                    assert_eq!(before[..12], after[..12], "an update changed a parameter or the state");
                    assert_eq!(before[16], after[16]);
                    assert!((12..16).all(|i| after[i] == before[i] || f64::from_bits(after[i]).is_finite()));
                }
                // Same parameters, same inputs: the Rust API gives the same answer.
                if let (None, Some(module)) = (expected, api.as_mut()) {
                    match module.update(&Vector3::from(sun.vehSunPntBdy), &Vector3::from(rate)) {
                        Ok(update) => {
                            let g = update.guidance;
                            let want_status = if update.sun == SunHeading::NotFinite {
                                SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR
                            } else {
                                SUNSAFEPOINT_STATUS_OK
                            };
                            assert_eq!(status, want_status);
                            assert_eq!(sun_finite, update.sun != SunHeading::NotFinite);
                            let want = AttGuidMsgPayload {
                                sigma_BR: g.sigma_BR.into(),
                                omega_BR_B: g.omega_BR_B.into(),
                                omega_RN_B: g.omega_RN_B.into(),
                                domega_RN_B: g.domega_RN_B.into(),
                            };
                            assert_eq!(message_bits(&out), message_bits(&want), "C ABI and Rust API differ");
                        }
                        Err(e) => {
                            assert_eq!(e, UpdateError::Output);
                            assert_eq!(status, SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT);
                        }
                    }
                }
            }
        }
    }
});
