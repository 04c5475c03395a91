//! The specular power `x^n`: `x = min(1, cos α)` in `(0, 1]`, `n` the shininess (`n ≥ 0`).
//! One rule for every model and kernel, one point or `L` lanes at a time.
//!
//! In: `x` (or `L` of them) and `n`. Out: `x^n` in the same precision.
//!
//! - **f64**, the reference: the platform's `powf` (correct to about half an ulp).
//! - **f32**, the fast path: when `n` is an integer up to [`SQUARING_LIMIT`] (the lecture's
//!   exponents, 1 to a few hundred, always are), `x` is raised by repeated squaring in f64
//!   and rounded once to f32. Every f64 product is within `2⁻⁵³` of its exact value and the
//!   errors of `k` squarings add up to `2ᵏ·2⁻⁵³`, so before rounding the power is within
//!   `2n·2⁻⁵³` (relative) of `x^n`: after rounding, within half an f32 ulp plus `2n·2⁻⁵³`
//!   (relative), [`F32_POWER_BOUND`]; a correctly rounded power except when the exact value
//!   lies that close to a rounding boundary. The lane form does per lane the one-point form's
//!   operations in its order, written so that the compiler turns it into SIMD code (the
//!   platform's `powf` is a scalar call per lane); any other `n`: `powf`.
//!
//! The one-point form is the lane form with one lane, so the two agree bit for bit, and a
//! model that lights eight points at a time gives the colours of one that lights one.

/// The largest exponent the f32 power raises by squaring (16 squarings at most); beyond it,
/// and for exponents that are not integers, `powf`.
pub const SQUARING_LIMIT: u32 = 1 << 16;

/// The f32 power's error bound: `|power(x, n) − x^n| ≤ ½ ulp(x^n) + F32_POWER_BOUND · n · x^n`.
pub const F32_POWER_BOUND: f64 = 2.0 / (1u64 << 53) as f64;

/// `n` as the integer exponent the f32 power squares by, if it is one.
fn integer_exponent(n: f32) -> Option<u32> {
    let e = n as u32; // saturating: NaN and negative exponents give 0, caught by the equality
    (e as f32 == n && e <= SQUARING_LIMIT).then_some(e)
}

/// `x^n` lane by lane in f32 (see the module's rule) in the `wanted` lanes. The others are
/// unspecified: raised with the rest when squaring (which costs nothing), 0 when the exponent
/// takes `powf` (a call skipped). No mask is applied after the squaring loop: a mask of
/// `bool`s kept alive across it made the eight-lane kernels 1.3–1.6× slower with one light,
/// 1.7–2× with eight (criterion, `benches/phong.rs`); the caller zeroes the lanes it does not want from its own inputs
/// ([`specular_factors`](crate::illum::specular_factors)). Inlined, so that it is compiled
/// for the caller's [`Simd`](super::simd::Simd) level.
#[inline(always)]
pub fn f32_powers<const L: usize>(x: [f32; L], n: f32, wanted: [bool; L]) -> [f32; L] {
    let Some(mut e) = integer_exponent(n) else {
        return std::array::from_fn(|k| if wanted[k] { x[k].powf(n) } else { 0.0 });
    };
    if e == 0 {
        return [1.0; L];
    }
    // Right-to-left binary powering: per bit of `e` from the lowest, `power *= base` where
    // the bit is set, then `base *= base` while bits remain. Up to the lowest set bit `power`
    // is 1 and `1 · base` is `base` exactly, so those squarings run as a loop of their own and
    // `power` starts as `base`: the same products, without a bit test per squaring (the test
    // and its branch were a fifth of the eight-lane kernels' instructions for n = 32).
    let mut base = x.map(f64::from);
    let lowest = e.trailing_zeros();
    for _ in 0..lowest {
        square(&mut base);
    }
    let mut power = base;
    e >>= lowest + 1;
    while e != 0 {
        square(&mut base);
        if e & 1 == 1 {
            for k in 0..L {
                power[k] *= base[k];
            }
        }
        e >>= 1;
    }
    power.map(|p| p as f32)
}

/// `b ← b²` lane by lane.
#[inline(always)]
fn square<const L: usize>(base: &mut [f64; L]) {
    for b in base {
        *b *= *b;
    }
}

/// `x^n` in f32: [`f32_powers`] of one lane.
pub fn f32_power(x: f32, n: f32) -> f32 {
    f32_powers([x], n, [true])[0]
}

/// `x^n` lane by lane in f64: `powf` per `wanted` lane (0 in the others). Never inlined:
/// in the kernels' lane loop, the calls would make it spill its vectors around each one.
#[inline(never)]
pub fn f64_powers<const L: usize>(x: [f64; L], n: f64, wanted: [bool; L]) -> [f64; L] {
    let mut power = [0.0; L];
    for k in 0..L {
        if wanted[k] {
            power[k] = x[k].powf(n);
        }
    }
    power
}

/// `x^n` in f64: `powf`.
pub fn f64_power(x: f64, n: f64) -> f64 {
    x.powf(n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The f32 values either side of `r` (> 0, finite): its rounding interval's widest ulp.
    fn ulp(r: f32) -> f64 {
        let up = f32::from_bits(r.to_bits() + 1);
        let down = f32::from_bits(r.to_bits().saturating_sub(1));
        (f64::from(up) - f64::from(r)).max(f64::from(r) - f64::from(down))
    }

    /// `|power − x^n|` against the bound, with f64's `powf` as the exact value (itself within
    /// an f64 ulp, `2⁻⁵²` relative).
    fn within_bound(x: f32, n: u32) -> Result<(), TestCaseError> {
        let power = f32_power(x, n as f32);
        let exact = f64::from(x).powf(f64::from(n));
        let bound = 0.5 * ulp(exact as f32) + (F32_POWER_BOUND * f64::from(n) + 2f64.powi(-52)) * exact;
        let error = (f64::from(power) - exact).abs();
        prop_assert!(
            error <= bound,
            "{x}^{n}: {power} vs {exact}, error {error:e} > bound {bound:e}"
        );
        Ok(())
    }

    proptest! {
        #![proptest_config(crate::testing::config(2000))]

        #[test]
        fn the_f32_power_is_within_half_an_ulp_and_its_squaring_bound_of_the_exact_power(
            x in 1e-3_f32..=1.0,
            n in 0_u32..=512,
        ) {
            within_bound(x, n)?;
        }

        #[test]
        fn the_f32_power_is_within_its_bound_for_any_x_in_0_1_and_exponents_to_the_limit(
            bits in 1_u32..=1.0_f32.to_bits(),
            n in 0_u32..=SQUARING_LIMIT,
        ) {
            within_bound(f32::from_bits(bits), n)?;
        }

        #[test]
        fn eight_f32_powers_at_a_time_equal_the_one_point_power_bit_for_bit(
            x in proptest::array::uniform8(0.0_f32..=1.0),
            n in prop_oneof![0_u32..=300, Just(SQUARING_LIMIT)].prop_map(|n| n as f32),
        ) {
            let lanes = f32_powers(x, n, [true; 8]);
            for k in 0..8 {
                prop_assert_eq!(lanes[k].to_bits(), f32_power(x[k], n).to_bits());
            }
        }
    }

    /// The binary powering as first written: a bit test per squaring, `power` from 1.
    fn powering_bit_by_bit(x: f32, mut e: u32) -> f32 {
        let (mut base, mut power) = (f64::from(x), 1.0_f64);
        while e != 0 {
            if e & 1 == 1 {
                power *= base;
            }
            e >>= 1;
            if e != 0 {
                base *= base;
            }
        }
        power as f32
    }

    proptest! {
        #![proptest_config(crate::testing::config(2000))]

        #[test]
        fn the_power_squares_as_bit_by_bit_binary_powering_does_bit_for_bit(
            x in prop_oneof![0.0_f32..=1.0, Just(0.0), Just(1.0), Just(f32::MIN_POSITIVE), Just(f32::NAN)],
            n in prop_oneof![0_u32..=300, Just(SQUARING_LIMIT), Just(1 << 15), Just(3 << 14)],
        ) {
            let expected = powering_bit_by_bit(x, n);
            prop_assert_eq!(f32_power(x, n as f32).to_bits(), expected.to_bits(), "{}^{}", x, n);
            let lanes = f32_powers([x; 8], n as f32, [true; 8]);
            prop_assert!(lanes.iter().all(|p| p.to_bits() == expected.to_bits()), "{}^{}", x, n);
        }
    }

    #[test]
    fn exponents_that_are_not_small_integers_take_powf() {
        for n in [
            2.5_f32,
            0.5,
            1e-3,
            (SQUARING_LIMIT + 1) as f32,
            1e9,
            -2.0,
            f32::INFINITY,
        ] {
            for x in [0.3_f32, 0.999, 1.0, 1e-20] {
                assert_eq!(f32_power(x, n).to_bits(), x.powf(n).to_bits(), "{x}^{n}");
                assert_eq!(f32_powers([x; 8], n, [true; 8]), [x.powf(n); 8], "{x}^{n}");
            }
        }
        assert!(f32_power(0.5, f32::NAN).is_nan());
    }

    #[test]
    fn the_zeroth_power_is_one_in_both_precisions_as_powf_has_it() {
        for x in [1e-30_f32, 0.25, 1.0] {
            assert_eq!(f32_power(x, 0.0), 1.0);
            assert_eq!(f32_power(x, -0.0), 1.0);
            assert_eq!(f64_power(f64::from(x), 0.0), 1.0);
        }
    }

    #[test]
    fn wanted_lanes_are_the_one_point_power_and_skipped_powf_lanes_zero() {
        let wanted = [true, false, true, true, false, false, true, false];
        for n in [3.0_f32, 2.5, 100_000.0] {
            let squared = integer_exponent(n).is_some();
            let powers = f32_powers([0.5; 8], n, wanted);
            for k in 0..8 {
                // the squaring raises every lane; `powf` is skipped where not wanted
                let expected = if wanted[k] || squared {
                    f32_power(0.5, n)
                } else {
                    0.0
                };
                assert_eq!(powers[k].to_bits(), expected.to_bits(), "n = {n}, lane {k}");
            }
            let powers = f64_powers([0.5; 8], f64::from(n), wanted);
            for k in 0..8 {
                let expected = if wanted[k] {
                    0.5_f64.powf(f64::from(n))
                } else {
                    0.0
                };
                assert_eq!(powers[k].to_bits(), expected.to_bits(), "n = {n}, lane {k}");
            }
        }
    }

    /// `N·L` and `cos α` either side of 0, so that the zero-specular rule cuts some lanes.
    fn cosines() -> impl Strategy<Value = [f32; 8]> {
        proptest::array::uniform8(prop_oneof![-1.0_f32..=1.0, Just(0.0), Just(-0.0), Just(1.5)])
    }

    proptest! {
        #![proptest_config(crate::testing::config(500))]

        #[test]
        fn eight_specular_factors_equal_the_one_point_factor_and_the_rule_zeroes_lanes_the_power_raised(
            n_dot_l in cosines(),
            cos_alpha in cosines(),
            n in prop_oneof![0_u32..=64, Just(SQUARING_LIMIT)].prop_map(|n| n as f32),
        ) {
            use crate::illum::{specular_factor, specular_factors};
            let lanes = specular_factors(n_dot_l, cos_alpha, n);
            let wide = specular_factors(n_dot_l.map(f64::from), cos_alpha.map(f64::from), f64::from(n));
            for k in 0..8 {
                let one = specular_factor(n_dot_l[k], cos_alpha[k], n);
                prop_assert_eq!(lanes[k].to_bits(), one.to_bits(), "f32 lane {}", k);
                let one = specular_factor(f64::from(n_dot_l[k]), f64::from(cos_alpha[k]), f64::from(n));
                prop_assert_eq!(wide[k].to_bits(), one.to_bits(), "f64 lane {}", k);
                if n_dot_l[k] <= 0.0 || cos_alpha[k] <= 0.0 {
                    prop_assert_eq!(lanes[k], 0.0);
                }
            }
        }
    }

    #[test]
    fn the_f64_power_is_the_platforms_powf_bit_for_bit() {
        for (x, n) in [(0.3_f64, 32.0), (0.999, 1000.0), (1e-3, 2.5), (1.0, 7.0)] {
            assert_eq!(f64_power(x, n).to_bits(), x.powf(n).to_bits());
            assert_eq!(f64_powers([x; 8], n, [true; 8]), [x.powf(n); 8]);
        }
    }

    #[test]
    fn small_integer_powers_are_exact_when_the_product_is_representable() {
        // 0.5^n and 0.75^2 are exact in f32: squaring must give them exactly.
        for n in 0..=100_u32 {
            assert_eq!(f32_power(0.5, n as f32), 0.5_f32.powi(n as i32), "0.5^{n}");
        }
        assert_eq!(f32_power(0.75, 2.0), 0.5625);
        assert_eq!(f32_power(1.0, SQUARING_LIMIT as f32), 1.0);
    }
}
