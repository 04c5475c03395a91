//! Bands of scanlines: the framebuffer cut into bands of rows, each drawn on its own: every
//! polygon's spans on its rows through the shading model's sink, then the model's
//! [`finish`](Model::finish) (Phong lights the band's visible pixels), then the background
//! into the pixels nothing covered. Bands are independent, so they run in parallel, and a
//! pixel sees the polygons in the same order whatever the bands: the image does not depend on
//! the number of bands or threads.
//!
//! In: the [`Geometry`] chunks, the framebuffer (depth and ids cleared), a model and its
//! lighting [`Kernel`]. Out: every colour of the band written (the colour buffer is not
//! cleared beforehand), the band's counts.

use super::geometry::Geometry;
use crate::framebuffer::Framebuffer;
use crate::math::{Real, Rgb};
use crate::raster::{PolygonIdBuffer, Rasterizer, Target, Vertex};
use crate::shading::sink::{self, BandBuffers, Sink};
use crate::shading::{Evaluations, Kernel, Model};

/// What one band did.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BandCounts {
    pub fragments: u64,
    pub evaluations: Evaluations,
    pub covered: u64,
}

/// Rows per band: `height / bands` rounded up, with 4 bands per thread when not given.
pub(crate) fn band_rows(target: Target, bands: u32) -> u32 {
    let bands = if bands == 0 {
        4 * rayon::current_num_threads() as u32
    } else {
        bands
    };
    target.height().div_ceil(bands.clamp(1, target.height()))
}

/// The framebuffer's colour, depth and id buffers cut into bands of `rows` rows.
pub(crate) fn bands(fb: &mut Framebuffer, rows: u32) -> Vec<BandBuffers<'_>> {
    let target = fb.target;
    let width = target.width() as usize;
    let pixels = rows as usize * width;
    fb.colour
        .chunks_mut(pixels)
        .zip(fb.depth.as_mut_slice().chunks_mut(pixels))
        .zip(fb.polygons.as_mut_slice().chunks_mut(pixels))
        .enumerate()
        .map(|(b, ((colour, depth), ids))| {
            let y0 = b as u32 * rows;
            BandBuffers {
                y0,
                y1: (y0 + rows).min(target.height()),
                width,
                colour,
                depth,
                ids,
            }
        })
        .collect()
}

/// Draws one band with `rasterizer` (the frame's target, interpolation and fill rule):
/// rasterizes every polygon on its rows through the model's sink, lets the
/// model finish (Phong's per-pixel lighting) and paints the background into the pixels
/// nothing covered.
pub(crate) fn draw<T: Real, M: Model, K: Kernel<T>>(
    model: &M,
    kernel: &K,
    geometry: &[Geometry<M::Paint>],
    rasterizer: Rasterizer,
    background: Rgb<f64>,
    mut buffers: BandBuffers<'_>,
) -> crate::Result<BandCounts> {
    let pixels = buffers.colour.len();
    sink::with_record::<M::Record<T>, _>(pixels, |record| {
        let fragments = rasterize::<T, M>(model, geometry, rasterizer, &mut buffers, record)?;
        let evaluations = model.finish(kernel, record, &mut buffers);
        let covered = paint_background(&mut buffers, background);
        Ok(BandCounts {
            fragments,
            evaluations,
            covered,
        })
    })
}

/// Every polygon's spans on the band's rows through the depth test; the fragments written.
fn rasterize<T: Real, M: Model>(
    model: &M,
    geometry: &[Geometry<M::Paint>],
    mut rasterizer: Rasterizer,
    buffers: &mut BandBuffers<'_>,
    record: &mut M::Record<T>,
) -> crate::Result<u64> {
    rasterizer.set_rows(buffers.y0, buffers.y1);
    let (top, bottom) = (f64::from(buffers.y0) - 1.0, f64::from(buffers.y1) + 1.0);
    let mut sink = Sink {
        model,
        buffers,
        record,
        paint: M::Paint::default(),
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
fn paint_background(buffers: &mut BandBuffers<'_>, background: Rgb<f64>) -> u64 {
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
