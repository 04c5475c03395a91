//! One band of scanlines: every polygon's spans on those rows through the depth test, then
//! (Phong) one lighting evaluation per visible pixel of the band. Bands are independent, so
//! they run in parallel, and a pixel sees the polygons in the same order whatever the bands:
//! the image does not depend on the number of bands or threads.
//!
//! In: the [`Geometry`] chunks, the band's rows `y0..y1` and its slices of the colour, depth
//! and polygon-id buffers, a lighting [`Kernel`]. Out: the slices written, the band's counts.
//! Invariant: the span loops step attributes by forward differences (`a += Δa` per pixel, in
//! the lighting's precision `T`) and allocate nothing; depth is `z₀ + i·Δz` in f64, exactly as
//! the rasterizer defines it.

use super::geometry::{Geometry, Paint};
use super::kernel::{Kernel, to_vec};
use crate::math::{Real, Rgb, Vector3, try_normalize};
use crate::raster::{Interpolation, PolygonIdBuffer, Rasterizer, Span, SpanSink, Target, Vertex};
use glam::DVec3;

/// What one band did.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BandCounts {
    pub fragments: u64,
    pub evaluations: u64,
    pub degenerate: u64,
    pub covered: u64,
}

/// The band's slices of the framebuffer, row-major, `width` pixels a row from row `y0`.
pub(crate) struct BandBuffers<'b> {
    pub y0: u32,
    pub y1: u32,
    pub colour: &'b mut [Rgb<f64>],
    pub depth: &'b mut [f64],
    pub ids: &'b mut [u32],
}

impl BandBuffers<'_> {
    /// Clears the band: the background, depth +∞, no polygon.
    pub fn clear(&mut self, background: Rgb<f64>) {
        self.colour.fill(background);
        self.depth.fill(crate::raster::DepthBuffer::CLEAR);
        self.ids.fill(PolygonIdBuffer::NONE);
    }
}

/// Per pixel of a band (Phong): the interpolated normal and position, the object.
struct Surfaces<T: Real> {
    normal: Vec<[T; 3]>,
    position: Vec<[T; 3]>,
    object: Vec<u32>,
}

struct BandSink<'s, 'b, T: Real> {
    width: usize,
    buffers: &'s mut BandBuffers<'b>,
    surfaces: &'s mut Surfaces<T>,
    paint: Paint,
    fragments: u64,
}

/// Walks a span's pixels: calls `f(i, attributes)` for each pixel that passes the depth test
/// "less" (and stores its depth). Attributes step by forward differences in `T`; in
/// perspective-correct mode the stepped values are `a · w⁻¹` and are divided by `w⁻¹`
/// (`z₀ + i·Δ`, clamped to the vertices' range, as [`Span::attributes_at`]).
#[inline(always)]
fn walk<T: Real, const K: usize, const PERSPECTIVE: bool>(
    span: &Span<'_>,
    depth: &mut [f64],
    mut f: impl FnMut(usize, [T; K]),
) -> u64 {
    let (z0, dz) = (span.depth(), span.depth_step());
    let (w0, dw) = (span.inv_w(), span.inv_w_step());
    let [low, high] = span.inv_w_range;
    let mut q: [T; K] = std::array::from_fn(|k| T::from_f64(span.linear_attributes()[k]));
    let dq: [T; K] = std::array::from_fn(|k| T::from_f64(span.linear_attribute_steps()[k]));
    let mut fragments = 0;
    for (i, d) in depth.iter_mut().enumerate() {
        // z = z₀ + i Δz
        let z = z0 + i as f64 * dz;
        if z < *d {
            *d = z;
            let a = if PERSPECTIVE {
                // a = (a·w⁻¹) / w⁻¹
                let w = T::from_f64((w0 + i as f64 * dw).min(high).max(low).max(f64::MIN_POSITIVE));
                q.map(|v| v / w)
            } else {
                q
            };
            f(i, a);
            fragments += 1;
        }
        // a ← a + Δa
        for k in 0..K {
            q[k] += dq[k];
        }
    }
    fragments
}

fn walk_any<T: Real, const K: usize>(
    span: &Span<'_>,
    depth: &mut [f64],
    f: impl FnMut(usize, [T; K]),
) -> u64 {
    match span.interpolation {
        Interpolation::ScreenLinear => walk::<T, K, false>(span, depth, f),
        Interpolation::PerspectiveCorrect => walk::<T, K, true>(span, depth, f),
    }
}

impl<T: Real> SpanSink for BandSink<'_, '_, T> {
    fn span(&mut self, span: &Span<'_>) {
        let row = (span.y - self.buffers.y0) as usize * self.width;
        let range = row + span.x_start as usize..row + span.x_end as usize;
        let (colour, ids) = (
            &mut self.buffers.colour[range.clone()],
            &mut self.buffers.ids[range.clone()],
        );
        let depth = &mut self.buffers.depth[range.clone()];
        let polygon = span.polygon;
        self.fragments += match self.paint {
            Paint::Colour(c) => walk_any::<T, 0>(span, depth, |i, _| {
                colour[i] = c;
                ids[i] = polygon;
            }),
            Paint::Interpolated => walk_any::<T, 3>(span, depth, |i, a| {
                colour[i] = Rgb::new(a[0].to_f64(), a[1].to_f64(), a[2].to_f64());
                ids[i] = polygon;
            }),
            Paint::Surface(object) => {
                let s = &mut *self.surfaces;
                let (normal, position, objects) = (
                    &mut s.normal[range.clone()],
                    &mut s.position[range.clone()],
                    &mut s.object[range],
                );
                walk_any::<T, 6>(span, depth, |i, a| {
                    normal[i] = [a[0], a[1], a[2]];
                    position[i] = [a[3], a[4], a[5]];
                    objects[i] = object;
                    ids[i] = polygon;
                })
            }
        };
    }
}

/// Rasterizes every polygon on the band's rows, then lights its Phong pixels.
#[allow(clippy::too_many_arguments)]
pub(crate) fn band<T: Real, K: Kernel<T>>(
    kernel: &K,
    geometry: &[Geometry],
    face_normals: &[Option<DVec3>],
    target: Target,
    interpolation: Interpolation,
    phong: bool,
    mut buffers: BandBuffers<'_>,
) -> crate::Result<BandCounts> {
    let width = target.width() as usize;
    let pixels = buffers.colour.len();
    let mut rasterizer = Rasterizer::new(target, interpolation);
    rasterizer.set_rows(buffers.y0, buffers.y1);
    let zero = [T::ZERO; 3];
    let size = if phong { pixels } else { 0 };
    let mut surfaces = Surfaces {
        normal: vec![zero; size],
        position: vec![zero; size],
        object: vec![u32::MAX; size],
    };
    let (top, bottom) = (f64::from(buffers.y0) - 1.0, f64::from(buffers.y1) + 1.0);
    let mut sink = BandSink {
        width,
        buffers: &mut buffers,
        surfaces: &mut surfaces,
        paint: Paint::Interpolated,
        fragments: 0,
    };
    let mut vertices: Vec<Vertex<'_>> = Vec::new();
    for g in geometry {
        for polygon in &g.polygons {
            if polygon.y_max < top || polygon.y_min > bottom {
                continue;
            }
            g.vertices_of(polygon, &mut vertices);
            sink.paint = polygon.paint;
            if polygon.fan {
                for i in 1..vertices.len() - 1 {
                    let triangle = [vertices[0], vertices[i], vertices[i + 1]];
                    rasterizer.draw_polygon(&triangle, polygon.id, &mut sink)?;
                }
            } else {
                rasterizer.draw_polygon(&vertices, polygon.id, &mut sink)?;
            }
        }
    }
    let mut counts = BandCounts {
        fragments: sink.fragments,
        ..BandCounts::default()
    };
    if phong {
        light_surfaces(kernel, &surfaces, face_normals, &mut buffers, &mut counts);
    }
    counts.covered = buffers
        .ids
        .iter()
        .filter(|&&id| id != PolygonIdBuffer::NONE)
        .count() as u64;
    Ok(counts)
}

/// Phong's second pass: each visible pixel's normal renormalized and lit, once.
fn light_surfaces<T: Real, K: Kernel<T>>(
    kernel: &K,
    surfaces: &Surfaces<T>,
    face_normals: &[Option<DVec3>],
    buffers: &mut BandBuffers<'_>,
    counts: &mut BandCounts,
) {
    let v = |a: [T; 3]| T::Vec3::new(a[0], a[1], a[2]);
    for (i, &object) in surfaces.object.iter().enumerate() {
        if object == u32::MAX {
            continue;
        }
        let normal = v(surfaces.normal[i]);
        let normal = if try_normalize(normal).is_some() {
            normal
        } else {
            // The interpolated normals cancel: fall back to the polygon's face normal.
            let face = face_normals.get(buffers.ids[i] as usize).copied().flatten();
            to_vec::<T>(face.unwrap_or(DVec3::Z))
        };
        counts.evaluations += 1;
        let object = object as usize;
        let c = kernel
            .shade(object, v(surfaces.position[i]), normal)
            .unwrap_or_else(|| {
                counts.degenerate += 1;
                kernel.ambient(object)
            });
        buffers.colour[i] = c.to_f64();
    }
}
