//! An exercise written from a surface point: what a teacher set up (in `shadelab serve`, or
//! anywhere the library has a point, its normal, a viewer, a material and lights) turned
//! into an exercise file that `shadelab solve` and `check` read.
//!
//! In: a [`PointExercise`]. Out: exercise TOML (the format of `exercises/README.md`): the
//! givens, and the questions the lecture asks at a point: `N·L` and `V·R` (Blinn: `N·H`) per
//! light, each light's diffuse and specular term, the ambient term, the sums and the total,
//! each with its `expected` value from `illum::evaluate` (so `solve` confirms it).
//! Numbers are written in Rust's shortest round-trip form, so the solver reads the same bits.
//!
//! Invariant: only what the format can say is written; a rule it has no key for (polynomial
//! attenuation) is an error naming the light, never silently dropped.

use crate::error::Error;
use crate::illum::{Attenuation, LightSource, Lighting, Material, SpecularModel, Viewer, evaluate};
use crate::math::Rgb;
use glam::DVec3;
use std::fmt::Write;

/// A surface point and everything lighting it.
#[derive(Clone, Debug)]
pub struct PointExercise<'a> {
    pub title: String,
    /// Where the exercise comes from (written as `source`).
    pub source: String,
    /// Printed with the solution: the assumptions.
    pub note: String,
    pub position: DVec3,
    /// The surface normal (any length: normalized by the solver).
    pub normal: DVec3,
    pub viewer: Viewer<f64>,
    pub material: Material<f64>,
    pub lighting: &'a Lighting<f64>,
    /// Each light's direction or position as the user wrote it (`x, y, z`, numbers as
    /// expressions), one per light, or empty: then the lights' stored values are written (a
    /// direction is stored normalized, and the solver normalizes it again, which may move
    /// its last bit).
    pub places: Vec<String>,
}

fn number(v: f64) -> String {
    format!("{v:?}")
}

fn vector(v: DVec3) -> String {
    format!("\"{}, {}, {}\"", number(v.x), number(v.y), number(v.z))
}

fn colour(c: Rgb<f64>) -> String {
    if c.is_grey() {
        number(c.r)
    } else {
        format!("\"{}, {}, {}\"", number(c.r), number(c.g), number(c.b))
    }
}

fn string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

/// The exercise as TOML.
pub fn point_exercise(e: &PointExercise<'_>) -> crate::Result<String> {
    let terms = evaluate(e.lighting, &e.material, e.position, e.normal, &e.viewer)?;
    let mut out = String::new();
    let _ = writeln!(out, "title = {}", string(&e.title));
    let _ = writeln!(out, "source = {}", string(&e.source));
    let _ = writeln!(out, "note = {}", string(&e.note));
    let _ = writeln!(out, "\n[givens]");
    let _ = writeln!(out, "position = {}", vector(e.position));
    let _ = writeln!(out, "normal = {}", vector(e.normal));
    match e.viewer {
        Viewer::Position(eye) => {
            let _ = writeln!(out, "camera = {}", vector(eye));
        }
        Viewer::Direction(v) => {
            let _ = writeln!(out, "view = {}", vector(v));
        }
    }
    let _ = writeln!(out, "I_a = {}", colour(e.lighting.ambient));
    let _ = writeln!(out, "k_a = {}", colour(e.material.ambient()));
    let _ = writeln!(out, "k_d = {}", colour(e.material.diffuse()));
    let _ = writeln!(out, "k_s = {}", colour(e.material.specular()));
    let _ = writeln!(out, "n = {}", number(e.material.shininess()));
    if let Some(it) = e.lighting.transmitted {
        let _ = writeln!(out, "I_t = {}", colour(it));
        let _ = writeln!(out, "k_t = {}", colour(e.material.transmission()));
    }
    let blinn = e.lighting.specular_model == SpecularModel::Blinn;
    if blinn {
        let _ = writeln!(out, "specular_model = \"blinn\"");
    }
    for (i, light) in e.lighting.lights.iter().enumerate() {
        let _ = writeln!(out, "\n[[givens.lights]]");
        let (key, stored) = match *light.source() {
            LightSource::Directional { towards } => ("direction", towards),
            LightSource::Point { position } => ("position", position),
        };
        let place = e.places.get(i).map_or_else(|| vector(stored), |p| string(p));
        let _ = writeln!(out, "{key} = {place}");
        let _ = writeln!(out, "I_p = {}", colour(light.intensity()));
        match *light.attenuation() {
            Attenuation::None => {}
            Attenuation::Lecture { k, from } => {
                let from = from.name();
                let _ = writeln!(out, "attenuation = {{ k = {}, from = \"{from}\" }}", number(k));
            }
            Attenuation::Polynomial { .. } => {
                return Err(Error::input(
                    format!("light {}", i + 1),
                    "the exercise format has no polynomial attenuation: use none or the lecture's 1/(s + k)",
                ));
            }
        }
    }
    let several = terms.lights.len() > 1;
    let (cos, cos_id, cos_text) = match blinn {
        true => ("N·H", "n_dot_h", "N·H"),
        false => ("V·R", "v_dot_r", "V·R"),
    };
    for (i, t) in terms.lights.iter().enumerate() {
        let light = i + 1;
        let of = if several {
            format!(" for light {light}")
        } else {
            String::new()
        };
        let suffix = if several {
            format!("_{light}")
        } else {
            String::new()
        };
        question(
            &mut out,
            &format!("n_dot_l{suffix}"),
            &format!("What is N·L{of}?"),
            "N·L",
            Some(light),
            &number(t.n_dot_l),
        );
        question(
            &mut out,
            &format!("{cos_id}{suffix}"),
            &format!("What is {cos_text}{of}?"),
            cos,
            Some(light),
            &number(t.cos_alpha),
        );
        if several {
            question(
                &mut out,
                &format!("diffuse{suffix}"),
                &format!("What is the diffuse term{of}?"),
                "diffuse",
                Some(light),
                &colour(t.diffuse),
            );
            question(
                &mut out,
                &format!("specular{suffix}"),
                &format!("What is the specular term{of}?"),
                "specular",
                Some(light),
                &colour(t.specular),
            );
        }
    }
    let all = if several { ", summed over the lights" } else { "" };
    question(
        &mut out,
        "ambient",
        "What is the ambient term I_a k_a?",
        "ambient",
        None,
        &colour(terms.ambient),
    );
    question(
        &mut out,
        "diffuse",
        &format!("What is the diffuse term{all}?"),
        "diffuse",
        None,
        &colour(terms.diffuse),
    );
    question(
        &mut out,
        "specular",
        &format!("What is the specular term{all}?"),
        "specular",
        None,
        &colour(terms.specular),
    );
    question(
        &mut out,
        "total",
        "What is the intensity I at the point?",
        "total",
        None,
        &colour(terms.total),
    );
    Ok(out)
}

fn question(out: &mut String, id: &str, text: &str, quantity: &str, light: Option<usize>, expected: &str) {
    let _ = writeln!(out, "\n[[questions]]");
    let _ = writeln!(
        out,
        "id = \"{id}\"\ntext = {}\nquantity = \"{quantity}\"",
        string(text)
    );
    if let Some(light) = light {
        let _ = writeln!(out, "light = {light}");
    }
    let expected = expected.trim_matches('"');
    let _ = writeln!(out, "expected = \"{expected}\"");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::{Exercise, Source, solve};
    use crate::illum::{DistanceFrom, Light};

    fn lighting() -> Lighting<f64> {
        let lights = vec![
            Light::directional(DVec3::new(1.0, 1.0, 0.0), Rgb::grey(1.0)).unwrap(),
            Light::point(DVec3::new(0.0, 3.0, 4.0), Rgb::new(0.5, 0.6, 0.7))
                .unwrap()
                .with_attenuation(Attenuation::lecture(1.0, DistanceFrom::Light).unwrap())
                .unwrap(),
        ];
        Lighting::new(Rgb::grey(0.5), lights).unwrap()
    }

    fn exercise(lighting: &Lighting<f64>, viewer: Viewer<f64>) -> PointExercise<'_> {
        PointExercise {
            title: "A point".into(),
            source: "a test".into(),
            note: "none".into(),
            position: DVec3::new(0.1, -0.2, 0.3),
            normal: DVec3::new(0.2, 1.0, 0.1),
            viewer,
            material: Material::new(Rgb::grey(0.1), Rgb::new(0.7, 0.5, 0.3), Rgb::grey(0.5), 16.0).unwrap(),
            lighting,
            places: Vec::new(),
        }
    }

    #[test]
    fn the_solver_reads_the_exercise_and_agrees_with_every_expected_value() {
        for blinn in [false, true] {
            let mut lighting = lighting();
            if blinn {
                lighting = lighting.with_specular_model(SpecularModel::Blinn);
            }
            for viewer in [
                Viewer::Position(DVec3::new(0.0, 2.0, 5.0)),
                Viewer::Direction(DVec3::new(0.0, 1.0, 1.0)),
            ] {
                let text = point_exercise(&exercise(&lighting, viewer)).unwrap();
                let parsed = Exercise::parse(Source::new("point.toml", text.clone()))
                    .unwrap_or_else(|e| panic!("{e}\n{text}"));
                let solution = solve(&parsed).unwrap();
                assert_eq!(solution.solutions.len(), 2 * 4 + 4);
                for s in &solution.solutions {
                    assert_eq!(s.expected_agrees, Some(true), "{}: {text}", s.id);
                }
            }
        }
    }

    #[test]
    fn polynomial_attenuation_is_refused_naming_the_light() {
        let lights = vec![
            Light::point(DVec3::new(0.0, 3.0, 4.0), Rgb::grey(1.0))
                .unwrap()
                .with_attenuation(Attenuation::polynomial(1.0, 0.1, 0.0).unwrap())
                .unwrap(),
        ];
        let lighting = Lighting::new(Rgb::grey(0.5), lights).unwrap();
        let e = point_exercise(&exercise(&lighting, Viewer::Position(DVec3::Z))).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("light 1: the exercise format has no polynomial"),
            "{e}"
        );
    }
}
