//! The exercise solver and answer checker.
//!
//! In: an exercise file (TOML; the format is `exercises/README.md`): givens whose values may
//! be exact expressions (`"sqrt(3)/2"`), questions with an id, words, the quantity asked,
//! overrides and a tolerance; answers to check (`ID=VALUE`, an answers file, a class CSV).
//! Out: worked solutions ([`solve`]: text and JSON, with closed forms such as `√2/2`),
//! verdicts with diagnosed mistakes ([`check`]), class grades ([`grade`]).
//!
//! Pipeline: `format` (TOML with spans) → `givens` (numbers, validated) → `question`
//! (questions with their needs checked) → `solve` (the value and the steps, on `model`, which
//! is illum's evaluator, and `interpolate`) → `solution` / `check` (+ `mistakes`) / `grade`.
//!
//! Invariants: bad input is an [`Error`](crate::Error) naming `file:line:column` and the
//! field, never a panic; every number a solution shows comes from illum's evaluator
//! (the mistakes' recomputations use a kernel tested to agree with it when faithful).

pub mod bundled;
pub mod check;
pub mod closed_form;
pub mod export;
pub mod format;
pub mod givens;
pub mod grade;
pub mod interpolate;
pub mod mistakes;
pub mod model;
pub mod quantity;
pub mod question;
pub mod solution;
pub mod solve;
pub mod source;

pub use check::{Answer, Diagnosis, Tolerance, Verdict, check};
pub use grade::{Grades, grade};
pub use mistakes::Mistake;
pub use quantity::{Kind, Quantity, Value};
pub use question::{Exercise, Question};
pub use solution::{ExerciseSolution, Solution, solve};
pub use solve::Step;
pub use source::Source;
