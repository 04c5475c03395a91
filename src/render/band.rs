//! Bands of scanlines: the frame cut into bands of rows, each drawn on its own: the polygons
//! binned to it (in order), their spans on its rows through the shading model's sink, then
//! the model's [`finish`](Model::finish) (Phong lights the band's visible pixels), then the
//! band resolved into the output (`output.rs`: the background where nothing covered; for an
//! 8-bit picture, encoded and quantized; flat's pixels by polygon id). Bands are independent,
//! so they run in parallel, and a pixel sees the polygons in the same order whatever the
//! bands: the image does not depend on the number of bands or threads.
//!
//! In: the [`Geometry`] chunks, the output, a model and its lighting [`Kernel`]. Out: every
//! pixel of the band written, the band's counts.
//!
//! A band is small enough to stay in a core's L2 cache (its buffers at most [`BAND_BYTES`],
//! so a model that records more per pixel draws shorter bands, unless the options ask for a
//! band count): its depth, its record (Phong's surfaces) and, for a picture, its linear
//! colours are the rendering thread's own, reused from band to band.

use super::draw::Stages;
use super::geometry::{Geometry, prefetch};
use super::output::{BAND_BYTES_PER_PIXEL, Band};
use crate::math::Real;
use crate::math::simd::{Simd, Vectorized};
use crate::raster::{Rasterizer, Target, Vertex};
use crate::shading::sink::{self, BandBuffers, Sink, Touched};
use crate::shading::{Evaluations, Kernel, Model};
use std::time::Instant;

/// The most bytes a band's buffers take when the options leave the band count open: a core's
/// L2 cache (2 MiB on the machine measured). Bands this size, rather than 16 384 pixels (a
/// quarter of it for flat), made 1024² frames up to 7 % faster (the bunny's 8–10 %: fewer
/// polygons set up in two bands) and none slower beyond the noise (`docs/benchmarks.md`,
/// seventh session).
pub const BAND_BYTES: u64 = 2 << 20;

/// The most pixels a band has when the options leave the band count open (a model that
/// records nothing per pixel: flat, Gouraud).
pub const BAND_PIXELS: u32 = (BAND_BYTES / BAND_BYTES_PER_PIXEL) as u32;

/// What one band did, and the seconds it spent per stage.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BandCounts {
    pub fragments: u64,
    pub evaluations: Evaluations,
    pub covered: u64,
    pub stages: Stages,
}

/// Rows per band: `height / bands` rounded up. When `bands` is 0: at most [`BAND_BYTES`] a
/// band (its buffers and the model's `record_bytes` a pixel), at least 4 bands per thread as
/// far as the rows divide, and a band count that is a multiple of the threads where bands at
/// least half as tall allow it: 19 bands on 2 threads made the teapot's frames 6–7 % slower
/// than 18 or 20 (one thread draws a band alone at the end).
pub(crate) fn band_rows(target: Target, bands: u32, record_bytes: u64) -> u32 {
    let height = target.height();
    if bands != 0 {
        return height.div_ceil(bands.clamp(1, height));
    }
    let threads = rayon::current_num_threads().max(1) as u32;
    let row_bytes = u64::from(target.width()) * (BAND_BYTES_PER_PIXEL + record_bytes);
    let rows_by_size = (BAND_BYTES / row_bytes).clamp(1, u64::from(height)) as u32;
    let fewest = height.div_ceil(rows_by_size).max(4 * threads).min(height);
    let rows = height.div_ceil(fewest);
    // more bands, a multiple of the threads at a time, while they stay at least half as tall
    let shortest = (rows / 2).max(1);
    let multiples = (fewest.div_ceil(threads)..=height.div_ceil(threads)).map(|k| k * threads);
    for candidate in multiples
        .map(|n| height.div_ceil(n))
        .take_while(|&r| r >= shortest)
    {
        if height.div_ceil(candidate).is_multiple_of(threads) {
            return candidate;
        }
    }
    rows
}

/// Draws band `index` (rows `index · rows ..`) with `rasterizer` (the frame's target,
/// interpolation and fill rule): rasterizes its polygons through the model's sink, lets the
/// model finish (Phong's per-pixel lighting) and resolves the band into the output.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw<T: Real, M: Model, K: Kernel<T>>(
    model: &M,
    kernel: &K,
    geometry: &[Geometry<M::Paint>],
    rasterizer: Rasterizer,
    (index, rows): (usize, u32),
    band: Band<'_>,
) -> crate::Result<BandCounts> {
    let target = rasterizer.target();
    let y0 = index as u32 * rows;
    let y1 = (y0 + rows).min(target.height());
    let pixels = (y1 - y0) as usize * target.width() as usize;
    let mut drawn = Ok((0, Evaluations::default(), Stages::default()));
    let resolved = band.draw(target, (y0, y1), &mut |buffers| {
        drawn = sink::with_record::<M::Record<T>, _>(pixels, |record| {
            let start = Instant::now();
            let rasterizer = rasterizer.clone();
            let fragments = rasterize::<T, M>(model, geometry, index, rasterizer, buffers, record)?;
            let rasterized = Instant::now();
            let evaluations = model.finish(kernel, record, buffers);
            let stages = Stages {
                raster: (rasterized - start).as_secs_f64(),
                lighting: rasterized.elapsed().as_secs_f64(),
                ..Stages::default()
            };
            Ok((fragments, evaluations, stages))
        });
    });
    let (fragments, evaluations, stages) = drawn?;
    Ok(BandCounts {
        fragments,
        evaluations,
        covered: resolved.covered,
        stages: Stages {
            clear: resolved.clear,
            resolve: resolved.resolve,
            ..stages
        },
    })
}

/// How many polygons ahead the drawing loop fetches a polygon, and its vertices.
const PREFETCH_POLYGON: usize = 8;
const PREFETCH_VERTICES: usize = 4;

/// Every polygon of band `band` (chunk after chunk, each chunk's bin in order): its spans
/// on the band's rows through the depth test; the fragments written. Compiled for the
/// instruction set chosen ([`Simd::run`]): the triangles' set-up, rows and spans, and the
/// sink's pixels, are inlined into it (the same operations at every level, so the same
/// image).
fn rasterize<T: Real, M: Model>(
    model: &M,
    geometry: &[Geometry<M::Paint>],
    band: usize,
    rasterizer: Rasterizer,
    buffers: &mut BandBuffers<'_>,
    record: &mut M::Record<T>,
) -> crate::Result<u64> {
    Simd::chosen().run(RasterizeBand::<T, M> {
        model,
        geometry,
        band,
        rasterizer,
        buffers,
        record,
    })
}

/// [`rasterize`]'s work, for [`Simd::run`].
struct RasterizeBand<'a, 'b, T: Real, M: Model> {
    model: &'a M,
    geometry: &'a [Geometry<M::Paint>],
    band: usize,
    rasterizer: Rasterizer,
    buffers: &'a mut BandBuffers<'b>,
    record: &'a mut M::Record<T>,
}

impl<T: Real, M: Model> Vectorized for RasterizeBand<'_, '_, T, M> {
    type Output = crate::Result<u64>;

    #[inline(always)]
    fn run(self) -> crate::Result<u64> {
        let RasterizeBand {
            model,
            geometry,
            band,
            mut rasterizer,
            buffers,
            record,
        } = self;
        rasterizer.set_rows(buffers.y0, buffers.y1);
        let mut sink = Sink {
            model,
            buffers,
            record,
            paint: M::Paint::default(),
            fragments: 0,
            touched: Touched::NOTHING,
        };
        let mut vertices: Vec<Vertex<'_>> = Vec::new();
        for g in geometry {
            let polygons = g.bins.of(band);
            for (n, &polygon) in polygons.iter().enumerate() {
                // A band's polygons lie scattered through the geometry (a mesh's order is not
                // the screen's): fetch the ones drawn next while this one is drawn.
                if let Some(&p) = polygons.get(n + PREFETCH_POLYGON) {
                    prefetch(&g.polygons[p as usize]);
                }
                if let Some(&p) = polygons.get(n + PREFETCH_VERTICES) {
                    g.prefetch_vertices(&g.polygons[p as usize]);
                }
                let polygon = &g.polygons[polygon as usize];
                sink.paint = polygon.paint;
                // a triangle's or a quad's vertices on the stack (most polygons of a dense
                // mesh, a sphere's)
                match (polygon.len, polygon.fan) {
                    (3, _) => {
                        rasterizer.draw_triangle(&g.corners_of(polygon), polygon.id, &mut sink)?;
                        continue;
                    }
                    (4, false) => {
                        rasterizer.draw_quad(&g.corners_of(polygon), polygon.id, &mut sink)?;
                        continue;
                    }
                    _ => {}
                }
                g.vertices_of(polygon, &mut vertices);
                if polygon.fan {
                    for i in 1..vertices.len() - 1 {
                        let triangle = [vertices[0], vertices[i], vertices[i + 1]];
                        rasterizer.draw_triangle(&triangle, polygon.id, &mut sink)?;
                    }
                } else {
                    rasterizer.draw_polygon(&vertices, polygon.id, &mut sink)?;
                }
            }
        }
        Ok(sink.fragments)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The band sizes the renderer picks on its own, on 1 to 16 threads: every band's buffers
    /// (its depth, colours, ids and the model's record) within [`BAND_BYTES`] unless one row
    /// alone is larger; no taller than four bands a thread make them; never less than half as
    /// tall as the budget and that count allow (no collapse into bands of a row); and on two
    /// threads, the 1024² frame's counts, multiples of the threads. A band count asked for
    /// gives that many rows a band, rounded up.
    #[test]
    fn bands_fit_the_cache_budget_for_every_models_record_on_any_number_of_threads() {
        // flat and Gouraud (nothing), Phong in f32 and f64 (its surfaces)
        let records = [0, 6 * 4 + 4, 6 * 8 + 4];
        let sizes = [
            (1024, 1024),
            (480, 360),
            (16384, 16384),
            (1, 5000),
            (7, 3),
            (4000, 1),
            (333, 997),
            (1920, 1080),
        ];
        for threads in [1, 2, 3, 4, 8, 12, 16] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let threads = threads as u32;
            pool.install(|| {
                for (width, height) in sizes {
                    let target = Target::new(width, height).unwrap();
                    for record in records {
                        let rows = band_rows(target, 0, record);
                        let row_bytes = u64::from(width) * (BAND_BYTES_PER_PIXEL + record);
                        let case = format!(
                            "{threads} threads, {width}×{height}, {record} B: {rows} rows of {row_bytes} B"
                        );
                        assert!(rows >= 1 && rows <= height, "{case}");
                        assert!(u64::from(rows) * row_bytes <= BAND_BYTES.max(row_bytes), "{case}");
                        let by_size = height.div_ceil((BAND_BYTES / row_bytes).max(1) as u32);
                        let fewest = by_size.max(4 * threads).min(height);
                        assert!(
                            rows <= height.div_ceil(fewest),
                            "{case}: taller than {fewest} bands make"
                        );
                        assert!(
                            2 * rows >= height.div_ceil(fewest),
                            "{case}: under half as tall as {fewest} bands"
                        );
                    }
                    assert_eq!(band_rows(target, 1, 0), height, "one band");
                    assert_eq!(band_rows(target, height, 52), 1, "a band a row");
                }
                if threads == 2 {
                    let target = Target::new(1024, 1024).unwrap();
                    let bands = records.map(|r| 1024_u32.div_ceil(band_rows(target, 0, r)));
                    assert_eq!(bands, [20, 32, 52], "flat and Gouraud, Phong f32, Phong f64");
                }
            });
        }
    }
}
