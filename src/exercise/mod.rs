//! The exercise solver and answer checker.
//!
//! In: an exercise file (TOML; the format is `exercises/README.md`): givens whose values may
//! be exact expressions (`"sqrt(3)/2"`), questions with an id, words, the quantity asked,
//! overrides and a tolerance; answers to check (`ID=VALUE`, an answers file, a class CSV).
//! Out: worked solutions ([`solve`]: text and JSON, with closed forms such as `√2/2`),
//! verdicts with diagnosed mistakes ([`check`]), class grades ([`grade`]).
//!
//! Pipeline: `format` (TOML with spans) → `givens` (numbers with their exact forms,
//! validated; `transform` applies a model matrix) → `question` (questions with their
//! conventions and needs checked) → `solve` (the value and the steps, on `model`, the Phong
//! sum under the question's conventions, tested equal to illum's evaluator under the
//! lecture's, and `interpolate`; steps in `lighting_steps` and `shading_steps`, shown by
//! `forms`) → `solution` / `check` (+ `mistakes`) / `grade`. Around them: `variants` (every
//! student their own numbers), `sheet` (printable sheets), `prairielearn` (the export).
//!
//! Invariants: bad input is an [`Error`](crate::Error) naming `file:line:column` and the
//! field, never a panic; an exact form shown is computed exactly (`crate::exact`), never
//! guessed from decimals; a diagnosis differs from the solution only by its mistake(s).

pub mod bundled;
pub mod check;
pub mod conventions;
pub mod csv;
pub mod export;
pub mod format;
pub mod forms;
pub mod givens;
pub mod grade;
pub mod interpolate;
mod lighting_steps;
pub mod mistakes;
pub mod model;
pub mod prairielearn;
pub mod quantity;
pub mod question;
mod shading_steps;
pub mod sheet;
pub mod solution;
pub mod solve;
pub mod source;
pub mod transform;
pub mod variants;

pub use check::{Answer, Diagnosis, Tolerance, Verdict, check};
pub use grade::{Grades, grade};
pub use mistakes::{Mistake, Mistakes};
pub use quantity::{Kind, Quantity, Value};
pub use question::{Exercise, Question};
pub use solution::{ExerciseSolution, Solution, solve};
pub use solve::Step;
pub use source::Source;
