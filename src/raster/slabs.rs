//! A convex polygon's rows slab by slab: between two consecutive vertex heights, one left
//! edge and one right edge bound every row, so a row there needs those two edges' bounds,
//! not every edge's.
//!
//! In: a normalized convex polygon's [`Edge`]s (snapped, 1/256 pixel) and the window of rows
//! drawn. Out: its rows whose centres lie within its y extent, in increasing `y`, each with
//! its [`Sides`]: the left and right edge of its slab, or none on a row through a vertex
//! height (there every edge bounds the row).
//! Invariant: on a row strictly between two consecutive vertex heights, a centre passes
//! every edge's test exactly when it passes the two sides' tests. The row meets the polygon
//! in the segment between the sides' crossings, which touches no other edge's line: that
//! line meets the polygon in the edge itself, which does not reach the row. So inside the
//! segment every other edge function is positive, an integer `≥ 1 ≥` its bias. (Where a
//! turn is straight, the line holds the edges in line with it too; a side among them has
//! the same direction, so the same test up to a positive factor and the same bias.)

use super::edge::{Edge, centre, centres_within};

/// The row being drawn: its index and centre line in subpixel units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Row {
    pub y: u32,
    pub yc: i64,
}

impl Row {
    /// Row `y` (within the target: `0 ≤ y < 16384`).
    pub fn at(y: i64) -> Row {
        Row {
            y: y as u32,
            yc: centre(y),
        }
    }
}

/// What bounds a row: its slab's left edge (`dy < 0`) and right edge (`dy > 0`), or `None`
/// for every edge (a row through a vertex height).
pub(crate) type Sides<'e> = Option<(&'e Edge, &'e Edge)>;

/// Where the walk is: on the row of a vertex height, or in the slab up to one.
#[derive(Clone, Copy)]
enum Part {
    /// The rows strictly above this vertex height have been given.
    Below(i64),
    /// The row through this vertex height (if a centre lies on it) has been given.
    On(i64),
}

/// The rows of a convex polygon ([`Slabs::new`]), with their [`Sides`].
pub(crate) struct Slabs<'e> {
    edges: &'e [Edge],
    window: (i64, i64),
    part: Part,
    rows: std::ops::RangeInclusive<i64>,
    sides: Sides<'e>,
}

impl<'e> Slabs<'e> {
    /// The rows of the polygon with `edges` (normalized and convex, or none) within rows
    /// `window.0..window.1`.
    pub fn new(edges: &'e [Edge], window: (i64, i64)) -> Self {
        let top = edges.iter().map(|e| e.a.y).min().unwrap_or(i64::MAX);
        Slabs {
            edges,
            window,
            part: Part::Below(top),
            // empty: the first call moves on to the row through the top vertex
            rows: std::ops::RangeInclusive::new(1, 0),
            sides: None,
        }
    }

    /// The smallest vertex height above `y`, if any.
    #[inline(always)]
    fn next_height(&self, y: i64) -> Option<i64> {
        self.edges.iter().map(|e| e.a.y).filter(|&h| h > y).min()
    }

    /// The left and right edges spanning the heights `low..high` (no vertex height between).
    #[inline(always)]
    fn sides_between(&self, low: i64, high: i64) -> Sides<'e> {
        let left = self
            .edges
            .iter()
            .find(|e| e.dy < 0 && e.b.y <= low && e.a.y >= high);
        let right = self
            .edges
            .iter()
            .find(|e| e.dy > 0 && e.a.y <= low && e.b.y >= high);
        left.zip(right)
    }
}

impl<'e> Iterator for Slabs<'e> {
    type Item = (Row, Sides<'e>);

    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if let Some(y) = self.rows.next() {
                return Some((Row::at(y), self.sides));
            }
            match self.part {
                Part::Below(height) => {
                    self.rows = centres_within(height, height, self.window);
                    self.sides = None;
                    self.part = Part::On(height);
                }
                Part::On(low) => {
                    // past the window's last centre, or the polygon's lowest vertex: done
                    if low >= centre(self.window.1 - 1) {
                        return None;
                    }
                    let high = self.next_height(low)?;
                    self.rows = centres_within(low + 1, high - 1, self.window);
                    self.sides = match self.rows.is_empty() {
                        true => None,
                        false => self.sides_between(low, high),
                    };
                    self.part = Part::Below(high);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::polygon::{SMALL_POLYGON, Setup, Shape, Window};
    use crate::raster::{FillRule, Vertex};
    use proptest::prelude::*;

    /// Whether the centre of column `column` on `row` passes the edge's test `E ≥ bias`.
    fn passes(edge: &Edge, column: i64, row: Row) -> bool {
        edge.value_at(centre(column), row.yc) >= edge.bias
    }

    /// A convex polygon's corners: `n` points round an ellipse, at angles sorted; on a
    /// half-pixel grid (`coarse`: corners at pixel centres' heights, so rows pass through
    /// vertices, and edges come out horizontal) or anywhere.
    fn corners() -> impl Strategy<Value = Vec<(f64, f64)>> {
        (
            3_usize..=SMALL_POLYGON,
            (-3.0..15.0_f64, -3.0..15.0_f64),
            (0.3..12.0_f64, 0.3..12.0_f64),
            proptest::bool::ANY,
        )
            .prop_flat_map(|(n, centre, radii, coarse)| {
                proptest::collection::vec(0.0..std::f64::consts::TAU, n).prop_map(move |mut angles| {
                    angles.sort_by(f64::total_cmp);
                    let point = |a: f64| (centre.0 + radii.0 * a.cos(), centre.1 + radii.1 * a.sin());
                    let grid = |v: f64| if coarse { (v * 2.0).round() / 2.0 } else { v };
                    angles
                        .iter()
                        .map(|&a| point(a))
                        .map(|(x, y)| (grid(x), grid(y)))
                        .collect()
                })
            })
    }

    proptest! {
        #![proptest_config(crate::testing::config(2000))]

        /// The slab walk against every edge's test on every row: the same rows (those whose
        /// centres lie within the polygon's y extent, in the window), and on a row given two
        /// sides, exactly the centres that pass every edge pass those two; the sides are the
        /// one left and one right edge spanning the row (the edges the lecture's path
        /// interpolates along).
        #[test]
        fn between_vertex_heights_two_sides_bound_the_row_exactly_as_every_edge_does(
            corners in corners(),
            gl in proptest::bool::ANY,
            (first_row, rows) in (0_i64..16, 0_i64..20),
        ) {
            let rule = if gl { FillRule::Gl } else { FillRule::TopLeft };
            let vertices: Vec<Vertex<'_>> =
                corners.iter().map(|&(x, y)| Vertex::new(x, y, 0.0, &[])).collect();
            let setup = Setup::<SMALL_POLYGON>::new(&vertices, rule, Window::EVERYWHERE);
            prop_assume!(matches!(setup.shape, Shape::Convex(_)));
            let edges = setup.edges();
            // (no edges: the polygon's box holds no centre)
            prop_assume!(!edges.is_empty());
            let window = (first_row, first_row + rows);
            let heights = edges.iter().map(|e| e.a.y);
            let (top, bottom) = (heights.clone().min().unwrap(), heights.max().unwrap());
            let walked: Vec<(Row, Sides<'_>)> = Slabs::new(edges, window).collect();
            let expected: Vec<i64> = centres_within(top, bottom, window).collect();
            let rows_walked: Vec<i64> = walked.iter().map(|(row, _)| i64::from(row.y)).collect();
            prop_assert_eq!(rows_walked, expected);
            for (row, sides) in walked {
                prop_assert_eq!(row.yc, centre(i64::from(row.y)));
                let on_a_vertex = edges.iter().any(|e| e.a.y == row.yc);
                prop_assert_eq!(sides.is_none(), on_a_vertex, "row {}", row.y);
                let Some((left, right)) = sides else {
                    continue;
                };
                let spanning = |e: &&Edge| e.a.y.min(e.b.y) <= row.yc && row.yc <= e.a.y.max(e.b.y);
                let lefts: Vec<&Edge> = edges.iter().filter(|e| e.dy < 0).filter(spanning).collect();
                let rights: Vec<&Edge> = edges.iter().filter(|e| e.dy > 0).filter(spanning).collect();
                prop_assert_eq!(lefts, vec![left]);
                prop_assert_eq!(rights, vec![right]);
                for column in -40..60 {
                    let every_edge = edges.iter().all(|e| passes(e, column, row));
                    let two_sides = passes(left, column, row) && passes(right, column, row);
                    prop_assert_eq!(two_sides, every_edge, "column {} row {}", column, row.y);
                    prop_assert_eq!(column >= left.first_passing(row.yc), passes(left, column, row));
                    prop_assert_eq!(column < right.end_passing(row.yc), passes(right, column, row));
                }
            }
        }
    }
}
