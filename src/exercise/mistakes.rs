//! The common mistakes, each a way to recompute a question wrongly; and pairs of them.
//!
//! In: a [`Question`].
//! Out: for every [`Mistake`] that applies to it, and every pair of them, the value the
//! question takes when the mistake(s) are made ([`results`]); `check` compares answers with
//! these.
//!
//! A mistake is a change of the givens (n = 1, I_a = 0, no attenuation, angles in radians,
//! normals by M instead of its inverse transpose, …), of the conventions (an unnormalized
//! vector, no `max(0, ·)`, a colour clamped or not, the light's travel direction, the
//! specular gate, two-sided lighting, the other face normal: every convention is also a
//! mistake), of the interpolation rule, or of the quantity (N·H for V·R, Gouraud for Phong).
//! Mistakes are applied to one [`Trial`] in turn, so any two combine. Recomputations that
//! fail or are not finite are skipped.

use crate::exact::Triple;
use crate::exercise::givens::{Falloff, LightPlace, Reading, ViewerGiven};
use crate::exercise::interpolate::VertexNormalRule;
use crate::exercise::quantity::{Kind, Quantity, Value};
use crate::exercise::question::Question;
use crate::exercise::solve::{Route, evaluate};
use crate::illum::{DistanceFrom, FaceNormal, LightDirection, SpecularModel};
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mistake {
    UnnormalizedN,
    UnnormalizedL,
    UnnormalizedV,
    NormalizedN,
    NormalizedL,
    NormalizedV,
    BlinnInsteadOfPhong,
    PhongInsteadOfBlinn,
    NoExponent,
    NoClamp,
    ClampedColour,
    UnclampedColour,
    LightDirectionReversed,
    SpecularNotGated,
    SpecularGated,
    TwoSidedLighting,
    OneSidedLighting,
    OtherFaceNormal,
    NormalsByModelMatrix,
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

/// A recomputation in progress: the givens (values only) and the route, as mistakes change
/// them one after the other.
pub struct Trial {
    pub givens: crate::exercise::givens::Givens,
    pub route: Route,
}

impl Mistake {
    pub const ALL: [Mistake; 33] = [
        Mistake::UnnormalizedN,
        Mistake::UnnormalizedL,
        Mistake::UnnormalizedV,
        Mistake::NormalizedN,
        Mistake::NormalizedL,
        Mistake::NormalizedV,
        Mistake::BlinnInsteadOfPhong,
        Mistake::PhongInsteadOfBlinn,
        Mistake::NoExponent,
        Mistake::NoClamp,
        Mistake::ClampedColour,
        Mistake::UnclampedColour,
        Mistake::LightDirectionReversed,
        Mistake::SpecularNotGated,
        Mistake::SpecularGated,
        Mistake::TwoSidedLighting,
        Mistake::OneSidedLighting,
        Mistake::OtherFaceNormal,
        Mistake::NormalsByModelMatrix,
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
            Mistake::NormalizedN => "N normalized",
            Mistake::NormalizedL => "L normalized",
            Mistake::NormalizedV => "V normalized",
            Mistake::BlinnInsteadOfPhong => "N·H (Blinn) instead of V·R",
            Mistake::PhongInsteadOfBlinn => "V·R (Phong) instead of N·H",
            Mistake::NoExponent => "cos α instead of cos^n α",
            Mistake::NoClamp => "no max(0, ·) clamp",
            Mistake::ClampedColour => "colour clamped to [0, 1]",
            Mistake::UnclampedColour => "colour not clamped to [0, 1]",
            Mistake::LightDirectionReversed => "light direction reversed",
            Mistake::SpecularNotGated => "specular not zeroed for N·L ≤ 0",
            Mistake::SpecularGated => "specular zeroed for N·L ≤ 0",
            Mistake::TwoSidedLighting => "N flipped towards the viewer",
            Mistake::OneSidedLighting => "N not flipped towards the viewer",
            Mistake::OtherFaceNormal => "the other face normal",
            Mistake::NormalsByModelMatrix => "normals transformed by M",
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
            Mistake::NormalizedN | Mistake::NormalizedL | Mistake::NormalizedV => {
                let v = &self.short()[..1];
                format!("matches {q} with {v} normalized (the exercise uses it as given)")
            }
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
            Mistake::ClampedColour => {
                format!("matches {q} clamped to [0, 1] (the exercise does not clamp colours)")
            }
            Mistake::UnclampedColour => {
                format!("matches {q} without clamping the colour to [0, 1] (the exercise clamps, as OpenGL does)")
            }
            Mistake::LightDirectionReversed => format!(
                "matches {q} with the light's direction read the other way (towards the light ↔ the direction it travels)"
            ),
            Mistake::SpecularNotGated => {
                format!("matches {q} without zeroing the specular term where N·L ≤ 0")
            }
            Mistake::SpecularGated => format!(
                "matches {q} with the specular term zeroed where N·L ≤ 0 (the exercise does not gate it)"
            ),
            Mistake::TwoSidedLighting => {
                format!("matches {q} with N flipped towards the viewer (two-sided lighting)")
            }
            Mistake::OneSidedLighting => format!(
                "matches {q} without flipping N towards the viewer (the exercise uses two-sided lighting)"
            ),
            Mistake::OtherFaceNormal => {
                format!("matches {q} with the other face normal (geometric ↔ the average of the vertex normals)")
            }
            Mistake::NormalsByModelMatrix => format!(
                "matches {q} with the normals transformed by the model matrix M instead of its inverse transpose"
            ),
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

    /// Whether the mistake re-reads the givens (it then goes first in a pair).
    fn rereads(self) -> bool {
        matches!(self, Mistake::DegreesAsRadians | Mistake::NormalsByModelMatrix)
    }

    /// Makes the mistake in `trial`; `false` when it cannot apply to `question`.
    pub fn apply(self, question: &Question, trial: &mut Trial) -> bool {
        let g = &mut trial.givens;
        let route = &mut trial.route;
        let c = &mut route.rules.conventions;
        let colour = question.quantity.kind() == Kind::Colour;
        let interpolated = matches!(
            question.quantity,
            Quantity::Gouraud | Quantity::PhongNormal | Quantity::PhongShaded
        );
        let flip = |flag: &mut bool, from: bool| {
            let applies = *flag == from;
            *flag = !from;
            applies
        };
        match self {
            Mistake::UnnormalizedN => flip(&mut c.normalize.n, true),
            Mistake::UnnormalizedL => flip(&mut c.normalize.l, true),
            Mistake::UnnormalizedV => flip(&mut c.normalize.v, true),
            Mistake::NormalizedN => flip(&mut c.normalize.n, false),
            Mistake::NormalizedL => flip(&mut c.normalize.l, false),
            Mistake::NormalizedV => flip(&mut c.normalize.v, false),
            Mistake::NoClamp => flip(&mut c.diffuse_clamp, true),
            Mistake::ClampedColour => colour && flip(&mut c.clamp, false),
            Mistake::UnclampedColour => colour && flip(&mut c.clamp, true),
            Mistake::SpecularNotGated => flip(&mut c.specular_gate, true),
            Mistake::SpecularGated => flip(&mut c.specular_gate, false),
            Mistake::TwoSidedLighting => flip(&mut c.two_sided, false),
            Mistake::OneSidedLighting => flip(&mut c.two_sided, true),
            Mistake::LightDirectionReversed => {
                c.light_direction = match c.light_direction {
                    LightDirection::ToLight => LightDirection::FromLight,
                    LightDirection::FromLight => LightDirection::ToLight,
                };
                g.lights
                    .iter()
                    .any(|l| matches!(l.place, LightPlace::Direction(_)))
            }
            Mistake::OtherFaceNormal => {
                let vertex_normals = !g.vertices.is_empty()
                    && g.vertices
                        .iter()
                        .all(|v| v.normal.is_some() || !v.face_normals.is_empty());
                c.face_normal = match c.face_normal {
                    FaceNormal::Geometric => FaceNormal::VertexAverage,
                    FaceNormal::VertexAverage => FaceNormal::Geometric,
                };
                vertex_normals && g.polygon.is_some()
            }
            Mistake::LightPositionAsDirection => {
                route.rules.light_position_as_direction = true;
                g.lights
                    .iter()
                    .any(|l| matches!(l.place, LightPlace::Position(_)))
            }
            Mistake::BlinnInsteadOfPhong => {
                swap_model(question, trial, SpecularModel::Phong, SpecularModel::Blinn)
            }
            Mistake::PhongInsteadOfBlinn => {
                swap_model(question, trial, SpecularModel::Blinn, SpecularModel::Phong)
            }
            Mistake::NoExponent => match &g.n {
                Some(n) if n.value != 1.0 => {
                    g.n = Some(crate::exact::Num::inexact(1.0));
                    true
                }
                _ => false,
            },
            Mistake::NoAmbient => {
                let applies = question.quantity != Quantity::Ambient
                    && (g.ambient_intensity.is_some() || g.lights.iter().any(|l| !l.intensity.single));
                g.ambient_intensity = g.ambient_intensity.as_ref().map(|_| Triple::zero());
                g.lights
                    .iter_mut()
                    .for_each(|l| l.intensity.ambient = Triple::zero());
                applies
            }
            Mistake::NoAttenuation => {
                let applies = g.lights.iter().any(|l| l.attenuation.is_some());
                g.lights.iter_mut().for_each(|l| l.attenuation = None);
                applies
            }
            Mistake::AttenuationWrongDistance => wrong_distance(trial),
            Mistake::DegreesAsRadians | Mistake::NormalsByModelMatrix => {
                let reading = if self == Mistake::DegreesAsRadians {
                    Reading::DegreesAsRadians
                } else {
                    Reading::NormalsByModel
                };
                let applies = self != Mistake::NormalsByModelMatrix || question.givens.model.is_some();
                match question.givens_read(reading) {
                    Some(other) if applies && other != *g => {
                        *g = other;
                        true
                    }
                    _ => false,
                }
            }
            Mistake::SpecularTimesObjectColour => match (&g.k_s, &g.k_d) {
                (Some(ks), Some(kd)) => {
                    g.k_s = Some(ks.times(kd));
                    true
                }
                _ => false,
            },
            Mistake::FirstLightOnly => {
                let applies = g.lights.len() > 1 && question.light.is_none();
                g.lights.truncate(1);
                applies
            }
            Mistake::FaceNormalsNotNormalized => rule(route, VertexNormalRule::FaceNormalsAsWritten),
            Mistake::SumNotNormalized => rule(route, VertexNormalRule::SumNotNormalized),
            Mistake::AverageNotNormalized => rule(route, VertexNormalRule::AverageNotNormalized),
            Mistake::NormalNotRenormalized => {
                route.renormalize = false;
                route.rules.conventions.normalize.n = false;
                matches!(question.quantity, Quantity::PhongNormal | Quantity::PhongShaded)
            }
            Mistake::GouraudInsteadOfPhong => swap_quantity(route, Quantity::PhongShaded, Quantity::Gouraud),
            Mistake::PhongInsteadOfGouraud => swap_quantity(route, Quantity::Gouraud, Quantity::PhongShaded),
            Mistake::UnweightedAverage => {
                route.barycentric_weights = false;
                interpolated
            }
        }
    }
}

fn rule(route: &mut Route, rule: VertexNormalRule) -> bool {
    route.vertex_rule = rule;
    true
}

fn swap_quantity(route: &mut Route, from: Quantity, to: Quantity) -> bool {
    let applies = route.quantity == from;
    if applies {
        route.quantity = to;
    }
    applies
}

/// The other specular model; for `V·R` / `R` (or `N·H` / `H`) the other model's quantity.
fn swap_model(question: &Question, trial: &mut Trial, from: SpecularModel, to: SpecularModel) -> bool {
    let quantity = match (trial.route.quantity, to) {
        (Quantity::VDotR, SpecularModel::Blinn) => Quantity::NDotH,
        (Quantity::Reflection, SpecularModel::Blinn) => Quantity::HalfVector,
        (Quantity::NDotH, SpecularModel::Phong) => Quantity::VDotR,
        (Quantity::HalfVector, SpecularModel::Phong) => Quantity::Reflection,
        (q, _) => q,
    };
    if question.givens.specular_model != from && quantity == trial.route.quantity {
        return false;
    }
    trial.givens.specular_model = to;
    trial.route.quantity = quantity;
    true
}

/// `s` from the eye instead of the light, or the reverse, where the other distance exists.
fn wrong_distance(trial: &mut Trial) -> bool {
    let g = &mut trial.givens;
    let camera = matches!(g.viewer, Some(ViewerGiven::Camera(_)));
    let mut changed = false;
    for light in &mut g.lights {
        let point = matches!(light.place, LightPlace::Position(_));
        if let Some(Falloff::Lecture { from, .. }) = &mut light.attenuation {
            let other = match from {
                DistanceFrom::Light if camera => Some(DistanceFrom::Eye),
                DistanceFrom::Eye if point => Some(DistanceFrom::Light),
                _ => None,
            };
            if let Some(other) = other {
                *from = other;
                changed = true;
            }
        }
    }
    changed
}

/// One or two mistakes made together.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Mistakes {
    pub first: Mistake,
    pub second: Option<Mistake>,
}

impl Mistakes {
    pub fn one(m: Mistake) -> Mistakes {
        Mistakes {
            first: m,
            second: None,
        }
    }

    /// "unnormalized N + unnormalized L", for tables.
    pub fn short(self) -> String {
        match self.second {
            None => self.first.short().to_string(),
            Some(second) => format!("{} + {}", self.first.short(), second.short()),
        }
    }

    /// The diagnosis's sentence; two unnormalized vectors read "with N and L both unnormalized".
    pub fn describe(self, quantity: Quantity) -> String {
        let Some(second) = self.second else {
            return self.first.describe(quantity);
        };
        let vector = |m: Mistake| match m {
            Mistake::UnnormalizedN => Some("N"),
            Mistake::UnnormalizedL => Some("L"),
            Mistake::UnnormalizedV => Some("V"),
            _ => None,
        };
        let q = quantity.describe();
        match (vector(self.first), vector(second)) {
            (Some(a), Some(b)) => format!("matches {q} with {a} and {b} both unnormalized"),
            _ => format!(
                "matches {q} with two mistakes: {} and {}",
                self.first.short(),
                second.short()
            ),
        }
    }
}

/// The question's value with `mistakes` made, from `start` (the question's givens, values
/// only); `None` when one does not apply or the recomputation fails.
fn result_of(
    question: &Question,
    start: &crate::exercise::givens::Givens,
    mistakes: &[Mistake],
) -> Option<Value> {
    let mut trial = Trial {
        givens: start.clone(),
        route: Route::reference(question),
    };
    for m in mistakes {
        if !m.apply(question, &mut trial) {
            return None;
        }
    }
    evaluate(question, &trial.givens, &trial.route)
        .ok()
        .map(|c| c.value())
        .filter(|v| v.is_finite())
}

/// A mistake (or a pair) and the value the question takes with it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub mistakes: Mistakes,
    pub value: Value,
}

/// Every applicable mistake and every applicable pair, with the question's value under
/// them. A pair is kept only when its value differs (beyond the tolerance) from each of its
/// two single mistakes' values: both mistakes matter.
pub fn results(question: &Question) -> Vec<Outcome> {
    let Some(start) = question.givens_read(Reading::AsWritten) else {
        return Vec::new();
    };
    let singles: Vec<(Mistake, Value)> = Mistake::ALL
        .into_iter()
        .filter_map(|m| result_of(question, &start, &[m]).map(|v| (m, v)))
        .collect();
    let mut out: Vec<Outcome> = singles
        .iter()
        .map(|&(m, value)| Outcome {
            mistakes: Mistakes::one(m),
            value,
        })
        .collect();
    let tol = question.tolerance;
    // a mistake that changes nothing cannot make a pair whose two mistakes both matter
    let correct = result_of(question, &start, &[]);
    let effective: Vec<(Mistake, Value)> = singles
        .iter()
        .copied()
        .filter(|(_, v)| correct.is_none_or(|c| !tol.accepts(*v, c)))
        .collect();
    for (i, &(a, value_a)) in effective.iter().enumerate() {
        for &(b, value_b) in &effective[i + 1..] {
            let order = if b.rereads() { [b, a] } else { [a, b] };
            if a.rereads() && b.rereads() {
                continue;
            }
            let Some(value) = result_of(question, &start, &order) else {
                continue;
            };
            if tol.accepts(value, value_a) || tol.accepts(value, value_b) {
                continue;
            }
            out.push(Outcome {
                mistakes: Mistakes {
                    first: a,
                    second: Some(b),
                },
                value,
            });
        }
    }
    out
}
