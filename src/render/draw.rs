//! The render loop: every polygon of every object through projection, near/far clipping,
//! the scanline rasterizer and the shading model's sink; then, for Phong, one lighting
//! evaluation per visible pixel.
//!
//! In: a [`Prepared`] scene and [`RenderOptions`] (model, precision, interpolation,
//! culling, flat rule). Out: a [`Render`]: the framebuffer, the evaluation counts, the time.
//!
//! Lighting runs in the precision asked for (f64 the reference, f32 the fast path);
//! geometry, clipping and rasterization run in f64.

use super::prepare::Prepared;
use crate::error::Error;
use crate::framebuffer::Framebuffer;
use crate::illum::{Lighting, Material, Viewer, shade};
use crate::math::{Real, Rgb, Vector3};
use crate::projection::{ClipPlane, ClipPolygon, Projector, Viewport};
use crate::raster::{Interpolation, Rasterizer, Target, Vertex};
use crate::scene::ViewerKind;
use crate::shading::{ColourSink, Counts, FlatRule, ShadingModel, SurfaceSink, Surfaces};
use glam::{DVec3, DVec4};
use serde::Serialize;
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    F32,
    #[default]
    F64,
}

impl Precision {
    pub fn name(self) -> &'static str {
        match self {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderOptions {
    pub model: ShadingModel,
    pub precision: Precision,
    pub interpolation: Interpolation,
    /// Skip polygons facing away from the camera (off by default).
    pub cull_back_faces: bool,
    pub flat_rule: FlatRule,
}

impl RenderOptions {
    pub fn new(model: ShadingModel) -> Self {
        RenderOptions {
            model,
            precision: Precision::F64,
            interpolation: Interpolation::ScreenLinear,
            cull_back_faces: false,
            flat_rule: FlatRule::Centre,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Render {
    pub framebuffer: Framebuffer,
    pub counts: Counts,
    pub options: RenderOptions,
    /// Polygons split into triangles because they were not convex on screen.
    pub split_polygons: u64,
    /// Points where the lighting had no direction (a point light on the surface): ambient only.
    pub degenerate_points: u64,
    pub seconds: f64,
}

/// The lighting of the scene in precision `T`, with the viewer model.
struct Lit<T: Real> {
    lighting: Lighting<T>,
    materials: Vec<Material<T>>,
    viewer: ViewerKind,
    eye: T::Vec3,
    towards_eye: T::Vec3,
}

impl<T: Real> Lit<T> {
    fn new(p: &Prepared) -> Self {
        let v = |d: DVec3| T::Vec3::from_f64(d);
        Lit {
            lighting: p.lighting.convert(),
            materials: p.objects.iter().map(|o| o.material.convert()).collect(),
            viewer: p.viewer,
            eye: v(p.camera.eye()),
            towards_eye: v(p.camera.eye() - p.camera.target()),
        }
    }

    /// The colour at a point; `None` where the lighting has no direction there.
    fn colour(&self, object: usize, position: DVec3, normal: DVec3) -> Option<Rgb<f64>> {
        let viewer = match self.viewer {
            ViewerKind::Local => Viewer::Position(self.eye),
            ViewerKind::Infinite => Viewer::Direction(self.towards_eye),
        };
        let p = T::Vec3::from_f64(position);
        shade(
            &self.lighting,
            &self.materials[object],
            p,
            T::Vec3::from_f64(normal),
            &viewer,
        )
        .ok()
        .map(|c| c.to_f64())
    }

    fn ambient(&self, object: usize) -> Rgb<f64> {
        self.lighting
            .ambient
            .times(self.materials[object].ambient())
            .to_f64()
    }
}

/// Whether a clip-space polygon is wholly outside one side of the view volume.
fn outside_view(clip: &[DVec4]) -> bool {
    let all = |f: &dyn Fn(&DVec4) -> bool| clip.iter().all(f);
    all(&|p| p.x > p.w)
        || all(&|p| p.x < -p.w)
        || all(&|p| p.y > p.w)
        || all(&|p| p.y < -p.w)
        || all(&|p| p.z < -p.w)
        || all(&|p| p.z > p.w)
}

struct Pipeline<'a, T: Real> {
    prepared: &'a Prepared,
    options: RenderOptions,
    projector: Projector,
    viewport: Viewport,
    rasterizer: Rasterizer,
    lit: Lit<T>,
    counts: Counts,
    split_polygons: u64,
    degenerate_points: u64,
    /// Reused per polygon: world positions, attributes, screen vertices' attributes.
    world: Vec<DVec3>,
    attributes: Vec<f64>,
}

/// What one polygon is drawn with.
enum Paint {
    Colour(Option<Rgb<f64>>),
    Surface(u32),
}

impl<T: Real> Pipeline<'_, T> {
    /// Projects, clips and rasterizes one polygon (attributes already in `self.attributes`).
    fn draw(
        &mut self,
        id: u32,
        count: usize,
        paint: Paint,
        fb: &mut Framebuffer,
        surfaces: &mut Surfaces,
    ) -> crate::Result<()> {
        let mut clip = ClipPolygon::new(count);
        for (v, &p) in self.world.iter().enumerate() {
            clip.push(
                self.projector.clip_position(p),
                &self.attributes[v * count..(v + 1) * count],
            );
        }
        let clipped = clip.clipped(ClipPlane::Near).clipped(ClipPlane::Far);
        let Some(screen) = self.viewport.to_screen(&clipped) else {
            return Ok(());
        };
        if screen.is_empty() || (self.options.cull_back_faces && screen.is_back_facing()) {
            return Ok(());
        }
        let vertices: Vec<Vertex> = screen
            .vertices()
            .iter()
            .enumerate()
            .map(|(i, s)| Vertex::new(s.x, s.y, s.depth, screen.attributes(i)).with_inv_w(s.inverse_w))
            .collect();
        self.counts.polygons += 1;
        let fragments = match paint {
            Paint::Colour(constant) => {
                let mut sink = ColourSink::new(fb);
                sink.constant = constant;
                self.rasterize(&vertices, id, &mut sink)?;
                sink.fragments
            }
            Paint::Surface(object) => {
                let mut sink = SurfaceSink {
                    framebuffer: fb,
                    surfaces,
                    object,
                    scratch: Default::default(),
                    fragments: 0,
                };
                self.rasterize(&vertices, id, &mut sink)?;
                sink.fragments
            }
        };
        self.counts.fragments += fragments;
        Ok(())
    }

    /// Draws a convex polygon; one that is not convex on screen (a non-planar quad seen
    /// edge-on) is drawn as a fan of triangles instead.
    fn rasterize(
        &mut self,
        vertices: &[Vertex],
        id: u32,
        sink: &mut dyn crate::raster::SpanSink,
    ) -> crate::Result<()> {
        match self.rasterizer.draw_polygon(vertices, id, sink) {
            Ok(_) => Ok(()),
            Err(_) if vertices.len() > 3 => {
                self.split_polygons += 1;
                for i in 1..vertices.len() - 1 {
                    let triangle = [vertices[0], vertices[i], vertices[i + 1]];
                    self.rasterizer.draw_polygon(&triangle, id, sink)?;
                }
                Ok(())
            }
            Err(e) => Err(e),
        }
    }

    fn colour_or_ambient(&mut self, object: usize, position: DVec3, normal: DVec3) -> Rgb<f64> {
        self.counts.evaluations += 1;
        self.lit.colour(object, position, normal).unwrap_or_else(|| {
            self.degenerate_points += 1;
            self.lit.ambient(object)
        })
    }

    fn object(
        &mut self,
        index: usize,
        first_id: u32,
        fb: &mut Framebuffer,
        surfaces: &mut Surfaces,
    ) -> crate::Result<()> {
        let object = &self.prepared.objects[index];
        let mesh = &object.mesh;
        let normals = mesh
            .normals()
            .ok_or_else(|| Error::input("mesh", "a prepared mesh has vertex normals"))?;
        let mut vertex_colours: Vec<Option<Rgb<f64>>> = vec![None; mesh.vertex_count()];
        for p in 0..mesh.polygon_count() {
            let Some(face_normal) = object.face_normals[p] else {
                continue;
            };
            let corners = mesh.polygon(p);
            self.world.clear();
            self.world.extend(corners.iter().map(|&v| mesh.position(v)));
            let clip: Vec<DVec4> = self
                .world
                .iter()
                .map(|&w| self.projector.clip_position(w))
                .collect();
            if outside_view(&clip) {
                continue;
            }
            self.attributes.clear();
            let (count, paint) = match self.options.model {
                ShadingModel::Flat => {
                    let colour = match self.options.flat_rule {
                        FlatRule::Centre => {
                            self.colour_or_ambient(index, mesh.polygon_centre(p), face_normal)
                        }
                        FlatRule::ProvokingVertex => {
                            let last = *corners.last().expect("a polygon has corners");
                            self.colour_or_ambient(index, mesh.position(last), normals[last])
                        }
                    };
                    (0, Paint::Colour(Some(colour)))
                }
                ShadingModel::Gouraud => {
                    for &v in corners {
                        let colour = match vertex_colours[v] {
                            Some(c) => c,
                            None => {
                                let c = self.colour_or_ambient(index, mesh.position(v), normals[v]);
                                vertex_colours[v] = Some(c);
                                c
                            }
                        };
                        self.attributes.extend(colour.channels());
                    }
                    (3, Paint::Colour(None))
                }
                ShadingModel::Phong => {
                    for &v in corners {
                        self.attributes.extend(normals[v].to_array());
                        self.attributes.extend(mesh.position(v).to_array());
                    }
                    (6, Paint::Surface(index as u32))
                }
            };
            self.draw(first_id + p as u32, count, paint, fb, surfaces)?;
        }
        Ok(())
    }

    /// Phong's second pass: each visible pixel's normal renormalized and lit, once.
    fn light_surfaces(&mut self, fb: &mut Framebuffer, surfaces: &Surfaces) {
        for i in 0..surfaces.object.len() {
            let object = surfaces.object[i];
            if object == u32::MAX {
                continue;
            }
            let normal = DVec3::from_array(surfaces.normal[i]);
            let normal = if crate::math::try_normalize(normal).is_some() {
                normal
            } else {
                // The interpolated normals cancel: fall back to the polygon's face normal.
                let (x, y) = (i as u32 % fb.width(), i as u32 / fb.width());
                self.face_normal(fb.polygons.get(x, y)).unwrap_or(DVec3::Z)
            };
            fb.colour[i] =
                self.colour_or_ambient(object as usize, DVec3::from_array(surfaces.position[i]), normal);
        }
    }

    fn face_normal(&self, id: u32) -> Option<DVec3> {
        let mut first = 0u32;
        for o in &self.prepared.objects {
            let n = o.mesh.polygon_count() as u32;
            if id < first + n {
                return o.face_normals[(id - first) as usize];
            }
            first += n;
        }
        None
    }
}

/// Renders the scene with the given model, precision and interpolation.
pub fn render(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Render> {
    match options.precision {
        Precision::F32 => render_in::<f32>(prepared, options),
        Precision::F64 => render_in::<f64>(prepared, options),
    }
}

fn render_in<T: Real>(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Render> {
    let start = Instant::now();
    let target = Target::new(prepared.width, prepared.height)?;
    let viewport = Viewport::new(prepared.width, prepared.height)?;
    let mut fb = Framebuffer::new(target, prepared.background);
    let mut surfaces = Surfaces::new(if options.model == ShadingModel::Phong {
        target.pixel_count()
    } else {
        0
    });
    let mut pipeline = Pipeline::<T> {
        prepared,
        options: *options,
        projector: Projector::new(&prepared.camera, viewport),
        viewport,
        rasterizer: Rasterizer::new(target, options.interpolation),
        lit: Lit::new(prepared),
        counts: Counts::default(),
        split_polygons: 0,
        degenerate_points: 0,
        world: Vec::new(),
        attributes: Vec::new(),
    };
    let mut first_id = 0u32;
    for index in 0..prepared.objects.len() {
        pipeline.object(index, first_id, &mut fb, &mut surfaces)?;
        first_id += prepared.objects[index].mesh.polygon_count() as u32;
    }
    if options.model == ShadingModel::Phong {
        pipeline.light_surfaces(&mut fb, &surfaces);
    }
    pipeline.counts.pixels = fb.covered_count() as u64;
    Ok(Render {
        counts: pipeline.counts,
        split_polygons: pipeline.split_polygons,
        degenerate_points: pipeline.degenerate_points,
        framebuffer: fb,
        options: *options,
        seconds: start.elapsed().as_secs_f64(),
    })
}
