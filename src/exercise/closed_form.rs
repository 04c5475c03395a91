//! Exact forms of computed values: `0.70711 (= √2/2)`.
//!
//! In: an `f64` computed by the solver.
//! Out: a [`ClosedForm`] when the value is, to within [`RECOGNITION_TOLERANCE`] relative
//! error, one of
//! - a rational `p/q` with `q ≤` [`MAX_DENOMINATOR`];
//! - a surd `p/q·√k`, `k` square-free in [`SQUARE_FREE`], `q ≤` [`MAX_SURD_DENOMINATOR`];
//! - a sum `a + b√k`, `a, b` rational with a common denominator `≤` [`MAX_SUM_DENOMINATOR`]
//!   and `|b| ≤` [`MAX_SUM_COEFFICIENT`].
//!
//! Invariant: the forms are tried in that order, each with the smallest denominator first,
//! so every value has one canonical form (fractions reduced, `k` square-free): a value built
//! from such a form is recognized as that very form.

use serde::Serialize;
use std::fmt;

/// Relative tolerance (relative to `max(1, |x|)`) for recognizing a form.
pub const RECOGNITION_TOLERANCE: f64 = 1e-10;
pub const MAX_DENOMINATOR: i64 = 1000;
pub const MAX_SURD_DENOMINATOR: i64 = 100;
pub const MAX_SUM_DENOMINATOR: i64 = 36;
pub const MAX_SUM_COEFFICIENT: i64 = 12;
/// Values larger than this are not recognized (no exercise needs them).
pub const MAX_MAGNITUDE: f64 = 1e6;
/// The square-free `k` tried for `√k`.
pub const SQUARE_FREE: [i64; 18] = [2, 3, 5, 6, 7, 10, 11, 13, 14, 15, 17, 19, 21, 22, 23, 26, 29, 30];

/// A reduced fraction `numerator / denominator`, denominator > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fraction {
    pub numerator: i64,
    pub denominator: i64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClosedForm {
    /// `p/q`.
    Rational(Fraction),
    /// `p/q·√k`.
    Surd { coefficient: Fraction, k: i64 },
    /// `a + b√k`, `a ≠ 0`, `b ≠ 0`.
    Sum { a: Fraction, b: Fraction, k: i64 },
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a.abs() } else { gcd(b, a % b) }
}

impl Fraction {
    /// `p/q` reduced; `q > 0`.
    pub fn new(p: i64, q: i64) -> Self {
        let g = gcd(p, q).max(1) * q.signum();
        Fraction {
            numerator: p / g,
            denominator: q / g,
        }
    }

    pub fn value(self) -> f64 {
        self.numerator as f64 / self.denominator as f64
    }
}

impl ClosedForm {
    pub fn value(self) -> f64 {
        match self {
            ClosedForm::Rational(f) => f.value(),
            ClosedForm::Surd { coefficient, k } => coefficient.value() * (k as f64).sqrt(),
            ClosedForm::Sum { a, b, k } => a.value() + b.value() * (k as f64).sqrt(),
        }
    }

    /// Whether the form is a plain integer (not worth printing next to the decimal).
    pub fn is_integer(self) -> bool {
        matches!(self, ClosedForm::Rational(f) if f.denominator == 1)
    }
}

fn close(x: f64, candidate: f64, scale: f64) -> bool {
    (x - candidate).abs() <= RECOGNITION_TOLERANCE * scale
}

fn rational(x: f64, max_denominator: i64, scale: f64) -> Option<Fraction> {
    (1..=max_denominator).find_map(|q| {
        let p = (x * q as f64).round();
        close(x, p / q as f64, scale).then(|| Fraction::new(p as i64, q))
    })
}

fn surd(x: f64, scale: f64) -> Option<ClosedForm> {
    SQUARE_FREE.iter().find_map(|&k| {
        let root = (k as f64).sqrt();
        // x = (p/q)·√k  ⇔  x/√k = p/q
        rational(x / root, MAX_SURD_DENOMINATOR, scale / root)
            .filter(|c| c.numerator != 0)
            .map(|coefficient| ClosedForm::Surd { coefficient, k })
    })
}

fn sum(x: f64, scale: f64) -> Option<ClosedForm> {
    for d in 1..=MAX_SUM_DENOMINATOR {
        for &k in &SQUARE_FREE {
            let root = (k as f64).sqrt();
            let bound = MAX_SUM_COEFFICIENT * d;
            for big_b in (-bound..=bound).filter(|&b| b != 0) {
                // d·x = A + B√k with integers A, B
                let big_a = (d as f64 * x - big_b as f64 * root).round();
                let candidate = (big_a + big_b as f64 * root) / d as f64;
                if big_a != 0.0 && close(x, candidate, scale) {
                    let a = Fraction::new(big_a as i64, d);
                    return Some(ClosedForm::Sum {
                        a,
                        b: Fraction::new(big_b, d),
                        k,
                    });
                }
            }
        }
    }
    None
}

/// The canonical closed form of `x`, if it has a simple one.
pub fn recognize(x: f64) -> Option<ClosedForm> {
    if !x.is_finite() || x.abs() > MAX_MAGNITUDE {
        return None;
    }
    let scale = x.abs().max(1.0);
    rational(x, MAX_DENOMINATOR, scale)
        .map(ClosedForm::Rational)
        .or_else(|| surd(x, scale))
        .or_else(|| sum(x, scale))
}

/// ` (= √2/2)` for a value with a non-integer closed form, the empty string otherwise.
pub fn annotation(x: f64) -> String {
    match recognize(x) {
        Some(form) if !form.is_integer() => format!(" (= {form})"),
        _ => String::new(),
    }
}

/// The closed form as text, for JSON; `None` when there is none.
pub fn text(x: f64) -> Option<String> {
    recognize(x).map(|f| f.to_string())
}

impl fmt::Display for Fraction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.denominator == 1 {
            write!(f, "{}", self.numerator)
        } else {
            write!(f, "{}/{}", self.numerator, self.denominator)
        }
    }
}

/// `p/q·√k` written as `√k/q`, `p√k/q`, `-√k`: the way the lecture writes `√3/2`.
fn write_surd(f: &mut fmt::Formatter<'_>, c: Fraction, k: i64) -> fmt::Result {
    let sign = if c.numerator < 0 { "-" } else { "" };
    let p = c.numerator.abs();
    let factor = if p == 1 { String::new() } else { p.to_string() };
    let over = if c.denominator == 1 {
        String::new()
    } else {
        format!("/{}", c.denominator)
    };
    write!(f, "{sign}{factor}√{k}{over}")
}

impl fmt::Display for ClosedForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ClosedForm::Rational(r) => write!(f, "{r}"),
            ClosedForm::Surd { coefficient, k } => write_surd(f, coefficient, k),
            ClosedForm::Sum { a, b, k } => {
                let op = if b.numerator < 0 { "−" } else { "+" };
                write!(f, "{a} {op} ")?;
                write_surd(f, Fraction::new(b.numerator.abs(), b.denominator), k)
            }
        }
    }
}

impl Serialize for ClosedForm {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form(x: f64) -> String {
        recognize(x).map(|f| f.to_string()).unwrap_or_default()
    }

    #[test]
    fn the_exercise_1_answers_have_their_lecture_forms() {
        assert_eq!(form(2f64.sqrt() / 2.0), "√2/2");
        assert_eq!(form(0.5), "1/2");
        assert_eq!(form(0.375), "3/8");
        assert_eq!(form(3f64.sqrt() / 2.0), "√3/2");
        assert_eq!(form(-3.0 * 2f64.sqrt() / 4.0), "-3√2/4");
        assert_eq!(form(0.5 + 3f64.sqrt() / 4.0), "1/2 + √3/4");
        assert_eq!(form(1.0 - 2f64.sqrt()), "1 − √2");
    }

    #[test]
    fn generic_values_have_no_closed_form() {
        for x in [
            std::f64::consts::PI,
            std::f64::consts::E,
            0.123456789,
            2f64.powf(0.3),
        ] {
            assert_eq!(recognize(x), None, "{x}");
        }
        assert_eq!(recognize(f64::NAN), None);
        assert_eq!(annotation(1.0), "");
        assert_eq!(annotation(0.25), " (= 1/4)");
    }
}
