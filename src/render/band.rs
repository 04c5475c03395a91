//! Bands of scanlines: the frame cut into bands of rows, each drawn on its own: the polygons
//! binned to it (in order), their spans on its rows through the shading model's sink, then
//! the model's [`finish`](Model::finish) (Phong lights the band's visible pixels), then the
//! band resolved into the output (`output.rs`: the background where nothing covered; for an
//! 8-bit picture, encoded and quantized). Bands are independent, so they run in parallel, and
//! a pixel sees the polygons in the same order whatever the bands: the image does not depend
//! on the number of bands or threads.
//!
//! In: the [`Geometry`] chunks, the output, a model and its lighting [`Kernel`]. Out: every
//! pixel of the band written, the band's counts.
//!
//! A band is small enough to stay in cache (at most [`BAND_PIXELS`] pixels unless the
//! options ask for fewer bands): its depth, its record (Phong's surfaces) and, for a picture,
//! its linear colours are the rendering thread's own, reused from band to band.

use super::draw::Stages;
use super::geometry::{Geometry, ScreenPolygonRef, prefetch};
use super::output::Band;
use crate::math::Real;
use crate::raster::{Rasterizer, Target, Vertex};
use crate::shading::sink::{self, BandBuffers, Sink};
use crate::shading::{Evaluations, Kernel, Model};
use rayon::prelude::*;
use std::time::Instant;

/// The most pixels a band has when the options leave the band count open: its buffers then
/// fit in a core's L2 cache with room to spare.
pub const BAND_PIXELS: u32 = 1 << 14;

/// What one band did, and the seconds it spent per stage.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BandCounts {
    pub fragments: u64,
    pub evaluations: Evaluations,
    pub covered: u64,
    pub stages: Stages,
}

/// Rows per band: `height / bands` rounded up; when `bands` is 0, at most [`BAND_PIXELS`]
/// pixels a band and at least 4 bands per thread.
pub(crate) fn band_rows(target: Target, bands: u32) -> u32 {
    let bands = if bands == 0 {
        let by_size = (target.pixel_count() as u64).div_ceil(u64::from(BAND_PIXELS));
        by_size
            .max(4 * rayon::current_num_threads() as u64)
            .min(u64::from(u32::MAX)) as u32
    } else {
        bands
    };
    target.height().div_ceil(bands.clamp(1, target.height()))
}

/// Which polygons each band draws: `(chunk, polygon)` of every polygon whose rows can meet
/// the band's, band after band, each band's in drawing order (a counting sort: two passes
/// over the polygons, whatever the number of bands).
pub(crate) struct Bins {
    /// Band `b`'s polygons are `polygons[starts[b]..starts[b + 1]]`.
    starts: Vec<usize>,
    polygons: Vec<(u32, u32)>,
}

impl Bins {
    pub fn new<P: Sync>(geometry: &[Geometry<P>], target: Target, rows: u32) -> Self {
        let bands = target.height().div_ceil(rows) as usize;
        // The bands of the rows whose centres `y + ½` lie within the polygon's extent, with
        // a margin for the rasterizer's snapping of vertices to 1/256 pixel (a superset is
        // harmless: the rasterizer draws only the band's rows).
        const MARGIN: f64 = 1.0 / 64.0;
        let band = |y: f64| ((y / f64::from(rows)) as usize).min(bands - 1);
        // Each polygon's first and last band, computed in parallel (a truncating cast: the
        // floor for y ≥ 0, band 0 for y < 0 and NaN).
        let ranges: Vec<Vec<(u32, u32)>> = geometry
            .par_iter()
            .map(|g| {
                let range = |p: &ScreenPolygonRef<P>| {
                    let first = band(p.y_min - 0.5 - MARGIN);
                    (first as u32, band(p.y_max - 0.5 + MARGIN) as u32)
                };
                g.polygons.iter().map(range).collect()
            })
            .collect();
        let mut starts = vec![0usize; bands + 1];
        for &(first, last) in ranges.iter().flatten() {
            for b in first..=last {
                starts[b as usize + 1] += 1;
            }
        }
        for b in 0..bands {
            starts[b + 1] += starts[b];
        }
        let mut next = starts.clone();
        let mut polygons = vec![(0, 0); starts[bands]];
        for (c, ranges) in ranges.iter().enumerate() {
            for (i, &(first, last)) in ranges.iter().enumerate() {
                for b in first..=last {
                    polygons[next[b as usize]] = (c as u32, i as u32);
                    next[b as usize] += 1;
                }
            }
        }
        Bins { starts, polygons }
    }

    fn of(&self, band: usize) -> &[(u32, u32)] {
        &self.polygons[self.starts[band]..self.starts[band + 1]]
    }
}

/// Draws band `index` (rows `index · rows ..`) with `rasterizer` (the frame's target,
/// interpolation and fill rule): rasterizes its polygons through the model's sink, lets the
/// model finish (Phong's per-pixel lighting) and resolves the band into the output.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw<T: Real, M: Model, K: Kernel<T>>(
    model: &M,
    kernel: &K,
    geometry: &[Geometry<M::Paint>],
    bins: &Bins,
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
            let fragments = rasterize::<T, M>(model, geometry, bins.of(index), rasterizer, buffers, record)?;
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

/// Every polygon's spans on the band's rows through the depth test; the fragments written.
fn rasterize<T: Real, M: Model>(
    model: &M,
    geometry: &[Geometry<M::Paint>],
    polygons: &[(u32, u32)],
    mut rasterizer: Rasterizer,
    buffers: &mut BandBuffers<'_>,
    record: &mut M::Record<T>,
) -> crate::Result<u64> {
    rasterizer.set_rows(buffers.y0, buffers.y1);
    let mut sink = Sink {
        model,
        buffers,
        record,
        paint: M::Paint::default(),
        fragments: 0,
    };
    let mut vertices: Vec<Vertex<'_>> = Vec::new();
    for (n, &(chunk, polygon)) in polygons.iter().enumerate() {
        // A band's polygons lie scattered through the geometry (a mesh's order is not the
        // screen's): fetch the ones drawn next while this one is drawn.
        if let Some(&(c, p)) = polygons.get(n + PREFETCH_POLYGON) {
            prefetch(&geometry[c as usize].polygons[p as usize]);
        }
        if let Some(&(c, p)) = polygons.get(n + PREFETCH_VERTICES) {
            geometry[c as usize].prefetch_vertices(&geometry[c as usize].polygons[p as usize]);
        }
        let g = &geometry[chunk as usize];
        let polygon = &g.polygons[polygon as usize];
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
    Ok(sink.fragments)
}
