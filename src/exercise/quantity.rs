//! What a question asks for, and the values answers are compared with.
//!
//! In: the `quantity` (and `term`) names written in an exercise file.
//! Out: [`Quantity`] with its [`Kind`] (a scalar, a vector or a colour), the givens it
//! needs ([`Quantity::needs`]), and [`Value`], the computed or answered value.
//!
//! Invariant: every name in [`Quantity::ALL`] has one canonical spelling (printed in
//! solutions) and a few accepted aliases (the lecture's symbols: `N·L`, `V·R`, `R`, `H`).

use crate::exercise::closed_form;
use crate::illum::report;
use crate::math::Rgb;
use glam::DVec3;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// `I_a k_a`.
    Ambient,
    /// `Σ f_att I_p k_d max(0, N·L)` (or one light's).
    Diffuse,
    /// `Σ f_att I_p k_s (V·R)^n` (or one light's).
    Specular,
    /// `I_t k_t`.
    Transmitted,
    /// The whole model: ambient + diffuse + specular (+ transmitted).
    Total,
    /// `N·L` for one light, before the clamp.
    NDotL,
    /// `R = 2(N·L)N − L`.
    Reflection,
    /// `V·R`, before the clamp.
    VDotR,
    /// `H = normalize(L + V)`.
    HalfVector,
    /// `N·H`.
    NDotH,
    /// `L`, normalized.
    LightVector,
    /// `V`, normalized.
    ViewVector,
    /// `N`, normalized.
    Normal,
    /// `f_att`.
    Attenuation,
    /// The polygon's face normal.
    FaceNormal,
    /// `N_v = Σ N_i / |Σ N_i|` at one vertex.
    VertexNormal,
    /// The point's barycentric coordinates in the triangle.
    Barycentric,
    /// Gouraud: the vertex colours interpolated at the point.
    Gouraud,
    /// Phong shading: the vertex normals interpolated at the point and renormalized.
    PhongNormal,
    /// Phong shading: the lighting evaluated at the point with the interpolated normal.
    PhongShaded,
    /// Flat shading: the lighting at the polygon's centre with the face normal.
    Flat,
}

/// The shape of a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Scalar,
    Vector,
    Colour,
}

/// A given a quantity needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Need {
    Normal,
    Viewer,
    Lights,
    AmbientIntensity,
    KA,
    KD,
    KS,
    Shininess,
    Transmission,
    Polygon,
    Triangle,
    Point,
    FaceNormals,
    VertexNormals,
}

impl Need {
    /// The key a file gives it with.
    pub fn key(self) -> &'static str {
        match self {
            Need::Normal => "givens.normal",
            Need::Viewer => "givens.camera (or givens.view)",
            Need::Lights => "givens.lights",
            Need::AmbientIntensity => "givens.I_a",
            Need::KA => "givens.k_a",
            Need::KD => "givens.k_d",
            Need::KS => "givens.k_s",
            Need::Shininess => "givens.n",
            Need::Transmission => "givens.I_t and givens.k_t",
            Need::Polygon => "givens.vertices (at least 3)",
            Need::Triangle => "givens.vertices (exactly 3)",
            Need::Point => "givens.point (or givens.barycentric)",
            Need::FaceNormals => "the vertex's face_normals",
            Need::VertexNormals => "every vertex's normal (or face_normals)",
        }
    }
}

impl Quantity {
    pub const ALL: [Quantity; 21] = [
        Quantity::Ambient,
        Quantity::Diffuse,
        Quantity::Specular,
        Quantity::Transmitted,
        Quantity::Total,
        Quantity::NDotL,
        Quantity::Reflection,
        Quantity::VDotR,
        Quantity::HalfVector,
        Quantity::NDotH,
        Quantity::LightVector,
        Quantity::ViewVector,
        Quantity::Normal,
        Quantity::Attenuation,
        Quantity::FaceNormal,
        Quantity::VertexNormal,
        Quantity::Barycentric,
        Quantity::Gouraud,
        Quantity::PhongNormal,
        Quantity::PhongShaded,
        Quantity::Flat,
    ];

    /// The canonical name and the accepted aliases.
    pub fn names(self) -> &'static [&'static str] {
        match self {
            Quantity::Ambient => &["ambient"],
            Quantity::Diffuse => &["diffuse"],
            Quantity::Specular => &["specular"],
            Quantity::Transmitted => &["transmitted"],
            Quantity::Total => &["total", "colour", "color", "intensity", "I"],
            Quantity::NDotL => &["n_dot_l", "N·L", "N.L", "cos_theta"],
            Quantity::Reflection => &["reflection", "R"],
            Quantity::VDotR => &["v_dot_r", "V·R", "V.R", "cos_alpha"],
            Quantity::HalfVector => &["half_vector", "H"],
            Quantity::NDotH => &["n_dot_h", "N·H", "N.H"],
            Quantity::LightVector => &["light_vector", "L"],
            Quantity::ViewVector => &["view_vector", "V"],
            Quantity::Normal => &["normal", "N"],
            Quantity::Attenuation => &["attenuation", "f_att"],
            Quantity::FaceNormal => &["face_normal"],
            Quantity::VertexNormal => &["vertex_normal"],
            Quantity::Barycentric => &["barycentric"],
            Quantity::Gouraud => &["gouraud"],
            Quantity::PhongNormal => &["phong_normal", "interpolated_normal"],
            Quantity::PhongShaded => &["phong_shaded", "phong"],
            Quantity::Flat => &["flat"],
        }
    }

    pub fn name(self) -> &'static str {
        self.names()[0]
    }

    pub fn parse(name: &str) -> Option<Quantity> {
        Quantity::ALL.into_iter().find(|q| q.names().contains(&name))
    }

    /// Every canonical name, for error messages.
    pub fn list() -> String {
        Quantity::ALL.map(|q| q.name()).join(", ")
    }

    /// What it is, in words, for diagnoses ("matches the specular term with …").
    pub fn describe(self) -> &'static str {
        match self {
            Quantity::Ambient => "the ambient term",
            Quantity::Diffuse => "the diffuse term",
            Quantity::Specular => "the specular term",
            Quantity::Transmitted => "the transmitted term",
            Quantity::Total => "the total",
            Quantity::NDotL => "N·L",
            Quantity::Reflection => "R",
            Quantity::VDotR => "V·R",
            Quantity::HalfVector => "H",
            Quantity::NDotH => "N·H",
            Quantity::LightVector => "L",
            Quantity::ViewVector => "V",
            Quantity::Normal => "N",
            Quantity::Attenuation => "the attenuation factor",
            Quantity::FaceNormal => "the face normal",
            Quantity::VertexNormal => "the vertex normal",
            Quantity::Barycentric => "the barycentric coordinates",
            Quantity::Gouraud => "the Gouraud colour",
            Quantity::PhongNormal => "the interpolated normal",
            Quantity::PhongShaded => "the Phong-shaded value",
            Quantity::Flat => "the flat-shaded colour",
        }
    }

    pub fn kind(self) -> Kind {
        match self {
            Quantity::NDotL | Quantity::VDotR | Quantity::NDotH | Quantity::Attenuation => Kind::Scalar,
            Quantity::Reflection
            | Quantity::HalfVector
            | Quantity::LightVector
            | Quantity::ViewVector
            | Quantity::Normal
            | Quantity::FaceNormal
            | Quantity::VertexNormal
            | Quantity::Barycentric
            | Quantity::PhongNormal => Kind::Vector,
            _ => Kind::Colour,
        }
    }

    /// Whether the quantity is one light's (`light = k` picks which).
    pub fn per_light(self) -> bool {
        matches!(
            self,
            Quantity::NDotL
                | Quantity::Reflection
                | Quantity::VDotR
                | Quantity::HalfVector
                | Quantity::NDotH
                | Quantity::LightVector
                | Quantity::Attenuation
        )
    }

    /// Whether `light = k` may restrict it to one light.
    pub fn may_pick_light(self) -> bool {
        self.per_light() || matches!(self, Quantity::Diffuse | Quantity::Specular)
    }

    /// A shading quantity that reports one term of the lighting (`term = ...`).
    pub fn is_shading(self) -> bool {
        matches!(self, Quantity::Gouraud | Quantity::PhongShaded | Quantity::Flat)
    }

    /// The givens it needs; `term` is the lighting term of a shading quantity.
    pub fn needs(self, term: Quantity) -> Vec<Need> {
        use Need::*;
        let at_point = |extra: &[Need]| [&[Normal, Lights][..], extra].concat();
        match self {
            Quantity::Ambient => vec![AmbientIntensity, KA],
            Quantity::Diffuse => at_point(&[KD]),
            Quantity::Specular => at_point(&[Viewer, KS, Shininess]),
            Quantity::Transmitted => vec![Transmission],
            Quantity::Total => at_point(&[Viewer, AmbientIntensity, KA, KD, KS, Shininess]),
            Quantity::NDotL | Quantity::Reflection | Quantity::LightVector | Quantity::Attenuation => {
                at_point(&[])
            }
            Quantity::VDotR | Quantity::HalfVector | Quantity::NDotH => at_point(&[Viewer]),
            Quantity::ViewVector => vec![Viewer],
            Quantity::Normal => vec![Normal],
            Quantity::FaceNormal => vec![Polygon],
            Quantity::VertexNormal => vec![FaceNormals],
            Quantity::Barycentric => vec![Triangle, Point],
            Quantity::PhongNormal => vec![Triangle, Point, VertexNormals],
            Quantity::Gouraud | Quantity::PhongShaded => {
                [vec![Triangle, Point, VertexNormals], lighting_needs(term)].concat()
            }
            Quantity::Flat => [vec![Polygon], lighting_needs(term)].concat(),
        }
    }
}

/// A lighting term's needs, without the surface normal (shading supplies it).
fn lighting_needs(term: Quantity) -> Vec<Need> {
    term.needs(term)
        .into_iter()
        .filter(|n| *n != Need::Normal)
        .collect()
}

/// The lighting terms a shading quantity may report.
pub const SHADING_TERMS: [Quantity; 4] = [
    Quantity::Ambient,
    Quantity::Diffuse,
    Quantity::Specular,
    Quantity::Total,
];

/// A computed or answered value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Scalar(f64),
    Vector(DVec3),
    Colour(Rgb<f64>),
}

impl Value {
    pub fn components(self) -> Vec<f64> {
        match self {
            Value::Scalar(x) => vec![x],
            Value::Vector(v) => v.to_array().to_vec(),
            Value::Colour(c) => c.channels().to_vec(),
        }
    }

    pub fn is_finite(self) -> bool {
        self.components().iter().all(|c| c.is_finite())
    }

    /// Printed with [`report::DIGITS`] decimals: `0.70711`, `(0.00000, 1.00000, 0.00000)`;
    /// a grey colour as one number.
    pub fn text(self) -> String {
        match self {
            Value::Scalar(x) => report::number(x),
            Value::Vector(v) => report::vector(v),
            Value::Colour(c) => report::colour(c),
        }
    }

    /// The exact form, when every component has one: `√2/2`, `(0, √2/2, √2/2)`.
    pub fn closed_form(self) -> Option<String> {
        let parts = match self {
            Value::Colour(c) if c.is_grey() => vec![c.r],
            other => other.components(),
        };
        let forms: Vec<_> = parts
            .iter()
            .map(|&x| closed_form::recognize(x))
            .collect::<Option<_>>()?;
        if forms.iter().all(|f| f.is_integer()) {
            return None;
        }
        let texts: Vec<String> = forms.iter().map(|f| f.to_string()).collect();
        Some(match texts.len() {
            1 => texts[0].clone(),
            _ => format!("({})", texts.join(", ")),
        })
    }

    /// `0.70711 (= √2/2)`.
    pub fn annotated(self) -> String {
        match self.closed_form() {
            Some(form) => format!("{} (= {form})", self.text()),
            None => self.text(),
        }
    }
}

impl Serialize for Value {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Scalar(x) => s.serialize_f64(*x),
            other => other.components().serialize(s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_aliases_parse_to_one_quantity() {
        for q in Quantity::ALL {
            for name in q.names() {
                assert_eq!(Quantity::parse(name), Some(q), "{name}");
            }
        }
        assert_eq!(Quantity::parse("V·R"), Some(Quantity::VDotR));
        assert_eq!(Quantity::parse("glossiness"), None);
    }

    #[test]
    fn values_print_with_their_closed_forms() {
        assert_eq!(Value::Scalar(0.5f64.sqrt()).annotated(), "0.70711 (= √2/2)");
        assert_eq!(Value::Colour(Rgb::grey(0.375)).annotated(), "0.37500 (= 3/8)");
        let v = Value::Vector(DVec3::new(0.0, 0.5f64.sqrt(), 0.5f64.sqrt()));
        assert_eq!(v.closed_form().unwrap(), "(0, √2/2, √2/2)");
        assert_eq!(Value::Vector(DVec3::Y).closed_form(), None);
    }
}
