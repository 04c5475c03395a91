//! What to draw and by which conventions, as `render` and `verify` take it: a scene file, an
//! OBJ (`--mesh`), the peers' UV sphere (`--sphere`) or a peer's JSON (`--peer-json`); the
//! size and normals of a mesh; the conventions (`--conventions LIST` and one flag each).
//!
//! Out: a [`Resolved`] scene with the conventions written into it, its model, and what a
//! peer declared.

use super::args::{ClampArg, FillRuleArg, FlatNormalArg, SpecularArg, WeightingArg};
use super::files::load_scene;
use clap::Args;
use shadelab::Error;
use shadelab::conventions::Conventions;
use shadelab::scene::{NormalWeighting, PeerScene, Scene, VertexNormals};
use shadelab::shading::ShadingModel;
use std::path::PathBuf;

/// The scene and its conventions.
#[derive(Args, Clone, Debug, Default)]
pub struct SceneArgs {
    /// A scene file (TOML, see docs/scenes.md); the embedded default scene when no scene, --mesh, --sphere or --peer-json is given.
    pub scene: Option<PathBuf>,
    /// An OBJ with no scene file: a camera framing its bounding box, the peers' light and material.
    #[arg(long, conflicts_with = "scene")]
    pub mesh: Option<PathBuf>,
    /// The peers' UV sphere, SLICESxSTACKS (e.g. 64x32), exact normals, in the peers' set-up.
    #[arg(long, conflicts_with_all = ["scene", "mesh"])]
    pub sphere: Option<String>,
    /// A peer's render: the JSON `shared/peers/mesa_render.py --json` writes (its scene, mode and spec).
    #[arg(long, conflicts_with_all = ["scene", "sphere"])]
    pub peer_json: Option<PathBuf>,
    /// Image size in pixels instead of the scene's: WIDTHxHEIGHT (1024x1024), or one number for a square.
    #[arg(long)]
    pub size: Option<String>,
    /// Vertex-normal weighting of averaged normals (instead of a mesh file's own normals).
    #[arg(long, value_enum)]
    pub normals: Option<WeightingArg>,
    /// Crease angle in degrees: vertices are split where faces meet at more than this.
    #[arg(long)]
    pub crease: Option<f64>,
    /// Conventions, comma-separated: named sets (lecture, gl, glsl) and key=value settings (see docs/conventions.md).
    #[arg(long)]
    pub conventions: Option<String>,
    /// The specular term (the `specular` convention).
    #[arg(long, value_enum)]
    pub specular: Option<SpecularArg>,
    /// Flat shading's normal (the `flat_normal` convention).
    #[arg(long, value_enum)]
    pub flat_normal: Option<FlatNormalArg>,
    /// Where colours are clamped (the `clamp` convention).
    #[arg(long, value_enum)]
    pub clamp: Option<ClampArg>,
    /// Who owns a pixel centre on an edge (the `fill_rule` convention).
    #[arg(long, value_enum)]
    pub fill_rule: Option<FillRuleArg>,
}

/// A scene ready to draw.
pub struct Resolved {
    pub scene: Scene,
    /// The model the scene names (a peer's mode), if any.
    pub model: Option<ShadingModel>,
    /// The conventions in force (written into the scene).
    pub conventions: Conventions,
    /// What a peer declared it drew with.
    pub declared: Option<Conventions>,
}

/// The peers' UV sphere `SLICESxSTACKS` ([`Scene::peer_uv_sphere`]), named for the report.
pub fn sphere_scene(spec: &str) -> Result<Scene, Error> {
    let parse = |s: &str| s.trim().parse::<u32>().ok();
    let (slices, stacks) = spec
        .split_once(['x', 'X', '×'])
        .and_then(|(a, b)| Some((parse(a)?, parse(b)?)))
        .ok_or_else(|| Error::input("--sphere", "SLICESxSTACKS, e.g. 64x32"))?;
    let mut scene = Scene::peer_uv_sphere(slices, stacks)?;
    scene.name = format!("UV sphere {slices} × {stacks}");
    Ok(scene)
}

impl SceneArgs {
    /// The field an error about the image's size names: `--size` when given, else the
    /// scene's `[image]` table.
    pub fn size_field(&self) -> &'static str {
        if self.size.is_some() {
            "--size"
        } else {
            "[image] width/height"
        }
    }

    /// Loads the scene, applies the size and normals, and the conventions: the scene's own
    /// (or, with `peer_conventions`, a peer's declared ones), then `--conventions`, then the
    /// single flags.
    pub fn resolve(&self, peer_conventions: bool) -> Result<Resolved, Error> {
        let (mut scene, model, declared) = match (&self.peer_json, &self.sphere) {
            (Some(path), _) => {
                let peer = PeerScene::load(path)?;
                let mut scene = peer.scene;
                if let Some(mesh) = &self.mesh {
                    scene.objects[0].shape = shadelab::scene::Shape::Obj(mesh.clone());
                }
                (scene, Some(peer.model), Some(peer.declared))
            }
            (None, Some(spec)) => (sphere_scene(spec)?, None, None),
            (None, None) => (
                load_scene(self.scene.as_deref(), self.mesh.as_deref())?,
                None,
                None,
            ),
        };
        if let Some(spec) = &self.size {
            (scene.width, scene.height) = super::values::size(spec, "--size")?;
        }
        if self.normals.is_some() || self.crease.is_some() {
            if let Some(c) = self.crease.filter(|c| !(0.0..=180.0).contains(c)) {
                return Err(Error::number("--crease", c, "an angle from 0 to 180 degrees"));
            }
            for object in &mut scene.objects {
                if let Some(w) = self.normals {
                    object.normals.source = VertexNormals::Averaged(match w {
                        WeightingArg::Uniform => NormalWeighting::Uniform,
                        WeightingArg::Area => NormalWeighting::Area,
                        WeightingArg::Angle => NormalWeighting::Angle,
                    });
                    object.normals.keep_file_normals = false;
                }
                if self.crease.is_some() {
                    object.normals.crease_angle = self.crease;
                }
            }
        }
        let mut conventions = match (peer_conventions, declared) {
            (true, Some(d)) => d,
            _ => scene.conventions,
        };
        if let Some(list) = &self.conventions {
            conventions.apply_list(list, "--conventions")?;
        }
        let set = |c: &mut Conventions, key: &str, value: Option<String>| match value {
            Some(v) => c.set(key, &v),
            None => Ok(()),
        };
        let name = |v: Option<String>| v.map(|s| s.to_lowercase());
        set(
            &mut conventions,
            "specular",
            name(self.specular.map(|v| format!("{v:?}"))),
        )?;
        set(
            &mut conventions,
            "flat_normal",
            name(self.flat_normal.map(|v| format!("{v:?}"))),
        )?;
        set(
            &mut conventions,
            "clamp",
            name(self.clamp.map(|v| format!("{v:?}"))),
        )?;
        let fill = self.fill_rule.map(|v| match v {
            FillRuleArg::TopLeft => "top-left".to_string(),
            FillRuleArg::Gl => "gl".to_string(),
        });
        set(&mut conventions, "fill_rule", fill)?;
        scene.apply_conventions(&conventions);
        Ok(Resolved {
            scene,
            model,
            conventions,
            declared,
        })
    }
}
