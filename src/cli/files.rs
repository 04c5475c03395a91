//! What several subcommands read and write: the scene an input names (a scene file, an OBJ in
//! the peers' set-up, or the embedded default), prepared with its warnings on stderr; output
//! paths (the flag's, or the command's default) and the folders they need.

use shadelab::Error;
use shadelab::render::{Prepared, prepare};
use shadelab::scene::Scene;
use std::path::{Path, PathBuf};

/// The scene named by a scene file or an OBJ flag: a file, an OBJ in the default set-up, or
/// the embedded default when neither is given.
pub fn load_scene(scene: Option<&Path>, mesh: Option<&Path>) -> Result<Scene, Error> {
    match (scene, mesh) {
        (Some(path), _) => Scene::load(path),
        (None, Some(obj)) => Scene::for_mesh(obj),
        (None, None) => Ok(Scene::default_scene()),
    }
}

/// The scene named by one input that may be either: an OBJ (by its extension) or a scene file.
pub fn load_scene_or_mesh(input: Option<&Path>) -> Result<Scene, Error> {
    let is_obj = input.is_some_and(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")));
    if is_obj {
        load_scene(None, input)
    } else {
        load_scene(input, None)
    }
}

/// The scene prepared for rendering, its warnings printed on stderr.
pub fn prepare_with_warnings(scene: &Scene) -> Result<Prepared, Error> {
    let prepared = prepare(scene)?;
    for warning in &prepared.warnings {
        eprintln!("shadelab: warning: {warning}");
    }
    Ok(prepared)
}

/// The output path given by a flag, or the command's default.
pub fn output_or(given: Option<&Path>, default: &str) -> PathBuf {
    given.map_or_else(|| PathBuf::from(default), Path::to_path_buf)
}

/// `dir/name`, with `dir` created when missing.
pub fn in_folder(dir: &Path, name: &str) -> Result<PathBuf, Error> {
    create_folder(dir)?;
    Ok(dir.join(name))
}

/// Creates `dir` and its parents when missing.
pub fn create_folder(dir: &Path) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::Io {
        path: dir.display().to_string(),
        message: format!("cannot create the folder: {e}"),
    })
}
