//! Polygon setup: snap, drop repeated vertices, normalize the winding, check convexity.
//!
//! In: validated [`Vertex`]es.
//! Out: a [`Setup`]: the snapped polygon with positive signed area (clockwise on screen, y
//! down) as a list of [`Edge`]s, and its [`Shape`] (its screen [`Winding`], or degenerate, or
//! not convex). Fixed-size arrays: no allocation. A triangle has its own set-up
//! ([`Setup::triangle`]: three corners need no search for repeated vertices, no convexity
//! test, and their doubled area fits an `i64`), the same as the general one's. A polygon that
//! can cover no pixel centre of the [`Window`] drawn (its snapped box holds none) is set up
//! without edges: it draws nothing, and its edges' divisions are not made.
//! Invariant: for a `Shape::Convex` setup, every turn is a left turn or straight (integer
//! cross products `≥ 0`, no 180° reversals) and the edge directions go round exactly once
//! (`dy` changes sign exactly twice), i.e. the snapped polygon is convex.

use super::edge::{Edge, SnapVertex, centres_within};
use super::vertex::{snap_coord, validate};
use super::{FillRule, Interpolation, MAX_VERTICES, Winding};
use crate::error::Error;

/// What a polygon is, after snapping.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// Convex, with positive area, drawn with this on-screen winding.
    Convex(Winding),
    /// All snapped vertices on one line (collinear or coincident): zero area, draws nothing.
    Degenerate,
    /// Concave, self-intersecting (star, bow tie) or doubling back after snapping: an error
    /// to draw.
    NotConvex,
}

/// Validates `vertices` (as for [`Interpolation::ScreenLinear`]) and says what they form, so a
/// caller can cull back faces or triangulate before drawing.
pub fn polygon_shape(vertices: &[Vertex<'_>]) -> Result<Shape, Error> {
    validate(vertices, Interpolation::ScreenLinear)?;
    let (rule, window) = (FillRule::TopLeft, Window::EVERYWHERE);
    Ok(match vertices.len() {
        3 => Setup::triangle(vertices, rule, window).shape,
        4 => Setup::<4>::new(vertices, rule, window).shape,
        5..=SMALL_POLYGON => Setup::<SMALL_POLYGON>::new(vertices, rule, window).shape,
        _ => Setup::<MAX_VERTICES>::new(vertices, rule, window).shape,
    })
}

/// The pixel centres a drawing can cover: columns `columns.0..columns.1` and rows
/// `rows.0..rows.1` (the rasterizer's target and window of rows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Window {
    pub columns: (i64, i64),
    pub rows: (i64, i64),
}

impl Window {
    /// Every centre of the plane (for a polygon's shape alone).
    pub const EVERYWHERE: Window = Window {
        columns: (i64::MIN, i64::MAX),
        rows: (i64::MIN, i64::MAX),
    };

    /// Whether the box around the snapped `points` holds a centre of the window: a centre the
    /// polygon covers lies in that box, so `false` means the polygon covers none.
    #[inline(always)]
    fn may_cover(&self, points: &[SnapVertex]) -> bool {
        let (mut low, mut high) = ((i64::MAX, i64::MAX), (i64::MIN, i64::MIN));
        for p in points {
            low = (low.0.min(p.x), low.1.min(p.y));
            high = (high.0.max(p.x), high.1.max(p.y));
        }
        // The centres within the box, as the rasterizer rounds them.
        !centres_within(low.0, high.0, self.columns).is_empty()
            && !centres_within(low.1, high.1, self.rows).is_empty()
    }
}

use super::Vertex;

/// A snapped, normalized polygon of at most `N` vertices (`N` small for the common
/// triangles and quads: the arrays are initialized per polygon, so their size is a cost).
pub(crate) struct Setup<const N: usize = MAX_VERTICES> {
    pub shape: Shape,
    edges: [Edge; N],
    count: usize,
}

/// Vertex count up to which a small [`Setup`] is used (one for triangles, one for quads, one
/// up to this count), by the rasterizer and [`polygon_shape`]: the arrays are initialized
/// per polygon, so their size is a cost.
pub(crate) const SMALL_POLYGON: usize = 8;

impl<const N: usize> Setup<N> {
    /// Snaps and classifies validated vertices (at most `N`, at most [`MAX_VERTICES`]); the
    /// edges include or exclude the centres on them by `rule`; none when the polygon can
    /// cover no centre of `window`.
    #[inline(always)]
    pub fn new(vertices: &[Vertex<'_>], rule: FillRule, window: Window) -> Self {
        let mut points = [SnapVertex::default(); N];
        let n = snap_distinct(vertices, &mut points);
        let mut setup = Setup {
            shape: Shape::Degenerate,
            edges: [Edge::default(); N],
            count: 0,
        };
        let points = &mut points[..n];
        // A triangle is collinear exactly when its area is zero, and convex otherwise.
        let triangle = n == 3;
        if n < 3 || (!triangle && collinear(points)) {
            return setup;
        }
        let area2 = twice_area(points);
        if area2 == 0 {
            // Not collinear, yet zero net area: a self-intersecting "bow tie".
            setup.shape = if triangle {
                Shape::Degenerate
            } else {
                Shape::NotConvex
            };
            return setup;
        }
        let winding = normalize(area2 > 0, points);
        setup.shape = if triangle || is_convex(points) {
            Shape::Convex(winding)
        } else {
            Shape::NotConvex
        };
        // A convex polygon that can cover no centre draws nothing; one that is not convex is
        // an error whatever it covers.
        if matches!(setup.shape, Shape::Convex(_)) && !window.may_cover(points) {
            return setup;
        }
        for i in 0..n {
            setup.edges[i] = Edge::new(points[i], points[next(i, n)], rule);
        }
        setup.count = n;
        setup
    }

    /// The edges, in order round the normalized polygon; none for a degenerate polygon or
    /// one that can cover no centre of the window.
    pub fn edges(&self) -> &[Edge] {
        &self.edges[..self.count]
    }

    /// Gives every edge its `1 / |dy|` ([`Edge::with_inverse`]), which the row bounds'
    /// divisions need ([`Setup::triangle`] leaves it out; [`Setup::new`] has it).
    #[inline(always)]
    pub fn add_inverses(&mut self) {
        for edge in &mut self.edges[..self.count] {
            if edge.inverse_dy.is_nan() {
                *edge = edge.with_inverse();
            }
        }
    }

    /// The setup with every edge's `1 / |dy|` ([`Setup::add_inverses`]).
    #[cfg(test)]
    pub fn with_inverses(mut self) -> Self {
        self.add_inverses();
        self
    }

    /// Smallest and largest snapped y (an empty extent when there are no edges).
    #[inline(always)]
    pub fn y_extent(&self) -> (i64, i64) {
        let ys = self.edges().iter().map(|e| e.a.y);
        (ys.clone().min().unwrap_or(0), ys.max().unwrap_or(-1))
    }
}

impl Setup<3> {
    /// [`Setup::new`] for a triangle of validated vertices, the same setup but for the edges'
    /// `1 / |dy|` ([`Setup::add_inverses`] adds them; a narrow triangle's rows need none,
    /// `narrow.rs`): three distinct
    /// corners are degenerate exactly when collinear, and a repeated corner makes the area
    /// zero too, so the doubled area alone decides (in `i64`: the coordinates are within
    /// ±2^29, so each product of differences is below 2^60).
    #[inline(always)]
    pub fn triangle(vertices: &[Vertex<'_>], rule: FillRule, window: Window) -> Self {
        let corner = |source: usize| snapped(&vertices[source], source);
        let mut points = [corner(0), corner(1), corner(2)];
        let [o, a, b] = points;
        let twice_area = (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
        let mut setup = Setup {
            shape: Shape::Degenerate,
            edges: [Edge::default(); 3],
            count: 0,
        };
        if twice_area == 0 {
            return setup;
        }
        let winding = normalize(twice_area > 0, &mut points);
        setup.shape = Shape::Convex(winding);
        if window.may_cover(&points) {
            let [p, q, r] = points;
            setup.edges = [
                Edge::without_inverse(p, q, rule),
                Edge::without_inverse(q, r, rule),
                Edge::without_inverse(r, p, rule),
            ];
            setup.count = 3;
        }
        setup
    }
}

/// Snaps into `out`, skipping a vertex equal to the previous one (and the last ones equal
/// to the first); returns how many remain.
fn snap_distinct(vertices: &[Vertex<'_>], out: &mut [SnapVertex]) -> usize {
    let mut n = 0;
    for (source, v) in vertices.iter().enumerate().take(out.len()) {
        let p = snapped(v, source);
        if n == 0 || !same_place(out[n - 1], p) {
            out[n] = p;
            n += 1;
        }
    }
    while n > 1 && same_place(out[n - 1], out[0]) {
        n -= 1;
    }
    n
}

/// Normalizes a polygon of nonzero area to positive area (inside where every edge function
/// is > 0): `points` reversed unless the area is `positive`. Returns its on-screen winding.
#[inline(always)]
fn normalize(positive: bool, points: &mut [SnapVertex]) -> Winding {
    if positive {
        Winding::Clockwise
    } else {
        points.reverse();
        Winding::CounterClockwise
    }
}

/// Caller's vertex `source`, `v`, on the subpixel grid.
#[inline(always)]
fn snapped(v: &Vertex<'_>, source: usize) -> SnapVertex {
    SnapVertex {
        x: snap_coord(v.x),
        y: snap_coord(v.y),
        source,
    }
}

fn same_place(a: SnapVertex, b: SnapVertex) -> bool {
    a.x == b.x && a.y == b.y
}

/// `2A = Σ (v_i − v_0) × (v_{i+1} − v_0)`, in i128 (up to 62 terms of 2^61).
fn twice_area(points: &[SnapVertex]) -> i128 {
    let o = points[0];
    let rel = |p: SnapVertex| ((p.x - o.x) as i128, (p.y - o.y) as i128);
    points
        .windows(2)
        .map(|w| {
            let ((ax, ay), (bx, by)) = (rel(w[0]), rel(w[1]));
            ax * by - ay * bx
        })
        .sum()
}

/// All points on one line through the first two (distinct) points.
fn collinear(points: &[SnapVertex]) -> bool {
    let (o, d) = (points[0], points[1]);
    let (dx, dy) = (d.x - o.x, d.y - o.y);
    points.iter().all(|p| dx * (p.y - o.y) == dy * (p.x - o.x))
}

/// The corner after corner `i` of `n`, round the polygon: a comparison, where `(i + 1) % n`
/// is an integer division (about 30 of them in a quad's convexity test, per quad per band).
#[inline(always)]
fn next(i: usize, n: usize) -> usize {
    if i + 1 >= n { 0 } else { i + 1 }
}

/// Every turn left or straight, none doubling back, directions going round once: one pass
/// over the edges, each turn from the edge before (the last edge's before the first), and
/// the sign changes of `dy` counted from the last nonzero one (found looking back from the
/// last edge, usually at once; zeros skipped).
fn is_convex(points: &[SnapVertex]) -> bool {
    let n = points.len();
    // edge i, from corner i to the next (i < n)
    let edge = |i: usize| {
        let (a, b) = (points[i], points[next(i, n)]);
        (b.x - a.x, b.y - a.y)
    };
    let mut before = edge(n - 1);
    let mut sign = (0..n)
        .rev()
        .map(|i| edge(i).1.signum())
        .find(|&s| s != 0)
        .unwrap_or(0);
    let mut changes = 0;
    for i in 0..n {
        let (ax, ay) = before;
        let (bx, by) = edge(i);
        // cross = a × b ≥ 0 (left turn in y-down with positive area); a·b > 0 when straight.
        let cross = ax * by - ay * bx;
        if !(cross > 0 || (cross == 0 && ax * bx + ay * by > 0)) {
            return false;
        }
        let s = by.signum();
        if s != 0 {
            changes += usize::from(s != sign);
            sign = s;
        }
        before = (bx, by);
    }
    changes == 2
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(points: &[(f64, f64)]) -> Shape {
        let vs: Vec<Vertex<'_>> = points.iter().map(|&(x, y)| Vertex::new(x, y, 0.0, &[])).collect();
        polygon_shape(&vs).unwrap()
    }

    #[test]
    fn clockwise_on_screen_is_positive_area_with_y_down() {
        assert_eq!(
            shape(&[(0.0, 0.0), (4.0, 0.0), (0.0, 4.0)]),
            Shape::Convex(Winding::Clockwise)
        );
        assert_eq!(
            shape(&[(0.0, 0.0), (0.0, 4.0), (4.0, 0.0)]),
            Shape::Convex(Winding::CounterClockwise)
        );
    }

    #[test]
    fn concave_star_and_spike_are_not_convex() {
        let concave = [(0.0, 0.0), (4.0, 0.0), (1.0, 1.0), (0.0, 4.0)];
        assert_eq!(shape(&concave), Shape::NotConvex);
        // A pentagram: every turn the same way, but winding twice.
        let star: Vec<(f64, f64)> = (0..5)
            .map(|k| {
                let a = (k as f64) * 4.0 * std::f64::consts::PI / 5.0;
                (10.0 + 8.0 * a.cos(), 10.0 + 8.0 * a.sin())
            })
            .collect();
        assert_eq!(shape(&star), Shape::NotConvex);
        let spike = [(0.0, 0.0), (4.0, 0.0), (2.0, 0.0), (2.0, 3.0)];
        assert_eq!(shape(&spike), Shape::NotConvex);
    }

    #[test]
    fn collinear_ghost_vertex_and_repeated_vertices_are_convex() {
        let ghost = [(0.0, 0.0), (2.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)];
        assert_eq!(shape(&ghost), Shape::Convex(Winding::Clockwise));
        let repeated = [(0.0, 0.0), (0.0, 0.0), (4.0, 0.0), (0.0, 4.0), (0.0, 0.0)];
        assert_eq!(shape(&repeated), Shape::Convex(Winding::Clockwise));
    }

    #[test]
    fn bow_tie_with_zero_net_area_is_not_convex() {
        assert_eq!(
            shape(&[(0.0, 0.0), (20.0, 20.0), (20.0, 0.0), (0.0, 20.0)]),
            Shape::NotConvex
        );
    }

    #[test]
    fn collinear_and_coincident_polygons_are_degenerate() {
        assert_eq!(shape(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)]), Shape::Degenerate);
        assert_eq!(shape(&[(3.0, 3.0); 3]), Shape::Degenerate);
        assert_eq!(
            shape(&[(0.0, 0.0), (0.001, 0.0), (0.0, 0.001)]),
            Shape::Degenerate
        );
    }

    /// A coordinate in pixels: often on a coarse grid (so corners repeat and line up), or
    /// anywhere near the small windows below, or far off within the guard band.
    fn coordinate() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            (-2_i32..10).prop_map(|k| f64::from(k) * 1.5),
            -4.0..24.0_f64,
            (-4.0..24.0_f64).prop_map(|x| x / 256.0),
            -super::super::MAX_COORD..super::super::MAX_COORD,
        ]
    }

    /// The definition the one-pass [`is_convex`] implements, written out as it reads: every
    /// corner's turn, then the changes of sign of the nonzero `dy`s counted going round.
    fn convex_by_definition(points: &[SnapVertex]) -> bool {
        let n = points.len();
        let edge = |i: usize| {
            let (a, b) = (points[i % n], points[(i + 1) % n]);
            (b.x - a.x, b.y - a.y)
        };
        let turns = (0..n).all(|i| {
            let ((ax, ay), (bx, by)) = (edge(i), edge(i + 1));
            let cross = ax * by - ay * bx;
            cross > 0 || (cross == 0 && ax * bx + ay * by > 0)
        });
        let signs: Vec<i64> = (0..n).map(|i| edge(i).1.signum()).filter(|&s| s != 0).collect();
        let changes = (0..signs.len())
            .filter(|&k| signs[k] != signs[(k + signs.len() - 1) % signs.len()])
            .count();
        turns && changes == 2
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::config(3000))]

        /// [`is_convex`] against its definition, on polygons of 3 to 8 corners on a coarse
        /// grid (so that corners repeat, line up, turn back and cross) in both windings.
        #[test]
        fn the_one_pass_convexity_test_is_the_definition(
            corners in proptest::collection::vec((-3_i64..4, -3_i64..4), 3..=8),
        ) {
            let points: Vec<SnapVertex> = corners
                .iter()
                .enumerate()
                .map(|(source, &(x, y))| SnapVertex { x: x * 256, y: y * 256, source })
                .collect();
            let reversed: Vec<SnapVertex> = points.iter().rev().copied().collect();
            for polygon in [&points, &reversed] {
                proptest::prop_assert_eq!(is_convex(polygon), convex_by_definition(polygon));
            }
        }

        /// The triangle's own set-up against the general one (snapping, searching for
        /// repeated corners, the area in i128): the same shape always; the same edges, or
        /// none only where no centre of the window passes every edge's test.
        #[test]
        fn the_triangle_set_up_is_the_general_one_and_leaves_out_only_triangles_covering_no_centre(
            corners in proptest::collection::vec((coordinate(), coordinate()), 3),
            gl in proptest::bool::ANY,
            (width, first_row, rows) in (1_i64..20, -2_i64..12, 1_i64..12),
        ) {
            let rule = if gl { FillRule::Gl } else { FillRule::TopLeft };
            let vertices: Vec<Vertex<'_>> =
                corners.iter().map(|&(x, y)| Vertex::new(x, y, 0.0, &[])).collect();
            let window = Window { columns: (0, width), rows: (first_row, first_row + rows) };
            let general = Setup::<3>::new(&vertices, rule, Window::EVERYWHERE);
            let bare = Setup::triangle(&vertices, rule, Window::EVERYWHERE);
            proptest::prop_assert!(bare.edges().iter().all(|e| e.inverse_dy.is_nan()));
            let everywhere = bare.with_inverses();
            let within = Setup::triangle(&vertices, rule, window).with_inverses();
            let general_within = Setup::<3>::new(&vertices, rule, window);
            for setup in [&everywhere, &within, &general_within] {
                proptest::prop_assert_eq!(setup.shape, general.shape);
            }
            proptest::prop_assert_eq!(everywhere.edges(), general.edges());
            proptest::prop_assert_eq!(within.edges(), general_within.edges());
            if within.edges().is_empty() {
                for row in window.rows.0..window.rows.1 {
                    for column in window.columns.0..window.columns.1 {
                        let (x, y) = (super::super::edge::centre(column), super::super::edge::centre(row));
                        let covered = !general.edges().is_empty()
                            && general.edges().iter().all(|e| e.value_at(x, y) >= e.bias);
                        proptest::prop_assert!(!covered, "centre ({}, {}) covered", column, row);
                    }
                }
            } else {
                proptest::prop_assert_eq!(within.edges(), general.edges());
            }
        }
    }
}
