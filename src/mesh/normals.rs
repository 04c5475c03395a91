//! Face and vertex normals, with an optional crease angle.
//!
//! In: a mesh; a [`NormalWeighting`]; optionally a crease angle in degrees.
//! Out: face normals (Newell's method, `None` when degenerate); vertex normals
//! `N_v = Σ w_i N_i / |Σ w_i N_i|` over the faces adjacent to `v` (the lecture's normalized sum
//! when every `w_i = 1`, computed by [`normalized_sum`]); with a crease angle, a mesh whose
//! vertices are split wherever adjacent faces meet at more than that angle.
//!
//! Invariants: every normal produced is finite and of unit length. Degenerate faces contribute
//! nothing. A vertex whose sum vanishes (cancelling normals, only degenerate faces, or no face)
//! has no normal in [`Mesh::vertex_normals`]; [`Mesh::with_vertex_normals`] gives it the normal
//! of an adjacent non-degenerate face, or +Z when there is none (such a vertex touches only
//! zero-area polygons, which cover no pixel). Without a crease angle, vertex indices are
//! unchanged; with one, each vertex keeps its index for its first group of faces and the other
//! groups become new vertices appended at the end.

use super::Mesh;
use super::polygon::{corner_angle, face_normal, newell_vector};
use crate::error::{Error, Result};
use crate::math::normalized_sum;
use glam::DVec3;

/// How the adjacent face normals are weighted in a vertex normal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NormalWeighting {
    /// The lecture's: every adjacent face counts once, `N_v = Σ N_i / |Σ N_i|`.
    #[default]
    Uniform,
    /// Each face weighted by its area (`Σ newell_i / 2`): large faces dominate.
    Area,
    /// Each face weighted by its interior angle at the vertex (Thürmer & Wüthrich): splitting
    /// a planar face into smaller ones changes no normal.
    Angle,
}

/// How [`Mesh::with_vertex_normals`] builds its normals.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VertexNormalOptions {
    pub weighting: NormalWeighting,
    /// Split a vertex where two faces sharing an edge at it meet at more than this angle
    /// (degrees, in [0, 180]); `None` never splits.
    pub crease_angle_degrees: Option<f64>,
}

/// The faces around each vertex: `entries[offsets[v]..offsets[v + 1]]` lists the polygons that
/// use vertex `v` (each polygon once, in polygon order).
struct VertexFaces {
    offsets: Vec<usize>,
    entries: Vec<usize>,
}

impl VertexFaces {
    fn new(mesh: &Mesh) -> Self {
        let mut lists = vec![Vec::new(); mesh.vertex_count()];
        for (p, polygon) in mesh.polygons().enumerate() {
            for (k, &v) in polygon.iter().enumerate() {
                if !polygon[..k].contains(&v) {
                    lists[v].push(p);
                }
            }
        }
        let mut offsets = vec![0];
        let mut entries = Vec::new();
        for list in lists {
            entries.extend(list);
            offsets.push(entries.len());
        }
        VertexFaces { offsets, entries }
    }

    fn of(&self, vertex: usize) -> &[usize] {
        &self.entries[self.offsets[vertex]..self.offsets[vertex + 1]]
    }
}

impl Mesh {
    /// The unit normal of polygon `index` (Newell's method), `None` when it has zero area.
    pub fn face_normal(&self, index: usize) -> Option<DVec3> {
        face_normal(&self.polygon_positions(index))
    }

    /// Every polygon's face normal, in polygon order.
    pub fn face_normals(&self) -> Vec<Option<DVec3>> {
        (0..self.polygon_count()).map(|p| self.face_normal(p)).collect()
    }

    /// Per-vertex normals with the given weighting, without splitting; `None` where the
    /// weighted sum vanishes.
    pub fn vertex_normals(&self, weighting: NormalWeighting) -> Vec<Option<DVec3>> {
        let contributions = FaceContributions::new(self, weighting);
        let faces = VertexFaces::new(self);
        (0..self.vertex_count())
            .map(|v| contributions.normal_at(v, faces.of(v)))
            .collect()
    }

    /// The mesh with computed vertex normals (replacing any it had), split at creases.
    pub fn with_vertex_normals(&self, options: VertexNormalOptions) -> Result<Mesh> {
        let cos_crease = options
            .crease_angle_degrees
            .map(validate_crease_angle)
            .transpose()?;
        let contributions = FaceContributions::new(self, options.weighting);
        let faces = VertexFaces::new(self);
        let mut split = Split::new(self);
        for v in 0..self.vertex_count() {
            let groups = match cos_crease {
                Some(cos) => crease_groups(self, v, faces.of(v), &contributions, cos),
                None => vec![faces.of(v).to_vec()],
            };
            split.add_vertex(v, &groups, &contributions);
        }
        split.finish()
    }
}

fn validate_crease_angle(degrees: f64) -> Result<f64> {
    if !(0.0..=180.0).contains(&degrees) {
        return Err(Error::number(
            "crease_angle_degrees",
            degrees,
            "an angle in [0, 180] degrees",
        ));
    }
    Ok(degrees.to_radians().cos())
}

/// Unit face normals and each face's weighted contribution at a vertex.
struct FaceContributions<'a> {
    mesh: &'a Mesh,
    weighting: NormalWeighting,
    unit: Vec<Option<DVec3>>,
}

impl<'a> FaceContributions<'a> {
    fn new(mesh: &'a Mesh, weighting: NormalWeighting) -> Self {
        FaceContributions {
            mesh,
            weighting,
            unit: mesh.face_normals(),
        }
    }

    /// `w_i N_i` of polygon `p` at `vertex` (zero for a degenerate polygon).
    fn at(&self, p: usize, vertex: usize) -> DVec3 {
        let Some(unit) = self.unit[p] else {
            return DVec3::ZERO;
        };
        match self.weighting {
            NormalWeighting::Uniform => unit,
            // |newell| = 2 · area, and newell ∥ N
            NormalWeighting::Area => unit * newell_vector(&self.mesh.polygon_positions(p)).length() / 2.0,
            NormalWeighting::Angle => unit * self.angle_at(p, vertex),
        }
    }

    /// Sum of the interior angles of polygon `p` at the corners using `vertex`.
    fn angle_at(&self, p: usize, vertex: usize) -> f64 {
        let points = self.mesh.polygon_positions(p);
        let polygon = self.mesh.polygon(p);
        (0..polygon.len())
            .filter(|&k| polygon[k] == vertex)
            .map(|k| corner_angle(&points, k))
            .sum()
    }

    /// `normalized_sum` of the contributions of `faces` at `vertex`.
    fn normal_at(&self, vertex: usize, faces: &[usize]) -> Option<DVec3> {
        let weighted: Vec<DVec3> = faces.iter().map(|&p| self.at(p, vertex)).collect();
        normalized_sum(&weighted)
    }

    /// A stand-in for an undefined vertex normal (see the module documentation).
    fn fallback(&self, faces: &[usize]) -> DVec3 {
        faces.iter().find_map(|&p| self.unit[p]).unwrap_or(DVec3::Z)
    }
}

/// The faces around `vertex` grouped into smooth patches: two non-degenerate faces sharing an
/// edge at the vertex join when `N_a · N_b ≥ cos(crease)`; a degenerate face joins the group
/// of its first edge neighbour. The group holding the first face comes first.
fn crease_groups(
    mesh: &Mesh,
    vertex: usize,
    faces: &[usize],
    contributions: &FaceContributions,
    cos_crease: f64,
) -> Vec<Vec<usize>> {
    let mut sets = UnionFind::new(faces.len());
    let edges: Vec<[usize; 2]> = faces
        .iter()
        .map(|&p| edge_neighbours(mesh.polygon(p), vertex))
        .collect();
    let shares_edge = |a: usize, b: usize| edges[a].iter().any(|w| edges[b].contains(w));
    let smooth = |a: usize, b: usize| match (contributions.unit[faces[a]], contributions.unit[faces[b]]) {
        (Some(na), Some(nb)) => na.dot(nb) >= cos_crease - ANGLE_ROUNDING,
        _ => false,
    };
    for a in 0..faces.len() {
        for b in a + 1..faces.len() {
            if shares_edge(a, b) && smooth(a, b) {
                sets.union(a, b);
            }
        }
    }
    attach_degenerate_faces(&mut sets, faces, contributions, shares_edge);
    sets.groups()
        .into_iter()
        .map(|g| g.iter().map(|&i| faces[i]).collect())
        .collect()
}

/// Slack on `N_a · N_b ≥ cos θ` so that faces meeting at exactly the crease angle stay joined.
const ANGLE_ROUNDING: f64 = 1e-12;

fn attach_degenerate_faces(
    sets: &mut UnionFind,
    faces: &[usize],
    contributions: &FaceContributions,
    shares_edge: impl Fn(usize, usize) -> bool,
) {
    for a in (0..faces.len()).filter(|&a| contributions.unit[faces[a]].is_none()) {
        if let Some(b) = (0..faces.len()).find(|&b| b != a && shares_edge(a, b)) {
            sets.union(a, b);
        }
    }
}

/// The vertices before and after `vertex` in `polygon` (its two edges at the vertex).
fn edge_neighbours(polygon: &[usize], vertex: usize) -> [usize; 2] {
    let n = polygon.len();
    let k = polygon.iter().position(|&v| v == vertex).unwrap_or(0);
    [polygon[(k + n - 1) % n], polygon[(k + 1) % n]]
}

/// Disjoint sets over `0..n`, with groups listed in order of their smallest member.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n).collect(),
        }
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        // the smaller index stays the root, so groups come out in order of first member
        self.parent[ra.max(rb)] = ra.min(rb);
    }

    fn groups(&mut self) -> Vec<Vec<usize>> {
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut slot = vec![usize::MAX; self.parent.len()];
        for i in 0..self.parent.len() {
            let root = self.find(i);
            if slot[root] == usize::MAX {
                slot[root] = groups.len();
                groups.push(Vec::new());
            }
            groups[slot[root]].push(i);
        }
        groups
    }
}

/// The mesh being rebuilt with one vertex per (vertex, group).
struct Split<'a> {
    mesh: &'a Mesh,
    positions: Vec<DVec3>,
    normals: Vec<DVec3>,
    corners: Vec<usize>,
}

impl<'a> Split<'a> {
    fn new(mesh: &'a Mesh) -> Self {
        Split {
            mesh,
            positions: mesh.positions().to_vec(),
            normals: vec![DVec3::Z; mesh.vertex_count()],
            corners: mesh.corners.clone(),
        }
    }

    /// Vertex `v` keeps its index for `groups[0]`; every other group gets a new vertex, and the
    /// corners of that group's polygons that used `v` are redirected to it.
    fn add_vertex(&mut self, v: usize, groups: &[Vec<usize>], contributions: &FaceContributions) {
        for (g, faces) in groups.iter().enumerate() {
            let normal = contributions
                .normal_at(v, faces)
                .unwrap_or_else(|| contributions.fallback(faces));
            let index = if g == 0 { v } else { self.new_vertex(v) };
            self.normals[index] = normal;
            if g > 0 {
                self.redirect(v, index, faces);
            }
        }
    }

    fn new_vertex(&mut self, v: usize) -> usize {
        self.positions.push(self.positions[v]);
        self.normals.push(DVec3::Z);
        self.positions.len() - 1
    }

    fn redirect(&mut self, from: usize, to: usize, faces: &[usize]) {
        for &p in faces {
            let range = self.mesh.offsets[p]..self.mesh.offsets[p + 1];
            for corner in &mut self.corners[range] {
                if *corner == from {
                    *corner = to;
                }
            }
        }
    }

    fn finish(self) -> Result<Mesh> {
        Mesh::from_parts(
            self.positions,
            self.corners,
            self.mesh.offsets.clone(),
            Some(self.normals),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two unit squares sharing the edge x = 0, folded by `fold_degrees` about it.
    fn folded_pair(fold_degrees: f64) -> Mesh {
        let t = fold_degrees.to_radians();
        let positions = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(-t.cos(), 0.0, t.sin()),
            DVec3::new(-t.cos(), 1.0, t.sin()),
        ];
        Mesh::new(positions, &[[0, 2, 3, 1], [4, 0, 1, 5]], None).unwrap()
    }

    #[test]
    fn uniform_vertex_normal_on_a_fold_is_the_bisector() {
        let normals = folded_pair(90.0).vertex_normals(NormalWeighting::Uniform);
        let expected = DVec3::new(1.0, 0.0, 1.0).normalize();
        assert!((normals[0].unwrap() - expected).length() < 1e-12);
    }

    #[test]
    fn crease_angle_splits_the_shared_edge_only_when_the_fold_exceeds_it() {
        let options = |crease| VertexNormalOptions {
            weighting: NormalWeighting::Uniform,
            crease_angle_degrees: Some(crease),
        };
        let mesh = folded_pair(60.0);
        assert_eq!(mesh.with_vertex_normals(options(30.0)).unwrap().vertex_count(), 8);
        assert_eq!(mesh.with_vertex_normals(options(61.0)).unwrap().vertex_count(), 6);
        assert!(mesh.with_vertex_normals(options(-1.0)).is_err());
        assert!(mesh.with_vertex_normals(options(f64::NAN)).is_err());
    }

    #[test]
    fn split_vertices_carry_their_own_face_normal() {
        let options = VertexNormalOptions {
            weighting: NormalWeighting::Area,
            crease_angle_degrees: Some(10.0),
        };
        let split = folded_pair(90.0).with_vertex_normals(options).unwrap();
        let normals = split.normals().unwrap();
        for p in 0..split.polygon_count() {
            let face = split.face_normal(p).unwrap();
            for &v in split.polygon(p) {
                assert!((normals[v] - face).length() < 1e-12);
            }
        }
    }

    #[test]
    fn angle_weighting_of_a_fan_counts_each_corner_angle() {
        // vertex 0 has a 90° corner in the z = 0 square and a 45° one in a triangle in x = 0
        let positions = vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::Y,
            DVec3::new(0.0, 1.0, 1.0),
        ];
        let mesh = Mesh::new(positions, &[vec![0, 1, 2, 3], vec![0, 4, 3]], None).unwrap();
        let n = mesh.vertex_normals(NormalWeighting::Angle)[0].unwrap();
        let sum = DVec3::Z * std::f64::consts::FRAC_PI_2 - DVec3::X * std::f64::consts::FRAC_PI_4;
        assert!((n - sum.normalize()).length() < 1e-12, "{n}");
    }
}
