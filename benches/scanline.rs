//! The scanline rasterizer alone: a 1024 × 1024 target tiled with 32768 small triangles
//! (8-pixel cells, six attributes), drawn into a depth test plus a colour write, the work a
//! Gouraud sink does besides lighting; screen-linear and perspective-correct. Throughput in
//! triangles per second (the depth buffer is cleared in every iteration, as a frame does).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use shadelab::raster::{DepthBuffer, Interpolation, Rasterizer, Span, SpanScratch, SpanSink, Target, Vertex};

/// Depth test plus a colour write.
struct DepthColour {
    depth: DepthBuffer,
    colour: Vec<[f64; 3]>,
    scratch: SpanScratch,
}

impl SpanSink for DepthColour {
    fn span(&mut self, span: &Span<'_>) {
        let (depth, colour) = (&mut self.depth, &mut self.colour);
        let width = depth.target().width() as usize;
        span.for_each_pixel(&mut self.scratch, |p, a| {
            if depth.test_and_set(p.x, p.y, p.depth) {
                colour[p.y as usize * width + p.x as usize] = [a[0], a[1], a[2]];
            }
        });
    }
}

/// The six attributes of a triangle's three corners.
static ATTRIBUTES: [[f64; 6]; 3] = [
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    [0.0, 1.0, 0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
];

const CELL: f64 = 8.0;
const CELLS: usize = 128;

/// Two triangles per cell of a `CELLS × CELLS` grid, slightly off the pixel grid, with a
/// varying 1/w so that perspective-correct division has work to do.
fn triangles() -> Vec<[Vertex<'static>; 3]> {
    let mut out = Vec::with_capacity(2 * CELLS * CELLS);
    for j in 0..CELLS {
        for i in 0..CELLS {
            let (x, y) = (i as f64 * CELL + 0.3, j as f64 * CELL + 0.7);
            let v = |dx: f64, dy: f64, k: usize| {
                Vertex::new(x + dx, y + dy, 0.5, &ATTRIBUTES[k]).with_inv_w(1.0 + dx / 64.0)
            };
            out.push([v(0.0, 0.0, 0), v(CELL, 0.0, 1), v(CELL, CELL, 2)]);
            out.push([v(0.0, 0.0, 0), v(CELL, CELL, 2), v(0.0, CELL, 1)]);
        }
    }
    out
}

fn scanline(c: &mut Criterion) {
    let target = Target::new(1024, 1024).unwrap();
    let triangles = triangles();
    let mut group = c.benchmark_group("scanline_1024");
    group.sample_size(20);
    group.throughput(Throughput::Elements(triangles.len() as u64));
    for mode in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
        let mut sink = DepthColour {
            depth: DepthBuffer::new(target),
            colour: vec![[0.0; 3]; target.pixel_count()],
            scratch: SpanScratch::new(),
        };
        let mut raster = Rasterizer::new(target, mode);
        group.bench_function(BenchmarkId::new("small_triangles", mode.name()), |b| {
            b.iter(|| {
                sink.depth.clear();
                let mut pixels = 0u64;
                for tri in &triangles {
                    pixels += raster.draw_polygon(tri, 0, &mut sink).unwrap().pixels;
                }
                pixels
            })
        });
    }
    group.finish();
}

criterion_group!(benches, scanline);
criterion_main!(benches);
