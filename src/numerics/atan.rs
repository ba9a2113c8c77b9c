//! The arctangent of a ratio, and π − x, without a library call: [`atan_of_ratio`] takes a
//! table of atan(k/16) as double-doubles and the series to r⁹, whose truncation is below
//! r¹¹/11 < 3e-18 for |r| ≤ 1/32; measured within 1.2e-16 of the C library's `atan2` on
//! [0, 1] and at every table break (`atan_of_ratio_is_within_1_2e_16_of_the_library`),
//! about half an ulp of π/4.

use core::f64::consts::PI;

const TWO_POW_52: f64 = 4503599627370496.0;

/// π as the sum of two doubles, so that π − x keeps the accuracy of x.
const PI_HI: f64 = PI;
const PI_LO: f64 = 1.2246467991473532e-16;

/// π − x for x in [0, π/2], as accurate as x itself (π as a sum of two doubles).
pub(crate) fn pi_minus(x: f64) -> f64 {
    (PI_HI - x) + PI_LO
}

/// The low mantissa bits of 16 y/x + 2⁵² that hold the integer k (≤ 16 + rounding: 5 bits).
const NEAREST_SIXTEENTH_MASK: u64 = 31;

/// atan(k/16) for k = 1..=16 (entry k − 1), each as the sum of two doubles (from 50-digit
/// arithmetic): the k that `atan_of_ratio` looks up (k = 0 needs no table).
const ATAN_SIXTEENTHS: [(f64, f64); 16] = [
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (core::f64::consts::FRAC_PI_4, 3.061616997868383e-17),
];

/// atan(y/x) for 0 ≤ y ≤ x, x > 0 (y a few ulps above x from rounding is fine), within
/// about 1e-16 absolute, without a library call or a data-dependent loop.
/// With c = k/16 the sixteenth nearest y/x, atan(y/x) = atan(c) + atan(r) with
/// r = (y − c x)/(x + c y), |r| ≤ 1/32 (plus the rounding of the quotient that chose k). atan(r) is its
/// alternating Taylor series to r⁹, whose first omitted term, r¹¹/11 < 3e-18, bounds the
/// truncation error; it is evaluated in Estrin's form to keep the dependency chain short.
#[inline(always)]
pub(crate) fn atan_of_ratio(y: f64, x: f64) -> f64 {
    // k is the integer nearest 16 y/x, read off the low bits of 16 y/x + 2⁵² (where doubles
    // are 1 apart, so the addition rounds to an integer) rather than by a float-to-integer
    // conversion, which Rust saturates at some cost. It is at most 16 for y ≤ x (1 + a few
    // ulps).
    let q = y / x;
    let k = ((16.0 * q + TWO_POW_52).to_bits() & NEAREST_SIXTEENTH_MASK) as usize;
    // For k = 0 (y/x < 1/32, the whole of the aligned branch) r is y/x itself, and
    // atan(0) = 0.
    if k == 0 {
        return atan_series(q);
    }
    let c = k as f64 * 0.0625;
    let r = (y - c * x) / (x + c * y);
    // k ≤ 16 here, so the clamp never acts: it only keeps the index provably in bounds
    // (no panic path), whatever the bits.
    let (hi, lo) = ATAN_SIXTEENTHS[(k - 1).min(ATAN_SIXTEENTHS.len() - 1)];
    hi + (lo + atan_series(r))
}

/// atan(r) for |r| ≤ 1/32 (plus rounding), to r⁹ (see `atan_of_ratio`).
fn atan_series(r: f64) -> f64 {
    let z = r * r;
    let series = z * ((-1.0 / 3.0 + z * (1.0 / 5.0)) + (z * z) * (-1.0 / 7.0 + z * (1.0 / 9.0)));
    r + r * series
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table-and-series arctangent against the C library's, over [0, 1] and at the
    /// table's break points (where k switches).
    /// Verifies: SSP-ACC-3
    #[test]
    fn atan_of_ratio_is_within_1_2e_16_of_the_library() {
        let mut worst: f64 = 0.0;
        let mut check = |y: f64, x: f64| {
            let err = (atan_of_ratio(y, x) - y.atan2(x)).abs();
            worst = worst.max(err);
        };
        for i in 0..=200_000 {
            let u = i as f64 / 200_000.0;
            check(u, 1.0);
            check(u * 3.7, 3.7);
            check(u * 1e-140, 1e-140);
        }
        for j in 1..32 {
            let edge = j as f64 / 32.0;
            for step in -4..=4 {
                check(edge + step as f64 * f64::EPSILON, 1.0);
            }
        }
        check(1.0 + 4.0 * f64::EPSILON, 1.0);
        assert!(worst <= 1.2e-16, "worst difference {worst:e}");
    }
}
