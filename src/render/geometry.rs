//! The geometry pass: every polygon of an object projected, near/far clipped, mapped to the
//! screen and culled, in parallel over chunks of polygons, carrying the shading model's
//! attributes and paint.
//!
//! In: a [`Prepared`] scene's object ([`project`]: which polygons can be seen at all), then
//! (after the model has lit what it lights before rasterizing) the model and its lighting of
//! the object ([`polygons`]). Out: [`Geometry`] chunks in polygon order: screen vertices with
//! their attributes side by side ([`Model::ATTRIBUTES`] per vertex) and what each polygon is
//! painted with; the bands then rasterize them (`band.rs`).
//! Invariant: the polygons, their order and their numbers are those of the sequential loop:
//! chunks are concatenated in order, and a polygon inside the near and far planes skips the
//! clipper, which would have returned it unchanged.

use super::bins::{Banding, Bins};
use super::prepare::Prepared;
use crate::math::simd::{Simd, Vectorized};
use crate::projection::{ClipPlane, ClipPolygon, Projector, ScreenVertex, Viewport, signed_area};
use crate::raster::{PixelCentre, Shape, Vertex, polygon_shape};
use crate::shading::{Model, Object};
use glam::DVec4;
use rayon::prelude::*;

/// The most polygons per parallel geometry task.
const CHUNK: usize = 2048;
/// The fewest, unless the object has fewer: below, a task costs more to hand out than it saves.
const SMALLEST_CHUNK: usize = 128;

/// Polygons per geometry task for an object of `count` polygons: at most [`CHUNK`], and
/// small enough that every thread gets about four tasks (a 2048-polygon sphere was one
/// task, drawn on one core while the other waited). The chunks are joined in order, so the
/// drawing does not depend on their size.
fn chunk_size(count: usize) -> usize {
    let per_thread = count.div_ceil(4 * rayon::current_num_threads());
    per_thread.clamp(SMALLEST_CHUNK, CHUNK)
}

/// A polygon ready to rasterize, painted with `P` (the model's [`Model::Paint`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScreenPolygonRef<P> {
    pub id: u32,
    /// Its vertices: `vertices[first..first + len]`.
    pub first: u32,
    pub len: u32,
    pub paint: P,
    /// Not convex on screen: drawn as a fan of triangles.
    pub fan: bool,
}

/// One chunk's polygons.
#[derive(Clone, Debug)]
pub(crate) struct Geometry<P> {
    pub polygons: Vec<ScreenPolygonRef<P>>,
    pub vertices: Vec<ScreenVertex>,
    /// `attribute_count` per vertex, side by side.
    pub attributes: Vec<f64>,
    pub attribute_count: usize,
    /// Polygons handed to the rasterizer (after clipping and culling).
    pub drawn: u64,
    /// Polygons split into triangles.
    pub split: u64,
    /// The polygons each band draws.
    pub bins: Bins,
}

impl<P> Geometry<P> {
    fn new(attribute_count: usize) -> Self {
        Geometry {
            polygons: Vec::new(),
            vertices: Vec::new(),
            attributes: Vec::new(),
            attribute_count,
            drawn: 0,
            split: 0,
            bins: Bins::default(),
        }
    }

    /// Fetches `polygon`'s first vertices and attributes into cache ([`prefetch`]).
    #[inline(always)]
    pub fn prefetch_vertices(&self, polygon: &ScreenPolygonRef<P>) {
        let first = polygon.first as usize;
        if let Some(v) = self.vertices.get(first) {
            prefetch(v);
            // the third vertex of a triangle often starts a new line
            prefetch(&self.vertices[(first + 2).min(self.vertices.len() - 1)]);
        }
        if let Some(a) = self.attributes.get(first * self.attribute_count) {
            prefetch(a);
        }
    }

    /// The rasterizer's vertices of `polygon` into `out`.
    pub fn vertices_of<'g>(&'g self, polygon: &ScreenPolygonRef<P>, out: &mut Vec<Vertex<'g>>) {
        out.clear();
        let first = polygon.first as usize;
        out.extend((first..first + polygon.len as usize).map(|v| self.vertex(v)));
    }

    /// The rasterizer's vertices of a polygon of `N` corners (`polygon.len == N`: a triangle,
    /// a quad), without a buffer.
    #[inline(always)]
    pub fn corners_of<const N: usize>(&self, polygon: &ScreenPolygonRef<P>) -> [Vertex<'_>; N] {
        let first = polygon.first as usize;
        std::array::from_fn(|k| self.vertex(first + k))
    }

    /// Screen vertex `v` with its attributes, as the rasterizer takes it.
    #[inline(always)]
    fn vertex(&self, v: usize) -> Vertex<'_> {
        let (s, k) = (self.vertices[v], self.attribute_count);
        Vertex::new(s.x, s.y, s.depth, &self.attributes[v * k..(v + 1) * k]).with_inv_w(s.inverse_w)
    }
}

/// Asks the processor to bring `value`'s cache line in (a hint: nothing happens elsewhere).
#[inline(always)]
pub(crate) fn prefetch<V>(value: &V) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch never faults and changes no memory; the address is a live reference.
    unsafe {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>((value as *const V).cast());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = value;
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

/// One object seen from the camera: per vertex its clip position and (inside every clip
/// plane) its screen vertex, per polygon whether it can be seen at all.
pub(crate) struct Projected {
    viewport: Viewport,
    clip: Vec<DVec4>,
    /// Per vertex: `Some` when inside every clip plane, with its screen vertex if `w > 0`.
    screen: Vec<Option<Option<ScreenVertex>>>,
    /// Per polygon: not degenerate, and not wholly outside one side of the view volume.
    pub visible: Vec<bool>,
}

/// The object's vertices projected once (not at each of the polygons sharing a vertex), and
/// which of its polygons can be seen.
///
/// With `rules.cull_back_faces`, a polygon wholly inside the clip planes that faces away is
/// not visible either, so no model lights it (flat's polygon, Gouraud's vertices used by
/// back faces only): the same decision, on the same screen vertices, as [`polygons`] makes
/// after lighting for the polygons the clipper changes.
pub(crate) fn project(
    prepared: &Prepared,
    object: &Object<'_>,
    rules: ScreenRules,
) -> crate::Result<Projected> {
    let mesh = object.mesh;
    let viewport = Viewport::new(prepared.width, prepared.height)?;
    let projector = Projector::new(&prepared.camera, viewport);
    // Clip positions once per vertex (the sequential loop computed them per corner: same values).
    let clip: Vec<DVec4> = mesh
        .positions()
        .par_iter()
        .map(|&p| projector.clip_position(p))
        .collect();
    // Per vertex: inside every clip plane, and then its screen vertex (`None` when `w ≤ 0`).
    let screen: Vec<Option<Option<ScreenVertex>>> = clip
        .par_iter()
        .map(|&p| {
            let inside = ClipPlane::ALL.iter().all(|plane| plane.distance(p) >= 0.0);
            inside.then(|| viewport.to_screen_vertex(p))
        })
        .collect();
    let outcodes: Vec<u8> = clip.par_iter().map(|&p| outcode(p)).collect();
    let offset = rules.pixel_centre.vertex_offset();
    let faces_away = |corners: &[usize]| {
        let on_screen: Option<Vec<ScreenVertex>> = corners
            .iter()
            .map(|&v| {
                screen[v].flatten().map(|mut s| {
                    if offset != 0.0 {
                        (s.x, s.y) = (s.x + offset, s.y + offset);
                    }
                    s
                })
            })
            .collect();
        on_screen.is_some_and(|s| signed_area(&s) < 0.0)
    };
    let visible: Vec<bool> = (0..mesh.polygon_count())
        .into_par_iter()
        .map(|p| {
            let corners = mesh.polygon(p);
            object.face_normals[p].is_some()
                && !outside_view(&outcodes, corners)
                && !(rules.cull_back_faces && faces_away(corners))
        })
        .collect();
    Ok(Projected {
        viewport,
        clip,
        screen,
        visible,
    })
}

/// How polygons go to the screen: back faces skipped or not, and the half-pixel offset of the
/// [`PixelCentre`] convention added to every screen vertex.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScreenRules {
    pub cull_back_faces: bool,
    pub pixel_centre: PixelCentre,
}

/// The object's visible polygons on the screen, in chunks, with the model's attributes and
/// paint (from `lit`, the model's lighting of the object), each chunk's binned to the bands
/// of `banding`; polygon ids start at `first_id`.
pub(crate) fn polygons<M: Model>(
    model: &M,
    object: &Object<'_>,
    lit: &M::Lit,
    projected: &Projected,
    first_id: u32,
    (rules, banding): (ScreenRules, Banding),
) -> Vec<Geometry<M::Paint>> {
    let count = object.mesh.polygon_count();
    let size = chunk_size(count);
    let chunks: Vec<usize> = (0..count).step_by(size).collect();
    let context = Context {
        model,
        object,
        lit,
        projected,
        first_id,
        rules,
        banding,
    };
    chunks
        .par_iter()
        .map(|&start| {
            Simd::chosen().run(Chunk {
                context: &context,
                polygons: start..(start + size).min(count),
            })
        })
        .collect()
}

/// One chunk's polygons to the screen ([`Context::chunk`]), compiled for the instruction set
/// chosen ([`Simd::run`]), as the bands' rasterizing loop is.
struct Chunk<'c, 'a, M: Model> {
    context: &'c Context<'a, M>,
    polygons: std::ops::Range<usize>,
}

impl<M: Model> Vectorized for Chunk<'_, '_, M> {
    type Output = Geometry<M::Paint>;

    #[inline(always)]
    fn run(self) -> Geometry<M::Paint> {
        self.context.chunk(self.polygons)
    }
}

struct Context<'a, M: Model> {
    model: &'a M,
    object: &'a Object<'a>,
    lit: &'a M::Lit,
    projected: &'a Projected,
    first_id: u32,
    rules: ScreenRules,
    banding: Banding,
}

impl<M: Model> Context<'_, M> {
    #[inline(always)]
    fn chunk(&self, polygons: std::ops::Range<usize>) -> Geometry<M::Paint> {
        let mesh = self.object.mesh;
        let mut g = Geometry::new(M::ATTRIBUTES);
        // Room for every polygon of the chunk at once (clipping rarely adds a vertex): grown
        // by doubling, the buffers were copied into fresh pages each frame, a few hundred
        // page faults a frame for the teapot's Phong.
        let corners: usize = polygons.clone().map(|p| mesh.polygon(p).len()).sum();
        g.polygons.reserve(polygons.len());
        g.vertices.reserve(corners);
        g.attributes.reserve(corners * M::ATTRIBUTES);
        let mut attributes: Vec<f64> = Vec::new();
        let mut shape: Vec<Vertex<'static>> = Vec::new();
        // each polygon's first and last band
        let mut ranges: Vec<(u32, u32)> = Vec::with_capacity(polygons.len());
        for p in polygons.filter(|&p| self.projected.visible[p]) {
            let corners = mesh.polygon(p);
            attributes.clear();
            let paint = self.model.polygon(self.object, self.lit, p, &mut attributes);
            let first = g.vertices.len();
            if !self.to_screen(corners, &attributes, &mut g) {
                continue;
            }
            let offset = self.rules.pixel_centre.vertex_offset();
            if offset != 0.0 {
                g.vertices[first..].iter_mut().for_each(|s| {
                    s.x += offset;
                    s.y += offset;
                });
            }
            let vertices = &g.vertices[first..];
            if vertices.is_empty() || (self.rules.cull_back_faces && signed_area(vertices) < 0.0) {
                g.vertices.truncate(first);
                g.attributes.truncate(first * M::ATTRIBUTES);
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
            ranges.push(self.banding.range(
                ys.clone().fold(f64::INFINITY, f64::min),
                ys.fold(f64::NEG_INFINITY, f64::max),
            ));
            g.polygons.push(ScreenPolygonRef {
                id: self.first_id + p as u32,
                first: first as u32,
                len: vertices.len() as u32,
                paint,
                fan,
            });
            g.drawn += 1;
            g.split += u64::from(fan);
        }
        g.bins = Bins::new(self.banding, &ranges);
        g
    }

    /// Appends the polygon's screen vertices and attributes to `g`; `false` (nothing
    /// appended) when a vertex has `w ≤ 0` after clipping.
    #[inline(always)]
    fn to_screen(&self, corners: &[usize], attributes: &[f64], g: &mut Geometry<M::Paint>) -> bool {
        let k = g.attribute_count;
        let (first, first_attribute) = (g.vertices.len(), g.attributes.len());
        let ok = if corners.iter().all(|&v| self.projected.screen[v].is_some()) {
            // Sutherland–Hodgman returns a polygon wholly inside every plane unchanged.
            let mut ok = true;
            for &v in corners {
                match self.projected.screen[v].flatten() {
                    Some(s) => g.vertices.push(s),
                    None => ok = false,
                }
            }
            g.attributes.extend_from_slice(attributes);
            ok
        } else {
            let mut polygon = ClipPolygon::new(k);
            for (i, &v) in corners.iter().enumerate() {
                polygon.push(self.projected.clip[v], &attributes[i * k..(i + 1) * k]);
            }
            // Near, far, then the guard band (the last four cut only far-off parts).
            let clipped = ClipPlane::ALL.iter().fold(polygon, |p, &plane| p.clipped(plane));
            match self.projected.viewport.to_screen(&clipped) {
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
