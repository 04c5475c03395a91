//! The references `verify` compares against: the scene rendered under a given set of
//! conventions and shading model, exported as the image would have been.
//!
//! In: a [`Scene`] (as loaded, its own conventions applied) and the model.
//! Out: [`Reference`]s, one per (conventions, model) asked for; preparations (meshes and
//! normals) are made once per vertex-normal weighting and polygon split, renders once per
//! render-relevant conventions (the export's encoding and row order only re-export).

use super::compare::Reference;
use crate::conventions::Conventions;
use crate::framebuffer::{Framebuffer, Rows, to_8bit};
use crate::render::{Prepared, RenderOptions, prepare, render};
use crate::scene::Scene;
use crate::shading::ShadingModel;
use std::collections::HashMap;

/// Renders references of one scene, caching what variants share.
pub struct Renderer {
    scene: Scene,
    /// By the vertex-normal weighting and polygon split (`{:?}` of both).
    prepared: HashMap<String, Prepared>,
    frames: HashMap<(String, ShadingModel), Framebuffer>,
    /// Renders made (for the report).
    pub renders: usize,
}

impl Renderer {
    pub fn new(scene: Scene) -> Self {
        Renderer {
            scene,
            prepared: HashMap::new(),
            frames: HashMap::new(),
            renders: 0,
        }
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The scene's picture under `conventions` and `model`.
    pub fn reference(&mut self, conventions: &Conventions, model: ShadingModel) -> crate::Result<Reference> {
        let mut drawn = *conventions;
        drawn.encoding = Default::default();
        drawn.rows = Default::default();
        let key = (format!("{drawn:?}"), model);
        if !self.frames.contains_key(&key) {
            let framebuffer = self.draw(conventions, model)?;
            self.renders += 1;
            self.frames.insert(key.clone(), framebuffer);
        }
        let framebuffer = &self.frames[&key];
        let export = conventions.export();
        let canvas = framebuffer.to_canvas_as(export);
        let width = framebuffer.width() as usize;
        let mut covered: Vec<bool> = (0..framebuffer.target.pixel_count())
            .map(|i| framebuffer.is_covered((i % width) as u32, (i / width) as u32))
            .collect();
        if export.rows == Rows::BottomUp {
            covered = covered.chunks(width).rev().flatten().copied().collect();
        }
        let bg = framebuffer.background;
        Ok(Reference {
            canvas,
            covered,
            background: [to_8bit(bg.r), to_8bit(bg.g), to_8bit(bg.b)],
        })
    }

    fn draw(&mut self, conventions: &Conventions, model: ShadingModel) -> crate::Result<Framebuffer> {
        let key = format!("{:?} {:?}", conventions.normals, conventions.polygons);
        if !self.prepared.contains_key(&key) {
            let mut scene = self.scene.clone();
            scene.apply_conventions(conventions);
            self.prepared.insert(key.clone(), prepare(&scene)?);
        }
        let mut prepared = self.prepared[&key].clone();
        prepared.lighting = prepared
            .lighting
            .with_specular_model(conventions.specular)
            .with_specular_gate(conventions.specular_gate)
            .with_normalize(conventions.normalize);
        prepared.conventions = *conventions;
        let options = RenderOptions::new(model).with_conventions(conventions);
        Ok(render(&prepared, &options)?.framebuffer)
    }
}
