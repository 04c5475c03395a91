//! A criterion-free micro-measurement (ignored by default):
//! `cargo test --test raster measure -- --ignored --nocapture`.

use shadelab::raster::{DepthBuffer, Interpolation, Rasterizer, Span, SpanScratch, SpanSink, Target, Vertex};
use std::time::Instant;

/// Depth test plus a colour write: the work a Gouraud sink does besides lighting.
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

#[test]
#[ignore = "timing, run on demand"]
fn measure_scanline_throughput_on_a_grid_of_small_triangles() {
    let target = Target::new(1024, 1024).unwrap();
    for mode in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
        let mut sink = DepthColour {
            depth: DepthBuffer::new(target),
            colour: vec![[0.0; 3]; target.pixel_count()],
            scratch: SpanScratch::new(),
        };
        let mut raster = Rasterizer::new(target, mode);
        let attributes = [
            [1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
        ];
        let (cell, n) = (8.0, 128);
        let start = Instant::now();
        let (mut triangles, mut pixels) = (0u64, 0u64);
        for j in 0..n {
            for i in 0..n {
                let (x, y) = (i as f64 * cell + 0.3, j as f64 * cell + 0.7);
                let v = |dx: f64, dy: f64, k: usize| {
                    Vertex::new(x + dx, y + dy, 0.5, &attributes[k]).with_inv_w(1.0 + dx / 64.0)
                };
                for tri in [
                    [v(0.0, 0.0, 0), v(cell, 0.0, 1), v(cell, cell, 2)],
                    [v(0.0, 0.0, 0), v(cell, cell, 2), v(0.0, cell, 1)],
                ] {
                    pixels += raster.draw_polygon(&tri, 0, &mut sink).unwrap().pixels;
                    triangles += 1;
                }
            }
        }
        let secs = start.elapsed().as_secs_f64();
        eprintln!(
            "{mode:?}: {triangles} triangles, {pixels} pixels (6 attributes) in {:.1} ms: {:.2} Mtri/s, {:.1} Mpix/s",
            secs * 1e3,
            triangles as f64 / secs / 1e6,
            pixels as f64 / secs / 1e6
        );
    }
}
