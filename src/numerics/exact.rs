//! Exact products and what is built on them. [`two_product`] is exact: p + e = a·b
//! wherever |p| ≥ 2^-968 (Dekker's product with Veltkamp's 26-bit split, or the processor's
//! fused multiply-add, with the same bits), checked in 128-bit integers
//! (`two_product_error_is_exact`). [`cross_with_axis`] and [`cross_from_exact_products`]
//! give s × ŝc with its axis within 4 ε per component of a fused-multiply-add reference,
//! from 1 rad down to one ulp from ±ŝc (`axis_is_accurate_up_to_opposition`).

use nalgebra::Vector3;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::tests::{draw, draw_bits};
    use crate::numerics::vectors::{norm_of_small, unit_vector};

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
}
