//! The specular power `x^n`: `x = min(1, cos α)` in `(0, 1]`, `n` the shininess (`n ≥ 0`).
//! One rule for every model and kernel, one point or `L` lanes at a time.
//!
//! In: `x` (or `L` of them) and `n`. Out: `x^n` in the same precision.
//!
//! - **f64**, the reference: when `n` is an integer up to [`SQUARING_LIMIT`], binary powering
//!   in double-double arithmetic (`hi + lo`, about 106 bits). Each square, and each product
//!   by `x`, is exact before its low-order terms are dropped (the rounded product and its
//!   exact error, a fused multiply-add: the same bits at every instruction-set level), then
//!   within `1.5·2⁻¹⁰⁴` (relative) of the exact one; from `x` to `x^n` the errors add up to
//!   below `n·2⁻¹⁰³` ([`F64_POWER_BOUND`]) while `x^n ≥` [`F64_POWER_NORMAL`]. The power is
//!   `hi`, the pair rounded: `x^n` correctly rounded except when it lies within `n·2⁻¹⁰³`
//!   (relative) of the midpoint of two doubles, and always within half an ulp plus that.
//!   (The platform's `powf`, the rule before, is a scalar call per lane, within 0.52 ulp in
//!   glibc.) Any other `n`: `powf`.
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

/// The f64 power's error bound before its rounding (`2⁻¹⁰³`): the double-double `x^n` is within
/// `F64_POWER_BOUND · n · x^n` of the exact power while `x^n ≥` [`F64_POWER_NORMAL`], so
/// `|power(x, n) − x^n| ≤ ½ ulp(x^n) + F64_POWER_BOUND · n · x^n`.
pub const F64_POWER_BOUND: f64 = f64::from_bits((1023 - 103) << 52);

/// Down to this power (`2⁻⁹⁶⁸`) every product of the f64 power's double-doubles is exact
/// before rounding; below it (a specular term of no weight) the power is within `2⁻¹⁰⁵⁰`
/// of `x^n` besides the bound above.
pub const F64_POWER_NORMAL: f64 = f64::from_bits((1023 - 968) << 52);

/// `n` (an f32 or f64 exponent) as the integer exponent the powers raise by, if it is one.
fn integer_exponent(n: f64) -> Option<u32> {
    let e = n as u32; // saturating: NaN and negative exponents give 0, caught by the equality
    (f64::from(e) == n && e <= SQUARING_LIMIT).then_some(e)
}

/// A shininess `n` as the lane powers raise by it ([`f32_powers`], [`f64_powers`]): `n` and
/// the integer exponent it is, if it is one up to [`SQUARING_LIMIT`]. Decided once where `n`
/// is fixed (a kernel keeps one per material), not at every call: redone per batch and light
/// in the eight-lane kernels, the test and its conversions were 13 of the 276 instructions of
/// a one-light batch of eight (f32, callgrind).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponent<T> {
    n: T,
    integer: Option<u32>,
}

impl<T: super::Real> Exponent<T> {
    pub fn new(n: T) -> Self {
        Exponent {
            n,
            integer: integer_exponent(n.to_f64()),
        }
    }

    /// The shininess `n` itself.
    pub fn n(self) -> T {
        self.n
    }
}

/// `x^n` lane by lane in f32 (see the module's rule) in the `wanted` lanes. The others are
/// unspecified: raised with the rest when squaring (which costs nothing), 0 when the exponent
/// takes `powf` (a call skipped). No mask is applied after the squaring loop: a mask of
/// `bool`s kept alive across it made the eight-lane kernels 1.3–1.6× slower with one light,
/// 1.7–2× with eight (criterion, `benches/phong.rs`); the caller zeroes the lanes it does not want from its own inputs
/// ([`specular_factors`](crate::illum::specular_factors)). Inlined, so that it is compiled
/// for the caller's [`Simd`](super::simd::Simd) level.
#[inline(always)]
pub fn f32_powers<const L: usize>(x: [f32; L], exponent: Exponent<f32>, wanted: [bool; L]) -> [f32; L] {
    let Some(mut e) = exponent.integer else {
        let n = exponent.n;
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
    f32_powers([x], Exponent::new(n), [true])[0]
}

/// `x^n` lane by lane in f64 (see the module's rule) in the `wanted` lanes; the others are
/// unspecified (raised with the rest when powering, 0 when the exponent takes `powf`).
/// Inlined, so that it is compiled for the caller's [`Simd`](super::simd::Simd) level.
#[inline(always)]
pub fn f64_powers<const L: usize>(x: [f64; L], exponent: Exponent<f64>, wanted: [bool; L]) -> [f64; L] {
    match exponent.integer {
        Some(e) => double_double_powers(x, e).0,
        None => powf_lanes(x, exponent.n, wanted),
    }
}

/// `powf` per `wanted` lane, 0 in the others. Never inlined: in the kernels' lane loop, the
/// calls would make it spill its vectors around each one.
#[inline(never)]
fn powf_lanes<const L: usize>(x: [f64; L], n: f64, wanted: [bool; L]) -> [f64; L] {
    std::array::from_fn(|k| if wanted[k] { x[k].powf(n) } else { 0.0 })
}

/// `x^e` lane by lane as double-doubles `hi + lo` (`hi` the sum rounded to f64, `|lo| ≤ ½
/// ulp(hi)`): left-to-right binary powering, per bit of `e` below its highest a square, then
/// a product by `x` where the bit is set. Each square and product is exact before its
/// low-order terms are dropped (the rounded product and its error by a fused multiply-add)
/// and then within `1.5 · 2⁻¹⁰⁴` (relative) of the exact one; the errors of `e`'s powering
/// add up to below `n · 2⁻¹⁰³` ([`F64_POWER_BOUND`]) while no value falls below
/// [`F64_POWER_NORMAL`].
#[inline(always)]
fn double_double_powers<const L: usize>(x: [f64; L], e: u32) -> ([f64; L], [f64; L]) {
    if e == 0 {
        return ([1.0; L], [0.0; L]);
    }
    let (mut hi, mut lo) = (x, [0.0; L]);
    for bit in (0..31 - e.leading_zeros()).rev() {
        for k in 0..L {
            (hi[k], lo[k]) = square_double_double(hi[k], lo[k]);
        }
        if (e >> bit) & 1 == 1 {
            for k in 0..L {
                (hi[k], lo[k]) = times_double(hi[k], lo[k], x[k]);
            }
        }
    }
    (hi, lo)
}

/// The exact product `a · b = p + error` (`p` the rounded product; `error` a fused
/// multiply-add, exact while the product's bits stay within f64's normal range).
#[inline(always)]
fn exact_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// `(hi + lo)²` as a double-double: the exact `hi²` plus `2 hi lo` (`lo²` dropped), summed
/// into `hi + lo` again (`|hi²| ≥` the rest, so the quick two-sum is exact).
#[inline(always)]
fn square_double_double(hi: f64, lo: f64) -> (f64, f64) {
    let (p, error) = exact_product(hi, hi);
    quick_two_sum(p, error + 2.0 * hi * lo)
}

/// `(hi + lo) · x` as a double-double: the exact `hi · x` plus `lo · x`.
#[inline(always)]
fn times_double(hi: f64, lo: f64, x: f64) -> (f64, f64) {
    let (p, error) = exact_product(hi, x);
    quick_two_sum(p, error + lo * x)
}

/// `a + b = s + e` exactly for `|a| ≥ |b|`, `s` the rounded sum.
#[inline(always)]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// `x^n` in f64: [`f64_powers`] of one lane.
pub fn f64_power(x: f64, n: f64) -> f64 {
    f64_powers([x], Exponent::new(n), [true])[0]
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
            let lanes = f32_powers(x, Exponent::new(n), [true; 8]);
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
            let lanes = f32_powers([x; 8], Exponent::new(n as f32), [true; 8]);
            prop_assert!(lanes.iter().all(|p| p.to_bits() == expected.to_bits()), "{}^{}", x, n);
        }
    }

    #[test]
    fn exponents_that_are_not_small_integers_take_powf_in_both_precisions() {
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
                assert_eq!(
                    f32_powers([x; 8], Exponent::new(n), [true; 8]),
                    [x.powf(n); 8],
                    "{x}^{n}"
                );
                let (x, n) = (f64::from(x), f64::from(n));
                assert_eq!(f64_power(x, n).to_bits(), x.powf(n).to_bits(), "{x}^{n}");
                assert_eq!(
                    f64_powers([x; 8], Exponent::new(n), [true; 8]),
                    [x.powf(n); 8],
                    "{x}^{n}"
                );
            }
        }
        assert!(f32_power(0.5, f32::NAN).is_nan());
        assert!(f64_power(0.5, f64::NAN).is_nan());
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
            let squared = integer_exponent(f64::from(n)).is_some();
            let powers = f32_powers([0.5; 8], Exponent::new(n), wanted);
            for k in 0..8 {
                // the squaring raises every lane; `powf` is skipped where not wanted
                let expected = if wanted[k] || squared {
                    f32_power(0.5, n)
                } else {
                    0.0
                };
                assert_eq!(powers[k].to_bits(), expected.to_bits(), "n = {n}, lane {k}");
            }
            let powers = f64_powers([0.5; 8], Exponent::new(f64::from(n)), wanted);
            for k in 0..8 {
                let expected = if wanted[k] || squared {
                    f64_power(0.5, f64::from(n))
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
            let lanes = specular_factors(n_dot_l, cos_alpha, Exponent::new(n));
            let wide = specular_factors(
                n_dot_l.map(f64::from),
                cos_alpha.map(f64::from),
                Exponent::new(f64::from(n)),
            );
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

    /// A natural number in 64-bit limbs, least significant first: just what the exact
    /// powers below need.
    #[derive(Clone, Debug, PartialEq, Eq)]
    struct Natural(Vec<u64>);

    impl Natural {
        fn from(v: u64) -> Self {
            Natural(vec![v]).trimmed()
        }
        fn trimmed(mut self) -> Self {
            while self.0.last() == Some(&0) {
                self.0.pop();
            }
            self
        }
        fn times(&self, o: &Natural) -> Natural {
            let mut out = vec![0_u64; self.0.len() + o.0.len() + 1];
            for (i, &a) in self.0.iter().enumerate() {
                let mut carry = 0_u128;
                for (j, &b) in o.0.iter().enumerate() {
                    let t = u128::from(a) * u128::from(b) + u128::from(out[i + j]) + carry;
                    out[i + j] = t as u64;
                    carry = t >> 64;
                }
                out[i + o.0.len()] = carry as u64;
            }
            Natural(out).trimmed()
        }
        fn shifted(&self, bits: u32) -> Natural {
            let (limbs, bits) = ((bits / 64) as usize, bits % 64);
            let mut out = vec![0_u64; limbs];
            let mut carry = 0_u64;
            for &a in &self.0 {
                out.push((a << bits) | carry);
                carry = if bits == 0 { 0 } else { a >> (64 - bits) };
            }
            out.push(carry);
            Natural(out).trimmed()
        }
        fn plus(&self, o: &Natural) -> Natural {
            let mut out = Vec::new();
            let mut carry = 0_u128;
            for i in 0..self.0.len().max(o.0.len()) + 1 {
                let t =
                    u128::from(*self.0.get(i).unwrap_or(&0)) + u128::from(*o.0.get(i).unwrap_or(&0)) + carry;
                out.push(t as u64);
                carry = t >> 64;
            }
            Natural(out).trimmed()
        }
        /// `self − o` for `self ≥ o`.
        fn minus(&self, o: &Natural) -> Natural {
            let mut out = Vec::new();
            let mut borrow = 0_i128;
            for i in 0..self.0.len() {
                let t = i128::from(self.0[i]) - i128::from(*o.0.get(i).unwrap_or(&0)) - borrow;
                borrow = i128::from(t < 0);
                out.push((t + (borrow << 64)) as u64);
            }
            Natural(out).trimmed()
        }
        fn compare(&self, o: &Natural) -> std::cmp::Ordering {
            self.0
                .len()
                .cmp(&o.0.len())
                .then_with(|| self.0.iter().rev().cmp(o.0.iter().rev()))
        }
        fn distance(&self, o: &Natural) -> Natural {
            if self.compare(o).is_ge() {
                self.minus(o)
            } else {
                o.minus(self)
            }
        }
    }

    /// The least scale of the exact comparisons: every double met, and every midpoint
    /// between two, times `2^SCALE` is an integer.
    const SCALE: i32 = 1100;

    /// `|v| · 2^scale` exactly (`v` finite, `scale ≥ SCALE`).
    fn scaled(v: f64, scale: i32) -> Natural {
        let (mantissa, exponent) = mantissa_and_exponent(v.abs());
        Natural::from(mantissa).shifted((exponent + scale) as u32)
    }

    /// `v = mantissa · 2^exponent` (`v ≥ 0` finite).
    fn mantissa_and_exponent(v: f64) -> (u64, i32) {
        let bits = v.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i32;
        let fraction = bits & ((1 << 52) - 1);
        match biased {
            0 => (fraction, -1074),
            _ => (fraction | (1 << 52), biased - 1075),
        }
    }

    /// `x^n · 2^scale` exactly and the scale, at least [`SCALE`] and enough for the exact
    /// power's bits (`0 < x ≤ 1`), by binary powering of the integer mantissa.
    fn exact_power(x: f64, n: u32) -> (Natural, i32) {
        let (mantissa, exponent) = mantissa_and_exponent(x);
        let zeros = mantissa.trailing_zeros();
        let (mantissa, exponent) = (mantissa >> zeros, exponent + zeros as i32);
        let scale = SCALE.max(-exponent * n as i32);
        let (mut power, mut base, mut e) = (Natural::from(1), Natural::from(mantissa), n);
        while e != 0 {
            if e & 1 == 1 {
                power = power.times(&base);
            }
            base = base.times(&base);
            e >>= 1;
        }
        // x^n = mantissa^n · 2^(exponent n)
        (power.shifted((scale + exponent * n as i32) as u32), scale)
    }

    /// The exact-arithmetic checks of one power: the double-double within its bound of
    /// `x^n` (above [`F64_POWER_NORMAL`]), and the power the correctly rounded `x^n` unless
    /// `x^n` lies within that bound of the midpoint of two doubles.
    fn check_against_exact(x: f64, n: u32) -> Result<(), TestCaseError> {
        let (exact, scale) = exact_power(x, n);
        let scaled = |v: f64| scaled(v, scale);
        let ([hi], [lo]) = double_double_powers([x], n);
        prop_assert_eq!(f64_power(x, f64::from(n)).to_bits(), hi.to_bits());
        // |hi + lo − x^n| ≤ n 2⁻¹⁰³ x^n, in integers: |H ± L − X| · 2¹⁰³ ≤ n X
        let pair = if lo >= 0.0 {
            scaled(hi).plus(&scaled(lo))
        } else {
            scaled(hi).minus(&scaled(lo))
        };
        let error = pair.distance(&exact).shifted(103);
        let allowed = exact.times(&Natural::from(u64::from(n.max(1))));
        prop_assert!(
            error.compare(&allowed).is_le(),
            "{}^{}: the double-double is outside its bound",
            x,
            n
        );
        // correctly rounded: x^n between the midpoints below and above hi (2 X against
        // hi + its neighbours), unless it lies within the bound of one
        let below = scaled(hi).plus(&scaled(f64::from_bits(hi.to_bits() - 1)));
        let above = scaled(hi).plus(&scaled(f64::from_bits(hi.to_bits() + 1)));
        let twice = exact.shifted(1);
        let near = |midpoint: &Natural| midpoint.distance(&twice).shifted(102).compare(&allowed).is_le();
        let rounded = twice.compare(&below).is_ge() && twice.compare(&above).is_le();
        prop_assert!(
            rounded || near(&below) || near(&above),
            "{}^{} = {} is not x^n rounded",
            x,
            n,
            hi
        );
        Ok(())
    }

    proptest! {
        #![proptest_config(crate::testing::config(300))]

        #[test]
        fn the_f64_power_is_the_exact_power_rounded_and_its_double_double_within_the_bound(
            x in prop_oneof![0.25_f64..=1.0, 0.999_f64..=1.0, (1_u64..1 << 20).prop_map(|k| 1.0 - k as f64 * f64::EPSILON / 2.0)],
            n in prop_oneof![0_u32..=128, 129_u32..=600],
        ) {
            prop_assume!(x.powf(f64::from(n)) >= 2.0 * F64_POWER_NORMAL);
            check_against_exact(x, n)?;
        }

        #[test]
        fn the_f64_power_is_within_an_ulp_of_powf_for_any_x_in_0_1_and_exponents_to_the_limit(
            bits in 1_u64..=1.0_f64.to_bits(),
            n in prop_oneof![0_u32..=600, 0_u32..=SQUARING_LIMIT],
        ) {
            let x = f64::from_bits(bits);
            let (power, reference) = (f64_power(x, f64::from(n)), x.powf(f64::from(n)));
            let ulp = |r: f64| f64::from_bits(r.to_bits() + 1) - r;
            let allowed = if reference >= F64_POWER_NORMAL { ulp(reference) } else { 2f64.powi(-1050) + ulp(reference) };
            prop_assert!((power - reference).abs() <= allowed, "{}^{}: {} vs powf {}", x, n, power, reference);
        }

        #[test]
        fn eight_f64_powers_at_a_time_equal_the_one_point_power_bit_for_bit(
            x in proptest::array::uniform8(prop_oneof![0.0_f64..=1.0, Just(0.0), Just(1.0), Just(f64::NAN), -1.0_f64..0.0]),
            n in prop_oneof![0_u32..=300, Just(SQUARING_LIMIT)].prop_map(f64::from),
        ) {
            let lanes = f64_powers(x, Exponent::new(n), [true; 8]);
            for k in 0..8 {
                prop_assert_eq!(lanes[k].to_bits(), f64_power(x[k], n).to_bits());
            }
        }
    }

    #[test]
    fn the_f64_power_below_its_normal_range_is_within_2_to_the_minus_1050_of_the_exact_power() {
        // x^n from 2⁻⁹⁶⁸ down to 2⁻¹⁰⁷⁴, where the double-doubles' low parts lose bits
        for (x, n) in [
            (0.5_f64, 1000_u32),
            (0.5, 1074),
            (0.75, 2400),
            (0.3, 560),
            (0.499, 1070),
            (0.9, 6400),
        ] {
            let (exact, scale) = exact_power(x, n);
            let normal = scaled(F64_POWER_NORMAL, scale);
            assert!(exact.compare(&normal).is_lt(), "{x}^{n} is not below 2⁻⁹⁶⁸");
            let power = f64_power(x, f64::from(n));
            // 2 |power − x^n| 2¹⁰³ ≤ (ulp(power) + 2⁻¹⁰⁴⁹) 2¹⁰³ + 2 n x^n: half an ulp, the
            // bound, and 2⁻¹⁰⁵⁰
            let error = scaled(power, scale).distance(&exact).shifted(104);
            let ulp = f64::from_bits(power.to_bits() + 1) - power;
            let allowed = scaled(ulp, scale)
                .plus(&Natural::from(1).shifted((scale - 1049) as u32))
                .shifted(103)
                .plus(&exact.times(&Natural::from(2 * u64::from(n))));
            assert!(error.compare(&allowed).is_le(), "{x}^{n} = {power}");
        }
    }

    #[test]
    fn small_integer_f64_powers_are_exact_when_the_product_is_representable() {
        for n in 0..=1074_u32 {
            assert_eq!(f64_power(0.5, f64::from(n)), 0.5_f64.powi(n as i32), "0.5^{n}");
        }
        assert_eq!(f64_power(0.75, 2.0), 0.5625);
        assert_eq!(f64_power(1.0, f64::from(SQUARING_LIMIT)), 1.0);
        assert_eq!(f64_power(0.0, 3.0), 0.0);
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
