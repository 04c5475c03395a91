//! Evaluation of the Phong model at one surface point: [`evaluate`] reports every term,
//! [`shade`] returns only the total (the renderer's per-pixel call). Both run the same
//! per-light kernel, [`light_terms`].

use crate::error::{Error, VectorProblem};
use crate::illum::light::{Light, LightSource};
use crate::illum::material::{Material, non_negative_rgb};
use crate::math::power::Exponent;
use crate::math::{Real, Rgb, Vector3, length, normalize, try_normalize};
use serde::Serialize;

/// How the specular term measures closeness to the mirror direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecularModel {
    /// Phong: `(V·R)^n` with `R = 2(N·L)N − L` (the lecture's; the default).
    #[default]
    Phong,
    /// Blinn–Phong: `(N·H)^n` with `H = normalize(L + V)`; an option, for comparison.
    Blinn,
}

/// Where the viewer is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Viewer<T: Real> {
    /// A non-local viewer: `V` is this direction everywhere (normalized before use).
    Direction(T::Vec3),
    /// The eye's position: `V = normalize(eye − P)` and the eye distance varies.
    Position(T::Vec3),
}

impl<T: Real> Viewer<T> {
    pub fn convert<U: Real>(&self) -> Viewer<U> {
        match *self {
            Viewer::Direction(v) => Viewer::Direction(U::Vec3::from_f64(v.to_f64())),
            Viewer::Position(eye) => Viewer::Position(U::Vec3::from_f64(eye.to_f64())),
        }
    }
}

/// Everything about the light in a scene that is not the surface's.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting<T: Real> {
    /// `I_a`, the ambient intensity per channel.
    pub ambient: Rgb<T>,
    pub lights: Vec<Light<T>>,
    /// `I_t`, the intensity transmitted through the surface (the opt-in transmission term).
    pub transmitted: Option<Rgb<T>>,
    pub specular_model: SpecularModel,
    /// The zero-specular rule: no specular term where `N·L ≤ 0` (the default). Off, as many
    /// simple renderers and some students have it, the highlight shows through the surface.
    pub specular_gate: bool,
    /// Normalize `N` before use (the default). Off, a normal is used at the length it comes
    /// with (a renderer that does not renormalize interpolated normals); `L` and `V` are
    /// always the renderer's own unit vectors.
    pub normalize: bool,
}

impl<T: Real> Lighting<T> {
    /// Validates `I_a` and `I_t`; the lights are validated by their own constructors.
    pub fn new(ambient: Rgb<T>, lights: Vec<Light<T>>) -> Result<Self, Error> {
        Ok(Lighting {
            ambient: non_negative_rgb(ambient, "I_a")?,
            lights,
            transmitted: None,
            specular_model: SpecularModel::Phong,
            specular_gate: true,
            normalize: true,
        })
    }

    pub fn with_transmitted(self, transmitted: Rgb<T>) -> Result<Self, Error> {
        Ok(Lighting {
            transmitted: Some(non_negative_rgb(transmitted, "I_t")?),
            ..self
        })
    }

    pub fn with_specular_model(self, specular_model: SpecularModel) -> Self {
        Lighting {
            specular_model,
            ..self
        }
    }

    /// The same lighting with the zero-specular rule on (`true`, the default) or off.
    pub fn with_specular_gate(self, specular_gate: bool) -> Self {
        Lighting {
            specular_gate,
            ..self
        }
    }

    /// The same lighting normalizing `N` before use (`true`, the default) or not.
    pub fn with_normalize(self, normalize: bool) -> Self {
        Lighting { normalize, ..self }
    }

    /// `N` as the lighting uses it: normalized, or (with `normalize` off) as given, once
    /// checked to be finite and non-zero.
    fn normal(&self, normal: T::Vec3) -> Result<T::Vec3, Error> {
        let unit = normalize(normal, "normal")?;
        Ok(if self.normalize { unit } else { normal })
    }

    pub fn convert<U: Real>(&self) -> Lighting<U> {
        Lighting {
            ambient: Rgb::from_f64(self.ambient.to_f64()),
            lights: self.lights.iter().map(Light::convert).collect(),
            transmitted: self.transmitted.map(|t| Rgb::from_f64(t.to_f64())),
            specular_model: self.specular_model,
            specular_gate: self.specular_gate,
            normalize: self.normalize,
        }
    }
}

/// One light's contribution at the point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LightTerms<T: Real> {
    /// `L`, normalized, from the point towards the light.
    #[serde(serialize_with = "vec_as_array")]
    pub l: T::Vec3,
    /// The light–surface distance (point lights only).
    pub distance: Option<T>,
    /// `N·L`, before the clamp.
    pub n_dot_l: T,
    /// `R = 2(N·L)N − L` (Phong) or `H = normalize(L + V)` (Blinn; zero when `L = −V`).
    #[serde(serialize_with = "vec_as_array")]
    pub reflection: T::Vec3,
    /// `V·R` (Phong) or `N·H` (Blinn), before the clamp.
    pub cos_alpha: T,
    /// `f_att`.
    pub attenuation: T,
    /// `f_att I_p k_d max(0, N·L)`.
    pub diffuse: Rgb<T>,
    /// `f_att I_p k_s (V·R)^n`, zero by the zero-specular rule.
    pub specular: Rgb<T>,
}

/// Every term at the point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Terms<T: Real> {
    #[serde(serialize_with = "vec_as_array")]
    pub n: T::Vec3,
    #[serde(serialize_with = "vec_as_array")]
    pub v: T::Vec3,
    /// The eye–surface distance, when the eye has a position.
    pub eye_distance: Option<T>,
    /// `I_a k_a`.
    pub ambient: Rgb<T>,
    /// Diffuse summed over the lights.
    pub diffuse: Rgb<T>,
    /// Specular summed over the lights.
    pub specular: Rgb<T>,
    /// `I_t k_t` (zero unless the lighting has `I_t`).
    pub transmitted: Rgb<T>,
    /// ambient + diffuse + specular + transmitted.
    pub total: Rgb<T>,
    pub lights: Vec<LightTerms<T>>,
}

fn vec_as_array<V: Vector3, S: serde::Serializer>(v: &V, s: S) -> Result<S::Ok, S::Error> {
    v.to_array().serialize(s)
}

/// `R = 2(N·L)N − L`, the mirror of `L` about `N`.
pub fn reflect<V: Vector3>(n: V, l: V) -> V {
    n * (V::Scalar::TWO * n.dot(l)) - l
}

/// `H = normalize(L + V)`; `None` when `L = −V`.
pub fn half_vector<V: Vector3>(l: V, v: V) -> Option<V> {
    try_normalize(l + v)
}

/// `max(0, N·L)`: the diffuse clamp.
pub fn diffuse_factor<T: Real>(n_dot_l: T) -> T {
    n_dot_l.max(T::ZERO)
}

/// `min(1, cos α)^n`, or 0 by the zero-specular rule (`N·L ≤ 0` or `cos α ≤ 0`).
pub fn specular_factor<T: Real>(n_dot_l: T, cos_alpha: T, shininess: T) -> T {
    gated_specular_factor(true, n_dot_l, cos_alpha, shininess)
}

/// [`specular_factor`] with the `N·L ≤ 0` half of the rule on (`gate`) or off; `cos α ≤ 0`
/// always gives 0 (no `0^0`, no odd powers of negative numbers).
pub fn gated_specular_factor<T: Real>(gate: bool, n_dot_l: T, cos_alpha: T, shininess: T) -> T {
    if zero_specular(gate, n_dot_l, cos_alpha) {
        T::ZERO
    } else {
        cos_alpha.min(T::ONE).specular_power(shininess)
    }
}

/// The zero-specular rule: no highlight where `cos α ≤ 0`, nor (with `gate`) where `N·L ≤ 0`.
fn zero_specular<T: Real>(gate: bool, n_dot_l: T, cos_alpha: T) -> bool {
    (gate && n_dot_l <= T::ZERO) || cos_alpha <= T::ZERO
}

/// [`specular_factor`] of `L` points at once (the eight-lane kernels), the shininess decided
/// once ([`Exponent`]): the same rule and the same power ([`Real::specular_powers`]) lane by
/// lane, so every lane is the one-point value bit for bit. The rule is applied after the
/// power, from `N·L` and `cos α` again: the power leaves the lanes it does not need
/// unspecified, and a select computed from the floats vectorizes where one from a `bool` mask
/// kept across the squaring loop did not. Inlined, so
/// that it is compiled for the caller's [`Simd`](crate::math::simd::Simd) level; a scalar
/// `powf` per lane (an exponent that is not an integer) stays out of line
/// ([`f64_powers`](crate::math::power::f64_powers)): inlined into the f64 kernels' lane loop,
/// the calls made them 1.6–2.5× slower (criterion, `benches/phong.rs`).
#[inline(always)]
pub fn specular_factors<T: Real, const L: usize>(
    n_dot_l: [T; L],
    cos_alpha: [T; L],
    shininess: Exponent<T>,
) -> [T; L] {
    let zero = |k: usize| zero_specular(true, n_dot_l[k], cos_alpha[k]);
    let x = cos_alpha.map(|c| c.min(T::ONE));
    let powers = T::specular_powers(x, shininess, std::array::from_fn(|k| !zero(k)));
    // 0 where the rule zeroes the term
    std::array::from_fn(|k| if zero(k) { T::ZERO } else { powers[k] })
}

/// Why a point light gives no `L` at `position`: it sits on the point, or it is so far away
/// that `light − P` overflows.
fn no_direction<T: Real>(light: &Light<T>, position: T::Vec3) -> Error {
    let message = match light.source() {
        LightSource::Point { position: at }
            if crate::math::vector_problem(*at - position) == Some(VectorProblem::NotFinite) =>
        {
            format!(
                "light − P overflows {}: the light is too far from the surface point",
                T::NAME
            )
        }
        _ => "the point light sits on the surface point: L has no direction".to_string(),
    };
    Error::input("light position", message)
}

/// The per-light kernel: `N`, `V` normalized; returns `None` when the light has no
/// direction at the point (a point light at the point itself).
fn light_terms<T: Real>(
    light: &Light<T>,
    lighting: &Lighting<T>,
    material: &Material<T>,
    position: T::Vec3,
    n: T::Vec3,
    v: T::Vec3,
    eye_distance: Option<T>,
) -> Result<LightTerms<T>, Error> {
    let incidence = light
        .towards(position)
        .ok_or_else(|| no_direction(light, position))?;
    let l = incidence.l;
    let n_dot_l = n.dot(l);
    let (reflection, cos_alpha) = match lighting.specular_model {
        // R = 2(N·L)N − L; cos α = V·R
        SpecularModel::Phong => {
            let r = reflect(n, l);
            (r, v.dot(r))
        }
        // H = normalize(L + V); cos α = N·H
        SpecularModel::Blinn => match half_vector(l, v) {
            Some(h) => (h, n.dot(h)),
            None => (T::Vec3::new(T::ZERO, T::ZERO, T::ZERO), T::ZERO),
        },
    };
    let attenuation = light
        .attenuation()
        .factor(incidence.distance, eye_distance)
        .ok_or_else(|| {
            Error::input(
                "attenuation",
                "attenuation by the eye distance needs the eye's position",
            )
        })?;
    let ip = light.intensity().scale(attenuation);
    Ok(LightTerms {
        l,
        distance: incidence.distance,
        n_dot_l,
        reflection,
        cos_alpha,
        attenuation,
        // f_att I_p k_d max(0, N·L)
        diffuse: ip.times(material.diffuse()).scale(diffuse_factor(n_dot_l)),
        // f_att I_p k_s (V·R)^n
        specular: ip.times(material.specular()).scale(gated_specular_factor(
            lighting.specular_gate,
            n_dot_l,
            cos_alpha,
            material.shininess(),
        )),
    })
}

/// `V` and the eye distance at `position`.
fn view_at<T: Real>(viewer: &Viewer<T>, position: T::Vec3) -> Result<(T::Vec3, Option<T>), Error> {
    match *viewer {
        Viewer::Direction(v) => Ok((normalize(v, "view direction")?, None)),
        Viewer::Position(eye) => {
            let d = eye - position;
            let reason = match crate::math::vector_problem(d) {
                Some(VectorProblem::ZeroLength) => {
                    "the eye is on the surface point: V has no direction".to_string()
                }
                Some(VectorProblem::NotFinite) => {
                    format!(
                        "eye − P overflows {}: the eye is too far from the surface point",
                        T::NAME
                    )
                }
                None => return Ok((normalize(d, "eye position")?, Some(length(d)))),
            };
            Err(Error::input("eye position", reason))
        }
    }
}

/// `I_a k_a`.
fn ambient<T: Real>(lighting: &Lighting<T>, material: &Material<T>) -> Rgb<T> {
    lighting.ambient.times(material.ambient())
}

/// `I_t k_t`, zero unless the lighting has `I_t`.
fn transmitted<T: Real>(lighting: &Lighting<T>, material: &Material<T>) -> Rgb<T> {
    lighting
        .transmitted
        .map_or(Rgb::zero(), |it| it.times(material.transmission()))
}

/// `I = I_a k_a + Σ diffuse + Σ specular + I_t k_t`, summed in this one order everywhere.
fn total<T: Real>(
    lighting: &Lighting<T>,
    material: &Material<T>,
    diffuse: Rgb<T>,
    specular: Rgb<T>,
) -> Rgb<T> {
    ambient(lighting, material)
        .plus(diffuse)
        .plus(specular)
        .plus(transmitted(lighting, material))
}

/// Evaluates every term of the Phong model at one surface point.
pub fn evaluate<T: Real>(
    lighting: &Lighting<T>,
    material: &Material<T>,
    position: T::Vec3,
    normal: T::Vec3,
    viewer: &Viewer<T>,
) -> Result<Terms<T>, Error> {
    let n = lighting.normal(normal)?;
    let (v, eye_distance) = view_at(viewer, position)?;
    let lights = lighting
        .lights
        .iter()
        .map(|light| light_terms(light, lighting, material, position, n, v, eye_distance))
        .collect::<Result<Vec<_>, _>>()?;
    let diffuse = lights.iter().fold(Rgb::zero(), |sum, t| sum.plus(t.diffuse));
    let specular = lights.iter().fold(Rgb::zero(), |sum, t| sum.plus(t.specular));
    Ok(Terms {
        n,
        v,
        eye_distance,
        ambient: ambient(lighting, material),
        diffuse,
        specular,
        transmitted: transmitted(lighting, material),
        total: total(lighting, material, diffuse, specular),
        lights,
    })
}

/// The total colour only: the same kernel as [`evaluate`], without collecting the terms.
pub fn shade<T: Real>(
    lighting: &Lighting<T>,
    material: &Material<T>,
    position: T::Vec3,
    normal: T::Vec3,
    viewer: &Viewer<T>,
) -> Result<Rgb<T>, Error> {
    let n = lighting.normal(normal)?;
    let (v, eye_distance) = view_at(viewer, position)?;
    let (mut diffuse, mut specular) = (Rgb::zero(), Rgb::zero());
    for light in &lighting.lights {
        let t = light_terms(light, lighting, material, position, n, v, eye_distance)?;
        diffuse = diffuse.plus(t.diffuse);
        specular = specular.plus(t.specular);
    }
    Ok(total(lighting, material, diffuse, specular))
}

impl<T: Real> LightSource<T> {
    /// A short description for printed solutions.
    pub fn describe(&self) -> String {
        let f = |v: T::Vec3| {
            let a = v.to_f64();
            format!("({:.5}, {:.5}, {:.5})", a.x, a.y, a.z)
        };
        match *self {
            LightSource::Directional { towards } => format!("directional, L = {}", f(towards)),
            LightSource::Point { position } => format!("point light at {}", f(position)),
        }
    }
}
