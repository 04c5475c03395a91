//! The Phong model at one point of an exercise, as the question's conventions say: the
//! lecture's, a textbook's, OpenGL's fixed-function lighting, a course autograder's.
//!
//! In: [`Givens`] (lights with `I_p` or per-term La/Ld/Ls, attenuation, spots, shadows), a
//! [`Surface`] (the point, its normal as written, its material), and [`Rules`] (the
//! [`Conventions`], plus the one misreading that is not a convention).
//! Out: [`Terms`]: `N`, `V` as used, each light's `L`, `N·L`, `R` or `H`, `cos α`, `f_att`,
//! spot factor and terms, the sums and the total, every number with its exact form.
//!
//! `I = I_a k_a + Σ f_att spot (La k_a + Ld k_d max(0, N·L) + Ls k_s max(0, cos α)^n)`
//! `+ I_t k_t`, where `I_p` stands for `Ld = Ls = I_p`, `La = 0` (the lecture's model).
//!
//! Each convention is consulted at one place: `normalize` where N, V, L and H are formed,
//! `two_sided` where N meets V, `light_direction` where a direction becomes L,
//! `specular_gate` and `diffuse_clamp` in the two factors. (`clamp` and `face_normal` act on
//! whole colours and polygons: `solve.rs`.)
//!
//! Invariant: under [`Conventions::LECTURE`] with the lecture's lights this is
//! `illum::evaluate` (tested below), so an exercise's numbers are the renderer's numbers.
//! This kernel is one of the forms of the Phong sum; [`crate::illum`] lists them and the test
//! that holds each equal to `illum`.

use crate::error::Error;
use crate::exact::{Num, Triple};
use crate::exercise::givens::{Falloff, Givens, LightGiven, LightPlace, ViewerGiven};
use crate::illum::{Conventions, DistanceFrom, LightDirection, SpecularModel};

/// How a computation departs from the lecture: the conventions, and a point light's
/// position used as its direction (a mistake only).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rules {
    pub conventions: Conventions,
    pub light_position_as_direction: bool,
}

impl Rules {
    pub fn following(conventions: Conventions) -> Rules {
        Rules {
            conventions,
            light_position_as_direction: false,
        }
    }
}

/// The point being lit: where, its normal as written, its material there.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    pub position: Triple,
    pub normal: Triple,
    pub k_a: Triple,
    pub k_d: Triple,
    pub k_s: Triple,
    pub n: Num,
    pub k_t: Triple,
}

impl Surface {
    /// The file's material at `position` (a given the question does not need counts as 0).
    pub fn of(givens: &Givens, position: Triple, normal: Triple) -> Surface {
        let or_zero = |c: &Option<Triple>| c.clone().unwrap_or_else(Triple::zero);
        Surface {
            position,
            normal,
            k_a: or_zero(&givens.k_a),
            k_d: or_zero(&givens.k_d),
            k_s: or_zero(&givens.k_s),
            n: givens.n.clone().unwrap_or_else(Num::zero),
            k_t: or_zero(&givens.k_t),
        }
    }
}

/// One light's contribution.
#[derive(Clone, Debug, PartialEq)]
pub struct LightTerms {
    /// `L` as used (normalized unless the conventions say otherwise).
    pub l: Triple,
    /// The light–surface distance (point lights).
    pub distance: Option<Num>,
    pub n_dot_l: Num,
    /// `R = 2(N·L)N − L` (Phong) or `H` (Blinn; zero when `L = −V`).
    pub reflection: Triple,
    /// `V·R` (Phong) or `N·H` (Blinn), before the clamp (capped at 1 when all is normalized).
    pub cos_alpha: Num,
    pub attenuation: Num,
    /// The spot factor (1 without a spot).
    pub spot: Num,
    /// Whether the zero-specular rule (or the gate) zeroed the specular term.
    pub gated: bool,
    pub in_shadow: bool,
    /// `f_att spot La k_a`.
    pub ambient: Triple,
    /// `f_att spot Ld k_d max(0, N·L)`.
    pub diffuse: Triple,
    /// `f_att spot Ls k_s (cos α)^n`.
    pub specular: Triple,
}

/// Every term at the point.
#[derive(Clone, Debug, PartialEq)]
pub struct Terms {
    /// `N` as used (normalized, and flipped when two-sided lighting flipped it).
    pub n: Triple,
    pub v: Triple,
    pub eye_distance: Option<Num>,
    /// Two-sided lighting turned `N` towards the viewer.
    pub flipped: bool,
    /// `I_a k_a` plus every light's ambient term.
    pub ambient: Triple,
    pub diffuse: Triple,
    pub specular: Triple,
    pub transmitted: Triple,
    pub total: Triple,
    pub lights: Vec<LightTerms>,
}

fn use_as(v: Triple, normalized: bool, what: &str) -> Result<Triple, Error> {
    if !normalized {
        return Ok(v);
    }
    v.normalize()
        .ok_or_else(|| Error::input(what, "has no direction (a zero vector)"))
}

/// `R = 2(N·L)N − L`.
pub fn reflect(n: &Triple, l: &Triple) -> Triple {
    n.scale(&(Num::integer(2) * n.dot(l))).sub(l)
}

/// `H = L + V`, normalized when `normalized`; `None` when `L = −V`.
pub fn half_vector(l: &Triple, v: &Triple, normalized: bool) -> Option<Triple> {
    let sum = l.add(v);
    if sum.to_dvec3() == glam::DVec3::ZERO {
        return None;
    }
    if normalized { sum.normalize() } else { Some(sum) }
}

/// `f_att`; `None` when the distance it needs is unknown.
fn falloff(rule: &Option<Falloff>, light: Option<&Num>, eye: Option<&Num>) -> Option<Num> {
    let one = Num::one();
    Some(match rule {
        None => one,
        // f_att = 1/(s + k)
        Some(Falloff::Lecture { k, from }) => {
            let s = match from {
                DistanceFrom::Light => light?,
                DistanceFrom::Eye => eye?,
            };
            one / (s + k)
        }
        // f_att = 1/(c1 + c2 d + c3 d²)
        Some(Falloff::Gl {
            constant,
            linear,
            quadratic,
        }) => {
            let d = light?;
            one / (constant + linear * d + quadratic * d * d)
        }
    })
}

struct Kernel<'a> {
    givens: &'a Givens,
    surface: &'a Surface,
    rules: &'a Rules,
}

impl Kernel<'_> {
    fn conventions(&self) -> &Conventions {
        &self.rules.conventions
    }

    /// `V` as used, and the eye distance.
    fn view(&self) -> Result<(Triple, Option<Num>), Error> {
        let p = &self.surface.position;
        let (raw, distance) = match &self.givens.viewer {
            Some(ViewerGiven::Camera(c)) => {
                let d = c.sub(p);
                let length = d.length();
                (d, Some(length))
            }
            Some(ViewerGiven::Direction(d)) => (d.clone(), None),
            None => (self.surface.normal.clone(), None),
        };
        let v = use_as(
            raw,
            self.conventions().normalize.v,
            "V (the eye is on the surface point)",
        )?;
        Ok((v, distance))
    }

    /// The spot factor: `max(0, −L̂·D̂)^e` inside the cone, 0 outside, 1 without a cone.
    fn spot(&self, light: &LightGiven, l: &Triple) -> Num {
        let Some(spot) = &light.spot else {
            return Num::one();
        };
        if (spot.cutoff.value - std::f64::consts::PI).abs() <= 1e-9 {
            return Num::one();
        }
        let (Some(unit_l), Some(d)) = (l.normalize(), spot.direction.normalize()) else {
            return Num::zero();
        };
        let c = -unit_l.dot(&d);
        let cos_cutoff = spot.cutoff.apply(f64::cos, |e| e.cos());
        if c.value >= cos_cutoff.value {
            c.max(&Num::zero()).powf(&spot.exponent)
        } else {
            Num::zero()
        }
    }

    fn light(
        &self,
        light: &LightGiven,
        n: &Triple,
        v: &Triple,
        eye: Option<&Num>,
    ) -> Result<LightTerms, Error> {
        let c = self.conventions();
        let p = &self.surface.position;
        let (raw, distance) = match &light.place {
            LightPlace::Direction(d) => match c.light_direction {
                LightDirection::ToLight => (d.clone(), None),
                LightDirection::FromLight => (d.neg(), None),
            },
            LightPlace::Position(q) => {
                let to_light = q.sub(p);
                let distance = Some(to_light.length());
                if self.rules.light_position_as_direction {
                    (q.clone(), distance)
                } else {
                    (to_light, distance)
                }
            }
        };
        let l = use_as(
            raw,
            c.normalize.l,
            "L (the point light sits on the surface point)",
        )?;
        let n_dot_l = n.dot(&l);
        let (reflection, cos_alpha) = match self.givens.specular_model {
            // R = 2(N·L)N − L; cos α = V·R
            SpecularModel::Phong => {
                let r = reflect(n, &l);
                let cos = v.dot(&r);
                (r, cos)
            }
            // H = normalize(L + V); cos α = N·H
            SpecularModel::Blinn => match half_vector(&l, v, c.normalize.h) {
                Some(h) => {
                    let cos = n.dot(&h);
                    (h, cos)
                }
                None => (Triple::zero(), Num::zero()),
            },
        };
        // the cap guards a rounding error above 1; with unnormalized vectors cos α is what it is
        let cos_alpha = if c.normalize.all() {
            cos_alpha.min(&Num::one())
        } else {
            cos_alpha
        };
        let attenuation = falloff(&light.attenuation, distance.as_ref(), eye)
            .ok_or_else(|| Error::input("attenuation", "attenuation by the eye distance needs a camera"))?;
        let spot = self.spot(light, &l);
        let (diffuse_factor, specular_factor, gated) = self.factors(&n_dot_l, &cos_alpha);
        let (diffuse_factor, specular_factor) = if light.in_shadow {
            (Num::zero(), Num::zero())
        } else {
            (diffuse_factor, specular_factor)
        };
        let strength = if light.spot.is_some() {
            &attenuation * &spot
        } else {
            attenuation.clone()
        };
        let s = self.surface;
        let i = &light.intensity;
        Ok(LightTerms {
            // f_att spot La k_a
            ambient: i.ambient.scale(&strength).times(&s.k_a),
            // f_att spot Ld k_d max(0, N·L)
            diffuse: i.diffuse.scale(&strength).times(&s.k_d).scale(&diffuse_factor),
            // f_att spot Ls k_s (cos α)^n
            specular: i.specular.scale(&strength).times(&s.k_s).scale(&specular_factor),
            l,
            distance,
            n_dot_l,
            reflection,
            cos_alpha,
            attenuation,
            spot,
            gated,
            in_shadow: light.in_shadow,
        })
    }

    /// `(max(0, N·L), (cos α)^n or 0, gated)`.
    fn factors(&self, n_dot_l: &Num, cos_alpha: &Num) -> (Num, Num, bool) {
        let c = self.conventions();
        let n = &self.surface.n;
        if !c.diffuse_clamp {
            return (n_dot_l.clone(), cos_alpha.specular_power(n), false);
        }
        // the zero-specular rule: 0 when cos α ≤ 0, and (gated) when N·L ≤ 0
        let gated = cos_alpha.value <= 0.0 || (c.specular_gate && n_dot_l.value <= 0.0);
        let specular = if gated {
            Num::zero()
        } else {
            cos_alpha.specular_power(n)
        };
        (n_dot_l.max(&Num::zero()), specular, gated)
    }

    fn terms(&self) -> Result<Terms, Error> {
        let c = self.conventions();
        let (v, eye_distance) = self.view()?;
        let n = use_as(self.surface.normal.clone(), c.normalize.n, "N")?;
        // two-sided lighting: N turned towards the viewer
        let flipped = c.two_sided && n.dot(&v).value < 0.0;
        let n = if flipped { n.neg() } else { n };
        let lights = self
            .givens
            .lights
            .iter()
            .map(|l| self.light(l, &n, &v, eye_distance.as_ref()))
            .collect::<Result<Vec<_>, _>>()?;
        let s = self.surface;
        let or_zero = |c: &Option<Triple>| c.clone().unwrap_or_else(Triple::zero);
        let sum =
            |term: fn(&LightTerms) -> &Triple| lights.iter().fold(Triple::zero(), |a, t| a.add(term(t)));
        // I_a k_a + Σ f_att spot La k_a
        let ambient = or_zero(&self.givens.ambient_intensity)
            .times(&s.k_a)
            .add(&sum(|t| &t.ambient));
        let (diffuse, specular) = (sum(|t| &t.diffuse), sum(|t| &t.specular));
        let transmitted = or_zero(&self.givens.transmitted_intensity).times(&s.k_t);
        Ok(Terms {
            total: ambient.add(&diffuse).add(&specular).add(&transmitted),
            n,
            v,
            eye_distance,
            flipped,
            ambient,
            diffuse,
            specular,
            transmitted,
            lights,
        })
    }
}

/// Every term at `surface`, following `rules`.
pub fn terms(givens: &Givens, surface: &Surface, rules: &Rules) -> Result<Terms, Error> {
    Kernel {
        givens,
        surface,
        rules,
    }
    .terms()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::givens::Intensities;
    use crate::illum::{Attenuation, Light, Lighting, Material, Viewer, evaluate};
    use crate::math::Rgb;
    use glam::DVec3;
    use proptest::prelude::*;

    fn t(v: DVec3) -> Triple {
        Triple::inexact(v)
    }

    fn rgb(c: Rgb<f64>) -> Triple {
        Triple::inexact(DVec3::from_array(c.channels()))
    }

    struct Case {
        n: DVec3,
        l: DVec3,
        camera: DVec3,
        blinn: bool,
        point: bool,
    }

    fn givens(c: &Case) -> Givens {
        Givens {
            position: t(DVec3::new(0.1, -0.2, 0.3)),
            normal: Some(t(c.n)),
            viewer: Some(ViewerGiven::Camera(t(c.camera))),
            ambient_intensity: Some(rgb(Rgb::grey(0.2))),
            k_a: Some(rgb(Rgb::new(0.1, 0.2, 0.3))),
            k_d: Some(rgb(Rgb::new(0.7, 0.5, 0.3))),
            k_s: Some(rgb(Rgb::grey(0.5))),
            n: Some(Num::inexact(7.0)),
            transmitted_intensity: None,
            k_t: None,
            specular_model: if c.blinn {
                SpecularModel::Blinn
            } else {
                SpecularModel::Phong
            },
            lights: vec![LightGiven {
                place: if c.point {
                    LightPlace::Position(t(c.l))
                } else {
                    LightPlace::Direction(t(c.l))
                },
                intensity: Intensities {
                    ambient: Triple::zero(),
                    diffuse: rgb(Rgb::new(1.0, 0.8, 0.6)),
                    specular: rgb(Rgb::new(1.0, 0.8, 0.6)),
                    single: true,
                },
                attenuation: c.point.then(|| Falloff::Lecture {
                    k: Num::one(),
                    from: DistanceFrom::Light,
                }),
                spot: None,
                in_shadow: false,
            }],
            vertices: Vec::new(),
            polygon: None,
            point: None,
            model: None,
        }
    }

    /// The same case through illum's evaluator.
    fn illum_total(c: &Case) -> Result<Rgb<f64>, Error> {
        let light = if c.point {
            Light::point(c.l, Rgb::new(1.0, 0.8, 0.6))?
                .with_attenuation(Attenuation::lecture(1.0, DistanceFrom::Light)?)?
        } else {
            Light::directional(c.l, Rgb::new(1.0, 0.8, 0.6))?
        };
        let model = if c.blinn {
            SpecularModel::Blinn
        } else {
            SpecularModel::Phong
        };
        let lighting = Lighting::new(Rgb::grey(0.2), vec![light])?.with_specular_model(model);
        let material = Material::new(
            Rgb::new(0.1, 0.2, 0.3),
            Rgb::new(0.7, 0.5, 0.3),
            Rgb::grey(0.5),
            7.0,
        )?;
        let p = DVec3::new(0.1, -0.2, 0.3);
        Ok(evaluate(&lighting, &material, p, c.n, &Viewer::Position(c.camera))?.total)
    }

    fn vec3() -> impl Strategy<Value = DVec3> {
        proptest::array::uniform3(-3.0f64..3.0).prop_map(DVec3::from_array)
    }

    proptest! {
        #![proptest_config(crate::testing::config(64))]
        #[test]
        fn under_the_lecture_conventions_the_kernel_is_illums_evaluator(
            n in vec3(), l in vec3(), camera in vec3(), blinn in any::<bool>(), point in any::<bool>()
        ) {
            let case = Case { n, l, camera, blinn, point };
            let g = givens(&case);
            let surface = Surface::of(&g, g.position.clone(), t(n));
            let ours = terms(&g, &surface, &Rules::following(Conventions::LECTURE));
            match (illum_total(&case), ours) {
                (Ok(a), Ok(b)) => {
                    let d = (DVec3::from_array(a.channels()) - b.total.to_dvec3()).abs().max_element();
                    prop_assert!(d < 1e-12, "{a:?} vs {:?}", b.total);
                }
                (Err(_), Err(_)) => {}
                (a, b) => prop_assert!(false, "one failed: {a:?} / {b:?}"),
            }
        }
    }

    proptest! {
        #![proptest_config(crate::testing::config(500))]
        #[test]
        fn the_solvers_specular_power_is_illums_bit_for_bit(
            cos_alpha in prop_oneof![f64::MIN_POSITIVE..=1.0, Just(1.0)],
            n in prop_oneof![0.0f64..300.0, (0_u32..300).prop_map(f64::from)],
        ) {
            let ours = Num::inexact(cos_alpha).specular_power(&Num::inexact(n)).value;
            let illum = crate::illum::specular_factor(1.0, cos_alpha, n);
            prop_assert_eq!(ours.to_bits(), illum.to_bits(), "{}^{}", cos_alpha, n);
        }
    }

    #[test]
    fn a_spot_lights_inside_its_cone_and_not_outside() {
        let mut g = givens(&Case {
            n: DVec3::Y,
            l: DVec3::new(0.0, 2.0, 0.0),
            camera: DVec3::new(0.0, 3.0, 0.0),
            blinn: false,
            point: true,
        });
        g.position = Triple::zero();
        g.lights[0].attenuation = None;
        g.lights[0].spot = Some(crate::exercise::givens::Spot {
            direction: t(DVec3::new(0.0, -1.0, 0.0)),
            cutoff: Num::inexact(30f64.to_radians()),
            exponent: Num::inexact(2.0),
        });
        let at = |x: f64| {
            let s = Surface::of(&g, t(DVec3::new(x, 0.0, 0.0)), t(DVec3::Y));
            terms(&g, &s, &Rules::following(Conventions::LECTURE))
                .unwrap()
                .lights[0]
                .spot
                .value
        };
        assert_eq!(at(0.0), 1.0);
        // 2 tan 20° off the axis: inside (cos 20°)²; 2 tan 40°: outside
        assert!((at(2.0 * 20f64.to_radians().tan()) - 20f64.to_radians().cos().powi(2)).abs() < 1e-12);
        assert_eq!(at(2.0 * 40f64.to_radians().tan()), 0.0);
    }
}
