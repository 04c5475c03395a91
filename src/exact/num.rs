//! [`Num`]: a number as the exercise solver computes it, its `f64` value and its exact form.
//!
//! In: literals, rationals, `f64`s (with no exact form), and arithmetic.
//! Out: the same arithmetic on both parts: the value is exactly what plain `f64` arithmetic
//! gives, the exact part follows it (or becomes unknown). Comparisons look at the value.

use crate::exact::{Exact, Rational};
use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Debug, PartialEq)]
pub struct Num {
    pub value: f64,
    pub exact: Exact,
}

impl Num {
    /// A value with no exact form.
    pub fn inexact(value: f64) -> Num {
        Num {
            value,
            exact: Exact::Unknown,
        }
    }

    pub fn rational(r: Rational) -> Num {
        Num {
            value: r.to_f64(),
            exact: Exact::rational(r),
        }
    }

    pub fn integer(n: i64) -> Num {
        Num {
            value: n as f64,
            exact: Exact::integer(i128::from(n)),
        }
    }

    pub fn zero() -> Num {
        Num::integer(0)
    }

    pub fn one() -> Num {
        Num::integer(1)
    }

    /// A decimal literal: its `f64` and, when it fits, its exact rational.
    pub fn literal(text: &str, value: f64) -> Num {
        Num {
            value,
            exact: Rational::from_decimal(text).map_or(Exact::Unknown, Exact::rational),
        }
    }

    /// The same value with its exact part dropped (for recomputations that only need values).
    pub fn without_exact(&self) -> Num {
        Num::inexact(self.value)
    }

    pub fn sqrt(&self) -> Num {
        Num {
            value: self.value.sqrt(),
            exact: self.exact.sqrt(),
        }
    }

    pub fn powf(&self, exponent: &Num) -> Num {
        Num {
            value: self.value.powf(exponent.value),
            exact: self.exact.pow(&exponent.exact),
        }
    }

    /// The specular power `self^n`, its value by the rule every model uses
    /// ([`f64_power`](crate::math::power::f64_power)), so the solver's specular term is
    /// `illum`'s bit for bit.
    pub fn specular_power(&self, exponent: &Num) -> Num {
        Num {
            value: crate::math::power::f64_power(self.value, exponent.value),
            exact: self.exact.pow(&exponent.exact),
        }
    }

    pub fn abs(&self) -> Num {
        Num {
            value: self.value.abs(),
            exact: self.exact.abs(self.value),
        }
    }

    /// The larger by value (`self` on a tie), with its exact part.
    pub fn max(&self, other: &Num) -> Num {
        if other.value > self.value {
            other.clone()
        } else {
            self.clone()
        }
    }

    /// The smaller by value (`self` on a tie), with its exact part.
    pub fn min(&self, other: &Num) -> Num {
        if other.value < self.value {
            other.clone()
        } else {
            self.clone()
        }
    }

    /// Degrees to radians.
    pub fn degrees(&self) -> Num {
        Num {
            value: self.value.to_radians(),
            exact: self.exact.degrees(),
        }
    }

    /// A function of one argument: its value from `f`, its exact part from `exact`.
    pub fn apply(&self, f: impl Fn(f64) -> f64, exact: impl Fn(&Exact) -> Exact) -> Num {
        Num {
            value: f(self.value),
            exact: exact(&self.exact),
        }
    }

    /// Whether the exact part is known and rational with denominator 1.
    pub fn is_exact_integer(&self) -> bool {
        self.exact.as_rational().is_some_and(|r| r.is_integer())
    }
}

impl From<f64> for Num {
    fn from(value: f64) -> Num {
        Num::inexact(value)
    }
}

macro_rules! binary {
    ($trait:ident, $method:ident, $exact:ident) => {
        impl $trait<&Num> for &Num {
            type Output = Num;
            fn $method(self, other: &Num) -> Num {
                Num {
                    value: self.value.$method(other.value),
                    exact: self.exact.$exact(&other.exact),
                }
            }
        }
        impl $trait<Num> for Num {
            type Output = Num;
            fn $method(self, other: Num) -> Num {
                (&self).$method(&other)
            }
        }
        impl $trait<&Num> for Num {
            type Output = Num;
            fn $method(self, other: &Num) -> Num {
                (&self).$method(other)
            }
        }
        impl $trait<Num> for &Num {
            type Output = Num;
            fn $method(self, other: Num) -> Num {
                self.$method(&other)
            }
        }
    };
}

binary!(Add, add, add);
binary!(Sub, sub, sub);
binary!(Mul, mul, mul);
binary!(Div, div, div);

impl Neg for &Num {
    type Output = Num;
    fn neg(self) -> Num {
        Num {
            value: -self.value,
            exact: self.exact.neg(),
        }
    }
}

impl Neg for Num {
    type Output = Num;
    fn neg(self) -> Num {
        -&self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_value_is_plain_f64_arithmetic_and_the_exact_part_follows() {
        let a = Num::literal("0.1", 0.1);
        let b = Num::literal("0.2", 0.2);
        let sum = &a + &b;
        assert_eq!(sum.value, 0.1 + 0.2);
        assert_eq!(sum.exact, Exact::rational(Rational::new(3, 10).unwrap()));
        let root = Num::integer(2).sqrt();
        assert_eq!(root.value, 2f64.sqrt());
        assert!((&root * &root).is_exact_integer());
        assert_eq!(Num::inexact(0.5).max(&Num::integer(1)), Num::integer(1));
    }
}
