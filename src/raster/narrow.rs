//! A narrow triangle's rows by testing its few pixel centres at once: a triangle at most
//! [`LANES`] pixel centres wide (a dense mesh's triangles are a few pixels across) gets each
//! row's covered columns from its three edge functions at every candidate centre of the row,
//! eight lanes side by side, rather than from two exact divisions a row.
//!
//! In: a normalized triangle's three [`Edge`]s (snapped, 1/256 pixel, positive area), the
//! target's columns and the first row drawn. Out: row after row, the columns whose centres
//! pass `E ≥ bias` for every edge ([`Narrow::next_row`]): exactly the columns every edge's
//! exact bound admits (`Edge::columns`), so the spans, and every image, are the same.
//! Invariant: the values tested are the integer edge functions themselves (in `i32`: the
//! triangle's extent is bounded so that none can overflow), stepped exactly: `+256 dx` a row,
//! `−256 dy` a column. A convex triangle meets a row in one interval, so the lanes that pass
//! are consecutive.

use super::edge::{Edge, centre, centres_within};
use super::{SUBPIXEL_BITS, SUBPIXEL_SCALE};

/// Candidate centres a row tests at once.
pub(crate) const LANES: usize = 8;

/// The tallest triangle (subpixels: 256 pixels) drawn this way. With at most [`LANES`]
/// centres across, its extent is under 9 pixels wide: `|dx| < 2^12`, `|dy| ≤ 2^16`, and a
/// lane's centre lies within `2^13` of a vertex in x and `2^16 + 2^9` in y, so
/// `|E| < 2^12 · (2^16 + 2^9) + 2^16 · 2^13 < 2^30`: an `i32` holds every value tested.
const MAX_HEIGHT: i64 = 1 << 16;

/// A narrow triangle's edge functions on the row being drawn, at its candidate centres.
pub(crate) struct Narrow {
    /// The first candidate column (the triangle's first centre within the target).
    first: i64,
    /// The candidate lanes: bit `k` for column `first + k` within the triangle's box and the
    /// target.
    lanes: u32,
    /// Per edge, `E − bias` at each lane's centre on the current row (`≥ 0`: it passes).
    values: [Lanes; 3],
    /// Per edge, what a row down adds to its values: `256 dx`.
    row_step: [i32; 3],
}

impl Narrow {
    /// The rows of a normalized triangle from row `first_row` on, within the target's
    /// `columns`; `None` when it is wider than [`LANES`] centres or taller than
    /// [`MAX_HEIGHT`] (the divisions draw it).
    #[inline(always)]
    pub fn new(edges: &[Edge; 3], columns: (i64, i64), first_row: i64) -> Option<Self> {
        let xs = edges.map(|e| e.a.x);
        let ys = edges.map(|e| e.a.y);
        let (left, right) = (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]));
        let (top, bottom) = (ys[0].min(ys[1]).min(ys[2]), ys[0].max(ys[1]).max(ys[2]));
        if right - left > (LANES as i64) << SUBPIXEL_BITS || bottom - top > MAX_HEIGHT {
            return None;
        }
        let candidates = centres_within(left, right, columns);
        let (first, count) = (*candidates.start(), candidates.end() - candidates.start() + 1);
        if count > LANES as i64 {
            return None;
        }
        if count <= 0 {
            // no candidate (the box holds no centre of the target): every row empty
            return Some(Narrow {
                first,
                lanes: 0,
                values: [Lanes::ramp(0, 0); 3],
                row_step: [0; 3],
            });
        }
        let lanes = (1u32 << count) - 1;
        let (x, yc) = (centre(first), centre(first_row));
        // E at the first lane, then −256 dy a lane: within 2^30 (see MAX_HEIGHT)
        let values = edges.map(|e| {
            let at_first = e.dx * (yc - e.a.y) - e.dy * (x - e.a.x) - e.bias;
            Lanes::ramp(at_first as i32, (-e.dy * SUBPIXEL_SCALE) as i32)
        });
        let row_step = edges.map(|e| (e.dx * SUBPIXEL_SCALE) as i32);
        Some(Narrow {
            first,
            lanes,
            values,
            row_step,
        })
    }

    /// The covered columns `x_start..x_end` of the current row (`None` when none), then
    /// moves to the next row.
    #[inline(always)]
    pub fn next_row(&mut self) -> Option<(u32, u32)> {
        let [a, b, c] = self.values;
        let inside = self.lanes & a.or(b).or(c).non_negative();
        for (values, step) in self.values.iter_mut().zip(self.row_step) {
            *values = values.plus(step);
        }
        // consecutive lanes (the triangle is convex), within the target's columns, so
        // `0 ≤ x_start < x_end ≤ 16384`
        (inside != 0).then(|| {
            let start = self.first + i64::from(inside.trailing_zeros());
            let end = self.first + i64::from(u32::BITS - inside.leading_zeros());
            (start as u32, end as u32)
        })
    }
}

/// [`LANES`] values side by side: two SSE2 registers (every x86-64 processor has them).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Lanes([std::arch::x86_64::__m128i; 2]);

#[cfg(target_arch = "x86_64")]
impl Lanes {
    /// `start + k · step` in lane `k`.
    #[inline(always)]
    fn ramp(start: i32, step: i32) -> Self {
        use std::arch::x86_64::{_mm_add_epi32, _mm_set1_epi32, _mm_setr_epi32};
        let (two, four) = (step + step, 4 * step);
        // SAFETY: SSE2 is part of x86-64: every processor running this code has it.
        unsafe {
            let low = _mm_setr_epi32(start, start + step, start + two, start + two + step);
            Lanes([low, _mm_add_epi32(low, _mm_set1_epi32(four))])
        }
    }

    /// `step` added to every lane.
    #[inline(always)]
    fn plus(self, step: i32) -> Self {
        use std::arch::x86_64::{_mm_add_epi32, _mm_set1_epi32};
        // SAFETY: SSE2 is part of x86-64.
        unsafe {
            let step = _mm_set1_epi32(step);
            Lanes([_mm_add_epi32(self.0[0], step), _mm_add_epi32(self.0[1], step)])
        }
    }

    /// The lanes' bitwise or: negative where either is.
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        use std::arch::x86_64::_mm_or_si128;
        // SAFETY: SSE2 is part of x86-64.
        unsafe {
            Lanes([
                _mm_or_si128(self.0[0], other.0[0]),
                _mm_or_si128(self.0[1], other.0[1]),
            ])
        }
    }

    /// Bit `k` set where lane `k` is `≥ 0` (its sign bit clear).
    #[inline(always)]
    fn non_negative(self) -> u32 {
        use std::arch::x86_64::{_mm_castsi128_ps, _mm_movemask_ps};
        // SAFETY: SSE2 is part of x86-64.
        let signs = |half| unsafe { _mm_movemask_ps(_mm_castsi128_ps(half)) as u32 };
        !(signs(self.0[0]) | signs(self.0[1]) << 4) & 0xFF
    }
}

/// [`LANES`] values side by side, as an array: the lanes on other processors, and on
/// x86-64 the reference the SSE2 lanes are tested against.
#[cfg(any(test, not(target_arch = "x86_64")))]
#[derive(Clone, Copy)]
struct ArrayLanes([i32; LANES]);

#[cfg(not(target_arch = "x86_64"))]
use ArrayLanes as Lanes;

#[cfg(any(test, not(target_arch = "x86_64")))]
impl ArrayLanes {
    fn ramp(start: i32, step: i32) -> Self {
        ArrayLanes(std::array::from_fn(|k| start + k as i32 * step))
    }

    fn plus(self, step: i32) -> Self {
        ArrayLanes(self.0.map(|v| v + step))
    }

    fn or(self, other: Self) -> Self {
        ArrayLanes(std::array::from_fn(|k| self.0[k] | other.0[k]))
    }

    fn non_negative(self) -> u32 {
        (0..LANES).fold(0, |mask, k| mask | u32::from(self.0[k] >= 0) << k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::polygon::{Setup, Shape, Window};
    use crate::raster::{FillRule, Vertex};
    use proptest::prelude::*;

    /// The columns of `0..width` whose centres pass every edge's test on the row with centre
    /// line `yc`, one centre at a time (`None` when none; `Err` when they are not consecutive).
    fn tested_one_by_one(edges: &[Edge; 3], yc: i64, width: i64) -> Result<Option<(u32, u32)>, String> {
        let passing: Vec<i64> = (0..width)
            .filter(|&column| edges.iter().all(|e| e.value_at(centre(column), yc) >= e.bias))
            .collect();
        match (passing.first(), passing.last()) {
            (Some(&first), Some(&last)) if last - first + 1 == passing.len() as i64 => {
                Ok(Some((first as u32, last as u32 + 1)))
            }
            (None, None) => Ok(None),
            _ => Err(format!("centres not consecutive: {passing:?}")),
        }
    }

    /// A triangle's normalized edges (positive area, a centre in its box), or `None`.
    fn edges_of(corners: &[(f64, f64); 3], rule: FillRule) -> Option<[Edge; 3]> {
        let vertices = corners.map(|(x, y)| Vertex::new(x, y, 0.0, &[]));
        let setup = Setup::triangle(&vertices, rule, Window::EVERYWHERE);
        let edges = <&[Edge; 3]>::try_from(setup.edges()).ok()?;
        matches!(setup.shape, Shape::Convex(_)).then_some(*edges)
    }

    proptest! {
        #![proptest_config(crate::testing::config(3000))]

        /// Row by row, the narrow path's columns are exactly the centres that pass all three
        /// edge tests, tested one by one: triangles up to 9 pixels wide and 40 tall, anywhere
        /// or on the half-pixel grid (centres on edges and vertices, horizontal edges), under
        /// both fill rules, clipped by a target's left and right side, from any first row.
        /// Triangles too wide for the lanes are refused, and only those.
        #[test]
        fn a_narrow_triangles_rows_are_the_centres_passing_every_edge_test(
            origin in (-6.0..20.0_f64, -6.0..20.0_f64),
            offsets in proptest::array::uniform3((0.0..9.0_f64, 0.0..40.0_f64)),
            coarse in proptest::bool::ANY,
            gl in proptest::bool::ANY,
            width in 1_i64..24,
            skipped in 0_i64..3,
        ) {
            let rule = if gl { FillRule::Gl } else { FillRule::TopLeft };
            let grid = |v: f64| if coarse { (v * 2.0).round() / 2.0 } else { v };
            let corners = offsets.map(|(dx, dy)| (grid(origin.0 + dx), grid(origin.1 + dy)));
            let Some(edges) = edges_of(&corners, rule) else {
                return Ok(());
            };
            let (top, bottom) = edges.iter().fold((i64::MAX, i64::MIN), |(t, b), e| (t.min(e.a.y), b.max(e.a.y)));
            let rows = centres_within(top, bottom, (i64::MIN / 2, i64::MAX / 2));
            let first_row = rows.start() + skipped;
            let xs = edges.map(|e| e.a.x);
            let extent = xs.iter().max().unwrap() - xs.iter().min().unwrap();
            let candidates = centres_within(*xs.iter().min().unwrap(), *xs.iter().max().unwrap(), (0, width));
            let narrow = Narrow::new(&edges, (0, width), first_row);
            let fits = extent <= (LANES as i64) << SUBPIXEL_BITS
                && candidates.end() - candidates.start() < LANES as i64;
            prop_assert_eq!(narrow.is_some(), fits, "extent {} candidates {:?}", extent, candidates);
            let Some(mut narrow) = narrow else {
                return Ok(());
            };
            for y in first_row..=*rows.end() {
                let expected = tested_one_by_one(&edges, centre(y), width);
                prop_assert!(expected.is_ok(), "{:?}", expected);
                prop_assert_eq!(narrow.next_row(), expected.unwrap(), "row {}", y);
            }
        }
    }

    /// The SSE2 lanes give the array lanes' masks: ramps of every sign, stepped, or-ed.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_sse2_lanes_pass_the_lanes_the_array_lanes_pass() {
        let mut next = crate::math::xorshift(0x2545_F491_4F6C_DD1D);
        let mut value = || (next() % (1 << 26)) as i32 - (1 << 25);
        for _ in 0..20_000 {
            let edges: [(i32, i32, i32); 3] = std::array::from_fn(|_| (value(), value() >> 4, value() >> 4));
            let sse = edges.map(|(start, step, row)| Lanes::ramp(start, step).plus(row));
            let array = edges.map(|(start, step, row)| ArrayLanes::ramp(start, step).plus(row));
            assert_eq!(
                sse[0].or(sse[1]).or(sse[2]).non_negative(),
                array[0].or(array[1]).or(array[2]).non_negative(),
                "{edges:?}"
            );
        }
    }

    /// At the limits of the lanes: a triangle whose box holds eight centres across is drawn
    /// this way, one holding nine is refused; one whose box holds none of the target's has
    /// no lane.
    #[test]
    fn eight_centres_across_fit_the_lanes_and_nine_do_not() {
        let rule = FillRule::TopLeft;
        let width = 100;
        // corners at centres' x: 0.5 and 7.5 → 8 centres; 0.5 and 8.5 → 9
        let eight = edges_of(&[(0.5, 0.0), (7.5, 0.0), (0.5, 6.0)], rule).unwrap();
        let mut narrow = Narrow::new(&eight, (0, width), 0).unwrap();
        assert_eq!(
            narrow.next_row(),
            Some((0, 7)),
            "row 0: up to the hypotenuse, not on it"
        );
        let nine = edges_of(&[(0.5, 0.0), (8.5, 0.0), (0.5, 6.0)], rule).unwrap();
        assert!(Narrow::new(&nine, (0, width), 0).is_none());
        // left of the target: no candidate, every row empty
        let outside = edges_of(&[(-4.5, 0.0), (-1.5, 0.0), (-3.0, 5.0)], rule).unwrap();
        let mut narrow = Narrow::new(&outside, (0, width), 0).unwrap();
        assert!((0..5).all(|_| narrow.next_row().is_none()));
    }

    /// The tallest and widest triangles drawn this way, far from the origin, under both fill
    /// rules: every value stays within `i32` (a debug build checks the ramps' arithmetic),
    /// and every row is the centres tested one by one; a pixel taller is refused.
    #[test]
    fn the_largest_narrow_triangles_stay_exact() {
        let width = 16384;
        for rule in [FillRule::TopLeft, FillRule::Gl] {
            for (x, y) in [(0.0, 0.0), (16370.0, 16000.0), (8000.3, 123.7)] {
                let tall = [(x + 0.5, y), (x + 7.9, y + 255.9), (x + 0.6, y + 255.0)];
                let edges = edges_of(&tall, rule).unwrap();
                let (top, bottom) = edges
                    .iter()
                    .fold((i64::MAX, i64::MIN), |(t, b), e| (t.min(e.a.y), b.max(e.a.y)));
                let rows = centres_within(top, bottom, (0, 16384));
                let mut narrow = Narrow::new(&edges, (0, width), *rows.start()).unwrap();
                for y in rows {
                    assert_eq!(
                        Ok(narrow.next_row()),
                        tested_one_by_one(&edges, centre(y), width),
                        "row {y}"
                    );
                }
                let taller = [(x + 0.5, y), (x + 7.9, y + 256.9), (x + 0.6, y + 256.5)];
                assert!(Narrow::new(&edges_of(&taller, rule).unwrap(), (0, width), 0).is_none());
            }
        }
    }
}
