//! The analytic reference: per pixel, the exact surface point and exact normal of the true
//! sphere, plane or cylinder each primitive approximates, lit in f64. The ground truth the
//! speed/accuracy measurements compare against.
//!
//! In: a [`Prepared`] scene whose objects are all primitives with an exact surface.
//! Out: a [`Framebuffer`] whose polygon-id buffer holds the object index hit at each pixel
//! (so "covered" means the true surface covers the pixel centre).
//!
//! Rays go through pixel centres, from the near plane to the far plane, found by inverting
//! the same view-projection matrix the rasterizer's pipeline uses; each object's ray is moved
//! into object space by the inverse of its transform, intersected there, and the normal is
//! carried back by the inverse transpose.

use super::prepare::Prepared;
use crate::error::Error;
use crate::framebuffer::Framebuffer;
use crate::illum::shade;
use crate::math::Rgb;
use crate::mesh::{BoundingBox, Surface};
use crate::projection::{Projector, Viewport};
use crate::raster::Target;
use glam::{DMat4, DVec3};
use rayon::prelude::*;

/// Tolerance for a ray parameter to count as in front of the ray's origin.
const T_EPSILON: f64 = 1e-12;

struct Ray {
    origin: DVec3,
    direction: DVec3,
}

/// Ray parameter and object-space normal of the nearest hit with `t > T_EPSILON`.
fn intersect(surface: &Surface, bounds: Option<&BoundingBox>, ray: &Ray) -> Option<(f64, DVec3)> {
    match *surface {
        Surface::Sphere { centre, radius } => sphere(centre, radius, ray),
        Surface::Plane { point, normal } => plane(point, normal, bounds, ray),
        Surface::Cylinder {
            centre,
            axis,
            radius,
            half_height,
            caps,
        } => cylinder(centre, axis, radius, half_height, caps, ray),
        Surface::Faceted => None,
    }
}

/// |o + t d − c|² = r²: the smaller root in front.
fn sphere(centre: DVec3, radius: f64, ray: &Ray) -> Option<(f64, DVec3)> {
    let oc = ray.origin - centre;
    let (a, b, c) = (
        ray.direction.dot(ray.direction),
        oc.dot(ray.direction),
        oc.dot(oc) - radius * radius,
    );
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    // Numerically stable pair of roots.
    let q = -b - b.signum() * root;
    let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    let t = [t0.min(t1), t0.max(t1)].into_iter().find(|t| *t > T_EPSILON)?;
    Some((t, (ray.origin + ray.direction * t - centre) / radius))
}

/// (o + t d − p)·N = 0, limited to the tessellated square's extent.
fn plane(point: DVec3, normal: DVec3, bounds: Option<&BoundingBox>, ray: &Ray) -> Option<(f64, DVec3)> {
    let denominator = ray.direction.dot(normal);
    if denominator == 0.0 {
        return None;
    }
    let t = (point - ray.origin).dot(normal) / denominator;
    let hit = ray.origin + ray.direction * t;
    let inside = bounds.is_none_or(|b| b.contains(hit, 1e-9 * b.radius().max(1.0)));
    (t > T_EPSILON && inside).then_some((t, normal))
}

fn cylinder(
    centre: DVec3,
    axis: DVec3,
    radius: f64,
    half_height: f64,
    caps: bool,
    ray: &Ray,
) -> Option<(f64, DVec3)> {
    let oc = ray.origin - centre;
    // Components perpendicular to the axis.
    let d_perp = ray.direction - axis * ray.direction.dot(axis);
    let o_perp = oc - axis * oc.dot(axis);
    let (a, b, c) = (
        d_perp.dot(d_perp),
        o_perp.dot(d_perp),
        o_perp.dot(o_perp) - radius * radius,
    );
    let mut best: Option<(f64, DVec3)> = None;
    let mut consider = |t: f64, n: DVec3| {
        if t > T_EPSILON && best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, n));
        }
    };
    if a > 0.0 {
        let disc = b * b - a * c;
        if disc >= 0.0 {
            for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                let p = oc + ray.direction * t;
                if p.dot(axis).abs() <= half_height {
                    consider(t, (p - axis * p.dot(axis)) / radius);
                }
            }
        }
    }
    let along = ray.direction.dot(axis);
    if caps && along != 0.0 {
        for side in [1.0, -1.0] {
            let t = (side * half_height - oc.dot(axis)) / along;
            let p = oc + ray.direction * t;
            if (p - axis * p.dot(axis)).length_squared() <= radius * radius {
                consider(t, axis * side);
            }
        }
    }
    best
}

/// What the ray through a pixel centre meets first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceHit {
    pub object: usize,
    /// The exact surface point (world space).
    pub position: DVec3,
    /// The exact surface normal there (world space, not normalized: the evaluator normalizes).
    pub normal: DVec3,
}

/// The scene's exact surfaces, ready to be hit by pixel rays.
struct Surfaces {
    /// Pixel centre in NDC → world, inverted view-projection.
    inverse: DMat4,
    /// Per object: surface, world → object, the normal matrix, the tessellation's bounds.
    objects: Vec<(Surface, DMat4, DMat4, Option<BoundingBox>)>,
    width: f64,
    height: f64,
}

impl Surfaces {
    fn of(prepared: &Prepared) -> crate::Result<Surfaces> {
        if !prepared.has_exact_surfaces() {
            return Err(Error::input(
                &prepared.name,
                "the analytic reference needs every object to be a sphere, plane or cylinder primitive",
            ));
        }
        let viewport = Viewport::new(prepared.width, prepared.height)?;
        let inverse = Projector::new(&prepared.camera, viewport)
            .view_projection()
            .inverse();
        let objects = prepared
            .objects
            .iter()
            .filter_map(|o| {
                o.surface
                    .map(|(s, m)| (s, m.inverse(), m.inverse().transpose(), o.object_bounds))
            })
            .collect();
        Ok(Surfaces {
            inverse,
            objects,
            width: prepared.width as f64,
            height: prepared.height as f64,
        })
    }

    /// The nearest hit of the ray through the centre of pixel `(x, y)`, from the near plane to the far plane.
    fn hit(&self, x: u32, y: u32) -> Option<ReferenceHit> {
        // NDC of the pixel centre; y grows downwards on screen.
        let ndc_x = (x as f64 + 0.5) / self.width * 2.0 - 1.0;
        let ndc_y = 1.0 - (y as f64 + 0.5) / self.height * 2.0;
        let near = self.inverse.project_point3(DVec3::new(ndc_x, ndc_y, -1.0));
        let far = self.inverse.project_point3(DVec3::new(ndc_x, ndc_y, 1.0));
        let world = Ray {
            origin: near,
            direction: far - near,
        };
        let mut best: Option<(f64, usize, DVec3)> = None;
        for (i, (surface, to_object, normal_matrix, bounds)) in self.objects.iter().enumerate() {
            let ray = Ray {
                origin: to_object.transform_point3(world.origin),
                direction: to_object.transform_vector3(world.direction),
            };
            // The object-space ray keeps the world ray's parameter t.
            if let Some((t, n)) = intersect(surface, bounds.as_ref(), &ray)
                && t <= 1.0
                && best.is_none_or(|(bt, _, _)| t < bt)
            {
                best = Some((t, i, normal_matrix.transform_vector3(n)));
            }
        }
        best.map(|(t, object, normal)| ReferenceHit {
            object,
            position: world.origin + world.direction * t,
            normal,
        })
    }
}

/// What the ray through the centre of pixel `(x, y)` meets first; `None` for nothing.
/// Errors when some object has no exact surface.
pub fn surface_at(prepared: &Prepared, x: u32, y: u32) -> crate::Result<Option<ReferenceHit>> {
    if x >= prepared.width || y >= prepared.height {
        return Err(Error::input(
            "pixel",
            format!(
                "({x}, {y}) is outside the {}×{} image",
                prepared.width, prepared.height
            ),
        ));
    }
    Ok(Surfaces::of(prepared)?.hit(x, y))
}

/// The reference image of the scene (rows in parallel; the same image for any thread count).
pub fn reference(prepared: &Prepared) -> crate::Result<Framebuffer> {
    let surfaces = Surfaces::of(prepared)?;
    let target = Target::new(prepared.width, prepared.height)?;
    let mut fb = Framebuffer::new(target, prepared.background);
    let viewer = super::plan::viewer::<f64>(prepared);
    // Per pixel of a row: the object hit and its colour.
    type Row = Vec<Option<(usize, Rgb<f64>)>>;
    let rows: Vec<Row> = (0..prepared.height)
        .into_par_iter()
        .map(|y| {
            (0..prepared.width)
                .map(|x| {
                    surfaces.hit(x, y).map(|hit| {
                        let material = &prepared.objects[hit.object].material;
                        let colour = shade(&prepared.lighting, material, hit.position, hit.normal, &viewer)
                            .unwrap_or_else(|_| prepared.lighting.ambient.times(material.ambient()));
                        (hit.object, colour)
                    })
                })
                .collect()
        })
        .collect();
    for (y, row) in rows.into_iter().enumerate() {
        for (x, pixel) in row.into_iter().enumerate() {
            if let Some((object, colour)) = pixel {
                let index = fb.index(x as u32, y as u32);
                fb.colour[index] = colour;
                fb.polygons.set(x as u32, y as u32, object as u32);
            }
        }
    }
    Ok(fb)
}
