//! The givens of one question, read into numbers and validated.
//!
//! In: [`RawGivens`] (merged with the question's overrides) and the [`Source`] they came
//! from; a [`Reading`] mode (exact, or with degrees taken as radians for that mistake).
//! Out: [`Givens`]: f64 vectors, colours and coefficients, lights, the polygon and the point.
//!
//! Invariants (each violation an error naming `file:line:column: givens.<field>`):
//! directions (`normal`, `view`, light `direction`, face normals) are non-zero and finite;
//! coefficients and intensities are finite and ≥ 0; the camera is not at the surface point;
//! a polygon has ≥ 3 vertices and a non-zero area; the point lies in the triangle.

use crate::error::{Error, excerpt};
use crate::exercise::format::{Field, RawGivens, RawLight, RawValue, RawVertex};
use crate::exercise::interpolate::{Polygon, locate_point};
use crate::exercise::source::Source;
use crate::expr::{parse_number, split_top_level};
use crate::illum::{DistanceFrom, SpecularModel};
use crate::math::{Rgb, vector_problem};
use glam::DVec3;
use toml::Spanned;

/// How expressions are read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    Exact,
    /// `30deg` read as 30 radians (the "degrees taken as radians" mistake).
    DegreesAsRadians,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViewerGiven {
    /// V = normalize(camera − P).
    Camera(DVec3),
    /// V = normalize(direction) everywhere.
    Direction(DVec3),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightPlace {
    /// L = normalize(direction), as written (not yet normalized).
    Direction(DVec3),
    /// L = normalize(position − P).
    Position(DVec3),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightGiven {
    pub place: LightPlace,
    pub intensity: Rgb<f64>,
    /// The lecture's `1/(s + k)`: `k` and which distance `s` is.
    pub attenuation: Option<(f64, DistanceFrom)>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct VertexGiven {
    pub position: DVec3,
    pub normal: Option<DVec3>,
    /// As written (not yet normalized).
    pub face_normals: Vec<DVec3>,
}

/// Every given, in f64; `None` where the file does not give it.
#[derive(Clone, Debug, PartialEq)]
pub struct Givens {
    pub position: DVec3,
    pub normal: Option<DVec3>,
    pub viewer: Option<ViewerGiven>,
    pub ambient_intensity: Option<Rgb<f64>>,
    pub k_a: Option<Rgb<f64>>,
    pub k_d: Option<Rgb<f64>>,
    pub k_s: Option<Rgb<f64>>,
    pub n: Option<f64>,
    pub transmitted_intensity: Option<Rgb<f64>>,
    pub k_t: Option<Rgb<f64>>,
    pub specular_model: SpecularModel,
    pub lights: Vec<LightGiven>,
    pub vertices: Vec<VertexGiven>,
    pub polygon: Option<Polygon>,
    /// Barycentric coordinates of the point in the triangle.
    pub point: Option<[f64; 3]>,
}

/// Reads fields of one source in one mode.
pub struct Reader<'a> {
    pub source: &'a Source,
    pub reading: Reading,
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

impl Reader<'_> {
    fn fail(&self, field: &Field, name: &str, message: impl Into<String>) -> Error {
        self.source
            .error(&field.span(), &format!("givens.{name}"), message)
    }

    fn scalar(&self, value: &RawValue, field: &Field, name: &str) -> Result<f64, Error> {
        match value {
            RawValue::Integer(i) => Ok(*i as f64),
            RawValue::Float(x) if x.is_finite() => Ok(*x),
            RawValue::Float(x) => Err(self.fail(field, name, format!("{x} is not a finite number"))),
            RawValue::Text(text) => {
                let text = match self.reading {
                    Reading::Exact => text.clone(),
                    Reading::DegreesAsRadians => text.replace("deg", "").replace('°', ""),
                };
                parse_number(&text, "").map_err(|e| match e {
                    Error::Expression { input, message, .. } => self.fail(
                        field,
                        name,
                        format!("cannot read `{}`: {message}", excerpt(&input)),
                    ),
                    other => other,
                })
            }
            RawValue::List(_) => Err(self.fail(field, name, "expected a number, found a list")),
        }
    }

    /// A number.
    pub fn number(&self, field: &Field, name: &str) -> Result<f64, Error> {
        self.scalar(field.get_ref(), field, name)
    }

    /// A number ≥ 0.
    pub fn coefficient(&self, field: &Field, name: &str) -> Result<f64, Error> {
        let v = self.number(field, name)?;
        if v < 0.0 {
            return Err(self.fail(field, name, format!("{v} is negative, expected a number ≥ 0")));
        }
        Ok(v)
    }

    /// Three numbers: `"x, y, z"` or `[x, y, z]`.
    pub fn triple(&self, field: &Field, name: &str) -> Result<[f64; 3], Error> {
        let parts = flatten(field.get_ref());
        if parts.len() != 3 {
            return Err(self.fail(
                field,
                name,
                format!("expected three numbers, found {}", parts.len()),
            ));
        }
        let mut out = [0.0; 3];
        for (slot, part) in out.iter_mut().zip(&parts) {
            *slot = self.scalar(part, field, name)?;
        }
        Ok(out)
    }

    pub fn point(&self, field: &Field, name: &str) -> Result<DVec3, Error> {
        self.triple(field, name).map(DVec3::from_array)
    }

    /// A vector used as a direction: non-zero.
    pub fn direction(&self, field: &Field, name: &str) -> Result<DVec3, Error> {
        let v = self.point(field, name)?;
        match vector_problem(v) {
            Some(problem) => Err(self.fail(field, name, problem.to_string())),
            None => Ok(v),
        }
    }

    /// A colour: one number for every channel, or `r, g, b`; each ≥ 0.
    pub fn colour(&self, field: &Field, name: &str) -> Result<Rgb<f64>, Error> {
        let c = match flatten(field.get_ref()).len() {
            1 => [self.number(field, name)?; 3],
            _ => self.triple(field, name)?,
        };
        if let Some(v) = c.iter().find(|v| **v < 0.0) {
            return Err(self.fail(field, name, format!("{v} is negative, expected values ≥ 0")));
        }
        Ok(Rgb::from_channels(c))
    }

    fn optional<T>(
        &self,
        field: &Option<Field>,
        name: &str,
        read: impl Fn(&Self, &Field, &str) -> Result<T, Error>,
    ) -> Result<Option<T>, Error> {
        field.as_ref().map(|f| read(self, f, name)).transpose()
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
        let intensity = match &light.intensity {
            Some(i) => self.colour(i, &name("I_p"))?,
            None => {
                return Err(self
                    .source
                    .error(&raw.span(), &name("I_p"), "missing: the light's intensity"));
            }
        };
        let attenuation = match &light.attenuation {
            None => None,
            Some(a) => Some(self.attenuation(a, &name("attenuation"))?),
        };
        if let (Some((_, DistanceFrom::Light)), LightPlace::Direction(_)) = (attenuation, place) {
            return Err(self.source.error(
                &raw.span(),
                &name("attenuation"),
                "a light given by its direction has no distance: give its position, or from = \"eye\"",
            ));
        }
        Ok(LightGiven {
            place,
            intensity,
            attenuation,
        })
    }

    fn attenuation(
        &self,
        raw: &Spanned<crate::exercise::format::RawAttenuation>,
        name: &str,
    ) -> Result<(f64, DistanceFrom), Error> {
        let k = self.number(&raw.get_ref().k, &format!("{name}.k"))?;
        if k <= 0.0 {
            return Err(self.fail(&raw.get_ref().k, &format!("{name}.k"), "expected k > 0"));
        }
        let from = match raw.get_ref().from.as_ref().map(|s| s.get_ref().as_str()) {
            None | Some("light") => DistanceFrom::Light,
            Some("eye") => DistanceFrom::Eye,
            Some(other) => {
                let span = raw.get_ref().from.as_ref().map_or(raw.span(), |s| s.span());
                return Err(self.source.error(
                    &span,
                    &format!("givens.{name}.from"),
                    format!("`{other}`: expected \"light\" or \"eye\""),
                ));
            }
        };
        Ok((k, from))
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
        })
    }

    fn viewer(&self, raw: &RawGivens, position: DVec3) -> Result<Option<ViewerGiven>, Error> {
        match (&raw.camera, &raw.view) {
            (Some(c), None) => {
                let camera = self.point(c, "camera")?;
                if vector_problem(camera - position).is_some() {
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
                    format!("`{other}`: expected \"phong\" or \"blinn\""),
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

    fn polygon(&self, raw: &RawGivens) -> Result<(Vec<VertexGiven>, Option<Polygon>), Error> {
        let Some(list) = &raw.vertices else {
            return Ok((Vec::new(), None));
        };
        let vertices: Vec<VertexGiven> = list
            .get_ref()
            .iter()
            .enumerate()
            .map(|(i, v)| self.vertex(v, i + 1))
            .collect::<Result<_, _>>()?;
        let positions: Vec<DVec3> = vertices.iter().map(|v| v.position).collect();
        let face_normal = self.optional(&raw.face_normal, "face_normal", Self::direction)?;
        if positions.len() < 3 && raw.face_normal.is_none() {
            // Vertex data without a polygon (a vertex normal from its face normals).
            return Ok((vertices, None));
        }
        let polygon = Polygon::new(positions, face_normal)
            .map_err(|message| self.source.error(&list.span(), "givens.vertices", message))?;
        Ok((vertices, Some(polygon)))
    }

    fn point_in(&self, raw: &RawGivens, polygon: Option<&Polygon>) -> Result<Option<[f64; 3]>, Error> {
        let (field, name, given) = match (&raw.point, &raw.barycentric) {
            (Some(p), _) => (p, "point", PointGiven::Position(self.point(p, "point")?)),
            (None, Some(b)) => (
                b,
                "barycentric",
                PointGiven::Barycentric(self.triple(b, "barycentric")?),
            ),
            (None, None) => return Ok(None),
        };
        let Some(polygon) = polygon else {
            return Err(self.fail(field, name, "a point needs the triangle's `vertices`"));
        };
        locate_point(polygon, given)
            .map(Some)
            .map_err(|message| self.fail(field, name, message))
    }

    /// Every given of `raw`, validated.
    pub fn givens(&self, raw: &RawGivens) -> Result<Givens, Error> {
        let position = self
            .optional(&raw.position, "position", Self::point)?
            .unwrap_or(DVec3::ZERO);
        let (vertices, polygon) = self.polygon(raw)?;
        Ok(Givens {
            position,
            normal: self.optional(&raw.normal, "normal", Self::direction)?,
            viewer: self.viewer(raw, position)?,
            ambient_intensity: self.optional(&raw.ambient_intensity, "I_a", Self::colour)?,
            k_a: self.optional(&raw.k_a, "k_a", Self::colour)?,
            k_d: self.optional(&raw.k_d, "k_d", Self::colour)?,
            k_s: self.optional(&raw.k_s, "k_s", Self::colour)?,
            n: self.optional(&raw.n, "n", Self::coefficient)?,
            transmitted_intensity: self.optional(&raw.transmitted_intensity, "I_t", Self::colour)?,
            k_t: self.optional(&raw.k_t, "k_t", Self::colour)?,
            specular_model: self.specular_model(raw)?,
            lights: self.lights(raw)?,
            point: self.point_in(raw, polygon.as_ref())?,
            vertices,
            polygon,
        })
    }
}

/// Where the point inside the triangle is, as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PointGiven {
    Position(DVec3),
    Barycentric([f64; 3]),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::format::RawExercise;

    fn read(text: &str) -> Result<Givens, Error> {
        let source = Source::new("t.toml", text);
        let raw: RawExercise = toml::from_str(text).unwrap();
        Reader {
            source: &source,
            reading: Reading::Exact,
        }
        .givens(&raw.givens)
    }

    #[test]
    fn expressions_arrays_and_strings_read_the_same() {
        let g =
            read("[givens]\nnormal = \"0, sqrt(3)/2, 1/2\"\ncamera = [0, \"√3/2\", 0.5]\nk_d = \"1/2\"\n")
                .unwrap();
        let n = g.normal.unwrap();
        assert!((n - DVec3::new(0.0, 3f64.sqrt() / 2.0, 0.5)).length() < 1e-15);
        assert_eq!(g.viewer, Some(ViewerGiven::Camera(n)));
        assert_eq!(g.k_d, Some(Rgb::grey(0.5)));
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
        };
        let g = reader.givens(&raw.givens).unwrap();
        assert_eq!(g.normal.unwrap(), DVec3::new(30f64.sin(), 30f64.cos(), 0.0));
    }
}
