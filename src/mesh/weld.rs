//! Welding: merging vertices that share a position.
//!
//! In: a mesh and a distance `tolerance` ≥ 0.
//! Out: the mesh where each vertex within `tolerance` of an earlier kept vertex (and, when the
//! mesh has normals, with a normal within [`WELD_NORMAL_TOLERANCE`] of that vertex's) is
//! replaced by it, plus a [`WeldReport`]. Use [`Mesh::without_normals`] first to weld
//! regardless of normals (normals then have to be recomputed anyway).
//!
//! Invariants: the polygon count and every polygon's corner count are unchanged (a polygon
//! whose corners merge keeps the repeated index and becomes degenerate); kept vertices stay in
//! their original order; kept vertices are pairwise farther apart than `tolerance` (or differ
//! in normal), so welding twice merges nothing more (idempotence).

use super::Mesh;
use crate::error::{Error, Result};
use glam::DVec3;
use std::collections::HashMap;

/// Largest `|N_a − N_b|` of two vertices that [`Mesh::welded`] merges.
pub const WELD_NORMAL_TOLERANCE: f64 = 1e-6;

/// What welding did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WeldReport {
    pub vertices_before: usize,
    pub vertices_after: usize,
    /// `vertices_before − vertices_after`.
    pub merged: usize,
}

impl Mesh {
    /// The mesh with coincident vertices merged (see the module documentation).
    pub fn welded(&self, tolerance: f64) -> Result<(Mesh, WeldReport)> {
        if !(tolerance >= 0.0 && tolerance.is_finite()) {
            return Err(Error::number(
                "weld tolerance",
                tolerance,
                "a finite distance ≥ 0",
            ));
        }
        let mut grid = Grid::new(tolerance);
        let mut kept = Vec::new();
        let mut remap = Vec::with_capacity(self.vertex_count());
        for v in 0..self.vertex_count() {
            let found = grid
                .nearby(self.position(v))
                .find(|&k| self.same_vertex(k, v, tolerance));
            remap.push(found.map_or_else(|| keep(&mut grid, &mut kept, self.position(v), v), |k| remap[k]));
        }
        let positions = kept.iter().map(|&v| self.position(v)).collect();
        let normals = self.normals().map(|ns| kept.iter().map(|&v| ns[v]).collect());
        let corners = self.corners.iter().map(|&v| remap[v]).collect();
        let report = WeldReport {
            vertices_before: self.vertex_count(),
            vertices_after: kept.len(),
            merged: self.vertex_count() - kept.len(),
        };
        Ok((
            Mesh::from_parts(positions, corners, self.offsets.clone(), normals)?,
            report,
        ))
    }

    fn same_vertex(&self, a: usize, b: usize, tolerance: f64) -> bool {
        let close = self.position(a).distance(self.position(b)) <= tolerance;
        close
            && self
                .normals()
                .is_none_or(|ns| ns[a].distance(ns[b]) <= WELD_NORMAL_TOLERANCE)
    }
}

/// Makes `v` a kept vertex; returns its new index.
fn keep(grid: &mut Grid, kept: &mut Vec<usize>, position: DVec3, v: usize) -> usize {
    grid.insert(position, v);
    kept.push(v);
    kept.len() - 1
}

/// A hash grid of kept vertices with cells of side `tolerance` (exact positions when 0), so
/// that every kept vertex within `tolerance` of a point is in one of its 27 neighbour cells.
struct Grid {
    cell: f64,
    cells: HashMap<[i64; 3], Vec<usize>>,
}

impl Grid {
    fn new(tolerance: f64) -> Self {
        Grid {
            cell: tolerance,
            cells: HashMap::new(),
        }
    }

    fn key(&self, p: DVec3) -> [i64; 3] {
        if self.cell == 0.0 {
            // + 0.0 turns −0.0 into 0.0, so both land in one cell
            return (p + 0.0).to_array().map(|c| c.to_bits() as i64);
        }
        (p / self.cell).floor().to_array().map(|c| c as i64)
    }

    fn insert(&mut self, p: DVec3, v: usize) {
        let key = self.key(p);
        self.cells.entry(key).or_default().push(v);
    }

    /// Kept vertices in the cells around `p`, lowest index first.
    fn nearby(&self, p: DVec3) -> impl Iterator<Item = usize> + '_ {
        let [x, y, z] = self.key(p);
        let reach: i64 = if self.cell == 0.0 { 0 } else { 1 };
        let mut found: Vec<usize> = Vec::new();
        for dx in -reach..=reach {
            for dy in -reach..=reach {
                for dz in -reach..=reach {
                    let key = [x.saturating_add(dx), y.saturating_add(dy), z.saturating_add(dz)];
                    found.extend(self.cells.get(&key).into_iter().flatten());
                }
            }
        }
        found.sort_unstable();
        found.into_iter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_with_a_duplicated_edge_weld_to_four_vertices() {
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::X, DVec3::Y, DVec3::ONE];
        let mesh = Mesh::new(p.to_vec(), &[[0, 1, 2], [3, 5, 4]], None).unwrap();
        let (welded, report) = mesh.welded(1e-9).unwrap();
        assert_eq!(report.merged, 2);
        assert_eq!(welded.polygon(1), &[1, 3, 2]);
        assert_eq!(welded.polygon_count(), 2);
    }

    #[test]
    fn negative_or_nan_weld_tolerance_is_an_error() {
        let mesh = Mesh::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], &[[0, 1, 2]], None).unwrap();
        assert!(mesh.welded(-1.0).is_err());
        assert!(mesh.welded(f64::NAN).is_err());
    }

    #[test]
    fn vertices_with_different_normals_are_not_welded() {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ZERO];
        let n = vec![DVec3::Z, DVec3::Z, DVec3::Z, DVec3::X];
        let mesh = Mesh::new(p, &[[0, 1, 2], [3, 1, 2]], Some(n)).unwrap();
        assert_eq!(mesh.welded(1e-6).unwrap().1.merged, 0);
        assert_eq!(mesh.without_normals().welded(1e-6).unwrap().1.merged, 1);
    }
}
