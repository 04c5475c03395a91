//! Exact numbers beside the floating-point ones: what the exercise solver carries so that
//! an exact answer (`√2/2`, `3/8`, `1/2 + √3/4`) is computed, never guessed from a float.
//!
//! In: the numbers of an exercise as written (decimal literals, fractions, `sqrt`, `π`,
//! angles in degrees) and the solver's arithmetic on them.
//! Out: [`Exact`]: a known element of Q(√2, √3, …) ([`Surd`]), a rational multiple of π (an
//! angle, so that `cos(30deg)` is `√3/2`), or unknown; [`Num`], an `f64` value with its
//! exact form; [`Triple`], three of them (a vector or a colour).
//!
//! Invariant: an exact form, when there is one, *is* the value: every operation is exact
//! or makes the result unknown (an overflow, a square root of an irrational, a power with
//! a non-integer exponent, a function of a non-special angle). Nothing is recognized after
//! the fact, so no rounding can make a wrong form appear.

mod num;
pub mod rational;
pub mod surd;
mod triple;

pub use num::Num;
pub use rational::Rational;
pub use surd::Surd;
pub use triple::Triple;

/// A number's exact value, as far as it is known.
#[derive(Clone, Debug, PartialEq)]
pub enum Exact {
    /// An element of Q(√2, √3, √5, …).
    Known(Surd),
    /// `r·π` radians: an angle, kept so that the sine and cosine of special angles are exact.
    Angle(Rational),
    /// Not representable here (or not computed).
    Unknown,
}

/// The largest integer exponent carried exactly (`(V·R)^n` with a larger `n` is left unknown).
pub const MAX_EXPONENT: i64 = 256;

fn known(s: Option<Surd>) -> Exact {
    s.map_or(Exact::Unknown, Exact::Known)
}

fn angle(r: Option<Rational>) -> Exact {
    r.map_or(Exact::Unknown, Exact::Angle)
}

/// `cos(k·15°)` for `k` in `0..=6`, in Q(√2, √3, √6).
fn cos_15_degrees(k: i128) -> Option<Surd> {
    let q = |p: i128, d: i128| Rational::new(p, d);
    let root = |c: Rational, m: u128| Surd::root(c, m);
    match k {
        0 => Some(Surd::rational(Rational::ONE)),
        // cos 15° = (√6 + √2)/4
        1 => root(q(1, 4)?, 6)?.add(&root(q(1, 4)?, 2)?),
        2 => root(q(1, 2)?, 3),
        3 => root(q(1, 2)?, 2),
        4 => Some(Surd::rational(q(1, 2)?)),
        // cos 75° = (√6 − √2)/4
        5 => root(q(1, 4)?, 6)?.sub(&root(q(1, 4)?, 2)?),
        6 => Some(Surd::zero()),
        _ => None,
    }
}

/// `cos(r·π)` when `r·π` is a multiple of 15°.
fn cos_of_angle(r: Rational) -> Option<Surd> {
    // r·π = k·π/12  ⇔  k = 12 r
    let twelve = r.mul(Rational::integer(12))?;
    if !twelve.is_integer() {
        return None;
    }
    let mut k = twelve.numerator().rem_euclid(24);
    if k > 12 {
        k = 24 - k; // cos(2π − θ) = cos θ
    }
    if k > 6 {
        return cos_15_degrees(12 - k)?.neg(); // cos(π − θ) = −cos θ
    }
    cos_15_degrees(k)
}

impl Exact {
    pub fn rational(r: Rational) -> Exact {
        Exact::Known(Surd::rational(r))
    }

    pub fn integer(n: i128) -> Exact {
        Exact::rational(Rational::integer(n))
    }

    pub fn as_rational(&self) -> Option<Rational> {
        match self {
            Exact::Known(s) => s.as_rational(),
            _ => None,
        }
    }

    pub fn is_known(&self) -> bool {
        matches!(self, Exact::Known(_))
    }

    pub fn add(&self, other: &Exact) -> Exact {
        match (self, other) {
            (Exact::Known(a), Exact::Known(b)) => known(a.add(b)),
            (Exact::Angle(a), Exact::Angle(b)) => angle(a.add(*b)),
            _ => Exact::Unknown,
        }
    }

    pub fn neg(&self) -> Exact {
        match self {
            Exact::Known(a) => known(a.neg()),
            Exact::Angle(a) => angle(a.neg()),
            Exact::Unknown => Exact::Unknown,
        }
    }

    pub fn sub(&self, other: &Exact) -> Exact {
        self.add(&other.neg())
    }

    pub fn mul(&self, other: &Exact) -> Exact {
        match (self, other) {
            (Exact::Known(a), Exact::Known(b)) => known(a.mul(b)),
            (Exact::Angle(a), b) | (b, Exact::Angle(a)) => match b.as_rational() {
                Some(k) => angle(a.mul(k)),
                None => Exact::Unknown,
            },
            _ => Exact::Unknown,
        }
    }

    pub fn div(&self, other: &Exact) -> Exact {
        match (self, other) {
            (Exact::Known(a), Exact::Known(b)) => known(a.div(b)),
            (Exact::Angle(a), Exact::Angle(b)) => known(a.div(*b).map(Surd::rational)),
            (Exact::Angle(a), b) => match b.as_rational() {
                Some(k) => angle(a.div(k)),
                None => Exact::Unknown,
            },
            _ => Exact::Unknown,
        }
    }

    pub fn sqrt(&self) -> Exact {
        match self {
            Exact::Known(a) => known(a.sqrt()),
            _ => Exact::Unknown,
        }
    }

    /// `self^exponent` when the exponent is an integer up to [`MAX_EXPONENT`] in size,
    /// or `1/2`.
    pub fn pow(&self, exponent: &Exact) -> Exact {
        let (Exact::Known(base), Some(e)) = (self, exponent.as_rational()) else {
            return Exact::Unknown;
        };
        if e == Rational::new(1, 2).expect("1/2") {
            return known(base.sqrt());
        }
        match (e.is_integer(), i64::try_from(e.numerator())) {
            (true, Ok(k)) if k.abs() <= MAX_EXPONENT => known(base.pow(k)),
            _ => Exact::Unknown,
        }
    }

    /// Degrees to radians: `d° = (d/180)·π`.
    pub fn degrees(&self) -> Exact {
        match self.as_rational() {
            Some(d) => angle(d.div(Rational::integer(180))),
            None => Exact::Unknown,
        }
    }

    /// π.
    pub fn pi() -> Exact {
        Exact::Angle(Rational::ONE)
    }

    /// The angle as a multiple of π (0 counts as the angle 0).
    fn angle_of(&self) -> Option<Rational> {
        match self {
            Exact::Angle(r) => Some(*r),
            Exact::Known(s) if s.is_zero() => Some(Rational::ZERO),
            _ => None,
        }
    }

    pub fn cos(&self) -> Exact {
        known(self.angle_of().and_then(cos_of_angle))
    }

    pub fn sin(&self) -> Exact {
        // sin θ = cos(π/2 − θ)
        let shifted = self
            .angle_of()
            .and_then(|r| Rational::new(1, 2).and_then(|half| half.sub(r)));
        known(shifted.and_then(cos_of_angle))
    }

    pub fn tan(&self) -> Exact {
        match (self.sin(), self.cos()) {
            (Exact::Known(s), Exact::Known(c)) if !c.is_zero() => known(s.div(&c)),
            _ => Exact::Unknown,
        }
    }

    /// `|x|`, the sign taken from the value `x` (the caller's `f64`).
    pub fn abs(&self, value: f64) -> Exact {
        if value < 0.0 { self.neg() } else { self.clone() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(e: &Exact) -> String {
        match e {
            Exact::Known(s) => s.to_string(),
            other => format!("{other:?}"),
        }
    }

    #[test]
    fn special_angles_have_exact_sines_and_cosines() {
        let deg = |d: i128| Exact::integer(d).degrees();
        assert_eq!(text(&deg(30).cos()), "√3/2");
        assert_eq!(text(&deg(30).sin()), "1/2");
        assert_eq!(text(&deg(45).sin()), "√2/2");
        assert_eq!(text(&deg(15).cos()), "√2/4 + √6/4");
        assert_eq!(text(&deg(135).cos()), "-√2/2");
        assert_eq!(text(&deg(-60).sin()), "-√3/2");
        assert_eq!(text(&deg(390).cos()), "√3/2");
        assert_eq!(text(&deg(60).tan()), "√3");
        assert_eq!(deg(90).tan(), Exact::Unknown);
        assert_eq!(deg(10).cos(), Exact::Unknown);
        assert_eq!(text(&Exact::pi().div(&Exact::integer(4)).cos()), "√2/2");
    }

    #[test]
    fn powers_are_exact_for_integer_exponents_and_unknown_otherwise() {
        let half_root_2 = Exact::Known(Surd::root(Rational::new(1, 2).unwrap(), 2).unwrap());
        assert_eq!(text(&half_root_2.pow(&Exact::integer(2))), "1/2");
        assert_eq!(text(&half_root_2.pow(&Exact::integer(-2))), "2");
        let third = Exact::rational(Rational::new(1, 3).unwrap());
        assert_eq!(half_root_2.pow(&third), Exact::Unknown);
        assert_eq!(half_root_2.pow(&Exact::integer(1000)), Exact::Unknown);
    }
}
