//! The shading lecture's small computations on given vertex data (worked-solution
//! arithmetic, not rendering).
//!
//! In: a [`Polygon`] (vertex positions, counter-clockwise seen from outside), a point in a
//! triangle, per-vertex attributes (colours or normals as 3-vectors), face normals.
//! Out: the face normal (Newell's method), the vertex normal `N_v = Σ N_i / |Σ N_i|`,
//! barycentric coordinates, an attribute interpolated by barycentric weights and by the
//! lecture's route (along two edges, then across the scanline) as a [`ScanlineRoute`].
//!
//! Invariants: a polygon has ≥ 3 vertices and a non-zero area; a located point is inside
//! its triangle (barycentric coordinates ≥ 0, summing to 1). For a triangle, the two
//! interpolation routes agree (linear interpolation in the plane is unique).

use crate::exercise::givens::PointGiven;
use crate::math::{normalized_sum, try_normalize};
use glam::DVec3;

/// How far outside `[0, 1]` a barycentric coordinate may stray by rounding.
pub const INSIDE_TOLERANCE: f64 = 1e-9;

#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    pub vertices: Vec<DVec3>,
    /// The unit face normal (given, or Newell's from the vertices).
    pub normal: DVec3,
    /// Whether the face normal was given rather than computed.
    pub normal_given: bool,
}

/// Newell's normal: `Σ (P_i × P_{i+1})`, twice the vector area (the cross product of two
/// edges for a triangle).
pub fn area_vector(vertices: &[DVec3]) -> DVec3 {
    let next = vertices.iter().cycle().skip(1);
    vertices.iter().zip(next).map(|(a, b)| a.cross(*b)).sum()
}

impl Polygon {
    pub fn new(vertices: Vec<DVec3>, face_normal: Option<DVec3>) -> Result<Self, String> {
        if vertices.len() < 3 {
            return Err(format!(
                "a polygon needs at least 3 vertices, found {}",
                vertices.len()
            ));
        }
        let size = vertices.iter().map(|v| v.length()).fold(1.0, f64::max);
        let area = area_vector(&vertices);
        if area.length() <= 1e-12 * size * size {
            return Err("the polygon has zero area (its vertices coincide or are collinear)".into());
        }
        let normal = match face_normal {
            Some(n) => try_normalize(n).ok_or("the face normal is a zero vector")?,
            None => area.normalize(),
        };
        Ok(Polygon {
            vertices,
            normal,
            normal_given: face_normal.is_some(),
        })
    }

    /// The centre used by flat shading: the average of the vertices.
    pub fn centre(&self) -> DVec3 {
        self.vertices.iter().sum::<DVec3>() / self.vertices.len() as f64
    }

    /// The three vertices, when the polygon is a triangle.
    pub fn triangle(&self) -> Option<[DVec3; 3]> {
        self.vertices.as_slice().try_into().ok()
    }
}

/// Barycentric coordinates of a point given either way; errors say why it cannot be used.
pub fn locate_point(polygon: &Polygon, given: PointGiven) -> Result<[f64; 3], String> {
    let tri = polygon.triangle().ok_or_else(|| {
        format!(
            "a point needs a triangle (3 vertices), found {}",
            polygon.vertices.len()
        )
    })?;
    let lambda = match given {
        PointGiven::Barycentric(b) => {
            let sum: f64 = b.iter().sum();
            if (sum - 1.0).abs() > INSIDE_TOLERANCE {
                return Err(format!(
                    "barycentric coordinates must sum to 1, these sum to {sum}"
                ));
            }
            b
        }
        PointGiven::Position(p) => barycentric_of_position(&tri, p)?,
    };
    if lambda.iter().any(|&l| l < -INSIDE_TOLERANCE) {
        return Err("the point is outside the triangle".into());
    }
    Ok(lambda)
}

/// `λ_i = area(P, P_{i+1}, P_{i+2}) / area(P_0, P_1, P_2)`, signed along the face normal.
fn barycentric_of_position(tri: &[DVec3; 3], p: DVec3) -> Result<[f64; 3], String> {
    let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    let size = tri.iter().map(|v| v.length()).fold(p.length().max(1.0), f64::max);
    if (p - tri[0]).dot(n.normalize()).abs() > INSIDE_TOLERANCE * size {
        return Err("the point is not in the triangle's plane".into());
    }
    let area = |a: DVec3, b: DVec3| (a - p).cross(b - p).dot(n);
    let total = n.dot(n);
    Ok([
        area(tri[1], tri[2]) / total,
        area(tri[2], tri[0]) / total,
        area(tri[0], tri[1]) / total,
    ])
}

/// `Σ λ_i A_i`: one interpolation for colours, normals and positions.
pub fn weighted(lambda: [f64; 3], values: [DVec3; 3]) -> DVec3 {
    values.iter().zip(lambda).map(|(v, l)| *v * l).sum()
}

/// How a vertex normal is formed from the face normals around it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexNormalRule {
    /// The lecture's: the face normals normalized, summed, and the sum normalized.
    Lecture,
    /// The face normals summed as written (not normalized first), then normalized.
    FaceNormalsAsWritten,
    /// Σ N_i, the division by |Σ N_i| left out.
    SumNotNormalized,
    /// Σ N_i / n, an average that is not a unit vector.
    AverageNotNormalized,
}

/// The vertex normal from its face normals; `None` when they cancel or there are none.
pub fn vertex_normal(face_normals: &[DVec3], rule: VertexNormalRule) -> Option<DVec3> {
    let unit: Vec<DVec3> = face_normals.iter().filter_map(|n| try_normalize(*n)).collect();
    match rule {
        // N_v = Σ N_i / |Σ N_i|
        VertexNormalRule::Lecture => normalized_sum(&unit),
        VertexNormalRule::FaceNormalsAsWritten => normalized_sum(face_normals),
        VertexNormalRule::SumNotNormalized => Some(unit.iter().sum()),
        VertexNormalRule::AverageNotNormalized => {
            (!unit.is_empty()).then(|| unit.iter().sum::<DVec3>() / unit.len() as f64)
        }
    }
}

/// The two coordinate axes a triangle is projected onto: the axis along which its normal is
/// largest is dropped; the second kept axis is the scanline direction's normal ("y").
pub fn projection_axes(normal: DVec3) -> [usize; 2] {
    let a = normal.abs();
    if a.z >= a.x && a.z >= a.y {
        [0, 1]
    } else if a.y >= a.x {
        [0, 2]
    } else {
        [1, 2]
    }
}

pub const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// Where the scanline crosses one edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeCrossing {
    /// The edge's vertices (0-based).
    pub from: usize,
    pub to: usize,
    /// `t = (y − y_from)/(y_to − y_from)`.
    pub t: f64,
    /// The crossing's coordinate along the scanline.
    pub x: f64,
    /// `A = A_from + t (A_to − A_from)`.
    pub value: DVec3,
}

/// The lecture's route: interpolate along the edges, then across the scanline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanlineRoute {
    pub axes: [usize; 2],
    /// The point's coordinates in the projection.
    pub point: [f64; 2],
    pub left: EdgeCrossing,
    pub right: EdgeCrossing,
    /// `s = (x − x_left)/(x_right − x_left)` (0 when the span is a single point).
    pub s: f64,
    /// `A = A_left + s (A_right − A_left)`.
    pub value: DVec3,
}

fn crossing(
    tri: &[[f64; 2]; 3],
    values: &[DVec3; 3],
    from: usize,
    to: usize,
    y: f64,
) -> Option<EdgeCrossing> {
    let (a, b) = (tri[from], tri[to]);
    let (low, high) = (a[1].min(b[1]), a[1].max(b[1]));
    let slack = INSIDE_TOLERANCE * (high - low).abs().max(1.0);
    if a[1] == b[1] || y < low - slack || y > high + slack {
        return None;
    }
    // t = (y − y_a)/(y_b − y_a)
    let t = ((y - a[1]) / (b[1] - a[1])).clamp(0.0, 1.0);
    Some(EdgeCrossing {
        from,
        to,
        t,
        x: a[0] + t * (b[0] - a[0]),
        value: values[from] + (values[to] - values[from]) * t,
    })
}

/// Interpolates `values` at `p` (inside the triangle) along the edges, then the scanline.
pub fn scanline(tri: &[DVec3; 3], normal: DVec3, p: DVec3, values: [DVec3; 3]) -> Option<ScanlineRoute> {
    let axes = projection_axes(normal);
    let project = |v: DVec3| [v[axes[0]], v[axes[1]]];
    let flat = [project(tri[0]), project(tri[1]), project(tri[2])];
    let point = project(p);
    let crossings: Vec<EdgeCrossing> = [(0, 1), (1, 2), (2, 0)]
        .iter()
        .filter_map(|&(a, b)| crossing(&flat, &values, a, b, point[1]))
        .collect();
    let by_x = |a: &&EdgeCrossing, b: &&EdgeCrossing| a.x.total_cmp(&b.x);
    let left = *crossings.iter().min_by(by_x)?;
    let right = *crossings.iter().max_by(by_x)?;
    let width = right.x - left.x;
    // s = (x − x_left)/(x_right − x_left)
    let s = if width.abs() <= f64::EPSILON * right.x.abs().max(1.0) {
        0.0
    } else {
        ((point[0] - left.x) / width).clamp(0.0, 1.0)
    };
    Some(ScanlineRoute {
        axes,
        point,
        left,
        right,
        s,
        value: left.value + (right.value - left.value) * s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn triangle() -> Polygon {
        Polygon::new(vec![DVec3::ZERO, DVec3::X * 4.0, DVec3::Y * 2.0], None).unwrap()
    }

    #[test]
    fn collinear_vertices_have_zero_area() {
        let err = Polygon::new(vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0], None).unwrap_err();
        assert!(err.contains("zero area"), "{err}");
    }

    #[test]
    fn a_position_gives_the_barycentric_coordinates_and_outside_points_are_refused() {
        let t = triangle();
        let l = locate_point(&t, PointGiven::Position(DVec3::new(1.0, 0.5, 0.0))).unwrap();
        assert!((l[0] - 0.5).abs() < 1e-15 && (l[1] - 0.25).abs() < 1e-15 && (l[2] - 0.25).abs() < 1e-15);
        assert!(locate_point(&t, PointGiven::Position(DVec3::new(5.0, 5.0, 0.0))).is_err());
        assert!(locate_point(&t, PointGiven::Position(DVec3::new(1.0, 0.5, 1.0))).is_err());
        assert!(locate_point(&t, PointGiven::Barycentric([0.5, 0.5, 0.5])).is_err());
    }

    #[test]
    fn the_vertex_normal_is_the_normalized_sum_of_unit_face_normals() {
        let faces = [DVec3::Y * 3.0, DVec3::X];
        let n = vertex_normal(&faces, VertexNormalRule::Lecture).unwrap();
        assert!((n - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
        let written = vertex_normal(&faces, VertexNormalRule::FaceNormalsAsWritten).unwrap();
        assert!((written - DVec3::new(1.0, 3.0, 0.0).normalize()).length() < 1e-15);
        assert_eq!(
            vertex_normal(&faces, VertexNormalRule::SumNotNormalized),
            Some(DVec3::new(1.0, 1.0, 0.0))
        );
    }

    proptest! {
        #![proptest_config(crate::testing::config(64))]
        #[test]
        fn edge_then_scanline_agrees_with_barycentric_weights(
            coords in proptest::array::uniform9(-5.0f64..5.0),
            w in proptest::array::uniform3(0.01f64..1.0),
            values in proptest::array::uniform9(0.0f64..1.0),
        ) {
            let v = |i: usize| DVec3::new(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
            let tri = [v(0), v(1), v(2)];
            let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
            prop_assume!(n.length() > 0.5);
            let total: f64 = w.iter().sum();
            let lambda = [w[0] / total, w[1] / total, w[2] / total];
            let p = weighted(lambda, tri);
            let a = |i: usize| DVec3::new(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
            let attrs = [a(0), a(1), a(2)];
            let route = scanline(&tri, n, p, attrs).unwrap();
            prop_assert!((route.value - weighted(lambda, attrs)).length() < 1e-9);
        }
    }
}
