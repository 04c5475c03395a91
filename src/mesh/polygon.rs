//! Geometry of one polygon given by its corner positions.
//!
//! In: the corners `p_0 … p_{n−1}` of a polygon (n ≥ 3 for a meaningful answer), in
//! counter-clockwise order seen from the front.
//! Out: Newell's normal vector, the unit face normal, the area, the centre (vertex average),
//! corner angles, convexity and planarity tests, and the projection on the best-fit plane
//! (which `triangulate` clips ears on).
//!
//! Invariants: nothing here returns a NaN. A zero-area polygon (collinear or coincident corners,
//! area below [`DEGENERATE_RELATIVE_AREA`] × its extent²) has no face normal (`None`); it is
//! planar and not convex.

use crate::math::try_normalize;
use glam::{DVec2, DVec3};
use std::f64::consts::TAU;

/// A polygon whose area is below this fraction of its squared extent (the longest side of its
/// bounding box) is degenerate: it has no face normal.
pub const DEGENERATE_RELATIVE_AREA: f64 = 1e-12;

/// Newell's vector `Σ (p_i − c) × (p_{i+1} − c)` with `c` the vertex average: normal to the
/// best-fit plane, of length twice the area for a planar polygon; robust for n-gons, concave or
/// slightly non-planar ones.
pub fn newell_vector(points: &[DVec3]) -> DVec3 {
    let centre = polygon_centre(points);
    let n = points.len();
    (0..n)
        .map(|i| (points[i] - centre).cross(points[(i + 1) % n] - centre))
        .sum()
}

/// Side of the polygon's bounding box that is longest (0 for fewer than two distinct points).
pub fn extent(points: &[DVec3]) -> f64 {
    let (lo, hi) = points
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
    if points.is_empty() {
        0.0
    } else {
        (hi - lo).max_element()
    }
}

/// The unit face normal `N = newell / |newell|`, or `None` for a degenerate polygon.
pub fn face_normal(points: &[DVec3]) -> Option<DVec3> {
    let newell = newell_vector(points);
    let size = extent(points);
    // area = |newell| / 2 must exceed DEGENERATE_RELATIVE_AREA · extent²
    let area = newell.length() / 2.0;
    if area.is_nan() || area <= DEGENERATE_RELATIVE_AREA * size * size {
        return None;
    }
    try_normalize(newell)
}

/// Area of a planar polygon, `|newell| / 2` (for a non-planar one: the area of its projection
/// on the best-fit plane).
pub fn polygon_area(points: &[DVec3]) -> f64 {
    newell_vector(points).length() / 2.0
}

/// The lecture's "middle of the polygon": the vertex average `Σ p_i / n` (the origin for an
/// empty list).
pub fn polygon_centre(points: &[DVec3]) -> DVec3 {
    centre_of(points.iter().copied())
}

/// The vertex average of `points` (zero for none), summed in order.
pub(crate) fn centre_of(points: impl ExactSizeIterator<Item = DVec3>) -> DVec3 {
    let count = points.len();
    if count == 0 {
        return DVec3::ZERO;
    }
    points.sum::<DVec3>() / count as f64
}

/// Interior angle (radians) at corner `i`, between the edges towards its neighbours:
/// `atan2(|a × b|, a · b)`, 0 when an edge has zero length.
pub fn corner_angle(points: &[DVec3], i: usize) -> f64 {
    let n = points.len();
    let a = points[(i + n - 1) % n] - points[i];
    let b = points[(i + 1) % n] - points[i];
    if a == DVec3::ZERO || b == DVec3::ZERO {
        return 0.0;
    }
    a.cross(b).length().atan2(a.dot(b))
}

/// Whether every corner lies within `tolerance × extent` of the best-fit plane (through the
/// vertex average, normal to Newell's vector). Triangles and degenerate polygons are planar.
pub fn is_planar(points: &[DVec3], tolerance: f64) -> bool {
    planarity_deviation(points) <= tolerance
}

/// Largest distance of a corner from the best-fit plane, divided by the extent (0 for
/// degenerate polygons).
pub fn planarity_deviation(points: &[DVec3]) -> f64 {
    let Some(normal) = face_normal(points) else {
        return 0.0;
    };
    let centre = polygon_centre(points);
    let farthest = points
        .iter()
        .map(|&p| (p - centre).dot(normal).abs())
        .fold(0.0, f64::max);
    farthest / extent(points)
}

/// Whether the polygon, projected on its best-fit plane, is convex and simple: every turn goes
/// the same way (the sine of each turning angle, `(e_prev × e_next)·N / (|e_prev||e_next|)`, is
/// at least `−tolerance`) and the boundary winds once (turning angles sum to 2π). Repeated
/// corners are skipped. A degenerate polygon is not convex.
pub fn is_convex(points: &[DVec3], tolerance: f64) -> bool {
    let Some(flat) = project_on_plane(points) else {
        return false;
    };
    let flat = without_repeats(&flat);
    let n = flat.len();
    if n < 3 {
        return false;
    }
    let mut total_turn = 0.0;
    for i in 0..n {
        let before = (flat[i] - flat[(i + n - 1) % n]).normalize();
        let after = (flat[(i + 1) % n] - flat[i]).normalize();
        let sine = before.perp_dot(after);
        if sine < -tolerance {
            return false;
        }
        total_turn += sine.atan2(before.dot(after));
    }
    // one counter-clockwise winding: Σ turning angles = 2π
    (total_turn - TAU).abs() < TAU / 4.0
}

/// The corners in 2-D coordinates on the best-fit plane, oriented so that the polygon is
/// counter-clockwise; `None` for a degenerate polygon.
pub fn project_on_plane(points: &[DVec3]) -> Option<Vec<DVec2>> {
    let normal = face_normal(points)?;
    // an orthonormal basis (u, v) with u × v = N
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let centre = polygon_centre(points);
    Some(
        points
            .iter()
            .map(|&p| DVec2::new((p - centre).dot(u), (p - centre).dot(v)))
            .collect(),
    )
}

fn without_repeats(points: &[DVec2]) -> Vec<DVec2> {
    let n = points.len();
    (0..n)
        .filter(|&i| points[i] != points[(i + 1) % n])
        .map(|i| points[i])
        .collect()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn square() -> Vec<DVec3> {
        vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]
    }

    /// An L-shaped hexagon in the z = 0 plane (concave at corner 3); triangulate's tests use it too.
    pub(crate) fn l_shape() -> Vec<DVec3> {
        [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]
        .iter()
        .map(|&(x, y)| DVec3::new(x, y, 0.0))
        .collect()
    }

    #[test]
    fn newell_normal_of_counter_clockwise_square_is_plus_z_and_length_twice_area() {
        assert_eq!(face_normal(&square()), Some(DVec3::Z));
        assert!((newell_vector(&l_shape()).length() - 6.0).abs() < 1e-12);
        assert!((polygon_area(&l_shape()) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn collinear_and_coincident_polygons_have_no_face_normal() {
        assert_eq!(face_normal(&[DVec3::ZERO, DVec3::X, DVec3::X * 2.0]), None);
        assert_eq!(face_normal(&[DVec3::ONE, DVec3::ONE, DVec3::ONE]), None);
        assert_eq!(face_normal(&[DVec3::ZERO, DVec3::X, DVec3::X, DVec3::ZERO]), None);
    }

    #[test]
    fn convexity_rejects_the_l_shape_and_a_pentagram_and_accepts_the_square() {
        assert!(is_convex(&square(), 1e-9));
        assert!(!is_convex(&l_shape(), 1e-9));
        let star: Vec<DVec3> = (0..5)
            .map(|k| {
                let t = TAU * (2 * k) as f64 / 5.0;
                DVec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        assert!(!is_convex(&star, 1e-9));
    }

    #[test]
    fn a_lifted_corner_makes_a_quad_non_planar() {
        let mut quad = square();
        assert!(is_planar(&quad, 1e-9));
        quad[2].z = 0.1;
        assert!(!is_planar(&quad, 1e-3));
        assert!(is_planar(&quad, 0.1));
    }

    #[test]
    fn corner_angles_of_a_square_are_right_angles() {
        for i in 0..4 {
            assert!((corner_angle(&square(), i) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        }
    }
}
