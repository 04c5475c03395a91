//! `require = ["n_dot_l > 0", "specular >= 0.05", "lights.2.n_dot_l > 0"]`: conditions a
//! variant must meet, so that no student gets a degenerate one.
//!
//! In: a condition as written: a name, a comparison (`>`, `>=`, `<`, `<=`, `==`, `!=`, or
//! `≥ ≤ ≠`), a number (an expression) or `true` / `false`. The name is a question id of the
//! file, or a quantity (`n_dot_l`, `v_dot_r`, `back_facing`, …; `lights.K.<quantity>` for
//! light K).
//! Out: [`Requirement`], and whether a value meets it (a vector or a colour: every
//! component does).

use crate::exercise::quantity::{Quantity, Value};
use crate::expr::parse_number;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Comparison {
    Greater,
    AtLeast,
    Less,
    AtMost,
    Equal,
    NotEqual,
}

/// What a condition is about.
#[derive(Clone, Debug, PartialEq)]
pub enum Subject {
    /// A question of the file, by id.
    Question(String),
    /// A quantity at the file's givens, for a light (1-based) when it is one light's.
    Quantity {
        quantity: Quantity,
        light: Option<usize>,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Requirement {
    pub text: String,
    pub subject: Subject,
    pub comparison: Comparison,
    /// The number compared with (1 / 0 for `true` / `false`).
    pub bound: f64,
}

const COMPARISONS: [(&str, Comparison); 9] = [
    (">=", Comparison::AtLeast),
    ("<=", Comparison::AtMost),
    ("==", Comparison::Equal),
    ("!=", Comparison::NotEqual),
    ("≥", Comparison::AtLeast),
    ("≤", Comparison::AtMost),
    ("≠", Comparison::NotEqual),
    (">", Comparison::Greater),
    ("<", Comparison::Less),
];

fn subject(name: &str, is_id: &dyn Fn(&str) -> bool) -> Result<Subject, String> {
    if is_id(name) {
        return Ok(Subject::Question(name.to_string()));
    }
    let (light, quantity_name) = match name.strip_prefix("lights.").and_then(|r| r.split_once('.')) {
        Some((k, q)) => {
            let k: usize = k
                .parse()
                .ok()
                .filter(|k| *k >= 1)
                .ok_or_else(|| format!("`lights.{k}`: expected a light's number from 1"))?;
            (Some(k), q)
        }
        None => (None, name),
    };
    let quantity = Quantity::parse(quantity_name).ok_or_else(|| {
        format!(
            "`{name}` is neither a question id of the file nor a quantity (n_dot_l, v_dot_r, specular, …)"
        )
    })?;
    if light.is_some() && !quantity.may_pick_light() {
        return Err(format!("`{}` is not one light's", quantity.name()));
    }
    Ok(Subject::Quantity { quantity, light })
}

impl Requirement {
    /// Reads a condition; `is_id` says which names are the file's question ids.
    pub fn parse(text: &str, is_id: &dyn Fn(&str) -> bool) -> Result<Requirement, String> {
        let (at, symbol, comparison) = COMPARISONS
            .iter()
            .filter_map(|(s, c)| text.find(s).map(|at| (at, *s, *c)))
            .min_by_key(|(at, s, _)| (*at, std::cmp::Reverse(s.len())))
            .ok_or_else(|| format!("`{text}`: expected NAME > NUMBER (or >=, <, <=, ==, !=)"))?;
        let (name, bound) = (text[..at].trim(), text[at + symbol.len()..].trim());
        let bound = match bound {
            "true" => 1.0,
            "false" => 0.0,
            expression => parse_number(expression, "").map_err(|e| format!("`{text}`: {e}"))?,
        };
        Ok(Requirement {
            text: text.to_string(),
            subject: subject(name, is_id)?,
            comparison,
            bound,
        })
    }

    /// Whether `value` meets the condition (every component of a vector or colour).
    pub fn holds(&self, value: Value) -> bool {
        value.components().iter().all(|&x| match self.comparison {
            Comparison::Greater => x > self.bound,
            Comparison::AtLeast => x >= self.bound,
            Comparison::Less => x < self.bound,
            Comparison::AtMost => x <= self.bound,
            Comparison::Equal => x == self.bound,
            Comparison::NotEqual => x != self.bound,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(name: &str) -> bool {
        name == "diffuse"
    }

    #[test]
    fn conditions_name_questions_or_quantities() {
        let r = Requirement::parse("n_dot_l > 0", &ids).unwrap();
        assert_eq!(
            r.subject,
            Subject::Quantity {
                quantity: Quantity::NDotL,
                light: None
            }
        );
        assert_eq!(r.comparison, Comparison::Greater);
        let r = Requirement::parse("lights.2.v_dot_r >= 1/2", &ids).unwrap();
        assert_eq!(
            r.subject,
            Subject::Quantity {
                quantity: Quantity::VDotR,
                light: Some(2)
            }
        );
        assert_eq!((r.comparison, r.bound), (Comparison::AtLeast, 0.5));
        let r = Requirement::parse("diffuse ≠ 0", &ids).unwrap();
        assert_eq!(r.subject, Subject::Question("diffuse".into()));
        assert!(r.holds(Value::Scalar(0.1)) && !r.holds(Value::Scalar(0.0)));
        let r = Requirement::parse("back_facing == false", &ids).unwrap();
        assert!(r.holds(Value::Boolean(false)));
    }

    #[test]
    fn nonsense_is_refused_with_a_reason() {
        assert!(
            Requirement::parse("n_dot_l", &ids)
                .unwrap_err()
                .contains("expected NAME")
        );
        assert!(
            Requirement::parse("glossy > 0", &ids)
                .unwrap_err()
                .contains("neither")
        );
        assert!(
            Requirement::parse("lights.1.ambient > 0", &ids)
                .unwrap_err()
                .contains("not one light")
        );
        assert!(Requirement::parse("n_dot_l > x", &ids).is_err());
    }
}
