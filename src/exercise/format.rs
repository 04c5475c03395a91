//! The exercise file as written: TOML tables with every value's span.
//!
//! In: the text of an exercise file (format: `exercises/README.md`).
//! Out: [`RawExercise`]: the givens and questions exactly as written (numbers or expression
//! strings, each with its byte span), with a question's `overrides` merged over the givens
//! by [`RawGivens::overridden_by`]. Values are read into numbers by `givens.rs`.
//!
//! Invariant: unknown keys are errors (`deny_unknown_fields`), so a typo is reported at its
//! line instead of being silently ignored.

use serde::Deserialize;
use std::ops::Range;
use toml::Spanned;

/// A value as written: a number, an expression string (`"sqrt(3)/2"`, `"0, 1, 0"`) or an
/// array of numbers / expressions (`[0, "√3/2", 0.5]`).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum RawValue {
    Integer(i64),
    Float(f64),
    Boolean(bool),
    Text(String),
    List(Vec<RawValue>),
}

pub type Field = Spanned<RawValue>;

impl RawValue {
    /// The value as an expression string: a string's contents, an array's items joined by
    /// commas, a number as written (`raw`, the text its span covers).
    pub fn written(&self, raw: &str) -> String {
        let item = |v: &RawValue| match v {
            RawValue::Text(t) => t.clone(),
            RawValue::Integer(n) => n.to_string(),
            RawValue::Float(x) => x.to_string(),
            RawValue::Boolean(b) => b.to_string(),
            RawValue::List(_) => "[…]".into(),
        };
        match self {
            RawValue::Text(t) => t.clone(),
            RawValue::List(items) => items.iter().map(item).collect::<Vec<_>>().join(", "),
            _ => raw.trim().to_string(),
        }
    }
}

#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExercise {
    pub title: Option<String>,
    pub source: Option<String>,
    pub note: Option<String>,
    /// The file's conventions (every key optional: the lecture's by default).
    pub conventions: Option<Spanned<RawConventions>>,
    #[serde(default)]
    pub givens: RawGivens,
    #[serde(default)]
    pub questions: Vec<Spanned<RawQuestion>>,
    /// `[variants]`: read by `variants.rs` (from the text, with its own line lookup).
    pub variants: Option<toml::Value>,
}

/// `[conventions]`, or a question's `conventions = {...}`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawConventions {
    /// `true`, `false`, or the list of the vectors normalized (`["N", "V"]`).
    pub normalize: Option<Spanned<RawNormalize>>,
    pub clamp: Option<Spanned<bool>>,
    /// `"to_light"` or `"from_light"`.
    pub light_direction: Option<Spanned<String>>,
    /// `"geometric"` or `"vertex_average"`.
    pub face_normal: Option<Spanned<String>>,
    pub two_sided: Option<Spanned<bool>>,
    pub specular_gate: Option<Spanned<bool>>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum RawNormalize {
    All(bool),
    Only(Vec<String>),
}

/// `[givens]`, and a question's `[questions.overrides]` (the same keys).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGivens {
    /// The surface point P (default the origin).
    pub position: Option<Field>,
    /// The surface normal N (any length).
    pub normal: Option<Field>,
    /// The camera's position: V = normalize(camera − P).
    pub camera: Option<Field>,
    /// A direction to the viewer (a non-local viewer), instead of `camera`.
    pub view: Option<Field>,
    #[serde(rename = "I_a", alias = "i_a")]
    pub ambient_intensity: Option<Field>,
    pub k_a: Option<Field>,
    pub k_d: Option<Field>,
    pub k_s: Option<Field>,
    pub n: Option<Field>,
    #[serde(rename = "I_t", alias = "i_t")]
    pub transmitted_intensity: Option<Field>,
    pub k_t: Option<Field>,
    /// `"phong"` (default) or `"blinn"`.
    pub specular_model: Option<Spanned<String>>,
    pub lights: Option<Spanned<Vec<Spanned<RawLight>>>>,
    /// The polygon's vertices, in order (counter-clockwise seen from outside).
    pub vertices: Option<Spanned<Vec<Spanned<RawVertex>>>>,
    /// The polygon's face normal, when not computed from the vertices.
    pub face_normal: Option<Field>,
    /// The point inside the triangle, as a position ...
    pub point: Option<Field>,
    /// ... or as barycentric coordinates.
    pub barycentric: Option<Field>,
    /// A 4×4 model matrix (rows) applied to the points; normals by its inverse transpose.
    pub model: Option<Field>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLight {
    /// Direction from the surface towards the light (the lecture's infinite point light).
    pub direction: Option<Field>,
    /// A point light's position.
    pub position: Option<Field>,
    #[serde(rename = "I_p", alias = "i_p")]
    pub intensity: Option<Field>,
    /// OpenGL's per-term intensities (La, Ld, Ls), instead of `I_p`.
    pub ambient: Option<Field>,
    pub diffuse: Option<Field>,
    pub specular: Option<Field>,
    pub attenuation: Option<Spanned<RawAttenuation>>,
    pub spot: Option<Spanned<RawSpot>>,
    /// The light is blocked: no diffuse or specular term from it.
    pub in_shadow: Option<Spanned<bool>>,
}

/// The lecture's `1/(s + k)`, or OpenGL's `1/(c1 + c2 d + c3 d²)`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAttenuation {
    pub k: Option<Field>,
    /// `"light"` (default: s is the light–surface distance) or `"eye"`.
    pub from: Option<Spanned<String>>,
    pub constant: Option<Field>,
    pub linear: Option<Field>,
    pub quadratic: Option<Field>,
}

/// OpenGL's spotlight: the direction it points, the cone's half-angle, the exponent.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpot {
    pub direction: Field,
    pub cutoff: Field,
    pub exponent: Option<Field>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawVertex {
    pub position: Field,
    /// The vertex normal, when given.
    pub normal: Option<Field>,
    /// The normals of the faces around the vertex: N_v = Σ N_i / |Σ N_i|.
    pub face_normals: Option<Spanned<Vec<Field>>>,
    /// The vertex's own material colours (Gouraud lights each vertex with its own; Phong
    /// shading interpolates them).
    pub k_a: Option<Field>,
    pub k_d: Option<Field>,
    pub k_s: Option<Field>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawQuestion {
    pub id: Spanned<String>,
    /// The words of the question.
    pub text: Option<String>,
    pub quantity: Spanned<String>,
    /// Which light, 1-based, for per-light quantities (default 1).
    pub light: Option<Spanned<i64>>,
    /// `"r"`, `"g"` or `"b"`: one channel of a colour.
    pub channel: Option<Spanned<String>>,
    /// Which vertex, 1-based, for `vertex_normal`.
    pub vertex: Option<Spanned<i64>>,
    /// Which term a shading quantity reports (default `total`).
    pub term: Option<Spanned<String>>,
    pub tolerance: Option<Spanned<RawTolerance>>,
    /// The answer the author expects; `solve` says whether the computation agrees.
    pub expected: Option<Field>,
    pub overrides: Option<RawGivens>,
    /// This question's conventions, over the file's.
    pub conventions: Option<Spanned<RawConventions>>,
}

#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTolerance {
    pub relative: Option<f64>,
    pub absolute: Option<f64>,
    /// PrairieLearn's `comparison="sigfig"`.
    pub sigfigs: Option<i64>,
    /// PrairieLearn's `comparison="decdig"`.
    pub decimals: Option<i64>,
}

/// `over.field` where given, `self.field` otherwise.
macro_rules! merged {
    ($base:expr, $over:expr; $($field:ident),*) => {
        RawGivens { $($field: $over.$field.clone().or_else(|| $base.$field.clone())),* }
    };
}

/// The keys present, with their spans, in file order of the struct.
macro_rules! written {
    ($s:expr; $($field:ident => $key:literal),*) => {
        [$(($key, $s.$field.as_ref().map(|f| f.span()))),*]
            .into_iter()
            .filter_map(|(key, span)| span.map(|s| (key, s)))
            .collect()
    };
}

impl RawGivens {
    /// Every key given, with the span of its value (to quote overrides in solutions).
    pub fn written(&self) -> Vec<(&'static str, Range<usize>)> {
        written!(self; position => "position", normal => "normal", camera => "camera", view => "view",
            ambient_intensity => "I_a", k_a => "k_a", k_d => "k_d", k_s => "k_s", n => "n",
            transmitted_intensity => "I_t", k_t => "k_t", specular_model => "specular_model",
            lights => "lights", vertices => "vertices", face_normal => "face_normal", point => "point",
            barycentric => "barycentric", model => "model")
    }

    /// The givens with a question's overrides applied. Keys that exclude each other are
    /// replaced together: a `camera` override drops a base `view` (and vice versa), a
    /// `point` override drops a base `barycentric` (and vice versa).
    pub fn overridden_by(&self, over: &RawGivens) -> RawGivens {
        let mut m = merged!(self, over; position, normal, camera, view, ambient_intensity, k_a, k_d, k_s, n,
            transmitted_intensity, k_t, specular_model, lights, vertices, face_normal, point, barycentric,
            model);
        if over.camera.is_some() || over.view.is_some() {
            (m.camera, m.view) = (over.camera.clone(), over.view.clone());
        }
        if over.point.is_some() || over.barycentric.is_some() {
            (m.point, m.barycentric) = (over.point.clone(), over.barycentric.clone());
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_camera_override_replaces_the_view_direction() {
        let text = "[givens]\nview = \"0,1,0\"\nk_d = 1\n[[questions]]\nid = \"a\"\nquantity = \"diffuse\"\n\
                    [questions.overrides]\ncamera = [0, \"√3/2\", 0.5]\n";
        let raw: RawExercise = toml::from_str(text).unwrap();
        let over = raw.questions[0].get_ref().overrides.as_ref().unwrap();
        let m = raw.givens.overridden_by(over);
        assert!(m.view.is_none());
        assert!(matches!(m.camera.unwrap().get_ref(), RawValue::List(v) if v.len() == 3));
        assert_eq!(m.k_d.unwrap().into_inner(), RawValue::Integer(1));
    }

    #[test]
    fn unknown_keys_are_errors_with_a_span() {
        let err = toml::from_str::<RawExercise>("[givens]\nkd = 1\n").unwrap_err();
        assert!(err.message().contains("kd"), "{}", err.message());
        assert!(err.span().is_some());
    }
}
