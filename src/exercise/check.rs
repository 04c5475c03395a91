//! Checking an answer: tolerance, verdict and diagnosis.
//!
//! In: a [`Question`], its correct value, an answer as typed (`sqrt(2)/2`, `3/8`, `0.5,0.2,0`,
//! `yes`).
//! Out: a [`Verdict`]: right or wrong, the tolerance used, the difference, and for a wrong
//! answer the [`Diagnosis`]es: the known mistakes (or pairs of them) whose result the answer
//! matches.
//!
//! Tolerances ([`Tolerance`]):
//! - relative/absolute (default relative 1e-2, absolute 1e-8): right when
//!   `max_i |a_i − e_i| ≤ max(relative · s, absolute)`, `s = max_i |e_i|`;
//! - `sigfigs = d` and `decimals = d`: PrairieLearn's `sigfig` and `decdig` comparisons,
//!   component by component: `|a − e| < 0.51 · 10^−m` with `m = d − 1 − ⌊log₁₀|e|⌋`
//!   (`m = d − 1` for `e = 0`), resp. `m = d`;
//! - a yes/no answer is right when it is the same.
//!
//! Invariant: a diagnosis is claimed only when the mistake's result differs from the correct
//! value beyond the tolerance *and* the answer is within the tolerance of that result; single
//! mistakes are listed before pairs, so the simpler explanation is preferred when both fit.

use crate::error::{Error, excerpt};
use crate::exercise::format::RawValue;
use crate::exercise::mistakes::{self, Mistakes, Outcome};
use crate::exercise::quantity::Value;
use crate::exercise::question::{Exercise, Question, read_value};
use crate::exercise::solution::solve_question;
use crate::exercise::solve::{Route, evaluate};
use crate::exercise::source::Source;
use serde::Serialize;
use std::collections::BTreeMap;
use toml::Spanned;

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Tolerance {
    Relative {
        relative: f64,
        absolute: f64,
    },
    /// PrairieLearn's `comparison="sigfig"`.
    SigFigs {
        sigfigs: u32,
    },
    /// PrairieLearn's `comparison="decdig"`.
    Decimals {
        decimals: u32,
    },
}

/// `0.51 · 10^−m`: PrairieLearn's half-unit (with a little room) in the m-th decimal.
fn half_unit(m: i32) -> f64 {
    0.51 * 10f64.powi(-m)
}

impl Tolerance {
    /// The common answer-checker default.
    pub const DEFAULT: Tolerance = Tolerance::Relative {
        relative: 1e-2,
        absolute: 1e-8,
    };

    /// The largest difference allowed from `expected` (for digits, from its smallest
    /// component, so that "within" is never overstated).
    pub fn allowed(&self, expected: Value) -> f64 {
        let components = expected.components();
        match *self {
            Tolerance::Relative { relative, absolute } => {
                let size = components.iter().fold(0.0, |m: f64, c| m.max(c.abs()));
                (relative * size).max(absolute)
            }
            _ => components
                .iter()
                .map(|&e| self.allowed_for(e))
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// For the digit tolerances, the bound for one component `e` (not reached: `<`).
    fn allowed_for(&self, e: f64) -> f64 {
        match *self {
            Tolerance::SigFigs { sigfigs } => {
                let d = sigfigs as i32;
                let m = if e == 0.0 {
                    d - 1
                } else {
                    d - 1 - e.abs().log10().floor() as i32
                };
                half_unit(m)
            }
            Tolerance::Decimals { decimals } => half_unit(decimals as i32),
            Tolerance::Relative { .. } => self.allowed(Value::Scalar(e)),
        }
    }

    /// Whether `answer` is within the tolerance of `expected`.
    pub fn accepts(&self, answer: Value, expected: Value) -> bool {
        if let (Value::Boolean(a), Value::Boolean(e)) = (answer, expected) {
            return a == e;
        }
        match self {
            Tolerance::Relative { .. } => difference(answer, expected) <= self.allowed(expected),
            _ => {
                let (a, e) = (answer.components(), expected.components());
                a.len() == e.len()
                    && a.iter()
                        .zip(&e)
                        .all(|(a, e)| (a - e).abs() < self.allowed_for(*e))
            }
        }
    }

    pub fn describe(&self) -> String {
        match self {
            Tolerance::Relative { relative, absolute } => {
                format!("relative {relative:e}, absolute {absolute:e}")
            }
            Tolerance::SigFigs { sigfigs } => format!("{sigfigs} significant figures"),
            Tolerance::Decimals { decimals } => format!("{decimals} decimals"),
        }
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

/// A mistake (or a pair) the answer matches.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagnosis {
    /// The first (or only) mistake.
    pub mistake: crate::exercise::Mistake,
    /// The second mistake of a pair.
    pub also: Option<crate::exercise::Mistake>,
    /// What the question gives when the mistake(s) are made.
    pub value: Value,
    pub message: String,
}

impl Diagnosis {
    pub fn mistakes(&self) -> Mistakes {
        Mistakes {
            first: self.mistake,
            second: self.also,
        }
    }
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

/// The correct value of a question (values only; `solution::solve_question` has the forms).
pub fn correct_value(question: &Question) -> Result<Value, Error> {
    evaluate(question, &question.givens, &Route::reference(question))
        .map(|c| c.value())
        .map_err(|e| e.within(&question.context()))
}

/// The mistakes the answer matches (see the module's invariant): single mistakes first,
/// then pairs, each group the closest first.
pub fn diagnose(question: &Question, expected: Value, answer: Value) -> Vec<Diagnosis> {
    diagnose_among(question, &mistakes::results(question), expected, answer)
}

/// [`diagnose`] with the mistakes' results already computed (grading a class).
pub fn diagnose_among(
    question: &Question,
    results: &[Outcome],
    expected: Value,
    answer: Value,
) -> Vec<Diagnosis> {
    let tol = question.tolerance;
    let mut found: Vec<Diagnosis> = results
        .iter()
        .filter(|o| !tol.accepts(o.value, expected) && tol.accepts(answer, o.value))
        .map(|o| Diagnosis {
            mistake: o.mistakes.first,
            also: o.mistakes.second,
            value: o.value,
            message: o.mistakes.describe(question.quantity),
        })
        .collect();
    found.sort_by(|a, b| {
        let pair = |d: &Diagnosis| d.also.is_some();
        pair(a)
            .cmp(&pair(b))
            .then(difference(answer, a.value).total_cmp(&difference(answer, b.value)))
    });
    found
}

/// Judges one answer (already read) against the question's correct value.
pub fn judge(question: &Question, expected: Value, answer: Value, answer_text: &str) -> Verdict {
    let correct = question.tolerance.accepts(answer, expected);
    let results = if correct {
        Vec::new()
    } else {
        mistakes::results(question)
    };
    judge_among(question, &results, expected, answer, answer_text)
}

/// [`judge`] with the mistakes' results already computed.
pub fn judge_among(
    question: &Question,
    results: &[Outcome],
    expected: Value,
    answer: Value,
    answer_text: &str,
) -> Verdict {
    let tol = question.tolerance;
    let correct = tol.accepts(answer, expected);
    Verdict {
        id: question.id.clone(),
        answer_text: excerpt(answer_text),
        answer,
        expected,
        expected_closed_form: None,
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
                    format!(
                        "no question `{}`; the questions are {}",
                        excerpt(&a.id),
                        excerpt(&ids.join(", "))
                    ),
                )
            })?;
            let answer = read_value(question.kind(), &a.text, &a.origin)?;
            let solution = solve_question(question)?;
            let mut verdict = judge(question, solution.value, answer, &a.text);
            verdict.expected_closed_form = solution.closed_form;
            Ok(verdict)
        })
        .collect()
}

/// `ID=VALUE` as typed after `--answer`.
pub fn parse_answer_flag(flag: &str) -> Result<Answer, Error> {
    let (id, text) = flag
        .split_once('=')
        .ok_or_else(|| Error::input("--answer", format!("`{}`: expected ID=VALUE", excerpt(flag))))?;
    Ok(Answer {
        id: id.trim().to_string(),
        text: text.trim().to_string(),
        origin: format!("--answer {}", excerpt(id.trim())),
    })
}

/// An answers file: `id = value` per line (a number, an expression string, an array, or
/// `true` / `false`).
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
    /// The verdict's tolerance clause: `tolerance relative 1e-2, absolute 1e-8: |difference|
    /// 0.00000 ≤ 0.00707`, or `2 significant figures: |difference| 0.00355 < 0.00510`.
    fn tolerance_clause(&self) -> String {
        let difference = crate::illum::report::number(self.difference.min(f64::MAX));
        let (within, beyond) = match self.tolerance {
            Tolerance::Relative { .. } => (" ≤ ", " > "),
            _ => (" < ", " ≥ "),
        };
        let sign = if self.correct { within } else { beyond };
        match (self.answer, self.tolerance) {
            (Value::Boolean(_), _) => "a yes/no answer must be the same".to_string(),
            (_, Tolerance::Relative { .. }) => format!(
                "tolerance {}: |difference| {difference}{sign}{}",
                self.tolerance.describe(),
                format_allowed(self.allowed)
            ),
            _ => format!(
                "tolerance {}: |difference| {difference}{sign}{} per component",
                self.tolerance.describe(),
                format_allowed(self.allowed)
            ),
        }
    }

    /// One line: `diffuse: 0.8 is wrong (expected 0.70711 (= √2/2), …)`, and the diagnosis.
    pub fn lines(&self) -> Vec<String> {
        let expected = match &self.expected_closed_form {
            Some(form) => format!("{} (= {form})", self.expected.text()),
            None => self.expected.text(),
        };
        let tolerance = self.tolerance_clause();
        if self.correct {
            return vec![format!(
                "{}: {} is right (expected {expected}; {tolerance})",
                self.id, self.answer_text
            )];
        }
        let mut lines = vec![format!(
            "{}: {} is wrong: expected {expected} (answer {}; {tolerance})",
            self.id,
            self.answer_text,
            self.answer.text(),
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

    #[test]
    fn two_significant_figures_accept_0_35_for_root_2_over_4() {
        let t = Tolerance::SigFigs { sigfigs: 2 };
        let e = Value::Scalar(2f64.sqrt() / 4.0);
        assert!(t.accepts(Value::Scalar(0.35), e));
        assert!(t.accepts(Value::Scalar(0.354), e));
        assert!(!t.accepts(Value::Scalar(0.34), e));
        assert!(!t.accepts(Value::Scalar(0.36), e));
        // 3 significant figures are stricter
        assert!(!Tolerance::SigFigs { sigfigs: 3 }.accepts(Value::Scalar(0.35), e));
    }

    #[test]
    fn decimals_count_places_after_the_point_whatever_the_size() {
        let t = Tolerance::Decimals { decimals: 2 };
        assert!(t.accepts(Value::Scalar(12.35), Value::Scalar(12.3456)));
        assert!(!t.accepts(Value::Scalar(12.33), Value::Scalar(12.3456)));
        assert!(t.accepts(Value::Scalar(0.0), Value::Scalar(0.004)));
    }

    /// PrairieLearn's `is_correct_scalar_sf` / `_dd`, transcribed, as the reference.
    fn prairielearn(sub: f64, tru: f64, digits: i32, sigfig: bool) -> bool {
        let n = if !sigfig {
            digits
        } else if tru == 0.0 {
            digits - 1
        } else {
            -(tru.abs().log10().floor() as i32) + (digits - 1)
        };
        let eps = 0.51 * 10f64.powi(-n);
        sub > tru - eps && sub < tru + eps
    }

    proptest! {
        #![proptest_config(crate::testing::config(256))]
        #[test]
        fn digit_tolerances_agree_with_prairielearns_comparisons(
            tru in -1e4f64..1e4, digits in 1u32..6, offset in -0.02f64..0.02, sigfig in any::<bool>()
        ) {
            let sub = tru + offset * tru.abs().max(1e-3);
            let t = if sigfig { Tolerance::SigFigs { sigfigs: digits } } else { Tolerance::Decimals { decimals: digits } };
            let ours = t.accepts(Value::Scalar(sub), Value::Scalar(tru));
            prop_assert_eq!(ours, prairielearn(sub, tru, digits as i32, sigfig));
        }

        #[test]
        fn the_checker_accepts_within_tolerance_and_rejects_outside(
            expected in -100.0f64..100.0, fraction in 0.0f64..0.999, sign in prop_oneof![Just(-1.0), Just(1.0)],
            relative in 1e-4f64..0.1,
        ) {
            let t = Tolerance::Relative { relative, absolute: 1e-8 };
            let e = Value::Scalar(expected);
            let allowed = t.allowed(e);
            prop_assert!(t.accepts(e, e));
            prop_assert!(t.accepts(Value::Scalar(expected + sign * fraction * allowed), e));
            prop_assert!(!t.accepts(Value::Scalar(expected + sign * (1.001 + fraction) * allowed), e));
        }
    }
}
