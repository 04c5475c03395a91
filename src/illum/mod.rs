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
//!   or non-finite one is an [`Error`], never a NaN;
//! - **diffuse clamp**: `k_d max(0, N·L)`: a light behind the surface adds no diffuse;
//! - **zero-specular rule**: the specular term is 0 when `N·L ≤ 0` or `V·R ≤ 0` (Blinn:
//!   `N·H ≤ 0`), so there is no highlight from a light behind the surface and no `0^0`;
//! - `V·R` is capped at 1 before the power, so a rounding error above 1 cannot push the
//!   specular above `k_s I_p`;
//! - `n = 0` gives `(V·R)^0 = 1` wherever `V·R > 0`;
//! - colours are not clamped here (only at export).

mod light;
mod material;
pub mod report;
pub mod spec;
mod terms;

pub use light::{Attenuation, DistanceFrom, Incidence, Light, LightSource};
pub use material::Material;
pub use terms::{
    LightTerms, Lighting, SpecularModel, Terms, Viewer, diffuse_factor, evaluate, half_vector, reflect,
    shade, specular_factor,
};
