//! The shading questions' computations and steps: Gouraud, Phong and flat shading at a
//! point of a polygon (part of [`Calc`]; the point quantities are in `solve.rs`).
//!
//! In: the triangle (or polygon), its vertex normals, the point's barycentric coordinates,
//! per-vertex material colours where given.
//! Out: Gouraud: each vertex lit with its normal and its own colours, the colours
//! interpolated (by barycentric weights, and along the edges then across the scanline);
//! Phong: the normal and the colours interpolated, the normal renormalized, one lighting
//! evaluation at the point; flat: one evaluation at the centre with the face normal.

use crate::error::Error;
use crate::exact::{Num, Triple};
use crate::exercise::forms::{Computed, given, given_vector};
use crate::exercise::interpolate::{AXIS_NAMES, EdgeCrossing, scanline, weighted};
use crate::exercise::model::Surface;
use crate::exercise::solve::{Calc, Work, annotated, no_direction};

/// A material coefficient per vertex: its own, or the file's.
type PerVertex = fn(&crate::exercise::givens::VertexGiven) -> &Option<Triple>;

const COEFFICIENTS: [(&str, PerVertex); 3] = [("k_a", |v| &v.k_a), ("k_d", |v| &v.k_d), ("k_s", |v| &v.k_s)];

impl Calc<'_> {
    /// The interpolation weights (barycentric, or 1/3 each for that mistake).
    pub(crate) fn weights(&self, work: &mut Work) -> [Num; 3] {
        let third = || Num::one() / Num::integer(3);
        let lambda = self
            .givens
            .point
            .clone()
            .unwrap_or_else(|| [third(), third(), third()]);
        work.add(0, "barycentric coordinates (λ1, λ2, λ3)", || {
            annotated(Computed::Vector(Triple::from_array(lambda.clone())))
        });
        if self.route.barycentric_weights {
            lambda
        } else {
            [third(), third(), third()]
        }
    }

    fn coefficient_of(&self, i: usize, file: &Option<Triple>, own: PerVertex) -> Triple {
        own(&self.givens.vertices[i])
            .clone()
            .or_else(|| file.clone())
            .unwrap_or_else(Triple::zero)
    }

    fn has_vertex_colours(&self) -> bool {
        self.givens
            .vertices
            .iter()
            .any(|v| v.k_a.is_some() || v.k_d.is_some() || v.k_s.is_some())
    }

    /// The surface at vertex `i`: its position, `normal`, its own colours.
    fn vertex_surface(&self, i: usize, normal: Triple) -> Surface {
        let g = self.givens;
        let mut s = Surface::of(g, g.vertices[i].position.clone(), normal);
        s.k_a = self.coefficient_of(i, &g.k_a, COEFFICIENTS[0].1);
        s.k_d = self.coefficient_of(i, &g.k_d, COEFFICIENTS[1].1);
        s.k_s = self.coefficient_of(i, &g.k_s, COEFFICIENTS[2].1);
        s
    }

    /// The colours at a point between the vertices, `Σ w_i k_i`, with a step for each
    /// coefficient that varies.
    fn blended_surface(
        &self,
        work: &mut Work,
        weights: &[Num],
        position: Triple,
        normal: Triple,
        at: &str,
    ) -> Surface {
        let g = self.givens;
        let mut s = Surface::of(g, position, normal);
        if !self.has_vertex_colours() {
            return s;
        }
        let files = [&g.k_a, &g.k_d, &g.k_s];
        let mut blended = Vec::new();
        for ((name, own), file) in COEFFICIENTS.iter().zip(files) {
            let values: Vec<Triple> = (0..g.vertices.len())
                .map(|i| self.coefficient_of(i, file, *own))
                .collect();
            let value = Triple::weighted(weights, &values);
            if g.vertices.iter().any(|v| own(v).is_some()) {
                work.add(0, format!("{name} at {at} = Σ w_i {name},i"), || {
                    annotated(Computed::Colour(value.clone()))
                });
            }
            blended.push(value);
        }
        [s.k_a, s.k_d, s.k_s] = blended.try_into().expect("three coefficients");
        s
    }

    pub(crate) fn vertex_normals(&self, work: &mut Work) -> Result<[Triple; 3], Error> {
        let n = [
            self.vertex_normal_at(0)?,
            self.vertex_normal_at(1)?,
            self.vertex_normal_at(2)?,
        ];
        for (i, v) in n.iter().enumerate() {
            let unit = v.normalize().unwrap_or_else(|| v.clone());
            work.add(0, format!("N{} (vertex normal, normalized)", i + 1), || {
                annotated(Computed::Vector(unit))
            });
        }
        Ok(n)
    }

    /// `N = Σ λ_i N_i`, renormalized (the normals are unit first).
    pub(crate) fn phong_normal(&self, work: &mut Work) -> Result<Triple, Error> {
        let normals = self.vertex_normals(work)?;
        let unit = normals.map(|n| n.normalize().unwrap_or(n));
        let lambda = self.weights(work);
        let sum = weighted(&lambda, &unit);
        work.add(0, "Σ λ_i N_i", || annotated(Computed::Vector(sum.clone())));
        if !self.route.renormalize {
            return Ok(sum);
        }
        let n = sum
            .normalize()
            .ok_or_else(|| no_direction("the interpolated normal"))?;
        work.add(0, "N = Σ λ_i N_i / |Σ λ_i N_i|   (renormalized)", || {
            annotated(Computed::Vector(n.clone()))
        });
        Ok(n)
    }

    pub(crate) fn phong_shaded(&self, work: &mut Work) -> Result<Triple, Error> {
        let n = self.phong_normal(work)?;
        let lambda = self.weights(&mut Work::silent());
        let p = weighted(&lambda, &self.triangle()?);
        work.add(0, "P = Σ λ_i P_i", || {
            Computed::Vector(p.clone()).value().text()
        });
        let surface = self.blended_surface(work, &lambda, p, n, "P");
        let terms = self.lit(work, 1, &surface)?;
        let c = self.term_colour(work, &terms)?;
        work.add(
            0,
            format!("Phong-shaded {} at P", self.question.term.name()),
            || annotated(Computed::Colour(c.clone())),
        );
        Ok(c)
    }

    /// Gouraud: light each vertex, then interpolate the colours (two routes, same value).
    pub(crate) fn gouraud(&self, work: &mut Work) -> Result<Triple, Error> {
        let tri = self.triangle()?;
        let normals = self.vertex_normals(work)?;
        let mut colours = Vec::with_capacity(3);
        for (i, (position, normal)) in tri.iter().zip(normals).enumerate() {
            work.add(
                0,
                format!("vertex {} at {}", i + 1, given_vector(position)),
                String::new,
            );
            let terms = self.lit(work, 1, &self.vertex_surface(i, normal))?;
            let c = self.term_colour(work, &terms)?;
            work.add(1, format!("I{} ({})", i + 1, self.question.term.name()), || {
                annotated(Computed::Colour(c.clone()))
            });
            colours.push(c);
        }
        let colours: [Triple; 3] = colours.try_into().expect("three vertices");
        let lambda = self.weights(work);
        let by_weights = weighted(&lambda, &colours);
        work.add(0, "by barycentric coordinates: I = Σ λ_i I_i", || {
            annotated(Computed::Colour(by_weights.clone()))
        });
        if self.route.barycentric_weights {
            self.scanline_steps(work, &tri, &lambda, &colours)?;
        }
        Ok(by_weights)
    }

    fn scanline_steps(
        &self,
        work: &mut Work,
        tri: &[Triple; 3],
        lambda: &[Num; 3],
        colours: &[Triple; 3],
    ) -> Result<(), Error> {
        if !work.record {
            return Ok(());
        }
        let normal = &self.polygon()?.normal;
        let p = weighted(lambda, tri);
        let Some(route) = scanline(tri, normal, &p, colours) else {
            return Ok(());
        };
        let [x, y] = route.axes.map(|a| AXIS_NAMES[a]);
        let label = format!(
            "along the edges, then across the scanline (projected on the {x}{y} plane, scanline {y} = {})",
            given(&route.point[1])
        );
        work.add(0, label, String::new);
        let edge = |side: &str, e: &EdgeCrossing| {
            let (a, b) = (e.from + 1, e.to + 1);
            let label = format!("{side} edge V{a}V{b}: t = ({y} − {y}{a})/({y}{b} − {y}{a})");
            let value = format!(
                "{}, {x} = {}, I = {}",
                Computed::Scalar(e.t.clone()).value().text(),
                Computed::Scalar(e.x.clone()).value().text(),
                Computed::Colour(e.value.clone()).value().text()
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
            || Computed::Scalar(route.s.clone()).value().text(),
        );
        work.add(1, "I = I_left + s (I_right − I_left)", || {
            annotated(Computed::Colour(route.value.clone()))
        });
        Ok(())
    }

    /// Flat: one evaluation at the centre (the vertex average) with the face normal.
    pub(crate) fn flat(&self, work: &mut Work) -> Result<Triple, Error> {
        let polygon = self.polygon()?;
        let centre = polygon.centre();
        work.add(0, "centre = average of the vertices", || {
            Computed::Vector(centre.clone()).value().text()
        });
        let normal = self.face_normal(work)?;
        let count = polygon.vertices.len();
        let equal = vec![Num::one() / Num::integer(count as i64); count];
        let surface = self.blended_surface(work, &equal, centre, normal, "the centre");
        let terms = self.lit(work, 1, &surface)?;
        let c = self.term_colour(work, &terms)?;
        work.add(
            0,
            format!("flat-shaded {} of the polygon", self.question.term.name()),
            || annotated(Computed::Colour(c.clone())),
        );
        Ok(c)
    }
}
