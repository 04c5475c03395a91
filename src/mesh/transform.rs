//! Affine transforms of a mesh.
//!
//! In: a mesh and a `DMat4` (affine: last row 0 0 0 1).
//! Out: the transformed mesh: positions by the matrix, normals by the inverse transpose of its
//! linear part, renormalized.
//!
//! Invariants: a mirroring transform (negative determinant) reverses every polygon's corner
//! order, so polygons stay counter-clockwise from the front and Newell normals stay outward;
//! a singular, projective or non-finite matrix is an error.

use super::Mesh;
use crate::error::{Error, Result};
use crate::math::try_normalize;
use glam::{DMat3, DMat4, DVec4};

impl Mesh {
    /// The mesh moved by the affine `matrix`.
    pub fn transformed(&self, matrix: DMat4) -> Result<Mesh> {
        let linear = validate_affine(matrix)?;
        // N' = (M⁻¹)ᵀ N, renormalized
        let normal_matrix = linear.inverse().transpose();
        let positions = self
            .positions()
            .iter()
            .map(|&p| matrix.transform_point3(p))
            .collect();
        let normals = self.normals().map(|ns| {
            ns.iter()
                .map(|&n| try_normalize(normal_matrix * n).unwrap_or(n))
                .collect()
        });
        let mut corners = self.corners.clone();
        if linear.determinant() < 0.0 {
            for w in self.offsets.windows(2) {
                corners[w[0]..w[1]].reverse();
            }
        }
        Mesh::from_parts(positions, corners, self.offsets.clone(), normals)
    }
}

fn validate_affine(matrix: DMat4) -> Result<DMat3> {
    if !matrix.is_finite() || matrix.row(3) != DVec4::W {
        return Err(Error::input(
            "transform",
            "expected a finite affine matrix (last row 0 0 0 1)",
        ));
    }
    let linear = DMat3::from_mat4(matrix);
    let determinant = linear.determinant();
    if !determinant.is_finite() || determinant.abs() <= f64::MIN_POSITIVE {
        return Err(Error::number(
            "transform determinant",
            determinant,
            "a non-zero finite value",
        ));
    }
    Ok(linear)
}
