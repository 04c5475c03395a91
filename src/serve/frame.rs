//! A [`View`] made into a scene, prepared (from a cache), and rendered: everything by the
//! library's own calls (`prepare_with`, `render`, `reference`), the server only choosing them.
//!
//! In: a validated [`View`]. Out: the [`Scene`] the view describes (what "export scene TOML"
//! writes), the [`Prepared`] scene, and [`Rendered`] frames with their counts and times.
//!
//! Caching: preparing (reading and welding a mesh, its normals, tessellating, framing the
//! camera, fixing T-junctions) depends only on the object, its tessellation, the fix and the
//! image size; it is done once per such key and kept ([`CACHE_SIZE`] keys). A frame clones the
//! prepared scene and sets the request's lighting, viewer and first material on it, which
//! is what preparing the configured scene gives (preparation reads neither; the serve tests
//! render the exported scene with `shadelab render` and compare).

use super::ApiError;
use super::catalogue::{Catalogue, has_spheres};
use super::params::{Fix, Model, View};
use crate::analysis::t_junctions::with_fixed_meshes;
use crate::framebuffer::Framebuffer;
use crate::illum::Lighting;
use crate::mesh::Mesh;
use crate::render::{Prepared, RenderOptions, prepare_with, reference, render_into};
use crate::scene::{Scene, Shape};
use crate::shading::{Counts, ShadingModel};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Prepared scenes kept.
pub const CACHE_SIZE: usize = 12;

/// What the preparation of a view depends on.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct Key {
    object: String,
    tessellation: Option<u32>,
    size: Option<(u32, u32)>,
    fix: Fix,
}

/// Framebuffers kept for reuse (`render::render_into`: no fresh megabytes per frame).
pub const POOL_SIZE: usize = 8;

/// Prepared scenes by [`Key`], the most recently used last, and framebuffers for reuse.
#[derive(Default)]
pub struct Cache {
    entries: Mutex<Vec<(Key, Arc<Prepared>)>>,
    framebuffers: Mutex<Vec<Framebuffer>>,
}

impl Cache {
    /// A framebuffer of `width × height` from the pool, if one is there.
    fn take_framebuffer(&self, width: u32, height: u32) -> Option<Framebuffer> {
        let mut pool = self.framebuffers.lock().unwrap_or_else(|e| e.into_inner());
        let i = pool
            .iter()
            .position(|fb| (fb.width(), fb.height()) == (width, height))?;
        Some(pool.swap_remove(i))
    }

    /// Gives a framebuffer back for a later frame.
    pub fn give_back(&self, framebuffer: Framebuffer) {
        let mut pool = self.framebuffers.lock().unwrap_or_else(|e| e.into_inner());
        if pool.len() >= POOL_SIZE {
            pool.remove(0);
        }
        pool.push(framebuffer);
    }

    fn get_or_prepare(
        &self,
        key: Key,
        prepare: impl FnOnce() -> Result<Prepared, ApiError>,
    ) -> Result<Arc<Prepared>, ApiError> {
        {
            let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(i) = entries.iter().position(|(k, _)| *k == key) {
                let entry = entries.remove(i);
                let prepared = entry.1.clone();
                entries.push(entry);
                return Ok(prepared);
            }
        }
        // Prepared outside the lock: other requests go on meanwhile.
        let prepared = Arc::new(prepare()?);
        let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
        entries.retain(|(k, _)| *k != key);
        entries.push((key, prepared.clone()));
        if entries.len() > CACHE_SIZE {
            entries.remove(0);
        }
        Ok(prepared)
    }
}

/// The scene a view describes: the object's own, with the view's size, tessellation,
/// lighting, viewer and first material.
pub fn scene_of(catalogue: &Catalogue, view: &View) -> Result<(Scene, crate::render::MeshFiles), ApiError> {
    let (mut scene, files) = catalogue.scene(&view.object)?;
    if let Some((width, height)) = view.size {
        scene.width = width;
        scene.height = height;
    }
    if let Some(t) = view.tessellation {
        if !has_spheres(&scene) {
            return Err(ApiError::bad_request(
                "tessellation",
                format!("tessellation: `{}` has no UV sphere to tessellate", view.object),
            ));
        }
        for o in &mut scene.objects {
            if let Shape::UvSphere { stacks, slices } = &mut o.shape {
                (*stacks, *slices) = (t, 2 * t);
            }
        }
    }
    let mut lighting = match &view.lights {
        Some(lights) => Lighting::new(
            view.ambient.unwrap_or(scene.lighting.ambient),
            lights.iter().map(|l| l.light).collect(),
        ),
        None => Lighting::new(
            view.ambient.unwrap_or(scene.lighting.ambient),
            scene.lighting.lights.clone(),
        ),
    }
    .map_err(|e| ApiError::bad_request("ia", e.to_string()))?
    .with_specular_model(view.specular.unwrap_or(scene.lighting.specular_model));
    lighting.transmitted = scene.lighting.transmitted;
    scene.lighting = lighting;
    if let Some(viewer) = view.viewer {
        scene.viewer = viewer;
    }
    scene.objects[0].material = view.material(&scene.objects[0].material)?;
    Ok((scene, files))
}

/// The view's scene, prepared: the geometry from the cache, the lighting and material set.
pub fn prepared_of(catalogue: &Catalogue, cache: &Cache, view: &View) -> Result<(Scene, Prepared), ApiError> {
    let (scene, files) = scene_of(catalogue, view)?;
    let key = Key {
        object: view.object.clone(),
        tessellation: view.tessellation,
        size: Some((scene.width, scene.height)),
        fix: view.fix,
    };
    let cached = cache.get_or_prepare(key, || {
        let prepared =
            prepare_with(&scene, &files).map_err(|e| ApiError::bad_request("object", e.to_string()))?;
        fixed(prepared, view.fix)
    })?;
    let mut prepared = Prepared::clone(&cached);
    prepared.lighting = scene.lighting.clone();
    prepared.viewer = scene.viewer;
    prepared.objects[0].material = scene.objects[0].material;
    Ok((scene, prepared))
}

/// The prepared scene with its T-junctions fixed, as the request asks.
fn fixed(prepared: Prepared, fix: Fix) -> Result<Prepared, ApiError> {
    let repair: fn(&Mesh, &[crate::mesh::TJunction]) -> crate::Result<Mesh> = match fix {
        Fix::None => return Ok(prepared),
        Fix::Subdivide => Mesh::subdivided,
        Fix::Ghost => Mesh::ghost_vertex_fixed,
    };
    with_fixed_meshes(&prepared, repair).map_err(|e| ApiError::bad_request("fix", e.to_string()))
}

/// One picture of a model, with what it cost.
pub struct Rendered {
    pub model: Model,
    pub framebuffer: Framebuffer,
    pub counts: Counts,
    /// Lighting evaluations are made per this (`polygon`, `vertex`, `pixel`).
    pub evaluated_per: &'static str,
    pub milliseconds: f64,
}

/// Renders `model` (not [`Model::All`]) with the view's options, into a framebuffer from
/// the cache's pool when it has one of the size (give it back with [`Cache::give_back`]).
pub fn render_model(
    cache: &Cache,
    prepared: &Prepared,
    options: &RenderOptions,
    model: Model,
) -> Result<Rendered, ApiError> {
    match model {
        Model::Shaded(m) => {
            let reuse = cache.take_framebuffer(prepared.width, prepared.height);
            let r = render_into(prepared, &RenderOptions { model: m, ..*options }, reuse)
                .map_err(|e| ApiError::bad_request("object", e.to_string()))?;
            Ok(Rendered {
                model,
                framebuffer: r.framebuffer,
                counts: r.counts,
                evaluated_per: m.evaluated_per(),
                milliseconds: r.seconds * 1e3,
            })
        }
        Model::Reference => {
            let start = Instant::now();
            let framebuffer =
                reference(prepared).map_err(|e| ApiError::bad_request("model", e.to_string()))?;
            let pixels = framebuffer.covered_count() as u64;
            Ok(Rendered {
                model,
                counts: Counts {
                    // One exact evaluation per covered pixel.
                    evaluations: pixels,
                    polygons: 0,
                    pixels,
                    fragments: pixels,
                },
                framebuffer,
                evaluated_per: "pixel",
                milliseconds: start.elapsed().as_secs_f64() * 1e3,
            })
        }
        Model::All => Err(ApiError::bad_request(
            "model",
            "model: `all` is one picture per model",
        )),
    }
}

/// The models `all` shows: the three, and the reference where the scene has exact surfaces.
pub fn all_models(prepared: &Prepared) -> Vec<Model> {
    let mut models: Vec<Model> = ShadingModel::ALL.iter().map(|&m| Model::Shaded(m)).collect();
    if prepared.has_exact_surfaces() {
        models.push(Model::Reference);
    }
    models
}
