//! Worked solutions of a whole exercise, as text a person reads and as JSON.
//!
//! In: an [`Exercise`].
//! Out: [`ExerciseSolution`]: per question a [`Solution`] (the steps, the value, its closed
//! form, the tolerance, whether the file's `expected` agrees); [`ExerciseSolution::text`]
//! and [`ExerciseSolution::json`] render it. The CLI only prints these.

use crate::error::Error;
use crate::exercise::check::Tolerance;
use crate::exercise::quantity::{Kind, Quantity, Value};
use crate::exercise::question::{Exercise, Question};
use crate::exercise::solve::{Route, Step, Work, compute};
use serde::Serialize;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Solution {
    pub id: String,
    pub text: Option<String>,
    pub quantity: Quantity,
    pub kind: Kind,
    /// 1-based, when the question is one light's.
    pub light: Option<usize>,
    pub channel: Option<&'static str>,
    /// The lighting term of a shading question.
    pub term: Option<Quantity>,
    /// The conventions that differ from the lecture's, as written (`clamp = true`).
    pub conventions: Vec<String>,
    pub overrides: Vec<String>,
    pub steps: Vec<Step>,
    pub value: Value,
    /// The value with 5 decimals.
    pub value_text: String,
    pub closed_form: Option<String>,
    pub tolerance: Tolerance,
    /// Whether the value agrees with the file's `expected`, when it gives one.
    pub expected_agrees: Option<bool>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExerciseSolution {
    pub path: String,
    pub title: Option<String>,
    pub source: Option<String>,
    pub note: Option<String>,
    pub solutions: Vec<Solution>,
}

/// Solves one question with its worked steps.
pub fn solve_question(question: &Question) -> Result<Solution, Error> {
    let mut work = Work::recording();
    let computed = compute(question, &question.givens, &Route::reference(question), &mut work)
        .map_err(|e| e.within(&question.context()))?;
    let value = computed.value();
    Ok(Solution {
        id: question.id.clone(),
        text: question.text.clone(),
        quantity: question.quantity,
        kind: question.kind(),
        light: question
            .light
            .filter(|_| question.quantity.may_pick_light())
            .map(|i| i + 1),
        channel: question.channel.map(|c| ["r", "g", "b"][c]),
        term: question.quantity.is_shading().then_some(question.term),
        conventions: question.conventions.written(),
        overrides: question.overrides.clone(),
        steps: work.steps,
        value_text: value.text(),
        closed_form: computed.closed_form(),
        value,
        tolerance: question.tolerance,
        expected_agrees: question.expected.map(|e| question.tolerance.accepts(value, e)),
    })
}

/// Solves every question of the exercise.
pub fn solve(exercise: &Exercise) -> Result<ExerciseSolution, Error> {
    Ok(ExerciseSolution {
        path: exercise.path.clone(),
        title: exercise.title.clone(),
        source: exercise.source.clone(),
        note: exercise.note.clone(),
        solutions: exercise
            .questions
            .iter()
            .map(solve_question)
            .collect::<Result<_, _>>()?,
    })
}

impl Solution {
    /// `0.70711 (= √2/2)`.
    pub fn answer(&self) -> String {
        match &self.closed_form {
            Some(form) => format!("{} (= {form})", self.value_text),
            None => self.value_text.clone(),
        }
    }

    fn heading(&self, index: usize) -> String {
        let mut what = vec![self.quantity.name().to_string()];
        what.extend(self.term.map(|t| format!("term {}", t.name())));
        what.extend(self.light.map(|l| format!("light {l}")));
        what.extend(self.channel.map(|c| format!("channel {c}")));
        let text = self.text.as_deref().map_or(String::new(), |t| format!(" — {t}"));
        format!("[{index}] {}{text}   ({})", self.id, what.join(", "))
    }

    pub fn lines(&self, index: usize) -> Vec<String> {
        let mut lines = vec![self.heading(index)];
        if !self.overrides.is_empty() {
            lines.push(format!("    with {}", self.overrides.join(", ")));
        }
        if !self.conventions.is_empty() {
            lines.push(format!("    conventions: {}", self.conventions.join(", ")));
        }
        for s in &self.steps {
            let pad = "  ".repeat(s.depth + 2);
            lines.push(match s.value.is_empty() {
                true => format!("{pad}{}", s.label),
                false => format!("{pad}{} = {}", s.label, s.value),
            });
        }
        lines.push(format!("    answer: {} = {}", self.id, self.answer()));
        match self.expected_agrees {
            Some(true) => lines.push("    (agrees with the file's expected answer)".into()),
            Some(false) => lines.push("    WARNING: differs from the file's expected answer".into()),
            None => {}
        }
        lines
    }
}

impl ExerciseSolution {
    /// The worked solution as a person reads it.
    pub fn text(&self) -> String {
        let mut lines = vec![format!(
            "Exercise: {} ({})",
            self.title.as_deref().unwrap_or("untitled"),
            self.path
        )];
        if let Some(s) = &self.source {
            lines.push(format!("Source: {s}"));
        }
        if let Some(n) = &self.note {
            lines.push(format!("Note: {}", n.trim()));
        }
        for (i, s) in self.solutions.iter().enumerate() {
            lines.push(String::new());
            lines.extend(s.lines(i + 1));
        }
        lines.join("\n") + "\n"
    }

    /// The solution for machines.
    pub fn json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("solutions serialize")
    }

    /// One line per question: `id = value (= form)`.
    pub fn summary(&self) -> Vec<String> {
        self.solutions
            .iter()
            .map(|s| format!("{} = {}", s.id, s.answer()))
            .collect()
    }
}
