//! The peers' scenes: the JSON that `../shared/peers/mesa_render.py --json` writes, read as a
//! [`Scene`] that draws the same picture.
//!
//! In: the JSON file (its `scene_flags`, `mode`, `spec`; the rest is timing and ignored).
//! Out: a [`PeerScene`]: the scene (mesh or UV sphere, size, camera, light, material,
//! background, normals as the peer computed them), the shading model, and the conventions
//! the peer declares it drew with (OpenGL's: [`PeerScene::declared`]).
//!
//! A relative mesh path is looked up beside the JSON file first, then in the current
//! folder. Every flag the harness writes is understood; an unknown one is an error (a newer
//! harness would otherwise be misread silently).

use super::*;
use crate::conventions::Conventions;
use crate::error::Error;
use crate::illum::Light;
use crate::shading::{FlatNormal, ShadingModel};
use std::collections::HashMap;
use std::path::Path;

/// A peer render's scene and what the peer says about how it drew it.
#[derive(Clone, Debug)]
pub struct PeerScene {
    /// The scene, under the lecture's conventions (only what the peer drew, not how).
    pub scene: Scene,
    pub model: ShadingModel,
    /// The peer's conventions: GL's fixed function for flat and Gouraud (Blinn), GL's
    /// rasterization with the harness's GLSL shader for Phong (`spec` as it says).
    pub declared: Conventions,
    /// The PNG the peer wrote, as recorded (`png`), if any.
    pub png: Option<String>,
}

const FLAGS: &[&str] = &[
    "--mesh",
    "--stacks",
    "--slices",
    "--normals",
    "--normal-weld",
    "--width",
    "--height",
    "--eye",
    "--target",
    "--up",
    "--fov",
    "--near",
    "--far",
    "--light-dir",
    "--light-pos",
    "--light-color",
    "--ambient-color",
    "--ka",
    "--kd",
    "--ks",
    "--shininess",
    "--bg",
    "--flat-normals",
    "--provoking",
];

impl PeerScene {
    /// Reads a peer JSON file.
    pub fn load(path: &Path) -> crate::Result<PeerScene> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: name.clone(),
            message: e.to_string(),
        })?;
        let json: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| Error::input(&name, format!("not JSON: {e}")))?;
        let field = |key: &str| {
            json.get(key)
                .ok_or_else(|| Error::input(&name, format!("no `{key}` (not a mesa_render.py --json file?)")))
        };
        let flags: Vec<String> = field("scene_flags")?
            .as_array()
            .and_then(|a| a.iter().map(|v| v.as_str().map(String::from)).collect())
            .ok_or_else(|| Error::input(format!("{name}: scene_flags"), "expected a list of strings"))?;
        let text_of = |key: &str| -> crate::Result<String> {
            field(key)?
                .as_str()
                .map(String::from)
                .ok_or_else(|| Error::input(format!("{name}: {key}"), "expected a string"))
        };
        let model = match text_of("mode")?.as_str() {
            "flat" => ShadingModel::Flat,
            "gouraud" => ShadingModel::Gouraud,
            "phong" => ShadingModel::Phong,
            other => {
                return Err(Error::input(
                    format!("{name}: mode"),
                    format!("`{other}`: expected flat, gouraud or phong"),
                ));
            }
        };
        let spec = text_of("spec")?;
        let folder = path.parent().unwrap_or(Path::new("."));
        let (scene, flat_normal) = scene_of(&name, &flags, folder)?;
        let mut declared = Conventions::named(match model {
            ShadingModel::Phong => "glsl",
            _ => "gl",
        })
        .expect("named sets exist");
        declared
            .set("specular", &spec)
            .map_err(|e| e.within(&format!("{name}: spec")))?;
        declared.flat_normal = flat_normal;
        let png = json.get("png").and_then(|v| v.as_str()).map(String::from);
        Ok(PeerScene {
            scene,
            model,
            declared,
            png,
        })
    }
}

/// The scene the flags describe, and the flat normal the peer's flat mode uses.
fn scene_of(name: &str, flags: &[String], folder: &Path) -> crate::Result<(Scene, FlatNormal)> {
    let mut values: HashMap<&str, &str> = HashMap::new();
    for flag in flags {
        let (key, value) = flag.split_once('=').ok_or_else(|| {
            Error::input(
                format!("{name}: scene_flags"),
                format!("`{flag}` is not --flag=value"),
            )
        })?;
        if !FLAGS.contains(&key) {
            return Err(Error::input(
                format!("{name}: scene_flags"),
                format!("unknown flag `{key}`"),
            ));
        }
        values.insert(key, value);
    }
    let at = |key: &str| format!("{name}: {key}");
    let get = |key: &str| {
        values
            .get(key)
            .copied()
            .ok_or_else(|| Error::input(at("scene_flags"), format!("no {key}")))
    };
    let number = |key: &str| -> crate::Result<f64> {
        let v = get(key)?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| Error::input(at(key), format!("`{v}` is not a finite number")))
    };
    let integer = |key: &str| -> crate::Result<u32> {
        let v = get(key)?;
        v.parse::<u32>()
            .map_err(|_| Error::input(at(key), format!("`{v}` is not a whole number ≥ 0")))
    };
    let triple = |key: &str| -> crate::Result<DVec3> {
        let v = get(key)?;
        let parts: Option<Vec<f64>> = v.split(',').map(|p| p.trim().parse::<f64>().ok()).collect();
        match parts.as_deref() {
            Some(&[x, y, z]) if [x, y, z].iter().all(|c| c.is_finite()) => Ok(DVec3::new(x, y, z)),
            _ => Err(Error::input(at(key), format!("`{v}` is not x,y,z"))),
        }
    };
    let rgb = |key: &str| triple(key).map(|c| Rgb::from_channels(c.to_array()));
    let mesh = get("--mesh")?;
    let mut scene = if mesh == "sphere" {
        Scene::peer_uv_sphere(integer("--slices")?, integer("--stacks")?)?
    } else {
        let path = resolve(mesh, folder);
        let mut scene = Scene::for_mesh(&path)?;
        let object = &mut scene.objects[0];
        object.normals.source = VertexNormals::Averaged(NormalWeighting::Area);
        object.normals.weld = get("--normal-weld")? == "on";
        object.normals.keep_file_normals = match get("--normals")? {
            "auto" | "file" => true,
            "computed" => false,
            other => {
                return Err(Error::input(
                    at("--normals"),
                    format!("`{other}`: expected auto, file or computed"),
                ));
            }
        };
        scene
    };
    scene.name = format!("{name} ({mesh})");
    let (width, height) = (integer("--width")?, integer("--height")?);
    if width == 0 || height == 0 || width > MAX_SIZE || height > MAX_SIZE {
        return Err(Error::input(
            at("--width"),
            format!("{width} × {height}: expected 1 … {MAX_SIZE} pixels a side"),
        ));
    }
    (scene.width, scene.height) = (width, height);
    scene.camera = CameraSpec {
        look_at: Some((triple("--eye")?, triple("--target")?, triple("--up")?)),
        projection: ProjectionKind::Perspective {
            fov_y_degrees: number("--fov")?,
        },
        near_far: Some((number("--near")?, number("--far")?)),
    };
    let colour = rgb("--light-color")?;
    let light = match values.get("--light-pos") {
        Some(_) => Light::point(triple("--light-pos")?, colour),
        None => Light::directional(triple("--light-dir")?, colour),
    }
    .map_err(|e| e.within(&at("--light-dir")))?;
    scene.lighting = Lighting::new(rgb("--ambient-color")?, vec![light])?;
    let material = Material::new(rgb("--ka")?, rgb("--kd")?, rgb("--ks")?, number("--shininess")?)
        .map_err(|e| e.within(&at("--ka")))?;
    scene.objects[0].material = material;
    scene.objects[0].material_name = "peer".into();
    scene.background = rgb("--bg")?;
    if get("--provoking")? != "last" {
        return Err(Error::input(
            at("--provoking"),
            "only the GL default `last` is drawn by shadelab",
        ));
    }
    let flat_normal = match get("--flat-normals")? {
        "face" => FlatNormal::Face,
        "vertex" => FlatNormal::Provoking,
        other => {
            return Err(Error::input(
                at("--flat-normals"),
                format!("`{other}`: expected face or vertex"),
            ));
        }
    };
    // The harness draws triangles (its sphere is built of them, OBJ polygons are fanned).
    let mut triangles = scene.conventions;
    triangles.polygons = crate::conventions::Polygons::Triangles;
    scene.apply_conventions(&triangles);
    Ok((scene, flat_normal))
}

/// A mesh path as written: absolute, beside the JSON file, or from the current folder.
fn resolve(mesh: &str, folder: &Path) -> PathBuf {
    let path = Path::new(mesh);
    let beside = folder.join(path);
    if path.is_relative() && beside.exists() {
        beside
    } else {
        path.to_path_buf()
    }
}
