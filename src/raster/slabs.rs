//! A convex polygon's rows slab by slab: between two consecutive vertex heights, one left
//! edge and one right edge bound every row, so a row there needs those two edges' bounds,
//! not every edge's.
//!
//! In: a normalized convex polygon's [`Edge`]s (snapped, 1/256 pixel) and the window of rows
//! drawn. Out: its rows whose centres lie within its y extent, in increasing `y`, each with
//! its [`Sides`]: the left and right edge of its slab, or none on a row through a vertex
//! height (there every edge bounds the row). A triangle's two slabs are found without the
//! walk's search ([`TriangleSlabs`]): above its middle vertex the two edges from the top
//! vertex, below it the two edges to the bottom vertex.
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

/// A triangle's [`Slabs`] by its vertex heights, for rows given one by one: the rows
/// strictly between the top and the middle vertex height are bounded by the two edges from
/// the top vertex, those strictly between the middle and the bottom one by the two edges to
/// the bottom vertex; a row through a vertex height by every edge.
pub(crate) struct TriangleSlabs<'e> {
    /// The snapped heights of the top, middle and bottom vertices.
    heights: [i64; 3],
    /// The left and right edge of the upper slab, then of the lower one.
    upper: (&'e Edge, &'e Edge),
    lower: (&'e Edge, &'e Edge),
}

impl<'e> TriangleSlabs<'e> {
    /// The slabs of a normalized triangle with positive area (`edges[i]` runs from vertex `i`
    /// to vertex `i + 1`), so its top and bottom heights differ.
    #[inline(always)]
    pub fn new(edges: &'e [Edge; 3]) -> Self {
        let y = |i: usize| edges[i].a.y;
        // the first highest vertex, a lowest one other than it, and the third
        let top = if y(1) < y(0) { 1 } else { 0 };
        let top = if y(2) < y(top) { 2 } else { top };
        let bottom = if y((top + 1) % 3) >= y((top + 2) % 3) {
            (top + 1) % 3
        } else {
            (top + 2) % 3
        };
        let middle = 3 - top - bottom;
        // the edge joining vertices i and j: edge i when it runs i → j, else edge j
        let joining = |i: usize, j: usize| if (i + 1) % 3 == j { &edges[i] } else { &edges[j] };
        let long = joining(top, bottom);
        // The long edge spans every row, so it is not horizontal; the slab's other edge is
        // on the other side.
        let sides = |short: &'e Edge| if long.dy < 0 { (long, short) } else { (short, long) };
        TriangleSlabs {
            heights: [y(top), y(middle), y(bottom)],
            upper: sides(joining(top, middle)),
            lower: sides(joining(middle, bottom)),
        }
    }

    /// The sides bounding the row with centre line `yc` (within the triangle's y extent).
    #[inline(always)]
    pub fn sides(&self, yc: i64) -> Sides<'e> {
        let [top, middle, bottom] = self.heights;
        match yc.cmp(&middle) {
            std::cmp::Ordering::Less => (yc != top).then_some(self.upper),
            std::cmp::Ordering::Greater => (yc != bottom).then_some(self.lower),
            std::cmp::Ordering::Equal => None,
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
    /// vertices, and edges come out horizontal) or anywhere; `n` of them.
    fn corners_of(n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<(f64, f64)>> {
        (
            n,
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

    /// [`corners_of`] 3 to [`SMALL_POLYGON`] corners.
    fn corners() -> impl Strategy<Value = Vec<(f64, f64)>> {
        corners_of(3..=SMALL_POLYGON)
    }

    proptest! {
        #![proptest_config(crate::testing::config(2000))]

        /// A triangle's slabs found from its three heights give every row the sides the
        /// walk gives it (the same edges, and none on a row through a vertex height):
        /// triangles anywhere and on the half-pixel grid, where rows pass through vertices and
        /// edges come out horizontal, under both fill rules.
        #[test]
        fn a_triangles_slabs_from_its_heights_are_the_walks_row_by_row(
            corners in corners_of(3..=3),
            gl in proptest::bool::ANY,
        ) {
            let rule = if gl { FillRule::Gl } else { FillRule::TopLeft };
            let vertices: Vec<Vertex<'_>> =
                corners.iter().map(|&(x, y)| Vertex::new(x, y, 0.0, &[])).collect();
            let setup = Setup::triangle(&vertices, rule, Window::EVERYWHERE).with_inverses();
            prop_assume!(matches!(setup.shape, Shape::Convex(_)));
            let Ok(edges) = <&[Edge; 3]>::try_from(setup.edges()) else {
                // (no edges: the triangle's box holds no centre)
                return Ok(());
            };
            let slabs = TriangleSlabs::new(edges);
            let mut rows = 0;
            for (row, sides) in Slabs::new(edges, (-10, 40)) {
                prop_assert_eq!(slabs.sides(row.yc), sides, "row {}", row.y);
                rows += 1;
            }
            prop_assume!(rows > 0);
        }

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
