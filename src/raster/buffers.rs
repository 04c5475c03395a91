//! Per-pixel buffers a sink composes: depth (test-and-set) and the polygon-id edge map.
//!
//! In: a [`Target`]; per pixel, a depth or a polygon id from a sink.
//! Out: [`DepthBuffer`] (f64 per pixel, cleared to +∞, "less" test) and [`PolygonIdBuffer`]
//! (u32 per pixel, cleared to [`PolygonIdBuffer::NONE`]), row-major, one row after another.
//! Invariant: out-of-range pixels are never written and read as the clear value; a NaN depth
//! never passes the test.

use super::{Span, Target};
use rayon::prelude::*;

/// `n` copies of `value`, written by all threads (a 1024 × 1024 buffer is megabytes: filling
/// it, and the first touch of its pages, is a visible part of a frame).
pub(crate) fn cleared<T: Copy + Send + Sync>(value: T, n: usize) -> Vec<T> {
    let layout = std::alloc::Layout::array::<T>(n).unwrap_or(std::alloc::Layout::new::<T>());
    try_cleared(value, n).unwrap_or_else(|_| std::alloc::handle_alloc_error(layout))
}

/// [`cleared`], or the allocation's error (instead of an abort) when the memory is not there.
pub(crate) fn try_cleared<T: Copy + Send + Sync>(
    value: T,
    n: usize,
) -> Result<Vec<T>, std::collections::TryReserveError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)?;
    advise_huge_pages(&mut v);
    v.par_extend(rayon::iter::repeat_n(value, n));
    Ok(v)
}

/// Every element of `values` set to `value`, by all threads.
fn refill<T: Copy + Send + Sync>(values: &mut [T], value: T) {
    values.par_chunks_mut(1 << 16).for_each(|chunk| chunk.fill(value));
}

/// Asks the kernel (Linux) to back a large buffer's memory with huge pages before its first
/// touch: a 1024² frame's buffers span thousands of 4 KiB pages, and a frame walks all of
/// them. Only advice: without transparent huge pages nothing changes.
pub(crate) fn advise_huge_pages<T>(v: &mut Vec<T>) {
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        let bytes = v.capacity() * std::mem::size_of::<T>();
        if bytes < 4 << 20 {
            return;
        }
        let start = v.as_mut_ptr() as usize;
        let first = start.next_multiple_of(PAGE);
        let end = (start + bytes) / PAGE * PAGE;
        if end > first {
            // SAFETY: the range lies within the vector's own allocation (rounded inwards to
            // whole pages); MADV_HUGEPAGE changes how pages are backed, never their contents.
            unsafe {
                libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE);
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = v;
}

/// Depth per pixel; a smaller depth is nearer.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthBuffer {
    target: Target,
    depth: Vec<f64>,
}

impl DepthBuffer {
    /// The value of a cleared pixel: +∞, so any finite depth passes.
    pub const CLEAR: f64 = f64::INFINITY;

    pub fn new(target: Target) -> Self {
        DepthBuffer {
            target,
            depth: cleared(Self::CLEAR, target.pixel_count()),
        }
    }

    pub fn target(&self) -> Target {
        self.target
    }

    /// Every pixel back to [`Self::CLEAR`] (in parallel).
    pub fn clear(&mut self) {
        refill(&mut self.depth, Self::CLEAR);
    }

    /// The stored depth, `None` outside the target.
    pub fn get(&self, x: u32, y: u32) -> Option<f64> {
        index(self.target, x, y).map(|i| self.depth[i])
    }

    /// Depth test "less": when `depth` is nearer than the stored value, store it and return
    /// `true`; otherwise (farther, equal, NaN or outside the target) return `false`.
    pub fn test_and_set(&mut self, x: u32, y: u32, depth: f64) -> bool {
        match index(self.target, x, y) {
            Some(i) if depth < self.depth[i] => {
                self.depth[i] = depth;
                true
            }
            _ => false,
        }
    }

    /// One row, `width` values (empty outside the target).
    pub fn row(&self, y: u32) -> &[f64] {
        &self.depth[row_range(self.target, y)]
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.depth
    }

    /// The values row after row, for writers that split the buffer into bands of rows.
    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.depth
    }
}

/// Which polygon covered each pixel last: the edge map later analyses read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PolygonIdBuffer {
    target: Target,
    ids: Vec<u32>,
}

impl PolygonIdBuffer {
    /// No polygon: the clear value. Do not use it as a polygon id.
    pub const NONE: u32 = u32::MAX;

    /// Whether no polygon covers any of `ids`: one test for a run, not a branch per pixel
    /// (`NONE` has every bit set, so only a run of `NONE`s ANDs to it).
    #[inline(always)]
    pub fn none_of(ids: &[u32]) -> bool {
        ids.iter().fold(Self::NONE, |all, &id| all & id) == Self::NONE
    }

    pub fn new(target: Target) -> Self {
        PolygonIdBuffer {
            target,
            ids: cleared(Self::NONE, target.pixel_count()),
        }
    }

    /// [`PolygonIdBuffer::new`], or the allocation's error when the memory is not there.
    pub fn try_new(target: Target) -> Result<Self, std::collections::TryReserveError> {
        Ok(PolygonIdBuffer {
            target,
            ids: try_cleared(Self::NONE, target.pixel_count())?,
        })
    }

    pub fn target(&self) -> Target {
        self.target
    }

    /// Every pixel back to [`Self::NONE`] (in parallel).
    pub fn clear(&mut self) {
        refill(&mut self.ids, Self::NONE);
    }

    /// The id stored at a pixel, [`Self::NONE`] when uncovered or outside the target.
    pub fn get(&self, x: u32, y: u32) -> u32 {
        index(self.target, x, y).map_or(Self::NONE, |i| self.ids[i])
    }

    /// Records `id` at a pixel (ignored outside the target).
    pub fn set(&mut self, x: u32, y: u32, id: u32) {
        if let Some(i) = index(self.target, x, y) {
            self.ids[i] = id;
        }
    }

    /// Records the span's polygon at every pixel of the span (for sinks without depth test).
    pub fn fill_span(&mut self, span: &Span<'_>) {
        let row = row_range(self.target, span.y);
        if let Some(ids) = self.ids.get_mut(row) {
            let end = (span.x_end as usize).min(ids.len());
            let start = (span.x_start as usize).min(end);
            ids[start..end].fill(span.polygon);
        }
    }

    /// One row, `width` ids (empty outside the target).
    pub fn row(&self, y: u32) -> &[u32] {
        &self.ids[row_range(self.target, y)]
    }

    /// Columns `x ≥ 1` of row `y` where the id differs from the pixel to the left: where
    /// polygon edges cross the scanline (an uncovered pixel counts as [`Self::NONE`]).
    pub fn edge_crossings(&self, y: u32) -> impl Iterator<Item = u32> + '_ {
        let row = self.row(y);
        (1..row.len())
            .filter(move |&x| row[x] != row[x - 1])
            .map(|x| x as u32)
    }

    pub fn as_slice(&self) -> &[u32] {
        &self.ids
    }

    /// The ids row after row, for writers that split the buffer into bands of rows.
    pub fn as_mut_slice(&mut self) -> &mut [u32] {
        &mut self.ids
    }
}

fn index(target: Target, x: u32, y: u32) -> Option<usize> {
    (x < target.width() && y < target.height()).then(|| y as usize * target.width() as usize + x as usize)
}

fn row_range(target: Target, y: u32) -> std::ops::Range<usize> {
    if y >= target.height() {
        return 0..0;
    }
    let w = target.width() as usize;
    y as usize * w..(y as usize + 1) * w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{Interpolation, Winding};

    #[test]
    fn none_of_is_true_only_for_runs_of_none() {
        let none = PolygonIdBuffer::NONE;
        assert!(PolygonIdBuffer::none_of(&[]) && PolygonIdBuffer::none_of(&[none; 16]));
        // any polygon id in the run, even one with all bits but one set, makes it covered
        for id in [0, 1, none - 1, 1 << 31] {
            for at in [0, 7, 15] {
                let mut ids = [none; 16];
                ids[at] = id;
                assert!(!PolygonIdBuffer::none_of(&ids), "id {id} at {at}");
            }
        }
    }

    fn target() -> Target {
        Target::new(4, 3).unwrap()
    }

    #[test]
    fn depth_test_keeps_the_nearest_and_rejects_nan_and_outside() {
        let mut depth = DepthBuffer::new(target());
        assert!(depth.test_and_set(1, 2, 0.5));
        assert!(!depth.test_and_set(1, 2, 0.7));
        assert!(!depth.test_and_set(1, 2, 0.5), "equal depth fails a 'less' test");
        assert!(!depth.test_and_set(1, 2, f64::NAN));
        assert!(depth.test_and_set(1, 2, 0.25));
        assert!(!depth.test_and_set(4, 0, 0.0));
        assert_eq!((depth.get(1, 2), depth.get(0, 3)), (Some(0.25), None));
        depth.clear();
        assert_eq!(depth.row(2), [DepthBuffer::CLEAR; 4]);
        assert!(depth.row(9).is_empty());
    }

    #[test]
    fn id_buffer_records_spans_and_finds_edge_crossings() {
        let mut ids = PolygonIdBuffer::new(target());
        let (start, step) = ([0.0; 2], [0.0; 2]);
        let mode = Interpolation::ScreenLinear;
        let span = Span::new(1, 1, 3, 7, Winding::Clockwise, mode, &start, &step).unwrap();
        ids.fill_span(&span);
        ids.set(3, 1, 8);
        ids.set(9, 9, 8);
        assert_eq!(ids.row(1), [PolygonIdBuffer::NONE, 7, 7, 8]);
        assert_eq!(ids.edge_crossings(1).collect::<Vec<_>>(), [1, 3]);
        assert_eq!(ids.get(0, 0), PolygonIdBuffer::NONE);
        let past_the_edge = Span::new(2, 3, 9, 5, Winding::Clockwise, mode, &start, &step).unwrap();
        ids.fill_span(&past_the_edge);
        assert_eq!(ids.row(2)[3], 5);
    }
}
