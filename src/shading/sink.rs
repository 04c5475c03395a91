//! The span sink: where the rasterizer's spans become pixels of a band, through the depth
//! test, in the shading model's way.
//!
//! In: a band's slices of the colour, depth and polygon-id buffers ([`BandBuffers`]), the
//! model's per-pixel [`Record`] for the band (Phong's surfaces), one polygon's paint at a time,
//! the rasterizer's [`Span`]s. Out: per pixel nearer than the depth stored, its depth, its
//! polygon id and what the model writes ([`Model::span`]), and the count of such fragments;
//! the rows the spans reached ([`Touched`]).
//!
//! Invariant: [`walk`] steps attributes by forward differences (`a += Δa` per pixel, in the
//! lighting's precision `T`) and allocates nothing; depth is `z₀ + i·Δz` in f64, exactly as the
//! rasterizer defines it ([`pixel_depth`]); a span whose every pixel would fail the depth test
//! the sink hides from the rasterizer ([`SpanSink::hides`]), which then sets up nothing else
//! of it. The band's buffers are borrowed from the framebuffer; the record is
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
    /// The rows the band's spans reached ([`Touched::NOTHING`] before any; a [`Sink`] hands
    /// them over when dropped).
    pub touched: Touched,
}

/// The rows of a band its spans reached, `rows.0..rows.1` of the band's own (a half-open
/// range, empty when nothing was drawn): outside them every depth and id is as cleared. So
/// what follows the drawing (clearing the band's buffers for the next band, Phong's pass,
/// the resolve) need only look at them. (A rectangle, its columns too, cost a frame of the
/// bunny more in tracking than it saved; rows are one comparison a span.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Touched {
    pub rows: (usize, usize),
}

impl Touched {
    /// No row reached.
    pub const NOTHING: Touched = Touched {
        rows: (usize::MAX, 0),
    };

    /// Every row of a band of `rows` rows.
    pub fn whole(rows: usize) -> Self {
        Touched { rows: (0, rows) }
    }

    /// Grown to hold band row `row`.
    #[inline(always)]
    pub fn add(&mut self, row: usize) {
        self.rows = (self.rows.0.min(row), self.rows.1.max(row + 1));
    }

    /// The fewest rows holding both.
    pub fn union(self, other: Touched) -> Touched {
        Touched {
            rows: (self.rows.0.min(other.rows.0), self.rows.1.max(other.rows.1)),
        }
    }

    /// Whether band row `row` was reached.
    pub fn holds(self, row: usize) -> bool {
        self.rows.0 <= row && row < self.rows.1
    }

    /// The rows reached as an index range into a band `width` pixels a row (empty when none).
    pub fn pixels(self, width: usize) -> std::ops::Range<usize> {
        match self.rows {
            (first, end) if first < end => first * width..end * width,
            _ => 0..0,
        }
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
    /// The rows the spans reached so far: kept here, where a span reaches it in one step,
    /// and handed to the band's buffers when the sink is dropped (on every way out of
    /// the drawing, an error too: what was drawn must be cleared for the next band).
    pub touched: Touched,
}

impl<T: Real, M: Model> Drop for Sink<'_, '_, T, M> {
    fn drop(&mut self) {
        self.buffers.touched = self.buffers.touched.union(self.touched);
    }
}

impl<T: Real, M: Model> SpanSink for Sink<'_, '_, T, M> {
    /// (Inlined into the band loop, and so compiled for its instruction set.)
    #[inline(always)]
    fn span(&mut self, span: &Span<'_>) {
        let b = &mut *self.buffers;
        let band_row = (span.y - b.y0) as usize;
        self.touched.add(band_row);
        let row = band_row * b.width;
        let range = row + span.x_start as usize..row + span.x_end as usize;
        let pixels = SpanPixels {
            start: range.start,
            colour: &mut b.colour[range.clone()],
            depth: &mut b.depth[range.clone()],
            ids: &mut b.ids[range],
        };
        self.fragments += self.model.span::<T>(self.paint, span, pixels, self.record);
    }

    /// A span of a model with attributes whose every pixel fails the depth test ([`hidden`]:
    /// a back face behind the front): the rasterizer then steps none of its attributes, nor
    /// computes their start. Flat's spans are never hidden: without attributes, walking one
    /// costs what testing it costs.
    #[inline(always)]
    fn hides(&self, y: u32, (x_start, x_end): (u32, u32), (z0, dz): (f64, f64)) -> bool {
        let b = &*self.buffers;
        let row = (y - b.y0) as usize * b.width;
        self.may_hide() && hidden(z0, dz, &b.depth[row + x_start as usize..row + x_end as usize])
    }

    #[inline(always)]
    fn may_hide(&self) -> bool {
        M::ATTRIBUTES > 0
    }
}

/// Walks a span's pixels: calls `f(i, attributes)` for each pixel that passes the depth test
/// "less" (and stores its depth); returns how many passed. Attributes step by forward
/// differences in `T`; in perspective-correct mode the stepped values are `a · w⁻¹` and are
/// divided by `w⁻¹` (`z₀ + i·Δ`, clamped to the vertices' range, as [`Span::attributes_at`]).
#[inline(always)]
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
    // (by a loop over arrays of known length: one length test a slice, and nothing a
    // compiler could leave out of line, as it did `array::from_fn`'s closure in the band
    // loop compiled for AVX2, twelve calls a span)
    let (start, steps) = (
        &span.linear_attributes()[..K],
        &span.linear_attribute_steps()[..K],
    );
    let (mut q, mut dq) = ([T::ZERO; K], [T::ZERO; K]);
    for k in 0..K {
        q[k] = T::from_f64(start[k]);
        dq[k] = T::from_f64(steps[k]);
    }
    let mut fragments = 0;
    for (i, d) in depth.iter_mut().enumerate() {
        let z = pixel_depth(z0, dz, i);
        if z < *d {
            *d = z;
            let mut a = q;
            if PERSPECTIVE {
                // a = (a·w⁻¹) / w⁻¹
                let w = T::from_f64((w0 + i as f64 * dw).min(high).max(low).max(f64::MIN_POSITIVE));
                for v in &mut a {
                    *v = *v / w;
                }
            }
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

/// The depth of a span's pixel `i`, `z = z₀ + i Δz`: the one formula [`walk`] and
/// [`hidden`] test (and the rasterizer's, [`Span::depth_at`]).
#[inline(always)]
fn pixel_depth(z0: f64, dz: f64, i: usize) -> f64 {
    z0 + i as f64 * dz
}

/// Whether no pixel of a span passes the depth test "less" against `depth` (its depth
/// [`pixel_depth`], as [`walk`] tests it): the first pixel alone, then four pixels a step.
/// What [`Sink`] answers the rasterizer's [`SpanSink::hides`] with.
#[inline(always)]
fn hidden(z0: f64, dz: f64, depth: &[f64]) -> bool {
    let nearer = |i: usize, d: f64| pixel_depth(z0, dz, i) < d;
    match depth.first() {
        None => return true,
        Some(&d) if nearer(0, d) => return false,
        Some(_) => {}
    }
    let mut chunks = depth.chunks_exact(4);
    let mut start = 0;
    for chunk in &mut chunks {
        if (0..4).fold(false, |any, k| any | nearer(start + k, chunk[k])) {
            return false;
        }
        start += 4;
    }
    let tail = chunks.remainder().iter().enumerate();
    !tail.fold(false, |any, (k, &d)| any | nearer(start + k, d))
}

#[cfg(test)]
mod tests {
    use super::{Touched, hidden};

    #[test]
    fn a_span_is_hidden_exactly_when_no_pixel_passes_a_pixel_by_pixel_depth_test() {
        let mut random = crate::math::xorshift(7);
        let mut unit = move || (random() >> 11) as f64 / (1u64 << 53) as f64;
        let (mut seen_hidden, mut seen_visible) = (0, 0);
        for case in 0..4000 {
            let n = case % 23;
            // stored depths: cleared (+∞), NaN, or near the span's own
            let depth: Vec<f64> = (0..n)
                .map(|_| match (unit() * 20.0) as u32 {
                    0 => f64::INFINITY,
                    1 => f64::NAN,
                    _ => unit(),
                })
                .collect();
            // a span in front of, across or behind the stored depths; a NaN depth
            let z0 = if case % 97 == 0 { f64::NAN } else { unit() * 1.5 };
            let dz = (unit() - 0.5) * 0.1;
            let expected = !(0..n).any(|i| z0 + i as f64 * dz < depth[i]);
            assert_eq!(
                hidden(z0, dz, &depth),
                expected,
                "case {case}: {depth:?}, {z0} {dz}"
            );
            if expected {
                seen_hidden += 1
            } else {
                seen_visible += 1
            }
        }
        assert!(
            seen_hidden > 500 && seen_visible > 500,
            "{seen_hidden} hidden, {seen_visible} visible"
        );
    }

    #[test]
    fn the_touched_rows_hold_every_row_added_and_no_other() {
        let mut touched = Touched::NOTHING;
        assert_eq!(touched.pixels(10), 0..0, "nothing touched");
        assert!(!touched.holds(0));
        touched.add(3);
        touched.add(1);
        assert_eq!(touched, Touched { rows: (1, 4) });
        assert_eq!([0, 1, 3, 4].map(|r| touched.holds(r)), [false, true, true, false]);
        // rows 1..4 of a band 10 pixels wide
        assert_eq!(touched.pixels(10), 10..40);
        assert_eq!(Touched::NOTHING.union(touched), touched);
        assert_eq!(touched.union(Touched::whole(2)), Touched { rows: (0, 4) });
    }
}
