//! Variants: every student their own numbers.
//!
//! In: an exercise whose `[variants]` table names givens by dotted path (`k_d`, `n`,
//! `lights.1.direction`, `camera`) with `{ choose = [...] }` or
//! `{ range = [lo, hi], step = s }`, and optionally `require = ["n_dot_l > 0", ...]`; a seed.
//! Out: a [`Variant`]: the values drawn, and the concrete exercise: the file's own text
//! with those values written in (comments and layout kept) and `[variants]` removed, valid
//! TOML that `solve` and `check` accept, parsed.
//!
//! Drawing (`generator.rs` has the generator's full specification): the keys in the
//! alphabetical order of their paths, each an index `below(count)` from SplitMix64 seeded
//! with the seed; when a `require` fails, the next draw from the same stream, up to
//! [`MAX_ATTEMPTS`]. The same seed gives the same exercise on every machine.
//!
//! Invariants: a key must name a given the file writes (a variant changes numbers, not the
//! shape of the exercise); every `choose` value is checked when the file is read (an error
//! names its line); an empty range, or a `require` no draw meets, is an error.

pub mod generator;
pub mod require;
pub mod rewrite;

use crate::error::{Error, excerpt};
use crate::exact::Rational;
use crate::exercise::check::correct_value;
use crate::exercise::question::Exercise;
use crate::exercise::source::Source;
use generator::SplitMix64;
use require::{Requirement, Subject};
use rewrite::{Segment, parse_path, path_text};
use std::collections::BTreeMap;
use toml_edit::{DocumentMut, Item, Value};

/// Draws tried before a `require` is declared unsatisfiable.
pub const MAX_ATTEMPTS: usize = 1000;
/// The most values a `range` may have.
pub const MAX_RANGE_VALUES: i128 = 1_000_000;

/// One key of `[variants]`: its path and its possible values.
#[derive(Clone, Debug)]
pub struct VariantKey {
    pub path: Vec<Segment>,
    /// `file:line:column` of the key.
    pub location: String,
    pub choices: Choices,
}

#[derive(Clone, Debug)]
pub enum Choices {
    /// `choose = [...]`, as written.
    Listed(Vec<Value>),
    /// `range = [lo, hi], step = s`: `(lo + i·s)` for `i` in `0..count`, in units of
    /// `10^−decimals` (exact decimal arithmetic).
    Range {
        low: i128,
        step: i128,
        count: i128,
        decimals: u32,
    },
}

impl Choices {
    pub fn count(&self) -> u64 {
        match self {
            Choices::Listed(v) => v.len() as u64,
            Choices::Range { count, .. } => *count as u64,
        }
    }

    /// The `index`-th value as TOML.
    pub fn value(&self, index: u64) -> Value {
        match self {
            Choices::Listed(values) => values[index as usize].clone(),
            Choices::Range {
                low, step, decimals, ..
            } => {
                let units = low + step * index as i128;
                if *decimals == 0 {
                    return Value::from(units as i64);
                }
                let scale = 10i128.pow(*decimals);
                let sign = if units < 0 { "-" } else { "" };
                let (whole, fraction) = (units.abs() / scale, units.abs() % scale);
                let text = format!("{sign}{whole}.{fraction:0width$}", width = *decimals as usize);
                Value::from(text.parse::<f64>().expect("a decimal"))
            }
        }
    }
}

/// The `[variants]` table of an exercise.
#[derive(Clone, Debug)]
pub struct Variants {
    /// Sorted by path.
    pub keys: Vec<VariantKey>,
    pub require: Vec<(Requirement, String)>,
    /// The file as a document (the base of every variant).
    document: DocumentMut,
}

/// A drawn variant.
#[derive(Clone, Debug)]
pub struct Variant {
    pub seed: u64,
    /// Which draw met the requirements (1 = the first).
    pub attempts: usize,
    /// `path = value` as written into the file.
    pub values: Vec<(String, String)>,
    /// The concrete exercise file.
    pub text: String,
    pub exercise: Exercise,
}

fn fail(
    source: &Source,
    span: Option<std::ops::Range<usize>>,
    key: &str,
    message: impl Into<String>,
) -> Error {
    match span {
        Some(span) => source.error(&span, key, message),
        None => Error::input(format!("{}: {key}", source.path), message),
    }
}

/// `x` as an exact decimal: (units, decimals).
fn decimal(value: &Value) -> Option<Rational> {
    match value {
        Value::Integer(i) => Some(Rational::integer(i128::from(*i.value()))),
        Value::Float(f) => Rational::from_decimal(&f.value().to_string().replace('-', "")).map(|r| {
            if *f.value() < 0.0 {
                r.neg().expect("fits")
            } else {
                r
            }
        }),
        _ => None,
    }
}

fn decimals_of(r: Rational) -> Option<u32> {
    (0..=12).find(|d| {
        r.mul(Rational::integer(10i128.pow(*d)))
            .is_some_and(|x| x.is_integer())
    })
}

fn range(source: &Source, table: &dyn toml_edit::TableLike, key: &str) -> Result<Choices, Error> {
    let span = |k: &str| table.get(k).and_then(|i| i.span());
    let bad = |message: &str| fail(source, span("range"), &format!("variants.{key}.range"), message);
    let bounds = table
        .get("range")
        .and_then(|i| i.as_array())
        .filter(|a| a.len() == 2)
        .ok_or_else(|| bad("expected [lo, hi] (two numbers)"))?;
    let step = table
        .get("step")
        .and_then(|i| i.as_value())
        .ok_or_else(|| bad("a range needs `step = s` (a number > 0)"))?;
    let numbers = [bounds.get(0), bounds.get(1), Some(step)].map(|v| v.and_then(decimal));
    let [Some(low), Some(high), Some(step)] = numbers else {
        return Err(bad(
            "lo, hi and step must be plain numbers (integers or decimals)",
        ));
    };
    let decimals = [low, high, step]
        .iter()
        .map(|r| decimals_of(*r))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| bad("more than 12 decimals"))?
        .into_iter()
        .max()
        .unwrap_or(0);
    let units = |r: Rational| {
        r.mul(Rational::integer(10i128.pow(decimals)))
            .map(|x| x.numerator())
    };
    let (Some(low), Some(high), Some(step)) = (units(low), units(high), units(step)) else {
        return Err(bad("the numbers are too large"));
    };
    if step <= 0 {
        return Err(bad("the step must be > 0"));
    }
    if high < low {
        return Err(bad("the range is empty: hi < lo"));
    }
    let count = (high - low) / step + 1;
    if count > MAX_RANGE_VALUES {
        return Err(bad(&format!("{count} values: at most {MAX_RANGE_VALUES}")));
    }
    Ok(Choices::Range {
        low,
        step,
        count,
        decimals,
    })
}

/// A leaf of `[variants]`: its dotted path and its table, or the span of what is there
/// instead of a table.
type Leaf<'t> = (
    String,
    Result<&'t dyn toml_edit::TableLike, Option<std::ops::Range<usize>>>,
);

/// Collects the leaves (`choose` / `range`) of `[variants]`, with their dotted paths.
fn leaves<'t>(table: &'t dyn toml_edit::TableLike, prefix: &str, out: &mut Vec<Leaf<'t>>) {
    for (key, item) in table.iter() {
        let path = if prefix.is_empty() {
            key.to_string()
        } else {
            format!("{prefix}.{key}")
        };
        if prefix.is_empty() && key == "require" {
            continue;
        }
        match item.as_table_like() {
            Some(t) if t.contains_key("choose") || t.contains_key("range") => out.push((path, Ok(t))),
            Some(t) => leaves(t, &path, out),
            None => out.push((path, Err(item.span()))),
        }
    }
}

impl Variants {
    /// The `[variants]` of `exercise`, checked; `None` when the file has none.
    pub fn read(exercise: &Exercise) -> Result<Option<Variants>, Error> {
        let source = &exercise.file;
        let parsed = toml_edit::ImDocument::parse(source.text.clone())
            .map_err(|e| Error::input(source.path.clone(), e.message().to_string()))?;
        let Some(item) = parsed.get("variants") else {
            return Ok(None);
        };
        let table = item
            .as_table_like()
            .ok_or_else(|| fail(source, item.span(), "variants", "expected a table"))?;
        let mut found = Vec::new();
        leaves(table, "", &mut found);
        let base: DocumentMut = parsed.clone().into_mut();
        let mut keys: Vec<VariantKey> = Vec::new();
        for (name, spec) in found {
            let spec = spec.map_err(|span| {
                fail(
                    source,
                    span,
                    &format!("variants.{name}"),
                    "expected { choose = [...] } or { range = [lo, hi], step = s }",
                )
            })?;
            keys.push(Variants::key(exercise, &base, &name, spec)?);
        }
        keys.sort_by(|a, b| a.path.cmp(&b.path));
        if let Some(w) = keys.windows(2).find(|w| w[0].path == w[1].path) {
            return Err(Error::input(
                &w[1].location,
                format!("variants.{}: the same given twice", path_text(&w[1].path)),
            ));
        }
        let require = Variants::requirements(exercise, table)?;
        let mut document = base;
        document.remove("variants");
        Ok(Some(Variants {
            keys,
            require,
            document,
        }))
    }

    fn key(
        exercise: &Exercise,
        base: &DocumentMut,
        name: &str,
        spec: &dyn toml_edit::TableLike,
    ) -> Result<VariantKey, Error> {
        let source = &exercise.file;
        let field = format!("variants.{name}");
        let span = spec.get("choose").or(spec.get("range")).and_then(|i| i.span());
        let location = match &span {
            Some(s) => source.location(s),
            None => source.path.clone(),
        };
        let path = parse_path(name).map_err(|m| fail(source, span.clone(), &field, m))?;
        let unknown: Vec<&str> = spec
            .iter()
            .map(|(k, _)| k)
            .filter(|k| !["choose", "range", "step"].contains(k))
            .collect();
        if !unknown.is_empty() || !(spec.contains_key("choose") ^ spec.contains_key("range")) {
            return Err(fail(
                source,
                span,
                &field,
                "expected { choose = [...] } or { range = [lo, hi], step = s }",
            ));
        }
        let choices = match spec.get("choose").map(Item::as_array) {
            Some(Some(list)) if !list.is_empty() => Choices::Listed(list.iter().cloned().collect()),
            Some(_) => return Err(fail(source, span, &field, "`choose` needs a non-empty array")),
            None => range(source, spec, name)?,
        };
        // every value must make a valid exercise: checked once, here (the table is kept,
        // so the lines of a message are the file's own)
        for index in 0..choices.count().min(1000) {
            let mut document = base.clone();
            let value = choices.value(index);
            if !rewrite::set(&mut document, &path, &value) {
                return Err(fail(
                    source,
                    span,
                    &field,
                    format!(
                        "`{}` is not a given written in [givens] (a variant changes a given's value)",
                        path_text(&path)
                    ),
                ));
            }
            let check = Exercise::parse(Source::new(source.path.clone(), document.to_string()));
            if let Err(e) = check {
                return Err(fail(
                    source,
                    span,
                    &field,
                    format!("with the value {}: {e}", excerpt(value.to_string().trim())),
                ));
            }
        }
        Ok(VariantKey {
            path,
            location,
            choices,
        })
    }

    fn requirements(
        exercise: &Exercise,
        table: &dyn toml_edit::TableLike,
    ) -> Result<Vec<(Requirement, String)>, Error> {
        let source = &exercise.file;
        let Some(item) = table.get("require") else {
            return Ok(Vec::new());
        };
        let span = item.span();
        let list = item.as_array().ok_or_else(|| {
            fail(
                source,
                span.clone(),
                "variants.require",
                "expected an array of strings",
            )
        })?;
        let is_id = |name: &str| exercise.question(name).is_some();
        list.iter()
            .map(|v| {
                let location = v.span().or(span.clone());
                let text = v
                    .as_str()
                    .ok_or_else(|| fail(source, location.clone(), "variants.require", "expected a string"))?;
                let requirement = Requirement::parse(text, &is_id)
                    .map_err(|m| fail(source, location.clone(), "variants.require", m))?;
                let place = location.map_or(source.path.clone(), |s| source.location(&s));
                Ok((requirement, place))
            })
            .collect()
    }

    /// The number of different variants (the product of the keys' counts, saturating).
    pub fn combinations(&self) -> u64 {
        self.keys
            .iter()
            .fold(1u64, |n, k| n.saturating_mul(k.choices.count()))
    }

    /// The variant for `seed`.
    pub fn draw(&self, exercise: &Exercise, seed: u64) -> Result<Variant, Error> {
        let mut generator = SplitMix64::new(seed);
        let mut last_failure = String::new();
        for attempt in 1..=MAX_ATTEMPTS {
            let picks: Vec<u64> = self
                .keys
                .iter()
                .map(|k| generator.below(k.choices.count()))
                .collect();
            match self.build(exercise, seed, attempt, &picks) {
                Ok(Ok(variant)) => return Ok(variant),
                Ok(Err(failure)) => last_failure = failure,
                Err(e) => return Err(e),
            }
        }
        let requirements: Vec<&str> = self.require.iter().map(|(r, _)| r.text.as_str()).collect();
        let location = self
            .require
            .first()
            .map_or(exercise.path.clone(), |(_, place)| place.clone());
        Err(Error::input(
            format!("{location}: variants.require"),
            format!(
                "no variant meets [{}] in {MAX_ATTEMPTS} draws from seed {seed} (the last: {last_failure})",
                requirements.join(", ")
            ),
        ))
    }

    /// The exercise for one draw: `Ok(Err(why))` when it is degenerate or fails a `require`.
    fn build(
        &self,
        exercise: &Exercise,
        seed: u64,
        attempts: usize,
        picks: &[u64],
    ) -> Result<Result<Variant, String>, Error> {
        let mut document = self.document.clone();
        let mut values = Vec::new();
        for (key, &pick) in self.keys.iter().zip(picks) {
            let value = key.choices.value(pick);
            rewrite::set(&mut document, &key.path, &value);
            values.push((path_text(&key.path), value.to_string().trim().to_string()));
        }
        let name = format!("{} (variant, seed {seed})", exercise.path);
        let body = document.to_string();
        let text = format!(
            "# A variant of {} (seed {seed}), written by `shadelab variant`: the values of its\n\
             # [variants] drawn into the givens and the table removed.\n{body}",
            exercise.path
        );
        let variant = match Exercise::parse(Source::new(name.clone(), text.clone())) {
            Ok(e) => e,
            Err(e) => return Ok(Err(e.to_string())),
        };
        if let Some(failure) = self.unmet(&variant, &document, &name) {
            return Ok(Err(failure));
        }
        Ok(Ok(Variant {
            seed,
            attempts,
            values,
            text,
            exercise: variant,
        }))
    }

    /// The first requirement the variant does not meet, described.
    fn unmet(&self, variant: &Exercise, document: &DocumentMut, name: &str) -> Option<String> {
        if self.require.is_empty() {
            return None;
        }
        // quantities are asked as extra questions appended to a copy of the variant
        let mut probe = document.clone();
        let mut extra = toml_edit::ArrayOfTables::new();
        for (i, (r, _)) in self.require.iter().enumerate() {
            if let Subject::Quantity { quantity, light } = &r.subject {
                let mut t = toml_edit::Table::new();
                t.insert("id", toml_edit::value(format!("shadelab_require_{i}")));
                t.insert("quantity", toml_edit::value(quantity.name()));
                if let Some(k) = light {
                    t.insert("light", toml_edit::value(*k as i64));
                }
                extra.push(t);
            }
        }
        if let Some(questions) = probe.get_mut("questions").and_then(Item::as_array_of_tables_mut) {
            for t in extra.iter() {
                questions.push(t.clone());
            }
        }
        let probe = match Exercise::parse(Source::new(name, probe.to_string())) {
            Ok(p) => p,
            Err(e) => return Some(e.to_string()),
        };
        for (i, (r, _)) in self.require.iter().enumerate() {
            let id = match &r.subject {
                Subject::Question(id) => id.clone(),
                Subject::Quantity { .. } => format!("shadelab_require_{i}"),
            };
            let Some(question) = probe.question(&id).or_else(|| variant.question(&id)) else {
                return Some(format!("{}: no question `{id}`", r.text));
            };
            match correct_value(question) {
                Ok(value) if r.holds(value) => {}
                Ok(value) => return Some(format!("{} gives {}", r.text, value.text())),
                Err(e) => return Some(format!("{}: {e}", r.text)),
            }
        }
        None
    }
}

/// The variant of `exercise` for `seed` (an error when the file has no `[variants]`).
pub fn variant(exercise: &Exercise, seed: u64) -> Result<Variant, Error> {
    let variants = Variants::read(exercise)?.ok_or_else(|| {
        Error::input(
            exercise.path.clone(),
            "the file has no [variants] table (see exercises/README.md, \"Variants\")",
        )
    })?;
    variants.draw(exercise, seed)
}

/// The values of a variant as a JSON-friendly map.
pub fn values_map(variant: &Variant) -> BTreeMap<String, String> {
    variant.values.iter().cloned().collect()
}
