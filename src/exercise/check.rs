//! Checking an answer: tolerance, verdict and diagnosis.
//!
//! In: a [`Question`], its correct value, an answer as typed (`sqrt(2)/2`, `3/8`, `0.5,0.2,0`).
//! Out: a [`Verdict`]: right or wrong, the tolerance used, the difference, and for a wrong
//! answer the [`Diagnosis`]es: the known mistakes whose result the answer matches.
//!
//! Tolerance: an answer `a` is right when `max_i |a_i − e_i| ≤ max(relative · s, absolute)`,
//! `s = max_i |e_i|` (the expected value's size: `|e|` for a number, its largest component
//! for a vector or colour). Default relative 1e-2, absolute 1e-8.
//!
//! Invariant: a diagnosis is claimed only when the mistake's result differs from the correct
//! value beyond the tolerance *and* the answer is within the tolerance of that result.

use crate::error::Error;
use crate::exercise::format::RawValue;
use crate::exercise::mistakes::{self, Mistake};
use crate::exercise::quantity::Value;
use crate::exercise::question::{Exercise, Question, read_value};
use crate::exercise::solve::{Route, evaluate};
use crate::exercise::source::Source;
use serde::Serialize;
use std::collections::BTreeMap;
use toml::Spanned;

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tolerance {
    pub relative: f64,
    pub absolute: f64,
}

impl Tolerance {
    /// The common answer-checker default.
    pub const DEFAULT: Tolerance = Tolerance {
        relative: 1e-2,
        absolute: 1e-8,
    };

    /// The largest difference allowed from `expected`.
    pub fn allowed(&self, expected: Value) -> f64 {
        let size = expected.components().iter().fold(0.0, |m: f64, c| m.max(c.abs()));
        (self.relative * size).max(self.absolute)
    }

    /// Whether `answer` is within the tolerance of `expected`.
    pub fn accepts(&self, answer: Value, expected: Value) -> bool {
        difference(answer, expected) <= self.allowed(expected)
    }

    pub fn describe(&self) -> String {
        format!("relative {:e}, absolute {:e}", self.relative, self.absolute)
    }
}

/// `max_i |a_i − e_i|` (infinite when the shapes differ or a value is not finite).
pub fn difference(answer: Value, expected: Value) -> f64 {
    let (a, e) = (answer.components(), expected.components());
    if a.len() != e.len() {
        return f64::INFINITY;
    }
    let d = a.iter().zip(&e).fold(0.0, |m: f64, (x, y)| m.max((x - y).abs()));
    if d.is_nan() { f64::INFINITY } else { d }
}

/// A mistake the answer matches.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagnosis {
    pub mistake: Mistake,
    /// What the question gives when the mistake is made.
    pub value: Value,
    pub message: String,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    pub id: String,
    /// The answer as typed.
    pub answer_text: String,
    pub answer: Value,
    pub expected: Value,
    pub expected_closed_form: Option<String>,
    pub correct: bool,
    pub difference: f64,
    pub allowed: f64,
    pub tolerance: Tolerance,
    /// Empty for a right answer; the first is the one reported.
    pub diagnoses: Vec<Diagnosis>,
}

/// The correct value of a question.
pub fn correct_value(question: &Question) -> Result<Value, Error> {
    evaluate(question, &question.givens, &Route::reference(question))
        .map_err(|e| e.within(&question.context()))
}

/// The mistakes the answer matches (see the module's invariant), the closest first.
pub fn diagnose(question: &Question, expected: Value, answer: Value) -> Vec<Diagnosis> {
    diagnose_among(question, &mistakes::results(question), expected, answer)
}

/// [`diagnose`] with the mistakes' results already computed (grading a class).
pub fn diagnose_among(
    question: &Question,
    results: &[(Mistake, Value)],
    expected: Value,
    answer: Value,
) -> Vec<Diagnosis> {
    let tol = question.tolerance;
    let mut found: Vec<Diagnosis> = results
        .iter()
        .copied()
        .filter(|(_, value)| !tol.accepts(*value, expected) && tol.accepts(answer, *value))
        .map(|(mistake, value)| Diagnosis {
            mistake,
            value,
            message: mistake.describe(question.quantity),
        })
        .collect();
    // The closest match first (two mistakes may land within the tolerance of each other).
    found.sort_by(|a, b| difference(answer, a.value).total_cmp(&difference(answer, b.value)));
    found
}

/// Judges one answer (already read) against the question's correct value.
pub fn judge(question: &Question, expected: Value, answer: Value, answer_text: &str) -> Verdict {
    judge_among(
        question,
        &mistakes::results(question),
        expected,
        answer,
        answer_text,
    )
}

/// [`judge`] with the mistakes' results already computed.
pub fn judge_among(
    question: &Question,
    results: &[(Mistake, Value)],
    expected: Value,
    answer: Value,
    answer_text: &str,
) -> Verdict {
    let tol = question.tolerance;
    let correct = tol.accepts(answer, expected);
    Verdict {
        id: question.id.clone(),
        answer_text: answer_text.to_string(),
        answer,
        expected,
        expected_closed_form: expected.closed_form(),
        correct,
        difference: difference(answer, expected),
        allowed: tol.allowed(expected),
        tolerance: tol,
        diagnoses: if correct {
            Vec::new()
        } else {
            diagnose_among(question, results, expected, answer)
        },
    }
}

/// An answer to check: the question's id, the text typed, and where it came from
/// (`--answer diffuse`, `answers.toml:3:12: diffuse`) for error messages.
#[derive(Clone, Debug, PartialEq)]
pub struct Answer {
    pub id: String,
    pub text: String,
    pub origin: String,
}

/// Checks every answer; an unknown id or an unreadable answer is an error.
pub fn check(exercise: &Exercise, answers: &[Answer]) -> Result<Vec<Verdict>, Error> {
    if answers.is_empty() {
        return Err(Error::input(
            "check",
            "no answers given: use --answer ID=VALUE or --answers FILE",
        ));
    }
    answers
        .iter()
        .map(|a| {
            let question = exercise.question(&a.id).ok_or_else(|| {
                let ids: Vec<&str> = exercise.questions.iter().map(|q| q.id.as_str()).collect();
                Error::input(
                    &a.origin,
                    format!("no question `{}`; the questions are {}", a.id, ids.join(", ")),
                )
            })?;
            let answer = read_value(question.kind(), &a.text, &a.origin)?;
            Ok(judge(question, correct_value(question)?, answer, &a.text))
        })
        .collect()
}

/// `ID=VALUE` as typed after `--answer`.
pub fn parse_answer_flag(flag: &str) -> Result<Answer, Error> {
    let (id, text) = flag
        .split_once('=')
        .ok_or_else(|| Error::input("--answer", format!("`{flag}`: expected ID=VALUE")))?;
    Ok(Answer {
        id: id.trim().to_string(),
        text: text.trim().to_string(),
        origin: format!("--answer {}", id.trim()),
    })
}

/// An answers file: `id = value` per line (a number, an expression string, or an array).
pub fn read_answers(source: &Source) -> Result<Vec<Answer>, Error> {
    let table: BTreeMap<String, Spanned<RawValue>> =
        toml::from_str(&source.text).map_err(|e| source.toml_error(&e))?;
    let mut answers: Vec<(usize, Answer)> = table
        .into_iter()
        .map(|(id, value)| {
            let origin = format!("{}: {id}", source.location(&value.span()));
            let text = value.get_ref().written(&source.text[value.span()]);
            (value.span().start, Answer { id, text, origin })
        })
        .collect();
    answers.sort_by_key(|(start, _)| *start);
    Ok(answers.into_iter().map(|(_, a)| a).collect())
}

impl Verdict {
    /// One line: `diffuse: 0.8 is wrong (expected 0.70711 (= √2/2), …)`, and the diagnosis.
    pub fn lines(&self) -> Vec<String> {
        let expected = self.expected.annotated();
        let tolerance = format!(
            "tolerance {}: |difference| {} ≤ {}",
            self.tolerance.describe(),
            crate::illum::report::number(self.difference.min(f64::MAX)),
            format_allowed(self.allowed)
        );
        if self.correct {
            return vec![format!(
                "{}: {} is right (expected {expected}; {tolerance})",
                self.id, self.answer_text
            )];
        }
        let mut lines = vec![format!(
            "{}: {} is wrong: expected {expected} (answer {}; {})",
            self.id,
            self.answer_text,
            self.answer.text(),
            tolerance.replace(" ≤ ", " > ")
        )];
        match self.diagnoses.split_first() {
            None => lines.push("  no known mistake gives this answer".into()),
            Some((first, rest)) => {
                lines.push(format!("  diagnosis: {} → {}", first.message, first.value.text()));
                lines.extend(
                    rest.iter()
                        .map(|d| format!("  also: {} → {}", d.message, d.value.text())),
                );
            }
        }
        lines
    }
}

fn format_allowed(x: f64) -> String {
    if x >= 1e-4 {
        crate::illum::report::number(x)
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rgb;
    use proptest::prelude::*;

    #[test]
    fn the_default_tolerance_is_relative_to_the_expected_size() {
        let t = Tolerance::DEFAULT;
        assert!(t.accepts(Value::Scalar(0.707), Value::Scalar(0.5f64.sqrt())));
        assert!(!t.accepts(Value::Scalar(0.8), Value::Scalar(0.5f64.sqrt())));
        assert!(t.accepts(Value::Scalar(5e-9), Value::Scalar(0.0)));
        assert!(!t.accepts(Value::Scalar(1e-6), Value::Scalar(0.0)));
        let c = Value::Colour(Rgb::new(1.0, 0.0, 0.5));
        assert!(t.accepts(Value::Colour(Rgb::new(1.0, 0.009, 0.5)), c));
        assert!(!t.accepts(Value::Scalar(1.0), c));
    }

    proptest! {
        #![proptest_config(crate::testing::config(64))]
        #[test]
        fn the_checker_accepts_within_tolerance_and_rejects_outside(
            expected in -100.0f64..100.0, fraction in 0.0f64..0.999, sign in prop_oneof![Just(-1.0), Just(1.0)],
            relative in 1e-4f64..0.1,
        ) {
            let t = Tolerance { relative, absolute: 1e-8 };
            let e = Value::Scalar(expected);
            let allowed = t.allowed(e);
            prop_assert!(t.accepts(e, e));
            prop_assert!(t.accepts(Value::Scalar(expected + sign * fraction * allowed), e));
            prop_assert!(!t.accepts(Value::Scalar(expected + sign * (1.001 + fraction) * allowed), e));
        }
    }
}
