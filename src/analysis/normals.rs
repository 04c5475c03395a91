//! Unrepresentative averaged normals (the lecture's corrugated figure) and the crease fix.
//!
//! In: a mesh with vertex normals (as the renderer uses them), a lighting, a material and a
//! viewer. Out: the vertices whose normal is more than [`UNREPRESENTATIVE_DEGREES`] from
//! *every* adjacent face normal ([`unrepresentative_normals`]), and the Gouraud shading
//! error those normals cause on a faceted surface ([`corner_shading_error`]: at each polygon
//! corner, the vertex's colour against the colour with the face's own normal there, which is
//! exact for a surface that really is made of flat faces). [`crease_fix`] recomputes the
//! normals with a crease angle ([`CREASE_FIX_DEGREES`]), "test angle and threshold to defeat
//! averaging", and measures both again.
//!
//! Invariant: the fix changes normals only (vertices split at creases, positions kept).

use super::luminance;
use crate::error::Result;
use crate::illum::{Lighting, Material, Viewer, shade};
use crate::mesh::{Mesh, NormalWeighting, VertexNormalOptions};
use glam::DVec3;
use serde::Serialize;

/// A vertex normal farther than this from every adjacent face normal is unrepresentative.
pub const UNREPRESENTATIVE_DEGREES: f64 = 30.0;
/// The crease angle of the fix: faces meeting at more than this keep separate normals.
pub const CREASE_FIX_DEGREES: f64 = 30.0;

/// A vertex whose normal represents none of its faces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Unrepresentative {
    pub vertex: usize,
    pub normal: [f64; 3],
    /// The angle to the nearest adjacent face normal.
    pub nearest_face_degrees: f64,
    pub faces: usize,
}

fn degrees(a: DVec3, b: DVec3) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Vertices (with at least one non-degenerate face) whose normal is more than
/// `threshold_degrees` from every adjacent face normal. A mesh without normals has none.
pub fn unrepresentative_normals(mesh: &Mesh, threshold_degrees: f64) -> Vec<Unrepresentative> {
    let Some(normals) = mesh.normals() else {
        return Vec::new();
    };
    let faces = mesh.face_normals();
    let mut adjacent: Vec<Vec<DVec3>> = vec![Vec::new(); mesh.vertex_count()];
    for (p, polygon) in mesh.polygons().enumerate() {
        if let Some(n) = faces[p] {
            polygon.iter().for_each(|&v| adjacent[v].push(n));
        }
    }
    adjacent
        .iter()
        .enumerate()
        .filter(|(_, f)| !f.is_empty())
        .filter_map(|(v, f)| {
            let nearest = f
                .iter()
                .map(|&n| degrees(normals[v], n))
                .fold(f64::INFINITY, f64::min);
            (nearest > threshold_degrees).then(|| Unrepresentative {
                vertex: v,
                normal: normals[v].to_array(),
                nearest_face_degrees: nearest,
                faces: f.len(),
            })
        })
        .collect()
}

/// The largest luminance difference, over every polygon corner, between the colour with the
/// vertex normal (what Gouraud interpolates) and the colour with the face normal there.
pub fn corner_shading_error(
    mesh: &Mesh,
    lighting: &Lighting<f64>,
    material: &Material<f64>,
    viewer: &Viewer<f64>,
) -> f64 {
    let Some(normals) = mesh.normals() else {
        return 0.0;
    };
    let faces = mesh.face_normals();
    let colour = |p: DVec3, n: DVec3| shade(lighting, material, p, n, viewer).map(luminance).ok();
    let mut worst: f64 = 0.0;
    for (p, polygon) in mesh.polygons().enumerate() {
        let Some(face) = faces[p] else { continue };
        for &v in polygon {
            let at = mesh.position(v);
            if let (Some(vertex), Some(exact)) = (colour(at, normals[v]), colour(at, face)) {
                worst = worst.max((vertex - exact).abs());
            }
        }
    }
    worst
}

/// Before and after the crease fix.
#[derive(Clone, Debug, Serialize)]
pub struct NormalsReport {
    pub vertices: usize,
    pub unrepresentative: Vec<Unrepresentative>,
    pub shading_error: f64,
    pub crease_degrees: f64,
    pub fixed_vertices: usize,
    pub fixed_unrepresentative: usize,
    pub fixed_shading_error: f64,
}

impl NormalsReport {
    /// The largest angle (degrees) between an unrepresentative vertex normal and its nearest
    /// face normal; 0 when every normal is representative.
    pub fn worst_degrees(&self) -> f64 {
        self.unrepresentative
            .iter()
            .map(|u| u.nearest_face_degrees)
            .fold(0.0, f64::max)
    }
}

/// The fix: `mesh` with its vertex normals recomputed (weighted by `weighting`) with the
/// crease angle [`CREASE_FIX_DEGREES`], vertices split where their faces meet at more.
pub fn creased(mesh: &Mesh, weighting: NormalWeighting) -> Result<Mesh> {
    let options = VertexNormalOptions {
        weighting,
        crease_angle_degrees: Some(CREASE_FIX_DEGREES),
    };
    mesh.without_normals().with_vertex_normals(options)
}

/// The check on `mesh` as it is, and again with normals recomputed with a crease angle.
pub fn crease_fix(
    mesh: &Mesh,
    weighting: NormalWeighting,
    lighting: &Lighting<f64>,
    material: &Material<f64>,
    viewer: &Viewer<f64>,
) -> Result<NormalsReport> {
    let fixed = creased(mesh, weighting)?;
    Ok(NormalsReport {
        vertices: mesh.vertex_count(),
        unrepresentative: unrepresentative_normals(mesh, UNREPRESENTATIVE_DEGREES),
        shading_error: corner_shading_error(mesh, lighting, material, viewer),
        crease_degrees: CREASE_FIX_DEGREES,
        fixed_vertices: fixed.vertex_count(),
        fixed_unrepresentative: unrepresentative_normals(&fixed, UNREPRESENTATIVE_DEGREES).len(),
        fixed_shading_error: corner_shading_error(&fixed, lighting, material, viewer),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Primitive;

    #[test]
    fn the_corrugated_strip_s_inner_normals_are_unrepresentative_until_creased() {
        let strip = Primitive::corrugated(4, 1.0, 0.5, 1.0).unwrap().mesh;
        let averaged = strip.with_vertex_normals(VertexNormalOptions::default()).unwrap();
        let bad = unrepresentative_normals(&averaged, UNREPRESENTATIVE_DEGREES);
        // 9 columns of 2 vertices; the 7 inner columns sit between an up and a down slope.
        assert_eq!(bad.len(), 14);
        assert!(bad.iter().all(|u| (u.nearest_face_degrees - 45.0).abs() < 1e-9));
        let light =
            crate::illum::Light::directional(DVec3::new(1.0, 1.0, 0.0), crate::math::Rgb::grey(1.0)).unwrap();
        let lighting = Lighting::new(crate::math::Rgb::grey(0.0), vec![light]).unwrap();
        let viewer = Viewer::Direction(DVec3::Y);
        let report = crease_fix(
            &averaged,
            NormalWeighting::Uniform,
            &lighting,
            &Material::plastic(),
            &viewer,
        )
        .unwrap();
        assert!(report.shading_error > 0.1, "{report:?}");
        assert_eq!(report.fixed_unrepresentative, 0);
        assert!(report.fixed_shading_error < 1e-12);
    }
}
