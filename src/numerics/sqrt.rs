//! Correctly rounded square roots: the processor's instruction where it has one for
//! doubles, Newton's iteration on the fused multiply-add where it has that and no square
//! root (PowerPC, `newton_sqrt`), else the `libm` crate's (build.rs chooses). `newton_sqrt`
//! is tested bit for bit against `libm::sqrt` (`newton_sqrt_is_correctly_rounded`: every
//! binade of its range [2^-900, 2^900), the hardest cases to round, the edges of its range
//! and of the fallback); the cross test compares the other processors' bits with x86-64's.

use nalgebra::Vector3;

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
/// correctly rounded root, which `nearest_root` picks. Never inlined: one copy, whose rare
/// outcomes (the fallback, a neighbour picked) the calls of every site exercise together.
#[cfg(any(test, sunsafepoint_fma_sqrt))]
#[inline(never)]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::tests::draw_bits;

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
}
