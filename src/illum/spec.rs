//! Lights and attenuation rules written as short text, the form `shadelab eval` takes on its
//! command line and `shadelab serve` in its URLs (one parser for both, so a breakdown the
//! server shows can be reproduced at the shell with the same strings).
//!
//! In: `DIR` (a directional light, the direction towards it) or `at:X,Y,Z` (a point light),
//! each number an expression (`sqrt(3)/2`); an attenuation rule `none`, `lecture:K`
//! (`1/(s + k)`, s the light distance), `lecture-eye:K` (s the eye distance) or
//! `poly:C1,C2,C3` (`min(1, 1/(c1 + c2 d + c3 d²))`).
//! Out: validated [`Light`]s and [`Attenuation`]s; errors name the field given (a flag such as
//! `--light`, or a URL parameter such as `light`).

use crate::error::Error;
use crate::expr::{parse_number, parse_triple};
use crate::illum::{Attenuation, DistanceFrom, Light, LightSource};
use crate::math::Rgb;
use glam::DVec3;

/// Reads an attenuation rule; errors name `field`.
pub fn parse_attenuation(spec: &str, field: &str) -> Result<Attenuation<f64>, Error> {
    let (kind, value) = spec.split_once(':').unwrap_or((spec, ""));
    let rule = match kind.trim() {
        "none" => return Ok(Attenuation::None),
        "lecture" => Attenuation::lecture(parse_number(value, field)?, DistanceFrom::Light),
        "lecture-eye" => Attenuation::lecture(parse_number(value, field)?, DistanceFrom::Eye),
        "poly" => {
            let [c1, c2, c3] = parse_triple(value, field)?;
            Attenuation::polynomial(c1, c2, c3)
        }
        other => {
            return Err(Error::input(
                field,
                format!(
                    "unknown rule `{}`: expected none, lecture:K, lecture-eye:K or poly:C1,C2,C3",
                    crate::error::excerpt(other)
                ),
            ));
        }
    };
    rule.map_err(|e| e.within(field))
}

/// Reads a light (`DIR` or `at:X,Y,Z`) with its intensity and attenuation; errors name
/// `field` (the light) or `attenuation_field` (a rule the light cannot have).
pub fn parse_light(
    spec: &str,
    intensity: Rgb<f64>,
    rule: Attenuation<f64>,
    field: &str,
    attenuation_field: &str,
) -> Result<Light<f64>, Error> {
    let light = match spec.strip_prefix("at:") {
        Some(position) => Light::point(DVec3::from_array(parse_triple(position, field)?), intensity),
        None => Light::directional(DVec3::from_array(parse_triple(spec, field)?), intensity),
    }
    .map_err(|e| e.within(field))?;
    // the light's own complaint about its rule, at the rule's field (not named twice:
    // `--attenuation: attenuation: …`)
    light.with_attenuation(rule).map_err(|e| match e {
        Error::Input { message, .. } => Error::input(attenuation_field, message),
        e => e.within(attenuation_field),
    })
}

/// Checks a per-light option given `given` times for `lights` lights: once for all lights
/// or once per light (or not at all).
pub fn check_per_light(given: usize, lights: usize, field: &str) -> Result<(), Error> {
    if given > 1 && given != lights {
        return Err(Error::input(
            field,
            format!("given {given} times for {lights} lights: give it once for all lights or once per light"),
        ));
    }
    Ok(())
}

/// Light `i`'s value of an option given once for all lights or once per light
/// ([`check_per_light`]); `None` when not given.
pub fn for_light<T: Clone>(values: &[T], i: usize) -> Option<T> {
    match values.len() {
        0 => None,
        1 => Some(values[0].clone()),
        _ => values.get(i).cloned(),
    }
}

/// The text form of a light's place that [`parse_light`] reads back to the same light:
/// the stored direction (already normalized; normalizing it again can move its last bit, so
/// prefer the user's own text where there is one) or `at:` the position. Numbers are written
/// in Rust's shortest round-trip form.
pub fn light_spec(light: &Light<f64>) -> String {
    let triple = |v: DVec3| format!("{:?},{:?},{:?}", v.x, v.y, v.z);
    match *light.source() {
        LightSource::Directional { towards } => triple(towards),
        LightSource::Point { position } => format!("at:{}", triple(position)),
    }
}

/// The text form of an attenuation rule that [`parse_attenuation`] reads back exactly.
pub fn attenuation_spec(rule: &Attenuation<f64>) -> String {
    match *rule {
        Attenuation::None => "none".into(),
        Attenuation::Lecture {
            k,
            from: DistanceFrom::Light,
        } => format!("lecture:{k:?}"),
        Attenuation::Lecture {
            k,
            from: DistanceFrom::Eye,
        } => format!("lecture-eye:{k:?}"),
        Attenuation::Polynomial {
            constant,
            linear,
            quadratic,
        } => format!("poly:{constant:?},{linear:?},{quadratic:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_rule_reads_back_from_its_text_form() {
        for spec in ["none", "lecture:1", "lecture-eye:0.5", "poly:1,0.1,0.01"] {
            let rule = parse_attenuation(spec, "att").unwrap();
            assert_eq!(
                parse_attenuation(&attenuation_spec(&rule), "att").unwrap(),
                rule,
                "{spec}"
            );
        }
    }

    #[test]
    fn a_point_light_reads_back_from_its_text_form() {
        let light = parse_light("at:1/3,2,-5", Rgb::grey(0.5), Attenuation::None, "light", "att").unwrap();
        let again = parse_light(
            &light_spec(&light),
            Rgb::grey(0.5),
            Attenuation::None,
            "light",
            "att",
        )
        .unwrap();
        assert_eq!(light, again);
    }

    #[test]
    fn errors_name_the_field_once() {
        let e = parse_attenuation("lecture:x", "att").unwrap_err().to_string();
        assert!(e.starts_with("att: cannot read `x`"), "{e}");
        assert!(!e.contains("att: att"), "{e}");
        let e = parse_attenuation("lecture:-1", "att").unwrap_err().to_string();
        assert!(e.starts_with("att: attenuation k"), "{e}");
        let e = parse_light("0,0,0", Rgb::grey(1.0), Attenuation::None, "light", "att")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("light: light direction"), "{e}");
        let lecture = parse_attenuation("lecture:1", "att").unwrap();
        let e = parse_light("0,1,0", Rgb::grey(1.0), lecture, "light", "att")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("att: a directional light"), "{e}");
    }
}
