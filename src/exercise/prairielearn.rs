//! Export to PrairieLearn: an exercise as a PrairieLearn question with precomputed variants.
//!
//! In: an exercise and how many variants to precompute (seeds `0 … N−1`; one, the file
//! itself, when it has no `[variants]`).
//! Out: [`Export`], three files of a PrairieLearn question directory:
//! - `info.json`: `uuid` (derived from the file's path and title, so a re-export keeps it),
//!   `title`, `topic`, `tags`, `type = "v3"`;
//! - `question.html`: the givens in a `pl-question-panel`, each as `{{params.given_…}}`;
//!   per question a `pl-number-input` (a number), a `pl-matrix-component-input` of one row
//!   and three columns (a vector or a colour) or a `pl-multiple-choice` (yes/no), with the
//!   tolerance as PrairieLearn writes it: `comparison="relabs" rtol atol`,
//!   `comparison="sigfig" digits`, `comparison="decdig" digits`;
//! - `server.py`: `generate(data)` picks one of the variants with Python's `random` (which
//!   PrairieLearn seeds per variant) and fills `data["params"]` (the givens as written,
//!   `shadelab_seed`) and `data["correct_answers"]` (numbers; vectors as PrairieLearn's
//!   `ndarray` JSON, what `pl.to_json` writes; a yes/no by which choice is correct).
//!
//! Invariant: every correct answer is what `shadelab variant FILE --seed S | shadelab solve -`
//! gives for that variant's seed (tested by running the generated `server.py`).

use crate::error::Error;
use crate::exercise::check::Tolerance;
use crate::exercise::quantity::{Kind, Value};
use crate::exercise::question::{Exercise, Question};
use crate::exercise::sheet::{escape, written_givens};
use crate::exercise::solution::solve;
use crate::exercise::variants::Variants;
use crate::exercise::variants::generator::fnv1a;
use serde_json::{Map, Value as Json, json};

/// The most variants an export precomputes.
pub const MAX_VARIANTS: usize = 10_000;

/// The files of a PrairieLearn question: `(name, text)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Export {
    pub files: Vec<(String, String)>,
}

/// `given_lights_1`: a `[givens]` key as a mustache-safe parameter name.
fn param_name(key: &str) -> String {
    let safe: String = key
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    format!("given_{safe}")
}

/// A version-4-shaped UUID from two FNV-1a hashes of the file's path and title.
fn uuid(exercise: &Exercise) -> String {
    let basis = format!("{}\n{}", exercise.path, exercise.title.as_deref().unwrap_or(""));
    let (a, b) = (fnv1a(&basis), fnv1a(&format!("shadelab:{basis}")));
    let hex = format!("{a:016x}{b:016x}");
    format!(
        "{}-{}-4{}-8{}-{}",
        &hex[0..8],
        &hex[8..12],
        &hex[13..16],
        &hex[17..20],
        &hex[20..32]
    )
}

/// The element attributes of a tolerance.
fn comparison(tolerance: Tolerance) -> String {
    match tolerance {
        Tolerance::Relative { relative, absolute } => {
            format!("comparison=\"relabs\" rtol=\"{relative}\" atol=\"{absolute}\"")
        }
        Tolerance::SigFigs { sigfigs } => format!("comparison=\"sigfig\" digits=\"{sigfigs}\""),
        Tolerance::Decimals { decimals } => format!("comparison=\"decdig\" digits=\"{decimals}\""),
    }
}

/// The element for a question; `grey`: a colour that is grey in every variant, asked as
/// one number.
fn input(question: &Question, grey: bool) -> String {
    let name = &question.id;
    let label = format!("label=\"{} =\"", escape(name));
    match question.kind() {
        Kind::Colour if grey => format!(
            "<pl-number-input answers-name=\"{name}\" {} {label}></pl-number-input>",
            comparison(question.tolerance)
        ),
        Kind::Scalar => format!(
            "<pl-number-input answers-name=\"{name}\" {} {label}></pl-number-input>",
            comparison(question.tolerance)
        ),
        Kind::Vector | Kind::Colour => format!(
            "<pl-matrix-component-input answers-name=\"{name}\" rows=\"1\" columns=\"3\" {} {label}>\
             </pl-matrix-component-input>",
            comparison(question.tolerance)
        ),
        Kind::Boolean => format!(
            "<pl-multiple-choice answers-name=\"{name}\" order=\"fixed\">\n  \
             <pl-answer correct=\"{{{{params.{name}_true}}}}\">yes</pl-answer>\n  \
             <pl-answer correct=\"{{{{params.{name}_false}}}}\">no</pl-answer>\n</pl-multiple-choice>"
        ),
    }
}

fn question_html(exercise: &Exercise, givens: &[(String, String)], grey: &[bool]) -> String {
    let mut out = String::from("<pl-question-panel>\n");
    if let Some(t) = &exercise.title {
        out += &format!("<p><strong>{}</strong></p>\n", escape(t));
    }
    if let Some(n) = &exercise.note {
        out += &format!("<p>{}</p>\n", escape(n.trim()));
    }
    let conventions = exercise.conventions.written();
    if !conventions.is_empty() {
        out += &format!("<p>Conventions: {}</p>\n", escape(&conventions.join(", ")));
    }
    out += "<p>Given:</p>\n<ul>\n";
    for (key, _) in givens {
        out += &format!(
            "  <li><code>{}</code> = <code>{{{{params.{}}}}}</code></li>\n",
            escape(key),
            param_name(key)
        );
    }
    out += "</ul>\n</pl-question-panel>\n";
    for (q, grey) in exercise.questions.iter().zip(grey) {
        let text = q.prompt();
        out += &format!("\n<pl-question-panel>\n<p>{}", escape(&text));
        if !q.overrides.is_empty() {
            out += &format!(" (with <code>{}</code>)", escape(&q.overrides.join(", ")));
        }
        out += "</p>\n</pl-question-panel>\n";
        out += &input(q, *grey);
        out.push('\n');
    }
    out
}

/// One variant's solution, with `params` and `correct_answers` (`grey[i]`: question i's
/// colour is asked as one number).
fn variant_data(exercise: &Exercise, text: &str, seed: u64, grey: &[bool]) -> Result<Json, Error> {
    let solution = solve(exercise)?;
    let mut params = Map::new();
    for (key, value) in written_givens(text) {
        params.insert(param_name(&key), Json::String(value));
    }
    params.insert("shadelab_seed".into(), json!(seed));
    let mut answers = Map::new();
    for (s, grey) in solution.solutions.iter().zip(grey) {
        match s.value {
            Value::Scalar(x) => {
                answers.insert(s.id.clone(), json!(x));
            }
            Value::Colour(c) if *grey => {
                answers.insert(s.id.clone(), json!(c.r));
            }
            Value::Boolean(b) => {
                params.insert(format!("{}_true", s.id), json!(b.to_string()));
                params.insert(format!("{}_false", s.id), json!((!b).to_string()));
            }
            other => {
                answers.insert(
                    s.id.clone(),
                    json!({ "_type": "ndarray", "_value": [other.components()], "_dtype": "float64" }),
                );
            }
        }
    }
    Ok(json!({ "seed": seed, "params": params, "correct_answers": answers }))
}

fn server_py(exercise: &Exercise, variants: &[Json]) -> String {
    let data = serde_json::to_string(variants)
        .expect("variants serialize")
        .replace("\"\"\"", "\\u0022\"\"");
    format!(
        "\"\"\"PrairieLearn server for {path}, written by `shadelab export prairielearn`.\n\n\
         {n} precomputed variant(s) (seed i is `shadelab variant {path} --seed i`);\n\
         generate() picks one with Python's random, which PrairieLearn seeds per variant.\n\"\"\"\n\n\
         import json\nimport random\n\nVARIANTS = json.loads(\n    r\"\"\"{data}\"\"\"\n)\n\n\n\
         def generate(data):\n    \
         variant = VARIANTS[random.randrange(len(VARIANTS))]\n    \
         data[\"params\"].update(variant[\"params\"])\n    \
         data[\"correct_answers\"].update(variant[\"correct_answers\"])\n",
        path = exercise.path,
        n = variants.len()
    )
}

/// The PrairieLearn question for `exercise`, with `count` variants (1 without `[variants]`).
pub fn export(exercise: &Exercise, count: usize) -> Result<Export, Error> {
    if count == 0 || count > MAX_VARIANTS {
        return Err(Error::input(
            "--variants",
            format!("{count}: expected 1 to {MAX_VARIANTS}"),
        ));
    }
    let variants = Variants::read(exercise)?;
    let mut drawn = Vec::new();
    match &variants {
        None => drawn.push((exercise.clone(), exercise.file.text.clone(), 0)),
        Some(v) => {
            for seed in 0..count as u64 {
                let d = v.draw(exercise, seed)?;
                drawn.push((d.exercise, d.text, seed));
            }
        }
    }
    // a colour that is grey in every variant is asked as one number
    let mut grey = vec![true; exercise.questions.len()];
    for (concrete, _, _) in &drawn {
        for (g, s) in grey.iter_mut().zip(solve(concrete)?.solutions) {
            *g &= matches!(s.value, Value::Colour(c) if c.is_grey());
        }
    }
    let data = drawn
        .iter()
        .map(|(concrete, text, seed)| variant_data(concrete, text, *seed, &grey))
        .collect::<Result<Vec<_>, _>>()?;
    let first_text = drawn[0].1.clone();
    let info = json!({
        "uuid": uuid(exercise),
        "title": exercise.title.clone().unwrap_or_else(|| exercise.path.clone()),
        "topic": "Illumination and shading",
        "tags": ["shadelab"],
        "type": "v3",
        "singleVariant": variants.is_none(),
    });
    Ok(Export {
        files: vec![
            (
                "info.json".into(),
                serde_json::to_string_pretty(&info).expect("json") + "\n",
            ),
            (
                "question.html".into(),
                question_html(exercise, &written_givens(&first_text), &grey),
            ),
            ("server.py".into(), server_py(exercise, &data)),
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerances_map_to_prairielearn_attributes() {
        assert_eq!(
            comparison(Tolerance::DEFAULT),
            "comparison=\"relabs\" rtol=\"0.01\" atol=\"0.00000001\""
        );
        assert_eq!(
            comparison(Tolerance::SigFigs { sigfigs: 2 }),
            "comparison=\"sigfig\" digits=\"2\""
        );
        assert_eq!(
            comparison(Tolerance::Decimals { decimals: 3 }),
            "comparison=\"decdig\" digits=\"3\""
        );
    }

    #[test]
    fn parameter_names_are_mustache_safe() {
        assert_eq!(param_name("lights.1"), "given_lights_1");
        assert_eq!(param_name("I_a"), "given_I_a");
    }
}
