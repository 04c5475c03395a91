//! What the page can show: the default scene, a lone sphere, the bundled example scenes, the
//! meshes of `tests/meshes/`, and uploaded OBJ files, all held in memory (embedded in the
//! binary at build time, uploads parsed once), so the server needs no files at run time.
//!
//! In: an object id (`default`, `sphere`, `scene:NAME`, `mesh:NAME`, `upload:ID`).
//! Out: its [`Scene`] (as `shadelab render` would read it: mesh paths relative to the
//! repository's root, as in the bundled files) and the [`MeshFiles`] its OBJ paths resolve to.

use super::ApiError;
use crate::mesh::{LoadedObj, parse_obj};
use crate::render::MeshFiles;
use crate::scene::{CameraSpec, Scene, Shape};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// The bundled example scenes: `(name, path, text)`.
const SCENES: [(&str, &str, &str); 3] = [
    (
        "highlight-plane",
        "exercises/scenes/highlight-plane.toml",
        include_str!("../../exercises/scenes/highlight-plane.toml"),
    ),
    (
        "t-junction",
        "exercises/scenes/t-junction.toml",
        include_str!("../../exercises/scenes/t-junction.toml"),
    ),
    (
        "corrugated",
        "exercises/scenes/corrugated.toml",
        include_str!("../../exercises/scenes/corrugated.toml"),
    ),
];

/// The meshes: `(name, path, text)`; the scenes' own OBJ files come last (not listed alone).
const MESHES: [(&str, &str, &str); 6] = [
    (
        "teapot",
        "tests/meshes/teapot.obj",
        include_str!("../../tests/meshes/teapot.obj"),
    ),
    (
        "suzanne",
        "tests/meshes/suzanne.obj",
        include_str!("../../tests/meshes/suzanne.obj"),
    ),
    (
        "spot",
        "tests/meshes/spot.obj",
        include_str!("../../tests/meshes/spot.obj"),
    ),
    (
        "fandisk",
        "tests/meshes/fandisk.obj",
        include_str!("../../tests/meshes/fandisk.obj"),
    ),
    (
        "t-junction",
        "tests/meshes/t-junction.obj",
        include_str!("../../tests/meshes/t-junction.obj"),
    ),
    (
        "",
        "exercises/scenes/highlight-plane.obj",
        include_str!("../../exercises/scenes/highlight-plane.obj"),
    ),
];

/// The largest OBJ upload accepted, in bytes (larger: HTTP 413).
pub const UPLOAD_LIMIT: usize = 8 << 20;
/// Uploads kept; the oldest is forgotten beyond this.
pub const MAX_UPLOADS: usize = 16;

/// One entry of the object menu.
#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    pub id: String,
    pub title: String,
    /// The file it comes from (`tests/meshes/teapot.obj`), if any.
    pub path: Option<String>,
    /// `scene`, `mesh` or `upload`.
    pub group: &'static str,
}

/// The menu's words for a bundled scene or mesh.
fn title_of(name: &str) -> String {
    match name {
        "highlight-plane" => "Highlight inside a triangle".into(),
        "t-junction" => "T-vertex".into(),
        "corrugated" => "Corrugated strip".into(),
        "spot" => "Spot (a cow)".into(),
        "fandisk" => "Fandisk (creases)".into(),
        other => {
            let mut c = other.chars();
            c.next()
                .map_or_else(String::new, |f| f.to_uppercase().collect::<String>() + c.as_str())
        }
    }
}

struct Upload {
    id: u64,
    name: String,
    mesh: Arc<LoadedObj>,
}

/// The embedded meshes, parsed, and the uploads.
pub struct Catalogue {
    bundled: MeshFiles,
    uploads: Mutex<(u64, Vec<Upload>)>,
}

/// What an upload became.
#[derive(Clone, Debug, Serialize)]
pub struct Uploaded {
    pub id: String,
    pub name: String,
    pub vertices: usize,
    pub polygons: usize,
    pub warnings: Vec<String>,
}

impl Catalogue {
    pub fn new() -> crate::Result<Catalogue> {
        let mut bundled = MeshFiles::default();
        for (_, path, text) in MESHES {
            bundled.insert(path, Arc::new(parse_obj(text, path)?));
        }
        Ok(Catalogue {
            bundled,
            uploads: Mutex::new((0, Vec::new())),
        })
    }

    /// The object menu.
    pub fn entries(&self) -> Vec<Entry> {
        let entry = |id: String, title: String, path: Option<&str>, group| Entry {
            id,
            title,
            path: path.map(str::to_string),
            group,
        };
        let mut entries = vec![
            entry(
                "default".into(),
                "Sphere over a floor (the default)".into(),
                Some("src/scene/default.toml"),
                "scene",
            ),
            entry("sphere".into(), "Sphere alone".into(), None, "scene"),
        ];
        for (name, path, _) in SCENES {
            entries.push(entry(
                format!("scene:{name}"),
                title_of(name),
                Some(path),
                "scene",
            ));
        }
        for (name, path, _) in MESHES.iter().filter(|(name, _, _)| !name.is_empty()) {
            entries.push(entry(format!("mesh:{name}"), title_of(name), Some(path), "mesh"));
        }
        let uploads = self.uploads.lock().unwrap_or_else(|e| e.into_inner());
        for u in &uploads.1 {
            entries.push(entry(format!("upload:{}", u.id), u.name.clone(), None, "upload"));
        }
        entries
    }

    /// The scene an object id names, and the meshes it reads.
    pub fn scene(&self, id: &str) -> Result<(Scene, MeshFiles), ApiError> {
        let unknown = || {
            ApiError::bad_request(
                "object",
                format!("object: `{id}` is not one of the objects listed by /api/objects"),
            )
        };
        let scene = match id.split_once(':') {
            None if id == "default" => Scene::default_scene(),
            None if id == "sphere" => {
                let mut scene = Scene::default_scene();
                scene.name = "sphere".into();
                scene.objects.truncate(1);
                // Framed as the peers frame a mesh: the sphere fills the view.
                scene.camera = CameraSpec {
                    look_at: None,
                    ..scene.camera
                };
                scene
            }
            Some(("scene", name)) => {
                let (_, path, text) = SCENES.iter().find(|(n, _, _)| *n == name).ok_or_else(unknown)?;
                Scene::parse(path, text).map_err(ApiError::internal)?
            }
            Some(("mesh", name)) => {
                let (_, path, _) = MESHES
                    .iter()
                    .find(|(n, _, _)| *n == name && !n.is_empty())
                    .ok_or_else(unknown)?;
                Scene::for_mesh(Path::new(path)).map_err(ApiError::internal)?
            }
            Some(("upload", number)) => {
                let uploads = self.uploads.lock().unwrap_or_else(|e| e.into_inner());
                let upload = number
                    .parse::<u64>()
                    .ok()
                    .and_then(|n| uploads.1.iter().find(|u| u.id == n))
                    .ok_or_else(|| {
                        ApiError::bad_request(
                            "object",
                            format!("object: no upload `{number}` (uploads live while the server runs; at most {MAX_UPLOADS} are kept)"),
                        )
                    })?;
                let mut files = self.bundled.clone();
                let path = PathBuf::from(&upload.name);
                files.insert(&path, upload.mesh.clone());
                return Ok((Scene::for_mesh(&path).map_err(ApiError::internal)?, files));
            }
            _ => return Err(unknown()),
        };
        Ok((scene, self.bundled.clone()))
    }

    /// Reads an uploaded OBJ (`name` its file name) and keeps it.
    pub fn upload(&self, name: &str, bytes: &[u8]) -> Result<Uploaded, ApiError> {
        let name = file_name(name);
        let text = std::str::from_utf8(bytes)
            .map_err(|_| ApiError::bad_request("body", format!("{name}: the OBJ file is not UTF-8 text")))?;
        let loaded = parse_obj(text, &name).map_err(|e| ApiError::bad_request("body", e.to_string()))?;
        if loaded.mesh.polygon_count() == 0 {
            return Err(ApiError::bad_request(
                "body",
                format!("{name}: the OBJ file has no faces"),
            ));
        }
        let mut uploads = self.uploads.lock().unwrap_or_else(|e| e.into_inner());
        uploads.0 += 1;
        let id = uploads.0;
        let uploaded = Uploaded {
            id: format!("upload:{id}"),
            name: name.clone(),
            vertices: loaded.mesh.vertex_count(),
            polygons: loaded.mesh.polygon_count(),
            warnings: loaded.report.warnings.clone(),
        };
        uploads.1.push(Upload {
            id,
            name,
            mesh: Arc::new(loaded),
        });
        if uploads.1.len() > MAX_UPLOADS {
            uploads.1.remove(0);
        }
        Ok(uploaded)
    }
}

/// A safe file name for an upload: the last path component, `.obj` appended when missing.
fn file_name(name: &str) -> String {
    let last = name.rsplit(['/', '\\']).next().unwrap_or("");
    let clean: String = last
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '.' | '-' | '_'))
        .collect();
    let clean = clean.trim_start_matches('.');
    let base = if clean.is_empty() { "upload" } else { clean };
    if base.to_ascii_lowercase().ends_with(".obj") {
        base.to_string()
    } else {
        format!("{base}.obj")
    }
}

/// Whether the scene has UV spheres a tessellation applies to.
pub fn has_spheres(scene: &Scene) -> bool {
    scene
        .objects
        .iter()
        .any(|o| matches!(o.shape, Shape::UvSphere { .. }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_object_builds_and_prepares() {
        let catalogue = Catalogue::new().unwrap();
        for entry in catalogue.entries() {
            let (scene, files) = catalogue.scene(&entry.id).unwrap();
            crate::render::prepare_with(&scene, &files).unwrap_or_else(|e| panic!("{}: {e}", entry.id));
        }
    }

    #[test]
    fn upload_names_lose_their_folders() {
        assert_eq!(file_name("../../etc/passwd"), "passwd.obj");
        assert_eq!(file_name("C:\\x\\bunny.OBJ"), "bunny.OBJ");
        assert_eq!(file_name(".."), "upload.obj");
        assert_eq!(file_name("my cow.obj"), "mycow.obj");
    }
}
