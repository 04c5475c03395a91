//! Human-readable breakdowns of [`Terms`]: the worked steps of one evaluation.
//!
//! In: the terms of an evaluation, the material and the lighting that produced them.
//! Out: lines of text (`N = (…)`, `N·L = …`, `R = 2(N·L)N − L = (…)`, each term, the total),
//! used by `shadelab eval` and the exercise solver's worked solutions.

use crate::illum::{LightSource, Lighting, Material, SpecularModel, Terms};
use crate::math::{Real, Rgb, Vector3};

/// Digits printed after the decimal point in breakdowns.
pub const DIGITS: usize = 5;

/// A number with [`DIGITS`] decimals, without a negative zero.
pub fn number<T: Real>(v: T) -> String {
    let v = v.to_f64();
    let s = format!("{v:.DIGITS$}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        format!("{:.DIGITS$}", 0.0)
    } else {
        s
    }
}

/// An exponent as written: `2`, not `2.00000`.
pub fn exponent<T: Real>(v: T) -> String {
    let v = v.to_f64();
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{v}")
    } else {
        number(v)
    }
}

/// `(x, y, z)`.
pub fn vector<V: Vector3>(v: V) -> String {
    format!("({}, {}, {})", number(v.x()), number(v.y()), number(v.z()))
}

/// One number when every channel agrees, `(r, g, b)` otherwise.
pub fn colour<T: Real>(c: Rgb<T>) -> String {
    if c.is_grey() {
        number(c.r)
    } else {
        format!("({}, {}, {})", number(c.r), number(c.g), number(c.b))
    }
}

/// The steps of one evaluation, one per line, indented by `indent`.
pub fn breakdown<T: Real>(
    terms: &Terms<T>,
    material: &Material<T>,
    lighting: &Lighting<T>,
    indent: &str,
) -> Vec<String> {
    let mut lines = vec![
        format!("N = {}   (normalized)", vector(terms.n)),
        format!("V = {}   (normalized)", vector(terms.v)),
    ];
    if let Some(d) = terms.eye_distance {
        lines.push(format!("eye distance = {}", number(d)));
    }
    lines.push(format!(
        "ambient     I_a k_a = {} × {} = {}",
        colour(lighting.ambient),
        colour(material.ambient()),
        colour(terms.ambient)
    ));
    for (i, (t, light)) in terms.lights.iter().zip(&lighting.lights).enumerate() {
        lines.push(format!(
            "light {}: {}, I_p = {}",
            i + 1,
            light.source().describe(),
            colour(light.intensity())
        ));
        if matches!(light.source(), LightSource::Point { .. }) {
            lines.push(format!("  L = {}", vector(t.l)));
        }
        if let Some(d) = t.distance {
            lines.push(format!("  distance = {}", number(d)));
        }
        lines.push(format!("  N·L = {}", number(t.n_dot_l)));
        let n = exponent(material.shininess());
        match lighting.specular_model {
            SpecularModel::Phong => {
                lines.push(format!("  R = 2(N·L)N − L = {}", vector(t.reflection)));
                lines.push(format!("  V·R = {}", number(t.cos_alpha)));
            }
            SpecularModel::Blinn => {
                lines.push(format!("  H = normalize(L + V) = {}", vector(t.reflection)));
                lines.push(format!("  N·H = {}", number(t.cos_alpha)));
            }
        }
        lines.push(format!("  f_att = {}", number(t.attenuation)));
        lines.push(format!(
            "  diffuse   f_att I_p k_d max(0, N·L) = {}",
            colour(t.diffuse)
        ));
        let rule = if t.n_dot_l <= T::ZERO || t.cos_alpha <= T::ZERO {
            "   (zero-specular rule)"
        } else {
            ""
        };
        let cos = match lighting.specular_model {
            SpecularModel::Phong => "V·R",
            SpecularModel::Blinn => "N·H",
        };
        lines.push(format!(
            "  specular  f_att I_p k_s ({cos})^{n} = {}{rule}",
            colour(t.specular)
        ));
    }
    if lighting.transmitted.is_some() {
        lines.push(format!("transmitted I_t k_t = {}", colour(terms.transmitted)));
    }
    lines.push(format!("diffuse  (all lights) = {}", colour(terms.diffuse)));
    lines.push(format!("specular (all lights) = {}", colour(terms.specular)));
    lines.push(format!("total    I = {}", colour(terms.total)));
    lines.into_iter().map(|l| format!("{indent}{l}")).collect()
}
