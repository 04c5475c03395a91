//! Scenes: what to draw, as the user wrote it (TOML) or the embedded default.
//!
//! In: a scene file's text (or [`Scene::default_scene`]); see `docs/scenes.md` for the format.
//! Out: a validated [`Scene`]: image size and background, camera, viewer model, lighting
//! (`illum::Lighting`), and objects (a primitive with its tessellation, or an OBJ path) each
//! with a material, a transform and its vertex-normal options.
//!
//! Invariant: every value in a `Scene` has been checked (sizes within [`MAX_SIZE`], finite
//! numbers, valid materials and lights); errors name the file, line and field.

mod parse;
mod peer;
mod write;

pub use write::to_toml;

pub use parse::{MAX_TESSELLATION, SCALE_RANGE};
pub use peer::PeerScene;

use crate::conventions::Conventions;
use crate::illum::{Lighting, Material};
use crate::math::Rgb;
pub use crate::mesh::NormalWeighting;
use glam::{DMat4, DVec3};
use std::path::PathBuf;

/// The largest image area accepted, in pixels (64 Mpixel).
pub use crate::limits::MAX_IMAGE_PIXELS as MAX_PIXELS;
/// The largest image side accepted, in pixels (the crate's one limit, [`crate::limits`]).
pub use crate::limits::MAX_IMAGE_SIDE as MAX_SIZE;

/// The embedded default scene's text.
pub const DEFAULT_SCENE: &str = include_str!("default.toml");

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProjectionKind {
    Perspective { fov_y_degrees: f64 },
    Orthographic { height: f64 },
}

/// How `V` is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewerKind {
    /// `V = normalize(eye − P)` per point (the default).
    Local,
    /// A non-local viewer: `V` is the direction to the eye from the target, everywhere.
    Infinite,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSpec {
    /// `None`: framed on the scene's bounding box, as the peer renderer does.
    pub look_at: Option<(DVec3, DVec3, DVec3)>,
    pub projection: ProjectionKind,
    /// `None`: chosen from the framing.
    pub near_far: Option<(f64, f64)>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    UvSphere {
        stacks: u32,
        slices: u32,
    },
    Icosphere {
        level: u32,
    },
    /// A square in the y = 0 plane, `size` wide, `divisions` × `divisions` quads.
    Plane {
        divisions: u32,
        size: f64,
    },
    Cylinder {
        slices: u32,
        stacks: u32,
        caps: bool,
    },
    /// A zig-zag strip whose averaged vertex normals are all parallel.
    Corrugated {
        ridges: u32,
        depth: f64,
    },
    /// An OBJ file (resolved against the scene file's folder).
    Obj(PathBuf),
}

/// How vertex normals are made for an object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalOptions {
    pub source: VertexNormals,
    /// Split vertices whose faces meet at more than this angle (degrees).
    pub crease_angle: Option<f64>,
    /// Weld vertices that share a position before computing normals.
    pub weld: bool,
    /// Keep the normals an OBJ file carries.
    pub keep_file_normals: bool,
}

/// Where vertex normals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexNormals {
    /// Averaged from the adjacent face normals (`uniform` is the lecture's normalized sum).
    Averaged(NormalWeighting),
    /// The exact normals of the primitive's true surface (as the peer renderer's sphere).
    Exact,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub shape: Shape,
    pub material_name: String,
    pub material: Material<f64>,
    pub transform: DMat4,
    pub normals: NormalOptions,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub background: Rgb<f64>,
    pub camera: CameraSpec,
    pub viewer: ViewerKind,
    pub lighting: Lighting<f64>,
    pub objects: Vec<Object>,
    /// The `[conventions]` table (the lecture's by default), already written into the
    /// lighting and the objects' normals; the render-loop ones are for the caller's
    /// `RenderOptions::with_conventions`.
    pub conventions: Conventions,
}

impl Scene {
    /// Writes `conventions` into the scene: the specular model, the zero-specular rule and
    /// normalization into its lighting, a vertex-normal weighting into every object whose
    /// normals are averaged (instead of a file's own normals); and keeps them in
    /// [`Scene::conventions`] for the render loop and the export.
    pub fn apply_conventions(&mut self, conventions: &Conventions) {
        self.lighting = self
            .lighting
            .clone()
            .with_specular_model(conventions.specular)
            .with_specular_gate(conventions.specular_gate)
            .with_normalize(conventions.normalize);
        if let Some(weighting) = conventions.normals {
            for object in &mut self.objects {
                if let VertexNormals::Averaged(_) = object.normals.source {
                    object.normals.source = VertexNormals::Averaged(weighting);
                    object.normals.keep_file_normals = false;
                }
            }
        }
        self.conventions = *conventions;
    }

    /// Reads a scene from `text`; `name` (the file's path) is used in messages and to
    /// resolve OBJ paths.
    pub fn parse(name: &str, text: &str) -> crate::Result<Self> {
        parse::scene(name, text)
    }

    /// The scene as TOML that [`Scene::parse`] reads back (see [`to_toml`]).
    pub fn to_toml(&self, header: &str) -> String {
        write::to_toml(self, header)
    }

    /// Reads a scene file.
    pub fn load(path: &std::path::Path) -> crate::Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| crate::Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::parse(&path.display().to_string(), &text)
    }

    /// Any OBJ in the peers' set-up (`../shared/peers/README.md`): the camera frames its
    /// bounding box, one white directional light towards (−0.4, 0.8, 0.6), ambient 1, the
    /// peers' plastic material.
    pub fn for_mesh(path: &std::path::Path) -> crate::Result<Self> {
        let mut scene = Self::default_scene();
        let light = crate::illum::Light::directional(DVec3::new(-0.4, 0.8, 0.6), Rgb::grey(1.0))?;
        scene.lighting = Lighting::new(Rgb::grey(1.0), vec![light])?;
        scene.name = path.display().to_string();
        scene.camera = CameraSpec {
            look_at: None,
            projection: ProjectionKind::Perspective { fov_y_degrees: 45.0 },
            near_far: None,
        };
        scene.objects = vec![Object {
            shape: Shape::Obj(path.to_path_buf()),
            material_name: "plastic".into(),
            material: Material::plastic(),
            transform: DMat4::IDENTITY,
            normals: NormalOptions {
                source: VertexNormals::Averaged(NormalWeighting::Uniform),
                crease_angle: None,
                weld: true,
                keep_file_normals: true,
            },
        }];
        Ok(scene)
    }

    /// The peers' UV sphere (`--mesh sphere --slices S --stacks T` in
    /// `../shared/peers/mesa_render.py`): `slices × stacks`, exact normals, framed and lit as
    /// [`Scene::for_mesh`].
    pub fn peer_uv_sphere(slices: u32, stacks: u32) -> crate::Result<Self> {
        let mut scene = Scene::for_mesh(std::path::Path::new("uv-sphere.obj"))?;
        let object = scene.objects[0].clone();
        scene.objects[0] = Object {
            shape: Shape::UvSphere { stacks, slices },
            normals: NormalOptions {
                source: VertexNormals::Exact,
                ..object.normals
            },
            ..object
        };
        Ok(scene)
    }

    /// The embedded default scene: a sphere lit from the left over a floor.
    pub fn default_scene() -> Self {
        Self::parse("<default scene>", DEFAULT_SCENE).expect("the embedded scene is valid")
    }
}
