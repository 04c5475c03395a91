//! Spans: what the rasterizer hands a sink, and how a sink walks a span's pixels.
//!
//! In: one scanline's coverage (`y`, columns `x_start..x_end`, half-open) and the values at
//! its first pixel centre with their per-pixel step (forward differences).
//! Out: per pixel, its column, depth, `inv_w` and attributes, written into caller-provided
//! buffers ([`Span::attributes_at`], [`Span::for_each_pixel`] with a reused [`SpanScratch`]).
//! Invariant: the value at column `x_start + i` is `start + i · step` for depth, `inv_w` and
//! the linear attributes; in [`Interpolation::PerspectiveCorrect`] mode the linear attributes
//! are `attribute · inv_w`, and the true attribute is their quotient by `inv_w`.

use super::{Interpolation, Winding};
use crate::error::Error;

/// Index of depth in a span's value vectors.
pub(crate) const DEPTH: usize = 0;
/// Index of `inv_w` in a span's value vectors.
pub(crate) const INV_W: usize = 1;
/// Index of the first attribute in a span's value vectors.
pub(crate) const FIRST_ATTRIBUTE: usize = 2;

/// Receives the spans of every polygon drawn; shading stages implement it.
pub trait SpanSink {
    fn span(&mut self, span: &Span<'_>);

    /// Whether the span of row `y` over `columns` (`x_start..x_end`) whose depth at pixel
    /// `i` is `z₀ + i·Δz` (`depth = (z₀, Δz)`, as [`Span::depth_at`] gives it) would change
    /// nothing, every pixel failing the sink's depth test: the rasterizer then computes no
    /// other value of the span and does not hand it over. Asked before each span with the
    /// span's own depth values; `false` (every span handed over) unless a sink says so.
    #[inline(always)]
    fn hides(&self, y: u32, columns: (u32, u32), depth: (f64, f64)) -> bool {
        let _ = (y, columns, depth);
        false
    }

    /// Whether [`SpanSink::hides`] may ever answer `true`; when not, the rasterizer asks
    /// nothing and computes no depth ahead. `false` unless a sink says so.
    #[inline(always)]
    fn may_hide(&self) -> bool {
        false
    }
}

impl<F: FnMut(&Span<'_>)> SpanSink for F {
    fn span(&mut self, span: &Span<'_>) {
        self(span)
    }
}

/// The covered pixel centres of one polygon on one scanline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span<'a> {
    /// Pixel row.
    pub y: u32,
    /// First covered column.
    pub x_start: u32,
    /// One past the last covered column (`x_end > x_start` for spans from the rasterizer).
    pub x_end: u32,
    /// The polygon id the caller passed in.
    pub polygon: u32,
    /// The polygon's on-screen winding (for back-face decisions in the sink).
    pub winding: Winding,
    pub interpolation: Interpolation,
    /// `[depth, inv_w, linear attributes...]` at the centre of column `x_start`.
    pub(crate) start: &'a [f64],
    /// Their change from one column to the next.
    pub(crate) step: &'a [f64],
    /// Smallest and largest `inv_w` of the polygon's vertices: the interpolated `inv_w` is a
    /// convex combination of them, so it is clamped to this range before dividing by it.
    pub(crate) inv_w_range: [f64; 2],
}

/// One pixel of a span, without its attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpanPixel {
    pub x: u32,
    pub y: u32,
    /// Index within the span: `x − x_start`.
    pub i: u32,
    pub depth: f64,
    pub inv_w: f64,
}

/// A reusable buffer for [`Span::for_each_pixel`]: keep one per sink, it grows once.
#[derive(Clone, Debug, Default)]
pub struct SpanScratch {
    attributes: Vec<f64>,
}

impl SpanScratch {
    pub fn new() -> Self {
        Self::default()
    }
}

impl<'a> Span<'a> {
    /// A span from its parts (for testing sinks): `start` and `step` are
    /// `[depth, inv_w, linear attributes...]`, of equal length ≥ 2, and `x_start ≤ x_end`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        y: u32,
        x_start: u32,
        x_end: u32,
        polygon: u32,
        winding: Winding,
        interpolation: Interpolation,
        start: &'a [f64],
        step: &'a [f64],
    ) -> Result<Self, Error> {
        if start.len() != step.len() || start.len() < FIRST_ATTRIBUTE {
            return Err(Error::input(
                "span",
                "start and step need equal lengths ≥ 2 (depth, inv_w, ...)",
            ));
        }
        if x_start > x_end {
            return Err(Error::input(
                "span",
                format!("x_start {x_start} is after x_end {x_end}"),
            ));
        }
        let span = Span {
            y,
            x_start,
            x_end,
            polygon,
            winding,
            interpolation,
            start,
            step,
            inv_w_range: [f64::MIN_POSITIVE, f64::MAX],
        };
        Ok(span)
    }

    /// Number of pixels, `x_end − x_start`.
    pub fn len(&self) -> u32 {
        self.x_end - self.x_start
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn attribute_count(&self) -> usize {
        self.start.len() - FIRST_ATTRIBUTE
    }

    /// Depth at the first pixel centre.
    #[inline]
    pub fn depth(&self) -> f64 {
        self.start[DEPTH]
    }

    /// Depth change per pixel.
    #[inline]
    pub fn depth_step(&self) -> f64 {
        self.step[DEPTH]
    }

    /// `inv_w` at the first pixel centre.
    #[inline]
    pub fn inv_w(&self) -> f64 {
        self.start[INV_W]
    }

    /// `inv_w` change per pixel.
    #[inline]
    pub fn inv_w_step(&self) -> f64 {
        self.step[INV_W]
    }

    /// The screen-linear attribute values at the first pixel centre: the attributes in
    /// `ScreenLinear` mode, `attribute · inv_w` in `PerspectiveCorrect` mode.
    #[inline]
    pub fn linear_attributes(&self) -> &'a [f64] {
        &self.start[FIRST_ATTRIBUTE..]
    }

    /// Per-pixel change of [`Span::linear_attributes`].
    #[inline]
    pub fn linear_attribute_steps(&self) -> &'a [f64] {
        &self.step[FIRST_ATTRIBUTE..]
    }

    /// Depth at column `x_start + i`: `depth + i · depth_step`.
    pub fn depth_at(&self, i: u32) -> f64 {
        self.value_at(DEPTH, i)
    }

    /// `inv_w` at column `x_start + i`.
    pub fn inv_w_at(&self, i: u32) -> f64 {
        self.value_at(INV_W, i)
    }

    fn value_at(&self, k: usize, i: u32) -> f64 {
        self.start[k] + f64::from(i) * self.step[k]
    }

    /// The attributes at column `x_start + i` into `out` (length [`Span::attribute_count`];
    /// extra elements are left alone): `a = start + i · step`, divided by `inv_w` at that
    /// column in `PerspectiveCorrect` mode.
    pub fn attributes_at(&self, i: u32, out: &mut [f64]) {
        let i = f64::from(i);
        let linear = self.linear_attributes().iter().zip(self.linear_attribute_steps());
        let values = linear.map(|(&s, &d)| s + i * d);
        match self.interpolation {
            Interpolation::ScreenLinear => out.iter_mut().zip(values).for_each(|(o, v)| *o = v),
            Interpolation::PerspectiveCorrect => {
                // a = (a·w⁻¹) / w⁻¹, with w⁻¹ kept within the vertices' range against rounding.
                let [low, high] = self.inv_w_range;
                let inv_w = (self.start[INV_W] + i * self.step[INV_W])
                    .min(high)
                    .max(low)
                    .max(f64::MIN_POSITIVE);
                out.iter_mut().zip(values).for_each(|(o, v)| *o = v / inv_w);
            }
        }
    }

    /// The span's pixels (column, depth, `inv_w`), without attributes.
    pub fn pixels(&self) -> impl Iterator<Item = SpanPixel> + '_ {
        (0..self.len()).map(move |i| SpanPixel {
            x: self.x_start + i,
            y: self.y,
            i,
            depth: self.depth_at(i),
            inv_w: self.inv_w_at(i),
        })
    }

    /// Calls `f` with each pixel and its attributes (true attributes in both modes), using
    /// `scratch` as the only buffer.
    pub fn for_each_pixel(&self, scratch: &mut SpanScratch, mut f: impl FnMut(SpanPixel, &[f64])) {
        scratch.attributes.resize(self.attribute_count(), 0.0);
        for pixel in self.pixels() {
            self.attributes_at(pixel.i, &mut scratch.attributes);
            f(pixel, &scratch.attributes);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixels_step_linearly_and_perspective_divides_by_inv_w() {
        let start = [0.5, 1.0, 2.0];
        let step = [0.1, 1.0, 1.0];
        let linear = Span::new(
            3,
            10,
            13,
            7,
            Winding::Clockwise,
            Interpolation::ScreenLinear,
            &start,
            &step,
        );
        let linear = linear.unwrap();
        let mut seen = Vec::new();
        linear.for_each_pixel(&mut SpanScratch::new(), |p, a| seen.push((p.x, p.y, a[0])));
        assert_eq!(seen, [(10, 3, 2.0), (11, 3, 3.0), (12, 3, 4.0)]);
        assert!((linear.depth_at(2) - 0.7).abs() < 1e-15);
        let persp = Span {
            interpolation: Interpolation::PerspectiveCorrect,
            ..linear
        };
        let mut out = [0.0];
        persp.attributes_at(2, &mut out);
        assert_eq!(out[0], 4.0 / 3.0);
    }

    #[test]
    fn span_from_inconsistent_parts_is_an_error() {
        let mode = Interpolation::ScreenLinear;
        assert!(Span::new(0, 0, 1, 0, Winding::Clockwise, mode, &[0.0], &[0.0]).is_err());
        assert!(Span::new(0, 0, 1, 0, Winding::Clockwise, mode, &[0.0; 3], &[0.0; 2]).is_err());
        assert!(Span::new(0, 2, 1, 0, Winding::Clockwise, mode, &[0.0; 2], &[0.0; 2]).is_err());
    }
}
