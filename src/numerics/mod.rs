//! The float toolbox under the guidance law (`guidance`), a module per toolbox: `sqrt`
//! (correctly rounded square roots), `exact` (exact products and the cross products near
//! collinearity built on them), `atan` (the arctangent of a ratio) and `vectors`
//! (scaling by powers of two, finiteness). No memo equation is here; each function states
//! what it guarantees, and each module's tests check it against independent arithmetic.
//!
//! `#[inline(always)]` stays on a function only where taking it off cost instructions per
//! update on x86-64 (callgrind), the Cortex-M4F or PowerPC (QEMU); docs/performance.md.

mod atan;
mod exact;
mod sqrt;
mod vectors;

pub(crate) use atan::{atan_of_ratio, pi_minus};
pub(crate) use exact::{cross_from_exact_products, cross_with_axis, NEAR_COLLINEAR_SQUARED};
pub(crate) use sqrt::{length, sqrt};
pub(crate) use vectors::{all_finite, inverse_binade, largest_magnitude, norm_of_small, unit_vector};

/// The tests' pseudo-random draws, shared by the toolbox's tests and the guidance law's.
#[cfg(test)]
pub(crate) mod tests {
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
}
