//! An independent barycentric triangle rasterizer, kept only as a cross-check of the
//! scanline one.
//!
//! In: three [`Vertex`]es, a [`Target`], an [`Interpolation`] mode.
//! Out: per covered pixel, a [`BarycentricPixel`] (with its weights) and the attributes, to a
//! callback. Coverage: the three integer edge functions of the snapped triangle at every pixel
//! centre of the (clipped) bounding box, with its own top-left test from each edge's inward
//! normal. Attributes: `Σ λ_i a_i` with `λ_i = w_i / 2A` in floating point (perspective:
//! `Σ λ_i a_i w⁻¹_i / Σ λ_i w⁻¹_i`).
//! Invariant: shares only validation and the snapping rule with the scanline rasterizer, so
//! equal outputs are evidence, not a tautology. Slow (every pixel of the bounding box).

use super::lerp::weighted_sum3;
use super::vertex::{snap_coord, validate};
use super::{Interpolation, SUBPIXEL_SCALE, Target, Vertex, Winding};
use crate::error::Error;

/// A pixel covered by the triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarycentricPixel {
    pub x: u32,
    pub y: u32,
    /// Barycentric weights `λ_0, λ_1, λ_2` (screen-space) of the pixel centre.
    pub weights: [f64; 3],
    pub depth: f64,
    pub inv_w: f64,
}

/// The cross-check rasterizer; owns its attribute buffer.
#[derive(Clone, Debug)]
pub struct BarycentricRasterizer {
    target: Target,
    interpolation: Interpolation,
    attributes: Vec<f64>,
}

/// One edge `a → b` with its orientation sign and its top-left flag.
#[derive(Clone, Copy)]
struct BaryEdge {
    a: (i64, i64),
    b: (i64, i64),
    sign: i64,
    top_left: bool,
}

impl BaryEdge {
    fn new(a: (i64, i64), b: (i64, i64), sign: i64) -> Self {
        // Inward normal n = sign · (−(b_y − a_y), b_x − a_x); y is down.
        let (nx, ny) = (-sign * (b.1 - a.1), sign * (b.0 - a.0));
        // Left: inside towards +x. Top: horizontal with inside towards +y (below).
        let top_left = nx > 0 || (nx == 0 && ny > 0);
        BaryEdge { a, b, sign, top_left }
    }

    /// `w(p) = sign · (b − a) × (p − a)`, positive inside.
    fn weight(&self, p: (i64, i64)) -> i64 {
        let (a, b) = (self.a, self.b);
        self.sign * ((b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0))
    }

    fn admits(&self, w: i64) -> bool {
        w > 0 || (w == 0 && self.top_left)
    }
}

impl BarycentricRasterizer {
    pub fn new(target: Target, interpolation: Interpolation) -> Self {
        BarycentricRasterizer {
            target,
            interpolation,
            attributes: Vec::new(),
        }
    }

    /// Calls `f` for every covered pixel, row by row. Returns the on-screen winding, `None`
    /// for a degenerate triangle (nothing drawn); errors as the scanline rasterizer does.
    pub fn draw_triangle(
        &mut self,
        vertices: &[Vertex<'_>; 3],
        mut f: impl FnMut(BarycentricPixel, &[f64]),
    ) -> Result<Option<Winding>, Error> {
        let count = validate(vertices, self.interpolation)?;
        let p = vertices.map(|v| (snap_coord(v.x), snap_coord(v.y)));
        // 2A = (p1 − p0) × (p2 − p0), positive = clockwise on a y-down screen.
        let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        if area2 == 0 {
            return Ok(None);
        }
        let sign = area2.signum();
        // Edge i is opposite vertex i, so w_i / 2A is vertex i's weight.
        let edges = [0, 1, 2].map(|i| BaryEdge::new(p[(i + 1) % 3], p[(i + 2) % 3], sign));
        self.attributes.resize(count, 0.0);
        let inv_area = 1.0 / area2.abs() as f64;
        for (x, y) in self.candidates(&p) {
            let centre = (
                x * SUBPIXEL_SCALE + SUBPIXEL_SCALE / 2,
                y * SUBPIXEL_SCALE + SUBPIXEL_SCALE / 2,
            );
            let w = edges.map(|e| e.weight(centre));
            if (0..3).all(|i| edges[i].admits(w[i])) {
                let weights = w.map(|w| w as f64 * inv_area);
                let pixel = self.shade(vertices, x as u32, y as u32, weights);
                f(pixel, &self.attributes);
            }
        }
        Ok(Some(if sign > 0 {
            Winding::Clockwise
        } else {
            Winding::CounterClockwise
        }))
    }

    /// Every pixel of the triangle's bounding box (widened by one pixel), clipped.
    fn candidates(&self, p: &[(i64, i64); 3]) -> impl Iterator<Item = (i64, i64)> + use<> {
        let px = |v: i64| v >> super::SUBPIXEL_BITS; // ⌊v / 256⌋
        let (xs, ys) = (p.map(|q| px(q.0)), p.map(|q| px(q.1)));
        let clip = |lo: i64, hi: i64, size: u32| (lo.max(0), (hi + 1).min(i64::from(size) - 1));
        let (x0, x1) = clip(
            xs.iter().min().unwrap_or(&0) - 1,
            *xs.iter().max().unwrap_or(&-1),
            self.target.width(),
        );
        let (y0, y1) = clip(
            ys.iter().min().unwrap_or(&0) - 1,
            *ys.iter().max().unwrap_or(&-1),
            self.target.height(),
        );
        (y0..=y1).flat_map(move |y| (x0..=x1).map(move |x| (x, y)))
    }

    /// Depth, `inv_w` and attributes from the weights: `Σ λ_i v_i` (perspective: weights
    /// `λ_i w⁻¹_i / Σ λ_j w⁻¹_j` for the attributes).
    fn shade(&mut self, vertices: &[Vertex<'_>; 3], x: u32, y: u32, weights: [f64; 3]) -> BarycentricPixel {
        let dot = |v: [f64; 3]| weights[0] * v[0] + weights[1] * v[1] + weights[2] * v[2];
        let depth = dot(vertices.map(|v| v.depth));
        let inv_w = dot(vertices.map(|v| v.inv_w));
        let attribute_weights = match self.interpolation {
            Interpolation::ScreenLinear => weights,
            Interpolation::PerspectiveCorrect => {
                let inv_w = inv_w.max(f64::MIN_POSITIVE);
                [0, 1, 2].map(|i| weights[i] * vertices[i].inv_w / inv_w)
            }
        };
        let values = vertices.map(|v| v.attributes);
        weighted_sum3(&mut self.attributes, values, attribute_weights);
        BarycentricPixel {
            x,
            y,
            weights,
            depth,
            inv_w,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(points: [(f64, f64); 3]) -> Vec<(u32, u32)> {
        let mut raster = BarycentricRasterizer::new(Target::new(8, 8).unwrap(), Interpolation::ScreenLinear);
        let vs = points.map(|(x, y)| Vertex::new(x, y, 0.0, &[]));
        let mut out = Vec::new();
        raster.draw_triangle(&vs, |p, _| out.push((p.x, p.y))).unwrap();
        out
    }

    #[test]
    fn own_top_left_rule_draws_left_and_top_centres_only() {
        // Right triangle with its left edge on column 1's centres and top edge on row 1's.
        let tri = [(1.5, 1.5), (4.5, 1.5), (1.5, 4.5)];
        let out = covered(tri);
        assert!(out.contains(&(1, 1)) && out.contains(&(1, 3)) && out.contains(&(3, 1)));
        // The hypotenuse x + y = 6 passes through the centres (2.5, 3.5) and (3.5, 2.5): right edge.
        assert!(!out.contains(&(2, 3)) && !out.contains(&(3, 2)));
        let reversed = [tri[0], tri[2], tri[1]];
        assert_eq!(covered(reversed), out, "winding does not matter");
    }

    #[test]
    fn weights_sum_to_one_and_reproduce_vertex_values() {
        let mut raster = BarycentricRasterizer::new(Target::new(8, 8).unwrap(), Interpolation::ScreenLinear);
        let a = [[0.0], [8.0], [0.0]];
        let vs = [(0.0, 0.0), (8.0, 0.0), (0.0, 8.0)].map(|(x, y)| (x, y));
        let vs = [0, 1, 2].map(|i| Vertex::new(vs[i].0, vs[i].1, 0.0, &a[i]));
        let winding = raster.draw_triangle(&vs, |p, attr| {
            assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!((attr[0] - (f64::from(p.x) + 0.5)).abs() < 1e-12);
        });
        assert_eq!(winding.unwrap(), Some(Winding::Clockwise));
    }
}
