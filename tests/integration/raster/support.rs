//! Shared helpers: capture sinks for both rasterizers, polygon generators, transforms.

#![allow(dead_code)]

use proptest::prelude::*;
use shadelab::raster::{
    BarycentricRasterizer, Interpolation, Rasterizer, Span, SpanScratch, SpanSink, Target, TriangleSetup,
    Vertex,
};

/// Side of the square test target.
pub const SIZE: u32 = 64;

pub fn target() -> Target {
    Target::new(SIZE, SIZE).unwrap()
}

pub use crate::common::config;

/// Everything drawn into a target: per pixel how often, and the last depth and attributes.
#[derive(Clone, Debug)]
pub struct Frame {
    pub count: Vec<u32>,
    pub id: Vec<u32>,
    pub depth: Vec<f64>,
    pub attributes: Vec<f64>,
    pub k: usize,
    scratch: SpanScratch,
}

impl Frame {
    pub fn new(k: usize) -> Self {
        let n = (SIZE * SIZE) as usize;
        Frame {
            count: vec![0; n],
            id: vec![u32::MAX; n],
            depth: vec![f64::NAN; n],
            attributes: vec![f64::NAN; n * k],
            k,
            scratch: SpanScratch::new(),
        }
    }

    fn record(&mut self, x: u32, y: u32, id: u32, depth: f64, attributes: &[f64]) {
        let i = (y * SIZE + x) as usize;
        self.count[i] += 1;
        self.id[i] = id;
        self.depth[i] = depth;
        self.attributes[i * self.k..(i + 1) * self.k].copy_from_slice(attributes);
    }

    pub fn at(&self, x: u32, y: u32) -> Option<(f64, &[f64])> {
        let i = (y * SIZE + x) as usize;
        (self.count[i] > 0).then(|| (self.depth[i], &self.attributes[i * self.k..(i + 1) * self.k]))
    }

    pub fn covered(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        (0..SIZE * SIZE)
            .filter(|&i| self.count[i as usize] > 0)
            .map(|i| (i % SIZE, i / SIZE))
    }

    pub fn pixel_count(&self) -> usize {
        self.count.iter().filter(|&&c| c > 0).count()
    }
}

impl SpanSink for Frame {
    fn span(&mut self, span: &Span<'_>) {
        let mut scratch = std::mem::take(&mut self.scratch);
        span.for_each_pixel(&mut scratch, |p, a| {
            self.record(p.x, p.y, span.polygon, p.depth, a)
        });
        self.scratch = scratch;
    }
}

/// A polygon as owned data: positions, depth, inv_w and attributes per vertex.
#[derive(Clone, Debug)]
pub struct Poly {
    pub points: Vec<(f64, f64)>,
    pub depth: Vec<f64>,
    pub inv_w: Vec<f64>,
    pub attributes: Vec<Vec<f64>>,
}

impl Poly {
    /// Positions only: depth 0.5, inv_w 1, no attributes.
    pub fn bare(points: Vec<(f64, f64)>) -> Self {
        let n = points.len();
        Poly {
            points,
            depth: vec![0.5; n],
            inv_w: vec![1.0; n],
            attributes: vec![Vec::new(); n],
        }
    }

    pub fn vertices(&self) -> Vec<Vertex<'_>> {
        (0..self.points.len())
            .map(|i| Vertex {
                x: self.points[i].0,
                y: self.points[i].1,
                depth: self.depth[i],
                inv_w: self.inv_w[i],
                attributes: &self.attributes[i],
            })
            .collect()
    }

    pub fn k(&self) -> usize {
        self.attributes.first().map_or(0, Vec::len)
    }
}

/// Draws every polygon (id = index) with the scanline rasterizer.
pub fn scanline(polys: &[Poly], mode: Interpolation) -> Frame {
    scanline_with(polys, mode, TriangleSetup::default())
}

/// Draws polygons (id = index) with the scanline rasterizer, triangles set up by `setup`.
pub fn scanline_with(polys: &[Poly], mode: Interpolation, setup: TriangleSetup) -> Frame {
    let mut raster = Rasterizer::new(target(), mode).with_triangle_setup(setup);
    let mut frame = Frame::new(polys.first().map_or(0, Poly::k));
    for (id, p) in polys.iter().enumerate() {
        raster.draw_polygon(&p.vertices(), id as u32, &mut frame).unwrap();
    }
    frame
}

/// Draws triangles (id = index) with the barycentric rasterizer.
pub fn barycentric(tris: &[Poly], mode: Interpolation) -> Frame {
    let mut raster = BarycentricRasterizer::new(target(), mode);
    let mut frame = Frame::new(tris.first().map_or(0, Poly::k));
    for (id, t) in tris.iter().enumerate() {
        let vs = t.vertices();
        let vs: [Vertex<'_>; 3] = [vs[0], vs[1], vs[2]];
        raster
            .draw_triangle(&vs, |p, a| frame.record(p.x, p.y, id as u32, p.depth, a))
            .unwrap();
    }
    frame
}

/// Largest |a − b| over pixels both cover (depth and attributes); `None` if coverage differs.
pub fn max_difference(a: &Frame, b: &Frame) -> Option<f64> {
    if a.count != b.count {
        return None;
    }
    let mut worst: f64 = 0.0;
    for (x, y) in a.covered() {
        let ((da, aa), (db, ab)) = (a.at(x, y).unwrap(), b.at(x, y).unwrap());
        worst = worst.max((da - db).abs());
        for (u, v) in aa.iter().zip(ab) {
            worst = worst.max((u - v).abs());
        }
    }
    Some(worst)
}

/// Rotates `p` by `theta` radians about `c`, then translates by `t`.
pub fn transform(p: (f64, f64), c: (f64, f64), theta: f64, t: (f64, f64)) -> (f64, f64) {
    let (s, co) = theta.sin_cos();
    let (dx, dy) = (p.0 - c.0, p.1 - c.1);
    (c.0 + co * dx - s * dy + t.0, c.1 + s * dx + co * dy + t.1)
}

/// A random position in and somewhat around the target.
pub fn coord() -> impl Strategy<Value = f64> {
    -8.0..(SIZE as f64 + 8.0)
}

/// A grid step to round positions to (0: none). Positions on a coarse grid put pixel centres
/// exactly on edges often, which is where the top-left rule decides.
pub fn quantum() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(0.25), Just(0.5), Just(1.0)]
}

/// `p` rounded to multiples of `q` (unchanged for `q = 0`).
pub fn quantize(p: (f64, f64), q: f64) -> (f64, f64) {
    if q == 0.0 {
        p
    } else {
        ((p.0 / q).round() * q, (p.1 / q).round() * q)
    }
}

/// A random triangle with depth, inv_w and `k` attributes per vertex, its positions often on
/// a coarse grid.
pub fn triangle(k: usize) -> impl Strategy<Value = Poly> {
    let vertex = (
        (coord(), coord()),
        0.0..1.0,
        0.1..4.0,
        prop::collection::vec(-1.0..1.0, k),
    );
    (prop::array::uniform3(vertex), quantum()).prop_map(|(vs, q)| Poly {
        points: vs.iter().map(|v| quantize(v.0, q)).collect(),
        depth: vs.iter().map(|v| v.1).collect(),
        inv_w: vs.iter().map(|v| v.2).collect(),
        attributes: vs.iter().map(|v| v.3.clone()).collect(),
    })
}

/// A random convex polygon: `n` points round an ellipse, angles evenly spaced plus jitter.
pub fn convex_points(max_n: usize) -> impl Strategy<Value = Vec<(f64, f64)>> {
    (
        3..=max_n,
        8.0..28.0f64,
        8.0..28.0f64,
        0.0..6.3f64,
        20.0..44.0f64,
        20.0..44.0f64,
    )
        .prop_flat_map(|(n, rx, ry, phase, cx, cy)| {
            prop::collection::vec(-0.3..0.3f64, n).prop_map(move |jitter| {
                let gap = std::f64::consts::TAU / n as f64;
                (0..n)
                    .map(|i| {
                        let a = phase + gap * (i as f64 + jitter[i]);
                        (cx + rx * a.cos(), cy + ry * a.sin())
                    })
                    .collect()
            })
        })
}

/// The fan of triangles `(0, i, i + 1)` of a polygon, carrying its vertex data.
pub fn fan(p: &Poly) -> Vec<Poly> {
    (1..p.points.len() - 1)
        .map(|i| Poly {
            points: vec![p.points[0], p.points[i], p.points[i + 1]],
            depth: vec![p.depth[0], p.depth[i], p.depth[i + 1]],
            inv_w: vec![p.inv_w[0], p.inv_w[i], p.inv_w[i + 1]],
            attributes: vec![
                p.attributes[0].clone(),
                p.attributes[i].clone(),
                p.attributes[i + 1].clone(),
            ],
        })
        .collect()
}
