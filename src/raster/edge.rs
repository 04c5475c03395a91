//! One polygon edge in snapped integer coordinates, and the exact column range it admits.
//!
//! In: two snapped vertices `a → b` (1/256-pixel units) of a polygon normalized to positive
//! signed area (clockwise on screen), so the inside is `E(p) > 0`.
//! Out: the edge function `E(p) = (b − a) × (p − a) = dx (p_y − a_y) − dy (p_x − a_x)` and,
//! for one scanline, the exact bound it puts on the pixel columns whose centres pass
//! `E ≥ bias` ([`Edge::columns`]), where `bias` is 0 on an edge the [`FillRule`] includes
//! (a top or left edge under the top-left rule) and 1 otherwise.
//! Invariant: coordinates within ±2^29 and centres within the target, so every product is
//! below 2^61 in magnitude: no i64 overflow.

use super::{FillRule, SUBPIXEL_SCALE};

/// Offset of a pixel centre from the pixel's corner, in subpixel units (0.5 pixel).
pub(crate) const HALF_PIXEL: i64 = SUBPIXEL_SCALE / 2;

/// A snapped vertex: integer position and the index of the caller's vertex it came from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct SnapVertex {
    pub x: i64,
    pub y: i64,
    pub source: usize,
}

/// A directed edge `a → b` of a normalized polygon.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Edge {
    pub a: SnapVertex,
    pub b: SnapVertex,
    pub dx: i64,
    pub dy: i64,
    /// 0 on an edge the fill rule includes (a centre on it is inside), 1 otherwise.
    pub bias: i64,
    /// `1 / |dy|` (0 for a horizontal edge): the row bounds' divisions become products.
    /// NaN when not computed ([`Edge::without_inverse`]): the bounds then take the integer
    /// division, exact and slower.
    pub inverse_dy: f64,
}

/// What one edge allows on one scanline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Columns {
    /// Every column (a horizontal edge the row is on the inside of).
    All,
    /// No column (a horizontal edge the row is outside of).
    None,
    /// Columns `≥ first` (a left edge).
    From(i64),
    /// Columns `< end` (a right edge).
    Until(i64),
}

impl Edge {
    pub fn new(a: SnapVertex, b: SnapVertex, rule: FillRule) -> Self {
        Edge::without_inverse(a, b, rule).with_inverse()
    }

    /// [`Edge::new`] without the division for `1 / |dy|` (NaN in its place), for an edge
    /// whose row bounds may never be asked for.
    #[inline(always)]
    pub fn without_inverse(a: SnapVertex, b: SnapVertex, rule: FillRule) -> Self {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let bias = if rule.includes(dx, dy) { 0 } else { 1 };
        Edge {
            a,
            b,
            dx,
            dy,
            bias,
            inverse_dy: f64::NAN,
        }
    }

    /// The edge with its `1 / |dy|` (0 for a horizontal edge).
    #[inline(always)]
    pub fn with_inverse(self) -> Self {
        let inverse_dy = if self.dy == 0 {
            0.0
        } else {
            1.0 / self.dy.abs() as f64
        };
        Edge { inverse_dy, ..self }
    }

    /// `E(p) = dx (p_y − a_y) − dy (p_x − a_x)` at a point in subpixel units.
    #[cfg(test)]
    pub fn value_at(&self, px: i64, py: i64) -> i64 {
        self.dx * (py - self.a.y) - self.dy * (px - self.a.x)
    }

    /// The columns whose centre `X = 256 col + 128` on the row with centre line `yc`
    /// satisfies `E(X, yc) ≥ bias`.
    #[inline(always)]
    pub fn columns(&self, yc: i64) -> Columns {
        // E(X) = c − dy (X − a_x), with c = dx (yc − a_y).
        let c = self.dx * (yc - self.a.y);
        match self.dy {
            0 if c >= self.bias => Columns::All,
            0 => Columns::None,
            dy if dy < 0 => Columns::From(self.first_passing(yc)),
            _ => Columns::Until(self.end_passing(yc)),
        }
    }

    /// A left edge's (`dy < 0`) bound on the row `yc`: the columns from this one pass.
    #[inline(always)]
    pub fn first_passing(&self, yc: i64) -> i64 {
        // |dy| (X − a_x) ≥ bias − c ⇔ X ≥ a_x + ⌈(bias − c) / |dy|⌉.
        let c = self.dx * (yc - self.a.y);
        let q = -divide_floor(c - self.bias, -self.dy, self.inverse_dy);
        first_column(self.a.x + q)
    }

    /// A right edge's (`dy > 0`) bound on the row `yc`: the columns before this one pass.
    #[inline(always)]
    pub fn end_passing(&self, yc: i64) -> i64 {
        // dy (X − a_x) ≤ c − bias ⇔ X ≤ a_x + ⌊(c − bias) / dy⌋.
        let c = self.dx * (yc - self.a.y);
        let q = divide_floor(c - self.bias, self.dy, self.inverse_dy);
        last_column(self.a.x + q) + 1
    }

    /// Whether the row `yc` lies within the edge's y extent (endpoints included).
    pub fn spans_row(&self, yc: i64) -> bool {
        self.a.y.min(self.b.y) <= yc && yc <= self.a.y.max(self.b.y)
    }
}

/// Smallest column whose centre `256 col + 128 ≥ x`: `⌈(x − 128) / 256⌉` (an arithmetic
/// shift is a floor division by 256).
pub(crate) fn first_column(x: i64) -> i64 {
    -((HALF_PIXEL - x) >> super::SUBPIXEL_BITS)
}

/// Largest column whose centre `256 col + 128 ≤ x`: `⌊(x − 128) / 256⌋`.
pub(crate) fn last_column(x: i64) -> i64 {
    (x - HALF_PIXEL) >> super::SUBPIXEL_BITS
}

/// The pixel columns (or rows) whose centres lie within `[low, high]` (subpixels), clipped to
/// `first..end`: empty when none does.
#[inline(always)]
pub(crate) fn centres_within(low: i64, high: i64, (first, end): (i64, i64)) -> std::ops::RangeInclusive<i64> {
    first_column(low).max(first)..=last_column(high).min(end - 1)
}

/// Quotients up to this size are estimated in floating point (see [`divide_floor`]).
const ESTIMATE_LIMIT: f64 = (1u64 << 50) as f64;

/// `⌊n / d⌋` for `d > 0`, exactly, given `inverse = 1 / d` (rounded). A row bound needs one
/// per edge; a 64-bit integer division costs tens of cycles, so the quotient is estimated
/// as `n · inverse` in f64 (relative error below 2⁻⁵¹: within 2 of the truth while it is
/// below 2⁵⁰) and corrected with the exact remainder. Larger quotients (an edge's line far
/// from the row) take the integer division, as does a NaN `inverse` (not computed).
#[inline(always)]
pub(crate) fn divide_floor(n: i64, d: i64, inverse: f64) -> i64 {
    let estimate = n as f64 * inverse;
    // (a NaN estimate, from an inverse not computed, divides too: the negated comparison
    // is what sends it there, in one test)
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(estimate.abs() < ESTIMATE_LIMIT) {
        return n.div_euclid(d);
    }
    // `estimate − ½` rounded to an integer: about the floor, so the corrections below rarely
    // run. |q · d| ≤ |n| + 3d: no overflow.
    let mut q = nearest_integer(estimate - 0.5).0;
    let mut r = n - q * d;
    while r < 0 {
        q -= 1;
        r += d;
    }
    while r >= d {
        q += 1;
        r -= d;
    }
    q
}

/// `x` rounded to the nearest integer, ties to even, for `|x| ≤ 2⁵¹`, as an integer and as a
/// double, by adding 1.5 · 2⁵²: the sum lies in [2⁵², 2⁵³), where doubles are the integers,
/// so its bits are the magic's plus the integer (an add and a subtract, where `as i64` also
/// tests for NaN and saturation, and `round_ties_even` is a library call without SSE4.1).
#[inline(always)]
pub(crate) fn nearest_integer(x: f64) -> (i64, f64) {
    const MAGIC: f64 = (3u64 << 51) as f64;
    let sum = x + MAGIC;
    (sum.to_bits() as i64 - MAGIC.to_bits() as i64, sum - MAGIC)
}

/// The centre of pixel row or column `i` in subpixel units: `256 i + 128`.
pub(crate) fn centre(i: i64) -> i64 {
    i * SUBPIXEL_SCALE + HALF_PIXEL
}

#[cfg(test)]
mod tests {
    use super::*;

    const TL: FillRule = FillRule::TopLeft;

    fn v(x: i64, y: i64) -> SnapVertex {
        SnapVertex { x, y, source: 0 }
    }

    /// `⌊n / d⌋` and `⌈n / d⌉` through [`divide_floor`].
    fn div_floor(n: i64, d: i64) -> i64 {
        divide_floor(n, d, 1.0 / d as f64)
    }

    fn div_ceil(n: i64, d: i64) -> i64 {
        -div_floor(-n, d)
    }

    #[test]
    fn integer_division_rounds_towards_the_named_side() {
        assert_eq!((div_floor(-7, 2), div_ceil(-7, 2)), (-4, -3));
        assert_eq!((div_floor(7, 2), div_ceil(7, 2)), (3, 4));
        assert_eq!((div_floor(6, 3), div_ceil(6, 3)), (2, 2));
    }

    #[test]
    fn estimated_division_equals_the_integer_division_over_the_whole_range() {
        // Near multiples of d (where an estimate rounds the wrong way), at the limits of the
        // module's ranges (|n| < 2^62, d ≤ 2^30), across the estimate's own limit, and
        // without an inverse.
        let mut next = crate::math::xorshift(0x9E37_79B9_7F4A_7C15);
        for _ in 0..200_000 {
            let d = (next() >> (34 + next() % 30)) as i64 + 1;
            let n_bits = 1 + next() % 62;
            let mut n = (next() >> (64 - n_bits)) as i64;
            if next().is_multiple_of(2) {
                n = -n;
            }
            let near = n / d * d + (next() % 5) as i64 - 2;
            for n in [n, near] {
                assert_eq!(div_floor(n, d), n.div_euclid(d), "{n} / {d}");
                // an inverse not computed: the integer division
                assert_eq!(divide_floor(n, d, f64::NAN), n.div_euclid(d), "{n} / {d}");
                assert_eq!(div_ceil(n, d), -(-n).div_euclid(d), "{n} / {d}");
            }
        }
        for x in [
            -1_i64 << 40,
            -257,
            -256,
            -129,
            -128,
            -127,
            0,
            127,
            128,
            129,
            383,
            384,
            1 << 40,
        ] {
            assert_eq!(
                first_column(x),
                (x - HALF_PIXEL).div_euclid(256) + i64::from((x - HALF_PIXEL).rem_euclid(256) != 0)
            );
            assert_eq!(last_column(x), (x - HALF_PIXEL).div_euclid(256));
        }
    }

    #[test]
    fn top_and_left_edges_have_bias_zero() {
        assert_eq!(Edge::new(v(0, 10), v(0, 0), TL).bias, 0, "left: going up");
        assert_eq!(
            Edge::new(v(0, 0), v(10, 0), TL).bias,
            0,
            "top: horizontal, going right"
        );
        assert_eq!(Edge::new(v(0, 0), v(0, 10), TL).bias, 1, "right: going down");
        assert_eq!(
            Edge::new(v(10, 0), v(0, 0), TL).bias,
            1,
            "bottom: horizontal, going left"
        );
    }

    #[test]
    fn the_gl_rule_includes_left_and_bottom_edges_in_image_coordinates() {
        let gl = FillRule::Gl;
        assert_eq!(Edge::new(v(0, 10), v(0, 0), gl).bias, 0, "left: going up");
        assert_eq!(Edge::new(v(0, 0), v(0, 10), gl).bias, 1, "right: going down");
        // GL's window y grows upwards: the image's bottom edge is its top edge.
        assert_eq!(
            Edge::new(v(10, 0), v(0, 0), gl).bias,
            0,
            "bottom: horizontal, going left"
        );
        assert_eq!(
            Edge::new(v(0, 0), v(10, 0), gl).bias,
            1,
            "top: horizontal, going right"
        );
    }

    #[test]
    fn column_bounds_equal_the_per_pixel_test() {
        // Slanted edges of both directions, tested against E ≥ bias per column.
        let edges = [
            Edge::new(v(300, 2000), v(-517, -33), TL),
            Edge::new(v(-517, -33), v(300, 2000), TL),
            Edge::new(v(128, 0), v(128, 1000), TL),
            Edge::new(v(128, 1000), v(128, 0), TL),
        ];
        for edge in edges {
            for row in -2..10 {
                let yc = centre(row);
                for col in -5..5 {
                    let inside = edge.value_at(centre(col), yc) >= edge.bias;
                    let allowed = match edge.columns(yc) {
                        Columns::All => true,
                        Columns::None => false,
                        Columns::From(first) => col >= first,
                        Columns::Until(end) => col < end,
                    };
                    assert_eq!(inside, allowed, "{edge:?} row {row} col {col}");
                }
            }
        }
    }
}
