//! Vectors scaled by powers of two and tested for finiteness, from their exponent bits or
//! plain comparisons.

use super::sqrt::length;
use nalgebra::Vector3;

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

/// 2^−e for a finite `largest` in [2^e, 2^(e+1)): the power of two that brings a vector's
/// largest component magnitude into [1, 2), read off the exponent bits. The two ends of the
/// range are clamped, harmlessly: the largest normal binade lands in [2, 4), and subnormal
/// or zero magnitudes are multiplied by 2^1023. Without a branch: for a finite `largest`
/// the biased exponent is at most 2046, so only 2046 − 2046 = 0 needs raising to 1 (2^−1022).
pub(crate) fn inverse_binade(largest: f64) -> f64 {
    let biased_exponent = ((largest.to_bits() >> 52) as u32) & 0x7ff;
    let power = 2046u32.wrapping_sub(biased_exponent);
    f64::from_bits(u64::from(power + (power.wrapping_sub(1) >> 31)) << 52)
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
mod tests {
    use super::*;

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
}
