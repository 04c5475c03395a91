//! How computed values are shown: `0.70711 (= √2/2)`, the exact form beside the decimals.
//!
//! In: values computed with their exact forms ([`Num`], [`Triple`]), as a [`Computed`].
//! Out: the text of a value (5 decimals), its exact form when it has a short one, and the
//! plain [`Value`] answers are checked against.
//!
//! Invariant: a form shown is the exact value the solver computed (see `crate::exact`):
//! nothing is recognized from decimals. A form is shown when every component has one, it
//! has at most [`MAX_FORM_TERMS`] terms and [`MAX_FORM_CHARS`] characters, and it is not
//! just integers (which the decimals already say).

use crate::exact::{Exact, Num, Triple};
use crate::exercise::quantity::Value;
use crate::illum::report::number;
use crate::math::Rgb;

/// More terms than this and a form is too long to help (`√2/4 + √6/4` has two).
pub const MAX_FORM_TERMS: usize = 4;
/// A longer form than this is not shown.
pub const MAX_FORM_CHARS: usize = 40;

/// The exact form of `n`, when it is known and short enough to show.
pub fn form(n: &Num) -> Option<String> {
    let Exact::Known(surd) = &n.exact else {
        return None;
    };
    let text = surd.to_string();
    (surd.terms().len() <= MAX_FORM_TERMS && text.chars().count() <= MAX_FORM_CHARS).then_some(text)
}

/// A given number as a person writes it: its exact form (`0`, `√2/2`, `7/20`), else 5 decimals.
pub fn given(n: &Num) -> String {
    form(n).unwrap_or_else(|| number(n.value))
}

/// `(x, y, z)` of [`given`]s.
pub fn given_vector(v: &Triple) -> String {
    let [x, y, z] = v.components();
    format!("({}, {}, {})", given(x), given(y), given(z))
}

/// One [`given`] for a grey colour, `(r, g, b)` otherwise.
pub fn given_colour(c: &Triple) -> String {
    if c.is_grey() { given(&c.x) } else { given_vector(c) }
}

/// A computed value with its exact form.
#[derive(Clone, Debug, PartialEq)]
pub enum Computed {
    Scalar(Num),
    Vector(Triple),
    Colour(Triple),
    Boolean(bool),
}

impl Computed {
    /// The value answers are checked against.
    pub fn value(&self) -> Value {
        match self {
            Computed::Scalar(x) => Value::Scalar(x.value),
            Computed::Vector(v) => Value::Vector(v.to_dvec3()),
            Computed::Colour(c) => Value::Colour(Rgb::from_channels(c.to_array())),
            Computed::Boolean(b) => Value::Boolean(*b),
        }
    }

    /// The exact form, when every component has one and not all are integers:
    /// `√2/2`, `(0, √2/2, √2/2)`, one form for a grey colour.
    pub fn closed_form(&self) -> Option<String> {
        let parts: Vec<&Num> = match self {
            Computed::Scalar(x) => vec![x],
            Computed::Colour(c) if c.is_grey() => vec![&c.x],
            Computed::Vector(v) | Computed::Colour(v) => v.components().to_vec(),
            Computed::Boolean(_) => return None,
        };
        if parts.iter().all(|p| p.is_exact_integer()) {
            return None;
        }
        let forms: Vec<String> = parts.iter().map(|p| form(p)).collect::<Option<_>>()?;
        Some(match forms.len() {
            1 => forms[0].clone(),
            _ => format!("({})", forms.join(", ")),
        })
    }

    /// `0.70711 (= √2/2)`.
    pub fn annotated(&self) -> String {
        let text = self.value().text();
        match self.closed_form() {
            Some(form) => format!("{text} (= {form})"),
            None => text,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;

    #[test]
    fn values_print_with_their_exact_forms() {
        let half_root_2 = Num::integer(2).sqrt() / Num::integer(2);
        assert_eq!(
            Computed::Scalar(half_root_2.clone()).annotated(),
            "0.70711 (= √2/2)"
        );
        let three_eighths = Num::rational(Rational::new(3, 8).unwrap());
        assert_eq!(
            Computed::Colour(Triple::splat(three_eighths)).annotated(),
            "0.37500 (= 3/8)"
        );
        let v = Triple::new(Num::zero(), half_root_2.clone(), half_root_2);
        assert_eq!(Computed::Vector(v).closed_form().unwrap(), "(0, √2/2, √2/2)");
        let y = Triple::new(Num::zero(), Num::one(), Num::zero());
        assert_eq!(Computed::Vector(y).closed_form(), None);
        assert_eq!(Computed::Scalar(Num::inexact(0.5)).closed_form(), None);
    }
}
