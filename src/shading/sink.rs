//! The span sink: where the rasterizer's spans become pixels of a band, through the depth
//! test, in the shading model's way.
//!
//! In: a band's slices of the colour, depth and polygon-id buffers ([`BandBuffers`]), the
//! model's per-pixel [`Record`] for the band (Phong's surfaces), one polygon's paint at a time,
//! the rasterizer's [`Span`]s. Out: per pixel nearer than the depth stored, its depth, its
//! polygon id and what the model writes ([`Model::span`]), and the count of such fragments;
//! the rectangle the spans reached ([`Touched`]).
//!
//! Invariant: [`walk`] steps attributes by forward differences (`a += Δa` per pixel, in the
//! lighting's precision `T`) and allocates nothing; depth is `z₀ + i·Δz` in f64, exactly as the
//! rasterizer defines it. The band's buffers are borrowed from the framebuffer; the record is
//! the only buffer shading owns, kept per thread from one band (and frame) to the next.

use super::Model;
use crate::math::{Real, Rgb};
use crate::raster::{Interpolation, Span, SpanSink};
use std::any::Any;
use std::cell::RefCell;

/// A band's slices of the framebuffer, row-major, `width` pixels a row from row `y0`.
pub struct BandBuffers<'b> {
    pub y0: u32,
    pub y1: u32,
    pub width: usize,
    /// Read only where the id is not `NONE` (elsewhere the background replaces it), so a
    /// model may write any colour to a pixel nothing covers.
    pub colour: &'b mut [Rgb<f64>],
    /// Cleared to +∞ before the band is drawn.
    pub depth: &'b mut [f64],
    /// Cleared to `PolygonIdBuffer::NONE` before the band is drawn.
    pub ids: &'b mut [u32],
    /// The rectangle the band's spans reached ([`Touched::NOTHING`] before any; a [`Sink`]
    /// hands it over when dropped).
    pub touched: Touched,
}

/// The smallest rectangle of a band that holds every pixel its spans reached, in the band's
/// own rows and columns (half-open ranges): outside it every depth and id is as cleared. So
/// what follows the drawing (clearing the band's buffers for the next band, Phong's pass,
/// the resolve) need only look inside it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Touched {
    pub rows: (usize, usize),
    pub columns: (usize, usize),
}

impl Touched {
    /// Nothing reached (every range empty).
    pub const NOTHING: Touched = Touched {
        rows: (usize::MAX, 0),
        columns: (usize::MAX, 0),
    };

    /// The whole of a band of `rows` rows `width` pixels wide.
    pub fn whole(rows: usize, width: usize) -> Self {
        Touched {
            rows: (0, rows),
            columns: (0, width),
        }
    }

    /// Grown to hold columns `columns.0..columns.1` of band row `row`.
    #[inline(always)]
    pub fn add(&mut self, row: usize, columns: (usize, usize)) {
        self.rows = (self.rows.0.min(row), self.rows.1.max(row + 1));
        self.columns = (self.columns.0.min(columns.0), self.columns.1.max(columns.1));
    }

    /// The smallest rectangle holding both.
    pub fn union(self, other: Touched) -> Touched {
        Touched {
            rows: (self.rows.0.min(other.rows.0), self.rows.1.max(other.rows.1)),
            columns: (
                self.columns.0.min(other.columns.0),
                self.columns.1.max(other.columns.1),
            ),
        }
    }

    /// The columns reached on band row `row`, if any (all rows of the rectangle share them).
    pub fn columns_on(self, row: usize) -> Option<(usize, usize)> {
        (self.rows.0 <= row && row < self.rows.1 && self.columns.0 < self.columns.1).then_some(self.columns)
    }

    /// The rectangle row by row, as index ranges into a band `width` pixels a row.
    pub fn row_ranges(self, width: usize) -> impl Iterator<Item = std::ops::Range<usize>> {
        let (first, end) = self.columns;
        let rows = if first < end {
            self.rows.0..self.rows.1
        } else {
            0..0
        };
        rows.map(move |row| row * width + first..row * width + end)
    }
}

/// One span's pixels in a band: its slices of the band's buffers, and the index of its first
/// pixel in the band (where the model's record for it starts).
pub struct SpanPixels<'a> {
    pub start: usize,
    pub colour: &'a mut [Rgb<f64>],
    pub depth: &'a mut [f64],
    pub ids: &'a mut [u32],
}

/// What a model's sink records per pixel of a band besides colour, depth and id: nothing for
/// flat and Gouraud (`()`), the surface to light afterwards for Phong.
pub trait Record: Send + 'static {
    /// Bytes the record holds per pixel of a band (what a band's size is chosen by).
    const BYTES_PER_PIXEL: u64;
    fn empty() -> Self;
    /// Room for `pixels` pixels (grows only; the contents are stale until written).
    fn reserve(&mut self, pixels: usize);
}

impl Record for () {
    const BYTES_PER_PIXEL: u64 = 0;
    fn empty() -> Self {}
    fn reserve(&mut self, _pixels: usize) {}
}

/// Runs `f` with this thread's record of type `R` for `pixels` pixels: kept from one band to
/// the next, so a frame neither allocates nor faults in fresh pages for it (a band's worth
/// per rendering thread stays allocated, one per record type and precision).
pub fn with_record<R: Record, O>(pixels: usize, f: impl FnOnce(&mut R) -> O) -> O {
    thread_local! {
        static CACHE: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
    }
    let cached = CACHE.with(|cache| {
        let mut cache = cache.borrow_mut();
        let found = cache.iter().position(|b| b.is::<R>());
        found.map(|i| cache.swap_remove(i))
    });
    let mut record: Box<R> = cached
        .and_then(|b| b.downcast().ok())
        .unwrap_or_else(|| Box::new(R::empty()));
    record.reserve(pixels);
    let result = f(&mut record);
    CACHE.with(|cache| cache.borrow_mut().push(record));
    result
}

/// The sink of one band in model `M`: hands each span's pixels to [`Model::span`] with the
/// paint of the polygon being drawn.
pub struct Sink<'s, 'b, T: Real, M: Model> {
    pub model: &'s M,
    pub buffers: &'s mut BandBuffers<'b>,
    pub record: &'s mut M::Record<T>,
    /// The paint of the polygon being drawn.
    pub paint: M::Paint,
    /// Pixels that passed the depth test so far.
    pub fragments: u64,
    /// The rectangle the spans reached so far: kept here, where a span reaches it in one
    /// step, and handed to the band's buffers when the sink is dropped (on every way out of
    /// the drawing, an error too: what was drawn must be cleared for the next band).
    pub touched: Touched,
}

impl<T: Real, M: Model> Drop for Sink<'_, '_, T, M> {
    fn drop(&mut self) {
        self.buffers.touched = self.buffers.touched.union(self.touched);
    }
}

impl<T: Real, M: Model> SpanSink for Sink<'_, '_, T, M> {
    fn span(&mut self, span: &Span<'_>) {
        let b = &mut *self.buffers;
        let band_row = (span.y - b.y0) as usize;
        let (first, end) = (span.x_start as usize, span.x_end as usize);
        self.touched.add(band_row, (first, end));
        let row = band_row * b.width;
        let range = row + first..row + end;
        let pixels = SpanPixels {
            start: range.start,
            colour: &mut b.colour[range.clone()],
            depth: &mut b.depth[range.clone()],
            ids: &mut b.ids[range],
        };
        self.fragments += self.model.span::<T>(self.paint, span, pixels, self.record);
    }
}

/// Walks a span's pixels: calls `f(i, attributes)` for each pixel that passes the depth test
/// "less" (and stores its depth); returns how many passed. Attributes step by forward
/// differences in `T`; in perspective-correct mode the stepped values are `a · w⁻¹` and are
/// divided by `w⁻¹` (`z₀ + i·Δ`, clamped to the vertices' range, as [`Span::attributes_at`]).
pub fn walk<T: Real, const K: usize>(
    span: &Span<'_>,
    depth: &mut [f64],
    f: impl FnMut(usize, [T; K]),
) -> u64 {
    match span.interpolation {
        Interpolation::ScreenLinear => walk_in::<T, K, false>(span, depth, f),
        Interpolation::PerspectiveCorrect => walk_in::<T, K, true>(span, depth, f),
    }
}

#[inline(always)]
fn walk_in<T: Real, const K: usize, const PERSPECTIVE: bool>(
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

#[cfg(test)]
mod tests {
    use super::Touched;

    #[test]
    fn the_touched_rectangle_holds_every_span_added_and_nothing_outside_its_rows_and_columns() {
        let mut touched = Touched::NOTHING;
        assert_eq!(touched.row_ranges(10).count(), 0, "nothing touched");
        assert_eq!(touched.columns_on(0), None);
        touched.add(3, (4, 6));
        touched.add(1, (5, 9));
        assert_eq!(
            touched,
            Touched {
                rows: (1, 4),
                columns: (4, 9)
            }
        );
        assert_eq!(
            (
                touched.columns_on(0),
                touched.columns_on(1),
                touched.columns_on(4)
            ),
            (None, Some((4, 9)), None)
        );
        // rows 1..4 of a band 10 pixels wide, columns 4..9 of each
        let ranges: Vec<_> = touched.row_ranges(10).collect();
        assert_eq!(ranges, [14..19, 24..29, 34..39]);
        assert_eq!(Touched::NOTHING.union(touched), touched);
        assert_eq!(
            touched.union(Touched::whole(2, 3)),
            Touched {
                rows: (0, 4),
                columns: (0, 9)
            }
        );
    }
}
