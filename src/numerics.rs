//! The float toolbox under the guidance law (`guidance`): correctly rounded square roots,
//! exact products, accurate cross products near collinearity, the arctangent, and the
//! exponent-bit helpers that scale vectors and test finiteness. No memo equation is here;
//! each function states what it guarantees, and the tests below check it against
//! independent arithmetic.
//!
//! What it guarantees, and how that is known:
//! - [`sqrt`] is correctly rounded on every processor: the processor's instruction where it
//!   has one for doubles, Newton's iteration on the fused multiply-add where it has that
//!   and no square root (PowerPC, `newton_sqrt`), else the `libm` crate's. `newton_sqrt`
//!   is tested bit for bit against `libm::sqrt` (`newton_sqrt_is_correctly_rounded`: every
//!   binade of its range [2^-900, 2^900), the hardest cases to round, the edges of its range
//!   and of the fallback); the cross test compares the other processors' bits with x86-64's.
//! - [`two_product`] is exact: p + e = a·b wherever |p| ≥ 2^-968 (Dekker's product with
//!   Veltkamp's 26-bit split, or the processor's fused multiply-add, with the same bits),
//!   checked in 128-bit integers (`two_product_error_is_exact`).
//! - [`cross_with_axis`] and [`cross_from_exact_products`] give s × ŝc with its axis within
//!   4 ε per component of a fused-multiply-add reference, from 1 rad down to one ulp from
//!   ±ŝc (`axis_is_accurate_up_to_opposition`).
//! - [`atan_of_ratio`]: a table of atan(k/16) as double-doubles and the series to r⁹, whose
//!   truncation is below r¹¹/11 < 3e-18 for |r| ≤ 1/32; measured within 1.2e-16 of the C
//!   library's `atan2` on [0, 1] and at every table break
//!   (`atan_of_ratio_is_within_1_2e_16_of_the_library`), about half an ulp of π/4.
//!
//! `#[inline(always)]` stays on a function only where taking it off cost instructions per
//! update on x86-64 (callgrind), the Cortex-M4F or PowerPC (QEMU); docs/performance.md.

use core::f64::consts::PI;
use nalgebra::Vector3;

/// Both `a` and `b` non-negative and finite (±0 included): the rule for the thresholds
/// `minUnitMag` and `smallAngle`. Decided in the usual case from the high words alone: a
/// double's high word is below that of +∞ exactly when the double is +0 or positive and
/// finite, and the OR of two words is at least either. Only −0 and pairs of large values
/// whose words OR to +∞'s or above take the comparison, which is the rule itself.
#[inline(always)]
pub(crate) fn both_non_negative_and_finite(a: f64, b: f64) -> bool {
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

/// s × ŝc, the numerator of eq. (1), for `lambda` = n where d ≥ 0 and −n where d < 0.
///
/// For Φ near π a plain cross product is not good enough: its rounding, an ulp of |s| in
/// each component, is a direction error of about 1/sin Φ ulps. But s × ŝc = u × ŝc for
/// u = s − λ ŝc and any λ, and with λ = ±|s| the point λŝc is the nearer of the two points
/// of the ŝc line at distance |s| from the origin, so u is as short as s is close to that
/// line, and u × ŝc has no cancellation. λŝc is formed exactly, as a sum of two doubles,
/// so u is accurate to an ulp of its own size (plus about 2⁻¹⁰⁶ |s| from the last bit of
/// λ ŝc), which leaves ê within a few ulps down to about 1e-14 rad from −ŝc, and its norm
/// w accurate for Φ and tan(Φ/4) everywhere.
#[inline(always)]
pub(crate) fn cross_with_axis(s: &Vector3<f64>, c: &Vector3<f64>, lambda: f64) -> Vector3<f64> {
    let u = Vector3::new(
        exact_difference(s.x, lambda, c.x),
        exact_difference(s.y, lambda, c.y),
        exact_difference(s.z, lambda, c.z),
    );
    u.cross(c)
}

/// `x − a·b`, with `a·b` formed exactly (as a sum of two doubles).
#[inline(always)]
fn exact_difference(x: f64, a: f64, b: f64) -> f64 {
    let (product, error) = two_product(a, b);
    (x - product) - error
}

/// Below this (|s × ŝc| / |s|)², within about 1.4e-14 rad of ±ŝc, s × ŝc comes from
/// `cross_from_exact_products`: `cross_with_axis` keeps its error below an ulp only above it.
pub(crate) const NEAR_COLLINEAR_SQUARED: f64 = 2.0194839173657902e-28; // (2^-46)²

/// s × ŝc with each component an exact difference of products (two exact products from
/// `two_product`, subtracted and rounded about once), so within 2 ulps even for vectors
/// parallel to within an ulp, and exactly zero where s is exactly parallel to ŝc.
#[inline(always)]
pub(crate) fn cross_from_exact_products(s: &Vector3<f64>, c: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        difference_of_products(s.y, c.z, s.z, c.y),
        difference_of_products(s.z, c.x, s.x, c.z),
        difference_of_products(s.x, c.y, s.y, c.x),
    )
}

/// Below this norm a vector's squared norm may underflow: it is rescaled by 2^600 first.
/// A cross product this short means s within about 1e-140 rad of ±ŝc.
const TINY_NORM: f64 = 1e-140;
const TWO_POW_600: f64 = 4.149515568880993e180;

/// |v| for a vector whose components may be far below 1 (none above a few units).
#[inline(always)]
pub(crate) fn norm_of_small(v: &Vector3<f64>) -> f64 {
    let norm = length(v);
    if norm < TINY_NORM {
        length(&(v * TWO_POW_600)) / TWO_POW_600
    } else {
        norm
    }
}

/// v/|v| for a non-zero `v` whose norm `norm` came from `norm_of_small`.
#[inline(always)]
pub(crate) fn unit_vector(v: &Vector3<f64>, norm: f64) -> Vector3<f64> {
    if norm < TINY_NORM {
        let lifted = v * TWO_POW_600;
        lifted * (1.0 / length(&lifted))
    } else {
        v * (1.0 / norm)
    }
}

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

/// `a·b − c·d`, exact products subtracted and rounded about once: p₁ − p₂ is exact where
/// it cancels (Sterbenz) and otherwise a single rounding, and the error terms are small.
#[inline(always)]
fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let (ab, ab_error) = two_product(a, b);
    let (cd, cd_error) = two_product(c, d);
    (ab - cd) + (ab_error - cd_error)
}

/// `a·b` as `(p, e)` with p = fl(a·b) and p + e = a·b exactly wherever |p| ≥
/// [`EXACT_PRODUCT_MIN`] (Dekker's product): each factor split into halves of at most 26
/// significant bits (`split_in_halves`), so that every partial product has at most 52 bits
/// and is exact, and so is their sum with −p. There e equals a fused multiply-add's
/// fma(a, b, −p), which the processor's instruction gives in one step where it has one
/// (build.rs). Below that size a partial product can round, and a fused multiply-add rounds
/// differently, so every processor takes the split: the bits are the same everywhere.
#[inline(always)]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    // A zero product (ŝc's components often are zero) takes +0 as its error on every
    // processor (exact for a zero factor; a product below 2^-1075 only loses its sign).
    if p == 0.0 {
        return (p, 0.0);
    }
    #[cfg(sunsafepoint_hardware_fma)]
    if p.abs() >= EXACT_PRODUCT_MIN {
        return (p, core::f64::math::mul_add(a, b, -p));
    }
    let ((a_high, a_low), (b_high, b_low)) = (split_in_halves(a), split_in_halves(b));
    (p, (((a_high * b_high - p) + a_high * b_low) + a_low * b_high) + a_low * b_low)
}

/// 2^-968: from this |p| = |fl(a·b)| up, the last bit of a·b's exact value, at least 2^-1074,
/// is on the grid of doubles, so Dekker's partial products and the fused multiply-add are
/// both exact.
#[cfg(any(test, sunsafepoint_hardware_fma))]
const EXACT_PRODUCT_MIN: f64 = 4.008336720017946e-292;

/// |v|, with the square root of [`sqrt`].
#[inline(always)]
pub(crate) fn length(v: &Vector3<f64>) -> f64 {
    sqrt(v.norm_squared())
}

/// √x, correctly rounded: the processor's instruction where it has one for doubles
/// (build.rs); Newton's iteration on the fused multiply-add where the processor has that
/// and no square root (`newton_sqrt`: PowerPC); else the `libm` crate's (the instruction on
/// x86-64 and AArch64, software elsewhere). All give the same bits.
#[inline(always)]
pub(crate) fn sqrt(x: f64) -> f64 {
    #[cfg(sunsafepoint_hardware_sqrt)]
    let root = core::f64::math::sqrt(x);
    #[cfg(all(sunsafepoint_fma_sqrt, not(sunsafepoint_hardware_sqrt)))]
    let root = newton_sqrt(x);
    #[cfg(not(any(sunsafepoint_hardware_sqrt, sunsafepoint_fma_sqrt)))]
    let root = libm::sqrt(x);
    root
}

/// High words of 2^-900 and 2^900, the range `newton_sqrt` computes itself: there every
/// residual `nearest_root` tests is a normal double (at least 2^-1016), so a processor that
/// flushes subnormal results to zero still keeps its sign.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
const NEWTON_SQRT_MIN_HIGH: u32 = (1023 - 900) << 20;
#[cfg(any(test, sunsafepoint_fma_sqrt))]
const NEWTON_SQRT_MAX_HIGH: u32 = (1023 + 900) << 20;
/// 2^-53 (1 + 2^-25): y ± y·this, rounded, are the doubles next to y for any y from 2^-996
/// up (the step is then normal): it lies strictly between half the spacing and 1.5 times it
/// on either side, the spacing below a power of two being half that above.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
const NEIGHBOUR_STEP: f64 = 1.110223057712381e-16;
/// The high word of the classic first guess of 1/√x from the bits of x, within 3.5 %.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
const RSQRT_GUESS_HIGH: u32 = 0x5FE6_EB50;

/// The fused multiply-add a·b + c, rounded once: the processor's instruction, or in tests
/// (on the host, without one) the standard library's, in software.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
#[inline(always)]
fn fused_multiply_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(sunsafepoint_fma_sqrt)]
    let sum = core::f64::math::mul_add(a, b, c);
    #[cfg(not(sunsafepoint_fma_sqrt))]
    let sum = f64::mul_add(a, b, c);
    sum
}

/// √x, correctly rounded, from fused multiply-adds, for x in [2^-900, 2^900) (any other x:
/// the `libm` crate's).
///
/// Three Newton steps for 1/√x from a first guess within 3.5 % leave it within 4e-11; one
/// more step on √x itself, g + (x − g²)/(2√x) with g = x/√x, puts its exact value within
/// 3e-21 relative of √x, so y, that value rounded, is at most one double away from the
/// correctly rounded root, which `nearest_root` picks.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
#[inline(always)]
fn newton_sqrt(x: f64) -> f64 {
    let high = (x.to_bits() >> 32) as u32;
    if high.wrapping_sub(NEWTON_SQRT_MIN_HIGH) >= NEWTON_SQRT_MAX_HIGH - NEWTON_SQRT_MIN_HIGH {
        return libm::sqrt(x);
    }
    let half = 0.5 * x;
    let mut r = f64::from_bits(u64::from(RSQRT_GUESS_HIGH - (high >> 1)) << 32);
    for _ in 0..3 {
        r *= fused_multiply_add(-half, r * r, 1.5);
    }
    let g = x * r;
    nearest_root(x, fused_multiply_add(0.5 * r, fused_multiply_add(-g, g, x), g))
}

/// The correctly rounded √x, from a double y at most one double away from it (x in
/// [2^-900, 2^900)). Which of y's neighbours y⁻, y⁺ or y itself that is follows from the
/// midpoints m between neighbours, m² = y·y± + (y± − y)²/4: x − y·y± is a multiple of
/// (ulp y)²/2 and the last term is less, so √x > m⁺ exactly when x − y·y⁺ > 0, and √x < m⁻
/// exactly when x − y·y⁻ ≤ 0 (x = m² cannot happen). A fused multiply-add rounds x − y·y±
/// once, which keeps its sign.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
#[inline(always)]
fn nearest_root(x: f64, y: f64) -> f64 {
    let step = y * NEIGHBOUR_STEP;
    let (above, below) = (y + step, y - step);
    if fused_multiply_add(-y, above, x) > 0.0 {
        above
    } else if fused_multiply_add(-y, below, x) <= 0.0 {
        below
    } else {
        y
    }
}

/// Mantissa bits below the high half of `split_in_halves`: 53 − 27 = 26 bits stay above.
const SPLIT_LOW_BITS: u32 = 27;

/// `x` as `high + low`, exactly, with each half at most 26 significant bits (Veltkamp's
/// split, done on the bits): `high` is x rounded to its top 26 bits (half away from zero,
/// by adding half of the cleared range before clearing it; a carry into the exponent is
/// still the correctly rounded value), so |low| ≤ 2^26 units of x's last place, a number of
/// at most 26 bits with its sign. Clearing the low 27 bits without rounding would leave a
/// 27-bit `low`, whose square can need 54 bits.
fn split_in_halves(x: f64) -> (f64, f64) {
    let cleared = (1u64 << SPLIT_LOW_BITS) - 1;
    // Wrapping: only a NaN's bits can carry out of the sign bit, and x − high is NaN then.
    let high = f64::from_bits(x.to_bits().wrapping_add(1u64 << (SPLIT_LOW_BITS - 1)) & !cleared);
    (high, x - high)
}

/// 2^−e for `largest` in [2^e, 2^(e+1)): the power of two that brings a vector's largest
/// component magnitude into [1, 2), read off the exponent bits. The two ends of the range
/// are clamped, harmlessly: the largest normal binade lands in [2, 4), and subnormal or
/// zero magnitudes are multiplied by 2^1023.
pub(crate) fn inverse_binade(largest: f64) -> f64 {
    let biased_exponent = (largest.to_bits() >> 52) & 0x7ff;
    f64::from_bits(2046u64.saturating_sub(biased_exponent).clamp(1, 2046) << 52)
}

/// The largest component magnitude of a finite vector (a plain comparison, as NaN needs
/// no care here).
pub(crate) fn largest_magnitude(v: &Vector3<f64>) -> f64 {
    let larger = |a: f64, b: f64| if a > b { a } else { b };
    larger(larger(v.x.abs(), v.y.abs()), v.z.abs())
}

/// True when no component of the vectors is NaN or infinite: [`all_finite_by_product`] with
/// doubles in hardware (build.rs), else [`all_finite_by_class`]. Both are compiled in tests,
/// and tested alike, on every processor.
#[inline(always)]
pub(crate) fn all_finite(vectors: &[&Vector3<f64>]) -> bool {
    #[cfg(sunsafepoint_hardware_double)]
    let finite = all_finite_by_product(vectors);
    #[cfg(not(sunsafepoint_hardware_double))]
    let finite = all_finite_by_class(vectors);
    finite
}

/// `all_finite` from x·0, which is ±0 for every finite x and NaN for any other: one
/// comparison of the sum tests every component, where a class test of each moves it to
/// integer registers.
#[cfg(any(test, sunsafepoint_hardware_double))]
#[inline(always)]
fn all_finite_by_product(vectors: &[&Vector3<f64>]) -> bool {
    vectors.iter().fold(0.0, |sum, v| sum + (v.x * 0.0 + v.y * 0.0 + v.z * 0.0)) == 0.0
}

/// `all_finite` from a class test of each component: with doubles in software, a
/// multiplication costs more than that test. The `&` evaluates all three (no branch per
/// component).
#[cfg(any(test, not(sunsafepoint_hardware_double)))]
#[inline(always)]
fn all_finite_by_class(vectors: &[&Vector3<f64>]) -> bool {
    vectors.iter().all(|v| v.x.is_finite() & v.y.is_finite() & v.z.is_finite())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The tests' one pseudo-random generator (xorshift64, deterministic): the next 64 bits
    /// of `state`.
    pub(crate) fn draw_bits(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    /// A deterministic uniform draw in [0, 1), from the top 53 bits of [`draw_bits`].
    pub(crate) fn draw(state: &mut u64) -> f64 {
        (draw_bits(state) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// `a × b` from fused multiply-adds (Kahan's algorithm, std's correctly rounded `fma`):
    /// an independent reference for the axis, accurate to 2 ulps per component.
    fn fma_cross(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
        let kahan = |p: f64, q: f64, r: f64, t: f64| {
            let rt = r * t;
            p.mul_add(q, -rt) + (-r).mul_add(t, rt)
        };
        Vector3::new(kahan(a.y, b.z, a.z, b.y), kahan(a.z, b.x, a.x, b.z), kahan(a.x, b.y, a.y, b.x))
    }

    /// `x` as `(m, k)` with x = m · 2^k exactly and m odd (or zero), for any finite x.
    fn mantissa_exponent(x: f64) -> (i128, i32) {
        let bits = x.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i32;
        let fraction = (bits & ((1 << 52) - 1)) as i128;
        let (m, k) = if biased == 0 { (fraction, -1074) } else { (fraction | (1 << 52), biased - 1075) };
        let shift = if m == 0 { 0 } else { m.trailing_zeros() };
        let m = m >> shift;
        (if x.is_sign_negative() { -m } else { m }, k + shift as i32)
    }

    /// A double with a random sign, a random full 52-bit fraction (so the last mantissa bits
    /// are as often odd as even) and a binary exponent within ±`spread` of 0.
    fn full_mantissa(state: &mut u64, spread: u64) -> f64 {
        let fraction = draw_bits(state) >> 12;
        let exponent = 1023 - spread + draw_bits(state) % (2 * spread + 1);
        let sign = draw_bits(state) & (1 << 63);
        f64::from_bits(sign | (exponent << 52) | fraction)
    }

    /// Newton's square root (PowerPC) is correctly rounded: bit for bit the `libm` crate's on
    /// random doubles in every binade of its range [2^-900, 2^900), on the hardest cases to
    /// round (roots a hair above or below a midpoint between neighbouring doubles), within 3
    /// ulps of every power of two (the edges of its range and of the fallback among them) and
    /// on special values; and its last step, `nearest_root`, picks the correctly rounded root from
    /// either neighbour of it as from the root itself.
    // Verifies: SSP-FS-8
    #[test]
    fn newton_sqrt_is_correctly_rounded() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        // Doubles x = M·2^(e-108) from integers with Z² ∓ c = M·2^e, Z odd and 54 bits wide, so
        // that √x is within c/(2Z) of the midpoint Z·2^-55 (in units of the spacing there).
        let mut hard = Vec::new();
        for c in (1..40_000u128).step_by(2) {
            // Below a midpoint: Z² − c² = 2^54 (2^52 + c) and 2^55 (2^53 − c).
            hard.push(((1 << 52) + c, 54));
            hard.push(((1 << 53) - c, 55));
        }
        for k in (7..40_000u128).step_by(8) {
            // Above a midpoint: Z² + k ≡ 0 mod 2^55 (Hensel's lifting of an odd root of −k,
            // which exists for k ≡ 7 mod 8), with Z in [2^53, 2^54).
            let mut z: u128 = 1;
            for bit in 3..55 {
                if (z * z + k) >> bit & 1 == 1 {
                    z += 1 << (bit - 1);
                }
            }
            let modulus = 1u128 << 55;
            for root in [z, modulus - z, (z + (1 << 54)) % modulus, (modulus - z + (1 << 54)) % modulus] {
                if ((1 << 53)..(1 << 54)).contains(&root) {
                    assert_eq!((root * root + k) % modulus, 0);
                    hard.push(((root * root + k) >> 55, 55));
                }
            }
        }
        let mut cases = Vec::new();
        for (mantissa, exponent) in hard {
            assert!(mantissa < 1 << 53);
            for scale in [-840, -2, 0, 2, 800] {
                cases.push(mantissa as f64 * 2f64.powi(exponent + scale - 108));
            }
        }
        // Random fractions in every binade of the range Newton's iteration computes, 224 each
        // (the fallback's inputs are the edges below, not random draws).
        let (first_binade, last_binade) =
            (u64::from(NEWTON_SQRT_MIN_HIGH >> 20), u64::from(NEWTON_SQRT_MAX_HIGH >> 20));
        for biased_exponent in first_binade..last_binade {
            for _ in 0..224 {
                cases.push(f64::from_bits(biased_exponent << 52 | draw_bits(&mut state) >> 12));
            }
        }
        for e in -1074..1024 {
            let p = 2f64.powi(e);
            for step in -3i64..=3 {
                cases.push(f64::from_bits(p.to_bits().wrapping_add_signed(step)));
            }
        }
        cases.extend([0.0, -0.0, 5e-324, f64::MIN_POSITIVE, f64::MAX, f64::INFINITY, -1.0, f64::NAN]);
        let (mut above, mut below) = (0, 0);
        for x in cases {
            let (got, want) = (newton_sqrt(x), libm::sqrt(x));
            assert!(got.to_bits() == want.to_bits() || got.is_nan() && want.is_nan(), "√{x:e}: {got:e}, want {want:e}");
            if ((x.to_bits() >> 32) as u32).wrapping_sub(NEWTON_SQRT_MIN_HIGH)
                < NEWTON_SQRT_MAX_HIGH - NEWTON_SQRT_MIN_HIGH
            {
                for (start, count) in
                    [(f64::from_bits(want.to_bits() + 1), &mut below), (f64::from_bits(want.to_bits() - 1), &mut above)]
                {
                    assert_eq!(nearest_root(x, start).to_bits(), want.to_bits(), "√{x:e} from {start:e}");
                    *count += 1;
                }
                assert_eq!(nearest_root(x, want).to_bits(), want.to_bits(), "√{x:e} from itself");
            }
        }
        assert!(above > 600_000 && below > 600_000, "{above} {below}");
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

    /// Both ways of testing finiteness, on any processor: true for finite vectors (±0,
    /// subnormals, the largest doubles), false as soon as any one component of any one
    /// vector is NaN or ±∞, whichever component (each condition of the class test decides
    /// the outcome on its own: with the other two finite, it alone turns true to false).
    // Verifies: SSP-SM-1
    #[test]
    fn all_finite_is_false_for_any_one_non_finite_component() {
        let finite = [0.0, -0.0, 5e-324, 1.0, -f64::MAX, f64::MAX];
        let bad = [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        for by in [all_finite_by_product, all_finite_by_class] {
            for &x in &finite {
                let v = Vector3::repeat(x);
                assert!(by(&[&v, &Vector3::new(x, 1.0, -2.0)]), "{x:e}");
                for &y in &bad {
                    for component in 0..3 {
                        let mut w = v;
                        w[component] = y;
                        assert!(!by(&[&w]) && !by(&[&v, &w]) && !by(&[&w, &v]), "{w:?}");
                    }
                }
            }
            assert!(by(&[]));
        }
    }

    /// Dekker's product with the split into 26-bit halves is exact: p + e equals a·b as an
    /// integer computation (a·b − p formed in 128-bit integers at the exact product's
    /// exponent), for factors with full 53-bit mantissas, and e is bit for bit what a
    /// correctly rounded fused multiply-add gives, so a build may use either.
    // Verifies: SSP-ACC-7, SSP-FS-7
    #[test]
    fn two_product_error_is_exact() {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        // Products of ordinary size, then products from 2^-1010 to 2^-900, around
        // EXACT_PRODUCT_MIN: exact from it up.
        let ordinary = (0..400_000).map(|_| (full_mantissa(&mut state, 300), full_mantissa(&mut state, 300)));
        let pairs: Vec<(f64, f64)> = ordinary.collect();
        let mut near_underflow = Vec::new();
        for _ in 0..400_000 {
            let a = full_mantissa(&mut state, 300);
            let product_exponent = -1010 + (draw_bits(&mut state) % 110) as i32;
            let b = full_mantissa(&mut state, 0) * 2f64.powi(product_exponent - a.abs().log2().floor() as i32);
            near_underflow.push((a, b));
        }
        for (a, b) in
            pairs.into_iter().chain(near_underflow.into_iter().filter(|(a, b)| (a * b).abs() >= EXACT_PRODUCT_MIN))
        {
            let (p, e) = two_product(a, b);
            assert_eq!(p, a * b);
            let ((ma, ka), (mb, kb), (mp, kp), (me, ke)) =
                (mantissa_exponent(a), mantissa_exponent(b), mantissa_exponent(p), mantissa_exponent(e));
            // With odd mantissas, ka + kb is the exact product's last place, and p and e
            // (where e ≠ 0) are multiples of it.
            let k = ka + kb;
            assert!(kp >= k && (me == 0 || ke >= k), "a = {a:e}, b = {b:e}");
            let exact_remainder = ma * mb - (mp << (kp - k));
            let e_at_k = if me == 0 { 0 } else { me << (ke - k) };
            assert_eq!(e_at_k, exact_remainder, "a = {a:e}, b = {b:e}, e = {e:e}");
            assert_eq!(e.to_bits(), a.mul_add(b, -p).to_bits(), "a = {a:e}, b = {b:e}");
        }
    }

    /// The split's halves add up to x exactly and each has at most 26 significant bits,
    /// also where the rounding carries into the exponent (a fraction of all ones).
    // Verifies: SSP-ACC-7
    #[test]
    fn split_halves_are_exact_and_26_bits_wide() {
        let significant_bits = |x: f64| {
            let (m, _) = mantissa_exponent(x);
            let m = m.unsigned_abs();
            if m == 0 {
                0
            } else {
                128 - m.leading_zeros()
            }
        };
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let all_ones = f64::from_bits(0x3FFF_FFFF_FFFF_FFFF);
        for x in (0..100_000).map(|_| full_mantissa(&mut state, 300)).chain([all_ones, -all_ones, 1.0, 0.0]) {
            let (high, low) = split_in_halves(x);
            assert_eq!(high + low, x);
            assert!(significant_bits(high) <= 26 && significant_bits(low) <= 26, "{x:e} = {high:e} + {low:e}");
        }
    }

    /// The axis of eq. (1) from u × ŝc, against an FMA cross product, for s from about
    /// 1e-14 rad (`NEAR_COLLINEAR_SQUARED`) to 1 rad of −ŝc and of ŝc, any axis, |s| in
    /// [2^-32, 2^32]; below that bound, the exact cross product `cross_from_exact_products`, for s one to a
    /// few ulps from −ŝc.
    // Verifies: SSP-ACC-8, SSP-FS-7
    #[test]
    fn axis_is_accurate_up_to_opposition() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut worst: f64 = 0.0;
        for case in 0..100_000 {
            let c = Vector3::new(draw(&mut state) - 0.5, draw(&mut state) - 0.5, draw(&mut state) - 0.5).normalize();
            let side = if case % 2 == 0 { -1.0 } else { 1.0 };
            let angle = 10f64.powf(-14.0 + 14.0 * draw(&mut state)).min(1.5);
            let perpendicular =
                c.cross(&Vector3::new(draw(&mut state), draw(&mut state), draw(&mut state))).normalize();
            let size = 2f64.powf(64.0 * draw(&mut state) - 32.0);
            let s = (c * (side * angle.cos()) + perpendicular * angle.sin()) * size;
            let n = s.norm();
            let d = s.dot(&c);
            if s.cross(&c).norm_squared() < NEAR_COLLINEAR_SQUARED * n * n {
                continue;
            }
            let cross = cross_with_axis(&s, &c, if d >= 0.0 { n } else { -n });
            let axis = unit_vector(&cross, norm_of_small(&cross));
            let reference = fma_cross(&s, &c).normalize();
            worst = worst.max((axis - reference).amax());
        }
        let mut check_near = |s: Vector3<f64>, c: &Vector3<f64>| {
            let cross = cross_from_exact_products(&s, c);
            let norm = norm_of_small(&cross);
            if norm != 0.0 {
                worst = worst.max((unit_vector(&cross, norm) - fma_cross(&s, c).normalize()).amax());
            }
        };
        for _ in 0..2_000 {
            let c = Vector3::new(draw(&mut state) - 0.5, draw(&mut state) - 0.5, draw(&mut state) - 0.5).normalize();
            for (component, side) in (0..3).flat_map(|component| [(component, -1.0), (component, 1.0)]) {
                let mut s = c * side;
                s[component] = f64::from_bits(s[component].to_bits() + 1 + (draw(&mut state) * 4.0) as u64);
                check_near(s, &c);
            }
        }
        assert!(worst <= 4.0 * f64::EPSILON, "worst component difference {worst:e}");
    }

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
