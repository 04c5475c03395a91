//! Reading `[conventions]` and a question's `conventions = {...}` into [`Conventions`].
//!
//! In: the raw table (every key optional), the conventions it changes (the lecture's for a
//! file, the file's for a question), and where it is (for messages).
//! Out: the conventions, or an error naming `file:line:column: conventions.<key>` and the
//! values allowed (an unknown value is never ignored).

use crate::error::{Error, excerpt};
use crate::exercise::format::{RawConventions, RawNormalize};
use crate::exercise::source::Source;
use crate::illum::{Conventions, FaceNormal, LightDirection, Normalize};
use toml::Spanned;

/// Every key, for the documentation and messages.
pub const KEYS: [&str; 6] = [
    "normalize",
    "clamp",
    "light_direction",
    "face_normal",
    "two_sided",
    "specular_gate",
];

fn normalize(source: &Source, raw: &Spanned<RawNormalize>, field: &str) -> Result<Normalize, Error> {
    match raw.get_ref() {
        RawNormalize::All(true) => Ok(Normalize::ALL),
        RawNormalize::All(false) => Ok(Normalize::NONE),
        RawNormalize::Only(names) => {
            let mut n = Normalize::NONE;
            for name in names {
                let slot = match name.as_str() {
                    "N" => &mut n.n,
                    "L" => &mut n.l,
                    "V" => &mut n.v,
                    "H" => &mut n.h,
                    other => {
                        return Err(source.error(
                            &raw.span(),
                            field,
                            format!(
                                "`{}`: expected the names of vectors, \"N\", \"L\", \"V\", \"H\"",
                                excerpt(other)
                            ),
                        ));
                    }
                };
                *slot = true;
            }
            Ok(n)
        }
    }
}

fn choice<T: Copy>(
    source: &Source,
    raw: &Spanned<String>,
    field: &str,
    choices: &[(&str, T)],
) -> Result<T, Error> {
    let value = raw.get_ref().as_str();
    choices
        .iter()
        .find(|(name, _)| *name == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<String> = choices.iter().map(|(n, _)| format!("\"{n}\"")).collect();
            source.error(
                &raw.span(),
                field,
                format!(
                    "unknown value `{}`; expected {}",
                    excerpt(value),
                    names.join(" or ")
                ),
            )
        })
}

/// `base` changed by the keys of `raw`; `at` is the table's name (`conventions`,
/// `questions[2] (id = x).conventions`).
pub fn read(
    source: &Source,
    base: Conventions,
    raw: &RawConventions,
    at: &str,
) -> Result<Conventions, Error> {
    let field = |key: &str| format!("{at}.{key}");
    let mut c = base;
    if let Some(n) = &raw.normalize {
        c.normalize = normalize(source, n, &field("normalize"))?;
    }
    if let Some(v) = &raw.clamp {
        c.clamp = *v.get_ref();
    }
    if let Some(v) = &raw.light_direction {
        c.light_direction = choice(
            source,
            v,
            &field("light_direction"),
            &[
                ("to_light", LightDirection::ToLight),
                ("from_light", LightDirection::FromLight),
            ],
        )?;
    }
    if let Some(v) = &raw.face_normal {
        c.face_normal = choice(
            source,
            v,
            &field("face_normal"),
            &[
                ("geometric", FaceNormal::Geometric),
                ("vertex_average", FaceNormal::VertexAverage),
            ],
        )?;
    }
    if let Some(v) = &raw.two_sided {
        c.two_sided = *v.get_ref();
    }
    if let Some(v) = &raw.specular_gate {
        c.specular_gate = *v.get_ref();
    }
    Ok(c)
}
