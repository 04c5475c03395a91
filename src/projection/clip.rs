//! Polygons in clip space, and Sutherland–Hodgman clipping against the near or far plane.
//!
//! In: a polygon as clip-space positions `(x, y, z, w)`, each with the same number of
//! attributes (`f64`s: normals, world positions, colours…); a [`ClipPlane`].
//! Out: the part of the polygon on the inside of the plane, with the attributes of every new
//! vertex interpolated linearly in clip space, `a = a_0 + t (a_1 − a_0)` at the crossing
//! `t = d_0 / (d_0 − d_1)` of the signed distances.
//!
//! Invariants: the result lies in the closed half-space (`d ≥ 0`; a new vertex lies exactly on
//! the plane); a polygon entirely inside comes back unchanged, one entirely outside comes back
//! empty, as does any result with fewer than 3 vertices; the corner order (orientation) is kept.

use glam::DVec4;

/// How far outside the viewport the guard-band planes lie, in viewport half-widths: a
/// polygon is clipped at `|x|, |y| ≤ GUARD_BAND · w`, so its screen coordinates stay within
/// about ±32.5 viewport widths (at most ±532 480 pixels for the largest target, 16 384), far
/// inside what the rasterizer's exact integer arithmetic accepts. Pixels inside the viewport
/// are never affected: only parts of polygons at least 31 viewports away are cut.
pub const GUARD_BAND: f64 = 64.0;

/// A clip-space plane, with the inside where its signed distance `d` is ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipPlane {
    /// `d = z + w` (GL: `z ≥ −w`, in front of the near plane).
    Near,
    /// `d = w − z` (GL: `z ≤ w`, before the far plane).
    Far,
    /// `d = x + G w`: the guard band's left side ([`GUARD_BAND`]).
    GuardLeft,
    /// `d = G w − x`.
    GuardRight,
    /// `d = y + G w`.
    GuardBottom,
    /// `d = G w − y`.
    GuardTop,
}

impl ClipPlane {
    /// Every plane the renderer clips against, in order.
    pub const ALL: [ClipPlane; 6] = [
        ClipPlane::Near,
        ClipPlane::Far,
        ClipPlane::GuardLeft,
        ClipPlane::GuardRight,
        ClipPlane::GuardBottom,
        ClipPlane::GuardTop,
    ];

    pub fn distance(self, p: DVec4) -> f64 {
        match self {
            ClipPlane::Near => p.z + p.w,
            ClipPlane::Far => p.w - p.z,
            ClipPlane::GuardLeft => p.x + GUARD_BAND * p.w,
            ClipPlane::GuardRight => GUARD_BAND * p.w - p.x,
            ClipPlane::GuardBottom => p.y + GUARD_BAND * p.w,
            ClipPlane::GuardTop => GUARD_BAND * p.w - p.y,
        }
    }

    /// `p` moved onto the plane along its axis (only rounding separates it from there).
    fn snap(self, mut p: DVec4) -> DVec4 {
        match self {
            ClipPlane::Near => p.z = -p.w,
            ClipPlane::Far => p.z = p.w,
            ClipPlane::GuardLeft => p.x = -GUARD_BAND * p.w,
            ClipPlane::GuardRight => p.x = GUARD_BAND * p.w,
            ClipPlane::GuardBottom => p.y = -GUARD_BAND * p.w,
            ClipPlane::GuardTop => p.y = GUARD_BAND * p.w,
        }
        p
    }
}

/// A polygon in clip space with `attribute_count` attributes per vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipPolygon {
    attribute_count: usize,
    positions: Vec<DVec4>,
    attributes: Vec<f64>,
}

impl ClipPolygon {
    /// An empty polygon whose vertices will carry `attribute_count` attributes.
    pub fn new(attribute_count: usize) -> Self {
        ClipPolygon {
            attribute_count,
            positions: Vec::new(),
            attributes: Vec::new(),
        }
    }

    /// Appends a vertex.
    ///
    /// # Panics
    /// When `attributes.len()` differs from the polygon's attribute count (a programming error,
    /// never a user's).
    pub fn push(&mut self, position: DVec4, attributes: &[f64]) {
        assert_eq!(
            attributes.len(),
            self.attribute_count,
            "attribute count of a clip-space vertex"
        );
        self.positions.push(position);
        self.attributes.extend_from_slice(attributes);
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    pub fn attribute_count(&self) -> usize {
        self.attribute_count
    }

    pub fn positions(&self) -> &[DVec4] {
        &self.positions
    }

    pub fn position(&self, vertex: usize) -> DVec4 {
        self.positions[vertex]
    }

    pub fn attributes(&self, vertex: usize) -> &[f64] {
        &self.attributes[vertex * self.attribute_count..(vertex + 1) * self.attribute_count]
    }

    /// The part of the polygon inside `plane` (Sutherland–Hodgman, one plane).
    pub fn clipped(&self, plane: ClipPlane) -> ClipPolygon {
        let mut out = ClipPolygon::new(self.attribute_count);
        let n = self.len();
        let mut scratch = vec![0.0; self.attribute_count];
        for i in 0..n {
            let j = (i + 1) % n;
            let (di, dj) = (
                plane.distance(self.positions[i]),
                plane.distance(self.positions[j]),
            );
            if di >= 0.0 {
                out.push(self.positions[i], self.attributes(i));
            }
            if (di > 0.0 && dj < 0.0) || (di < 0.0 && dj > 0.0) {
                // t = d_i / (d_i − d_j): where the edge crosses d = 0
                let t = di / (di - dj);
                let position = self.positions[i].lerp(self.positions[j], t);
                for (k, value) in scratch.iter_mut().enumerate() {
                    let (a, b) = (self.attributes(i)[k], self.attributes(j)[k]);
                    *value = a + t * (b - a);
                }
                out.push(plane.snap(position), &scratch);
            }
        }
        if out.len() < 3 {
            ClipPolygon::new(self.attribute_count)
        } else {
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polygon(points: &[(f64, f64)]) -> ClipPolygon {
        // (x, z) with w = 1; the attribute is z itself
        let mut p = ClipPolygon::new(1);
        for &(x, z) in points {
            p.push(DVec4::new(x, 0.0, z, 1.0), &[z]);
        }
        p
    }

    #[test]
    fn a_triangle_crossing_the_near_plane_becomes_a_quad_on_the_plane() {
        let clipped = polygon(&[(0.0, -3.0), (1.0, 0.0), (-1.0, 0.0)]).clipped(ClipPlane::Near);
        assert_eq!(clipped.len(), 4);
        for v in 0..clipped.len() {
            assert!(clipped.position(v).z >= -1.0);
            assert_eq!(clipped.attributes(v)[0], clipped.position(v).z);
        }
    }

    #[test]
    fn a_vertex_exactly_on_the_plane_is_kept_once() {
        let clipped = polygon(&[(0.0, -1.0), (1.0, 0.0), (-1.0, 0.0)]).clipped(ClipPlane::Near);
        assert_eq!(clipped.len(), 3);
        let touching = polygon(&[(0.0, -1.0), (1.0, -2.0), (-1.0, -2.0)]).clipped(ClipPlane::Near);
        assert!(touching.is_empty());
    }

    #[test]
    fn far_plane_clipping_keeps_z_at_most_w() {
        let clipped = polygon(&[(0.0, 3.0), (1.0, 0.0), (-1.0, 0.0)]).clipped(ClipPlane::Far);
        assert!(clipped.positions().iter().all(|p| p.z <= p.w));
        assert_eq!(clipped.len(), 4);
    }

    #[test]
    fn guard_band_clipping_bounds_x_and_y_by_the_band_times_w() {
        let mut p = ClipPolygon::new(1);
        for (x, y) in [(0.0, 0.0), (1e6, 0.0), (0.0, -1e6)] {
            p.push(DVec4::new(x, y, 0.0, 1.0), &[x]);
        }
        let clipped = ClipPlane::ALL.iter().fold(p, |p, &plane| p.clipped(plane));
        assert!(clipped.len() >= 3);
        for v in 0..clipped.len() {
            let q = clipped.position(v);
            assert!(
                q.x.abs() <= GUARD_BAND * q.w && q.y.abs() <= GUARD_BAND * q.w,
                "{q}"
            );
            // Attributes stay linear in clip space: here the attribute is x itself.
            assert!((clipped.attributes(v)[0] - q.x).abs() < 1e-6);
        }
    }
}
