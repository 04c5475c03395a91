//! Materials: the reflectances of the Phong model, validated.
//!
//! In: `k_a`, `k_d`, `k_s` and `k_t` per channel, and the shininess `n`.
//! Out: a [`Material`] that cannot hold a negative, NaN or infinite coefficient.
//!
//! Coefficients are not capped at 1 (the lecture does not cap them, and an unclamped
//! colour is the rule inside the crate); they must be finite and ≥ 0. `n = 0` is allowed:
//! the specular term is then `k_s` wherever `V·R > 0` and zero elsewhere.

use crate::error::Error;
use crate::math::{Real, Rgb};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material<T: Real> {
    ambient: Rgb<T>,
    diffuse: Rgb<T>,
    specular: Rgb<T>,
    shininess: T,
    transmission: Rgb<T>,
}

/// Checks that a coefficient is finite and not negative.
pub(crate) fn non_negative<T: Real>(value: T, field: &str) -> Result<T, Error> {
    if value.is_finite() && value >= T::ZERO {
        Ok(value)
    } else {
        Err(Error::number(field, value.to_f64(), "a finite number ≥ 0"))
    }
}

pub(crate) fn non_negative_rgb<T: Real>(c: Rgb<T>, field: &str) -> Result<Rgb<T>, Error> {
    for (value, channel) in c.channels().into_iter().zip(["r", "g", "b"]) {
        if c.is_grey() {
            non_negative(value, field)?;
        } else {
            non_negative(value, &format!("{field}.{channel}"))?;
        }
    }
    Ok(c)
}

impl<T: Real> Material<T> {
    /// `k_a`, `k_d`, `k_s` per channel and the shininess `n`; no transmission.
    pub fn new(ambient: Rgb<T>, diffuse: Rgb<T>, specular: Rgb<T>, shininess: T) -> Result<Self, Error> {
        Ok(Material {
            ambient: non_negative_rgb(ambient, "k_a")?,
            diffuse: non_negative_rgb(diffuse, "k_d")?,
            specular: non_negative_rgb(specular, "k_s")?,
            shininess: non_negative(shininess, "n")?,
            transmission: Rgb::zero(),
        })
    }

    /// The same material with a transmission coefficient `k_t`.
    pub fn with_transmission(self, transmission: Rgb<T>) -> Result<Self, Error> {
        Ok(Material {
            transmission: non_negative_rgb(transmission, "k_t")?,
            ..self
        })
    }

    /// The peers' plastic (`../shared/peers`): `k_a` 0.1, `k_d` (0.7, 0.5, 0.3), `k_s` 0.5, `n` 32.
    pub fn plastic() -> Self {
        let f = T::from_f64;
        Material::new(
            Rgb::grey(f(0.1)),
            Rgb::new(f(0.7), f(0.5), f(0.3)),
            Rgb::grey(f(0.5)),
            f(32.0),
        )
        .expect("valid constants")
    }

    pub fn ambient(&self) -> Rgb<T> {
        self.ambient
    }
    pub fn diffuse(&self) -> Rgb<T> {
        self.diffuse
    }
    pub fn specular(&self) -> Rgb<T> {
        self.specular
    }
    pub fn shininess(&self) -> T {
        self.shininess
    }
    pub fn transmission(&self) -> Rgb<T> {
        self.transmission
    }

    /// The same material in another precision.
    pub fn convert<U: Real>(&self) -> Material<U> {
        let c = |v: Rgb<T>| Rgb::<U>::from_f64(v.to_f64());
        Material {
            ambient: c(self.ambient),
            diffuse: c(self.diffuse),
            specular: c(self.specular),
            shininess: U::from_f64(self.shininess.to_f64()),
            transmission: c(self.transmission),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_nan_and_infinite_coefficients_are_typed_errors() {
        let ok = Rgb::grey(0.5);
        assert!(Material::new(Rgb::grey(-1.0), ok, ok, 2.0).is_err());
        assert!(Material::new(ok, Rgb::new(0.1, f64::NAN, 0.2), ok, 2.0).is_err());
        assert!(Material::new(ok, ok, Rgb::grey(f64::INFINITY), 2.0).is_err());
        assert!(Material::new(ok, ok, ok, -2.0).is_err());
        let err = Material::new(ok, Rgb::new(0.1, -0.2, 0.3), ok, 2.0).unwrap_err();
        assert!(err.to_string().contains("k_d.g"), "{err}");
        assert!(Material::new(ok, ok, ok, 0.0).is_ok());
    }
}
