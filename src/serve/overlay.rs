//! Drawing over a frame: the wireframe of the visible polygons, vertex or face normals, and
//! an artefact's [`Marks`]. Annotation only: the colours of the shading are the renderer's.
//!
//! In: the frame's 8-bit picture, its framebuffer (which polygon covers each pixel), the
//! prepared scene (meshes, normals, camera). Out: the picture with the overlays drawn.
//! Geometry is projected with the renderer's own `Projector`; lines are blended over the
//! picture (anti-aliasing is not attempted: one pixel wide, alpha-blended).

use super::artefacts::{ERROR_SCALE, Marks};
use super::params::NormalsOverlay;
use crate::framebuffer::Framebuffer;
use crate::picture::{Canvas, Colour8};
use crate::projection::{Projector, Viewport};
use crate::raster::PolygonIdBuffer;
use crate::render::Prepared;
use crate::tradeoff::PixelError;
use glam::DVec3;

const WIRE: Colour8 = [255, 255, 255];
const VERTEX_NORMAL: Colour8 = [255, 214, 64];
const FACE_NORMAL: Colour8 = [64, 224, 255];
const LIGHT_BAND: Colour8 = [255, 150, 40];
const DARK_BAND: Colour8 = [40, 120, 255];
const MISSED: Colour8 = [255, 40, 40];
const OVERSIZE: Colour8 = [255, 170, 0];
const JUNCTION: Colour8 = [255, 60, 200];
const MISMATCH: Colour8 = [255, 0, 255];

/// Mixes `c` into pixel `(x, y)` with weight `alpha`.
fn blend(canvas: &mut Canvas, x: i64, y: i64, c: Colour8, alpha: f64) {
    if x < 0 || y < 0 || x >= canvas.width as i64 || y >= canvas.height as i64 {
        return;
    }
    let p = canvas.get(x as u32, y as u32);
    let mix = |a: u8, b: u8| (f64::from(a) * (1.0 - alpha) + f64::from(b) * alpha).round() as u8;
    canvas.set(x, y, [mix(p[0], c[0]), mix(p[1], c[1]), mix(p[2], c[2])]);
}

/// A one-pixel line from `a` to `b` (screen pixels), blended.
fn line(canvas: &mut Canvas, a: (f64, f64), b: (f64, f64), c: Colour8, alpha: f64) {
    if ![a.0, a.1, b.0, b.1]
        .iter()
        .all(|v| v.is_finite() && v.abs() < 1e6)
    {
        return;
    }
    let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().max(1.0) as usize;
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let (x, y) = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        blend(canvas, x.floor() as i64, y.floor() as i64, c, alpha);
    }
}

/// Which polygon ids cover at least one pixel.
fn visible(fb: &Framebuffer) -> Vec<bool> {
    let count = fb
        .polygons
        .as_slice()
        .iter()
        .filter(|&&id| id != PolygonIdBuffer::NONE)
        .map(|&id| id as usize + 1)
        .max()
        .unwrap_or(0);
    let mut seen = vec![false; count];
    for &id in fb.polygons.as_slice() {
        if id != PolygonIdBuffer::NONE {
            seen[id as usize] = true;
        }
    }
    seen
}

fn projector(prepared: &Prepared) -> Option<Projector> {
    let viewport = Viewport::new(prepared.width, prepared.height).ok()?;
    Some(Projector::new(&prepared.camera, viewport))
}

fn on_screen(projector: &Projector, p: DVec3) -> Option<(f64, f64)> {
    projector.project_point(p).map(|s| (s.x, s.y))
}

/// The edges of every visible polygon.
pub fn wireframe(canvas: &mut Canvas, prepared: &Prepared, fb: &Framebuffer) {
    let Some(projector) = projector(prepared) else {
        return;
    };
    let seen = visible(fb);
    let mut first = 0usize;
    for o in &prepared.objects {
        let screen: Vec<Option<(f64, f64)>> = o
            .mesh
            .positions()
            .iter()
            .map(|&p| on_screen(&projector, p))
            .collect();
        for (p, corners) in o.mesh.polygons().enumerate() {
            if !seen.get(first + p).copied().unwrap_or(false) {
                continue;
            }
            for k in 0..corners.len() {
                let (a, b) = (corners[k], corners[(k + 1) % corners.len()]);
                if let (Some(a), Some(b)) = (screen[a], screen[b]) {
                    line(canvas, a, b, WIRE, 0.55);
                }
            }
        }
        first += o.mesh.polygon_count();
    }
}

/// Vertex normals (at each corner of a visible polygon) or face normals (at its centre),
/// drawn as short lines: 6 % of the scene's size, or twice the mean edge for fine meshes.
pub fn normals(canvas: &mut Canvas, prepared: &Prepared, fb: &Framebuffer, which: NormalsOverlay) {
    let Some(projector) = projector(prepared) else {
        return;
    };
    let points: Vec<DVec3> = prepared
        .objects
        .iter()
        .flat_map(|o| o.mesh.positions().iter().copied())
        .collect();
    let Some(bounds) = crate::mesh::BoundingBox::of_points(&points) else {
        return;
    };
    let (edges, total) = prepared
        .objects
        .iter()
        .flat_map(|o| {
            o.mesh.polygons().flat_map(move |p| {
                (0..p.len())
                    .map(move |k| (o.mesh.position(p[k]) - o.mesh.position(p[(k + 1) % p.len()])).length())
            })
        })
        .fold((0usize, 0.0), |(n, sum), l| (n + 1, sum + l));
    let length = (0.06 * bounds.radius()).min(2.0 * total / edges.max(1) as f64);
    let seen = visible(fb);
    let mut first = 0usize;
    let draw = |canvas: &mut Canvas, p: DVec3, n: DVec3, c: Colour8| {
        if let (Some(a), Some(b)) = (on_screen(&projector, p), on_screen(&projector, p + n * length)) {
            line(canvas, a, b, c, 0.9);
            blend(canvas, a.0.floor() as i64, a.1.floor() as i64, c, 1.0);
        }
    };
    for o in &prepared.objects {
        let visible_polygons =
            (0..o.mesh.polygon_count()).filter(|p| seen.get(first + p).copied().unwrap_or(false));
        match which {
            NormalsOverlay::None => {}
            NormalsOverlay::Vertex => {
                let Some(vertex_normals) = o.mesh.normals() else {
                    continue;
                };
                let mut done = vec![false; o.mesh.vertex_count()];
                for p in visible_polygons {
                    for &v in o.mesh.polygon(p) {
                        if !std::mem::replace(&mut done[v], true) {
                            draw(canvas, o.mesh.position(v), vertex_normals[v], VERTEX_NORMAL);
                        }
                    }
                }
            }
            NormalsOverlay::Face => {
                for p in visible_polygons {
                    if let Some(n) = o.face_normals[p] {
                        draw(canvas, o.mesh.polygon_centre(p), n, FACE_NORMAL);
                    }
                }
            }
        }
        first += o.mesh.polygon_count();
    }
}

/// A colour map from dark blue through magenta and orange to pale yellow (inferno-like),
/// `t` in [0, 1].
pub fn heat(t: f64) -> Colour8 {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [0.0, 0.0, 4.0]),
        (0.25, [87.0, 16.0, 110.0]),
        (0.5, [188.0, 55.0, 84.0]),
        (0.75, [249.0, 142.0, 9.0]),
        (1.0, [252.0, 255.0, 164.0]),
    ];
    let t = t.clamp(0.0, 1.0);
    let i = STOPS
        .iter()
        .rposition(|(s, _)| *s <= t)
        .unwrap_or(0)
        .min(STOPS.len() - 2);
    let ((t0, a), (t1, b)) = (STOPS[i], STOPS[i + 1]);
    let f = (t - t0) / (t1 - t0);
    std::array::from_fn(|k| (a[k] + (b[k] - a[k]) * f).round() as u8)
}

/// Where an error falls on the map's log scale ([`ERROR_SCALE`]).
pub fn error_position(e: f64) -> f64 {
    let (low, high) = ERROR_SCALE;
    ((e.max(low * 1e-3)).log10() - low.log10()) / (high.log10() - low.log10())
}

/// An artefact's marks over the picture.
pub fn marks(canvas: &mut Canvas, prepared: &Prepared, fb: &Framebuffer, marks: &Marks) {
    if let Some(errors) = &marks.errors {
        for (pixel, e) in canvas.pixels.iter_mut().zip(errors) {
            *pixel = match *e {
                PixelError::Uncovered => [12, 12, 16],
                PixelError::Mismatch => MISMATCH,
                PixelError::Error(d) => heat(error_position(d)),
            };
        }
    }
    for &(x, y, light) in &marks.bands {
        blend(
            canvas,
            x as i64,
            y as i64,
            if light { LIGHT_BAND } else { DARK_BAND },
            0.85,
        );
    }
    if !marks.missed.is_empty() || !marks.oversize.is_empty() {
        let width = fb.width() as usize;
        for (i, &id) in fb.polygons.as_slice().iter().enumerate() {
            let colour = if marks.missed.contains(&id) {
                MISSED
            } else if marks.oversize.contains(&id) {
                OVERSIZE
            } else {
                continue;
            };
            // Tint the polygon, and outline it where its neighbour is another polygon.
            let (x, y) = ((i % width) as i64, (i / width) as i64);
            let edge = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| {
                let (nx, ny) = (x + dx, y + dy);
                nx < 0
                    || ny < 0
                    || nx >= fb.width() as i64
                    || ny >= fb.height() as i64
                    || fb.polygons.get(nx as u32, ny as u32) != id
            });
            blend(canvas, x, y, colour, if edge { 0.95 } else { 0.3 });
        }
    }
    if let Some(projector) = projector(prepared) {
        for &(a, b, c) in &marks.junctions {
            if let (Some(a), Some(b)) = (on_screen(&projector, a), on_screen(&projector, b)) {
                line(canvas, a, b, JUNCTION, 0.9);
            }
            if let Some((cx, cy)) = on_screen(&projector, c) {
                // A ring of radius 5 around the T-vertex.
                for k in 0..64 {
                    let angle = k as f64 / 64.0 * std::f64::consts::TAU;
                    let (x, y) = (cx + 5.0 * angle.cos(), cy + 5.0 * angle.sin());
                    blend(canvas, x.floor() as i64, y.floor() as i64, JUNCTION, 1.0);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_heat_map_runs_from_dark_to_light_and_the_scale_ends_map_to_its_ends() {
        let luminance =
            |c: Colour8| 0.2126 * f64::from(c[0]) + 0.7152 * f64::from(c[1]) + 0.0722 * f64::from(c[2]);
        let samples: Vec<f64> = (0..=20).map(|i| luminance(heat(i as f64 / 20.0))).collect();
        assert!(samples.windows(2).all(|w| w[1] > w[0]), "{samples:?}");
        assert!(error_position(ERROR_SCALE.0).abs() < 1e-12);
        assert!((error_position(ERROR_SCALE.1) - 1.0).abs() < 1e-12);
    }
}
