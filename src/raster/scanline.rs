//! The lecture's scanline rasterizer for convex polygons.
//!
//! In: a polygon's [`Vertex`]es, its id, a [`SpanSink`].
//! Out: one [`Span`] per scanline with covered pixel centres, in increasing `y`, unless the
//! sink hides it (asked with the span's depth alone, [`SpanSink::hides`]), and a [`Drawn`]
//! summary. Coverage per row is the exact integer intersection of every edge's
//! column bound; attributes are interpolated along the left and right edges at the row's
//! centre line, then across the span ([`TriangleSetup::Edges`]), or for a triangle from the
//! exact barycentric weights of the span's first pixel centre ([`TriangleSetup::Barycentric`],
//! the default: the same affine function, set up once per triangle).
//! Invariant: per-polygon and per-row work reuses the rasterizer's buffers: after the first
//! polygon with a given attribute count nothing is allocated.

use super::edge::{Columns, Edge, centre, centres_within};
use super::lerp::{lerp, lerp_into, start_and_step, start_step};
use super::narrow::Narrow;
use super::polygon::{SMALL_POLYGON, Setup, Shape, Window};
use super::slabs::{Row, Sides, Slabs, TriangleSlabs};
use super::span::{DEPTH, FIRST_ATTRIBUTE, INV_W, Span, SpanSink};
use super::vertex::validate;
use super::{FillRule, Interpolation, SUBPIXEL_SCALE, Target, TriangleSetup, Vertex, Winding};
use crate::error::Error;

/// A polygon other than a triangle of more rows than this is drawn slab by slab ([`Slabs`]):
/// two edges' bounds a row rather than every edge's. Counted on one thread
/// (`benches/instructions-per-frame.sh`, 1024², f32, flat; a build reading the threshold from
/// the environment, against every edge's bound on every row): from more than 2 rows on, the
/// sphere's quads 9.7 % fewer instructions a frame, the teapot's 0.8 % fewer, the bunny's
/// small triangles 4.2 % more; from more than 8 rows, the sphere's 9.3 % fewer, the teapot's
/// 1.6 %, the bunny's +0.4 %. A triangle's two slabs are found from its three heights
/// ([`TriangleSlabs`]), whatever its rows: with its set-up straight from its vertices, the
/// bunny's flat frame went from 275.1 to 247.2 M instructions.
const SLAB_ROWS: i64 = 8;

/// `with_channel_count!(channels, |c| body)`: `body` with `c` the polygon's channel count
/// (depth, `1/w` and the attributes), a constant for the models' counts (flat 2, Gouraud 5,
/// Phong 8), so that the loops over the channels in `body` are unrolled and test no length
/// per value; any other count at run time.
macro_rules! with_channel_count {
    ($channels:expr, |$c:ident| $body:expr) => {
        match $channels {
            2 => {
                let $c = 2;
                $body
            }
            5 => {
                let $c = 5;
                $body
            }
            8 => {
                let $c = 8;
                $body
            }
            $c => $body,
        }
    };
}

/// What drawing one polygon did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Drawn {
    /// The on-screen winding, `None` for a degenerate (zero-area) polygon.
    pub winding: Option<Winding>,
    /// Rows with covered pixel centres: the spans handed to the sink, and those it hid
    /// ([`SpanSink::hides`]).
    pub spans: u32,
    /// Pixels covered, the sum of the span lengths.
    pub pixels: u64,
}

/// The scanline rasterizer; keep one per target and reuse it (it owns scratch buffers).
#[derive(Clone, Debug)]
pub struct Rasterizer {
    target: Target,
    interpolation: Interpolation,
    fill_rule: FillRule,
    /// Per caller vertex: `[depth, inv_w, attributes (· inv_w when perspective-correct)]`.
    values: Vec<f64>,
    channels: usize,
    /// Smallest and largest vertex `inv_w` of the polygon being drawn.
    inv_w_range: [f64; 2],
    left: Vec<f64>,
    right: Vec<f64>,
    start: Vec<f64>,
    step: Vec<f64>,
    /// The rows drawn, `first..end` (the whole target unless [`Rasterizer::set_rows`]).
    window: (u32, u32),
    /// How a triangle's rows get their values.
    triangles: TriangleSetup,
    /// A triangle's set-up ([`TriangleSetup::Barycentric`]): its base vertex's values, and
    /// their differences to the two other vertices.
    base: Vec<f64>,
    to_first: Vec<f64>,
    to_second: Vec<f64>,
}

impl Rasterizer {
    pub fn new(target: Target, interpolation: Interpolation) -> Self {
        Rasterizer {
            target,
            interpolation,
            fill_rule: FillRule::TopLeft,
            values: Vec::new(),
            channels: FIRST_ATTRIBUTE,
            inv_w_range: [f64::MIN_POSITIVE, f64::MAX],
            left: Vec::new(),
            right: Vec::new(),
            start: Vec::new(),
            step: Vec::new(),
            window: (0, target.height()),
            triangles: TriangleSetup::default(),
            base: Vec::new(),
            to_first: Vec::new(),
            to_second: Vec::new(),
        }
    }

    /// Sets up triangles' rows by `setup` from now on ([`TriangleSetup::Barycentric`] by
    /// default; polygons of more vertices always go by their edges).
    pub fn with_triangle_setup(self, setup: TriangleSetup) -> Self {
        Rasterizer {
            triangles: setup,
            ..self
        }
    }

    pub fn triangle_setup(&self) -> TriangleSetup {
        self.triangles
    }

    /// Draws only rows `first..end` (clipped to the target) from now on: a band of the
    /// target, for rendering bands in parallel. Each row's span is computed from the polygon
    /// alone, so a band's spans are exactly the whole polygon's spans on those rows.
    pub fn set_rows(&mut self, first: u32, end: u32) {
        self.window = (first.min(self.target.height()), end.min(self.target.height()));
    }

    /// Decides the centres on edges by `rule` from now on (the top-left rule by default).
    pub fn with_fill_rule(self, rule: FillRule) -> Self {
        Rasterizer {
            fill_rule: rule,
            ..self
        }
    }

    pub fn fill_rule(&self) -> FillRule {
        self.fill_rule
    }

    pub fn target(&self) -> Target {
        self.target
    }

    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// Draws a convex polygon (either winding) as spans to `sink`. Errors for invalid or
    /// non-convex input (see the module header); a degenerate polygon draws nothing.
    pub fn draw_polygon<S: SpanSink + ?Sized>(
        &mut self,
        vertices: &[Vertex<'_>],
        polygon: u32,
        sink: &mut S,
    ) -> Result<Drawn, Error> {
        let attribute_count = validate(vertices, self.interpolation)?;
        let (count, id, rule) = (attribute_count, polygon, self.fill_rule);
        let window = self.drawn_window();
        match vertices.len() {
            3 => self.draw_setup(Setup::triangle(vertices, rule, window), vertices, count, id, sink),
            4 => self.draw_setup(Setup::<4>::new(vertices, rule, window), vertices, count, id, sink),
            5..=SMALL_POLYGON => self.draw_setup(
                Setup::<SMALL_POLYGON>::new(vertices, rule, window),
                vertices,
                count,
                id,
                sink,
            ),
            _ => self.draw_setup(
                Setup::<{ super::MAX_VERTICES }>::new(vertices, rule, window),
                vertices,
                count,
                id,
                sink,
            ),
        }
    }

    /// The target's columns and the rows drawn, as the set-ups clip to them.
    #[inline(always)]
    fn drawn_window(&self) -> Window {
        Window {
            columns: (0, i64::from(self.target.width())),
            rows: (i64::from(self.window.0), i64::from(self.window.1)),
        }
    }

    /// [`Rasterizer::draw_polygon`] of a triangle, inlined into its caller: a renderer's
    /// band loop compiled for an instruction set ([`crate::math::simd::Simd::run`]) draws
    /// its triangles, the set-up, the rows and the sink's spans, in that set's code.
    #[inline(always)]
    pub fn draw_triangle<S: SpanSink + ?Sized>(
        &mut self,
        vertices: &[Vertex<'_>; 3],
        polygon: u32,
        sink: &mut S,
    ) -> Result<Drawn, Error> {
        let count = validate(vertices, self.interpolation)?;
        let setup = Setup::triangle(vertices, self.fill_rule, self.drawn_window());
        self.draw_setup(setup, vertices, count, polygon, sink)
    }

    /// [`Rasterizer::draw_triangle`] for a quad (a sphere's or a grid's polygons).
    #[inline(always)]
    pub fn draw_quad<S: SpanSink + ?Sized>(
        &mut self,
        vertices: &[Vertex<'_>; 4],
        polygon: u32,
        sink: &mut S,
    ) -> Result<Drawn, Error> {
        // (the set-up called here, not passed in: passed as a function, it was left out of
        // line, a call a polygon)
        let count = validate(vertices, self.interpolation)?;
        let setup = Setup::<4>::new(vertices, self.fill_rule, self.drawn_window());
        self.draw_setup(setup, vertices, count, polygon, sink)
    }

    /// Draws a set-up polygon (the shared body of [`Rasterizer::draw_polygon`],
    /// [`Rasterizer::draw_triangle`] and [`Rasterizer::draw_quad`]).
    #[inline(always)]
    fn draw_setup<S: SpanSink + ?Sized, const N: usize>(
        &mut self,
        mut setup: Setup<N>,
        vertices: &[Vertex<'_>],
        attribute_count: usize,
        polygon: u32,
        sink: &mut S,
    ) -> Result<Drawn, Error> {
        let winding = match setup.shape {
            Shape::Convex(winding) => winding,
            Shape::Degenerate => return Ok(Drawn::NOTHING),
            Shape::NotConvex => return Err(not_convex()),
        };
        let window = (i64::from(self.window.0), i64::from(self.window.1));
        let (top, bottom) = setup.y_extent();
        let rows = centres_within(top, bottom, window);
        // A narrow triangle's rows by testing its few centres (`narrow.rs`); any other
        // triangle's by its two slabs, found from its heights; a tall polygon's slab by slab:
        // two edges' bounds a row. A short polygon's by every edge's bound, which costs less
        // than finding its slabs. Only the bounds divide, so only they need the edges'
        // reciprocals.
        let width = i64::from(self.target.width());
        let narrow = match <&[Edge; 3]>::try_from(setup.edges()) {
            Ok(edges) if N == 3 => Narrow::new(edges, (0, width), *rows.start()),
            _ => None,
        };
        // (only a triangle's set-up leaves them out)
        if N == 3 && narrow.is_none() {
            setup.add_inverses();
        }
        let setup = &setup;
        let drawing = Drawing {
            setup,
            vertices,
            attribute_count,
            id: polygon,
            winding,
        };
        if let Ok(edges) = <&[Edge; 3]>::try_from(setup.edges()) {
            if let Some(mut narrow) = narrow {
                // (the sides only for the lecture's steps along the edges)
                let slabs = (self.triangles == TriangleSetup::Edges).then(|| TriangleSlabs::new(edges));
                let rows = rows.map(move |y| {
                    let row = Row::at(y);
                    (row, slabs.as_ref().and_then(|s| s.sides(row.yc)))
                });
                return self.draw_rows(&drawing, rows, Some(&mut narrow), sink);
            }
            let slabs = TriangleSlabs::new(edges);
            let rows = rows.map(move |y| {
                let row = Row::at(y);
                (row, slabs.sides(row.yc))
            });
            self.draw_rows(&drawing, rows, None, sink)
        } else if *rows.end() - *rows.start() >= SLAB_ROWS {
            self.draw_rows(&drawing, Slabs::new(setup.edges(), window), None, sink)
        } else {
            self.draw_rows(&drawing, rows.map(|y| (Row::at(y), None)), None, sink)
        }
    }

    /// The rows of a set-up polygon, each with its sides if known, into `sink`: a narrow
    /// triangle's columns by testing its centres, any other polygon's by its edges' bounds.
    #[inline(always)]
    fn draw_rows<'e, S: SpanSink + ?Sized, const N: usize>(
        &mut self,
        drawing: &Drawing<'e, '_, N>,
        rows: impl Iterator<Item = (Row, Sides<'e>)>,
        mut narrow: Option<&mut Narrow>,
        sink: &mut S,
    ) -> Result<Drawn, Error> {
        let Drawing {
            setup,
            vertices,
            attribute_count,
            id: polygon,
            winding,
        } = *drawing;
        let mut drawn = Drawn {
            winding: Some(winding),
            ..Drawn::NOTHING
        };
        // The vertices' values are loaded and a triangle set up only at the first covered
        // span: many of a dense mesh's small triangles cover no pixel centre, and a band
        // sees polygons whose covered rows all lie in the next one.
        let mut loaded = false;
        let mut triangle = None;
        let width = i64::from(self.target.width());
        for (row, sides) in rows {
            let columns = match narrow.as_deref_mut() {
                Some(narrow) => narrow.next_row(),
                None => row_columns(setup, sides, row, width),
            };
            if let Some((x_start, x_end)) = columns {
                if !loaded {
                    loaded = true;
                    triangle = self.load(setup, vertices, attribute_count);
                }
                // (a span the sink hides is not handed over: only its depth was computed)
                let columns = (x_start, x_end);
                match &triangle {
                    Some(triangle) => self.triangle_span(triangle, row, columns, polygon, winding, sink),
                    None => self.span(setup, sides, row, columns, polygon, winding, sink),
                }
                drawn.spans += 1;
                drawn.pixels += u64::from(x_end - x_start);
            }
        }
        Ok(drawn)
    }

    /// Loads a polygon for its spans: `[depth, inv_w, q...]` per vertex (q = a, or a·inv_w
    /// when perspective-correct) and the range of `inv_w`; a triangle set up for
    /// [`TriangleSetup::Barycentric`] straight from its vertices, any other polygon's values
    /// copied side by side for the edges.
    #[inline(always)]
    fn load<const N: usize>(
        &mut self,
        setup: &Setup<N>,
        vertices: &[Vertex<'_>],
        attribute_count: usize,
    ) -> Option<Triangle> {
        let channels = FIRST_ATTRIBUTE + attribute_count;
        self.channels = channels;
        let inv_w = vertices.iter().map(|v| v.inv_w);
        self.inv_w_range = [
            inv_w.clone().fold(f64::INFINITY, f64::min),
            inv_w.fold(f64::NEG_INFINITY, f64::max),
        ];
        if self.left.len() != channels {
            let buffers = [&mut self.left, &mut self.right, &mut self.start, &mut self.step];
            let triangle = [&mut self.base, &mut self.to_first, &mut self.to_second];
            for buffer in buffers.into_iter().chain(triangle) {
                buffer.resize(channels, 0.0);
            }
        }
        let perspective = self.interpolation == Interpolation::PerspectiveCorrect;
        match <&[Edge; 3]>::try_from(setup.edges()) {
            Ok(edges) if self.triangles == TriangleSetup::Barycentric => Some(Triangle::new(
                edges,
                vertices,
                perspective,
                [
                    &mut self.base,
                    &mut self.to_first,
                    &mut self.to_second,
                    &mut self.step,
                ],
            )),
            _ => {
                // Written in place (a polygon's few values: no growth check or library copy
                // per value).
                self.values.resize(vertices.len() * channels, 0.0);
                for (v, out) in vertices.iter().zip(self.values.chunks_exact_mut(channels)) {
                    let (head, q) = out.split_at_mut(FIRST_ATTRIBUTE);
                    head.copy_from_slice(&[v.depth, v.inv_w]);
                    for (q, &a) in q.iter_mut().zip(v.attributes) {
                        *q = if perspective { a * v.inv_w } else { a };
                    }
                }
                None
            }
        }
    }

    /// Interpolates along the left and right edges at the row (its `sides`, or on a row
    /// through a vertex height the first edges spanning it), then sets up the span and hands
    /// it to `sink`: its depth first, and the rest only when the `sink` does not hide it.
    #[allow(clippy::too_many_arguments)]
    fn span<S: SpanSink + ?Sized, const N: usize>(
        &mut self,
        setup: &Setup<N>,
        sides: Sides<'_>,
        row: Row,
        (x_start, x_end): (u32, u32),
        polygon: u32,
        winding: Winding,
        sink: &mut S,
    ) {
        // A covered centre lies within the y extent of one left (dy < 0) and one right edge,
        // on a row between vertex heights the only ones.
        let (left, right) = match sides {
            Some((left, right)) => (*left, *right),
            None => (
                find_edge(setup, row, |e| e.dy < 0),
                find_edge(setup, row, |e| e.dy > 0),
            ),
        };
        let edges = (&left, &right);
        let frame = RowFrame::new(edges, row.yc, x_start);
        if sink.may_hide() && sink.hides(row.y, (x_start, x_end), self.row_depth(edges, frame)) {
            return;
        }
        with_channel_count!(self.channels, |c| self.row_values(c, edges, frame));
        sink.span(&self.stepped_span(row, (x_start, x_end), polygon, winding));
    }

    /// The span's depth at its first pixel centre and its step per pixel: channel
    /// [`DEPTH`] of [`Rasterizer::row_values`], by the same operations.
    #[inline(always)]
    fn row_depth(&self, (left, right): (&Edge, &Edge), frame: RowFrame) -> (f64, f64) {
        let depth = |source: usize| self.values[source * self.channels + DEPTH];
        let at = |edge: &Edge, t: f64| lerp(depth(edge.a.source), depth(edge.b.source), t);
        let [tl, tr] = frame.t;
        start_step(at(left, tl), at(right, tr), frame.s0, frame.ds)
    }

    /// The values where the row's centre line crosses the `left` and `right` edges (at
    /// `frame`'s parameters along them), then the span's start values (at the centre of its
    /// first column) and steps per pixel.
    #[inline(always)]
    fn row_values(&mut self, channels: usize, (left, right): (&Edge, &Edge), frame: RowFrame) {
        let values = &self.values;
        let (left_values, right_values) = (&mut self.left[..channels], &mut self.right[..channels]);
        let [tl, tr] = frame.t;
        edge_point(values, channels, left, tl, left_values);
        edge_point(values, channels, right, tr, right_values);
        let (start, step) = (&mut self.start[..channels], &mut self.step[..channels]);
        start_and_step(start, step, left_values, right_values, frame.s0, frame.ds);
    }

    /// The span on `row` over `x_start..x_end` from the start values and steps just computed.
    fn stepped_span(
        &self,
        row: Row,
        (x_start, x_end): (u32, u32),
        polygon: u32,
        winding: Winding,
    ) -> Span<'_> {
        Span {
            y: row.y,
            x_start,
            x_end,
            polygon,
            winding,
            interpolation: self.interpolation,
            start: &self.start,
            step: &self.step,
            inv_w_range: self.inv_w_range,
        }
    }
}

/// Where a row's centre line crosses its left and right edges, and how a value runs across
/// the row between them.
#[derive(Clone, Copy)]
struct RowFrame {
    /// The crossings' parameters along the left and the right edge ([`crossing`]).
    t: [f64; 2],
    /// `s = (X − x_l) / (x_r − x_l)` at the first centre, and its growth per pixel,
    /// `256 / (x_r − x_l)`; both 0 when the crossings do not lie left to right.
    s0: f64,
    ds: f64,
}

impl RowFrame {
    #[inline(always)]
    fn new((left, right): (&Edge, &Edge), yc: i64, x_start: u32) -> Self {
        let (tl, xl) = crossing(left, yc);
        let (tr, xr) = crossing(right, yc);
        let width = xr - xl;
        let (s0, ds) = if width > 0.0 {
            (
                (centre(i64::from(x_start)) as f64 - xl) / width,
                SUBPIXEL_SCALE as f64 / width,
            )
        } else {
            (0.0, 0.0)
        };
        RowFrame { t: [tl, tr], s0, ds }
    }
}

/// A set-up polygon being drawn: what its rows need.
#[derive(Clone, Copy)]
struct Drawing<'d, 'v, const N: usize> {
    setup: &'d Setup<N>,
    vertices: &'d [Vertex<'v>],
    attribute_count: usize,
    id: u32,
    winding: Winding,
}

/// A triangle set up for [`TriangleSetup::Barycentric`]: the two edges whose functions
/// weigh vertices 1 and 2 of the triangle (vertex 0 is the base), and `1 / 2A`.
struct Triangle {
    edges: [EdgeFunction; 2],
    inverse_twice_area: f64,
}

/// What an edge function needs of its edge (`a → b`, subpixels): `dx, dy` and `a`. Its value
/// at `(x, y)` is `dx (y − a_y) − dy (x − a_x)`. (The whole [`Edge`] would make the set-up a
/// block copy per triangle.)
#[derive(Clone, Copy)]
struct EdgeFunction {
    dx: i64,
    dy: i64,
    ax: i64,
    ay: i64,
}

impl EdgeFunction {
    fn of(e: &Edge) -> Self {
        EdgeFunction {
            dx: e.dx,
            dy: e.dy,
            ax: e.a.x,
            ay: e.a.y,
        }
    }
}

impl Triangle {
    /// The set-up of a normalized triangle's edges and its `vertices` (the caller's, as
    /// the edges' `source`s index them), writing per channel (`[depth, inv_w, q...]`, q = a,
    /// or a·inv_w when `perspective`) the base vertex's value and its differences to the two
    /// others (into `base`, `to_first`, `to_second`), and the per-pixel step
    /// `Δλ₁ (v₁ − v₀) + Δλ₂ (v₂ − v₀)`, where `Δλ_i = −256 dy / 2A` is the change of vertex
    /// `i`'s weight from one pixel centre to the next (`dy` of the edge opposite it).
    #[inline(always)]
    fn new(edges: &[Edge; 3], vertices: &[Vertex<'_>], perspective: bool, buffers: [&mut [f64]; 4]) -> Self {
        // Edge i runs a_i → a_{i+1}: its function vanishes on both and weighs a_{i+2}. The
        // base is a_0 (weighed by edge 1); edges 2 and 0 weigh a_1 and a_2.
        let weighing = [edges[2], edges[0]];
        let far = edges[2].a;
        let twice_area = edges[0].dx * (far.y - edges[0].a.y) - edges[0].dy * (far.x - edges[0].a.x);
        let inverse_twice_area = 1.0 / twice_area as f64;
        let weight_steps = weighing.map(|e| (-e.dy * SUBPIXEL_SCALE) as f64 * inverse_twice_area);
        // The caller's vertices the values are taken from: the base, then the two weighed.
        let [v0, v1, v2] = [
            &vertices[edges[0].a.source],
            &vertices[edges[1].a.source],
            &vertices[edges[2].a.source],
        ];
        let [base, to_first, to_second, step] = buffers;
        let channels = base.len();
        let (to_first, to_second, step) = (
            &mut to_first[..channels],
            &mut to_second[..channels],
            &mut step[..channels],
        );
        let mut channel = |k: usize, [base_value, first, second]: [f64; 3]| {
            base[k] = base_value;
            to_first[k] = first - base_value;
            to_second[k] = second - base_value;
            step[k] = weight_steps[0] * to_first[k] + weight_steps[1] * to_second[k];
        };
        channel(DEPTH, [v0.depth, v1.depth, v2.depth]);
        channel(INV_W, [v0.inv_w, v1.inv_w, v2.inv_w]);
        let attributes = v0.attributes.iter().zip(v1.attributes).zip(v2.attributes);
        for (k, ((&a0, &a1), &a2)) in attributes.enumerate() {
            let values = if perspective {
                [a0 * v0.inv_w, a1 * v1.inv_w, a2 * v2.inv_w]
            } else {
                [a0, a1, a2]
            };
            channel(FIRST_ATTRIBUTE + k, values);
        }
        Triangle {
            edges: weighing.map(|e| EdgeFunction::of(&e)),
            inverse_twice_area,
        }
    }
}

impl Rasterizer {
    /// A triangle's span on a row: the values at its first pixel centre from the exact
    /// barycentric weights there (`λ_i = E_i / 2A`, each edge function an exact integer, so
    /// every weight of a covered centre is in `[0, 1]`) as `v₀ + λ₁ (v₁ − v₀) + λ₂ (v₂ − v₀)`
    /// (a value equal at the three vertices comes out exactly), the step set up with the
    /// triangle; handed to `sink`: the depth first, and the rest only when the `sink` does not
    /// hide the span.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn triangle_span<S: SpanSink + ?Sized>(
        &mut self,
        triangle: &Triangle,
        row: Row,
        (x_start, x_end): (u32, u32),
        polygon: u32,
        winding: Winding,
        sink: &mut S,
    ) {
        let x = centre(i64::from(x_start));
        let weights = triangle.edges.map(|e| {
            let function = e.dx * (row.yc - e.ay) - e.dy * (x - e.ax);
            function as f64 * triangle.inverse_twice_area
        });
        if sink.may_hide() {
            let value = |k: usize| [self.base[k], self.to_first[k], self.to_second[k]];
            let depth = (weighted(value(DEPTH), weights), self.step[DEPTH]);
            if sink.hides(row.y, (x_start, x_end), depth) {
                return;
            }
        }
        let sources = [&self.base[..], &self.to_first, &self.to_second];
        with_channel_count!(self.channels, |c| weigh(&mut self.start[..c], sources, weights));
        sink.span(&self.stepped_span(row, (x_start, x_end), polygon, winding));
    }
}

/// `start = base + first · to_first + second · to_second`, channel by channel (slices of one
/// length, none overlapping `start`: the loop needs no test of where they lie).
#[inline(always)]
fn weigh(start: &mut [f64], [base, to_first, to_second]: [&[f64]; 3], weights: [f64; 2]) {
    let n = start.len();
    let (base, to_first, to_second) = (&base[..n], &to_first[..n], &to_second[..n]);
    for k in 0..n {
        start[k] = weighted([base[k], to_first[k], to_second[k]], weights);
    }
}

/// One channel of [`weigh`]: `base + first · to_first + second · to_second`.
#[inline(always)]
fn weighted([base, to_first, to_second]: [f64; 3], [first, second]: [f64; 2]) -> f64 {
    base + first * to_first + second * to_second
}

/// The exact covered columns `x_start..x_end` on a row of a target `width` columns wide:
/// from its two `sides` when known ([`between`]), else the intersection of every edge's
/// bound and the target; `None` when empty. Inlined into each sink's row loop (it is the
/// per-row inner step; with several sink types the compiler would otherwise keep it a call).
#[inline(always)]
fn row_columns<const N: usize>(
    setup: &Setup<N>,
    sides: Sides<'_>,
    row: Row,
    width: i64,
) -> Option<(u32, u32)> {
    if let Some((left, right)) = sides {
        return between(left, right, row, width);
    }
    let (mut first, mut end) = (0_i64, width);
    for edge in setup.edges() {
        match edge.columns(row.yc) {
            Columns::All => {}
            Columns::None => return None,
            Columns::From(x) => first = first.max(x),
            Columns::Until(x) => end = end.min(x),
        }
    }
    covered(first, end)
}

/// [`row_columns`] on a row strictly between two vertex heights, from the two edges bounding
/// it there (`slabs.rs`: every other edge passes the centres they pass).
#[inline(always)]
fn between(left: &Edge, right: &Edge, row: Row, width: i64) -> Option<(u32, u32)> {
    let first = left.first_passing(row.yc).max(0);
    covered(first, right.end_passing(row.yc).min(width))
}

/// Columns `first..end` of the target (`0 ≤ first`, `end ≤ width`); `None` when empty.
#[inline(always)]
fn covered(first: i64, end: i64) -> Option<(u32, u32)> {
    // 0 ≤ first < end ≤ width ≤ 16384: the casts are exact.
    (first < end).then_some((first as u32, end as u32))
}

/// An edge through the row satisfying `side`; the first edge if (impossibly) none does.
#[inline(always)]
fn find_edge<const N: usize>(setup: &Setup<N>, row: Row, side: impl Fn(&Edge) -> bool) -> Edge {
    let edges = setup.edges();
    let found = edges.iter().find(|e| side(e) && e.spans_row(row.yc));
    *found.unwrap_or(&edges[0])
}

/// Where the row's centre line `yc` crosses the edge: its parameter along the edge,
/// `t = (y_c − a_y) / (b_y − a_y)` (0 on a horizontal edge), and its x (subpixel).
#[inline(always)]
fn crossing(edge: &Edge, yc: i64) -> (f64, f64) {
    let t = if edge.dy != 0 {
        (yc - edge.a.y) as f64 / edge.dy as f64
    } else {
        0.0
    };
    (t, edge.a.x as f64 + t * edge.dx as f64)
}

/// Values at the edge's point of parameter `t` ([`crossing`]) into `out`: linear in y along
/// the edge, `v = v_a + t (v_b − v_a)`.
#[inline(always)]
fn edge_point(values: &[f64], channels: usize, edge: &Edge, t: f64, out: &mut [f64]) {
    let of = |source: usize| &values[source * channels..(source + 1) * channels];
    lerp_into(out, of(edge.a.source), of(edge.b.source), t);
}

fn not_convex() -> Error {
    Error::input(
        "polygon",
        "is not convex after snapping to 1/256 pixel (concave, self-intersecting or doubling back); \
         split it into triangles",
    )
}

impl Drawn {
    /// Nothing drawn: a degenerate polygon.
    pub const NOTHING: Drawn = Drawn {
        winding: None,
        spans: 0,
        pixels: 0,
    };
}

#[cfg(test)]
mod tests;
