//! "Export scene TOML" and "export exercise TOML": what the page shows, as files that
//! `shadelab render` and `shadelab solve` read (by the library's writers, `Scene::to_toml`
//! and `exercise::export::point_exercise`).
//!
//! In: the view, its scene and prepared scene; for the exercise, the pixel's surface point.
//! Out: TOML text. A mesh path that names a file on this machine (relative to the folder the
//! server runs in: the repository's `tests/meshes/…`, `exercises/scenes/…`) is written as
//! that file's absolute path, so the scene renders from any folder here; otherwise (the
//! binary run elsewhere, an uploaded mesh) as it is: keep the OBJ file next to the scene.

use super::ApiError;
use super::params::View;
use crate::exercise::export::{PointExercise, point_exercise};
use crate::render::{Prepared, viewer};
use crate::scene::{Scene, Shape};
use glam::DVec3;

/// The scene TOML of a view.
pub fn scene_toml(view: &View, scene: &Scene) -> String {
    let mut scene = scene.clone();
    for o in &mut scene.objects {
        if let Shape::Obj(path) = &o.shape
            && let Ok(found) = std::fs::canonicalize(path)
        {
            o.shape = Shape::Obj(found);
        }
    }
    let header = format!(
        "Exported by `shadelab serve` (object {}). Render it with `shadelab render scene.toml`.\n\
         A relative mesh path is relative to this file (an uploaded mesh: keep the OBJ file next to it).",
        view.object
    );
    scene.to_toml(&header)
}

/// The exercise TOML of a surface point of object `object`.
pub fn exercise_toml(
    view: &View,
    prepared: &Prepared,
    object: usize,
    position: DVec3,
    normal: DVec3,
) -> Result<String, ApiError> {
    let (x, y) = view.pixel.unwrap_or((0, 0));
    let e = PointExercise {
        title: format!("The Phong model at a surface point of `{}`", view.object),
        source: format!(
            "shadelab serve: pixel ({x}, {y}) of the {} model, {}×{}",
            view.model.name(),
            prepared.width,
            prepared.height
        ),
        note: "The point, its normal (as the model used it: interpolated normals are not yet \
               normalized), the camera and the lights are the scene's, in world coordinates."
            .into(),
        position,
        normal,
        viewer: viewer::<f64>(prepared),
        material: prepared.objects[object].material,
        lighting: &prepared.lighting,
        // The lights as the request wrote them: the solver reads the same numbers.
        places: view
            .lights
            .iter()
            .flatten()
            .map(|l| l.spec.trim_start_matches("at:").to_string())
            .collect(),
    };
    point_exercise(&e).map_err(|e| ApiError::bad_request("attenuation", e.to_string()))
}
