//! Built-in primitives with a tessellation parameter, and the exact surfaces they approximate.
//!
//! In: sizes (finite, > 0) and tessellation counts, each within a stated limit
//! ([`MAX_SEGMENTS`] per count, [`MAX_VERTICES`] in all, [`MAX_ICOSPHERE_SUBDIVISIONS`]).
//! Out: a [`Primitive`]: the polygon mesh (without normals, so that the shading stage computes
//! them the lecture's way), the exact [`Surface`] it approximates, and the exact normal at
//! each vertex where the surface has one (sphere: the position's direction; plane: constant;
//! cylinder: radial on the side, ±axis on the caps).
//!
//! Invariants: polygons are counter-clockwise seen from outside (Newell normals point out);
//! vertices of a smooth surface are shared by all polygons around them, while caps have
//! their own rim vertices (an edge of the exact surface is an edge of the mesh).

mod cylinder;
mod flat;
mod sphere;

use super::Mesh;
use crate::error::{Error, Result};
use glam::DVec3;

/// Largest value of any tessellation count (slices, stacks, divisions, ridges).
pub const MAX_SEGMENTS: usize = 65_536;
/// Largest number of vertices a primitive may have (about 100 MB of mesh).
pub const MAX_VERTICES: usize = 4_194_304;
/// Largest icosphere subdivision level (level 9 has 2 621 442 vertices).
pub const MAX_ICOSPHERE_SUBDIVISIONS: u32 = 9;

/// The exact surface a primitive approximates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    Sphere {
        centre: DVec3,
        radius: f64,
    },
    Plane {
        point: DVec3,
        normal: DVec3,
    },
    /// A cylinder around the line through `centre` along unit `axis`, `|height| ≤ half_height`.
    Cylinder {
        centre: DVec3,
        axis: DVec3,
        radius: f64,
        half_height: f64,
        caps: bool,
    },
    /// The mesh itself is the exact surface (its face normals are exact), as for the
    /// corrugated strip.
    Faceted,
}

impl Surface {
    /// The exact outward unit normal at `point` (assumed on the surface): sphere
    /// `(p − c)/|p − c|`, plane `N`, cylinder radial, or ±axis strictly inside a cap (the rim
    /// counts as the side). `None` for [`Surface::Faceted`] and for points on the axis.
    pub fn exact_normal(&self, point: DVec3) -> Option<DVec3> {
        match *self {
            Surface::Sphere { centre, .. } => crate::math::try_normalize(point - centre),
            Surface::Plane { normal, .. } => Some(normal),
            Surface::Cylinder {
                centre,
                axis,
                radius,
                half_height,
                caps,
            } => cylinder::exact_normal(point - centre, axis, radius, half_height, caps),
            Surface::Faceted => None,
        }
    }
}

/// A tessellated primitive.
#[derive(Clone, Debug)]
pub struct Primitive {
    pub mesh: Mesh,
    pub surface: Surface,
    exact_normals: Option<Vec<DVec3>>,
}

impl Primitive {
    /// The exact surface normal at each vertex, when the surface has one.
    pub fn exact_vertex_normals(&self) -> Option<&[DVec3]> {
        self.exact_normals.as_deref()
    }

    /// The mesh carrying the exact vertex normals (the peer renderer's sphere), when defined.
    pub fn mesh_with_exact_normals(&self) -> Option<Mesh> {
        let normals = self.exact_normals.clone()?;
        self.mesh.with_normals(normals).ok()
    }
}

/// Builds a primitive from generated parts (validated like any mesh).
fn assemble(
    positions: Vec<DVec3>,
    polygons: Vec<Vec<usize>>,
    surface: Surface,
    exact_normals: Option<Vec<DVec3>>,
) -> Result<Primitive> {
    Ok(Primitive {
        mesh: Mesh::new(positions, &polygons, None)?,
        surface,
        exact_normals,
    })
}

/// A size parameter: finite and > 0.
fn check_size(field: &str, value: f64) -> Result<()> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(Error::number(field, value, "a finite length > 0"))
    }
}

/// A tessellation count in `minimum..=MAX_SEGMENTS`.
fn check_count(field: &str, value: usize, minimum: usize) -> Result<()> {
    if (minimum..=MAX_SEGMENTS).contains(&value) {
        Ok(())
    } else {
        Err(Error::number(
            field,
            value as f64,
            format!("a whole number from {minimum} to {MAX_SEGMENTS}"),
        ))
    }
}

/// The vertex count a primitive would have, at most [`MAX_VERTICES`].
fn check_vertex_count(primitive: &str, count: u128) -> Result<()> {
    if count <= MAX_VERTICES as u128 {
        Ok(())
    } else {
        Err(Error::input(
            primitive,
            format!("these counts make {count} vertices, more than the limit of {MAX_VERTICES}"),
        ))
    }
}

#[cfg(test)]
mod tests;
