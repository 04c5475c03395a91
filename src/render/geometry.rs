//! The geometry pass: every polygon of every object projected, near/far clipped, mapped to
//! the screen and culled, once per draw, in parallel over chunks of polygons; flat and
//! Gouraud lighting (per polygon, per vertex) happens here too.
//!
//! In: a [`Prepared`] scene, the render options, a lighting [`Kernel`].
//! Out: [`Geometry`] chunks in polygon order: screen vertices with their attributes side by
//! side (none for flat, the colour for Gouraud, normal and position for Phong) and what each
//! polygon is painted with; the bands then rasterize them (`band.rs`).
//! Invariant: the polygons, their order and their numbers are those of the sequential loop:
//! chunks are concatenated in order, and a polygon inside the near and far planes skips the
//! clipper, which would have returned it unchanged.

use super::draw::RenderOptions;
use super::kernel::{Kernel, LANES, Lanes};
use super::prepare::{Prepared, PreparedObject};
use crate::math::{Real, Rgb, Vector3};
use crate::projection::{ClipPlane, ClipPolygon, Projector, ScreenVertex, Viewport, signed_area};
use crate::raster::{Shape, Vertex, polygon_shape};
use crate::shading::{Clamp, FlatNormal, FlatRule, ShadingModel};
use glam::{DVec3, DVec4};
use rayon::prelude::*;

/// Polygons per parallel geometry task.
const CHUNK: usize = 2048;

/// What one polygon is painted with.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Paint {
    /// Flat: one colour.
    Colour(Rgb<f64>),
    /// Gouraud: the colour attributes, interpolated.
    Interpolated,
    /// Phong: normal and position recorded for this object, lit afterwards.
    Surface(u32),
}

/// A polygon ready to rasterize.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScreenPolygonRef {
    pub id: u32,
    /// Its vertices: `vertices[first..first + len]`.
    pub first: u32,
    pub len: u32,
    pub paint: Paint,
    /// The smallest and largest vertex y (pixels): the rows it can cover.
    pub y_min: f64,
    pub y_max: f64,
    /// Not convex on screen: drawn as a fan of triangles.
    pub fan: bool,
}

/// One chunk's polygons.
#[derive(Clone, Debug, Default)]
pub(crate) struct Geometry {
    pub polygons: Vec<ScreenPolygonRef>,
    pub vertices: Vec<ScreenVertex>,
    /// `attribute_count` per vertex, side by side.
    pub attributes: Vec<f64>,
    pub attribute_count: usize,
    /// Polygons handed to the rasterizer (after clipping and culling).
    pub drawn: u64,
    /// Polygons split into triangles.
    pub split: u64,
}

impl Geometry {
    /// The rasterizer's vertices of `polygon` into `out`.
    pub fn vertices_of<'g>(&'g self, polygon: &ScreenPolygonRef, out: &mut Vec<Vertex<'g>>) {
        out.clear();
        let k = self.attribute_count;
        for v in polygon.first as usize..(polygon.first + polygon.len) as usize {
            let s = self.vertices[v];
            let a = &self.attributes[v * k..(v + 1) * k];
            out.push(Vertex::new(s.x, s.y, s.depth, a).with_inv_w(s.inverse_w));
        }
    }
}

/// Lighting counts of the geometry pass.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Lit {
    pub evaluations: u64,
    pub degenerate: u64,
}

/// The colour at a point (f64), or the ambient where the lighting has no direction.
fn colour<T: Real, K: Kernel<T>>(kernel: &K, object: usize, p: DVec3, n: DVec3) -> (Rgb<f64>, bool) {
    match kernel.shade(object, T::Vec3::from_f64(p), T::Vec3::from_f64(n)) {
        Some(c) => (c.to_f64(), false),
        None => (kernel.ambient(object).to_f64(), true),
    }
}

/// The colours at `count` points (`point(i)`: position and normal, `None` where no colour
/// is needed), with whether each was degenerate (ambient). In parallel, [`LANES`] points at
/// a time through [`Kernel::shade_lanes`]; a lane it cannot light goes through [`colour`]:
/// the same colours as calling [`colour`] on each point.
fn colours<T: Real, K: Kernel<T>>(
    kernel: &K,
    object: usize,
    count: usize,
    point: impl Fn(usize) -> Option<(DVec3, DVec3)> + Sync,
) -> Vec<(Rgb<f64>, bool)> {
    let mut out = vec![(Rgb::zero(), false); count];
    out.par_chunks_mut(LANES * 64).enumerate().for_each(|(c, out)| {
        let first = c * LANES * 64;
        for (b, block) in out.chunks_mut(LANES).enumerate() {
            let start = first + b * LANES;
            let points: [Option<(DVec3, DVec3)>; LANES] =
                std::array::from_fn(|k| if k < block.len() { point(start + k) } else { None });
            let Some(&Some(any)) = points.iter().find(|p| p.is_some()) else {
                continue;
            };
            // Lanes without a point repeat one that has (their colours are dropped).
            let point = |k: usize| points[k].unwrap_or(any);
            let p = Lanes::from_fn(|k| T::Vec3::from_f64(point(k).0).to_array());
            let n = Lanes::from_fn(|k| T::Vec3::from_f64(point(k).1).to_array());
            let (lit_colours, lit) = kernel.shade_lanes(object, &p, &n);
            for (k, slot) in block.iter_mut().enumerate() {
                if let Some((position, normal)) = points[k] {
                    *slot = match lit[k] {
                        true => (lit_colours[k].to_f64(), false),
                        false => colour::<T, K>(kernel, object, position, normal),
                    };
                }
            }
        }
    });
    out
}

/// A flat or Gouraud colour as the options clamp it: unchanged (clamped at export) or each
/// channel clamped to [0, 1] before it is interpolated, as GL clamps vertex colours.
fn clamped(options: &RenderOptions, c: Rgb<f64>) -> Rgb<f64> {
    match options.clamp {
        Clamp::Export => c,
        Clamp::Vertex => Rgb::new(c.r.clamp(0.0, 1.0), c.g.clamp(0.0, 1.0), c.b.clamp(0.0, 1.0)),
    }
}

/// Which sides of the view volume a clip-space point is outside of, one bit per side
/// (right, left, top, bottom, near, far): an outcode.
fn outcode(p: DVec4) -> u8 {
    [
        p.x > p.w,
        p.x < -p.w,
        p.y > p.w,
        p.y < -p.w,
        p.z < -p.w,
        p.z > p.w,
    ]
    .iter()
    .enumerate()
    .fold(0, |code, (bit, &outside)| code | (u8::from(outside) << bit))
}

/// Whether a polygon is wholly outside one side of the view volume: its corners' outcodes
/// share a bit.
fn outside_view(outcodes: &[u8], corners: &[usize]) -> bool {
    corners.iter().fold(u8::MAX, |code, &v| code & outcodes[v]) != 0
}

/// The geometry of one object, in chunks, with its lighting counts.
pub(crate) fn object<T: Real, K: Kernel<T>>(
    prepared: &Prepared,
    options: &RenderOptions,
    kernel: &K,
    index: usize,
    first_id: u32,
) -> crate::Result<(Vec<Geometry>, Lit)> {
    let object = &prepared.objects[index];
    let mesh = &object.mesh;
    let normals = mesh
        .normals()
        .ok_or_else(|| crate::Error::input("mesh", "a prepared mesh has vertex normals"))?;
    let viewport = Viewport::new(prepared.width, prepared.height)?;
    let projector = Projector::new(&prepared.camera, viewport);
    // Clip positions once per vertex (the sequential loop computed them per corner: same values).
    let clip: Vec<DVec4> = mesh
        .positions()
        .par_iter()
        .map(|&p| projector.clip_position(p))
        .collect();
    // Per vertex: inside every clip plane, and then its screen vertex (`None` when `w ≤ 0`);
    // computed once, not at each of the polygons sharing the vertex.
    let screen: Vec<Option<Option<ScreenVertex>>> = clip
        .par_iter()
        .map(|&p| {
            let inside = ClipPlane::ALL.iter().all(|plane| plane.distance(p) >= 0.0);
            inside.then(|| viewport.to_screen_vertex(p))
        })
        .collect();
    let outcodes: Vec<u8> = clip.par_iter().map(|&p| outcode(p)).collect();
    let visible: Vec<bool> = (0..mesh.polygon_count())
        .into_par_iter()
        .map(|p| object.face_normals[p].is_some() && !outside_view(&outcodes, mesh.polygon(p)))
        .collect();
    let mut lit = Lit::default();
    // Gouraud: each vertex of a visible polygon lit once.
    let vertex_colours: Vec<Rgb<f64>> = if options.model == ShadingModel::Gouraud {
        let mut needed = vec![false; mesh.vertex_count()];
        for p in (0..mesh.polygon_count()).filter(|&p| visible[p]) {
            mesh.polygon(p).iter().for_each(|&v| needed[v] = true);
        }
        let lit_vertices = colours::<T, K>(kernel, index, mesh.vertex_count(), |v| {
            needed[v].then(|| (mesh.position(v), normals[v]))
        });
        lit.evaluations = needed.iter().filter(|&&n| n).count() as u64;
        lit.degenerate = lit_vertices.iter().filter(|c| c.1).count() as u64;
        lit_vertices.into_iter().map(|c| clamped(options, c.0)).collect()
    } else {
        Vec::new()
    };
    // Flat: each visible polygon lit once, at its centre with its face normal or at its
    // provoking (last) vertex.
    let polygon_colours: Vec<(Rgb<f64>, bool)> = if options.model == ShadingModel::Flat {
        let colours = colours::<T, K>(kernel, index, mesh.polygon_count(), |p| {
            visible[p].then(|| {
                let last = *mesh.polygon(p).last().unwrap_or(&0);
                let position = match options.flat_rule {
                    FlatRule::Centre => mesh.polygon_centre(p),
                    FlatRule::ProvokingVertex => mesh.position(last),
                };
                let normal = match options.flat_normal {
                    FlatNormal::Face => object.face_normals[p].unwrap_or(DVec3::Z),
                    FlatNormal::Provoking => normals[last],
                };
                (position, normal)
            })
        });
        lit.evaluations += visible.iter().filter(|&&v| v).count() as u64;
        lit.degenerate += colours.iter().filter(|c| c.1).count() as u64;
        colours
            .into_iter()
            .map(|(c, d)| (clamped(options, c), d))
            .collect()
    } else {
        Vec::new()
    };
    let chunks: Vec<usize> = (0..mesh.polygon_count()).step_by(CHUNK).collect();
    let context = Context {
        options,
        object,
        index,
        first_id,
        viewport,
        clip: &clip,
        screen: &screen,
        visible: &visible,
        vertex_colours: &vertex_colours,
        polygon_colours: &polygon_colours,
    };
    let geometry: Vec<Geometry> = chunks
        .par_iter()
        .map(|&start| context.chunk(start..(start + CHUNK).min(mesh.polygon_count())))
        .collect();
    Ok((geometry, lit))
}

struct Context<'a> {
    options: &'a RenderOptions,
    object: &'a PreparedObject,
    index: usize,
    first_id: u32,
    viewport: Viewport,
    clip: &'a [DVec4],
    /// Per vertex: `Some` when inside every clip plane, with its screen vertex if `w > 0`.
    screen: &'a [Option<Option<ScreenVertex>>],
    visible: &'a [bool],
    vertex_colours: &'a [Rgb<f64>],
    polygon_colours: &'a [(Rgb<f64>, bool)],
}

impl Context<'_> {
    fn chunk(&self, polygons: std::ops::Range<usize>) -> Geometry {
        let mesh = &self.object.mesh;
        let normals = mesh.normals().expect("checked by the caller");
        let attribute_count = match self.options.model {
            ShadingModel::Flat => 0,
            ShadingModel::Gouraud => 3,
            ShadingModel::Phong => 6,
        };
        let mut g = Geometry {
            attribute_count,
            ..Geometry::default()
        };
        let mut attributes: Vec<f64> = Vec::new();
        let mut shape: Vec<Vertex<'static>> = Vec::new();
        for p in polygons.filter(|&p| self.visible[p]) {
            let corners = mesh.polygon(p);
            attributes.clear();
            let paint = match self.options.model {
                ShadingModel::Flat => Paint::Colour(self.polygon_colours[p].0),
                ShadingModel::Gouraud => {
                    corners
                        .iter()
                        .for_each(|&v| attributes.extend(self.vertex_colours[v].channels()));
                    Paint::Interpolated
                }
                ShadingModel::Phong => {
                    for &v in corners {
                        attributes.extend(normals[v].to_array());
                        attributes.extend(mesh.position(v).to_array());
                    }
                    Paint::Surface(self.index as u32)
                }
            };
            let first = g.vertices.len();
            if !self.to_screen(corners, &attributes, &mut g) {
                continue;
            }
            let offset = self.options.pixel_centre.vertex_offset();
            if offset != 0.0 {
                g.vertices[first..].iter_mut().for_each(|s| {
                    s.x += offset;
                    s.y += offset;
                });
            }
            let vertices = &g.vertices[first..];
            if vertices.is_empty() || (self.options.cull_back_faces && signed_area(vertices) < 0.0) {
                g.vertices.truncate(first);
                g.attributes.truncate(first * attribute_count);
                continue;
            }
            // A polygon the rasterizer would refuse (not convex on screen) is drawn as a fan.
            let fan = vertices.len() > 3 && {
                shape.clear();
                shape.extend(
                    vertices
                        .iter()
                        .map(|s| Vertex::new(s.x, s.y, s.depth, &[]).with_inv_w(s.inverse_w)),
                );
                !matches!(polygon_shape(&shape), Ok(Shape::Convex(_) | Shape::Degenerate))
            };
            let ys = vertices.iter().map(|s| s.y);
            g.polygons.push(ScreenPolygonRef {
                id: self.first_id + p as u32,
                first: first as u32,
                len: vertices.len() as u32,
                paint,
                y_min: ys.clone().fold(f64::INFINITY, f64::min),
                y_max: ys.fold(f64::NEG_INFINITY, f64::max),
                fan,
            });
            g.drawn += 1;
            g.split += u64::from(fan);
        }
        g
    }

    /// Appends the polygon's screen vertices and attributes to `g`; `false` (nothing
    /// appended) when a vertex has `w ≤ 0` after clipping.
    fn to_screen(&self, corners: &[usize], attributes: &[f64], g: &mut Geometry) -> bool {
        let k = g.attribute_count;
        let (first, first_attribute) = (g.vertices.len(), g.attributes.len());
        let ok = if corners.iter().all(|&v| self.screen[v].is_some()) {
            // Sutherland–Hodgman returns a polygon wholly inside every plane unchanged.
            let mut ok = true;
            for &v in corners {
                match self.screen[v].flatten() {
                    Some(s) => g.vertices.push(s),
                    None => ok = false,
                }
            }
            g.attributes.extend_from_slice(attributes);
            ok
        } else {
            let mut polygon = ClipPolygon::new(k);
            for (i, &v) in corners.iter().enumerate() {
                polygon.push(self.clip[v], &attributes[i * k..(i + 1) * k]);
            }
            // Near, far, then the guard band (the last four cut only far-off parts).
            let clipped = ClipPlane::ALL.iter().fold(polygon, |p, &plane| p.clipped(plane));
            match self.viewport.to_screen(&clipped) {
                Some(screen) => {
                    g.vertices.extend_from_slice(screen.vertices());
                    (0..screen.len()).for_each(|i| g.attributes.extend_from_slice(screen.attributes(i)));
                    true
                }
                None => false,
            }
        };
        if !ok {
            g.vertices.truncate(first);
            g.attributes.truncate(first_attribute);
        }
        ok
    }
}
