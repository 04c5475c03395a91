//! One pixel of a render traced back to the lighting that made it: which polygon covers it,
//! the weights with which the rasterizer interpolates that polygon's corners at the pixel's
//! centre, and the surface point each model lights there; then every term of the Phong model
//! there (`illum::evaluate`, the evaluator `shadelab eval` prints).
//!
//! In: a [`Prepared`] scene, the [`RenderOptions`] of a render of it, the render's framebuffer
//! (its polygon-id buffer says which polygon covers the pixel), a pixel `(x, y)`.
//! Out: a [`PixelSource`] (polygon, corners with their weights, the lit point), and
//! [`PixelTerms`]: for flat, the one evaluation of the polygon (its centre and face normal, or
//! GL's provoking vertex); for Gouraud, the evaluation at each corner and their interpolation
//! with the pixel's weights; for Phong, the evaluation at the interpolated position with the
//! interpolated normal (renormalized by the evaluator). [`reference_terms`] gives the analytic
//! reference's evaluation at the exact surface point the pixel centre sees.
//!
//! The weights come from the renderer's own steps: the corners carried through the same
//! clipping (as one-hot attribute vectors), the same screen mapping and the same scanline
//! rasterizer (edges, then the span; perspective-correct when asked; a polygon that is not
//! convex on screen drawn as the same fan of triangles). The render steps attributes along a
//! span by forward differences in the lighting precision where this evaluates `a₀ + i·Δa`
//! in f64, so a probe's total equals the rendered pixel to rounding ([`F64_AGREEMENT`] in f64,
//! [`F32_AGREEMENT`] in f32; tested), and exactly for flat.

use super::draw::{Precision, RenderOptions};
use super::plan::viewer;
use super::prepare::Prepared;
use crate::error::Error;
use crate::framebuffer::Framebuffer;
use crate::illum::{LightTerms, Terms, evaluate};
use crate::math::{Real, Rgb, Vector3, try_normalize};
use crate::projection::{ClipPlane, ClipPolygon, Projector, Viewport};
use crate::raster::{PolygonIdBuffer, Rasterizer, Shape, Span, SpanSink, Target, Vertex, polygon_shape};
use crate::shading::{FlatRule, ShadingModel};
use glam::DVec3;

/// Largest difference between a probe's total and the rendered pixel, per channel, in f64.
pub const F64_AGREEMENT: f64 = 1e-12;
/// The same in f32, where the render steps attributes in f32 along the span.
pub const F32_AGREEMENT: f64 = 1e-4;

/// A corner of the polygon covering the pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    /// The vertex index in its object's prepared mesh.
    pub vertex: usize,
    pub position: DVec3,
    /// The vertex normal (unit length).
    pub normal: DVec3,
    /// Its weight in the pixel's interpolated attributes (the weights sum to 1).
    pub weight: f64,
}

/// Where a model lit the surface for a pixel: a position and the normal it used, as the
/// evaluator receives them (an interpolated normal is not yet renormalized).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub position: DVec3,
    pub normal: DVec3,
}

/// Which polygon made a pixel, and how.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelSource {
    pub x: u32,
    pub y: u32,
    pub model: ShadingModel,
    /// The polygon id in the render's edge map (numbered object after object).
    pub polygon: u32,
    pub object: usize,
    /// The polygon's index within its object's mesh.
    pub object_polygon: usize,
    pub corners: Vec<Corner>,
    /// The point lit for this pixel: flat's one point for the polygon, Phong's interpolated
    /// one; `None` for Gouraud, which lights the corners and interpolates their colours.
    pub point: Option<SurfacePoint>,
}

/// Every term behind a pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelTerms<T: Real> {
    pub source: PixelSource,
    /// The terms at [`PixelSource::point`] (flat, Phong), or for Gouraud the corners' terms
    /// interpolated with the pixel's weights (see [`interpolate`]).
    pub terms: Terms<T>,
    /// Gouraud: each corner's own terms, in corner order; empty otherwise.
    pub corners: Vec<Terms<T>>,
}

/// Which polygon covers pixel `(x, y)` of `fb` (a render of `prepared` with `options`), its
/// corners' weights there and the point lit; `None` where no polygon covers the pixel.
pub fn pixel_source(
    prepared: &Prepared,
    options: &RenderOptions,
    fb: &Framebuffer,
    x: u32,
    y: u32,
) -> crate::Result<Option<PixelSource>> {
    if x >= fb.width() || y >= fb.height() || (fb.width(), fb.height()) != (prepared.width, prepared.height) {
        return Err(Error::input(
            "pixel",
            format!(
                "({x}, {y}) is outside the {}×{} image",
                prepared.width, prepared.height
            ),
        ));
    }
    let polygon = fb.polygons.get(x, y);
    if polygon == PolygonIdBuffer::NONE {
        return Ok(None);
    }
    let (object, object_polygon) = locate(prepared, polygon)?;
    let o = &prepared.objects[object];
    let normals = o
        .mesh
        .normals()
        .ok_or_else(|| Error::input("mesh", "a prepared mesh has vertex normals"))?;
    let corners_of = o.mesh.polygon(object_polygon);
    let weights = weights(
        prepared,
        options,
        corners_of.iter().map(|&v| o.mesh.position(v)),
        x,
        y,
    )?;
    let corners: Vec<Corner> = corners_of
        .iter()
        .zip(&weights)
        .map(|(&v, &weight)| Corner {
            vertex: v,
            position: o.mesh.position(v),
            normal: normals[v],
            weight,
        })
        .collect();
    let face_normal = o.face_normals[object_polygon];
    let point = match options.model {
        ShadingModel::Flat => Some(match options.flat_rule {
            FlatRule::Centre => SurfacePoint {
                position: o.mesh.polygon_centre(object_polygon),
                normal: face_normal.unwrap_or(DVec3::Z),
            },
            FlatRule::ProvokingVertex => {
                let last = *corners_of.last().unwrap_or(&0);
                SurfacePoint {
                    position: o.mesh.position(last),
                    normal: normals[last],
                }
            }
        }),
        ShadingModel::Gouraud => None,
        ShadingModel::Phong => {
            let sum =
                |f: &dyn Fn(&Corner) -> DVec3| corners.iter().fold(DVec3::ZERO, |s, c| s + f(c) * c.weight);
            let normal = sum(&|c| c.normal);
            Some(SurfacePoint {
                position: sum(&|c| c.position),
                // The interpolated normals cancel: the renderer falls back to the face normal.
                normal: if try_normalize(normal).is_some() {
                    normal
                } else {
                    face_normal.unwrap_or(DVec3::Z)
                },
            })
        }
    };
    Ok(Some(PixelSource {
        x,
        y,
        model: options.model,
        polygon,
        object,
        object_polygon,
        corners,
        point,
    }))
}

/// The object and its polygon for an edge-map id.
fn locate(prepared: &Prepared, id: u32) -> crate::Result<(usize, usize)> {
    let mut first = 0usize;
    for (i, o) in prepared.objects.iter().enumerate() {
        let count = o.mesh.polygon_count();
        if (id as usize) < first + count {
            return Ok((i, id as usize - first));
        }
        first += count;
    }
    Err(Error::input(
        "pixel",
        format!("polygon id {id} is not in this scene: the framebuffer is of another scene"),
    ))
}

/// The interpolation weights of the corners at the pixel's centre, by the renderer's steps.
fn weights(
    prepared: &Prepared,
    options: &RenderOptions,
    corners: impl ExactSizeIterator<Item = DVec3>,
    x: u32,
    y: u32,
) -> crate::Result<Vec<f64>> {
    let n = corners.len();
    let viewport = Viewport::new(prepared.width, prepared.height)?;
    let projector = Projector::new(&prepared.camera, viewport);
    let mut polygon = ClipPolygon::new(n);
    let mut one_hot = vec![0.0; n];
    for (i, p) in corners.enumerate() {
        one_hot.fill(0.0);
        one_hot[i] = 1.0;
        polygon.push(projector.clip_position(p), &one_hot);
    }
    let clipped = ClipPlane::ALL.iter().fold(polygon, |p, &plane| p.clipped(plane));
    let screen = viewport
        .to_screen(&clipped)
        .ok_or_else(|| Error::input("pixel", "the polygon covering the pixel has no screen image"))?;
    let vertices: Vec<Vertex<'_>> = (0..screen.len())
        .map(|i| {
            let s = screen.vertices()[i];
            Vertex::new(s.x, s.y, s.depth, screen.attributes(i)).with_inv_w(s.inverse_w)
        })
        .collect();
    let target = Target::new(prepared.width, prepared.height)?;
    let mut rasterizer =
        Rasterizer::new(target, options.interpolation).with_triangle_setup(options.triangle_setup);
    rasterizer.set_rows(y, y + 1);
    let mut sink = AtPixel { x, y, weights: None };
    let convex =
        vertices.len() == 3 || matches!(polygon_shape(&vertices), Ok(Shape::Convex(_) | Shape::Degenerate));
    if convex {
        rasterizer.draw_polygon(&vertices, 0, &mut sink)?;
    } else {
        for i in 1..vertices.len() - 1 {
            let triangle = [vertices[0], vertices[i], vertices[i + 1]];
            rasterizer.draw_polygon(&triangle, 0, &mut sink)?;
        }
    }
    sink.weights.ok_or_else(|| {
        Error::input(
            "pixel",
            "the polygon the edge map names does not cover the pixel: the framebuffer is of another render",
        )
    })
}

/// A span sink keeping the attributes at one pixel.
struct AtPixel {
    x: u32,
    y: u32,
    weights: Option<Vec<f64>>,
}

impl SpanSink for AtPixel {
    fn span(&mut self, span: &Span<'_>) {
        if span.y == self.y && (span.x_start..span.x_end).contains(&self.x) && self.weights.is_none() {
            let mut out = vec![0.0; span.attribute_count()];
            span.attributes_at(self.x - span.x_start, &mut out);
            self.weights = Some(out);
        }
    }
}

/// Every term behind pixel `(x, y)` in precision `T` (the inputs converted from f64, as the
/// renderer converts them); `None` where no polygon covers it.
pub fn pixel_terms<T: Real>(
    prepared: &Prepared,
    options: &RenderOptions,
    fb: &Framebuffer,
    x: u32,
    y: u32,
) -> crate::Result<Option<PixelTerms<T>>> {
    let Some(source) = pixel_source(prepared, options, fb, x, y)? else {
        return Ok(None);
    };
    let lit = |p: DVec3, n: DVec3| terms_at::<T>(prepared, source.object, p, n);
    let (terms, corners) = match source.point {
        Some(point) => (lit(point.position, point.normal)?, Vec::new()),
        None => {
            let corners = source
                .corners
                .iter()
                .map(|c| lit(c.position, c.normal))
                .collect::<crate::Result<Vec<_>>>()?;
            let weights: Vec<f64> = source.corners.iter().map(|c| c.weight).collect();
            (interpolate(&corners, &weights), corners)
        }
    };
    Ok(Some(PixelTerms {
        source,
        terms,
        corners,
    }))
}

/// The terms at a surface point of object `object`, in precision `T`.
pub fn terms_at<T: Real>(
    prepared: &Prepared,
    object: usize,
    position: DVec3,
    normal: DVec3,
) -> crate::Result<Terms<T>> {
    let lighting = prepared.lighting.convert::<T>();
    let material = prepared.objects[object].material.convert::<T>();
    let v = |p: DVec3| T::Vec3::from_f64(p);
    evaluate(
        &lighting,
        &material,
        v(position),
        v(normal),
        &viewer::<T>(prepared),
    )
}

/// Gouraud's pixel: the corners' terms weighted by the pixel's weights. The colours (ambient,
/// diffuse, specular, transmitted, total, per light and summed) are what Gouraud
/// interpolates; the vectors (`N`, `V`, `L`, `R` or `H`) are interpolated and renormalized and
/// the dot products interpolated, for comparison with Phong only (Gouraud never computes them
/// at the pixel).
pub fn interpolate<T: Real>(corners: &[Terms<T>], weights: &[f64]) -> Terms<T> {
    let w: Vec<T> = weights.iter().map(|&w| T::from_f64(w)).collect();
    let colour = |f: &dyn Fn(&Terms<T>) -> Rgb<T>| {
        corners
            .iter()
            .zip(&w)
            .fold(Rgb::zero(), |sum, (t, &w)| sum.plus(f(t).scale(w)))
    };
    let vector = |f: &dyn Fn(&Terms<T>) -> T::Vec3| {
        let zero = T::Vec3::new(T::ZERO, T::ZERO, T::ZERO);
        let sum = corners.iter().zip(&w).fold(zero, |sum, (t, &w)| sum + f(t) * w);
        try_normalize(sum).unwrap_or(sum)
    };
    let scalar = |f: &dyn Fn(&Terms<T>) -> T| {
        corners
            .iter()
            .zip(&w)
            .fold(T::ZERO, |sum, (t, &w)| sum + f(t) * w)
    };
    let optional = |f: &dyn Fn(&Terms<T>) -> Option<T>| {
        corners
            .iter()
            .all(|t| f(t).is_some())
            .then(|| scalar(&|t| f(t).unwrap_or(T::ZERO)))
    };
    let light_count = corners.first().map_or(0, |t| t.lights.len());
    let lights = (0..light_count)
        .map(|i| {
            let colour_of = |f: &dyn Fn(&LightTerms<T>) -> Rgb<T>| colour(&|t| f(&t.lights[i]));
            LightTerms {
                l: vector(&|t| t.lights[i].l),
                distance: optional(&|t| t.lights[i].distance),
                n_dot_l: scalar(&|t| t.lights[i].n_dot_l),
                reflection: vector(&|t| t.lights[i].reflection),
                cos_alpha: scalar(&|t| t.lights[i].cos_alpha),
                attenuation: scalar(&|t| t.lights[i].attenuation),
                diffuse: colour_of(&|l| l.diffuse),
                specular: colour_of(&|l| l.specular),
            }
        })
        .collect();
    Terms {
        n: vector(&|t| t.n),
        v: vector(&|t| t.v),
        eye_distance: optional(&|t| t.eye_distance),
        ambient: colour(&|t| t.ambient),
        diffuse: colour(&|t| t.diffuse),
        specular: colour(&|t| t.specular),
        transmitted: colour(&|t| t.transmitted),
        total: colour(&|t| t.total),
        lights,
    }
}

/// The analytic reference at pixel `(x, y)`: the exact surface point and normal the pixel
/// centre's ray meets, and the terms there in f64; `None` where the ray meets no surface.
/// Errors when some object has no exact surface.
pub fn reference_terms(
    prepared: &Prepared,
    x: u32,
    y: u32,
) -> crate::Result<Option<(SurfacePoint, usize, Terms<f64>)>> {
    let Some(hit) = super::reference::surface_at(prepared, x, y)? else {
        return Ok(None);
    };
    let point = SurfacePoint {
        position: hit.position,
        normal: hit.normal,
    };
    let terms = terms_at::<f64>(prepared, hit.object, hit.position, hit.normal)?;
    Ok(Some((point, hit.object, terms)))
}

/// [`pixel_terms`] in the render's own precision, with the terms' numbers in f64.
pub fn pixel_terms_f64(
    prepared: &Prepared,
    options: &RenderOptions,
    fb: &Framebuffer,
    x: u32,
    y: u32,
) -> crate::Result<Option<PixelTerms<f64>>> {
    Ok(match options.precision {
        Precision::F64 => pixel_terms::<f64>(prepared, options, fb, x, y)?,
        Precision::F32 => pixel_terms::<f32>(prepared, options, fb, x, y)?.map(|p| PixelTerms {
            source: p.source,
            terms: terms_to_f64(&p.terms),
            corners: p.corners.iter().map(terms_to_f64).collect(),
        }),
    })
}

/// Terms in f64 (exact: every f32 is an f64).
pub fn terms_to_f64<T: Real>(t: &Terms<T>) -> Terms<f64> {
    let v = |a: T::Vec3| a.to_f64();
    let o = |a: Option<T>| a.map(|a| a.to_f64());
    Terms {
        n: v(t.n),
        v: v(t.v),
        eye_distance: o(t.eye_distance),
        ambient: t.ambient.to_f64(),
        diffuse: t.diffuse.to_f64(),
        specular: t.specular.to_f64(),
        transmitted: t.transmitted.to_f64(),
        total: t.total.to_f64(),
        lights: t
            .lights
            .iter()
            .map(|l| LightTerms {
                l: v(l.l),
                distance: o(l.distance),
                n_dot_l: l.n_dot_l.to_f64(),
                reflection: v(l.reflection),
                cos_alpha: l.cos_alpha.to_f64(),
                attenuation: l.attenuation.to_f64(),
                diffuse: l.diffuse.to_f64(),
                specular: l.specular.to_f64(),
            })
            .collect(),
    }
}
