//! Exact rationals `p/q` on 128-bit integers, every operation checked.
//!
//! In: integers, decimal literals as written (`0.35`, `2.5e-3`), other rationals.
//! Out: [`Rational`], always reduced with a positive denominator; an operation whose result
//! does not fit (an `i128` overflow) gives `None`, never a wrong value.
//!
//! Also the square-free decomposition `√(p/q) = c·√m` ([`Rational::sqrt_parts`]), with a
//! bounded factorization: a value too large to factor with certainty gives `None`.

use std::cmp::Ordering;
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rational {
    numerator: i128,
    denominator: i128,
}

/// Binary GCD on 64 bits (most of an exercise's numbers fit: 128-bit division is slow).
fn gcd64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 || b == 0 {
        return a | b;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// `gcd(|a|, |b|)` (callers never pass `i128::MIN`).
fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    if let (Ok(x), Ok(y)) = (u64::try_from(a), u64::try_from(b)) {
        return i128::from(gcd64(x, y));
    }
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a as i128
}

/// Trial division is done up to this prime bound; what remains must be below
/// [`CERTAIN_BELOW`] to be known square-free (it is then 1, a prime, or a product of two
/// distinct primes, or a perfect square, which is checked).
const TRIAL_LIMIT: u128 = 1_000;
const CERTAIN_BELOW: u128 = TRIAL_LIMIT * TRIAL_LIMIT * TRIAL_LIMIT;

/// `n = s²·m` with `m` square-free; `None` when `n` is too large to decide.
pub fn square_free(mut n: u128) -> Option<(u128, u128)> {
    let (mut s, mut m) = (1u128, 1u128);
    let mut d = 2u128;
    while d <= TRIAL_LIMIT && d * d <= n {
        let mut count = 0;
        while n.is_multiple_of(d) {
            n /= d;
            count += 1;
        }
        for _ in 0..count / 2 {
            s = s.checked_mul(d)?;
        }
        if count % 2 == 1 {
            m *= d;
        }
        d += if d == 2 { 1 } else { 2 };
    }
    if n > 1 {
        let r = n.isqrt();
        if r * r == n {
            s = s.checked_mul(r)?;
        } else if n < CERTAIN_BELOW || d * d > n {
            m = m.checked_mul(n)?;
        } else {
            return None;
        }
    }
    Some((s, m))
}

// checked arithmetic (`None` on overflow or division by zero), as `i128::checked_add` and the
// like: not the operator traits, whose results could not say so
#[allow(clippy::should_implement_trait)]
impl Rational {
    pub const ZERO: Rational = Rational {
        numerator: 0,
        denominator: 1,
    };
    pub const ONE: Rational = Rational {
        numerator: 1,
        denominator: 1,
    };

    /// `p/q` reduced; `None` for `q = 0` or a value that does not fit.
    pub fn new(p: i128, q: i128) -> Option<Rational> {
        // i128::MIN has no positive counterpart: refused, so every |x| below fits
        if q == 0 || p == i128::MIN || q == i128::MIN {
            return None;
        }
        let g = gcd(p, q).max(1);
        let sign = if q < 0 { -1 } else { 1 };
        Some(Rational {
            numerator: (p / g).checked_mul(sign)?,
            denominator: (q / g).checked_mul(sign)?,
        })
    }

    /// `n/1`. The crate's callers pass values of 64 bits or less (`i128::MIN`, which every
    /// operation refuses, cannot arise from them).
    pub fn integer(n: i128) -> Rational {
        Rational {
            numerator: n,
            denominator: 1,
        }
    }

    pub fn numerator(self) -> i128 {
        self.numerator
    }

    pub fn denominator(self) -> i128 {
        self.denominator
    }

    /// A decimal literal as the expression parser reads it: digits, an optional point,
    /// an optional exponent (`1e-3`, `2.5E+2`). `None` for anything else or too large.
    pub fn from_decimal(text: &str) -> Option<Rational> {
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
            None => (text, 0),
        };
        let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        if whole.is_empty() && fraction.is_empty() {
            return None;
        }
        let digits: String = [whole, fraction].concat();
        if !digits.bytes().all(|b| b.is_ascii_digit()) || digits.len() > 36 {
            return None;
        }
        let value: i128 = digits.parse().ok()?;
        let shift = exponent.checked_sub(i32::try_from(fraction.len()).ok()?)?;
        let power = |e: i32| 10i128.checked_pow(u32::try_from(e).ok()?);
        match shift.cmp(&0) {
            Ordering::Less => Rational::new(value, power(-shift)?),
            _ => Some(Rational::integer(value.checked_mul(power(shift)?)?)),
        }
    }

    pub fn is_zero(self) -> bool {
        self.numerator == 0
    }

    pub fn is_integer(self) -> bool {
        self.denominator == 1
    }

    pub fn signum(self) -> i128 {
        self.numerator.signum()
    }

    pub fn to_f64(self) -> f64 {
        self.numerator as f64 / self.denominator as f64
    }

    pub fn neg(self) -> Option<Rational> {
        Rational::new(self.numerator.checked_neg()?, self.denominator)
    }

    pub fn abs(self) -> Option<Rational> {
        if self.numerator < 0 {
            self.neg()
        } else {
            Some(self)
        }
    }

    pub fn add(self, other: Rational) -> Option<Rational> {
        if self.is_zero() {
            return Some(other);
        }
        if other.is_zero() {
            return Some(self);
        }
        let g = gcd(self.denominator, other.denominator);
        let (a, b) = (self.denominator / g, other.denominator / g);
        // p/(ga) + r/(gb) = (p·b + r·a) / (g·a·b)
        let numerator = self
            .numerator
            .checked_mul(b)?
            .checked_add(other.numerator.checked_mul(a)?)?;
        Rational::new(numerator, self.denominator.checked_mul(b)?)
    }

    pub fn sub(self, other: Rational) -> Option<Rational> {
        self.add(other.neg()?)
    }

    pub fn mul(self, other: Rational) -> Option<Rational> {
        if self.is_zero() || other == Rational::ONE {
            return Some(self);
        }
        if other.is_zero() || self == Rational::ONE {
            return Some(other);
        }
        // cross-reduce first, so that a product that fits is computed without overflow; the
        // factors being reduced, the product then is too
        let g1 = gcd(self.numerator, other.denominator).max(1);
        let g2 = gcd(other.numerator, self.denominator).max(1);
        let numerator = (self.numerator / g1).checked_mul(other.numerator / g2)?;
        let denominator = (self.denominator / g2).checked_mul(other.denominator / g1)?;
        (numerator != i128::MIN).then_some(Rational {
            numerator,
            denominator,
        })
    }

    /// `1/x`; `None` for 0.
    pub fn recip(self) -> Option<Rational> {
        Rational::new(self.denominator, self.numerator)
    }

    pub fn div(self, other: Rational) -> Option<Rational> {
        self.mul(other.recip()?)
    }

    /// `x^k` for any integer `k` (`None` for `0^k`, `k < 0`).
    pub fn pow(self, k: i32) -> Option<Rational> {
        let base = if k < 0 { self.recip()? } else { self };
        let e = k.unsigned_abs();
        Rational::new(base.numerator.checked_pow(e)?, base.denominator.checked_pow(e)?)
    }

    /// `√x = c·√m` with `c` rational and `m` square-free; `None` for `x < 0` or when the
    /// decomposition cannot be decided.
    pub fn sqrt_parts(self) -> Option<(Rational, u128)> {
        if self.numerator < 0 {
            return None;
        }
        // √(p/q) = √(p·q)/q
        let pq = u128::try_from(self.numerator.checked_mul(self.denominator)?).ok()?;
        let (s, m) = square_free(pq)?;
        Some((Rational::new(i128::try_from(s).ok()?, self.denominator)?, m))
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        match (
            self.numerator.checked_mul(other.denominator),
            other.numerator.checked_mul(self.denominator),
        ) {
            (Some(a), Some(b)) => a.cmp(&b),
            _ => self.to_f64().total_cmp(&other.to_f64()),
        }
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.denominator == 1 {
            write!(f, "{}", self.numerator)
        } else {
            write!(f, "{}/{}", self.numerator, self.denominator)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(p: i128, q: i128) -> Rational {
        Rational::new(p, q).unwrap()
    }

    #[test]
    fn fractions_are_reduced_with_a_positive_denominator() {
        assert_eq!(r(6, -4), r(-3, 2));
        assert_eq!(r(6, -4).to_string(), "-3/2");
        assert_eq!(r(0, 5), Rational::ZERO);
        assert_eq!(Rational::new(1, 0), None);
    }

    #[test]
    fn decimal_literals_are_read_exactly() {
        assert_eq!(Rational::from_decimal("0.35"), Some(r(7, 20)));
        assert_eq!(Rational::from_decimal("2.5e-3"), Some(r(1, 400)));
        assert_eq!(Rational::from_decimal("1E+2"), Some(r(100, 1)));
        assert_eq!(Rational::from_decimal(".5"), Some(r(1, 2)));
        assert_eq!(Rational::from_decimal("1e400"), None);
        assert_eq!(Rational::from_decimal("."), None);
    }

    #[test]
    fn the_64_bit_gcd_agrees_with_euclid() {
        let euclid = |mut a: u64, mut b: u64| {
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a
        };
        let mut next = crate::math::xorshift(17);
        for _ in 0..10_000 {
            let (a, b) = (next() >> (next() % 64), next() >> (next() % 64));
            assert_eq!(gcd64(a, b), euclid(a, b), "{a} {b}");
        }
        assert_eq!(gcd64(0, 12), 12);
        assert_eq!(gcd(-12, 18), 6);
    }

    #[test]
    fn arithmetic_is_exact_and_overflow_is_none() {
        assert_eq!(r(1, 3).add(r(1, 6)), Some(r(1, 2)));
        assert_eq!(r(2, 3).mul(r(9, 4)), Some(r(3, 2)));
        assert_eq!(r(2, 3).div(r(4, 9)), Some(r(3, 2)));
        assert_eq!(r(2, 3).pow(-2), Some(r(9, 4)));
        let big = Rational::integer(i128::MAX / 2);
        assert_eq!(big.mul(Rational::integer(4)), None);
        assert_eq!(big.add(big).and_then(|x| x.add(big)), None);
    }

    #[test]
    fn square_roots_split_into_a_rational_and_a_square_free_root() {
        assert_eq!(r(1, 2).sqrt_parts(), Some((r(1, 2), 2)));
        assert_eq!(r(9, 4).sqrt_parts(), Some((r(3, 2), 1)));
        assert_eq!(r(12, 1).sqrt_parts(), Some((r(2, 1), 3)));
        assert_eq!(r(-1, 1).sqrt_parts(), None);
        assert_eq!(square_free(1_000_003 * 1_000_003), Some((1_000_003, 1)));
        // a product of two primes above the trial bound and a third factor: undecided
        assert_eq!(square_free(1_000_003 * 1_000_033 * 1_000_037), None);
    }
}
