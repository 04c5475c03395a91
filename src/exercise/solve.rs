//! Computing a question's value, step by step.
//!
//! In: a [`Question`], givens (its own, or changed by a mistake) and a [`Route`] (the
//! reference, or a mistaken way of computing).
//! Out: the [`Value`], and, when asked for, the worked [`Step`]s: normalized vectors, dot
//! products, `R` or `H`, `f_att`, each term, the total; for the shading questions the
//! vertex normals, the per-vertex lighting, the barycentric and the edge-then-scanline routes.
//!
//! Invariant: solutions and diagnoses run the same computation ([`evaluate`] is [`compute`]
//! without the steps), so a diagnosis differs from the solution only by its mistake.

use crate::error::Error;
use crate::exercise::givens::{Givens, LightGiven, LightPlace, ViewerGiven};
use crate::exercise::interpolate::{
    AXIS_NAMES, EdgeCrossing, Polygon, VertexNormalRule, scanline, vertex_normal, weighted,
};
use crate::exercise::model::{self, Kernel};
use crate::exercise::quantity::{Need, Quantity, Value};
use crate::exercise::question::Question;
use crate::illum::report::{colour, exponent, number, vector};
use crate::illum::{DistanceFrom, LightTerms, SpecularModel, Terms, half_vector, reflect};
use crate::math::{Rgb, try_normalize};
use glam::DVec3;
use serde::Serialize;

/// How a value is computed: the reference, or one of the mistakes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Route {
    pub kernel: Kernel,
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
            kernel: Kernel::Reference,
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
    record: bool,
    pub steps: Vec<Step>,
}

impl Work {
    pub fn recording() -> Self {
        Work {
            record: true,
            steps: Vec::new(),
        }
    }

    fn silent() -> Self {
        Work {
            record: false,
            steps: Vec::new(),
        }
    }

    fn add(&mut self, depth: usize, label: impl Into<String>, value: impl FnOnce() -> String) {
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
pub fn evaluate(question: &Question, givens: &Givens, route: &Route) -> Result<Value, Error> {
    compute(question, givens, route, &mut Work::silent())
}

/// The question's value computed along `route`, writing the steps into `work`.
pub fn compute(question: &Question, givens: &Givens, route: &Route, work: &mut Work) -> Result<Value, Error> {
    let calc = Calc {
        question,
        givens,
        route,
    };
    let value = calc.value(work)?;
    Ok(match (value, question.channel) {
        (Value::Colour(c), Some(ch)) => Value::Scalar(c.channels()[ch]),
        (v, _) => v,
    })
}

/// Where a lighting evaluation's steps are written: indent, point, terms, shininess.
struct At<'t> {
    depth: usize,
    position: DVec3,
    terms: &'t Terms<f64>,
    shininess: Option<f64>,
}

struct Calc<'a> {
    question: &'a Question,
    givens: &'a Givens,
    route: &'a Route,
}

fn annotated(v: Value) -> String {
    v.annotated()
}

/// A given number as a person writes it: `0`, `√2/2`, `0.35`, else 5 decimals.
fn exact(x: f64) -> String {
    crate::exercise::closed_form::recognize(x).map_or_else(|| number(x), |f| f.to_string())
}

fn exact_vector(v: DVec3) -> String {
    format!("({}, {}, {})", exact(v.x), exact(v.y), exact(v.z))
}

fn exact_colour(c: Rgb<f64>) -> String {
    if c.is_grey() {
        exact(c.r)
    } else {
        format!("({}, {}, {})", exact(c.r), exact(c.g), exact(c.b))
    }
}

fn no_direction(what: &str) -> Error {
    Error::input(what, "has no direction (a zero vector)")
}

impl Calc<'_> {
    fn needs(&self, need: Need) -> bool {
        self.route.quantity.needs(self.question.term).contains(&need)
            || (self.route.quantity.is_shading()
                && self.question.term.needs(self.question.term).contains(&need))
    }

    fn value(&self, work: &mut Work) -> Result<Value, Error> {
        match self.route.quantity {
            Quantity::FaceNormal => Ok(self.face_normal(work)),
            Quantity::VertexNormal => self.vertex_normal_question(work),
            Quantity::Barycentric => Ok(Value::Vector(DVec3::from_array(self.weights(work)))),
            Quantity::PhongNormal => self.phong_normal(work).map(Value::Vector),
            Quantity::Gouraud => self.gouraud(work).map(Value::Colour),
            Quantity::PhongShaded => self.phong_shaded(work).map(Value::Colour),
            Quantity::Flat => self.flat(work).map(Value::Colour),
            quantity => {
                let normal = self.givens.normal.unwrap_or(DVec3::Z);
                let terms = self.lit(work, 0, self.givens.position, normal)?;
                self.pick(&terms, quantity)
            }
        }
    }

    fn polygon(&self) -> Result<&Polygon, Error> {
        self.givens
            .polygon
            .as_ref()
            .ok_or_else(|| Error::input("givens.vertices", "not given"))
    }

    fn triangle(&self) -> Result<[DVec3; 3], Error> {
        self.polygon()?
            .triangle()
            .ok_or_else(|| Error::input("givens.vertices", "a triangle (3 vertices) is needed"))
    }

    /// The lighting at one point, with its steps at `depth`.
    fn lit(
        &self,
        work: &mut Work,
        depth: usize,
        position: DVec3,
        normal: DVec3,
    ) -> Result<Terms<f64>, Error> {
        let terms = model::terms(self.givens, position, normal, self.route.kernel)?;
        self.lighting_steps(work, depth, position, normal, &terms);
        Ok(terms)
    }

    /// One light's value of a per-light quantity.
    fn light_terms<'t>(&self, terms: &'t Terms<f64>) -> Result<&'t LightTerms<f64>, Error> {
        let i = self.question.light.unwrap_or(0);
        terms
            .lights
            .get(i)
            .ok_or_else(|| Error::input("light", "no such light"))
    }

    fn pick(&self, terms: &Terms<f64>, quantity: Quantity) -> Result<Value, Error> {
        let v = terms.v;
        Ok(match quantity {
            Quantity::Ambient => Value::Colour(terms.ambient),
            Quantity::Diffuse => Value::Colour(self.one_or_all(terms, |t| t.diffuse, terms.diffuse)),
            Quantity::Specular => Value::Colour(self.one_or_all(terms, |t| t.specular, terms.specular)),
            Quantity::Transmitted => Value::Colour(terms.transmitted),
            Quantity::Total => Value::Colour(terms.total),
            Quantity::Normal => Value::Vector(terms.n),
            Quantity::ViewVector => Value::Vector(v),
            quantity => {
                let t = self.light_terms(terms)?;
                // R = 2(N·L)N − L; H = normalize(L + V)
                let r = reflect(terms.n, t.l);
                let h = || half_vector(t.l, v).ok_or_else(|| no_direction("H = normalize(L + V)"));
                match quantity {
                    Quantity::NDotL => Value::Scalar(t.n_dot_l),
                    Quantity::Reflection => Value::Vector(r),
                    Quantity::VDotR => Value::Scalar(v.dot(r)),
                    Quantity::HalfVector => Value::Vector(h()?),
                    Quantity::NDotH => Value::Scalar(terms.n.dot(h()?)),
                    Quantity::LightVector => Value::Vector(t.l),
                    Quantity::Attenuation => Value::Scalar(t.attenuation),
                    other => return Err(Error::input(other.name(), "is not a quantity at a point")),
                }
            }
        })
    }

    fn one_or_all(
        &self,
        terms: &Terms<f64>,
        term: impl Fn(&LightTerms<f64>) -> Rgb<f64>,
        all: Rgb<f64>,
    ) -> Rgb<f64> {
        match self.question.light.and_then(|i| terms.lights.get(i)) {
            Some(t) => term(t),
            None => all,
        }
    }

    /// The colour a shading question reports at a lit point.
    fn term_colour(&self, terms: &Terms<f64>) -> Result<Rgb<f64>, Error> {
        match self.pick(terms, self.question.term)? {
            Value::Colour(c) => Ok(c),
            _ => Err(Error::input("term", "is not a colour")),
        }
    }

    fn face_normal(&self, work: &mut Work) -> Value {
        let Some(polygon) = self.givens.polygon.as_ref() else {
            return Value::Vector(DVec3::Z);
        };
        let how = match (polygon.normal_given, polygon.vertices.len()) {
            (true, _) => "given, normalized",
            (false, 3) => "(P2 − P1) × (P3 − P1), normalized",
            (false, _) => "Newell: Σ P_i × P_(i+1), normalized",
        };
        work.add(0, format!("face normal N_f = {how}"), || {
            annotated(Value::Vector(polygon.normal))
        });
        Value::Vector(polygon.normal)
    }

    fn vertex_normal_at(&self, i: usize) -> Result<DVec3, Error> {
        let v = &self.givens.vertices[i];
        match v.normal {
            Some(n) => Ok(n),
            None => vertex_normal(&v.face_normals, self.route.vertex_rule)
                .ok_or_else(|| no_direction(&format!("the normal of vertex {}", i + 1))),
        }
    }

    fn vertex_normal_question(&self, work: &mut Work) -> Result<Value, Error> {
        let i = self.question.vertex.unwrap_or(0);
        let faces = &self.givens.vertices[i].face_normals;
        for (k, f) in faces.iter().enumerate() {
            let unit = try_normalize(*f).unwrap_or(*f);
            work.add(0, format!("N_{} = normalize{}", k + 1, exact_vector(*f)), || {
                annotated(Value::Vector(unit))
            });
        }
        let sum: DVec3 = faces.iter().filter_map(|f| try_normalize(*f)).sum();
        work.add(0, "Σ N_i", || annotated(Value::Vector(sum)));
        work.add(0, "|Σ N_i|", || annotated(Value::Scalar(sum.length())));
        let n = self.vertex_normal_at(i)?;
        work.add(0, format!("N_v{} = Σ N_i / |Σ N_i|", i + 1), || {
            annotated(Value::Vector(n))
        });
        Ok(Value::Vector(n))
    }

    /// The interpolation weights (barycentric, or 1/3 each for that mistake).
    fn weights(&self, work: &mut Work) -> [f64; 3] {
        let lambda = self.givens.point.unwrap_or([1.0 / 3.0; 3]);
        work.add(0, "barycentric coordinates (λ1, λ2, λ3)", || {
            annotated(Value::Vector(DVec3::from_array(lambda)))
        });
        if self.route.barycentric_weights {
            lambda
        } else {
            [1.0 / 3.0; 3]
        }
    }

    fn point(&self, lambda: [f64; 3]) -> Result<DVec3, Error> {
        Ok(weighted(lambda, self.triangle()?))
    }

    fn vertex_normals(&self, work: &mut Work) -> Result<[DVec3; 3], Error> {
        let n = [
            self.vertex_normal_at(0)?,
            self.vertex_normal_at(1)?,
            self.vertex_normal_at(2)?,
        ];
        for (i, v) in n.iter().enumerate() {
            let unit = try_normalize(*v).unwrap_or(*v);
            work.add(0, format!("N{} (vertex normal, normalized)", i + 1), || {
                annotated(Value::Vector(unit))
            });
        }
        Ok(n)
    }

    /// `N = Σ λ_i N_i`, renormalized (the normals are unit first).
    fn phong_normal(&self, work: &mut Work) -> Result<DVec3, Error> {
        let normals = self.vertex_normals(work)?;
        let unit = normals.map(|n| try_normalize(n).unwrap_or(n));
        let lambda = self.weights(work);
        let sum = weighted(lambda, unit);
        work.add(0, "Σ λ_i N_i", || annotated(Value::Vector(sum)));
        if !self.route.renormalize {
            return Ok(sum);
        }
        let n = try_normalize(sum).ok_or_else(|| no_direction("the interpolated normal"))?;
        work.add(0, "N = Σ λ_i N_i / |Σ λ_i N_i|   (renormalized)", || {
            annotated(Value::Vector(n))
        });
        Ok(n)
    }

    fn phong_shaded(&self, work: &mut Work) -> Result<Rgb<f64>, Error> {
        let n = self.phong_normal(work)?;
        let lambda = self.weights(&mut Work::silent());
        let p = self.point(lambda)?;
        work.add(0, "P = Σ λ_i P_i", || vector(p));
        let terms = self.lit(work, 1, p, n)?;
        let c = self.term_colour(&terms)?;
        work.add(
            0,
            format!("Phong-shaded {} at P", self.question.term.name()),
            || annotated(Value::Colour(c)),
        );
        Ok(c)
    }

    /// Gouraud: light each vertex, then interpolate the colours (two routes, same value).
    fn gouraud(&self, work: &mut Work) -> Result<Rgb<f64>, Error> {
        let tri = self.triangle()?;
        let normals = self.vertex_normals(work)?;
        let mut colours = [DVec3::ZERO; 3];
        for i in 0..3 {
            work.add(
                0,
                format!("vertex {} at {}", i + 1, exact_vector(tri[i])),
                String::new,
            );
            let terms = self.lit(work, 1, tri[i], normals[i])?;
            let c = self.term_colour(&terms)?;
            work.add(1, format!("I{} ({})", i + 1, self.question.term.name()), || {
                annotated(Value::Colour(c))
            });
            colours[i] = DVec3::from_array(c.channels());
        }
        let lambda = self.weights(work);
        let by_weights = weighted(lambda, colours);
        work.add(0, "by barycentric coordinates: I = Σ λ_i I_i", || {
            annotated(Value::Colour(to_rgb(by_weights)))
        });
        if self.route.barycentric_weights {
            self.scanline_steps(work, tri, lambda, colours)?;
        }
        Ok(to_rgb(by_weights))
    }

    fn scanline_steps(
        &self,
        work: &mut Work,
        tri: [DVec3; 3],
        lambda: [f64; 3],
        colours: [DVec3; 3],
    ) -> Result<(), Error> {
        let normal = self.polygon()?.normal;
        let p = weighted(lambda, tri);
        let Some(route) = scanline(&tri, normal, p, colours) else {
            return Ok(());
        };
        let [x, y] = route.axes.map(|a| AXIS_NAMES[a]);
        let label = format!(
            "along the edges, then across the scanline (projected on the {x}{y} plane, scanline {y} = {})",
            exact(route.point[1])
        );
        work.add(0, label, String::new);
        let edge = |side: &str, e: &EdgeCrossing| {
            let label = format!(
                "{side} edge V{}V{}: t = ({y} − {y}{})/({y}{} − {y}{})",
                e.from + 1,
                e.to + 1,
                e.from + 1,
                e.to + 1,
                e.from + 1
            );
            let value = format!(
                "{}, {x} = {}, I = {}",
                number(e.t),
                number(e.x),
                colour(to_rgb(e.value))
            );
            (label, value)
        };
        for (side, e) in [("left", &route.left), ("right", &route.right)] {
            let (label, value) = edge(side, e);
            work.add(1, label, || value);
        }
        work.add(
            1,
            format!("across the span: s = ({x} − {x}_left)/({x}_right − {x}_left)"),
            || number(route.s),
        );
        work.add(1, "I = I_left + s (I_right − I_left)", || {
            annotated(Value::Colour(to_rgb(route.value)))
        });
        Ok(())
    }

    /// Flat: one evaluation at the centre (the vertex average) with the face normal.
    fn flat(&self, work: &mut Work) -> Result<Rgb<f64>, Error> {
        let polygon = self.polygon()?;
        let centre = polygon.centre();
        work.add(0, "centre = average of the vertices", || vector(centre));
        self.face_normal(work);
        let terms = self.lit(work, 1, centre, polygon.normal)?;
        let c = self.term_colour(&terms)?;
        work.add(
            0,
            format!("flat-shaded {} of the polygon", self.question.term.name()),
            || annotated(Value::Colour(c)),
        );
        Ok(c)
    }

    /// The steps of one lighting evaluation.
    fn lighting_steps(
        &self,
        work: &mut Work,
        depth: usize,
        position: DVec3,
        normal: DVec3,
        terms: &Terms<f64>,
    ) {
        if !work.record {
            return;
        }
        let g = self.givens;
        if position != DVec3::ZERO && depth == 0 {
            work.add(depth, "P", || exact_vector(position));
        }
        if self.needs(Need::Normal) || self.route.quantity.is_shading() {
            work.add(depth, format!("N = normalize{}", exact_vector(normal)), || {
                annotated(Value::Vector(terms.n))
            });
        }
        let needs_v = self.needs(Need::Viewer);
        match g.viewer {
            Some(ViewerGiven::Camera(c)) if needs_v => {
                let label = format!(
                    "V = normalize(camera − P) = normalize{}",
                    exact_vector(c - position)
                );
                work.add(depth, label, || annotated(Value::Vector(terms.v)));
                if let Some(d) = terms.eye_distance.filter(|_| eye_attenuated(g)) {
                    work.add(depth, "eye distance |camera − P|", || {
                        annotated(Value::Scalar(d))
                    });
                }
            }
            Some(ViewerGiven::Direction(d)) if needs_v => {
                work.add(depth, format!("V = normalize{}", exact_vector(d)), || {
                    annotated(Value::Vector(terms.v))
                });
            }
            _ => {}
        }
        let material = model::material(g).ok();
        if self.needs(Need::KA) {
            let (ia, ka) = (g.ambient_intensity.unwrap_or_default(), g.k_a.unwrap_or_default());
            work.add(depth, "ambient  I_a k_a", || {
                format!(
                    "{} × {} = {}",
                    exact_colour(ia),
                    exact_colour(ka),
                    annotated(Value::Colour(terms.ambient))
                )
            });
        }
        let at = At {
            depth,
            position,
            terms,
            shininess: material.as_ref().map(|m| m.shininess()),
        };
        for (i, (t, given)) in terms.lights.iter().zip(&g.lights).enumerate() {
            self.light_steps(work, &at, i, t, given);
        }
        self.sums(work, depth, terms);
    }

    fn light_steps(&self, work: &mut Work, at: &At, i: usize, t: &LightTerms<f64>, given: &LightGiven) {
        let (depth, terms, shininess) = (at.depth, at.terms, at.shininess);
        let (place, l_label) = match given.place {
            LightPlace::Direction(d) => ("direction", format!("L = normalize{}", exact_vector(d))),
            LightPlace::Position(p) => (
                "position",
                format!(
                    "L = normalize(light − P) = normalize{}",
                    exact_vector(p - at.position)
                ),
            ),
        };
        let at = match given.place {
            LightPlace::Direction(d) | LightPlace::Position(d) => exact_vector(d),
        };
        let ip = exact_colour(given.intensity);
        work.add(
            depth,
            format!("light {}: {place} {at}, I_p = {ip}", i + 1),
            String::new,
        );
        let d = depth + 1;
        work.add(d, l_label, || annotated(Value::Vector(t.l)));
        if let Some(distance) = t.distance {
            work.add(d, "distance |light − P|", || annotated(Value::Scalar(distance)));
        }
        work.add(d, "N·L", || annotated(Value::Scalar(t.n_dot_l)));
        let model = self.givens.specular_model;
        let q = self.route.quantity;
        let phong = (model == SpecularModel::Phong && self.needs(Need::KS))
            || matches!(q, Quantity::Reflection | Quantity::VDotR);
        let blinn = (model == SpecularModel::Blinn && self.needs(Need::KS))
            || matches!(q, Quantity::HalfVector | Quantity::NDotH);
        if phong {
            let r = reflect(terms.n, t.l);
            work.add(d, "R = 2(N·L)N − L", || annotated(Value::Vector(r)));
            work.add(d, "V·R", || annotated(Value::Scalar(terms.v.dot(r))));
        }
        if blinn && let Some(h) = half_vector(t.l, terms.v) {
            work.add(d, "H = normalize(L + V)", || annotated(Value::Vector(h)));
            work.add(d, "N·H", || annotated(Value::Scalar(terms.n.dot(h))));
        }
        if let Some((k, from)) = given.attenuation {
            let s = match from {
                DistanceFrom::Light => t.distance,
                DistanceFrom::Eye => terms.eye_distance,
            };
            let which = if from == DistanceFrom::Light {
                "light"
            } else {
                "eye"
            };
            work.add(d, format!("f_att = 1/(s + k), s = {which} distance"), || {
                format!(
                    "1/({} + {}) = {}",
                    number(s.unwrap_or(0.0)),
                    number(k),
                    annotated(Value::Scalar(t.attenuation))
                )
            });
        }
        let factors = |coefficient: Option<Rgb<f64>>| {
            let f_att = if given.attenuation.is_some() {
                format!("{} × ", number(t.attenuation))
            } else {
                String::new()
            };
            format!("{f_att}{ip} × {}", exact_colour(coefficient.unwrap_or_default()))
        };
        if self.needs(Need::KD) {
            work.add(d, "diffuse  f_att I_p k_d max(0, N·L)", || {
                let clamp = number(t.n_dot_l.max(0.0));
                format!(
                    "{} × {clamp} = {}",
                    factors(self.givens.k_d),
                    annotated(Value::Colour(t.diffuse))
                )
            });
        }
        if self.needs(Need::KS) {
            let cos = if model == SpecularModel::Phong {
                "V·R"
            } else {
                "N·H"
            };
            let n = shininess.map_or("n".to_string(), exponent);
            let rule = if t.n_dot_l <= 0.0 || t.cos_alpha <= 0.0 {
                "   (zero-specular rule)"
            } else {
                ""
            };
            work.add(d, format!("specular f_att I_p k_s ({cos})^{n}"), || {
                let power = format!("{}^{n}", number(t.cos_alpha));
                let value = annotated(Value::Colour(t.specular));
                format!("{} × {power} = {value}{rule}", factors(self.givens.k_s))
            });
        }
    }

    fn sums(&self, work: &mut Work, depth: usize, terms: &Terms<f64>) {
        let several = terms.lights.len() > 1;
        if several && self.needs(Need::KD) {
            work.add(depth, "diffuse, all lights", || {
                annotated(Value::Colour(terms.diffuse))
            });
        }
        if several && self.needs(Need::KS) {
            work.add(depth, "specular, all lights", || {
                annotated(Value::Colour(terms.specular))
            });
        }
        let whole = self.route.quantity == Quantity::Total || self.route.quantity.is_shading();
        if self.needs(Need::Transmission) || (self.givens.transmitted_intensity.is_some() && whole) {
            work.add(depth, "transmitted  I_t k_t", || {
                annotated(Value::Colour(terms.transmitted))
            });
        }
        let total = self.route.quantity == Quantity::Total
            || self.question.term == Quantity::Total && self.route.quantity.is_shading();
        if total {
            work.add(depth, "total  I = ambient + diffuse + specular", || {
                annotated(Value::Colour(terms.total))
            });
        }
    }
}

fn eye_attenuated(g: &Givens) -> bool {
    g.lights
        .iter()
        .any(|l| matches!(l.attenuation, Some((_, DistanceFrom::Eye))))
}

fn to_rgb(v: DVec3) -> Rgb<f64> {
    Rgb::new(v.x, v.y, v.z)
}
