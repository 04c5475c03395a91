//! Light sources, their intensities and attenuation.
//!
//! In: a direction (the lecture's "infinite point light source") or a position (a point
//! light), an intensity `I_p` per channel, and an attenuation rule.
//! Out: a validated [`Light`]; [`Light::towards`] gives the normalized `L` and the
//! light–surface distance at a surface point, [`Attenuation::factor`] the factor `f_att`.
//!
//! Attenuation rules (the scene or the flags say which; none is the default):
//! - [`Attenuation::Lecture`]: `1/(s + k)`, `s` the light–surface distance or, as the
//!   lecture's slide words it, the eye–surface distance; `k > 0`. Not capped at 1, as written.
//! - [`Attenuation::Polynomial`]: `min(1, 1/(c1 + c2 d + c3 d²))`, `d` the light–surface
//!   distance (Foley et al.; OpenGL's constant/linear/quadratic); `c_i ≥ 0`, not all zero.
//!
//! A rule that needs the light's distance needs a point light.

use crate::error::Error;
use crate::illum::material::{non_negative, non_negative_rgb};
use crate::math::{Real, Rgb, Vector3, length, normalize, try_normalize};

/// Which distance the lecture's `1/(s + k)` uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DistanceFrom {
    Light,
    Eye,
}

impl DistanceFrom {
    /// `light` or `eye`, as files write it.
    pub fn name(self) -> &'static str {
        match self {
            DistanceFrom::Light => "light",
            DistanceFrom::Eye => "eye",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attenuation<T: Real> {
    None,
    Lecture { k: T, from: DistanceFrom },
    Polynomial { constant: T, linear: T, quadratic: T },
}

impl<T: Real> Attenuation<T> {
    /// The lecture's `1/(s + k)`; `k` must be finite and > 0 so the factor stays finite.
    pub fn lecture(k: T, from: DistanceFrom) -> Result<Self, Error> {
        if k.is_finite() && k > T::ZERO {
            Ok(Attenuation::Lecture { k, from })
        } else {
            Err(Error::number("attenuation k", k.to_f64(), "a finite number > 0"))
        }
    }

    /// `min(1, 1/(c1 + c2 d + c3 d²))`.
    pub fn polynomial(constant: T, linear: T, quadratic: T) -> Result<Self, Error> {
        non_negative(constant, "attenuation c1")?;
        non_negative(linear, "attenuation c2")?;
        non_negative(quadratic, "attenuation c3")?;
        if constant + linear + quadratic == T::ZERO {
            return Err(Error::number(
                "attenuation c1 + c2 + c3",
                0.0,
                "at least one coefficient > 0",
            ));
        }
        Ok(Attenuation::Polynomial {
            constant,
            linear,
            quadratic,
        })
    }

    /// Whether the rule needs the light–surface distance.
    pub fn needs_light_distance(&self) -> bool {
        matches!(
            self,
            Attenuation::Polynomial { .. }
                | Attenuation::Lecture {
                    from: DistanceFrom::Light,
                    ..
                }
        )
    }

    /// `f_att` for the given distances. `None` when the distance the rule needs is unknown.
    pub fn factor(&self, light_distance: Option<T>, eye_distance: Option<T>) -> Option<T> {
        match *self {
            Attenuation::None => Some(T::ONE),
            Attenuation::Lecture { k, from } => {
                let s = match from {
                    DistanceFrom::Light => light_distance?,
                    DistanceFrom::Eye => eye_distance?,
                };
                // f_att = 1/(s + k)
                Some(T::ONE / (s + k))
            }
            Attenuation::Polynomial {
                constant,
                linear,
                quadratic,
            } => {
                let d = light_distance?;
                // f_att = min(1, 1/(c1 + c2 d + c3 d²))
                let denominator = constant + linear * d + quadratic * d * d;
                Some(if denominator <= T::ONE {
                    T::ONE
                } else {
                    T::ONE / denominator
                })
            }
        }
    }

    pub fn convert<U: Real>(&self) -> Attenuation<U> {
        let c = |v: T| U::from_f64(v.to_f64());
        match *self {
            Attenuation::None => Attenuation::None,
            Attenuation::Lecture { k, from } => Attenuation::Lecture { k: c(k), from },
            Attenuation::Polynomial {
                constant,
                linear,
                quadratic,
            } => Attenuation::Polynomial {
                constant: c(constant),
                linear: c(linear),
                quadratic: c(quadratic),
            },
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightSource<T: Real> {
    /// The lecture's infinite point light source: `L` is the same everywhere (normalized).
    Directional { towards: T::Vec3 },
    /// A point light: `L` and the distance vary with the surface point.
    Point { position: T::Vec3 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<T: Real> {
    source: LightSource<T>,
    intensity: Rgb<T>,
    attenuation: Attenuation<T>,
}

/// `L` at a surface point, and the light–surface distance when the light has a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Incidence<T: Real> {
    pub l: T::Vec3,
    pub distance: Option<T>,
}

fn finite_point<T: Real>(p: T::Vec3, field: &str) -> Result<T::Vec3, Error> {
    if p.to_array().iter().all(|c| c.is_finite()) {
        Ok(p)
    } else {
        Err(Error::InvalidVector {
            field: field.to_string(),
            problem: crate::error::VectorProblem::NotFinite,
        })
    }
}

impl<T: Real> Light<T> {
    /// A directional light; `towards` points from the surface to the light (any length).
    pub fn directional(towards: T::Vec3, intensity: Rgb<T>) -> Result<Self, Error> {
        Ok(Light {
            source: LightSource::Directional {
                towards: normalize(towards, "light direction")?,
            },
            intensity: non_negative_rgb(intensity, "I_p")?,
            attenuation: Attenuation::None,
        })
    }

    /// A point light at `position`.
    pub fn point(position: T::Vec3, intensity: Rgb<T>) -> Result<Self, Error> {
        Ok(Light {
            source: LightSource::Point {
                position: finite_point::<T>(position, "light position")?,
            },
            intensity: non_negative_rgb(intensity, "I_p")?,
            attenuation: Attenuation::None,
        })
    }

    /// The same light with an attenuation rule. A rule that needs the light's distance
    /// is refused for a directional light (it has no distance).
    pub fn with_attenuation(self, attenuation: Attenuation<T>) -> Result<Self, Error> {
        if attenuation.needs_light_distance() && matches!(self.source, LightSource::Directional { .. }) {
            return Err(Error::input(
                "attenuation",
                "a directional light has no distance: use a point light, or attenuate by the eye distance",
            ));
        }
        Ok(Light { attenuation, ..self })
    }

    pub fn source(&self) -> &LightSource<T> {
        &self.source
    }
    pub fn intensity(&self) -> Rgb<T> {
        self.intensity
    }
    pub fn attenuation(&self) -> &Attenuation<T> {
        &self.attenuation
    }

    /// `L` (normalized, from `position` towards the light) and the distance.
    /// `None` when a point light sits exactly at the surface point.
    pub fn towards(&self, position: T::Vec3) -> Option<Incidence<T>> {
        match self.source {
            LightSource::Directional { towards } => Some(Incidence {
                l: towards,
                distance: None,
            }),
            LightSource::Point { position: light } => {
                let d = light - position;
                Some(Incidence {
                    l: try_normalize(d)?,
                    distance: Some(length(d)),
                })
            }
        }
    }

    pub fn convert<U: Real>(&self) -> Light<U> {
        let v = |p: T::Vec3| U::Vec3::from_f64(p.to_f64());
        Light {
            source: match self.source {
                LightSource::Directional { towards } => LightSource::Directional { towards: v(towards) },
                LightSource::Point { position } => LightSource::Point {
                    position: v(position),
                },
            },
            intensity: Rgb::from_f64(self.intensity.to_f64()),
            attenuation: self.attenuation.convert(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn lecture_attenuation_is_one_over_distance_plus_k() {
        let a = Attenuation::lecture(1.0, DistanceFrom::Light).unwrap();
        assert_eq!(a.factor(Some(3.0), None), Some(0.25));
        assert_eq!(a.factor(None, Some(3.0)), None);
        let e = Attenuation::lecture(2.0, DistanceFrom::Eye).unwrap();
        assert_eq!(e.factor(None, Some(2.0)), Some(0.25));
        assert!(Attenuation::lecture(0.0, DistanceFrom::Eye).is_err());
    }

    #[test]
    fn polynomial_attenuation_is_capped_at_one() {
        let a = Attenuation::polynomial(0.5, 0.0, 0.0).unwrap();
        assert_eq!(a.factor(Some(0.0), None), Some(1.0));
        let b = Attenuation::polynomial(1.0, 1.0, 1.0).unwrap();
        assert_eq!(b.factor(Some(1.0), None), Some(1.0 / 3.0));
        assert!(Attenuation::polynomial(0.0, 0.0, 0.0).is_err());
        assert!(Attenuation::polynomial(-1.0, 0.0, 1.0).is_err());
    }

    #[test]
    fn a_directional_light_refuses_distance_attenuation() {
        let l = Light::directional(DVec3::Y, Rgb::grey(1.0)).unwrap();
        assert!(
            l.with_attenuation(Attenuation::polynomial(1.0, 0.0, 1.0).unwrap())
                .is_err()
        );
        assert!(
            l.with_attenuation(Attenuation::lecture(1.0, DistanceFrom::Eye).unwrap())
                .is_ok()
        );
    }

    #[test]
    fn a_point_light_gives_l_and_distance() {
        let l = Light::<f64>::point(DVec3::new(0.0, 3.0, 4.0), Rgb::grey(1.0)).unwrap();
        let i = l.towards(DVec3::ZERO).unwrap();
        assert_eq!(i.distance, Some(5.0));
        assert!((i.l - DVec3::new(0.0, 0.6, 0.8)).length() < 1e-15);
        assert!(l.towards(DVec3::new(0.0, 3.0, 4.0)).is_none());
    }
}
