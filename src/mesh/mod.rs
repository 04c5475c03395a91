//! Polygon meshes: vertices, polygons and their normals.
//!
//! In: positions, polygons as lists of vertex indices (triangles, quads, convex n-gons: the
//! lecture interpolates whole polygons), optional per-vertex normals; or an OBJ file
//! ([`load_obj`]), or a built-in primitive ([`primitives`]).
//! Out: a validated [`Mesh`], face normals (Newell's method), vertex normals (the lecture's
//! normalized sum, or area-/angle-weighted, with an optional crease angle), welding, bounding
//! boxes, polygon centres, transforms, convexity and planarity checks; T-junction detection
//! and the lecture's two fixes, subdivision and the ghost vertex ([`TJunction`]).
//!
//! Representation: a *vertex* owns a position and (optionally) a normal; every polygon corner
//! refers to one vertex. A vertex normal split by a crease angle therefore creates new vertices
//! at the same position. Polygons keep their corner order: counter-clockwise seen from the
//! front (the OBJ / OpenGL convention), so Newell's normal points outwards.
//!
//! Invariants of a [`Mesh`]: every position is finite; every polygon has at least 3 corners,
//! each in range; normals, when present, are one per vertex, finite and of unit length.
//! Repeated indices inside a polygon are allowed (welding can collapse a corner): such
//! polygons, like any zero-area polygon, have no face normal (`None`) rather than a NaN.

mod bounds;
mod monotone;
mod normals;
pub mod obj;
pub mod polygon;
pub mod primitives;
mod t_junction;
mod transform;
pub mod triangulate;
mod weld;

pub use bounds::BoundingBox;
pub use normals::{NormalWeighting, VertexNormalOptions};
pub use obj::{
    LoadReport, LoadedObj, ObjOptions, load_obj, load_obj_with, parse_obj, parse_obj_with, to_obj_string,
    write_obj,
};
pub use polygon::{
    DEGENERATE_RELATIVE_AREA, corner_angle, face_normal, is_convex, is_planar, newell_vector,
    planarity_deviation, polygon_area, polygon_centre,
};
pub use primitives::{Primitive, Surface};
pub use t_junction::{T_JUNCTION_TOLERANCE, TJunction, t_junction_example};
pub use triangulate::triangulate;
pub use weld::WeldReport;

use crate::error::{Error, Result};
use glam::DVec3;

/// Largest relative deviation of a given normal's length from 1 that [`Mesh::new`] accepts
/// before renormalizing it (file normals are often written with 6 digits).
pub const NORMAL_LENGTH_TOLERANCE: f64 = 1e-3;

/// A validated polygon mesh (see the module documentation for its invariants).
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    positions: Vec<DVec3>,
    normals: Option<Vec<DVec3>>,
    /// Corner `k` of polygon `p` is `corners[offsets[p] + k]`.
    corners: Vec<usize>,
    /// `offsets.len() == polygon_count + 1`, `offsets[0] == 0`.
    offsets: Vec<usize>,
}

impl Mesh {
    /// A mesh from positions, polygons (vertex indices, counter-clockwise from the front) and
    /// optional per-vertex normals (renormalized; they must be within
    /// [`NORMAL_LENGTH_TOLERANCE`] of unit length).
    pub fn new<P: AsRef<[usize]>>(
        positions: Vec<DVec3>,
        polygons: &[P],
        normals: Option<Vec<DVec3>>,
    ) -> Result<Self> {
        let mut corners = Vec::with_capacity(polygons.iter().map(|p| p.as_ref().len()).sum());
        let mut offsets = Vec::with_capacity(polygons.len() + 1);
        offsets.push(0);
        for polygon in polygons {
            corners.extend_from_slice(polygon.as_ref());
            offsets.push(corners.len());
        }
        Self::from_parts(positions, corners, offsets, normals)
    }

    /// The same as [`Mesh::new`], from the flat corner list and the polygon offsets.
    pub(crate) fn from_parts(
        positions: Vec<DVec3>,
        corners: Vec<usize>,
        offsets: Vec<usize>,
        normals: Option<Vec<DVec3>>,
    ) -> Result<Self> {
        validate_positions(&positions)?;
        validate_polygons(&corners, &offsets, positions.len())?;
        let normals = normals
            .map(|n| validate_normals(n, positions.len()))
            .transpose()?;
        Ok(Mesh {
            positions,
            normals,
            corners,
            offsets,
        })
    }

    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    pub fn polygon_count(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Number of triangles once every polygon is fan-triangulated: `Σ (corners − 2)`.
    pub fn triangle_count(&self) -> usize {
        self.polygons().map(|p| p.len() - 2).sum()
    }

    /// How many polygons have exactly `corners` corners (3 for triangles, 4 for quads).
    pub fn polygons_with_corners(&self, corners: usize) -> usize {
        self.polygons().filter(|p| p.len() == corners).count()
    }

    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    pub fn position(&self, vertex: usize) -> DVec3 {
        self.positions[vertex]
    }

    /// Per-vertex unit normals, when the mesh carries them.
    pub fn normals(&self) -> Option<&[DVec3]> {
        self.normals.as_deref()
    }

    /// The vertex indices of polygon `index`, in counter-clockwise order. Panics when out of
    /// range, like slice indexing.
    #[inline]
    pub fn polygon(&self, index: usize) -> &[usize] {
        &self.corners[self.offsets[index]..self.offsets[index + 1]]
    }

    /// Every polygon, in order.
    pub fn polygons(&self) -> impl ExactSizeIterator<Item = &[usize]> + '_ {
        self.offsets.windows(2).map(|w| &self.corners[w[0]..w[1]])
    }

    /// The positions of polygon `index`'s corners.
    pub fn polygon_positions(&self, index: usize) -> Vec<DVec3> {
        self.polygon(index).iter().map(|&v| self.positions[v]).collect()
    }

    /// The lecture's flat-shading point, "the middle of the polygon": the vertex average.
    /// (No allocation: flat shading calls it once per polygon per frame.)
    pub fn polygon_centre(&self, index: usize) -> DVec3 {
        polygon::centre_of(self.polygon(index).iter().map(|&v| self.positions[v]))
    }

    /// Every polygon's [`Mesh::polygon_centre`], in order.
    pub fn polygon_centres(&self) -> Vec<DVec3> {
        (0..self.polygon_count())
            .map(|p| self.polygon_centre(p))
            .collect()
    }

    /// The same mesh with the given per-vertex normals (validated as in [`Mesh::new`]).
    pub fn with_normals(&self, normals: Vec<DVec3>) -> Result<Mesh> {
        let normals = validate_normals(normals, self.positions.len())?;
        Ok(Mesh {
            normals: Some(normals),
            ..self.clone()
        })
    }

    /// Every polygon split into the fan `(v_0, v_i, v_{i+1})`, as the peer renderer (OpenGL)
    /// draws polygons; vertices unchanged.
    pub fn fan_triangulated(&self) -> Mesh {
        let triangles: Vec<[usize; 3]> = self
            .polygons()
            .flat_map(|p| (1..p.len() - 1).map(move |i| [p[0], p[i], p[i + 1]]))
            .collect();
        Mesh::new(self.positions.clone(), &triangles, self.normals.clone())
            .expect("a fan of a valid mesh is valid")
    }

    /// The same mesh without normals.
    pub fn without_normals(&self) -> Mesh {
        Mesh {
            normals: None,
            ..self.clone()
        }
    }

    /// Whether polygon `index` is convex (see [`is_convex`] for `tolerance`).
    pub fn is_polygon_convex(&self, index: usize, tolerance: f64) -> bool {
        is_convex(&self.polygon_positions(index), tolerance)
    }

    /// Whether polygon `index` is planar (see [`is_planar`] for `tolerance`).
    pub fn is_polygon_planar(&self, index: usize, tolerance: f64) -> bool {
        is_planar(&self.polygon_positions(index), tolerance)
    }
}

fn validate_positions(positions: &[DVec3]) -> Result<()> {
    match positions.iter().position(|p| !p.is_finite()) {
        Some(v) => Err(Error::input(
            format!("vertex {}", v + 1),
            format!(
                "position {} is not finite, expected three finite numbers",
                positions[v]
            ),
        )),
        None => Ok(()),
    }
}

fn validate_polygons(corners: &[usize], offsets: &[usize], vertex_count: usize) -> Result<()> {
    for (p, w) in offsets.windows(2).enumerate() {
        let polygon = &corners[w[0]..w[1]];
        if polygon.len() < 3 {
            return Err(Error::input(
                format!("polygon {}", p + 1),
                format!("{} corners, expected at least 3", polygon.len()),
            ));
        }
        if let Some(&bad) = polygon.iter().find(|&&v| v >= vertex_count) {
            return Err(Error::input(
                format!("polygon {}", p + 1),
                format!("vertex index {bad} is out of range, the mesh has {vertex_count} vertices"),
            ));
        }
    }
    Ok(())
}

fn validate_normals(mut normals: Vec<DVec3>, vertex_count: usize) -> Result<Vec<DVec3>> {
    if normals.len() != vertex_count {
        return Err(Error::input(
            "normals",
            format!(
                "{} normals for {vertex_count} vertices, expected one per vertex",
                normals.len()
            ),
        ));
    }
    for (v, n) in normals.iter_mut().enumerate() {
        let length = crate::math::length(*n);
        if !n.is_finite() || (length - 1.0).abs() > NORMAL_LENGTH_TOLERANCE {
            return Err(Error::input(
                format!("normal of vertex {}", v + 1),
                format!("{n} has length {length}, expected a finite unit vector"),
            ));
        }
        *n = unit_length(*n);
    }
    Ok(normals)
}

/// `n / |n|`, but `n` itself when it is already of unit length to within rounding, so that
/// normalizing twice (reading back a written normal) changes no bit.
pub(crate) fn unit_length(n: DVec3) -> DVec3 {
    let length = crate::math::length(n);
    if (length - 1.0).abs() <= 4.0 * f64::EPSILON {
        n
    } else {
        n / length
    }
}

#[cfg(test)]
mod tests;
