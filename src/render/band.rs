//! One band of scanlines: every polygon's spans on those rows through the depth test, then
//! (Phong) one lighting evaluation per visible pixel of the band, eight pixels of an object
//! at a time, then the background into the pixels nothing covered. Bands are independent, so
//! they run in parallel, and a pixel sees the polygons in the same order whatever the bands:
//! the image does not depend on the number of bands or threads.
//!
//! In: the [`Geometry`] chunks, the band's rows `y0..y1` and its slices of the colour, depth
//! (cleared) and polygon-id (cleared) buffers, a lighting [`Kernel`]. Out: the slices
//! written (every colour: the colour buffer is not cleared beforehand), the band's counts.
//! Invariant: the span loops step attributes by forward differences (`a += Δa` per pixel, in
//! the lighting's precision `T`) and allocate nothing; depth is `z₀ + i·Δz` in f64, exactly as
//! the rasterizer defines it.

use super::geometry::{Geometry, Paint};
use super::kernel::{Kernel, LANES, Lanes};
use crate::math::{Real, Rgb, Vector3, try_normalize};
use crate::raster::{FillRule, Interpolation, PolygonIdBuffer, Rasterizer, Span, SpanSink, Target, Vertex};
use glam::DVec3;
use std::any::Any;
use std::cell::RefCell;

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

/// Per pixel of a band (Phong): the interpolated normal and position, the object. Valid
/// only where the band's polygon id is not `NONE` (written with it); never cleared.
struct Surfaces<T: Real> {
    normal: Vec<[T; 3]>,
    position: Vec<[T; 3]>,
    object: Vec<u32>,
}

impl<T: Real> Surfaces<T> {
    /// Room for `pixels` pixels (grows only; the contents are stale until written).
    fn reserve(&mut self, pixels: usize) {
        if self.normal.len() < pixels {
            fn grow<V: Copy>(v: &mut Vec<V>, pixels: usize, value: V) {
                *v = Vec::with_capacity(pixels);
                crate::raster::advise_huge_pages(v);
                v.resize(pixels, value);
            }
            grow(&mut self.normal, pixels, [T::ZERO; 3]);
            grow(&mut self.position, pixels, [T::ZERO; 3]);
            grow(&mut self.object, pixels, 0);
        }
    }
}

/// Runs `f` with this thread's Phong surface buffers for `pixels` pixels: kept from one
/// band to the next, so a frame neither allocates nor faults in fresh pages for them (a
/// band's worth per rendering thread stays allocated, one set per precision).
fn with_surfaces<T: Real, R>(pixels: usize, f: impl FnOnce(&mut Surfaces<T>) -> R) -> R {
    thread_local! {
        static CACHE: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
    }
    let cached = CACHE.with(|cache| {
        let mut cache = cache.borrow_mut();
        let found = cache.iter().position(|b| b.is::<Surfaces<T>>());
        found.map(|i| cache.swap_remove(i))
    });
    let mut surfaces: Box<Surfaces<T>> = cached.and_then(|b| b.downcast().ok()).unwrap_or_else(|| {
        Box::new(Surfaces {
            normal: Vec::new(),
            position: Vec::new(),
            object: Vec::new(),
        })
    });
    surfaces.reserve(pixels);
    let result = f(&mut surfaces);
    CACHE.with(|cache| cache.borrow_mut().push(surfaces));
    result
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

/// Rasterizes every polygon on the band's rows, then lights its Phong pixels and paints the
/// background into the pixels nothing covered.
#[allow(clippy::too_many_arguments)]
pub(crate) fn band<T: Real, K: Kernel<T>>(
    kernel: &K,
    geometry: &[Geometry],
    face_normals: &[Option<DVec3>],
    target: Target,
    interpolation: Interpolation,
    fill_rule: FillRule,
    phong: bool,
    background: Rgb<f64>,
    mut buffers: BandBuffers<'_>,
) -> crate::Result<BandCounts> {
    let pixels = buffers.colour.len();
    with_surfaces::<T, _>(if phong { pixels } else { 0 }, |surfaces| {
        let raster = Rasterizer::new(target, interpolation).with_fill_rule(fill_rule);
        let fragments = rasterize::<T>(geometry, raster, &mut buffers, surfaces)?;
        let mut counts = BandCounts {
            fragments,
            ..BandCounts::default()
        };
        if phong {
            light_surfaces(kernel, surfaces, face_normals, &mut buffers, &mut counts);
        }
        counts.covered = finish(&mut buffers, background);
        Ok(counts)
    })
}

/// Every polygon's spans on the band's rows through the depth test; the fragments written.
fn rasterize<T: Real>(
    geometry: &[Geometry],
    mut rasterizer: Rasterizer,
    buffers: &mut BandBuffers<'_>,
    surfaces: &mut Surfaces<T>,
) -> crate::Result<u64> {
    let target = rasterizer.target();
    rasterizer.set_rows(buffers.y0, buffers.y1);
    let (top, bottom) = (f64::from(buffers.y0) - 1.0, f64::from(buffers.y1) + 1.0);
    let mut sink = BandSink {
        width: target.width() as usize,
        buffers,
        surfaces,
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
    Ok(sink.fragments)
}

/// The background into every pixel no polygon covered; returns how many were covered.
fn finish(buffers: &mut BandBuffers<'_>, background: Rgb<f64>) -> u64 {
    let mut covered = 0;
    for (colour, &id) in buffers.colour.iter_mut().zip(buffers.ids.iter()) {
        if id == PolygonIdBuffer::NONE {
            *colour = background;
        } else {
            covered += 1;
        }
    }
    covered
}

/// Phong's second pass: each visible pixel's normal renormalized and lit, once. Runs of
/// [`LANES`] pixels of one object are lit together ([`Kernel::shade_lanes`], vectorized);
/// a pixel the lanes could not light, and the rest, go one by one ([`light_pixel`]): the
/// same colours either way.
fn light_surfaces<T: Real, K: Kernel<T>>(
    kernel: &K,
    surfaces: &Surfaces<T>,
    face_normals: &[Option<DVec3>],
    buffers: &mut BandBuffers<'_>,
    counts: &mut BandCounts,
) {
    let pixels = buffers.ids.len();
    let mut start = 0;
    while start + LANES <= pixels {
        let block = start..start + LANES;
        start += LANES;
        let ids: &[u32; LANES] = buffers.ids[block.clone()].try_into().expect("LANES ids");
        let Some(first) = ids.iter().position(|&id| id != PolygonIdBuffer::NONE) else {
            continue;
        };
        let object = surfaces.object[block.start + first];
        let one_object =
            (0..LANES).all(|k| ids[k] == PolygonIdBuffer::NONE || surfaces.object[block.start + k] == object);
        if !one_object {
            for i in block {
                light_pixel(kernel, surfaces, face_normals, buffers, counts, i);
            }
            continue;
        }
        // Uncovered lanes hold stale surfaces: lit with the rest, their colours dropped.
        let p = Lanes::from_fn(|k| surfaces.position[block.start + k]);
        let n = Lanes::from_fn(|k| surfaces.normal[block.start + k]);
        let (colours, lit) = kernel.shade_lanes(object as usize, &p, &n);
        for k in 0..LANES {
            let i = block.start + k;
            if buffers.ids[i] == PolygonIdBuffer::NONE {
                continue;
            }
            if lit[k] {
                counts.evaluations += 1;
                buffers.colour[i] = colours[k].to_f64();
            } else {
                light_pixel(kernel, surfaces, face_normals, buffers, counts, i);
            }
        }
    }
    for i in start..pixels {
        light_pixel(kernel, surfaces, face_normals, buffers, counts, i);
    }
}

/// One pixel of Phong's second pass (nothing where no polygon covers it).
fn light_pixel<T: Real, K: Kernel<T>>(
    kernel: &K,
    surfaces: &Surfaces<T>,
    face_normals: &[Option<DVec3>],
    buffers: &mut BandBuffers<'_>,
    counts: &mut BandCounts,
    i: usize,
) {
    let id = buffers.ids[i];
    if id == PolygonIdBuffer::NONE {
        return;
    }
    let v = |a: [T; 3]| T::Vec3::new(a[0], a[1], a[2]);
    let (object, position) = (surfaces.object[i] as usize, v(surfaces.position[i]));
    let normal = v(surfaces.normal[i]);
    counts.evaluations += 1;
    let normal = if try_normalize(normal).is_some() {
        normal
    } else {
        // The interpolated normals cancel: fall back to the polygon's face normal.
        let face = face_normals.get(id as usize).copied().flatten();
        T::Vec3::from_f64(face.unwrap_or(DVec3::Z))
    };
    let c = kernel.shade(object, position, normal).unwrap_or_else(|| {
        counts.degenerate += 1;
        kernel.ambient(object)
    });
    buffers.colour[i] = c.to_f64();
}
