//! The shading lecture's small computations on given vertex data (worked-solution
//! arithmetic, not rendering), carried exactly where the givens are exact.
//!
//! In: a [`Polygon`] (vertex positions, counter-clockwise seen from outside), a point in a
//! triangle, per-vertex attributes (colours or normals as [`Triple`]s), face normals.
//! Out: the face normal (Newell's method, or the average of the vertex normals), the vertex
//! normal `N_v = Σ N_i / |Σ N_i|`, barycentric coordinates, an attribute interpolated by
//! barycentric weights and by the lecture's route (along two edges, then across the
//! scanline) as a [`ScanlineRoute`].
//!
//! Invariants: a polygon has ≥ 3 vertices and a non-zero area; a located point is inside
//! its triangle (barycentric coordinates ≥ 0, summing to 1). For a triangle, the two
//! interpolation routes agree (linear interpolation in the plane is unique).

use crate::exact::{Num, Triple};
use crate::exercise::givens::PointGiven;

/// How far outside `[0, 1]` a barycentric coordinate may stray by rounding.
pub const INSIDE_TOLERANCE: f64 = 1e-9;

#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    pub vertices: Vec<Triple>,
    /// The unit face normal (given, or Newell's from the vertices).
    pub normal: Triple,
    /// Whether the face normal was given rather than computed.
    pub normal_given: bool,
}

/// Newell's normal: `Σ (P_i × P_{i+1})`, twice the vector area (the cross product of two
/// edges for a triangle).
pub fn area_vector(vertices: &[Triple]) -> Triple {
    let next = vertices.iter().cycle().skip(1);
    vertices
        .iter()
        .zip(next)
        .fold(Triple::zero(), |sum, (a, b)| sum.add(&a.cross(b)))
}

impl Polygon {
    pub fn new(vertices: Vec<Triple>, face_normal: Option<Triple>) -> Result<Self, String> {
        if vertices.len() < 3 {
            return Err(format!(
                "a polygon needs at least 3 vertices, found {}",
                vertices.len()
            ));
        }
        let size = vertices.iter().map(|v| v.to_dvec3().length()).fold(1.0, f64::max);
        let area = area_vector(&vertices);
        if area.to_dvec3().length() <= 1e-12 * size * size {
            return Err("the polygon has zero area (its vertices coincide or are collinear)".into());
        }
        let normal = match &face_normal {
            Some(n) => n.normalize().ok_or("the face normal is a zero vector")?,
            None => area
                .normalize()
                .ok_or("the polygon's area vector is not finite")?,
        };
        Ok(Polygon {
            vertices,
            normal,
            normal_given: face_normal.is_some(),
        })
    }

    /// The centre used by flat shading: the average of the vertices.
    pub fn centre(&self) -> Triple {
        let count = Num::integer(self.vertices.len() as i64);
        let sum = self.vertices.iter().fold(Triple::zero(), |s, v| s.add(v));
        sum.map(|c| c / &count)
    }

    /// The three vertices, when the polygon is a triangle.
    pub fn triangle(&self) -> Option<[Triple; 3]> {
        self.vertices.clone().try_into().ok()
    }
}

/// Barycentric coordinates of a point given either way; errors say why it cannot be used.
pub fn locate_point(polygon: &Polygon, given: PointGiven) -> Result<[Num; 3], String> {
    let tri = polygon.triangle().ok_or_else(|| {
        format!(
            "a point needs a triangle (3 vertices), found {}",
            polygon.vertices.len()
        )
    })?;
    let lambda = match given {
        PointGiven::Barycentric(b) => {
            let sum: f64 = b.iter().map(|l| l.value).sum();
            if (sum - 1.0).abs() > INSIDE_TOLERANCE {
                return Err(format!(
                    "barycentric coordinates must sum to 1, these sum to {sum}"
                ));
            }
            b
        }
        PointGiven::Position(p) => barycentric_of_position(&tri, &p)?,
    };
    if lambda.iter().any(|l| l.value < -INSIDE_TOLERANCE) {
        return Err("the point is outside the triangle".into());
    }
    Ok(lambda)
}

/// `λ_i = area(P, P_{i+1}, P_{i+2}) / area(P_0, P_1, P_2)`, signed along the face normal.
fn barycentric_of_position(tri: &[Triple; 3], p: &Triple) -> Result<[Num; 3], String> {
    let n = tri[1].sub(&tri[0]).cross(&tri[2].sub(&tri[0]));
    let size = tri
        .iter()
        .map(|v| v.to_dvec3().length())
        .fold(p.to_dvec3().length().max(1.0), f64::max);
    let off_plane = (p.sub(&tri[0]).to_dvec3()).dot(n.to_dvec3().normalize());
    if off_plane.abs() > INSIDE_TOLERANCE * size {
        return Err("the point is not in the triangle's plane".into());
    }
    let area = |a: &Triple, b: &Triple| a.sub(p).cross(&b.sub(p)).dot(&n);
    let total = n.dot(&n);
    Ok([
        area(&tri[1], &tri[2]) / &total,
        area(&tri[2], &tri[0]) / &total,
        area(&tri[0], &tri[1]) / &total,
    ])
}

/// `Σ λ_i A_i`: one interpolation for colours, normals and positions.
pub fn weighted(lambda: &[Num; 3], values: &[Triple; 3]) -> Triple {
    Triple::weighted(lambda, values)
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

fn sum(vectors: &[Triple]) -> Triple {
    vectors.iter().fold(Triple::zero(), |s, v| s.add(v))
}

/// The vertex normal from its face normals; `None` when they cancel or there are none.
pub fn vertex_normal(face_normals: &[Triple], rule: VertexNormalRule) -> Option<Triple> {
    let unit: Vec<Triple> = face_normals.iter().filter_map(Triple::normalize).collect();
    match rule {
        // N_v = Σ N_i / |Σ N_i|
        VertexNormalRule::Lecture => sum(&unit).normalize(),
        VertexNormalRule::FaceNormalsAsWritten => sum(face_normals).normalize(),
        VertexNormalRule::SumNotNormalized => (!unit.is_empty()).then(|| sum(&unit)),
        VertexNormalRule::AverageNotNormalized => (!unit.is_empty()).then(|| {
            let count = Num::integer(unit.len() as i64);
            sum(&unit).map(|c| c / &count)
        }),
    }
}

/// The face normal as the normalized average of the (unit) vertex normals; `None` when
/// they cancel.
pub fn average_normal(vertex_normals: &[Triple]) -> Option<Triple> {
    let unit: Vec<Triple> = vertex_normals.iter().filter_map(Triple::normalize).collect();
    sum(&unit).normalize()
}

/// The two coordinate axes a triangle is projected onto: the axis along which its normal is
/// largest is dropped; the second kept axis is the scanline direction's normal ("y").
pub fn projection_axes(normal: &Triple) -> [usize; 2] {
    let a = normal.to_dvec3().abs();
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
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeCrossing {
    /// The edge's vertices (0-based).
    pub from: usize,
    pub to: usize,
    /// `t = (y − y_from)/(y_to − y_from)`.
    pub t: Num,
    /// The crossing's coordinate along the scanline.
    pub x: Num,
    /// `A = A_from + t (A_to − A_from)`.
    pub value: Triple,
}

/// The lecture's route: interpolate along the edges, then across the scanline.
#[derive(Clone, Debug, PartialEq)]
pub struct ScanlineRoute {
    pub axes: [usize; 2],
    /// The point's coordinates in the projection.
    pub point: [Num; 2],
    pub left: EdgeCrossing,
    pub right: EdgeCrossing,
    /// `s = (x − x_left)/(x_right − x_left)` (0 when the span is a single point).
    pub s: Num,
    /// `A = A_left + s (A_right − A_left)`.
    pub value: Triple,
}

fn unit_interval(t: Num) -> Num {
    t.max(&Num::zero()).min(&Num::one())
}

fn crossing(
    tri: &[[Num; 2]; 3],
    values: &[Triple; 3],
    from: usize,
    to: usize,
    y: &Num,
) -> Option<EdgeCrossing> {
    let (a, b) = (&tri[from], &tri[to]);
    let (low, high) = (a[1].value.min(b[1].value), a[1].value.max(b[1].value));
    let slack = INSIDE_TOLERANCE * (high - low).abs().max(1.0);
    if a[1].value == b[1].value || y.value < low - slack || y.value > high + slack {
        return None;
    }
    // t = (y − y_a)/(y_b − y_a)
    let t = unit_interval((y - &a[1]) / (&b[1] - &a[1]));
    Some(EdgeCrossing {
        from,
        to,
        x: &a[0] + &t * (&b[0] - &a[0]),
        value: values[from].add(&values[to].sub(&values[from]).scale(&t)),
        t,
    })
}

/// Interpolates `values` at `p` (inside the triangle) along the edges, then the scanline.
pub fn scanline(
    tri: &[Triple; 3],
    normal: &Triple,
    p: &Triple,
    values: &[Triple; 3],
) -> Option<ScanlineRoute> {
    let axes = projection_axes(normal);
    let project = |v: &Triple| {
        let c = v.components();
        [c[axes[0]].clone(), c[axes[1]].clone()]
    };
    let flat = [project(&tri[0]), project(&tri[1]), project(&tri[2])];
    let point = project(p);
    let crossings: Vec<EdgeCrossing> = [(0, 1), (1, 2), (2, 0)]
        .iter()
        .filter_map(|&(a, b)| crossing(&flat, values, a, b, &point[1]))
        .collect();
    let by_x = |a: &&EdgeCrossing, b: &&EdgeCrossing| a.x.value.total_cmp(&b.x.value);
    let left = crossings.iter().min_by(by_x)?.clone();
    let right = crossings.iter().max_by(by_x)?.clone();
    let width = &right.x - &left.x;
    // s = (x − x_left)/(x_right − x_left)
    let s = if width.value.abs() <= f64::EPSILON * right.x.value.abs().max(1.0) {
        Num::zero()
    } else {
        unit_interval((&point[0] - &left.x) / &width)
    };
    Some(ScanlineRoute {
        axes,
        value: left.value.add(&right.value.sub(&left.value).scale(&s)),
        point,
        left,
        right,
        s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use proptest::prelude::*;

    fn v(x: f64, y: f64, z: f64) -> Triple {
        Triple::inexact(DVec3::new(x, y, z))
    }

    fn triangle() -> Polygon {
        Polygon::new(vec![v(0.0, 0.0, 0.0), v(4.0, 0.0, 0.0), v(0.0, 2.0, 0.0)], None).unwrap()
    }

    #[test]
    fn collinear_vertices_have_zero_area() {
        let err = Polygon::new(vec![v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(2.0, 0.0, 0.0)], None).unwrap_err();
        assert!(err.contains("zero area"), "{err}");
    }

    #[test]
    fn a_position_gives_the_barycentric_coordinates_and_outside_points_are_refused() {
        let t = triangle();
        let l = locate_point(&t, PointGiven::Position(v(1.0, 0.5, 0.0))).unwrap();
        let l = l.map(|x| x.value);
        assert!((l[0] - 0.5).abs() < 1e-15 && (l[1] - 0.25).abs() < 1e-15 && (l[2] - 0.25).abs() < 1e-15);
        assert!(locate_point(&t, PointGiven::Position(v(5.0, 5.0, 0.0))).is_err());
        assert!(locate_point(&t, PointGiven::Position(v(1.0, 0.5, 1.0))).is_err());
        let half = Num::inexact(0.5);
        assert!(locate_point(&t, PointGiven::Barycentric([half.clone(), half.clone(), half])).is_err());
    }

    #[test]
    fn the_vertex_normal_is_the_normalized_sum_of_unit_face_normals() {
        let faces = [v(0.0, 3.0, 0.0), v(1.0, 0.0, 0.0)];
        let n = vertex_normal(&faces, VertexNormalRule::Lecture).unwrap();
        assert!((n.to_dvec3() - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
        let written = vertex_normal(&faces, VertexNormalRule::FaceNormalsAsWritten).unwrap();
        assert!((written.to_dvec3() - DVec3::new(1.0, 3.0, 0.0).normalize()).length() < 1e-15);
        assert_eq!(
            vertex_normal(&faces, VertexNormalRule::SumNotNormalized).map(|n| n.to_dvec3()),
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
            let at = |c: &[f64; 9], i: usize| v(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
            let tri = [at(&coords, 0), at(&coords, 1), at(&coords, 2)];
            let n = tri[1].sub(&tri[0]).cross(&tri[2].sub(&tri[0]));
            prop_assume!(n.to_dvec3().length() > 0.5);
            let total: f64 = w.iter().sum();
            let lambda = w.map(|x| Num::inexact(x / total));
            let p = weighted(&lambda, &tri);
            let attrs = [at(&values, 0), at(&values, 1), at(&values, 2)];
            let route = scanline(&tri, &n, &p, &attrs).unwrap();
            prop_assert!((route.value.to_dvec3() - weighted(&lambda, &attrs).to_dvec3()).length() < 1e-9);
        }
    }
}
