//! Computing a question's value, step by step.
//!
//! In: a [`Question`], givens (its own, or changed by a mistake) and a [`Route`] (the
//! question's conventions, or a mistaken way of computing).
//! Out: the value as a [`Computed`] (with its exact form), and, when asked for, the worked
//! [`Step`]s: the model matrix, normalized vectors, dot products, `R` or `H`, `f_att`, the
//! spot factor, each term, the total; for the shading questions (`shading_steps.rs`) the
//! vertex normals, the per-vertex lighting, the barycentric and the edge-then-scanline routes.
//!
//! Invariant: solutions and diagnoses run the same computation ([`evaluate`] is [`compute`]
//! without the steps), so a diagnosis differs from the solution only by its mistake. The
//! colour clamp and the face-normal rule are applied here, each at one place
//! ([`Calc::reported`], [`Calc::face_normal_of`]).

use crate::error::Error;
use crate::exact::{Num, Triple};
use crate::exercise::forms::{Computed, given, given_vector};
use crate::exercise::givens::Givens;
use crate::exercise::interpolate::{Polygon, VertexNormalRule, average_normal, vertex_normal};
use crate::exercise::model::{self, LightTerms, Rules, Surface, Terms, half_vector, reflect};
use crate::exercise::quantity::{Need, Quantity};
use crate::exercise::question::Question;
use crate::illum::FaceNormal;
use serde::Serialize;

/// How a value is computed: the question's own way, or one of the mistakes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Route {
    pub rules: Rules,
    /// The quantity computed (a mistake may compute another: N·H for V·R).
    pub quantity: Quantity,
    pub vertex_rule: VertexNormalRule,
    /// Phong shading renormalizes the interpolated normal.
    pub renormalize: bool,
    /// Interpolation weights are the barycentric coordinates (else 1/3 each).
    pub barycentric_weights: bool,
}

impl Route {
    pub fn reference(question: &Question) -> Route {
        Route {
            rules: Rules::following(question.conventions),
            quantity: question.quantity,
            vertex_rule: VertexNormalRule::Lecture,
            renormalize: true,
            barycentric_weights: true,
        }
    }
}

/// One line of a worked solution: `label = value`, indented by `depth`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    pub depth: usize,
    pub label: String,
    pub value: String,
}

/// The steps being written (or not, when only the value is wanted).
pub struct Work {
    pub(crate) record: bool,
    pub steps: Vec<Step>,
}

impl Work {
    pub fn recording() -> Self {
        Work {
            record: true,
            steps: Vec::new(),
        }
    }

    pub(crate) fn silent() -> Self {
        Work {
            record: false,
            steps: Vec::new(),
        }
    }

    pub(crate) fn add(&mut self, depth: usize, label: impl Into<String>, value: impl FnOnce() -> String) {
        if self.record {
            self.steps.push(Step {
                depth,
                label: label.into(),
                value: value(),
            });
        }
    }
}

/// The question's value computed along `route`, without steps.
pub fn evaluate(question: &Question, givens: &Givens, route: &Route) -> Result<Computed, Error> {
    compute(question, givens, route, &mut Work::silent())
}

/// The question's value computed along `route`, writing the steps into `work`.
pub fn compute(
    question: &Question,
    givens: &Givens,
    route: &Route,
    work: &mut Work,
) -> Result<Computed, Error> {
    let calc = Calc {
        question,
        givens,
        route,
    };
    calc.model_steps(work);
    let value = calc.value(work)?;
    Ok(match (value, question.channel) {
        (Computed::Colour(c), Some(ch)) => Computed::Scalar(c.components()[ch].clone()),
        (v, _) => v,
    })
}

pub(crate) fn annotated(v: Computed) -> String {
    v.annotated()
}

pub(crate) fn no_direction(what: &str) -> Error {
    Error::input(what, "has no direction (a zero vector)")
}

pub(crate) struct Calc<'a> {
    pub(crate) question: &'a Question,
    pub(crate) givens: &'a Givens,
    pub(crate) route: &'a Route,
}

fn matrix_text<const N: usize>(rows: &[[Num; N]]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| format!("[{}]", r.iter().map(given).collect::<Vec<_>>().join(", ")))
        .collect();
    format!("[{}]", rows.join(", "))
}

impl Calc<'_> {
    pub(crate) fn needs(&self, need: Need) -> bool {
        self.route.quantity.needs(self.question.term).contains(&need)
            || (self.route.quantity.is_shading()
                && self.question.term.needs(self.question.term).contains(&need))
    }

    pub(crate) fn rules(&self) -> &Rules {
        &self.route.rules
    }

    fn value(&self, work: &mut Work) -> Result<Computed, Error> {
        match self.route.quantity {
            Quantity::FaceNormal => self.face_normal(work).map(Computed::Vector),
            Quantity::VertexNormal => self.vertex_normal_question(work),
            Quantity::Barycentric => Ok(Computed::Vector(Triple::from_array(self.weights(work)))),
            Quantity::PhongNormal => self.phong_normal(work).map(Computed::Vector),
            Quantity::Gouraud => self.gouraud(work).map(Computed::Colour),
            Quantity::PhongShaded => self.phong_shaded(work).map(Computed::Colour),
            Quantity::Flat => self.flat(work).map(Computed::Colour),
            Quantity::Centre => self.centre(work).map(Computed::Vector),
            Quantity::BackFacing => self.back_facing(work),
            Quantity::Position => Ok(Computed::Vector(self.givens.position.clone())),
            quantity => {
                let normal = self
                    .givens
                    .normal
                    .clone()
                    .unwrap_or_else(|| Triple::new(Num::zero(), Num::zero(), Num::one()));
                let surface = Surface::of(self.givens, self.givens.position.clone(), normal);
                let terms = self.lit(work, 0, &surface)?;
                self.pick(work, &terms, quantity)
            }
        }
    }

    /// The model matrix's step: `P = M (p, 1)`, `N = (M⁻¹)ᵀ n`.
    fn model_steps(&self, work: &mut Work) {
        let Some(model) = &self.givens.model else { return };
        work.add(0, "model matrix M (rows)", || matrix_text(&model.matrix.rows));
        work.add(0, "normal matrix (M⁻¹)ᵀ of its upper 3×3 (rows)", || {
            matrix_text(&model.matrix.normal_rows)
        });
        if self.givens.polygon.is_none() {
            work.add(
                0,
                format!("P = M (p, 1), p = {}", given_vector(&model.position)),
                || annotated(Computed::Vector(self.givens.position.clone())),
            );
        } else {
            work.add(0, "vertices by M, their normals by (M⁻¹)ᵀ", String::new);
        }
        if let (Some(n), Some(world)) = (&model.normal, &self.givens.normal) {
            work.add(0, format!("N = (M⁻¹)ᵀ n, n = {}", given_vector(n)), || {
                annotated(Computed::Vector(world.clone()))
            });
        }
    }

    pub(crate) fn polygon(&self) -> Result<&Polygon, Error> {
        self.givens
            .polygon
            .as_ref()
            .ok_or_else(|| Error::input("givens.vertices", "not given"))
    }

    pub(crate) fn triangle(&self) -> Result<[Triple; 3], Error> {
        self.polygon()?
            .triangle()
            .ok_or_else(|| Error::input("givens.vertices", "a triangle (3 vertices) is needed"))
    }

    /// The lighting at one point, with its steps at `depth`.
    pub(crate) fn lit(&self, work: &mut Work, depth: usize, surface: &Surface) -> Result<Terms, Error> {
        let terms = model::terms(self.givens, surface, self.rules())?;
        self.lighting_steps(work, depth, surface, &terms);
        Ok(terms)
    }

    /// One light's value of a per-light quantity.
    fn light_terms<'t>(&self, terms: &'t Terms) -> Result<&'t LightTerms, Error> {
        let i = self.question.light.unwrap_or(0);
        terms
            .lights
            .get(i)
            .ok_or_else(|| Error::input("light", "no such light"))
    }

    /// A colour as the question reports it: clamped to [0, 1] per channel under `clamp`
    /// (the one place the convention acts).
    pub(crate) fn reported(&self, work: &mut Work, colour: Triple) -> Triple {
        if !self.rules().conventions.clamp {
            return colour;
        }
        let clamped = colour.map(|c| c.max(&Num::zero()).min(&Num::one()));
        if clamped != colour {
            let depth = usize::from(self.route.quantity.is_shading());
            work.add(depth, "clamped to [0, 1] per channel", || {
                annotated(Computed::Colour(clamped.clone()))
            });
        }
        clamped
    }

    pub(crate) fn pick(&self, work: &mut Work, terms: &Terms, quantity: Quantity) -> Result<Computed, Error> {
        let colour = |work: &mut Work, c: Triple| Ok(Computed::Colour(self.reported(work, c)));
        match quantity {
            Quantity::Ambient => return colour(work, terms.ambient.clone()),
            Quantity::Diffuse => return colour(work, self.one_or_all(terms, |t| &t.diffuse, &terms.diffuse)),
            Quantity::Specular => {
                return colour(work, self.one_or_all(terms, |t| &t.specular, &terms.specular));
            }
            Quantity::Transmitted => return colour(work, terms.transmitted.clone()),
            Quantity::Total => return colour(work, terms.total.clone()),
            Quantity::Normal => return Ok(Computed::Vector(terms.n.clone())),
            Quantity::ViewVector => return Ok(Computed::Vector(terms.v.clone())),
            Quantity::NDotV => return Ok(Computed::Scalar(terms.n.dot(&terms.v))),
            _ => {}
        }
        let t = self.light_terms(terms)?;
        let v = &terms.v;
        let h = || {
            half_vector(&t.l, v, self.rules().conventions.normalize.h)
                .ok_or_else(|| no_direction("H = normalize(L + V)"))
        };
        Ok(match quantity {
            Quantity::NDotL => Computed::Scalar(t.n_dot_l.clone()),
            // R = 2(N·L)N − L
            Quantity::Reflection => Computed::Vector(reflect(&terms.n, &t.l)),
            Quantity::VDotR => Computed::Scalar(v.dot(&reflect(&terms.n, &t.l))),
            Quantity::HalfVector => Computed::Vector(h()?),
            Quantity::NDotH => Computed::Scalar(terms.n.dot(&h()?)),
            Quantity::LightVector => Computed::Vector(t.l.clone()),
            Quantity::Attenuation => Computed::Scalar(t.attenuation.clone()),
            Quantity::SpotFactor => Computed::Scalar(t.spot.clone()),
            Quantity::LightDistance => Computed::Scalar(
                t.distance
                    .clone()
                    .ok_or_else(|| Error::input("light", "a light given by its direction has no distance"))?,
            ),
            other => return Err(Error::input(other.name(), "is not a quantity at a point")),
        })
    }

    fn one_or_all(&self, terms: &Terms, term: impl Fn(&LightTerms) -> &Triple, all: &Triple) -> Triple {
        match self.question.light.and_then(|i| terms.lights.get(i)) {
            Some(t) => term(t).clone(),
            None => all.clone(),
        }
    }

    /// The colour a shading question reports at a lit point.
    pub(crate) fn term_colour(&self, work: &mut Work, terms: &Terms) -> Result<Triple, Error> {
        match self.pick(work, terms, self.question.term)? {
            Computed::Colour(c) => Ok(c),
            _ => Err(Error::input("term", "is not a colour")),
        }
    }

    /// The polygon's face normal under the `face_normal` convention (the one place it acts).
    pub(crate) fn face_normal_of(&self, polygon: &Polygon) -> Result<Triple, Error> {
        match self.rules().conventions.face_normal {
            FaceNormal::Geometric => Ok(polygon.normal.clone()),
            FaceNormal::VertexAverage => {
                let normals = (0..self.givens.vertices.len())
                    .map(|i| self.vertex_normal_at(i))
                    .collect::<Result<Vec<_>, _>>()?;
                average_normal(&normals).ok_or_else(|| no_direction("the average of the vertex normals"))
            }
        }
    }

    pub(crate) fn face_normal(&self, work: &mut Work) -> Result<Triple, Error> {
        let polygon = self.polygon()?;
        let how = match (
            self.rules().conventions.face_normal,
            polygon.normal_given,
            polygon.vertices.len(),
        ) {
            (FaceNormal::VertexAverage, _, _) => "normalize(Σ N_i / n), the average of the vertex normals",
            (_, true, _) => "given, normalized",
            (_, false, 3) => "(P2 − P1) × (P3 − P1), normalized",
            (_, false, _) => "Newell: Σ P_i × P_(i+1), normalized",
        };
        let normal = self.face_normal_of(polygon)?;
        work.add(0, format!("face normal N_f = {how}"), || {
            annotated(Computed::Vector(normal.clone()))
        });
        Ok(normal)
    }

    fn centre(&self, work: &mut Work) -> Result<Triple, Error> {
        let centre = self.polygon()?.centre();
        work.add(0, "centre = average of the vertices", || {
            annotated(Computed::Vector(centre.clone()))
        });
        Ok(centre)
    }

    /// Back-facing: `N·V < 0`, with the face normal at the centre for a polygon.
    fn back_facing(&self, work: &mut Work) -> Result<Computed, Error> {
        let (position, normal) = match &self.givens.polygon {
            Some(_) => (self.centre(work)?, self.face_normal(work)?),
            None => (
                self.givens.position.clone(),
                self.givens
                    .normal
                    .clone()
                    .ok_or_else(|| Error::input("normal", "not given"))?,
            ),
        };
        let surface = Surface::of(self.givens, position, normal);
        let terms = model::terms(
            self.givens,
            &surface,
            &Rules {
                conventions: crate::illum::Conventions {
                    two_sided: false,
                    ..self.rules().conventions
                },
                ..*self.rules()
            },
        )?;
        let n_dot_v = terms.n.dot(&terms.v);
        work.add(0, "V", || annotated(Computed::Vector(terms.v.clone())));
        work.add(0, "N·V", || annotated(Computed::Scalar(n_dot_v.clone())));
        let back = n_dot_v.value < 0.0;
        work.add(0, "back-facing (N·V < 0)", || back.to_string());
        Ok(Computed::Boolean(back))
    }

    pub(crate) fn vertex_normal_at(&self, i: usize) -> Result<Triple, Error> {
        let v = &self.givens.vertices[i];
        match &v.normal {
            Some(n) => Ok(n.clone()),
            None => vertex_normal(&v.face_normals, self.route.vertex_rule)
                .ok_or_else(|| no_direction(&format!("the normal of vertex {}", i + 1))),
        }
    }

    fn vertex_normal_question(&self, work: &mut Work) -> Result<Computed, Error> {
        let i = self.question.vertex.unwrap_or(0);
        let faces = &self.givens.vertices[i].face_normals;
        for (k, f) in faces.iter().enumerate() {
            let unit = f.normalize().unwrap_or_else(|| f.clone());
            work.add(0, format!("N_{} = normalize{}", k + 1, given_vector(f)), || {
                annotated(Computed::Vector(unit))
            });
        }
        let sum = faces
            .iter()
            .filter_map(Triple::normalize)
            .fold(Triple::zero(), |s, n| s.add(&n));
        work.add(0, "Σ N_i", || annotated(Computed::Vector(sum.clone())));
        work.add(0, "|Σ N_i|", || annotated(Computed::Scalar(sum.length())));
        let n = self.vertex_normal_at(i)?;
        work.add(0, format!("N_v{} = Σ N_i / |Σ N_i|", i + 1), || {
            annotated(Computed::Vector(n.clone()))
        });
        Ok(Computed::Vector(n))
    }
}
