//! "Export scene TOML" and "export exercise TOML": what the page shows, as files that
//! `shadelab render` and `shadelab solve` read (by the library's writers, `Scene::to_toml`
//! and `exercise::export::point_exercise`).
//!
//! In: the view, its scene and prepared scene; for the exercise, the pixel's surface point.
//! Out: TOML text. The scene's mesh paths are those of the repository (`tests/meshes/…`,
//! `exercises/scenes/…`): save the file in the repository's root folder, or for an uploaded
//! mesh next to the OBJ file.

use super::ApiError;
use super::params::View;
use crate::exercise::export::{PointExercise, point_exercise};
use crate::render::{Prepared, viewer};
use crate::scene::Scene;
use glam::DVec3;

/// The scene TOML of a view.
pub fn scene_toml(view: &View, scene: &Scene) -> String {
    let header = format!(
        "Exported by `shadelab serve` (object {}). Render it with `shadelab render scene.toml`:\n\
         mesh paths are relative to this file, written for the repository's root folder\n\
         (an uploaded mesh: keep the OBJ file next to this one).",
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
    };
    point_exercise(&e).map_err(|e| ApiError::bad_request("attenuation", e.to_string()))
}
