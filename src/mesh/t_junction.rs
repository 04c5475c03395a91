//! T-junctions ("T-vertices") and the lecture's two fixes.
//!
//! In: a [`Mesh`]; a tolerance relative to each edge's length ([`T_JUNCTION_TOLERANCE`]).
//! Out: [`Mesh::t_junctions`]: every vertex C lying strictly inside an edge A–B of a polygon
//! that does not use C (the lecture's figure: A, B shared by all polygons, C not shared by
//! the polygon on the left); [`Mesh::ghost_vertex_fixed`]: C inserted into that polygon as a
//! corner referring to C's own vertex (so it carries C's normal, hence C's shading values; the
//! polygon gains a collinear corner, its outline is unchanged); [`Mesh::subdivided`]: those
//! polygons cut into triangles that share all their vertices.
//!
//! Invariants: detection is exact for points on the segment (distance ≤ tolerance · |AB|,
//! farther than tolerance · |AB| from both ends); a polygon already having a corner at C's
//! position is not a junction. Neither fix adds or moves a vertex; the ghost-vertex fix keeps
//! the polygon count and order; after either fix, detection finds no junction.

use super::Mesh;
use crate::error::Result;
use glam::DVec3;
use std::collections::HashMap;

/// Largest distance of C from the segment A–B, and smallest distance from A and from B, as a
/// fraction of |AB|, for C to count as lying inside the edge.
pub const T_JUNCTION_TOLERANCE: f64 = 1e-6;

/// A vertex lying inside another polygon's edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TJunction {
    /// The T-vertex C.
    pub vertex: usize,
    /// The polygon whose edge C lies in, without having C as a corner.
    pub polygon: usize,
    /// The edge's corners A and B, in the polygon's order (A then B).
    pub edge: (usize, usize),
    /// Corner index of A in the polygon (the edge runs from corner `corner` to the next).
    pub corner: usize,
    /// C = A + t (B − A), 0 < t < 1.
    pub t: f64,
    /// Distance of C from the line A–B, relative to |AB|.
    pub relative_distance: f64,
}

/// Vertices bucketed on a uniform grid, for finding those near a segment.
struct Grid {
    cell: f64,
    cells: HashMap<(i64, i64, i64), Vec<usize>>,
}

impl Grid {
    fn new(mesh: &Mesh) -> Grid {
        let cell = typical_edge_length(mesh).max(f64::MIN_POSITIVE);
        let mut cells: HashMap<_, Vec<usize>> = HashMap::new();
        for (v, &p) in mesh.positions().iter().enumerate() {
            cells.entry(key(p, cell)).or_default().push(v);
        }
        Grid { cell, cells }
    }

    /// Vertices within the box around segment `a–b` grown by `margin`.
    fn near_segment(&self, a: DVec3, b: DVec3, margin: f64, found: &mut Vec<usize>) {
        found.clear();
        let (lo, hi) = (
            key(a.min(b) - DVec3::splat(margin), self.cell),
            key(a.max(b) + DVec3::splat(margin), self.cell),
        );
        // A huge edge against a fine grid: scan every occupied cell instead.
        let span = (hi.0 - lo.0 + 1) as f64 * (hi.1 - lo.1 + 1) as f64 * (hi.2 - lo.2 + 1) as f64;
        if span > self.cells.len() as f64 {
            let inside = |k: &(i64, i64, i64)| {
                (lo.0..=hi.0).contains(&k.0) && (lo.1..=hi.1).contains(&k.1) && (lo.2..=hi.2).contains(&k.2)
            };
            found.extend(
                self.cells
                    .iter()
                    .filter(|(k, _)| inside(k))
                    .flat_map(|(_, v)| v.iter().copied()),
            );
            return;
        }
        for i in lo.0..=hi.0 {
            for j in lo.1..=hi.1 {
                for k in lo.2..=hi.2 {
                    if let Some(v) = self.cells.get(&(i, j, k)) {
                        found.extend_from_slice(v);
                    }
                }
            }
        }
    }
}

fn key(p: DVec3, cell: f64) -> (i64, i64, i64) {
    let f = |v: f64| (v / cell).floor().clamp(-1e15, 1e15) as i64;
    (f(p.x), f(p.y), f(p.z))
}

/// The median polygon-edge length (the grid's cell size).
fn typical_edge_length(mesh: &Mesh) -> f64 {
    let mut lengths: Vec<f64> = mesh
        .polygons()
        .flat_map(|p| (0..p.len()).map(move |k| (p[k], p[(k + 1) % p.len()])))
        .map(|(a, b)| (mesh.position(a) - mesh.position(b)).length())
        .filter(|l| *l > 0.0 && l.is_finite())
        .collect();
    if lengths.is_empty() {
        return 1.0;
    }
    let middle = lengths.len() / 2;
    *lengths.select_nth_unstable_by(middle, f64::total_cmp).1
}

/// Where C lies relative to segment A–B: `Some((t, relative distance))` when inside it.
fn inside_edge(a: DVec3, b: DVec3, c: DVec3, tolerance: f64) -> Option<(f64, f64)> {
    let ab = b - a;
    let length = ab.length();
    if length == 0.0 || !length.is_finite() {
        return None;
    }
    let t = (c - a).dot(ab) / (length * length);
    let distance = (c - (a + ab * t)).length() / length;
    let margin = tolerance;
    let away_from_ends = (c - a).length() > margin * length && (c - b).length() > margin * length;
    (t > 0.0 && t < 1.0 && distance <= tolerance && away_from_ends).then_some((t, distance))
}

impl Mesh {
    /// Every T-junction, ordered by polygon, edge, then position along the edge.
    pub fn t_junctions(&self, tolerance: f64) -> Vec<TJunction> {
        let grid = Grid::new(self);
        let mut found = Vec::new();
        let mut junctions = Vec::new();
        for (p, polygon) in self.polygons().enumerate() {
            let corners: Vec<DVec3> = polygon.iter().map(|&v| self.position(v)).collect();
            for k in 0..polygon.len() {
                let (a, b) = (polygon[k], polygon[(k + 1) % polygon.len()]);
                let (pa, pb) = (self.position(a), self.position(b));
                let margin = tolerance * (pb - pa).length();
                grid.near_segment(pa, pb, margin, &mut found);
                let mut on_edge: Vec<TJunction> = found
                    .iter()
                    .filter(|&&c| !polygon.contains(&c) && !corners.contains(&self.position(c)))
                    .filter_map(|&c| {
                        let (t, d) = inside_edge(pa, pb, self.position(c), tolerance)?;
                        Some(TJunction {
                            vertex: c,
                            polygon: p,
                            edge: (a, b),
                            corner: k,
                            t,
                            relative_distance: d,
                        })
                    })
                    .collect();
                on_edge.sort_by(|x, y| x.t.total_cmp(&y.t).then(x.vertex.cmp(&y.vertex)));
                // Several vertices at one position (unwelded copies) make one corner.
                on_edge.dedup_by(|x, y| self.position(x.vertex) == self.position(y.vertex));
                junctions.extend(on_edge);
            }
        }
        junctions
    }

    /// The lecture's solution 2: each junction's vertex C inserted into its polygon as a
    /// ghost corner between A and B, referring to C's vertex (so it shares C's values).
    pub fn ghost_vertex_fixed(&self, junctions: &[TJunction]) -> Result<Mesh> {
        let polygons: Vec<Vec<usize>> = (0..self.polygon_count())
            .map(|p| self.with_ghosts(p, junctions))
            .collect();
        Mesh::new(
            self.positions().to_vec(),
            &polygons,
            self.normals().map(<[DVec3]>::to_vec),
        )
    }

    /// The lecture's solution 1: each polygon with a junction cut into triangles over its
    /// corners and its T-vertices, so that neighbouring polygons share all their vertices.
    /// Other polygons are kept as they are, in order, before the new triangles.
    pub fn subdivided(&self, junctions: &[TJunction]) -> Result<Mesh> {
        let mut kept = Vec::new();
        let mut cut = Vec::new();
        for p in 0..self.polygon_count() {
            if junctions.iter().any(|j| j.polygon == p) {
                let corners = self.with_ghosts(p, junctions);
                cut.extend(self.convex_ears(corners));
            } else {
                kept.push(self.polygon(p).to_vec());
            }
        }
        kept.extend(cut);
        Mesh::new(
            self.positions().to_vec(),
            &kept,
            self.normals().map(<[DVec3]>::to_vec),
        )
    }

    /// Polygon `p`'s corners with the junctions' vertices inserted along their edges.
    fn with_ghosts(&self, p: usize, junctions: &[TJunction]) -> Vec<usize> {
        let polygon = self.polygon(p);
        let mut corners = Vec::with_capacity(polygon.len());
        for (k, &v) in polygon.iter().enumerate() {
            corners.push(v);
            let mut on_edge: Vec<&TJunction> = junctions
                .iter()
                .filter(|j| j.polygon == p && j.corner == k)
                .collect();
            on_edge.sort_by(|x, y| x.t.total_cmp(&y.t));
            corners.extend(on_edge.iter().map(|j| j.vertex));
        }
        corners
    }

    /// Ear clipping for a convex polygon with collinear corners: repeatedly cut off a corner
    /// whose triangle has non-zero area. Every corner ends up in some triangle.
    fn convex_ears(&self, mut corners: Vec<usize>) -> Vec<Vec<usize>> {
        let mut triangles = Vec::new();
        let area = |a: usize, b: usize, c: usize| {
            let (pa, pb, pc) = (self.position(a), self.position(b), self.position(c));
            (pb - pa).cross(pc - pa).length()
        };
        let scale = |a: usize, b: usize| (self.position(a) - self.position(b)).length_squared();
        while corners.len() > 3 {
            let n = corners.len();
            let ear = (0..n).find(|&k| {
                let (prev, here, next) = (corners[(k + n - 1) % n], corners[k], corners[(k + 1) % n]);
                area(prev, here, next) > T_JUNCTION_TOLERANCE * scale(prev, next).max(scale(here, next))
            });
            let Some(k) = ear else { break };
            triangles.push(vec![corners[(k + n - 1) % n], corners[k], corners[(k + 1) % n]]);
            corners.remove(k);
        }
        if corners.len() == 3 {
            triangles.push(corners);
        }
        triangles
    }
}

/// The lecture's figure as a mesh in the plane z = 0, facing +z: on the left a large
/// triangle A, B, X; on the right two triangles sharing the T-vertex C = A + 0.4 (B − A).
/// Normals are given per vertex (tilted at C and X), so that C's Gouraud value differs
/// from the interpolation of A's and B's and the seam shows.
pub fn t_junction_example() -> Mesh {
    let positions = vec![
        DVec3::new(0.0, -1.0, 0.0), // A
        DVec3::new(0.0, 1.0, 0.0),  // B
        DVec3::new(0.0, -0.2, 0.0), // C, inside A–B
        DVec3::new(-1.5, 0.0, 0.0), // X
        DVec3::new(1.5, 0.0, 0.0),  // Y
    ];
    let normals = [
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(0.0, 0.2, 1.0),
        DVec3::new(0.6, -0.3, 1.0),
        DVec3::new(-0.3, 0.0, 1.0),
        DVec3::new(0.3, 0.1, 1.0),
    ]
    .map(DVec3::normalize)
    .to_vec();
    let polygons = [vec![0, 1, 3], vec![0, 4, 2], vec![2, 4, 1]];
    Mesh::new(positions, &polygons, Some(normals)).expect("a valid mesh")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_example_has_one_junction_and_both_fixes_remove_it() {
        let mesh = t_junction_example();
        let found = mesh.t_junctions(T_JUNCTION_TOLERANCE);
        assert_eq!(found.len(), 1);
        let j = found[0];
        assert_eq!((j.vertex, j.polygon, j.edge), (2, 0, (0, 1)));
        assert!((j.t - 0.4).abs() < 1e-12);
        let ghost = mesh.ghost_vertex_fixed(&found).unwrap();
        assert_eq!(ghost.polygon(0), [0, 2, 1, 3]);
        assert!(ghost.t_junctions(T_JUNCTION_TOLERANCE).is_empty());
        let cut = mesh.subdivided(&found).unwrap();
        assert_eq!(cut.polygon_count(), 4);
        assert!(cut.t_junctions(T_JUNCTION_TOLERANCE).is_empty());
        assert!(cut.polygons().all(|p| p.len() == 3));
    }
}
