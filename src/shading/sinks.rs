//! The sinks: [`ColourSink`] writes a constant or interpolated colour (flat, Gouraud);
//! [`SurfaceSink`] records the interpolated normal and position per pixel (Phong), which are
//! lit afterwards, once per visible pixel.

use crate::framebuffer::Framebuffer;
use crate::math::Rgb;
use crate::raster::{Span, SpanScratch, SpanSink};

/// Writes colours behind the depth test: `constant` when set (flat), else the span's first
/// three attributes (Gouraud's interpolated colour).
pub struct ColourSink<'a> {
    pub framebuffer: &'a mut Framebuffer,
    pub constant: Option<Rgb<f64>>,
    pub scratch: SpanScratch,
    pub fragments: u64,
}

impl<'a> ColourSink<'a> {
    pub fn new(framebuffer: &'a mut Framebuffer) -> Self {
        ColourSink {
            framebuffer,
            constant: None,
            scratch: SpanScratch::new(),
            fragments: 0,
        }
    }
}

impl SpanSink for ColourSink<'_> {
    fn span(&mut self, span: &Span<'_>) {
        let fb = &mut *self.framebuffer;
        let constant = self.constant;
        let mut fragments = 0;
        span.for_each_pixel(&mut self.scratch, |pixel, attributes| {
            if fb.depth.test_and_set(pixel.x, pixel.y, pixel.depth) {
                let i = fb.index(pixel.x, pixel.y);
                fb.colour[i] =
                    constant.unwrap_or_else(|| Rgb::new(attributes[0], attributes[1], attributes[2]));
                fb.polygons.set(pixel.x, pixel.y, span.polygon);
                fragments += 1;
            }
        });
        self.fragments += fragments;
    }
}

/// Per pixel: the interpolated (not yet renormalized) normal and the position, and the
/// object the pixel belongs to; filled by [`SurfaceSink`], lit by the renderer.
#[derive(Clone, Debug)]
pub struct Surfaces {
    pub normal: Vec<[f64; 3]>,
    pub position: Vec<[f64; 3]>,
    pub object: Vec<u32>,
}

impl Surfaces {
    pub fn new(pixels: usize) -> Self {
        Surfaces {
            normal: vec![[0.0; 3]; pixels],
            position: vec![[0.0; 3]; pixels],
            object: vec![u32::MAX; pixels],
        }
    }
}

/// Records attributes `[nx, ny, nz, px, py, pz]` behind the depth test.
pub struct SurfaceSink<'a> {
    pub framebuffer: &'a mut Framebuffer,
    pub surfaces: &'a mut Surfaces,
    pub object: u32,
    pub scratch: SpanScratch,
    pub fragments: u64,
}

impl SpanSink for SurfaceSink<'_> {
    fn span(&mut self, span: &Span<'_>) {
        let (fb, surfaces, object) = (&mut *self.framebuffer, &mut *self.surfaces, self.object);
        let mut fragments = 0;
        span.for_each_pixel(&mut self.scratch, |pixel, a| {
            if fb.depth.test_and_set(pixel.x, pixel.y, pixel.depth) {
                let i = fb.index(pixel.x, pixel.y);
                surfaces.normal[i] = [a[0], a[1], a[2]];
                surfaces.position[i] = [a[3], a[4], a[5]];
                surfaces.object[i] = object;
                fb.polygons.set(pixel.x, pixel.y, span.polygon);
                fragments += 1;
            }
        });
        self.fragments += fragments;
    }
}
