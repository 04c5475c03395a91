//! The Phong illumination model, term by term.
//!
//! In: a surface point (position, normal `N`), the viewer (a direction `V` or the eye's
//! position), a [`Material`] and the [`Lighting`] (ambient `I_a`, the lights, the optional
//! transmitted intensity `I_t`, the specular rule).
//! Out: [`Terms`]: every term on its own, per channel and per light, with the quantities an
//! exercise asks for (normalized `N, L, V`, `N·L`, `R` or `H`, `V·R` or `N·H`).
//!
//! `I = I_a k_a + Σ_lights f_att · I_p [k_d (N·L) + k_s (V·R)^n] + I_t k_t`, per channel.
//!
//! The choices the lecture leaves open, decided once (see `docs/conventions.md`):
//! - every vector points away from the surface and is normalized before use; a zero-length
//!   or non-finite one is an [`Error`](crate::Error), never a NaN;
//! - **diffuse clamp**: `k_d max(0, N·L)`: a light behind the surface adds no diffuse;
//! - **zero-specular rule**: the specular term is 0 when `N·L ≤ 0` or `V·R ≤ 0` (Blinn:
//!   `N·H ≤ 0`), so there is no highlight from a light behind the surface and no `0^0`;
//! - `V·R` is capped at 1 before the power, so a rounding error above 1 cannot push the
//!   specular above `k_s I_p`;
//! - `n = 0` gives `(V·R)^0 = 1` wherever `V·R > 0`;
//! - colours are not clamped here (only at export).
//!
//! # The forms of the sum
//! The sum above is written here once, for f32 and f64 ([`evaluate`]); four more forms exist
//! because a caller needs less of it or needs it faster. Each is held equal to this one by a
//! named test:
//!
//! | form | where | why | held by |
//! |---|---|---|---|
//! | [`evaluate`] | `illum/terms.rs` | every term per light and channel, with `N, L, V, R`/`H` (the exercise solver, `eval`) | the lecture's exercise 1 and the properties in `tests/integration/illum.rs`, and `eval_json_agrees_with_an_independent_implementation_to_1e_9` there |
//! | [`shade`] | `illum/terms.rs` | only the total, without collecting the terms (the general kernel, the ray-cast reference) | `shade_equals_evaluate_total` (`tests/integration/illum.rs`): equal |
//! | `Specialized::shade` | `shading/kernel/specialized.rs` | the sum reduced to what the scene needs (no term, `L` or `V` computed that is constant or zero; `I_p k_d` folded per object), one type per plan (the renderer's per-point call) | `every_specialized_kernel_lights_a_point_as_illum_shade` (`shading/kernel/tests.rs`, random scenes and points) and `specialized_kernels_give_the_image_of_the_full_model` (`tests/integration/plan.rs`, whole images): equal as numbers |
//! | `Specialized::shade_lanes`, `shade_pair` | `shading/kernel/specialized.rs` | the same operations eight points at a time, so the compiler vectorizes them (Phong's per-pixel pass, flat's and Gouraud's points); two such batches a call, each step of both before the next, so their chains of divisions overlap (Phong's pass) | `eight_points_at_a_time_and_two_batches_a_call_are_lit_as_one_at_a_time_bit_for_bit` (`tests/integration/plan.rs`): equal to `Specialized::shade` bit for bit |
//! | the exercise kernel | `exercise/model.rs` | the sum under any course's conventions (unnormalized vectors, OpenGL's La/Ld/Ls, spots, two-sided, no N·L gate) with exact forms carried, and the mistakes a student makes switchable, to solve and to diagnose a wrong answer | `under_the_lecture_conventions_the_kernel_is_illums_evaluator` (`exercise/model.rs`, random points): within 1e-12 of [`evaluate`] under the lecture's conventions |
//!
//! A change to the sum is made here (`light_terms` and `total` in `terms.rs`), then in each
//! form; the tests above say where one was forgotten.

pub mod conventions;
mod light;
mod material;
pub mod report;
pub mod spec;
mod terms;

pub use conventions::{Conventions, FaceNormal, LightDirection, Normalize};
pub use light::{Attenuation, DistanceFrom, Incidence, Light, LightSource};
pub use material::Material;
pub use terms::{
    LightTerms, Lighting, SpecularModel, Terms, Viewer, diffuse_factor, evaluate, gated_specular_factor,
    half_vector, reflect, shade, specular_factor, specular_factors,
};
