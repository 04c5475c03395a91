//! The worked steps of one lighting evaluation (part of [`Calc`]).
//!
//! In: the surface, the [`Terms`] the kernel computed there, the question (which steps it
//! needs) and the conventions (what the steps say: `normalize(…)` or "as given", the
//! flipped normal, the travel direction, the gate).
//! Out: steps: `P`, `N`, `V`, the ambient term, per light `L`, its distance, `N·L`, `R`/`V·R`
//! or `H`/`N·H`, `f_att`, the spot factor, each term with its factors; the sums, the total.

use crate::exact::Triple;
use crate::exercise::forms::{Computed, given, given_colour, given_vector};
use crate::exercise::givens::{Falloff, LightGiven, LightPlace, ViewerGiven};
use crate::exercise::model::{LightTerms, Surface, Terms, half_vector, reflect};
use crate::exercise::quantity::{Need, Quantity};
use crate::exercise::solve::{Calc, Work, annotated};
use crate::illum::report::{exponent, number};
use crate::illum::{DistanceFrom, LightDirection, SpecularModel};

/// `V = normalize(camera − P) = normalize(x, y, z)`, or, when the convention keeps the
/// vector as it is, `V = camera − P = (x, y, z)   (not normalized)`.
fn formed(lhs: &str, what: Option<&str>, normalized: bool, inner: &str) -> String {
    match (what, normalized) {
        (Some(w), true) => format!("{lhs} = normalize({w}) = normalize{inner}"),
        (None, true) => format!("{lhs} = normalize{inner}"),
        (Some(w), false) => format!("{lhs} = {w} = {inner}   (not normalized)"),
        (None, false) => format!("{lhs} = {inner}   (as given, not normalized)"),
    }
}

fn colour(c: &Triple) -> String {
    annotated(Computed::Colour(c.clone()))
}

/// Where a lighting evaluation's steps are written.
struct At<'t> {
    depth: usize,
    surface: &'t Surface,
    terms: &'t Terms,
}

impl Calc<'_> {
    pub(crate) fn lighting_steps(&self, work: &mut Work, depth: usize, surface: &Surface, terms: &Terms) {
        if !work.record {
            return;
        }
        let g = self.givens;
        let normalize = self.rules().conventions.normalize;
        let position = &surface.position;
        if position.to_dvec3() != glam::DVec3::ZERO && depth == 0 && g.model.is_none() {
            work.add(depth, "P", || given_vector(position));
        }
        let n_shown = self.needs(Need::Normal) || self.route.quantity.is_shading();
        if n_shown {
            let label = formed("N", None, normalize.n, &given_vector(&surface.normal));
            let n = if terms.flipped {
                terms.n.neg()
            } else {
                terms.n.clone()
            };
            work.add(depth, label, || annotated(Computed::Vector(n)));
        }
        let needs_v = self.needs(Need::Viewer) || terms.flipped;
        match &g.viewer {
            Some(ViewerGiven::Camera(c)) if needs_v => {
                let inner = given_vector(&c.sub(position));
                let label = formed("V", Some("camera − P"), normalize.v, &inner);
                work.add(depth, label, || annotated(Computed::Vector(terms.v.clone())));
                let eye = g.lights.iter().any(|l| {
                    matches!(
                        l.attenuation,
                        Some(Falloff::Lecture {
                            from: DistanceFrom::Eye,
                            ..
                        })
                    )
                });
                if let Some(d) = terms.eye_distance.as_ref().filter(|_| eye) {
                    work.add(depth, "eye distance |camera − P|", || {
                        annotated(Computed::Scalar(d.clone()))
                    });
                }
            }
            Some(ViewerGiven::Direction(d)) if needs_v => {
                work.add(depth, formed("V", None, normalize.v, &given_vector(d)), || {
                    annotated(Computed::Vector(terms.v.clone()))
                });
            }
            _ => {}
        }
        if terms.flipped {
            work.add(
                depth,
                "two-sided: N·V < 0, so N is flipped towards the viewer",
                || annotated(Computed::Vector(terms.n.clone())),
            );
        }
        if self.needs(Need::KA) {
            let ia = g.ambient_intensity.clone().unwrap_or_else(Triple::zero);
            let global = ia.times(&surface.k_a);
            work.add(depth, "ambient  I_a k_a", || {
                format!(
                    "{} × {} = {}",
                    given_colour(&ia),
                    given_colour(&surface.k_a),
                    colour(&global)
                )
            });
        }
        let at = At {
            depth,
            surface,
            terms,
        };
        for (i, (t, light)) in terms.lights.iter().zip(&g.lights).enumerate() {
            self.light_steps(work, &at, i, t, light);
        }
        self.sums(work, depth, terms);
    }

    fn light_header(&self, i: usize, light: &LightGiven) -> String {
        let place = match &light.place {
            LightPlace::Direction(d) => format!("direction {}", given_vector(d)),
            LightPlace::Position(p) => format!("position {}", given_vector(p)),
        };
        let intensity = &light.intensity;
        let sends = if intensity.single {
            format!("I_p = {}", given_colour(&intensity.diffuse))
        } else {
            format!(
                "La = {}, Ld = {}, Ls = {}",
                given_colour(&intensity.ambient),
                given_colour(&intensity.diffuse),
                given_colour(&intensity.specular)
            )
        };
        let shadow = if light.in_shadow { "   (in shadow)" } else { "" };
        let travel = match (&light.place, self.rules().conventions.light_direction) {
            (LightPlace::Direction(_), LightDirection::FromLight) => "   (the direction its light travels)",
            _ => "",
        };
        format!("light {}: {place}, {sends}{travel}{shadow}", i + 1)
    }

    fn l_label(&self, light: &LightGiven, position: &Triple) -> String {
        let rules = self.rules();
        let normalized = rules.conventions.normalize.l;
        match &light.place {
            LightPlace::Direction(d) => match rules.conventions.light_direction {
                LightDirection::ToLight => formed("L", None, normalized, &given_vector(d)),
                LightDirection::FromLight => {
                    formed("L", Some("−direction"), normalized, &given_vector(&d.neg()))
                }
            },
            LightPlace::Position(p) if rules.light_position_as_direction => {
                formed("L", None, normalized, &given_vector(p))
            }
            LightPlace::Position(p) => formed(
                "L",
                Some("light − P"),
                normalized,
                &given_vector(&p.sub(position)),
            ),
        }
    }

    fn attenuation_step(&self, work: &mut Work, d: usize, t: &LightTerms, light: &LightGiven, terms: &Terms) {
        match &light.attenuation {
            None => {}
            Some(Falloff::Lecture { k, from }) => {
                let (s, which) = match from {
                    DistanceFrom::Light => (&t.distance, "light"),
                    DistanceFrom::Eye => (&terms.eye_distance, "eye"),
                };
                work.add(d, format!("f_att = 1/(s + k), s = {which} distance"), || {
                    let s = s.as_ref().map_or(0.0, |s| s.value);
                    format!(
                        "1/({} + {}) = {}",
                        number(s),
                        number(k.value),
                        annotated(Computed::Scalar(t.attenuation.clone()))
                    )
                });
            }
            Some(Falloff::Gl {
                constant,
                linear,
                quadratic,
            }) => {
                work.add(d, "f_att = 1/(c1 + c2 d + c3 d²)", || {
                    let distance = t.distance.as_ref().map_or(0.0, |s| s.value);
                    format!(
                        "1/({} + {} × {} + {} × {}²) = {}",
                        given(constant),
                        given(linear),
                        number(distance),
                        given(quadratic),
                        number(distance),
                        annotated(Computed::Scalar(t.attenuation.clone()))
                    )
                });
            }
        }
    }

    fn spot_step(&self, work: &mut Work, d: usize, t: &LightTerms, light: &LightGiven) {
        let Some(spot) = &light.spot else { return };
        let cone = (spot.cutoff.value.to_degrees() * 1e6).round() / 1e6;
        let label = format!(
            "spot = max(0, −L·D)^{}, D = normalize{}, cutoff {}°",
            exponent(spot.exponent.value),
            given_vector(&spot.direction),
            exponent(cone)
        );
        let inside = t.spot.value > 0.0 || (cone - 180.0).abs() < 1e-9;
        work.add(d, label, || {
            let value = annotated(Computed::Scalar(t.spot.clone()));
            if inside {
                format!("{value}   (inside the cone)")
            } else {
                format!("{value}   (outside the cone)")
            }
        });
    }

    fn light_steps(&self, work: &mut Work, at: &At, i: usize, t: &LightTerms, light: &LightGiven) {
        let (depth, terms, surface) = (at.depth, at.terms, at.surface);
        let conventions = self.rules().conventions;
        work.add(depth, self.light_header(i, light), String::new);
        let d = depth + 1;
        work.add(d, self.l_label(light, &surface.position), || {
            annotated(Computed::Vector(t.l.clone()))
        });
        if let Some(distance) = &t.distance {
            work.add(d, "distance |light − P|", || {
                annotated(Computed::Scalar(distance.clone()))
            });
        }
        work.add(d, "N·L", || annotated(Computed::Scalar(t.n_dot_l.clone())));
        let model = self.givens.specular_model;
        let q = self.route.quantity;
        let phong = (model == SpecularModel::Phong && self.needs(Need::KS))
            || matches!(q, Quantity::Reflection | Quantity::VDotR);
        let blinn = (model == SpecularModel::Blinn && self.needs(Need::KS))
            || matches!(q, Quantity::HalfVector | Quantity::NDotH);
        if phong {
            let r = reflect(&terms.n, &t.l);
            work.add(d, "R = 2(N·L)N − L", || annotated(Computed::Vector(r.clone())));
            work.add(d, "V·R", || annotated(Computed::Scalar(terms.v.dot(&r))));
        }
        if blinn && let Some(h) = half_vector(&t.l, &terms.v, conventions.normalize.h) {
            let label = if conventions.normalize.h {
                "H = normalize(L + V)"
            } else {
                "H = L + V (not normalized)"
            };
            work.add(d, label, || annotated(Computed::Vector(h.clone())));
            work.add(d, "N·H", || annotated(Computed::Scalar(terms.n.dot(&h))));
        }
        self.attenuation_step(work, d, t, light, terms);
        self.spot_step(work, d, t, light);
        self.term_steps(work, d, t, light, surface);
    }

    fn term_steps(&self, work: &mut Work, d: usize, t: &LightTerms, light: &LightGiven, surface: &Surface) {
        let conventions = self.rules().conventions;
        let single = light.intensity.single;
        let (ld, ls) = if single { ("I_p", "I_p") } else { ("Ld", "Ls") };
        let factors = |intensity: &Triple, coefficient: &Triple| {
            let mut parts = Vec::new();
            if light.attenuation.is_some() {
                parts.push(number(t.attenuation.value));
            }
            if light.spot.is_some() {
                parts.push(number(t.spot.value));
            }
            parts.push(given_colour(intensity));
            parts.push(given_colour(coefficient));
            parts.join(" × ")
        };
        let spot = if light.spot.is_some() { " spot" } else { "" };
        let shadow = if t.in_shadow { "   (in shadow)" } else { "" };
        if !single && light.intensity.ambient.to_dvec3() != glam::DVec3::ZERO && self.needs(Need::KA) {
            work.add(d, format!("ambient  f_att{spot} La k_a"), || {
                format!(
                    "{} = {}",
                    factors(&light.intensity.ambient, &surface.k_a),
                    colour(&t.ambient)
                )
            });
        }
        if self.needs(Need::KD) {
            let dot = if conventions.diffuse_clamp {
                "max(0, N·L)"
            } else {
                "N·L"
            };
            work.add(d, format!("diffuse  f_att{spot} {ld} k_d {dot}"), || {
                let clamp = if conventions.diffuse_clamp {
                    t.n_dot_l.value.max(0.0)
                } else {
                    t.n_dot_l.value
                };
                format!(
                    "{} × {} = {}{shadow}",
                    factors(&light.intensity.diffuse, &surface.k_d),
                    number(clamp),
                    colour(&t.diffuse)
                )
            });
        }
        if self.needs(Need::KS) {
            let cos = match self.givens.specular_model {
                SpecularModel::Phong => "V·R",
                SpecularModel::Blinn => "N·H",
            };
            let n = exponent(surface.n.value);
            let rule = if t.gated {
                "   (zero-specular rule)"
            } else if !conventions.specular_gate && t.n_dot_l.value <= 0.0 {
                "   (not gated: N·L ≤ 0 still gives a highlight)"
            } else {
                ""
            };
            work.add(d, format!("specular f_att{spot} {ls} k_s ({cos})^{n}"), || {
                let power = format!("{}^{n}", number(t.cos_alpha.value));
                let value = colour(&t.specular);
                format!(
                    "{} × {power} = {value}{rule}{shadow}",
                    factors(&light.intensity.specular, &surface.k_s)
                )
            });
        }
    }

    fn sums(&self, work: &mut Work, depth: usize, terms: &Terms) {
        let several = terms.lights.len() > 1;
        let per_light_ambient = self.givens.lights.iter().any(|l| !l.intensity.single);
        if per_light_ambient && self.needs(Need::KA) {
            work.add(depth, "ambient, all (I_a k_a + Σ f_att La k_a)", || {
                colour(&terms.ambient)
            });
        }
        if several && self.needs(Need::KD) {
            work.add(depth, "diffuse, all lights", || colour(&terms.diffuse));
        }
        if several && self.needs(Need::KS) {
            work.add(depth, "specular, all lights", || colour(&terms.specular));
        }
        let whole = self.route.quantity == Quantity::Total || self.route.quantity.is_shading();
        if self.needs(Need::Transmission) || (self.givens.transmitted_intensity.is_some() && whole) {
            work.add(depth, "transmitted  I_t k_t", || colour(&terms.transmitted));
        }
        let total = self.route.quantity == Quantity::Total
            || self.question.term == Quantity::Total && self.route.quantity.is_shading();
        if total {
            work.add(depth, "total  I = ambient + diffuse + specular", || {
                colour(&terms.total)
            });
        }
    }
}
