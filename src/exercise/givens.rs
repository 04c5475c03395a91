//! The givens of one question, read into numbers (with their exact forms) and validated.
//!
//! In: [`RawGivens`] (merged with the question's overrides) and the [`Source`] they came
//! from; a [`Reading`] (as written, or one of the mistakes that misread the givens) and
//! whether to carry exact forms.
//! Out: [`Givens`]: vectors, colours and coefficients as [`Num`] / [`Triple`], lights (an
//! `I_p` or OpenGL's per-term intensities, attenuation, a spotlight, a shadow), the polygon
//! with per-vertex colours, the point; a model matrix already applied (points by `M`,
//! normals by `(M⁻¹)ᵀ`), with the object-space values kept for the worked solution.
//!
//! Invariants (each violation an error naming `file:line:column: givens.<field>`):
//! directions (`normal`, `view`, light `direction`, spot `direction`, face normals) are
//! non-zero and finite; coefficients and intensities are finite and ≥ 0; the camera is not
//! at the surface point; a polygon has ≥ 3 vertices and a non-zero area; the point lies in
//! the triangle; a spot's cutoff is in [0°, 90°] or 180°; a model matrix is affine and
//! invertible.

use crate::error::{Error, excerpt};
use crate::exact::{Num, Triple};
use crate::exercise::format::{Field, RawAttenuation, RawGivens, RawLight, RawSpot, RawValue, RawVertex};
use crate::exercise::interpolate::{Polygon, locate_point};
use crate::exercise::source::Source;
use crate::exercise::transform::ModelMatrix;
use crate::expr::{parse_exact, parse_number, split_top_level};
use crate::illum::{DistanceFrom, SpecularModel};
use crate::math::vector_problem;
use toml::Spanned;

/// How the givens are read: as written, or as a mistake misreads them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    AsWritten,
    /// `30deg` read as 30 radians (the "degrees taken as radians" mistake).
    DegreesAsRadians,
    /// Normals transformed by the model matrix itself instead of its inverse transpose.
    NormalsByModel,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ViewerGiven {
    /// V = normalize(camera − P).
    Camera(Triple),
    /// V = normalize(direction) everywhere.
    Direction(Triple),
}

#[derive(Clone, Debug, PartialEq)]
pub enum LightPlace {
    /// As written (not yet normalized); what it means is the `light_direction` convention.
    Direction(Triple),
    /// L = normalize(position − P).
    Position(Triple),
}

/// A light's distance falloff `f_att`.
#[derive(Clone, Debug, PartialEq)]
pub enum Falloff {
    /// The lecture's `1/(s + k)`: `k` and which distance `s` is.
    Lecture { k: Num, from: DistanceFrom },
    /// OpenGL's `1/(c1 + c2 d + c3 d²)` (not capped).
    Gl {
        constant: Num,
        linear: Num,
        quadratic: Num,
    },
}

/// OpenGL's spotlight: `max(0, −L·D)^exponent` inside the cone, 0 outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Spot {
    /// The direction the spot points, as written.
    pub direction: Triple,
    /// The cone's half-angle in radians (π: no cone).
    pub cutoff: Num,
    pub exponent: Num,
}

/// What a light sends per term: `I_p` for all three (the lecture: no ambient), or
/// OpenGL's La, Ld, Ls.
#[derive(Clone, Debug, PartialEq)]
pub struct Intensities {
    pub ambient: Triple,
    pub diffuse: Triple,
    pub specular: Triple,
    /// Written as `I_p` (else as `ambient` / `diffuse` / `specular`).
    pub single: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LightGiven {
    pub place: LightPlace,
    pub intensity: Intensities,
    pub attenuation: Option<Falloff>,
    pub spot: Option<Spot>,
    pub in_shadow: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct VertexGiven {
    pub position: Triple,
    pub normal: Option<Triple>,
    /// As written (not yet normalized).
    pub face_normals: Vec<Triple>,
    pub k_a: Option<Triple>,
    pub k_d: Option<Triple>,
    pub k_s: Option<Triple>,
}

/// The model matrix and the values it was applied to (for the worked solution).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelGiven {
    pub matrix: ModelMatrix,
    pub position: Triple,
    pub normal: Option<Triple>,
}

/// Every given; `None` where the file does not give it.
#[derive(Clone, Debug, PartialEq)]
pub struct Givens {
    pub position: Triple,
    pub normal: Option<Triple>,
    pub viewer: Option<ViewerGiven>,
    pub ambient_intensity: Option<Triple>,
    pub k_a: Option<Triple>,
    pub k_d: Option<Triple>,
    pub k_s: Option<Triple>,
    pub n: Option<Num>,
    pub transmitted_intensity: Option<Triple>,
    pub k_t: Option<Triple>,
    pub specular_model: SpecularModel,
    pub lights: Vec<LightGiven>,
    pub vertices: Vec<VertexGiven>,
    pub polygon: Option<Polygon>,
    /// Barycentric coordinates of the point in the triangle.
    pub point: Option<[Num; 3]>,
    pub model: Option<ModelGiven>,
}

/// Where the point inside the triangle is, as written.
#[derive(Clone, Debug, PartialEq)]
pub enum PointGiven {
    Position(Triple),
    Barycentric([Num; 3]),
}

/// Reads fields of one source in one mode.
pub struct Reader<'a> {
    pub source: &'a Source,
    pub reading: Reading,
    /// Carry exact forms (a solution) or values only (a mistake's recomputation).
    pub exact: bool,
}

fn flatten(value: &RawValue) -> Vec<RawValue> {
    match value {
        RawValue::List(items) => items.clone(),
        RawValue::Text(text) => split_top_level(text)
            .into_iter()
            .map(|s| RawValue::Text(s.to_string()))
            .collect(),
        other => vec![other.clone()],
    }
}

/// `1 − 1e-12` of a right angle, and the same of a straight one: the cutoff's bounds.
const CUTOFF_SLACK: f64 = 1e-12;

impl Reader<'_> {
    /// Reads `raw` as written, with exact forms.
    pub fn exact(source: &Source) -> Reader<'_> {
        Reader {
            source,
            reading: Reading::AsWritten,
            exact: true,
        }
    }

    fn fail(&self, field: &Field, name: &str, message: impl Into<String>) -> Error {
        self.source
            .error(&field.span(), &format!("givens.{name}"), message)
    }

    fn scalar(&self, value: &RawValue, field: &Field, name: &str) -> Result<Num, Error> {
        let number = |x: f64, text: &str| {
            if self.exact {
                Num::literal(text, x)
            } else {
                Num::inexact(x)
            }
        };
        match value {
            RawValue::Integer(i) => Ok(if self.exact {
                Num::integer(*i)
            } else {
                Num::inexact(*i as f64)
            }),
            RawValue::Float(x) if x.is_finite() => Ok(number(*x, &x.to_string())),
            RawValue::Float(x) => Err(self.fail(field, name, format!("{x} is not a finite number"))),
            RawValue::Text(text) => {
                let text = match self.reading {
                    Reading::DegreesAsRadians => text.replace("deg", "").replace('°', ""),
                    _ => text.clone(),
                };
                let parsed = if self.exact {
                    parse_exact(&text, "")
                } else {
                    parse_number(&text, "").map(Num::inexact)
                };
                parsed.map_err(|e| match e {
                    Error::Expression { input, message, .. } => self.fail(
                        field,
                        name,
                        format!("cannot read `{}`: {message}", excerpt(&input)),
                    ),
                    other => other,
                })
            }
            RawValue::Boolean(b) => Err(self.fail(field, name, format!("expected a number, found {b}"))),
            RawValue::List(_) => Err(self.fail(field, name, "expected a number, found a list")),
        }
    }

    /// A number.
    pub fn number(&self, field: &Field, name: &str) -> Result<Num, Error> {
        self.scalar(field.get_ref(), field, name)
    }

    /// A number ≥ 0.
    pub fn coefficient(&self, field: &Field, name: &str) -> Result<Num, Error> {
        let v = self.number(field, name)?;
        if v.value < 0.0 {
            return Err(self.fail(
                field,
                name,
                format!("{} is negative, expected a number ≥ 0", v.value),
            ));
        }
        Ok(v)
    }

    fn numbers(&self, field: &Field, name: &str, count: usize) -> Result<Vec<Num>, Error> {
        let parts = flatten(field.get_ref());
        if parts.len() != count {
            let what = if count == 3 { "three" } else { "four" };
            return Err(self.fail(
                field,
                name,
                format!("expected {what} numbers, found {}", parts.len()),
            ));
        }
        parts.iter().map(|p| self.scalar(p, field, name)).collect()
    }

    /// Three numbers: `"x, y, z"` or `[x, y, z]`.
    pub fn point(&self, field: &Field, name: &str) -> Result<Triple, Error> {
        let v = self.numbers(field, name, 3)?;
        Ok(Triple::from_array(v.try_into().expect("three numbers")))
    }

    /// A vector used as a direction: non-zero.
    pub fn direction(&self, field: &Field, name: &str) -> Result<Triple, Error> {
        let v = self.point(field, name)?;
        match vector_problem(v.to_dvec3()) {
            Some(problem) => Err(self.fail(field, name, problem.to_string())),
            None => Ok(v),
        }
    }

    /// A colour: one number for every channel, or `r, g, b`; each ≥ 0.
    pub fn colour(&self, field: &Field, name: &str) -> Result<Triple, Error> {
        let c = match flatten(field.get_ref()).len() {
            1 => Triple::splat(self.number(field, name)?),
            _ => self.point(field, name)?,
        };
        if let Some(v) = c.components().iter().find(|v| v.value < 0.0) {
            return Err(self.fail(
                field,
                name,
                format!("{} is negative, expected values ≥ 0", v.value),
            ));
        }
        Ok(c)
    }

    fn optional<T>(
        &self,
        field: &Option<Field>,
        name: &str,
        read: impl Fn(&Self, &Field, &str) -> Result<T, Error>,
    ) -> Result<Option<T>, Error> {
        field.as_ref().map(|f| read(self, f, name)).transpose()
    }

    fn intensities(
        &self,
        raw: &Spanned<RawLight>,
        name: &dyn Fn(&str) -> String,
    ) -> Result<Intensities, Error> {
        let light = raw.get_ref();
        let per_term = [&light.ambient, &light.diffuse, &light.specular];
        match (&light.intensity, per_term.iter().any(|f| f.is_some())) {
            (Some(i), false) => {
                let ip = self.colour(i, &name("I_p"))?;
                Ok(Intensities {
                    ambient: Triple::zero(),
                    diffuse: ip.clone(),
                    specular: ip,
                    single: true,
                })
            }
            (None, true) => {
                let read = |f: &Option<Field>, key: &str| {
                    Ok::<_, Error>(
                        self.optional(f, &name(key), Self::colour)?
                            .unwrap_or_else(Triple::zero),
                    )
                };
                Ok(Intensities {
                    ambient: read(&light.ambient, "ambient")?,
                    diffuse: read(&light.diffuse, "diffuse")?,
                    specular: read(&light.specular, "specular")?,
                    single: false,
                })
            }
            (Some(i), true) => Err(self.fail(
                i,
                &name("I_p"),
                "give either I_p or the per-term ambient / diffuse / specular, not both",
            )),
            (None, false) => Err(self.source.error(
                &raw.span(),
                &name("I_p"),
                "missing: the light's intensity (I_p, or ambient / diffuse / specular)",
            )),
        }
    }

    fn light(&self, raw: &Spanned<RawLight>, index: usize) -> Result<LightGiven, Error> {
        let name = |key: &str| format!("lights[{index}].{key}");
        let light = raw.get_ref();
        let place = match (&light.direction, &light.position) {
            (Some(d), None) => LightPlace::Direction(self.direction(d, &name("direction"))?),
            (None, Some(p)) => LightPlace::Position(self.point(p, &name("position"))?),
            _ => {
                return Err(self.source.error(
                    &raw.span(),
                    &format!("givens.lights[{index}]"),
                    "give exactly one of `direction` (towards the light) or `position`",
                ));
            }
        };
        let positioned = matches!(place, LightPlace::Position(_));
        let attenuation = match &light.attenuation {
            None => None,
            Some(a) => Some(self.attenuation(a, &name("attenuation"), positioned)?),
        };
        let spot = match &light.spot {
            None => None,
            Some(s) if positioned => Some(self.spot(s, &name("spot"))?),
            Some(s) => {
                return Err(self.source.error(
                    &s.span(),
                    &format!("givens.{}", name("spot")),
                    "a spotlight needs a `position` (a light given by its direction has no cone)",
                ));
            }
        };
        Ok(LightGiven {
            place,
            intensity: self.intensities(raw, &name)?,
            attenuation,
            spot,
            in_shadow: light.in_shadow.as_ref().is_some_and(|s| *s.get_ref()),
        })
    }

    fn attenuation(
        &self,
        raw: &Spanned<RawAttenuation>,
        name: &str,
        positioned: bool,
    ) -> Result<Falloff, Error> {
        let a = raw.get_ref();
        let key = |k: &str| format!("{name}.{k}");
        let gl = [&a.constant, &a.linear, &a.quadratic];
        let falloff = match (&a.k, gl.iter().any(|f| f.is_some())) {
            (Some(k_field), false) => {
                let k = self.number(k_field, &key("k"))?;
                if k.value <= 0.0 {
                    return Err(self.fail(k_field, &key("k"), "expected k > 0"));
                }
                let from = match a.from.as_ref().map(|s| s.get_ref().as_str()) {
                    None | Some("light") => DistanceFrom::Light,
                    Some("eye") => DistanceFrom::Eye,
                    Some(other) => {
                        let span = a.from.as_ref().map_or(raw.span(), |s| s.span());
                        return Err(self.source.error(
                            &span,
                            &format!("givens.{}", key("from")),
                            format!("`{}`: expected \"light\" or \"eye\"", excerpt(other)),
                        ));
                    }
                };
                Falloff::Lecture { k, from }
            }
            (None, true) => {
                if let Some(from) = &a.from {
                    return Err(self.source.error(
                        &from.span(),
                        &format!("givens.{}", key("from")),
                        "OpenGL's attenuation uses the light's distance: `from` goes with `k` only",
                    ));
                }
                let read = |f: &Option<Field>, k: &str| {
                    Ok::<_, Error>(
                        self.optional(f, &key(k), Self::coefficient)?
                            .unwrap_or_else(Num::zero),
                    )
                };
                let (constant, linear, quadratic) = (
                    read(&a.constant, "constant")?,
                    read(&a.linear, "linear")?,
                    read(&a.quadratic, "quadratic")?,
                );
                if constant.value + linear.value + quadratic.value <= 0.0 {
                    return Err(self.source.error(
                        &raw.span(),
                        &format!("givens.{name}"),
                        "constant, linear and quadratic are all 0: 1/(c1 + c2 d + c3 d²) is infinite",
                    ));
                }
                Falloff::Gl {
                    constant,
                    linear,
                    quadratic,
                }
            }
            _ => {
                return Err(self.source.error(
                    &raw.span(),
                    &format!("givens.{name}"),
                    "give either k (the lecture's 1/(s + k)) or constant / linear / quadratic (OpenGL's)",
                ));
            }
        };
        let needs_position = !matches!(
            falloff,
            Falloff::Lecture {
                from: DistanceFrom::Eye,
                ..
            }
        );
        if needs_position && !positioned {
            return Err(self.source.error(
                &raw.span(),
                &format!("givens.{name}"),
                "a light given by its direction has no distance: give its position, or from = \"eye\"",
            ));
        }
        Ok(falloff)
    }

    fn spot(&self, raw: &Spanned<RawSpot>, name: &str) -> Result<Spot, Error> {
        let s = raw.get_ref();
        let key = |k: &str| format!("{name}.{k}");
        let cutoff = self.number(&s.cutoff, &key("cutoff"))?;
        let (right, straight) = (std::f64::consts::FRAC_PI_2, std::f64::consts::PI);
        let c = cutoff.value;
        let in_range = (0.0..=right * (1.0 + CUTOFF_SLACK)).contains(&c)
            || (c - straight).abs() <= straight * CUTOFF_SLACK;
        if !in_range {
            return Err(self.fail(
                &s.cutoff,
                &key("cutoff"),
                format!(
                    "{:.4}° is outside [0°, 90°] and not 180° (OpenGL's range); write degrees as \"30deg\"",
                    c.to_degrees()
                ),
            ));
        }
        let exponent = match &s.exponent {
            Some(e) => self.coefficient(e, &key("exponent"))?,
            None => Num::zero(),
        };
        Ok(Spot {
            direction: self.direction(&s.direction, &key("direction"))?,
            cutoff,
            exponent,
        })
    }

    fn vertex(&self, raw: &Spanned<RawVertex>, index: usize) -> Result<VertexGiven, Error> {
        let name = |key: &str| format!("vertices[{index}].{key}");
        let v = raw.get_ref();
        let face_normals = match &v.face_normals {
            None => Vec::new(),
            Some(list) => list
                .get_ref()
                .iter()
                .enumerate()
                .map(|(i, f)| self.direction(f, &name(&format!("face_normals[{i}]"))))
                .collect::<Result<_, _>>()?,
        };
        Ok(VertexGiven {
            position: self.point(&v.position, &name("position"))?,
            normal: self.optional(&v.normal, &name("normal"), Self::direction)?,
            face_normals,
            k_a: self.optional(&v.k_a, &name("k_a"), Self::colour)?,
            k_d: self.optional(&v.k_d, &name("k_d"), Self::colour)?,
            k_s: self.optional(&v.k_s, &name("k_s"), Self::colour)?,
        })
    }

    fn viewer(&self, raw: &RawGivens, position: &Triple) -> Result<Option<ViewerGiven>, Error> {
        match (&raw.camera, &raw.view) {
            (Some(c), None) => {
                let camera = self.point(c, "camera")?;
                if vector_problem(camera.sub(position).to_dvec3()).is_some() {
                    return Err(self.fail(
                        c,
                        "camera",
                        "the camera is at the surface point: V has no direction",
                    ));
                }
                Ok(Some(ViewerGiven::Camera(camera)))
            }
            (None, Some(v)) => Ok(Some(ViewerGiven::Direction(self.direction(v, "view")?))),
            (Some(c), Some(_)) => Err(self.fail(c, "camera", "give either `camera` or `view`, not both")),
            (None, None) => Ok(None),
        }
    }

    fn specular_model(&self, raw: &RawGivens) -> Result<SpecularModel, Error> {
        match raw.specular_model.as_ref() {
            None => Ok(SpecularModel::Phong),
            Some(s) => match s.get_ref().as_str() {
                "phong" => Ok(SpecularModel::Phong),
                "blinn" => Ok(SpecularModel::Blinn),
                other => Err(self.source.error(
                    &s.span(),
                    "givens.specular_model",
                    format!("`{}`: expected \"phong\" or \"blinn\"", excerpt(other)),
                )),
            },
        }
    }

    fn lights(&self, raw: &RawGivens) -> Result<Vec<LightGiven>, Error> {
        let Some(lights) = &raw.lights else {
            return Ok(Vec::new());
        };
        lights
            .get_ref()
            .iter()
            .enumerate()
            .map(|(i, l)| self.light(l, i + 1))
            .collect()
    }

    fn model(&self, raw: &RawGivens) -> Result<Option<ModelMatrix>, Error> {
        let Some(field) = &raw.model else { return Ok(None) };
        let rows = flatten(field.get_ref());
        if rows.len() != 4 {
            return Err(self.fail(field, "model", format!("expected 4 rows, found {}", rows.len())));
        }
        let mut matrix: Vec<[Num; 4]> = Vec::with_capacity(4);
        for (i, row) in rows.iter().enumerate() {
            let row = Spanned::new(field.span(), row.clone());
            let values = self.numbers(&row, &format!("model[{}]", i + 1), 4)?;
            matrix.push(values.try_into().expect("four numbers"));
        }
        ModelMatrix::new(matrix.try_into().expect("four rows"))
            .map(Some)
            .map_err(|message| self.fail(field, "model", message))
    }

    /// A normal in world space: `(M⁻¹)ᵀ n` (or `M n`, the mistake).
    fn world_normal(&self, model: Option<&ModelMatrix>, n: Triple) -> Triple {
        match (model, self.reading) {
            (None, _) => n,
            (Some(m), Reading::NormalsByModel) => m.normal_by_model(&n),
            (Some(m), _) => m.normal(&n),
        }
    }

    fn world_point(&self, model: Option<&ModelMatrix>, p: Triple) -> Triple {
        model.map_or(p.clone(), |m| m.point(&p))
    }

    fn polygon(
        &self,
        raw: &RawGivens,
        model: Option<&ModelMatrix>,
    ) -> Result<(Vec<VertexGiven>, Option<Polygon>), Error> {
        let Some(list) = &raw.vertices else {
            return Ok((Vec::new(), None));
        };
        let vertices: Vec<VertexGiven> = list
            .get_ref()
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let mut v = self.vertex(v, i + 1)?;
                v.position = self.world_point(model, v.position);
                v.normal = v.normal.map(|n| self.world_normal(model, n));
                v.face_normals = v
                    .face_normals
                    .into_iter()
                    .map(|n| self.world_normal(model, n))
                    .collect();
                Ok(v)
            })
            .collect::<Result<_, Error>>()?;
        let positions: Vec<Triple> = vertices.iter().map(|v| v.position.clone()).collect();
        let face_normal = self
            .optional(&raw.face_normal, "face_normal", Self::direction)?
            .map(|n| self.world_normal(model, n));
        if positions.len() < 3 && raw.face_normal.is_none() {
            // Vertex data without a polygon (a vertex normal from its face normals).
            return Ok((vertices, None));
        }
        let polygon = Polygon::new(positions, face_normal)
            .map_err(|message| self.source.error(&list.span(), "givens.vertices", message))?;
        Ok((vertices, Some(polygon)))
    }

    fn point_in(
        &self,
        raw: &RawGivens,
        polygon: Option<&Polygon>,
        model: Option<&ModelMatrix>,
    ) -> Result<Option<[Num; 3]>, Error> {
        let (field, name, given) = match (&raw.point, &raw.barycentric) {
            (Some(p), _) => (
                p,
                "point",
                PointGiven::Position(self.world_point(model, self.point(p, "point")?)),
            ),
            (None, Some(b)) => {
                let values = self.numbers(b, "barycentric", 3)?;
                (
                    b,
                    "barycentric",
                    PointGiven::Barycentric(values.try_into().expect("three numbers")),
                )
            }
            (None, None) => return Ok(None),
        };
        let Some(polygon) = polygon else {
            return Err(self.fail(field, name, "a point needs the triangle's `vertices`"));
        };
        locate_point(polygon, given)
            .map(Some)
            .map_err(|message| self.fail(field, name, message))
    }

    /// Every given of `raw`, validated, in world space.
    pub fn givens(&self, raw: &RawGivens) -> Result<Givens, Error> {
        let model = self.model(raw)?;
        let object_position = self
            .optional(&raw.position, "position", Self::point)?
            .unwrap_or_else(Triple::zero);
        let object_normal = self.optional(&raw.normal, "normal", Self::direction)?;
        let position = self.world_point(model.as_ref(), object_position.clone());
        let normal = object_normal
            .clone()
            .map(|n| self.world_normal(model.as_ref(), n));
        if let Some(n) = &normal
            && vector_problem(n.to_dvec3()).is_some()
        {
            let field = raw.normal.as_ref().expect("a normal was read");
            return Err(self.fail(field, "normal", "the transformed normal is not finite"));
        }
        let (vertices, polygon) = self.polygon(raw, model.as_ref())?;
        Ok(Givens {
            normal,
            viewer: self.viewer(raw, &position)?,
            ambient_intensity: self.optional(&raw.ambient_intensity, "I_a", Self::colour)?,
            k_a: self.optional(&raw.k_a, "k_a", Self::colour)?,
            k_d: self.optional(&raw.k_d, "k_d", Self::colour)?,
            k_s: self.optional(&raw.k_s, "k_s", Self::colour)?,
            n: self.optional(&raw.n, "n", Self::coefficient)?,
            transmitted_intensity: self.optional(&raw.transmitted_intensity, "I_t", Self::colour)?,
            k_t: self.optional(&raw.k_t, "k_t", Self::colour)?,
            specular_model: self.specular_model(raw)?,
            lights: self.lights(raw)?,
            point: self.point_in(raw, polygon.as_ref(), model.as_ref())?,
            vertices,
            polygon,
            model: model.map(|matrix| ModelGiven {
                matrix,
                position: object_position,
                normal: object_normal,
            }),
            position,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::format::RawExercise;

    fn read(text: &str) -> Result<Givens, Error> {
        let source = Source::new("t.toml", text);
        let raw: RawExercise = toml::from_str(text).unwrap();
        Reader::exact(&source).givens(&raw.givens)
    }

    #[test]
    fn expressions_arrays_and_strings_read_the_same() {
        let g =
            read("[givens]\nnormal = \"0, sqrt(3)/2, 1/2\"\ncamera = [0, \"√3/2\", 0.5]\nk_d = \"1/2\"\n")
                .unwrap();
        let n = g.normal.unwrap();
        assert!((n.to_dvec3() - glam::DVec3::new(0.0, 3f64.sqrt() / 2.0, 0.5)).length() < 1e-15);
        assert_eq!(g.viewer, Some(ViewerGiven::Camera(n)));
        assert_eq!(g.k_d, Some(Triple::splat(Num::literal("0.5", 0.5))));
    }

    #[test]
    fn a_zero_normal_is_reported_at_its_line_and_field() {
        let err = read("[givens]\nk_d = 1\nnormal = [0, 0, 0]\n")
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("t.toml:3:10: givens.normal: "), "{err}");
        assert!(err.contains("zero-length"), "{err}");
    }

    #[test]
    fn degrees_as_radians_rereads_angles() {
        let text = "[givens]\nnormal = \"sin(30deg), cos(30deg), 0\"\n";
        let source = Source::new("t.toml", text);
        let raw: RawExercise = toml::from_str(text).unwrap();
        let reader = Reader {
            source: &source,
            reading: Reading::DegreesAsRadians,
            exact: false,
        };
        let g = reader.givens(&raw.givens).unwrap();
        assert_eq!(g.normal.unwrap().to_array(), [30f64.sin(), 30f64.cos(), 0.0]);
    }

    #[test]
    fn a_spot_cutoff_outside_opengl_range_is_refused() {
        let light = |cutoff: &str| {
            format!(
                "[givens]\n[[givens.lights]]\nposition = \"0, 1, 0\"\nI_p = 1\nspot = {{ direction = \"0, -1, 0\", cutoff = \"{cutoff}\" }}\n"
            )
        };
        assert!(read(&light("30deg")).is_ok());
        assert!(read(&light("180deg")).is_ok());
        let err = read(&light("120deg")).unwrap_err().to_string();
        assert!(
            err.contains("givens.lights[1].spot.cutoff") && err.contains("120"),
            "{err}"
        );
    }
}
