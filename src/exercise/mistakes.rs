//! The common mistakes, each a way to recompute a question wrongly.
//!
//! In: a [`Question`].
//! Out: for every [`Mistake`] that applies to it, the value the question takes when that
//! mistake is made ([`results`]); `check` compares answers with these.
//!
//! A mistake is either a change of the givens (n = 1, I_a = 0, no attenuation, angles in
//! radians, …), a change of the kernel (an unnormalized vector, no clamp; see
//! `model::StudentRules`), a change of the interpolation rule, or the wrong quantity (N·H for
//! V·R, Gouraud for Phong). Mistakes whose recomputation fails or is not finite are skipped.

use crate::exercise::givens::{Givens, LightPlace, Reading, ViewerGiven};
use crate::exercise::interpolate::VertexNormalRule;
use crate::exercise::model::{Kernel, StudentRules};
use crate::exercise::quantity::{Quantity, Value};
use crate::exercise::question::Question;
use crate::exercise::solve::{Route, evaluate};
use crate::illum::{DistanceFrom, SpecularModel};
use crate::math::Rgb;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mistake {
    UnnormalizedN,
    UnnormalizedL,
    UnnormalizedV,
    BlinnInsteadOfPhong,
    PhongInsteadOfBlinn,
    NoExponent,
    NoClamp,
    LightPositionAsDirection,
    NoAmbient,
    NoAttenuation,
    AttenuationWrongDistance,
    DegreesAsRadians,
    SpecularTimesObjectColour,
    FirstLightOnly,
    FaceNormalsNotNormalized,
    SumNotNormalized,
    AverageNotNormalized,
    NormalNotRenormalized,
    GouraudInsteadOfPhong,
    PhongInsteadOfGouraud,
    UnweightedAverage,
}

/// What a mistake changes.
enum Change {
    Givens(Givens),
    Route(Route),
    Both(Givens, Route),
}

impl Mistake {
    pub const ALL: [Mistake; 21] = [
        Mistake::UnnormalizedN,
        Mistake::UnnormalizedL,
        Mistake::UnnormalizedV,
        Mistake::BlinnInsteadOfPhong,
        Mistake::PhongInsteadOfBlinn,
        Mistake::NoExponent,
        Mistake::NoClamp,
        Mistake::LightPositionAsDirection,
        Mistake::NoAmbient,
        Mistake::NoAttenuation,
        Mistake::AttenuationWrongDistance,
        Mistake::DegreesAsRadians,
        Mistake::SpecularTimesObjectColour,
        Mistake::FirstLightOnly,
        Mistake::FaceNormalsNotNormalized,
        Mistake::SumNotNormalized,
        Mistake::AverageNotNormalized,
        Mistake::NormalNotRenormalized,
        Mistake::GouraudInsteadOfPhong,
        Mistake::PhongInsteadOfGouraud,
        Mistake::UnweightedAverage,
    ];

    /// A few words, for tables: "unnormalized V".
    pub fn short(self) -> &'static str {
        match self {
            Mistake::UnnormalizedN => "unnormalized N",
            Mistake::UnnormalizedL => "unnormalized L",
            Mistake::UnnormalizedV => "unnormalized V",
            Mistake::BlinnInsteadOfPhong => "N·H (Blinn) instead of V·R",
            Mistake::PhongInsteadOfBlinn => "V·R (Phong) instead of N·H",
            Mistake::NoExponent => "cos α instead of cos^n α",
            Mistake::NoClamp => "no max(0, ·) clamp",
            Mistake::LightPositionAsDirection => "light position used as direction",
            Mistake::NoAmbient => "ambient term left out",
            Mistake::NoAttenuation => "attenuation left out",
            Mistake::AttenuationWrongDistance => "attenuation with the wrong distance",
            Mistake::DegreesAsRadians => "degrees taken as radians",
            Mistake::SpecularTimesObjectColour => "specular times the object colour",
            Mistake::FirstLightOnly => "only the first light",
            Mistake::FaceNormalsNotNormalized => "face normals not normalized first",
            Mistake::SumNotNormalized => "sum of normals not normalized",
            Mistake::AverageNotNormalized => "average of normals, not normalized",
            Mistake::NormalNotRenormalized => "interpolated normal not renormalized",
            Mistake::GouraudInsteadOfPhong => "Gouraud instead of Phong shading",
            Mistake::PhongInsteadOfGouraud => "Phong instead of Gouraud shading",
            Mistake::UnweightedAverage => "plain average instead of barycentric weights",
        }
    }

    /// The sentence a diagnosis prints: "matches the specular term with an unnormalized V".
    pub fn describe(self, quantity: Quantity) -> String {
        let q = quantity.describe();
        match self {
            Mistake::UnnormalizedN => format!("matches {q} with an unnormalized N"),
            Mistake::UnnormalizedL => format!("matches {q} with an unnormalized L"),
            Mistake::UnnormalizedV => format!("matches {q} with an unnormalized V"),
            Mistake::BlinnInsteadOfPhong if quantity == Quantity::VDotR => {
                "matches N·H (Blinn) instead of V·R".into()
            }
            Mistake::BlinnInsteadOfPhong => format!("matches {q} with N·H (Blinn) instead of V·R"),
            Mistake::PhongInsteadOfBlinn if quantity == Quantity::NDotH => {
                "matches V·R (Phong) instead of N·H (Blinn)".into()
            }
            Mistake::PhongInsteadOfBlinn => format!("matches {q} with V·R (Phong) instead of N·H (Blinn)"),
            Mistake::NoExponent => format!("matches cos α instead of cos^n α ({q} without the exponent n)"),
            Mistake::NoClamp => format!("matches {q} without the max(0, ·) clamp"),
            Mistake::LightPositionAsDirection => {
                format!("matches {q} with the light's position used as its direction")
            }
            Mistake::NoAmbient => format!("matches {q} with the ambient term left out"),
            Mistake::NoAttenuation => format!("matches {q} with the attenuation left out"),
            Mistake::AttenuationWrongDistance => {
                format!("matches {q} with the attenuation's s measured from the wrong end (eye ↔ light)")
            }
            Mistake::DegreesAsRadians => format!("matches {q} with degrees taken as radians"),
            Mistake::SpecularTimesObjectColour => format!(
                "matches {q} with the specular multiplied by the object's colour k_d \
                 (specular does not depend on the object's colour)"
            ),
            Mistake::FirstLightOnly => format!("matches {q} with only the first light counted"),
            Mistake::FaceNormalsNotNormalized => {
                format!("matches {q} with the face normals summed before being normalized")
            }
            Mistake::SumNotNormalized => format!("matches {q} with Σ N_i not divided by |Σ N_i|"),
            Mistake::AverageNotNormalized => format!("matches {q} as the plain average Σ N_i / n, not normalized"),
            Mistake::NormalNotRenormalized => format!("matches {q} with the interpolated normal not renormalized"),
            Mistake::GouraudInsteadOfPhong => {
                "matches Gouraud shading (colours interpolated) instead of Phong shading (normals interpolated)"
                    .into()
            }
            Mistake::PhongInsteadOfGouraud => {
                "matches Phong shading (normals interpolated) instead of Gouraud shading (colours interpolated)"
                    .into()
            }
            Mistake::UnweightedAverage => format!(
                "matches {q} with the vertex values averaged equally instead of weighted by barycentric coordinates"
            ),
        }
    }

    /// The change the mistake makes to `question`, or `None` when it cannot apply.
    fn change(self, question: &Question) -> Option<Change> {
        let g = &question.givens;
        let reference = Route::reference(question);
        let student = |rules: StudentRules| {
            Change::Route(Route {
                kernel: Kernel::Student(rules),
                ..reference
            })
        };
        let faithful = StudentRules::FAITHFUL;
        let interpolated = matches!(
            question.quantity,
            Quantity::Gouraud | Quantity::PhongNormal | Quantity::PhongShaded
        );
        match self {
            Mistake::UnnormalizedN => Some(student(StudentRules {
                normalize_n: false,
                ..faithful
            })),
            Mistake::UnnormalizedL => Some(student(StudentRules {
                normalize_l: false,
                ..faithful
            })),
            Mistake::UnnormalizedV => Some(student(StudentRules {
                normalize_v: false,
                ..faithful
            })),
            Mistake::NoClamp => Some(student(StudentRules {
                clamp: false,
                ..faithful
            })),
            Mistake::LightPositionAsDirection => g
                .lights
                .iter()
                .any(|l| matches!(l.place, LightPlace::Position(_)))
                .then(|| {
                    student(StudentRules {
                        light_position_as_direction: true,
                        ..faithful
                    })
                }),
            Mistake::BlinnInsteadOfPhong => swap_model(question, SpecularModel::Phong, SpecularModel::Blinn),
            Mistake::PhongInsteadOfBlinn => swap_model(question, SpecularModel::Blinn, SpecularModel::Phong),
            Mistake::NoExponent => g.n.filter(|n| *n != 1.0).map(|_| with(g, |g| g.n = Some(1.0))),
            Mistake::NoAmbient => g
                .ambient_intensity
                .filter(|_| question.quantity != Quantity::Ambient)
                .map(|_| with(g, |g| g.ambient_intensity = Some(Rgb::zero()))),
            Mistake::NoAttenuation => g
                .lights
                .iter()
                .any(|l| l.attenuation.is_some())
                .then(|| with(g, |g| g.lights.iter_mut().for_each(|l| l.attenuation = None))),
            Mistake::AttenuationWrongDistance => wrong_distance(g).map(Change::Givens),
            Mistake::DegreesAsRadians => question
                .givens_read(Reading::DegreesAsRadians)
                .filter(|other| other != g)
                .map(Change::Givens),
            Mistake::SpecularTimesObjectColour => match (g.k_s, g.k_d) {
                (Some(ks), Some(kd)) => Some(with(g, |g| g.k_s = Some(ks.times(kd)))),
                _ => None,
            },
            Mistake::FirstLightOnly => {
                (g.lights.len() > 1 && question.light.is_none()).then(|| with(g, |g| g.lights.truncate(1)))
            }
            Mistake::FaceNormalsNotNormalized => {
                Some(vertex_rule(reference, VertexNormalRule::FaceNormalsAsWritten))
            }
            Mistake::SumNotNormalized => Some(vertex_rule(reference, VertexNormalRule::SumNotNormalized)),
            Mistake::AverageNotNormalized => {
                Some(vertex_rule(reference, VertexNormalRule::AverageNotNormalized))
            }
            Mistake::NormalNotRenormalized => {
                matches!(question.quantity, Quantity::PhongNormal | Quantity::PhongShaded).then_some(
                    Change::Route(Route {
                        renormalize: false,
                        kernel: Kernel::Student(StudentRules {
                            normalize_n: false,
                            ..faithful
                        }),
                        ..reference
                    }),
                )
            }
            Mistake::GouraudInsteadOfPhong => {
                swap_quantity(reference, Quantity::PhongShaded, Quantity::Gouraud)
            }
            Mistake::PhongInsteadOfGouraud => {
                swap_quantity(reference, Quantity::Gouraud, Quantity::PhongShaded)
            }
            Mistake::UnweightedAverage => interpolated.then_some(Change::Route(Route {
                barycentric_weights: false,
                ..reference
            })),
        }
    }

    /// The question's value when the mistake is made.
    pub fn result(self, question: &Question) -> Option<Value> {
        let reference = Route::reference(question);
        let (givens, route) = match self.change(question)? {
            Change::Givens(g) => (g, reference),
            Change::Route(r) => (question.givens.clone(), r),
            Change::Both(g, r) => (g, r),
        };
        evaluate(question, &givens, &route).ok().filter(|v| v.is_finite())
    }
}

/// The givens with one edit.
fn with(givens: &Givens, edit: impl FnOnce(&mut Givens)) -> Change {
    let mut g = givens.clone();
    edit(&mut g);
    Change::Givens(g)
}

fn vertex_rule(reference: Route, rule: VertexNormalRule) -> Change {
    Change::Route(Route {
        vertex_rule: rule,
        ..reference
    })
}

fn swap_quantity(reference: Route, from: Quantity, to: Quantity) -> Option<Change> {
    (reference.quantity == from).then_some(Change::Route(Route {
        quantity: to,
        ..reference
    }))
}

/// The other specular model; for `V·R` / `R` (or `N·H` / `H`) the other model's quantity.
fn swap_model(question: &Question, from: SpecularModel, to: SpecularModel) -> Option<Change> {
    let reference = Route::reference(question);
    let quantity = match (question.quantity, to) {
        (Quantity::VDotR, SpecularModel::Blinn) => Quantity::NDotH,
        (Quantity::Reflection, SpecularModel::Blinn) => Quantity::HalfVector,
        (Quantity::NDotH, SpecularModel::Phong) => Quantity::VDotR,
        (Quantity::HalfVector, SpecularModel::Phong) => Quantity::Reflection,
        (q, _) => q,
    };
    if question.givens.specular_model != from && quantity == question.quantity {
        return None;
    }
    let mut g = question.givens.clone();
    g.specular_model = to;
    Some(Change::Both(
        g,
        Route {
            quantity,
            ..reference
        },
    ))
}

/// `s` from the eye instead of the light, or the reverse, where the other distance exists.
fn wrong_distance(givens: &Givens) -> Option<Givens> {
    let camera = matches!(givens.viewer, Some(ViewerGiven::Camera(_)));
    let mut g = givens.clone();
    let mut changed = false;
    for light in &mut g.lights {
        let point = matches!(light.place, LightPlace::Position(_));
        if let Some((k, from)) = light.attenuation {
            let other = match from {
                DistanceFrom::Light if camera => Some(DistanceFrom::Eye),
                DistanceFrom::Eye if point => Some(DistanceFrom::Light),
                _ => None,
            };
            if let Some(other) = other {
                light.attenuation = Some((k, other));
                changed = true;
            }
        }
    }
    changed.then_some(g)
}

/// Every applicable mistake with the question's value under it.
pub fn results(question: &Question) -> Vec<(Mistake, Value)> {
    Mistake::ALL
        .into_iter()
        .filter_map(|m| m.result(question).map(|v| (m, v)))
        .collect()
}
