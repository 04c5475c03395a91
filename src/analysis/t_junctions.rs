//! The shading seam across a T-vertex's edge (the lecture's "shading discontinuity").
//!
//! In: a Gouraud framebuffer, the projector it was drawn with, and an edge A–B (world space).
//! Out: a [`Seam`]: along the edge on screen, on each row (or column, for an edge closer to
//! horizontal) it crosses, each side's colour is extrapolated linearly from
//! [`SEAM_SIDE`] pixels of one polygon to the edge's exact crossing point (of the snapped
//! vertex positions the rasterizer used), and the largest channel difference is the jump
//! there; the seam is the largest jump along the edge. Lines near the edge's vertices (its
//! ends and the T-vertices on it) are skipped ([`VERTEX_MARGIN`]).
//!
//! Why this is exact for Gouraud: along one row a polygon's colours are linear in x
//! (screen-linear interpolation), so extrapolation to the edge gives each polygon's own value
//! on the edge: the interpolation of A and B on one side, of A, C and C, B on the other.
//! They agree (seam 0 to rounding) exactly when both sides interpolate the same vertices.

use crate::error::Error;
use crate::framebuffer::Framebuffer;
use crate::mesh::{Mesh, T_JUNCTION_TOLERANCE, TJunction};
use crate::projection::Projector;
use crate::raster::{PolygonIdBuffer, snap};
use crate::render::Prepared;
use glam::DVec3;
use serde::Serialize;

/// Pixels of one polygon needed on each side of the edge on a sampled row.
pub const SEAM_SIDE: usize = 2;
/// A seam of at most this is none (f64 rounding of the interpolations).
pub const SEAM_TOLERANCE: f64 = 1e-9;

/// The largest jump of the colour across an edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Seam {
    /// Rows (or columns) where both sides could be measured.
    pub samples: usize,
    /// The largest channel difference between the two sides' values at the edge.
    pub max_jump: f64,
    /// The pixel (first past the edge) where it is largest.
    pub at: Option<(u32, u32)>,
}

/// Lines within this many pixels (along the edge's walking axis) of a vertex on the edge
/// are not sampled: there another edge from that vertex may pass between the crossing and
/// the side's pixels, whose polygon then does not border the edge at the crossing.
pub const VERTEX_MARGIN: f64 = SEAM_SIDE as f64 + 0.5;

/// The seam along edge `a–b` in a Gouraud render; `on_edge` are the vertices inside the edge
/// (the T-vertices C), skipped by [`VERTEX_MARGIN`] like the ends.
pub fn seam(fb: &Framebuffer, projector: &Projector, a: DVec3, b: DVec3, on_edge: &[DVec3]) -> Seam {
    let (Some(sa), Some(sb)) = (projector.project_point(a), projector.project_point(b)) else {
        return Seam::default();
    };
    let vertices: Vec<(f64, f64)> = on_edge
        .iter()
        .filter_map(|&p| projector.project_point(p))
        .map(|s| (snap(s.x), snap(s.y)))
        .chain([(snap(sa.x), snap(sa.y)), (snap(sb.x), snap(sb.y))])
        .collect();
    let (pa, pb) = ((snap(sa.x), snap(sa.y)), (snap(sb.x), snap(sb.y)));
    // Walk along the axis the edge spans most; `transpose` swaps x and y.
    let transpose = (pb.0 - pa.0).abs() > (pb.1 - pa.1).abs();
    let (pa, pb) = if transpose {
        ((pa.1, pa.0), (pb.1, pb.0))
    } else {
        (pa, pb)
    };
    let (lines, across) = if transpose {
        (fb.width(), fb.height())
    } else {
        (fb.height(), fb.width())
    };
    let along: Vec<f64> = vertices
        .iter()
        .map(|v| if transpose { v.0 } else { v.1 })
        .collect();
    let (lo, hi) = (pa.1.min(pb.1), pa.1.max(pb.1));
    let mut seam = Seam::default();
    for line in 0..lines {
        let centre = line as f64 + 0.5;
        if centre <= lo || centre >= hi || along.iter().any(|v| (v - centre).abs() < VERTEX_MARGIN) {
            continue;
        }
        // The edge's crossing of this line, in pixel units across it.
        let crossing = pa.0 + (centre - pa.1) * (pb.0 - pa.0) / (pb.1 - pa.1);
        let sample = |k: i64| -> Option<(u32, [f64; 3])> {
            if k < 0 || k >= across as i64 {
                return None;
            }
            let (x, y) = if transpose {
                (line, k as u32)
            } else {
                (k as u32, line)
            };
            let id = fb.polygons.get(x, y);
            (id != PolygonIdBuffer::NONE).then(|| (id, fb.get(x, y).channels()))
        };
        if let Some(jump) = jump_at(&sample, crossing) {
            seam.samples += 1;
            if jump > seam.max_jump || seam.at.is_none() {
                seam.max_jump = seam.max_jump.max(jump);
                let k = (crossing - 0.5).floor() as i64 + 1;
                seam.at = Some(if transpose {
                    (line, k as u32)
                } else {
                    (k as u32, line)
                });
            }
        }
    }
    seam
}

/// A pixel centre's position across the line and its colour.
type Sample = (f64, [f64; 3]);

/// The largest channel difference at `crossing` between the lines fitted on either side.
fn jump_at(sample: &dyn Fn(i64) -> Option<(u32, [f64; 3])>, crossing: f64) -> Option<f64> {
    // The last pixel whose centre is before the crossing.
    let last = (crossing - 0.5).floor() as i64;
    let side = |first: i64, step: i64| -> Option<(u32, Vec<Sample>)> {
        let mut id = None;
        let mut points = Vec::new();
        for n in 0..SEAM_SIDE as i64 {
            let k = first + step * n;
            let (i, c) = sample(k)?;
            if id.is_some_and(|j| j != i) {
                return None;
            }
            id = Some(i);
            points.push((k as f64 + 0.5, c));
        }
        Some((id?, points))
    };
    let (left_id, left) = side(last, -1)?;
    let (right_id, right) = side(last + 1, 1)?;
    if left_id == right_id {
        return None;
    }
    let at = |points: &[Sample], ch: usize| {
        let ((x0, c0), (x1, c1)) = (points[0], points[1]);
        c0[ch] + (crossing - x0) * (c1[ch] - c0[ch]) / (x1 - x0)
    };
    Some(
        (0..3)
            .map(|ch| (at(&right, ch) - at(&left, ch)).abs())
            .fold(0.0, f64::max),
    )
}

/// The prepared scene with every object's T-junctions fixed by `fix` (subdivision or the
/// ghost vertex) and its face normals recomputed.
pub fn with_fixed_meshes(
    prepared: &Prepared,
    fix: impl Fn(&Mesh, &[TJunction]) -> Result<Mesh, Error>,
) -> Result<Prepared, Error> {
    let mut p = prepared.clone();
    for o in &mut p.objects {
        let junctions = o.mesh.t_junctions(T_JUNCTION_TOLERANCE);
        if !junctions.is_empty() {
            o.mesh = fix(&o.mesh, &junctions)?;
            o.face_normals = o.mesh.face_normals();
        }
    }
    Ok(p)
}
