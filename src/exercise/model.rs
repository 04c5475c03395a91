//! The Phong model at one point of an exercise: the reference (illum's evaluator) and a
//! "student" kernel that can make the mistakes illum refuses to make.
//!
//! In: [`Givens`], a surface point and normal (as written), a [`Kernel`].
//! Out: illum's [`Terms`] (normalized vectors, dot products, `R`/`H`, each term, the total).
//!
//! Invariants: [`Kernel::Reference`] is exactly `illum::evaluate`; the student kernel with
//! [`StudentRules::FAITHFUL`] reproduces it (tested), so that a diagnosed mistake differs from
//! the reference only by the mistake. Givens a question does not need count as 0. The student
//! kernel is one of the forms of the Phong sum; [`crate::illum`] lists them and the test that
//! holds each equal to `illum`.

use crate::error::Error;
use crate::exercise::givens::{Givens, LightGiven, LightPlace, ViewerGiven};
use crate::illum::{
    Attenuation, Light, LightTerms, Lighting, Material, SpecularModel, Terms, Viewer, diffuse_factor,
    evaluate, half_vector, reflect,
};
use crate::math::{Rgb, normalize};
use glam::DVec3;

/// How the student kernel departs from the lecture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StudentRules {
    pub normalize_n: bool,
    pub normalize_l: bool,
    pub normalize_v: bool,
    /// `max(0, ·)` on the diffuse and the zero-specular rule.
    pub clamp: bool,
    /// A point light's position used as `L` (instead of `position − P`).
    pub light_position_as_direction: bool,
}

impl StudentRules {
    /// No mistake at all.
    pub const FAITHFUL: StudentRules = StudentRules {
        normalize_n: true,
        normalize_l: true,
        normalize_v: true,
        clamp: true,
        light_position_as_direction: false,
    };
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// `illum::evaluate`.
    Reference,
    Student(StudentRules),
}

fn grey_or_zero(c: Option<Rgb<f64>>) -> Rgb<f64> {
    c.unwrap_or_else(Rgb::zero)
}

fn attenuation(given: &LightGiven) -> Result<Attenuation<f64>, Error> {
    match given.attenuation {
        None => Ok(Attenuation::None),
        Some((k, from)) => Attenuation::lecture(k, from),
    }
}

fn light(given: &LightGiven) -> Result<Light<f64>, Error> {
    let light = match given.place {
        LightPlace::Direction(d) => Light::directional(d, given.intensity)?,
        LightPlace::Position(p) => Light::point(p, given.intensity)?,
    };
    light.with_attenuation(attenuation(given)?)
}

/// illum's lighting from the givens.
pub fn lighting(givens: &Givens) -> Result<Lighting<f64>, Error> {
    let lights = givens.lights.iter().map(light).collect::<Result<Vec<_>, _>>()?;
    let mut lighting = Lighting::new(grey_or_zero(givens.ambient_intensity), lights)?
        .with_specular_model(givens.specular_model);
    if let Some(it) = givens.transmitted_intensity {
        lighting = lighting.with_transmitted(it)?;
    }
    Ok(lighting)
}

/// illum's material from the givens.
pub fn material(givens: &Givens) -> Result<Material<f64>, Error> {
    Material::new(
        grey_or_zero(givens.k_a),
        grey_or_zero(givens.k_d),
        grey_or_zero(givens.k_s),
        givens.n.unwrap_or(0.0),
    )?
    .with_transmission(grey_or_zero(givens.k_t))
}

/// The viewer; a question that does not need one looks along the normal.
fn viewer(givens: &Givens, normal: DVec3) -> Viewer<f64> {
    match givens.viewer {
        Some(ViewerGiven::Camera(c)) => Viewer::Position(c),
        Some(ViewerGiven::Direction(d)) => Viewer::Direction(d),
        None => Viewer::Direction(normal),
    }
}

/// Every term at `position` with the surface normal `normal` (as written).
pub fn terms(givens: &Givens, position: DVec3, normal: DVec3, kernel: Kernel) -> Result<Terms<f64>, Error> {
    let (lighting, material) = (lighting(givens)?, material(givens)?);
    match kernel {
        Kernel::Reference => evaluate(&lighting, &material, position, normal, &viewer(givens, normal)),
        Kernel::Student(rules) => {
            let student = Student {
                givens,
                material: &material,
                rules,
                position,
            };
            student.terms(&lighting, normal)
        }
    }
}

struct Student<'a> {
    givens: &'a Givens,
    material: &'a Material<f64>,
    rules: StudentRules,
    position: DVec3,
}

fn maybe_normalize(v: DVec3, normalized: bool, field: &str) -> Result<DVec3, Error> {
    if normalized { normalize(v, field) } else { Ok(v) }
}

impl Student<'_> {
    /// `V` as the student uses it, and the eye distance.
    fn view(&self, normal: DVec3) -> Result<(DVec3, Option<f64>), Error> {
        let (raw, distance) = match self.givens.viewer {
            Some(ViewerGiven::Camera(c)) => (c - self.position, Some((c - self.position).length())),
            Some(ViewerGiven::Direction(d)) => (d, None),
            None => (normal, None),
        };
        Ok((maybe_normalize(raw, self.rules.normalize_v, "V")?, distance))
    }

    fn light(
        &self,
        given: &LightGiven,
        n: DVec3,
        v: DVec3,
        eye: Option<f64>,
    ) -> Result<LightTerms<f64>, Error> {
        let (raw, distance) = match given.place {
            LightPlace::Direction(d) => (d, None),
            LightPlace::Position(q) if self.rules.light_position_as_direction => {
                (q, Some((q - self.position).length()))
            }
            LightPlace::Position(q) => (q - self.position, Some((q - self.position).length())),
        };
        let l = maybe_normalize(raw, self.rules.normalize_l, "L")?;
        let n_dot_l = n.dot(l);
        let (reflection, cos_alpha) = match self.givens.specular_model {
            // R = 2(N·L)N − L; cos α = V·R
            SpecularModel::Phong => (reflect(n, l), v.dot(reflect(n, l))),
            // H = normalize(L + V); cos α = N·H
            SpecularModel::Blinn => {
                let h = half_vector(l, v).unwrap_or(DVec3::ZERO);
                (h, n.dot(h))
            }
        };
        let f_att = attenuation(given)?
            .factor(distance, eye)
            .ok_or_else(|| Error::input("attenuation", "attenuation by the eye distance needs a camera"))?;
        let shininess = self.material.shininess();
        // A student does not cap cos α at 1 (illum's guard against rounding), so an
        // unnormalized V or L shows in full; the zero-specular rule is kept.
        let (diffuse, specular) = if self.rules.clamp {
            // the zero-specular rule: 0 when N·L ≤ 0 or cos α ≤ 0
            let lit = n_dot_l > 0.0 && cos_alpha > 0.0;
            (
                diffuse_factor(n_dot_l),
                if lit { cos_alpha.powf(shininess) } else { 0.0 },
            )
        } else {
            (n_dot_l, cos_alpha.powf(shininess))
        };
        let ip = given.intensity.scale(f_att);
        Ok(LightTerms {
            l,
            distance,
            n_dot_l,
            reflection,
            cos_alpha,
            attenuation: f_att,
            // f_att I_p k_d (N·L)
            diffuse: ip.times(self.material.diffuse()).scale(diffuse),
            // f_att I_p k_s (cos α)^n
            specular: ip.times(self.material.specular()).scale(specular),
        })
    }

    fn terms(&self, lighting: &Lighting<f64>, normal: DVec3) -> Result<Terms<f64>, Error> {
        let n = maybe_normalize(normal, self.rules.normalize_n, "N")?;
        let (v, eye_distance) = self.view(normal)?;
        let lights = self
            .givens
            .lights
            .iter()
            .map(|l| self.light(l, n, v, eye_distance))
            .collect::<Result<Vec<_>, _>>()?;
        let ambient = lighting.ambient.times(self.material.ambient());
        let diffuse = lights.iter().fold(Rgb::zero(), |s, t| s.plus(t.diffuse));
        let specular = lights.iter().fold(Rgb::zero(), |s, t| s.plus(t.specular));
        let transmitted = lighting
            .transmitted
            .map_or(Rgb::zero(), |it| it.times(self.material.transmission()));
        Ok(Terms {
            n,
            v,
            eye_distance,
            ambient,
            diffuse,
            specular,
            transmitted,
            total: ambient.plus(diffuse).plus(specular).plus(transmitted),
            lights,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::illum::DistanceFrom;
    use proptest::prelude::*;

    fn givens(n: DVec3, l: DVec3, camera: DVec3, blinn: bool, point: bool) -> Givens {
        Givens {
            position: DVec3::new(0.1, -0.2, 0.3),
            normal: Some(n),
            viewer: Some(ViewerGiven::Camera(camera)),
            ambient_intensity: Some(Rgb::grey(0.2)),
            k_a: Some(Rgb::new(0.1, 0.2, 0.3)),
            k_d: Some(Rgb::new(0.7, 0.5, 0.3)),
            k_s: Some(Rgb::grey(0.5)),
            n: Some(7.0),
            transmitted_intensity: None,
            k_t: None,
            specular_model: if blinn {
                SpecularModel::Blinn
            } else {
                SpecularModel::Phong
            },
            lights: vec![LightGiven {
                place: if point {
                    LightPlace::Position(l)
                } else {
                    LightPlace::Direction(l)
                },
                intensity: Rgb::new(1.0, 0.8, 0.6),
                attenuation: point.then_some((1.0, DistanceFrom::Light)),
            }],
            vertices: Vec::new(),
            polygon: None,
            point: None,
        }
    }

    fn vec3() -> impl Strategy<Value = DVec3> {
        proptest::array::uniform3(-3.0f64..3.0).prop_map(DVec3::from_array)
    }

    proptest! {
        #![proptest_config(crate::testing::config(64))]
        #[test]
        fn the_faithful_student_kernel_reproduces_illum(
            n in vec3(), l in vec3(), camera in vec3(), blinn in any::<bool>(), point in any::<bool>()
        ) {
            let g = givens(n, l, camera, blinn, point);
            let reference = terms(&g, g.position, n, Kernel::Reference);
            let student = terms(&g, g.position, n, Kernel::Student(StudentRules::FAITHFUL));
            match (reference, student) {
                (Ok(a), Ok(b)) => {
                    let d = |x: Rgb<f64>, y: Rgb<f64>| (0..3).map(|i| (x.channels()[i] - y.channels()[i]).abs()).fold(0.0, f64::max);
                    prop_assert!(d(a.total, b.total) < 1e-12, "{:?} vs {:?}", a.total, b.total);
                    prop_assert!((a.lights[0].cos_alpha - b.lights[0].cos_alpha).abs() < 1e-12);
                }
                (Err(_), Err(_)) => {}
                (a, b) => prop_assert!(false, "one failed: {a:?} / {b:?}"),
            }
        }
    }
}
