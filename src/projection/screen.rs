//! Perspective divide, viewport mapping, and the back-face test.
//!
//! In: a near-clipped [`ClipPolygon`] (every `w > 0`) and a [`Viewport`]; or world-space
//! polygons and a [`Projector`] that does the whole trip.
//! Out: a [`ScreenPolygon`]: per vertex `x = (x/w + 1)/2 · width`,
//! `y = (1 − y/w)/2 · height` (y downwards), `depth = (z/w + 1)/2`, `inverse_w = 1/w`, and the
//! attributes unchanged.
//!
//! Invariant: no NaN or infinity is produced: a polygon with a vertex at `w ≤ 0` (not near
//! clipped) is refused (`None`).

use super::camera::{Camera, Viewport};
use super::clip::{ClipPlane, ClipPolygon};
use glam::{DMat4, DVec3};

/// A vertex on the screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenVertex {
    /// Pixels from the left edge (pixel column `i` has its centre at `i + 0.5`).
    pub x: f64,
    /// Pixels from the top edge, growing downwards.
    pub y: f64,
    /// 0 at the near plane, 1 at the far plane; smaller is nearer.
    pub depth: f64,
    /// `1/w`, for perspective-correct interpolation (constant 1 for orthographic cameras).
    pub inverse_w: f64,
}

/// A polygon on the screen with its vertices' attributes.
#[derive(Clone, Debug, PartialEq)]
pub struct ScreenPolygon {
    vertices: Vec<ScreenVertex>,
    attribute_count: usize,
    attributes: Vec<f64>,
}

impl ScreenPolygon {
    pub fn vertices(&self) -> &[ScreenVertex] {
        &self.vertices
    }

    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Empty when the polygon was clipped away entirely.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    pub fn attribute_count(&self) -> usize {
        self.attribute_count
    }

    pub fn attributes(&self, vertex: usize) -> &[f64] {
        &self.attributes[vertex * self.attribute_count..(vertex + 1) * self.attribute_count]
    }

    /// Area in square pixels, positive when the polygon is counter-clockwise as the viewer
    /// sees it (a front face): `−½ Σ (x_i y_{i+1} − x_{i+1} y_i)`, the minus because y grows
    /// downwards.
    pub fn signed_area(&self) -> f64 {
        signed_area(&self.vertices)
    }

    /// Whether the viewer sees the polygon's back (clockwise on the screen). Edge-on
    /// polygons (zero area) are neither front- nor back-facing.
    pub fn is_back_facing(&self) -> bool {
        self.signed_area() < 0.0
    }
}

/// `−½ Σ (x_i y_{i+1} − x_{i+1} y_i)` of screen vertices: positive for a front face.
pub fn signed_area(vertices: &[ScreenVertex]) -> f64 {
    let n = vertices.len();
    let twice: f64 = (0..n)
        .map(|i| {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum();
    -twice / 2.0
}

impl Viewport {
    /// The perspective divide and viewport mapping of one clip-space point; `None` when
    /// `w ≤ 0` or a coordinate is not finite.
    pub fn to_screen_vertex(&self, p: glam::DVec4) -> Option<ScreenVertex> {
        if !(p.w > 0.0 && p.is_finite()) {
            return None;
        }
        let (width, height) = (self.width() as f64, self.height() as f64);
        let inverse_w = 1.0 / p.w;
        // NDC = clip.xyz / w, then x: [−1, 1] → [0, width], y: [1, −1] → [0, height]
        let (x, y, z) = (p.x * inverse_w, p.y * inverse_w, p.z * inverse_w);
        Some(ScreenVertex {
            x: (x + 1.0) / 2.0 * width,
            y: (1.0 - y) / 2.0 * height,
            depth: (z + 1.0) / 2.0,
            inverse_w,
        })
    }

    /// The perspective divide and viewport mapping of a near-clipped polygon; `None` when a
    /// vertex has `w ≤ 0` (or a non-finite coordinate).
    pub fn to_screen(&self, polygon: &ClipPolygon) -> Option<ScreenPolygon> {
        let mut vertices = Vec::with_capacity(polygon.len());
        for &p in polygon.positions() {
            vertices.push(self.to_screen_vertex(p)?);
        }
        let attributes = (0..polygon.len())
            .flat_map(|v| polygon.attributes(v).iter().copied())
            .collect();
        Some(ScreenPolygon {
            vertices,
            attribute_count: polygon.attribute_count(),
            attributes,
        })
    }
}

/// A camera and viewport, ready to project world-space points and polygons.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projector {
    view_projection: DMat4,
    viewport: Viewport,
}

impl Projector {
    pub fn new(camera: &Camera, viewport: Viewport) -> Self {
        Projector {
            view_projection: camera.view_projection(viewport),
            viewport,
        }
    }

    pub fn view_projection(&self) -> DMat4 {
        self.view_projection
    }

    pub fn viewport(&self) -> Viewport {
        self.viewport
    }

    /// A world point in clip space.
    pub fn clip_position(&self, world: DVec3) -> glam::DVec4 {
        self.view_projection * world.extend(1.0)
    }

    /// A world point on the screen, `None` when it is behind the near plane.
    pub fn project_point(&self, world: DVec3) -> Option<ScreenVertex> {
        let clip = self.clip_position(world);
        if ClipPlane::Near.distance(clip) < 0.0 {
            return None;
        }
        let mut polygon = ClipPolygon::new(0);
        polygon.push(clip, &[]);
        Some(self.viewport.to_screen(&polygon)?.vertices[0])
    }

    /// A world polygon on the screen: to clip space, clipped against the near plane (the
    /// attributes, `attribute_count` per vertex in `attributes`, carried along), divided and
    /// mapped. Empty when the polygon lies wholly behind the near plane.
    ///
    /// # Panics
    /// When `attributes.len() != world.len() * attribute_count` (a programming error).
    pub fn polygon(&self, world: &[DVec3], attributes: &[f64], attribute_count: usize) -> ScreenPolygon {
        assert_eq!(
            attributes.len(),
            world.len() * attribute_count,
            "attributes per vertex"
        );
        let mut clip = ClipPolygon::new(attribute_count);
        for (v, &p) in world.iter().enumerate() {
            clip.push(
                self.clip_position(p),
                &attributes[v * attribute_count..(v + 1) * attribute_count],
            );
        }
        let clipped = clip.clipped(ClipPlane::Near);
        self.viewport.to_screen(&clipped).unwrap_or(ScreenPolygon {
            vertices: Vec::new(),
            attribute_count,
            attributes: Vec::new(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::Projection;
    use super::*;

    fn projector() -> Projector {
        let projection = Projection::Perspective {
            fov_y_degrees: 90.0,
            near: 1.0,
            far: 10.0,
        };
        let camera = Camera::new(DVec3::ZERO, -DVec3::Z, DVec3::Y, projection).unwrap();
        Projector::new(&camera, Viewport::new(200, 100).unwrap())
    }

    #[test]
    fn the_view_axis_lands_on_the_viewport_centre_and_up_is_towards_row_zero() {
        let p = projector();
        let centre = p.project_point(DVec3::new(0.0, 0.0, -5.0)).unwrap();
        assert_eq!((centre.x, centre.y), (100.0, 50.0));
        let above = p.project_point(DVec3::new(0.0, 1.0, -5.0)).unwrap();
        assert!(above.y < 50.0);
        // at distance 5 with a 90° fov the top edge is y = 5
        assert!(p.project_point(DVec3::new(0.0, 5.0, -5.0)).unwrap().y.abs() < 1e-12);
    }

    #[test]
    fn depth_is_zero_on_the_near_plane_and_one_on_the_far_plane() {
        let p = projector();
        // exactly on the near plane rounding may put z + w a hair below 0, so look just beyond it
        assert!(
            p.project_point(DVec3::new(0.0, 0.0, -1.0 - 1e-12))
                .unwrap()
                .depth
                .abs()
                < 1e-9
        );
        assert!((p.project_point(DVec3::new(0.0, 0.0, -10.0)).unwrap().depth - 1.0).abs() < 1e-12);
        assert!((p.project_point(DVec3::new(0.0, 0.0, -4.0)).unwrap().inverse_w - 0.25).abs() < 1e-15);
        assert!(p.project_point(DVec3::new(0.0, 0.0, 1.0)).is_none());
    }

    #[test]
    fn a_counter_clockwise_triangle_facing_the_camera_has_positive_signed_area() {
        let p = projector();
        let facing = [
            DVec3::new(0.0, 0.0, -5.0),
            DVec3::new(1.0, 0.0, -5.0),
            DVec3::new(0.0, 1.0, -5.0),
        ];
        let screen = p.polygon(&facing, &[], 0);
        assert!(screen.signed_area() > 0.0 && !screen.is_back_facing());
        let reversed = [facing[0], facing[2], facing[1]];
        assert!(p.polygon(&reversed, &[], 0).is_back_facing());
    }

    #[test]
    fn unclipped_polygons_with_w_at_or_below_zero_are_refused() {
        let mut clip = ClipPolygon::new(0);
        for w in [1.0, 0.0, 1.0] {
            clip.push(glam::DVec4::new(0.0, 0.0, 0.0, w), &[]);
        }
        assert!(Viewport::new(4, 4).unwrap().to_screen(&clip).is_none());
    }
}
