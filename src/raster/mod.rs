//! Rasterization: convex polygons in screen space → spans handed to a sink.
//!
//! In: a convex polygon of 3..=[`MAX_VERTICES`] [`Vertex`]es (`x, y` in pixels, `depth`,
//! `inv_w` = 1/w, and an attribute vector `&[f64]` of any length, the same for every vertex),
//! a [`Target`] size and an [`Interpolation`] mode.
//! Out: one [`Span`] per covered scanline, given to a [`SpanSink`]; the rasterizer knows
//! nothing about light. Small composable pieces for sinks: [`DepthBuffer`] (test-and-set),
//! [`PolygonIdBuffer`] (which polygon covered each pixel last: the edge map), [`SpanScratch`]
//! (walk a span's pixels without allocating). [`BarycentricRasterizer`] is an independent
//! cross-check for triangles only.
//!
//! # Conventions
//! - **Pixels**: pixel `(x, y)` has its centre at `(x + 0.5, y + 0.5)`; y grows downwards.
//!   A pixel is covered when its centre is inside the polygon.
//! - **Snapping**: vertex positions are rounded to 1/256 pixel ([`SUBPIXEL_BITS`] = 8, as in
//!   Mesa llvmpipe and SwiftShader), see [`snap`]. The polygon drawn, coverage *and*
//!   attribute interpolation, is the snapped one. Coordinates must be finite and within
//!   ±[`MAX_COORD`] pixels (a guard band), so every integer product below fits in an `i64`.
//! - **Coverage** is exact: integer edge functions `E(p) = (b − a) × (p − a)` of the snapped
//!   coordinates, evaluated at snapped pixel centres. The polygon is first normalized to
//!   positive signed area in (x right, y down) coordinates (clockwise as seen on screen), so
//!   the inside is `E > 0` for every edge.
//! - **Top-left rule**: a centre with `E = 0` is inside only when that edge is a *top* or a
//!   *left* edge. After normalization, with y down: a **left** edge goes up the screen
//!   (`dy < 0`: the inside is on its +x side); a **top** edge is horizontal with the inside
//!   below it (`dy = 0, dx > 0`). Right edges (`dy > 0`) and bottom edges (`dy = 0, dx < 0`)
//!   exclude their centres. A pixel on an edge shared by two polygons is drawn exactly once.
//!   [`FillRule::Gl`] ([`Rasterizer::with_fill_rule`]) swaps the horizontal cases, as OpenGL's
//!   lower-left window origin does: bottom edges include their centres, top edges do not.
//! - **Spans**: per scanline `y`, `x_start..x_end` (half-open, clipped to the target) is
//!   *exactly* the set of columns whose centres pass the integer test; it is computed per
//!   edge by exact integer division (a convex polygon meets a row in one interval).
//!   Attributes follow the lecture: interpolate linearly in y along the polygon's left and
//!   right edges at the row's centre line `y + 0.5`, then linearly in x across the span. A
//!   span carries values at its first pixel centre and their per-pixel step. A triangle's
//!   rows take the same affine function from its exact barycentric weights by default
//!   ([`TriangleSetup`]: no division a row, within [`TRIANGLE_SETUP_AGREEMENT`]).
//! - **Interpolation**: [`Interpolation::ScreenLinear`] (the lecture's, the default)
//!   interpolates attributes themselves; [`Interpolation::PerspectiveCorrect`] interpolates
//!   `attribute · inv_w` and `inv_w` and divides per pixel ([`Span::attributes_at`]). Depth
//!   and `inv_w` are always screen-linear (they are affine in screen space).
//! - **Winding**: both windings are drawn; [`Winding`] (as seen on screen, y down) is reported
//!   in every span and by [`polygon_shape`], so back-face culling is the caller's choice.
//! - **Bad input**: fewer than 3 or more than [`MAX_VERTICES`] vertices, a NaN/infinite or
//!   out-of-range number, attribute vectors of different lengths, `inv_w ≤ 0` in
//!   perspective-correct mode, or a polygon that is not convex *after snapping* (including
//!   self-intersecting "stars" and "bow ties", spikes that double back) → [`Error`].
//!   Collinear vertices (a T-junction's ghost vertex) and repeated vertices are allowed. A
//!   polygon whose snapped vertices all lie on one line (collinear, coincident, or within
//!   1/256 pixel of each other) has zero area: it draws nothing and is `Ok`. A subpixel
//!   polygon draws exactly the centres it covers (often none). A target of size 0 or above
//!   [`MAX_TARGET_SIZE`] → [`Error`]. Nothing here panics on any input.
//!
//! # Using it from a sink
//! A sink walks each span's pixels with one reused [`SpanScratch`]; [`Span::for_each_pixel`]
//! hands it true attributes in either mode (it divides by `inv_w` when perspective-correct).
//! Sinks that step incrementally themselves read [`Span::depth`]/[`Span::depth_step`],
//! [`Span::linear_attributes`]/[`Span::linear_attribute_steps`] and [`Span::inv_w`]/
//! [`Span::inv_w_step`].
//! ```
//! use shadelab::raster::*;
//!
//! struct Paint { depth: DepthBuffer, ids: PolygonIdBuffer, rgb: Vec<[f64; 3]>, scratch: SpanScratch }
//!
//! impl SpanSink for Paint {
//!     fn span(&mut self, span: &Span<'_>) {
//!         let (depth, ids, rgb) = (&mut self.depth, &mut self.ids, &mut self.rgb);
//!         let width = depth.target().width() as usize;
//!         span.for_each_pixel(&mut self.scratch, |p, colour| {
//!             if depth.test_and_set(p.x, p.y, p.depth) {
//!                 ids.set(p.x, p.y, span.polygon);
//!                 rgb[p.y as usize * width + p.x as usize] = [colour[0], colour[1], colour[2]];
//!             }
//!         });
//!     }
//! }
//!
//! let target = Target::new(8, 8)?;
//! let mut sink = Paint {
//!     depth: DepthBuffer::new(target),
//!     ids: PolygonIdBuffer::new(target),
//!     rgb: vec![[0.0; 3]; target.pixel_count()],
//!     scratch: SpanScratch::new(),
//! };
//! let (red, green, blue) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
//! let triangle = [
//!     Vertex::new(0.0, 0.0, 0.5, &red),
//!     Vertex::new(8.0, 0.0, 0.5, &green),
//!     Vertex::new(0.0, 8.0, 0.5, &blue),
//! ];
//! let mut raster = Rasterizer::new(target, Interpolation::ScreenLinear);
//! let drawn = raster.draw_polygon(&triangle, 7, &mut sink)?;
//! assert_eq!(drawn.winding, Some(Winding::Clockwise));
//! assert_eq!(sink.ids.get(1, 1), 7);
//! assert_eq!(sink.ids.get(7, 7), PolygonIdBuffer::NONE);
//! # Ok::<(), shadelab::Error>(())
//! ```
//!
//! # Quads depend on their screen orientation
//! For a triangle, edge-then-scanline interpolation gives the unique affine function through
//! the three vertex values, so it equals barycentric interpolation and does not change when
//! the triangle is rotated on screen. For a quad (or any n-gon, n ≥ 4) with non-planar vertex
//! values this is not so: which edges are "left" and "right" at a row depends on the rotation.
//! Example: a square with value 1 at one corner and 0 at the others gives 1/4 at its centre
//! when axis-aligned (bilinear), but 0 or 1/2 when rotated by 45° (the centre row runs
//! between two corners). Split quads into triangles when orientation-independence matters.

mod barycentric;
mod buffers;
mod edge;
mod lerp;
mod narrow;
mod polygon;
mod scanline;
mod slabs;
mod span;
mod vertex;

pub use barycentric::{BarycentricPixel, BarycentricRasterizer};
pub use buffers::{DepthBuffer, PolygonIdBuffer};
pub(crate) use buffers::{advise_huge_pages, cleared, try_cleared};
pub use polygon::{Shape, polygon_shape};
pub use scanline::{Drawn, Rasterizer};
pub use span::{Span, SpanPixel, SpanScratch, SpanSink};
pub use vertex::{Vertex, snap};

use crate::error::Error;

/// Bits of subpixel precision: vertices are snapped to 1/256 pixel.
pub const SUBPIXEL_BITS: u32 = 8;
/// Subpixel steps per pixel (2^[`SUBPIXEL_BITS`]).
pub const SUBPIXEL_SCALE: i64 = 1 << SUBPIXEL_BITS;
/// Largest number of vertices of one polygon.
pub const MAX_VERTICES: usize = 64;
/// Largest width or height of a target, in pixels: the crate's one image limit.
pub use crate::limits::MAX_IMAGE_SIDE as MAX_TARGET_SIZE;
/// Largest |x| or |y| of a vertex, in pixels (2^21). Snapped coordinates then stay within
/// 2^29, differences within 2^30 and edge-function products within 2^61: no i64 overflow.
pub const MAX_COORD: f64 = 2_097_152.0;
/// Largest |depth|, |attribute| or `inv_w` accepted (and smallest `inv_w` in
/// perspective-correct mode is [`MIN_INV_W`]), so no interpolation overflows to infinity.
pub const MAX_VALUE: f64 = 1e100;
/// Smallest `inv_w` accepted in perspective-correct mode.
pub const MIN_INV_W: f64 = 1e-100;

/// How attributes vary across the polygon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Linear in screen x and y: the lecture's formulation (Gouraud's).
    #[default]
    ScreenLinear,
    /// `attribute · inv_w` and `inv_w` linear in screen space, divided per pixel.
    PerspectiveCorrect,
}

impl Interpolation {
    /// The name people read and type: `screen-linear`, `perspective-correct`.
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::ScreenLinear => "screen-linear",
            Interpolation::PerspectiveCorrect => "perspective-correct",
        }
    }
}

/// Which polygon a pixel centre lying exactly on a shared edge belongs to: the edges whose
/// centres are inside. Either rule draws a pixel on an edge shared by two polygons exactly
/// once; they differ on horizontal edges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FillRule {
    /// Direct3D's and the lecture's image convention (y down): left edges and *top* edges
    /// (horizontal, the inside below) include their centres.
    #[default]
    TopLeft,
    /// OpenGL as Mesa (llvmpipe, softpipe) rasterizes it: the top-left rule in GL's window
    /// coordinates, whose origin is the lower-left corner (y up). In the image (y down) that
    /// is left edges and *bottom* edges (horizontal, the inside above): a centre on a
    /// horizontal edge goes to the polygon above it. Gallium calls it `bottom_edge_rule`
    /// (set for window-system framebuffers, whose rows are stored top first).
    Gl,
}

impl FillRule {
    /// Whether a centre on the edge `(dx, dy)` of a polygon normalized to positive area (the
    /// inside on the `+E` side, y down) is inside. Left edges (`dy < 0`) always are; a
    /// horizontal edge going right (`dx > 0`) has the inside below it, going left above it.
    pub fn includes(self, dx: i64, dy: i64) -> bool {
        match self {
            FillRule::TopLeft => dy < 0 || (dy == 0 && dx > 0),
            FillRule::Gl => dy < 0 || (dy == 0 && dx < 0),
        }
    }
}

/// How the rasterizer gives a triangle's rows their values (depth, `inv_w`, attributes): the
/// same affine function either way (edge-then-scanline interpolation of a triangle *is*
/// barycentric interpolation, see "Quads depend on their screen orientation"), rounded
/// differently; coverage is the same integer test either way. Polygons of four or more
/// vertices always go by their edges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TriangleSetup {
    /// The lecture's steps on every row: along the left and right edges at the row's centre
    /// line, then across the span (four divisions a row).
    Edges,
    /// The row's first pixel centre weighted by its exact barycentric coordinates (the integer
    /// edge functions there over twice the area), the per-pixel step set up once per
    /// triangle: no division a row. Within [`TRIANGLE_SETUP_AGREEMENT`] of [`Self::Edges`].
    #[default]
    Barycentric,
}

impl TriangleSetup {
    /// The name people read and type: `edges`, `barycentric`.
    pub fn name(self) -> &'static str {
        match self {
            TriangleSetup::Edges => "edges",
            TriangleSetup::Barycentric => "barycentric",
        }
    }
}

/// How far the two [`TriangleSetup`]s' values may differ at a pixel centre, relative to the
/// largest magnitude among the triangle's vertex values (or 1, when they are all smaller):
/// tested over random triangles of every shape up to the largest target.
pub const TRIANGLE_SETUP_AGREEMENT: f64 = 1e-10;

/// Where a pixel samples the polygon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PixelCentre {
    /// At its centre `(x + 0.5, y + 0.5)`: the lecture's, OpenGL's and Direct3D 10's.
    #[default]
    Half,
    /// At its corner `(x, y)`: Direct3D 9's convention, and the half-pixel offset mistake.
    /// The renderer draws it by moving every vertex half a pixel right and down.
    Integer,
}

impl PixelCentre {
    /// What is added to a vertex's screen x and y so that the rasterizer's centres sample
    /// where this convention samples.
    pub fn vertex_offset(self) -> f64 {
        match self {
            PixelCentre::Half => 0.0,
            PixelCentre::Integer => 0.5,
        }
    }
}

/// The polygon's winding as seen on screen (x right, y down).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Winding {
    /// Clockwise on screen: positive signed area `Σ x_i y_{i+1} − x_{i+1} y_i` with y down.
    Clockwise,
    /// Counter-clockwise on screen: negative signed area with y down.
    CounterClockwise,
}

/// A validated target size: 1..=[`MAX_TARGET_SIZE`] pixels each way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Target {
    width: u32,
    height: u32,
}

impl Target {
    /// A target of `width × height` pixels; 0 or above [`MAX_TARGET_SIZE`] is an error.
    pub fn new(width: u32, height: u32) -> Result<Self, Error> {
        check_size("target.width", width)?;
        check_size("target.height", height)?;
        Ok(Target { width, height })
    }

    pub fn width(self) -> u32 {
        self.width
    }

    pub fn height(self) -> u32 {
        self.height
    }

    /// Number of pixels, `width · height`.
    pub fn pixel_count(self) -> usize {
        self.width as usize * self.height as usize
    }
}

fn check_size(field: &str, size: u32) -> Result<(), Error> {
    if size == 0 || size > MAX_TARGET_SIZE {
        return Err(Error::number(
            field,
            size.into(),
            format!("1..={MAX_TARGET_SIZE} pixels"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_of_size_zero_or_over_the_limit_is_an_error() {
        assert!(Target::new(0, 10).is_err());
        assert!(Target::new(10, 0).is_err());
        assert!(Target::new(MAX_TARGET_SIZE + 1, 10).is_err());
        assert!(Target::new(10, MAX_TARGET_SIZE + 1).is_err());
        let t = Target::new(MAX_TARGET_SIZE, 1).unwrap();
        assert_eq!(t.pixel_count(), MAX_TARGET_SIZE as usize);
    }
}
