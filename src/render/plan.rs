//! The render plan: what a scene's lighting needs per pixel, derived once per draw.
//!
//! In: a [`Prepared`] scene. Out: a [`Plan`]: which terms of
//! `I = I_a k_a + Σ f_att I_p [k_d (N·L) + k_s (V·R)^n] + I_t k_t` are present, which inputs
//! are constant over the image (`L` for directional lights, `V` for a non-local viewer or an
//! orthographic camera), whether one channel suffices (every colour grey), and which kernel
//! the per-pixel code runs ([`Plan::kernel`], one of `shading::kernel`'s); the kernel's inputs
//! ([`kernel_inputs`]: lighting, materials, [`viewer`]).
//!
//! Invariant: a term left out is exactly zero for every pixel of the scene, so leaving it
//! out changes no pixel (adding `+0.0` is exact).

use super::prepare::Prepared;
use crate::illum::{Attenuation, LightSource, SpecularModel, Viewer};
use crate::math::{Real, Rgb, Vector3};
use crate::projection::Projection;
use crate::scene::ViewerKind;
use crate::shading::kernel::{KernelChoice, KernelInputs, KernelUser, Needs, run_with_kernel};
use std::fmt;

/// What the per-pixel lighting of one scene needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Plan {
    /// Some object has `I_a k_a ≠ 0`.
    pub ambient: bool,
    /// Some object has `k_s ≠ 0` (and there is a light).
    pub specular: bool,
    /// Some light has an attenuation rule.
    pub attenuation: bool,
    /// The lighting has `I_t` and some object `k_t ≠ 0`.
    pub transmission: bool,
    /// Every light is directional: `L` is one constant vector per light.
    pub constant_l: bool,
    /// The viewer is non-local or the camera orthographic: `V` is one constant vector.
    pub constant_v: bool,
    /// Every intensity and coefficient is grey: one channel is computed and copied.
    pub grey: bool,
    /// Blinn's half vector instead of Phong's `R`.
    pub blinn: bool,
    /// The lecture's rules for `N`: normalized before use, and no specular where `N·L ≤ 0`
    /// (a scene's `specular_gate = false` or `normalize = false` clears it).
    pub lecture_rules: bool,
    pub lights: usize,
}

/// Which per-pixel kernel a render runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PlanChoice {
    /// The kernel specialized to the scene's [`Plan`] (the default).
    #[default]
    Specialized,
    /// The general `illum::shade` at every point, whatever the scene (the reference the
    /// specialized kernels are tested and benchmarked against).
    Full,
}

impl Plan {
    /// The plan of a prepared scene.
    pub fn of(prepared: &Prepared) -> Plan {
        let lighting = &prepared.lighting;
        let materials = || prepared.objects.iter().map(|o| &o.material);
        let nonzero = |c: Rgb<f64>| !c.all(|v| v == 0.0);
        let lights = lighting.lights.len();
        let transmitted = lighting.transmitted.filter(|&t| nonzero(t));
        let grey_lights = lighting.lights.iter().all(|l| l.intensity().is_grey());
        let grey_materials = materials().all(|m| {
            m.ambient().is_grey()
                && m.diffuse().is_grey()
                && m.specular().is_grey()
                && m.transmission().is_grey()
        });
        Plan {
            ambient: materials().any(|m| nonzero(lighting.ambient.times(m.ambient()))),
            specular: lights > 0 && materials().any(|m| nonzero(m.specular())),
            attenuation: lighting
                .lights
                .iter()
                .any(|l| !matches!(l.attenuation(), Attenuation::None)),
            transmission: transmitted
                .is_some_and(|t| materials().any(|m| nonzero(t.times(m.transmission())))),
            constant_l: lighting
                .lights
                .iter()
                .all(|l| matches!(l.source(), LightSource::Directional { .. })),
            constant_v: constant_view(prepared),
            grey: lighting.ambient.is_grey()
                && grey_lights
                && grey_materials
                && lighting.transmitted.is_none_or(|t| t.is_grey()),
            blinn: lighting.specular_model == SpecularModel::Blinn,
            lecture_rules: lighting.specular_gate && lighting.normalize,
            lights,
        }
    }

    /// Whether the specialized kernels cover the scene; otherwise the general one runs.
    /// They leave out the rarer paths: attenuation, transmission, Blinn's half vector and
    /// the conventions that bend the lecture's rules for `N`.
    pub fn specializable(&self) -> bool {
        !(self.attenuation || self.transmission || self.blinn) && self.lecture_rules
    }

    /// The kernel this plan calls for: specialized to it unless `choice` is
    /// [`PlanChoice::Full`] or the plan is not [specializable](Plan::specializable).
    pub fn kernel(&self, choice: PlanChoice) -> KernelChoice {
        if choice == PlanChoice::Full || !self.specializable() {
            return KernelChoice::Full;
        }
        KernelChoice::Specialized(Needs {
            specular: self.specular,
            point_lights: !self.constant_l,
            local_viewer: !self.constant_v,
            grey: self.grey,
            ambient: self.ambient,
        })
    }
}

/// The viewer model of the renderer: a direction for a non-local viewer or an orthographic
/// camera, the eye's position otherwise.
pub fn viewer<T: Real>(prepared: &Prepared) -> Viewer<T> {
    let camera = &prepared.camera;
    if constant_view(prepared) {
        Viewer::Direction(T::Vec3::from_f64(camera.eye() - camera.target()))
    } else {
        Viewer::Position(T::Vec3::from_f64(camera.eye()))
    }
}

/// What the lighting kernels light the scene with: its lighting, each object's material, the
/// [`viewer`].
pub fn kernel_inputs(prepared: &Prepared) -> KernelInputs<'_> {
    KernelInputs {
        lighting: &prepared.lighting,
        materials: prepared.objects.iter().map(|o| o.material).collect(),
        viewer: viewer(prepared),
    }
}

/// Runs `user` with the kernel the plan calls for (or [`Full`](crate::shading::Full) when
/// `full`): [`run_with_kernel`] for a prepared scene.
pub fn with_kernel<T: Real, U: KernelUser<T>>(
    prepared: &Prepared,
    plan: &Plan,
    full: bool,
    user: U,
) -> U::Output {
    let choice = plan.kernel(if full {
        PlanChoice::Full
    } else {
        PlanChoice::Specialized
    });
    run_with_kernel::<T, U>(&kernel_inputs(prepared), choice, user)
}

/// `V` is constant for a non-local viewer and for an orthographic camera (its eye is at
/// infinity): the direction from the target to the eye.
pub(crate) fn constant_view(prepared: &Prepared) -> bool {
    prepared.viewer == ViewerKind::Infinite
        || matches!(prepared.camera.projection(), Projection::Orthographic { .. })
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let yes_no = |b: bool, yes: &str, no: &str| if b { yes.to_string() } else { no.to_string() };
        writeln!(f, "render plan")?;
        writeln!(
            f,
            "  ambient       {}",
            yes_no(
                self.ambient,
                "I_a k_a (constant per object)",
                "none (I_a k_a = 0)"
            )
        )?;
        writeln!(
            f,
            "  diffuse       {}",
            yes_no(self.lights > 0, "k_d max(0, N·L) per light", "none (no lights)")
        )?;
        let specular = if self.blinn {
            "k_s (N·H)^n per light (Blinn)"
        } else {
            "k_s (V·R)^n per light"
        };
        writeln!(
            f,
            "  specular      {}",
            yes_no(self.specular, specular, "none (every k_s = 0)")
        )?;
        writeln!(
            f,
            "  attenuation   {}",
            yes_no(self.attenuation, "f_att per light", "none")
        )?;
        writeln!(
            f,
            "  transmission  {}",
            yes_no(self.transmission, "I_t k_t", "none")
        )?;
        writeln!(
            f,
            "  L             {}",
            yes_no(
                self.constant_l,
                "constant (directional lights)",
                "per pixel (point lights)"
            )
        )?;
        let v = "constant (non-local viewer or orthographic camera)";
        writeln!(
            f,
            "  V             {}",
            yes_no(self.constant_v, v, "per pixel (local viewer)")
        )?;
        writeln!(
            f,
            "  channels      {}",
            yes_no(self.grey, "1 (every colour grey)", "3 (RGB)")
        )?;
        writeln!(f, "  lights        {}", self.lights)?;
        write!(
            f,
            "  kernel        {}",
            yes_no(
                self.specializable(),
                "specialized to this plan",
                "general (attenuation, transmission, Blinn or a convention)"
            )
        )
    }
}
