//! What a question asks for, and the values answers are compared with.
//!
//! In: the `quantity` (and `term`) names written in an exercise file.
//! Out: [`Quantity`] with its [`Kind`] (a scalar, a vector, a colour or a yes/no), the
//! givens it needs ([`Quantity::needs`]), and [`Value`], the computed or answered value.
//!
//! Invariant: every name in [`Quantity::ALL`] has one canonical spelling (printed in
//! solutions) and a few accepted aliases (the lecture's symbols: `N·L`, `V·R`, `R`, `H`).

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
    /// The polygon's centre: the average of its vertices.
    Centre,
    /// Whether the surface faces away from the viewer (`N·V < 0`).
    BackFacing,
    /// One light's spot factor (1 without a spot).
    SpotFactor,
    /// One light's distance from the point.
    LightDistance,
    /// `N·V`.
    NDotV,
    /// The surface point P (after the model matrix).
    Position,
}

/// The shape of a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Scalar,
    Vector,
    Colour,
    /// `true` / `false` (answers may also say `yes` / `no`).
    Boolean,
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
    /// A normal or a polygon (what faces the viewer).
    NormalOrPolygon,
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
            Need::NormalOrPolygon => "givens.normal (or givens.vertices)",
        }
    }
}

impl Quantity {
    pub const ALL: [Quantity; 27] = [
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
        Quantity::Centre,
        Quantity::BackFacing,
        Quantity::SpotFactor,
        Quantity::LightDistance,
        Quantity::NDotV,
        Quantity::Position,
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
            Quantity::Centre => &["centre", "center"],
            Quantity::BackFacing => &["back_facing"],
            Quantity::SpotFactor => &["spot_factor", "spot"],
            Quantity::LightDistance => &["light_distance", "distance"],
            Quantity::NDotV => &["n_dot_v", "N·V", "N.V"],
            Quantity::Position => &["position", "P"],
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
            Quantity::Centre => "the polygon's centre",
            Quantity::BackFacing => "back-facing",
            Quantity::SpotFactor => "the spot factor",
            Quantity::LightDistance => "the light's distance",
            Quantity::NDotV => "N·V",
            Quantity::Position => "P",
        }
    }

    pub fn kind(self) -> Kind {
        match self {
            Quantity::NDotL
            | Quantity::VDotR
            | Quantity::NDotH
            | Quantity::Attenuation
            | Quantity::SpotFactor
            | Quantity::LightDistance
            | Quantity::NDotV => Kind::Scalar,
            Quantity::BackFacing => Kind::Boolean,
            Quantity::Reflection
            | Quantity::HalfVector
            | Quantity::LightVector
            | Quantity::ViewVector
            | Quantity::Normal
            | Quantity::FaceNormal
            | Quantity::VertexNormal
            | Quantity::Barycentric
            | Quantity::PhongNormal
            | Quantity::Centre
            | Quantity::Position => Kind::Vector,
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
                | Quantity::SpotFactor
                | Quantity::LightDistance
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
            Quantity::NDotL
            | Quantity::Reflection
            | Quantity::LightVector
            | Quantity::Attenuation
            | Quantity::SpotFactor
            | Quantity::LightDistance => at_point(&[]),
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
            Quantity::Centre => vec![Polygon],
            Quantity::BackFacing => vec![NormalOrPolygon, Viewer],
            Quantity::NDotV => vec![Normal, Viewer],
            Quantity::Position => vec![],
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
    Boolean(bool),
}

impl Value {
    /// The components (a yes/no as 1 or 0).
    pub fn components(self) -> Vec<f64> {
        match self {
            Value::Scalar(x) => vec![x],
            Value::Vector(v) => v.to_array().to_vec(),
            Value::Colour(c) => c.channels().to_vec(),
            Value::Boolean(b) => vec![if b { 1.0 } else { 0.0 }],
        }
    }

    pub fn is_finite(self) -> bool {
        self.components().iter().all(|c| c.is_finite())
    }

    /// Printed with [`report::DIGITS`] decimals: `0.70711`, `(0.00000, 1.00000, 0.00000)`;
    /// a grey colour as one number; `true` / `false`.
    pub fn text(self) -> String {
        match self {
            Value::Scalar(x) => report::number(x),
            Value::Vector(v) => report::vector(v),
            Value::Colour(c) => report::colour(c),
            Value::Boolean(b) => b.to_string(),
        }
    }
}

impl Serialize for Value {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Scalar(x) => s.serialize_f64(*x),
            Value::Boolean(b) => s.serialize_bool(*b),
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
}
