//! Polygon setup: snap, drop repeated vertices, normalize the winding, check convexity.
//!
//! In: validated [`Vertex`]es.
//! Out: a [`Setup`]: the snapped polygon with positive signed area (clockwise on screen, y
//! down) as a list of [`Edge`]s, and its [`Shape`] (its screen [`Winding`], or degenerate, or
//! not convex). Fixed-size arrays: no allocation.
//! Invariant: for a `Shape::Convex` setup, every turn is a left turn or straight (integer
//! cross products `≥ 0`, no 180° reversals) and the edge directions go round exactly once
//! (`dy` changes sign exactly twice), i.e. the snapped polygon is convex.

use super::edge::{Edge, SnapVertex};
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
    Ok(match vertices.len() {
        3 => Setup::<3>::new(vertices, FillRule::TopLeft).shape,
        4 => Setup::<4>::new(vertices, FillRule::TopLeft).shape,
        5..=SMALL_POLYGON => Setup::<SMALL_POLYGON>::new(vertices, FillRule::TopLeft).shape,
        _ => Setup::<MAX_VERTICES>::new(vertices, FillRule::TopLeft).shape,
    })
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
    /// edges include or exclude the centres on them by `rule`.
    pub fn new(vertices: &[Vertex<'_>], rule: FillRule) -> Self {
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
        // Normalize: positive area (inside where every edge function is > 0).
        let winding = if area2 > 0 {
            Winding::Clockwise
        } else {
            points.reverse();
            Winding::CounterClockwise
        };
        setup.shape = if triangle || is_convex(points) {
            Shape::Convex(winding)
        } else {
            Shape::NotConvex
        };
        for i in 0..n {
            setup.edges[i] = Edge::new(points[i], points[(i + 1) % n], rule);
        }
        setup.count = n;
        setup
    }

    pub fn edges(&self) -> &[Edge] {
        &self.edges[..self.count]
    }

    /// Smallest and largest snapped y.
    pub fn y_extent(&self) -> (i64, i64) {
        let ys = self.edges().iter().map(|e| e.a.y);
        (ys.clone().min().unwrap_or(0), ys.max().unwrap_or(-1))
    }
}

/// Snaps into `out`, skipping a vertex equal to the previous one (and the last ones equal
/// to the first); returns how many remain.
fn snap_distinct(vertices: &[Vertex<'_>], out: &mut [SnapVertex]) -> usize {
    let mut n = 0;
    for (source, v) in vertices.iter().enumerate().take(out.len()) {
        let p = SnapVertex {
            x: snap_coord(v.x),
            y: snap_coord(v.y),
            source,
        };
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

/// Every turn left or straight, none doubling back, directions going round once.
fn is_convex(points: &[SnapVertex]) -> bool {
    let n = points.len();
    let edge = |i: usize| {
        let (a, b) = (points[i % n], points[(i + 1) % n]);
        (b.x - a.x, b.y - a.y)
    };
    let turns_ok = (0..n).all(|i| {
        let ((ax, ay), (bx, by)) = (edge(i), edge(i + 1));
        // cross = a × b ≥ 0 (left turn in y-down with positive area); a·b > 0 when straight.
        let cross = ax * by - ay * bx;
        cross > 0 || (cross == 0 && ax * bx + ay * by > 0)
    });
    turns_ok && dy_sign_changes(n, edge) == 2
}

/// How often the sign of `dy` changes going once round the polygon (zeros skipped).
fn dy_sign_changes(n: usize, edge: impl Fn(usize) -> (i64, i64)) -> usize {
    let signs = (0..n).map(|i| edge(i).1.signum()).filter(|&s| s != 0);
    let last = signs.clone().last().unwrap_or(0);
    signs
        .scan(last, |prev, s| {
            let changed = s != *prev;
            *prev = s;
            Some(changed)
        })
        .filter(|&c| c)
        .count()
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
}
