//! `GET /api/polar`: intensity against the view angle for the view's material, the polar
//! diagram of TUM's Phong applet, every value from `illum::evaluate`.
//!
//! In: the view's first material, ambient `I_a` and specular model, and `incidence` θ (the
//! light's angle from the normal, degrees). Out: JSON with, for view angles φ from −90° to
//! 90° in steps of [`STEP_DEGREES`] (in the plane of incidence, φ > 0 on the mirror side),
//! the luminance of the ambient, diffuse, specular and total terms for a white directional
//! light of `I_p = 1`, `N = (0, 1, 0)`, `L = (−sin θ, cos θ, 0)`, `V = (sin φ, cos φ, 0)`.
//! Diffuse does not depend on V, so it draws a half circle; the specular lobe peaks at the
//! mirror angle φ = θ (Phong) and narrows as `n` grows.

use super::ApiError;
use crate::analysis::luminance;
use crate::illum::{Light, Lighting, Material, SpecularModel, Viewer, evaluate};
use crate::math::Rgb;
use glam::DVec3;
use serde::Serialize;

/// Degrees between samples.
pub const STEP_DEGREES: f64 = 1.0;

#[derive(Clone, Debug, Serialize)]
pub struct Polar {
    pub incidence: f64,
    pub specular_model: SpecularModel,
    /// φ in degrees.
    pub angles: Vec<f64>,
    pub ambient: Vec<f64>,
    pub diffuse: Vec<f64>,
    pub specular: Vec<f64>,
    pub total: Vec<f64>,
}

pub fn polar(
    material: &Material<f64>,
    ambient: Rgb<f64>,
    model: SpecularModel,
    incidence: f64,
) -> Result<Polar, ApiError> {
    let failed = |e: crate::Error| ApiError::bad_request("incidence", e.to_string());
    let theta = incidence.to_radians();
    let light =
        Light::directional(DVec3::new(-theta.sin(), theta.cos(), 0.0), Rgb::grey(1.0)).map_err(failed)?;
    let lighting = Lighting::new(ambient, vec![light])
        .map_err(failed)?
        .with_specular_model(model);
    let steps = (180.0 / STEP_DEGREES).round() as usize;
    let mut out = Polar {
        incidence,
        specular_model: model,
        angles: Vec::with_capacity(steps + 1),
        ambient: Vec::new(),
        diffuse: Vec::new(),
        specular: Vec::new(),
        total: Vec::new(),
    };
    for i in 0..=steps {
        let phi = -90.0 + i as f64 * STEP_DEGREES;
        let v = DVec3::new(phi.to_radians().sin(), phi.to_radians().cos(), 0.0);
        let t =
            evaluate(&lighting, material, DVec3::ZERO, DVec3::Y, &Viewer::Direction(v)).map_err(failed)?;
        out.angles.push(phi);
        out.ambient.push(luminance(t.ambient));
        out.diffuse.push(luminance(t.diffuse));
        out.specular.push(luminance(t.specular));
        out.total.push(luminance(t.total));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_specular_lobe_peaks_at_the_mirror_angle_and_diffuse_is_flat() {
        let m = Material::new(Rgb::grey(0.1), Rgb::grey(0.6), Rgb::grey(0.4), 20.0).unwrap();
        let p = polar(&m, Rgb::grey(1.0), SpecularModel::Phong, 30.0).unwrap();
        let peak = p
            .specular
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert_eq!(p.angles[peak], 30.0);
        assert!(
            (p.specular[peak] - 0.4).abs() < 1e-12,
            "k_s I_p at the mirror angle"
        );
        let d0 = p.diffuse[0];
        assert!(p.diffuse.iter().all(|d| (d - d0).abs() < 1e-12));
        assert!((d0 - 0.6 * 30f64.to_radians().cos()).abs() < 1e-12);
    }
}
