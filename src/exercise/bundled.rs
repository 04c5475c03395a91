//! The exercises shipped in `exercises/`, embedded so the main job runs from any directory.
//!
//! In: nothing. Out: [`BUNDLED`] (path, text) pairs and [`all`], every one parsed.
//! Invariant: every bundled exercise parses and solves (tested).

use crate::error::Error;
use crate::exercise::question::Exercise;
use crate::exercise::source::Source;

/// `(path, text)` of each bundled exercise, in the order the summary prints them.
pub const BUNDLED: [(&str, &str); 18] = [
    (
        "exercises/exercise1.toml",
        include_str!("../../exercises/exercise1.toml"),
    ),
    (
        "exercises/several_lights.toml",
        include_str!("../../exercises/several_lights.toml"),
    ),
    (
        "exercises/rgb_channels.toml",
        include_str!("../../exercises/rgb_channels.toml"),
    ),
    (
        "exercises/attenuation.toml",
        include_str!("../../exercises/attenuation.toml"),
    ),
    (
        "exercises/ambient_only.toml",
        include_str!("../../exercises/ambient_only.toml"),
    ),
    (
        "exercises/phong_vs_blinn.toml",
        include_str!("../../exercises/phong_vs_blinn.toml"),
    ),
    (
        "exercises/behind_and_grazing.toml",
        include_str!("../../exercises/behind_and_grazing.toml"),
    ),
    (
        "exercises/vertex_normal.toml",
        include_str!("../../exercises/vertex_normal.toml"),
    ),
    (
        "exercises/triangle_shading.toml",
        include_str!("../../exercises/triangle_shading.toml"),
    ),
    (
        "exercises/flat_shading.toml",
        include_str!("../../exercises/flat_shading.toml"),
    ),
    (
        "exercises/textbook_unnormalized.toml",
        include_str!("../../exercises/textbook_unnormalized.toml"),
    ),
    (
        "exercises/opengl_lighting.toml",
        include_str!("../../exercises/opengl_lighting.toml"),
    ),
    (
        "exercises/autograder_blinn_phong.toml",
        include_str!("../../exercises/autograder_blinn_phong.toml"),
    ),
    (
        "exercises/two_sided.toml",
        include_str!("../../exercises/two_sided.toml"),
    ),
    (
        "exercises/clamped_colour.toml",
        include_str!("../../exercises/clamped_colour.toml"),
    ),
    (
        "exercises/transformed_normal.toml",
        include_str!("../../exercises/transformed_normal.toml"),
    ),
    (
        "exercises/per_vertex_colours.toml",
        include_str!("../../exercises/per_vertex_colours.toml"),
    ),
    (
        "exercises/variants/exercise1_variants.toml",
        include_str!("../../exercises/variants/exercise1_variants.toml"),
    ),
];

/// Every bundled exercise, parsed.
pub fn all() -> Result<Vec<Exercise>, Error> {
    BUNDLED
        .iter()
        .map(|(path, text)| Exercise::parse(Source::new(*path, *text)))
        .collect()
}
