//! Exact elements of the field Q(√2, √3, √5, …): sums `Σ c_m √m` of square roots of
//! square-free integers `m` with rational coefficients `c_m`.
//!
//! In: rationals, square roots of rationals, and the field's operations.
//! Out: [`Surd`], canonical (terms sorted by `m`, no zero coefficient, every `m`
//! square-free), so two equal numbers have equal representations and print alike.
//!
//! Every operation is exact or gives `None`: a coefficient that overflows, more than
//! [`MAX_TERMS`] terms, or a radicand that cannot be factored with certainty. Division
//! multiplies by conjugates, one prime at a time: `1/(a + b√p) = (a − b√p)/(a² − p b²)`,
//! where `a`, `b` do not involve `√p`, so the recursion ends.

use crate::exact::rational::{Rational, square_free};
use std::fmt;

/// More terms than this and the value is no longer worth carrying exactly.
pub const MAX_TERMS: usize = 16;
/// Square-free radicands above this are not carried (their factorization is not certain).
pub const MAX_RADICAND: u128 = 1_000_000_000;

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Surd {
    /// `(m, c_m)`, sorted by `m`, `c_m ≠ 0`; `m = 1` is the rational part.
    terms: Vec<(u128, Rational)>,
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// The largest prime factor of a square-free `m > 1` (trial division: `m` ≤ [`MAX_RADICAND`]).
fn largest_prime(mut m: u128) -> u128 {
    let (mut d, mut largest) = (2u128, 1u128);
    while d * d <= m {
        if m.is_multiple_of(d) {
            m /= d;
            largest = d;
        } else {
            d += 1;
        }
    }
    largest.max(m)
}

impl Surd {
    pub fn zero() -> Surd {
        Surd { terms: Vec::new() }
    }

    pub fn rational(c: Rational) -> Surd {
        if c.is_zero() {
            return Surd::zero();
        }
        Surd { terms: vec![(1, c)] }
    }

    /// `c·√m` for any `m ≥ 0` (reduced to its square-free part).
    pub fn root(c: Rational, m: u128) -> Option<Surd> {
        let (s, free) = square_free(m)?;
        let coefficient = c.mul(Rational::integer(i128::try_from(s).ok()?))?;
        Surd::from_terms(vec![(free, coefficient)])
    }

    /// Sorts, merges equal radicands, drops zeros; `None` past the limits.
    fn from_terms(mut terms: Vec<(u128, Rational)>) -> Option<Surd> {
        if terms.iter().any(|(m, _)| *m > MAX_RADICAND) {
            return None;
        }
        terms.sort_unstable_by_key(|(m, _)| *m);
        // merge equal radicands in place
        let mut kept = 0;
        for i in 0..terms.len() {
            if kept > 0 && terms[kept - 1].0 == terms[i].0 {
                terms[kept - 1].1 = terms[kept - 1].1.add(terms[i].1)?;
            } else {
                terms[kept] = terms[i];
                kept += 1;
            }
        }
        terms.truncate(kept);
        terms.retain(|(_, c)| !c.is_zero());
        (terms.len() <= MAX_TERMS).then_some(Surd { terms })
    }

    pub fn terms(&self) -> &[(u128, Rational)] {
        &self.terms
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value when it is rational.
    pub fn as_rational(&self) -> Option<Rational> {
        match self.terms.as_slice() {
            [] => Some(Rational::ZERO),
            [(1, c)] => Some(*c),
            _ => None,
        }
    }

    pub fn to_f64(&self) -> f64 {
        self.terms
            .iter()
            .map(|(m, c)| c.to_f64() * (*m as f64).sqrt())
            .sum()
    }

    pub fn add(&self, other: &Surd) -> Option<Surd> {
        Surd::from_terms(self.terms.iter().chain(&other.terms).copied().collect())
    }

    pub fn neg(&self) -> Option<Surd> {
        let terms = self
            .terms
            .iter()
            .map(|(m, c)| Some((*m, c.neg()?)))
            .collect::<Option<Vec<_>>>()?;
        Some(Surd { terms })
    }

    pub fn sub(&self, other: &Surd) -> Option<Surd> {
        self.add(&other.neg()?)
    }

    pub fn scale(&self, k: Rational) -> Option<Surd> {
        let terms = self
            .terms
            .iter()
            .map(|(m, c)| Some((*m, c.mul(k)?)))
            .collect::<Option<Vec<_>>>()?;
        Surd::from_terms(terms)
    }

    pub fn mul(&self, other: &Surd) -> Option<Surd> {
        let mut terms = Vec::with_capacity(self.terms.len() * other.terms.len());
        for (m1, c1) in &self.terms {
            for (m2, c2) in &other.terms {
                // √m1·√m2 = g·√((m1/g)(m2/g)), g = gcd(m1, m2): square-free again
                let g = gcd(*m1, *m2);
                let m = (m1 / g).checked_mul(m2 / g)?;
                let c = c1.mul(*c2)?.mul(Rational::integer(i128::try_from(g).ok()?))?;
                terms.push((m, c));
            }
        }
        Surd::from_terms(terms)
    }

    /// `1/x`; `None` for 0 or past the limits.
    pub fn recip(&self) -> Option<Surd> {
        if let Some(c) = self.as_rational() {
            return Some(Surd::rational(c.recip()?));
        }
        let p = self
            .terms
            .iter()
            .filter(|(m, _)| *m > 1)
            .map(|(m, _)| largest_prime(*m))
            .max()?;
        // x = a + b√p, with a and b free of √p: the conjugate is a − b√p
        let (with, without): (Vec<_>, Vec<_>) = self.terms.iter().partition(|(m, _)| m % p == 0);
        let a = Surd::from_terms(without)?;
        let b_root_p = Surd::from_terms(with)?;
        let conjugate = a.sub(&b_root_p)?;
        // x · conjugate = a² − p b², which has no √p
        let norm = self.mul(&conjugate)?;
        conjugate.mul(&norm.recip()?)
    }

    pub fn div(&self, other: &Surd) -> Option<Surd> {
        self.mul(&other.recip()?)
    }

    /// `x^k` for an integer `k` (by squaring; negative `k` through [`Surd::recip`]).
    pub fn pow(&self, k: i64) -> Option<Surd> {
        let mut base = if k < 0 { self.recip()? } else { self.clone() };
        let (mut e, mut result) = (k.unsigned_abs(), Surd::rational(Rational::ONE));
        while e > 0 {
            if e & 1 == 1 {
                result = result.mul(&base)?;
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base)?;
            }
        }
        Some(result)
    }

    /// `√x` when it is in the field: `x` a rational ≥ 0, or `a + b√m` a perfect square
    /// (denested: `√(a + b√m) = √p ± √q`, `p, q = (a ± √(a² − m b²))/2`, when `a² − m b²`
    /// is the square of a rational); checked by squaring, so never a wrong root.
    pub fn sqrt(&self) -> Option<Surd> {
        if let Some(r) = self.as_rational() {
            let (c, m) = r.sqrt_parts()?;
            return Surd::root(c, m);
        }
        let [(1, a), (m, b)] = self.terms.as_slice() else {
            return None;
        };
        let m_b2 = Rational::integer(i128::try_from(*m).ok()?).mul(b.mul(*b)?)?;
        let (s, 1) = a.mul(*a)?.sub(m_b2)?.sqrt_parts()? else {
            return None;
        };
        let half = Rational::new(1, 2)?;
        let (p, q) = (a.add(s)?.mul(half)?, a.sub(s)?.mul(half)?);
        let (root_p, root_q) = (Surd::rational(p).sqrt()?, Surd::rational(q).sqrt()?);
        let y = if b.signum() > 0 {
            root_p.add(&root_q)?
        } else {
            root_p.sub(&root_q)?
        };
        (y.to_f64() > 0.0 && y.mul(&y)? == *self).then_some(y)
    }
}

/// `c·√m` as the lecture writes it: `√2/2`, `3√2/4`, `-√3`, and `p/q` for `m = 1`.
fn write_term(f: &mut fmt::Formatter<'_>, m: u128, c: Rational, leading: bool) -> fmt::Result {
    let negative = c.signum() < 0;
    match (leading, negative) {
        (true, true) => write!(f, "-")?,
        (false, true) => write!(f, " − ")?,
        (false, false) => write!(f, " + ")?,
        (true, false) => {}
    }
    let p = c.numerator().unsigned_abs();
    let q = c.denominator();
    if m == 1 {
        write!(f, "{p}")?;
    } else if p == 1 {
        write!(f, "√{m}")?;
    } else {
        write!(f, "{p}√{m}")?;
    }
    if q != 1 {
        write!(f, "/{q}")?;
    }
    Ok(())
}

impl fmt::Display for Surd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        for (i, (m, c)) in self.terms.iter().enumerate() {
            write_term(f, *m, *c, i == 0)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(p: i128, d: i128) -> Rational {
        Rational::new(p, d).unwrap()
    }

    fn root(c: Rational, m: u128) -> Surd {
        Surd::root(c, m).unwrap()
    }

    #[test]
    fn forms_print_as_the_lecture_writes_them() {
        assert_eq!(root(q(1, 2), 2).to_string(), "√2/2");
        assert_eq!(root(q(-3, 4), 2).to_string(), "-3√2/4");
        assert_eq!(root(q(1, 1), 8).to_string(), "2√2");
        let sum = Surd::rational(q(1, 2)).add(&root(q(1, 4), 3)).unwrap();
        assert_eq!(sum.to_string(), "1/2 + √3/4");
        let diff = Surd::rational(q(1, 1)).sub(&root(q(1, 1), 2)).unwrap();
        assert_eq!(diff.to_string(), "1 − √2");
    }

    #[test]
    fn products_of_roots_reduce_to_square_free_radicands() {
        let r6 = root(q(1, 1), 2).mul(&root(q(1, 1), 3)).unwrap();
        assert_eq!(r6, root(q(1, 1), 6));
        assert_eq!(
            root(q(1, 1), 6).mul(&root(q(1, 1), 10)).unwrap(),
            root(q(2, 1), 15)
        );
        assert_eq!(root(q(1, 1), 2).pow(2).unwrap(), Surd::rational(q(2, 1)));
    }

    #[test]
    fn division_by_conjugates_is_exact() {
        // 1/(1 + √2) = √2 − 1
        let x = Surd::rational(q(1, 1)).add(&root(q(1, 1), 2)).unwrap();
        assert_eq!(x.recip().unwrap().to_string(), "-1 + √2");
        // (√2 + √3)(√3 − √2) = 1, with two primes
        let y = root(q(1, 1), 2).add(&root(q(1, 1), 3)).unwrap();
        let inverse = y.recip().unwrap();
        assert_eq!(inverse, root(q(1, 1), 3).sub(&root(q(1, 1), 2)).unwrap());
        assert_eq!(y.mul(&inverse).unwrap(), Surd::rational(Rational::ONE));
        assert_eq!(Surd::zero().recip(), None);
    }

    #[test]
    fn square_roots_are_kept_of_rationals_and_of_denestable_squares() {
        assert_eq!(Surd::rational(q(3, 4)).sqrt().unwrap().to_string(), "√3/2");
        assert_eq!(root(q(1, 1), 2).sqrt(), None);
        assert_eq!(Surd::rational(q(-1, 1)).sqrt(), None);
        // √(3 + 2√2) = 1 + √2; √(3 − 2√2) = √2 − 1; √(3/8 + √2/4) = 1/2 + √2/4
        let x = Surd::rational(q(3, 1)).add(&root(q(2, 1), 2)).unwrap();
        assert_eq!(x.sqrt().unwrap().to_string(), "1 + √2");
        let y = Surd::rational(q(3, 1)).sub(&root(q(2, 1), 2)).unwrap();
        assert_eq!(y.sqrt().unwrap().to_string(), "-1 + √2");
        let z = Surd::rational(q(3, 8)).add(&root(q(1, 4), 2)).unwrap();
        assert_eq!(z.sqrt().unwrap().to_string(), "1/2 + √2/4");
        // 1 + √2 is not a square in the field
        assert_eq!(
            Surd::rational(q(1, 1)).add(&root(q(1, 1), 2)).unwrap().sqrt(),
            None
        );
    }
}
