//! [`Triple`]: three [`Num`]s, a vector (`x, y, z`) or a colour (`r, g, b`).
//!
//! In: components, or a `DVec3` (no exact form).
//! Out: the vector operations of the lighting formulas (dot, cross, sums, scaling,
//! per-channel products) on values and exact forms alike. Lengths and normalization take
//! their values from `math::length` / `math::try_normalize` (scaled, so no overflow or
//! underflow) and their exact forms from `√(v·v)`, exact when `v·v` is rational.

use crate::exact::Num;
use crate::math::{length, try_normalize};
use glam::DVec3;

#[derive(Clone, Debug, PartialEq)]
pub struct Triple {
    pub x: Num,
    pub y: Num,
    pub z: Num,
}

impl Triple {
    pub fn new(x: Num, y: Num, z: Num) -> Triple {
        Triple { x, y, z }
    }

    pub fn from_array([x, y, z]: [Num; 3]) -> Triple {
        Triple { x, y, z }
    }

    /// The same number in every component (a grey colour).
    pub fn splat(v: Num) -> Triple {
        Triple::new(v.clone(), v.clone(), v)
    }

    pub fn zero() -> Triple {
        Triple::splat(Num::zero())
    }

    /// A vector with no exact form.
    pub fn inexact(v: DVec3) -> Triple {
        Triple::new(v.x.into(), v.y.into(), v.z.into())
    }

    pub fn components(&self) -> [&Num; 3] {
        [&self.x, &self.y, &self.z]
    }

    pub fn to_dvec3(&self) -> DVec3 {
        DVec3::new(self.x.value, self.y.value, self.z.value)
    }

    pub fn to_array(&self) -> [f64; 3] {
        self.to_dvec3().to_array()
    }

    pub fn without_exact(&self) -> Triple {
        self.map(Num::without_exact)
    }

    pub fn map(&self, f: impl Fn(&Num) -> Num) -> Triple {
        Triple::new(f(&self.x), f(&self.y), f(&self.z))
    }

    pub fn zip(&self, other: &Triple, f: impl Fn(&Num, &Num) -> Num) -> Triple {
        Triple::new(f(&self.x, &other.x), f(&self.y, &other.y), f(&self.z, &other.z))
    }

    pub fn add(&self, other: &Triple) -> Triple {
        self.zip(other, |a, b| a + b)
    }

    pub fn sub(&self, other: &Triple) -> Triple {
        self.zip(other, |a, b| a - b)
    }

    /// Per channel: `(r₁r₂, g₁g₂, b₁b₂)`.
    pub fn times(&self, other: &Triple) -> Triple {
        self.zip(other, |a, b| a * b)
    }

    pub fn scale(&self, s: &Num) -> Triple {
        self.map(|a| a * s)
    }

    pub fn neg(&self) -> Triple {
        self.map(|a| -a)
    }

    pub fn dot(&self, other: &Triple) -> Num {
        &self.x * &other.x + &self.y * &other.y + &self.z * &other.z
    }

    pub fn cross(&self, o: &Triple) -> Triple {
        Triple::new(
            &self.y * &o.z - &self.z * &o.y,
            &self.z * &o.x - &self.x * &o.z,
            &self.x * &o.y - &self.y * &o.x,
        )
    }

    /// `|v|`.
    pub fn length(&self) -> Num {
        Num {
            value: length(self.to_dvec3()),
            exact: self.dot(self).exact.sqrt(),
        }
    }

    /// `v / |v|`, `None` for a zero or non-finite vector.
    pub fn normalize(&self) -> Option<Triple> {
        let unit = try_normalize(self.to_dvec3())?;
        let length = self.dot(self).exact.sqrt();
        let exact = |c: &Num| c.exact.div(&length);
        Some(Triple::new(
            Num {
                value: unit.x,
                exact: exact(&self.x),
            },
            Num {
                value: unit.y,
                exact: exact(&self.y),
            },
            Num {
                value: unit.z,
                exact: exact(&self.z),
            },
        ))
    }

    /// Whether every component has the same value.
    pub fn is_grey(&self) -> bool {
        self.x.value == self.y.value && self.y.value == self.z.value
    }

    /// `Σ w_i A_i`.
    pub fn weighted(weights: &[Num], values: &[Triple]) -> Triple {
        weights
            .iter()
            .zip(values)
            .fold(Triple::zero(), |sum, (w, v)| sum.add(&v.scale(w)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;

    fn exact_text(n: &Num) -> String {
        match &n.exact {
            Exact::Known(s) => s.to_string(),
            other => format!("{other:?}"),
        }
    }

    #[test]
    fn normalizing_an_integer_vector_gives_its_exact_unit_vector() {
        let v = Triple::new(Num::integer(1), Num::integer(1), Num::integer(0));
        let n = v.normalize().unwrap();
        assert_eq!(exact_text(&n.x), "√2/2");
        assert_eq!(exact_text(&n.z), "0");
        assert!((n.x.value - 0.5f64.sqrt()).abs() < 1e-15);
        assert!(Triple::zero().normalize().is_none());
    }

    #[test]
    fn a_vector_whose_squared_length_is_irrational_has_no_exact_unit_vector() {
        // (1, √2, 0) has |v|² = 3; (1 + √2, 1, 0) has |v|² = 4 + 2√2
        let root2 = Num::integer(2).sqrt();
        let v = Triple::new(Num::one(), root2.clone(), Num::zero());
        assert_eq!(exact_text(&v.normalize().unwrap().y), "√6/3");
        let w = Triple::new(Num::one() + root2, Num::one(), Num::zero());
        assert_eq!(w.normalize().unwrap().x.exact, Exact::Unknown);
    }
}
