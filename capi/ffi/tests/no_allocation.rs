//! Reset and update never touch the heap, through the C ABI or the Rust API: a counting
//! global allocator (one per test binary, hence this file of its own) sees no allocation,
//! reallocation or free on the calling thread while they run, over inputs that reach every
//! branch and every refusal.

#![allow(non_snake_case)]

use nalgebra::Vector3;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::io::Write;
use std::ptr;
use sunsafepoint_core::{Parameters, SunSafePoint};
use sunsafepoint_ffi::ffi::*;
use sunsafepoint_ffi::{AttGuidMsgPayload, IMUSensorBodyMsgPayload, NavAttMsgPayload, SunSafePointConfig};

struct Counting;

thread_local! {
    // Const-initialised and without destructors, so reading them never allocates.
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static CALLS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    if ARMED.with(Cell::get) {
        CALLS.with(|c| c.set(c.get() + 1));
    }
}

// SAFETY: forwards every call to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, p: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(p, layout, size) }
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        count();
        unsafe { System.dealloc(p, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Heap calls made by `f` on this thread.
fn heap_calls(f: impl FnOnce()) -> u64 {
    CALLS.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    CALLS.with(Cell::get)
}

/// Sun headings and rates that reach every branch and every refusal: nominal, no sun,
/// aligned, opposed (exactly and nearly), subnormal and huge headings, NaN and infinite
/// components, and a rate error that overflows (against the search rate of
/// [`SEARCH_RATE`]).
const INPUTS: [([f64; 3], [f64; 3]); 12] = [
    ([1.0, 0.0, 0.0], [0.01, 0.5, -0.2]),
    ([0.01, 0.0, 0.0], [0.01, 0.5, -0.2]),
    ([0.0, 0.0, 2.0], [0.0, 0.0, 0.0]),
    ([0.0, 0.0, -1.0], [0.0, 0.0, 0.0]),
    ([1e-9, 0.0, -1.0], [0.0, 0.0, 0.0]),
    ([5e-324, 1e-310, 0.0], [0.0, 0.0, 0.0]),
    ([1e300, -1e300, 1e300], [0.0, 0.0, 0.0]),
    ([0.0, 0.0, 0.0], [1.0, 2.0, 3.0]),
    ([f64::NAN, 0.0, 1.0], [0.0, 0.0, 0.0]),
    ([1.0, f64::INFINITY, 0.0], [0.0, 0.0, 0.0]),
    ([1.0, 0.0, 0.0], [f64::NAN, 0.0, 0.0]),
    ([0.001, 0.0, 0.0], [0.0, 0.0, 1e308]),
];

/// A search rate large enough for a rate error to overflow.
const SEARCH_RATE: [f64; 3] = [0.0, 0.0, -1e308];

fn report(what: &str, calls: u64) {
    let line = format!("heap calls during {what}: {calls}\n");
    let _ = std::io::stderr().write_all(line.as_bytes());
}

/// Verifies: SSP-DET-1
#[test]
fn the_counter_sees_allocations() {
    let calls = heap_calls(|| drop(std::hint::black_box(Vec::<u8>::with_capacity(16))));
    assert_eq!(calls, 2, "one allocation and one free");
}

/// Verifies: SSP-DET-1
#[test]
fn c_abi_reset_and_update_do_not_allocate() {
    let mut good = SunSafePointConfig {
        sHatBdyCmd: [0.0, 0.0, 1.0],
        minUnitMag: 0.1,
        smallAngle: 0.01,
        omega_RN_B: SEARCH_RATE,
        sunAxisSpinRate: 0.2,
        ..Default::default()
    };
    let mut bad = SunSafePointConfig { sHatBdyCmd: [0.0, f64::NAN, 1.0], ..good };
    let mut out = AttGuidMsgPayload::default();
    let mut statuses = [0i32; 2 * INPUTS.len() + 4];
    let calls = heap_calls(|| {
        // SAFETY: valid, exclusively borrowed configs and messages, or NULL.
        unsafe {
            statuses[0] = SunSafePoint_reset(&mut bad, 0);
            statuses[1] = SunSafePoint_reset(ptr::null_mut(), 0);
            statuses[2] = SunSafePoint_reset(&mut good, 0);
            statuses[3] = SunSafePoint_update(&mut good, 0, ptr::null(), ptr::null(), &mut out);
            for (i, (s, w)) in INPUTS.iter().enumerate() {
                let sun = NavAttMsgPayload { vehSunPntBdy: *s, ..Default::default() };
                let nav = NavAttMsgPayload { omega_BN_B: *w, ..Default::default() };
                let imu = IMUSensorBodyMsgPayload { AngVelBody: *w, ..Default::default() };
                statuses[4 + 2 * i] = SunSafePoint_update(&mut good, 0, &sun, &imu, &mut out);
                statuses[5 + 2 * i] = SunSafePoint_updateNav(&mut good, 0, &sun, &nav, &mut out);
            }
        }
    });
    report("C ABI reset and update (28 calls)", calls);
    assert_eq!(calls, 0);
    // The calls ran the paths meant: refusals and successes both.
    let ran = |status: i32| statuses.contains(&status);
    assert!(ran(SUNSAFEPOINT_STATUS_OK) && ran(SUNSAFEPOINT_STATUS_NULL_POINTER));
    assert!(ran(SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS) && ran(SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR));
    assert!(ran(SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE) && ran(SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT));
}

/// Verifies: SSP-DET-1
#[test]
fn rust_api_new_and_update_do_not_allocate() {
    let parameters = Parameters {
        minUnitMag: 0.1,
        smallAngle: 0.01,
        omega_RN_B: Vector3::from(SEARCH_RATE),
        sunAxisSpinRate: 0.2,
        ..Parameters::new(Vector3::z())
    };
    let inputs = INPUTS.map(|(s, w)| (Vector3::from(s), Vector3::from(w)));
    let mut results = [false; INPUTS.len()];
    let mut refused = false;
    let calls = heap_calls(|| {
        refused = SunSafePoint::new(Parameters::new(Vector3::new(0.0, 0.0, 0.01))).is_err();
        let mut module = SunSafePoint::new(parameters).expect("valid parameters");
        for (ok, (s, w)) in results.iter_mut().zip(&inputs) {
            *ok = module.update(s, w).is_ok();
        }
    });
    report("Rust API new and update (14 calls)", calls);
    assert_eq!(calls, 0);
    assert!(refused && results.contains(&true) && results.contains(&false));
}
