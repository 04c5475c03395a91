//! An exercise file read and validated into questions ready to solve.
//!
//! In: a [`Source`] holding an exercise file.
//! Out: [`Exercise`]: its title, source, note and [`Question`]s, each with its own givens
//! (the file's givens with the question's overrides), quantity, tolerance and location.
//!
//! Invariants: ids are unique and usable in `--answer ID=VALUE` and CSV headers; every given
//! a question's quantity needs is present (else an error naming the question and the key);
//! indices (`light`, `vertex`) are in range. Bad input never panics.

use crate::error::{Error, excerpt};
use crate::exercise::check::Tolerance;
use crate::exercise::format::{Field, RawExercise, RawGivens, RawQuestion};
use crate::exercise::givens::{Givens, Reader, Reading};
use crate::exercise::interpolate::{VertexNormalRule, vertex_normal};
use crate::exercise::quantity::{Kind, Need, Quantity, SHADING_TERMS, Value};
use crate::exercise::source::Source;
use crate::math::Rgb;
use glam::DVec3;
use std::ops::Range;
use std::sync::Arc;
use toml::Spanned;

#[derive(Clone, Debug)]
pub struct Exercise {
    pub path: String,
    pub title: Option<String>,
    pub source: Option<String>,
    pub note: Option<String>,
    pub questions: Vec<Question>,
}

#[derive(Clone, Debug)]
pub struct Question {
    pub id: String,
    pub text: Option<String>,
    pub quantity: Quantity,
    /// 0-based; `None` for "all lights" (diffuse, specular).
    pub light: Option<usize>,
    /// 0, 1, 2 for r, g, b.
    pub channel: Option<usize>,
    /// 0-based, for `vertex_normal`.
    pub vertex: Option<usize>,
    /// The lighting term a shading quantity reports.
    pub term: Quantity,
    pub tolerance: Tolerance,
    pub expected: Option<Value>,
    /// `file:line:column` of the question.
    pub location: String,
    /// The overrides as written, `key = value`.
    pub overrides: Vec<String>,
    pub givens: Givens,
    raw: RawGivens,
    file: Arc<Source>,
}

const CHANNELS: [&str; 3] = ["r", "g", "b"];

impl Exercise {
    /// Reads and validates an exercise file.
    pub fn read(path: &str) -> Result<Exercise, Error> {
        Exercise::parse(Source::read(path)?)
    }

    pub fn parse(source: Source) -> Result<Exercise, Error> {
        let raw: RawExercise = toml::from_str(&source.text).map_err(|e| source.toml_error(&e))?;
        let file = Arc::new(source);
        if raw.questions.is_empty() {
            return Err(Error::input(file.path.clone(), "the file has no [[questions]]"));
        }
        let mut questions: Vec<Question> = Vec::new();
        for (i, q) in raw.questions.iter().enumerate() {
            let question = Question::parse(&file, &raw.givens, q, i + 1)?;
            if questions.iter().any(|other| other.id == question.id) {
                let span = q.get_ref().id.span();
                return Err(file.error(&span, "id", format!("`{}` is used twice", question.id)));
            }
            questions.push(question);
        }
        Ok(Exercise {
            path: file.path.clone(),
            title: raw.title,
            source: raw.source,
            note: raw.note,
            questions,
        })
    }

    pub fn question(&self, id: &str) -> Option<&Question> {
        self.questions.iter().find(|q| q.id == id)
    }
}

/// Reads an answer or an expected value as the kind a question asks for.
pub fn read_value(kind: Kind, text: &str, field: &str) -> Result<Value, Error> {
    use crate::expr::{parse_number, parse_scalar_or_triple, parse_triple};
    Ok(match kind {
        Kind::Scalar => Value::Scalar(parse_number(text, field)?),
        Kind::Vector => Value::Vector(DVec3::from_array(parse_triple(text, field)?)),
        Kind::Colour => Value::Colour(Rgb::from_channels(parse_scalar_or_triple(text, field)?)),
    })
}

struct Parse<'a> {
    file: &'a Arc<Source>,
    span: Range<usize>,
    field: String,
}

impl Parse<'_> {
    fn fail(&self, message: impl Into<String>) -> Error {
        self.file.error(&self.span, &self.field, message)
    }

    fn fail_at(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> Error {
        self.file.error(&span, &format!("{}.{key}", self.field), message)
    }

    /// A 1-based index in `1..=count`, returned 0-based.
    fn index(&self, value: &Option<Spanned<i64>>, key: &str, count: usize) -> Result<Option<usize>, Error> {
        let Some(v) = value else { return Ok(None) };
        let i = *v.get_ref();
        if i < 1 || i as usize > count {
            return Err(self.fail_at(v.span(), key, format!("{i} is out of range: there are {count}")));
        }
        Ok(Some(i as usize - 1))
    }

    fn id(&self, raw: &RawQuestion) -> Result<String, Error> {
        let id = raw.id.get_ref().trim().to_string();
        let bad =
            id.is_empty() || id.contains(|c: char| c == '=' || c == ',' || c == '"' || c.is_whitespace());
        if bad {
            return Err(self.fail_at(
                raw.id.span(),
                "id",
                "expected a non-empty word without spaces, `=`, `,` or quotes",
            ));
        }
        Ok(id)
    }

    fn quantity(&self, raw: &RawQuestion) -> Result<Quantity, Error> {
        let name = raw.quantity.get_ref();
        Quantity::parse(name).ok_or_else(|| {
            self.fail_at(
                raw.quantity.span(),
                "quantity",
                format!("unknown quantity `{name}`; expected one of: {}", Quantity::list()),
            )
        })
    }

    fn term(&self, raw: &RawQuestion, quantity: Quantity) -> Result<Quantity, Error> {
        let Some(term) = &raw.term else {
            return Ok(Quantity::Total);
        };
        let parsed = Quantity::parse(term.get_ref()).filter(|t| SHADING_TERMS.contains(t));
        match parsed {
            Some(t) if quantity.is_shading() => Ok(t),
            Some(_) => Err(self.fail_at(
                term.span(),
                "term",
                "only gouraud, phong_shaded and flat take a term",
            )),
            None => Err(self.fail_at(
                term.span(),
                "term",
                "expected ambient, diffuse, specular or total",
            )),
        }
    }

    fn channel(&self, raw: &RawQuestion, quantity: Quantity) -> Result<Option<usize>, Error> {
        let Some(c) = &raw.channel else { return Ok(None) };
        if quantity.kind() != Kind::Colour {
            return Err(self.fail_at(c.span(), "channel", "only a colour has channels"));
        }
        match CHANNELS.iter().position(|n| n == c.get_ref()) {
            Some(i) => Ok(Some(i)),
            None => Err(self.fail_at(c.span(), "channel", "expected \"r\", \"g\" or \"b\"")),
        }
    }

    fn tolerance(&self, raw: &RawQuestion) -> Result<Tolerance, Error> {
        let Some(t) = &raw.tolerance else {
            return Ok(Tolerance::DEFAULT);
        };
        let given = t.get_ref();
        let tolerance = Tolerance {
            relative: given.relative.unwrap_or(Tolerance::DEFAULT.relative),
            absolute: given.absolute.unwrap_or(Tolerance::DEFAULT.absolute),
        };
        if [tolerance.relative, tolerance.absolute]
            .iter()
            .any(|v| !v.is_finite() || *v < 0.0)
        {
            return Err(self.fail_at(t.span(), "tolerance", "expected finite numbers ≥ 0"));
        }
        Ok(tolerance)
    }

    fn expected(&self, field: &Option<Field>, kind: Kind) -> Result<Option<Value>, Error> {
        let Some(f) = field else { return Ok(None) };
        let text = f.get_ref().written(&self.file.text[f.span()]);
        read_value(kind, &text, "").map(Some).map_err(|e| match e {
            Error::Expression { input, message, .. } => self.fail_at(
                f.span(),
                "expected",
                format!("cannot read `{}`: {message}", excerpt(&input)),
            ),
            other => other,
        })
    }

    /// Whether `givens` hold what `need` names.
    fn has(&self, need: Need, givens: &Givens, vertex: Option<usize>) -> bool {
        let triangle = givens.polygon.as_ref().is_some_and(|p| p.vertices.len() == 3);
        match need {
            Need::Normal => givens.normal.is_some(),
            Need::Viewer => givens.viewer.is_some(),
            Need::Lights => !givens.lights.is_empty(),
            Need::AmbientIntensity => givens.ambient_intensity.is_some(),
            Need::KA => givens.k_a.is_some(),
            Need::KD => givens.k_d.is_some(),
            Need::KS => givens.k_s.is_some(),
            Need::Shininess => givens.n.is_some(),
            Need::Transmission => givens.transmitted_intensity.is_some() && givens.k_t.is_some(),
            Need::Polygon => givens.polygon.is_some(),
            Need::Triangle => triangle,
            Need::Point => givens.point.is_some(),
            Need::FaceNormals => vertex
                .and_then(|v| givens.vertices.get(v))
                .is_some_and(|v| !v.face_normals.is_empty()),
            Need::VertexNormals => givens
                .vertices
                .iter()
                .all(|v| v.normal.is_some() || !v.face_normals.is_empty()),
        }
    }

    fn check_needs(
        &self,
        quantity: Quantity,
        term: Quantity,
        givens: &Givens,
        vertex: Option<usize>,
    ) -> Result<(), Error> {
        for need in quantity.needs(term) {
            if !self.has(need, givens, vertex) {
                return Err(self.fail(format!(
                    "the quantity `{}` needs {}, which is not given",
                    quantity.name(),
                    need.key()
                )));
            }
        }
        let cancelling = givens.vertices.iter().position(|v| {
            v.normal.is_none()
                && !v.face_normals.is_empty()
                && vertex_normal(&v.face_normals, VertexNormalRule::Lecture).is_none()
        });
        match cancelling {
            Some(i) => Err(self.fail(format!(
                "the face normals of vertex {} cancel: their sum is zero, so the vertex normal has no direction",
                i + 1
            ))),
            None => Ok(()),
        }
    }

    fn light(&self, raw: &RawQuestion, quantity: Quantity, lights: usize) -> Result<Option<usize>, Error> {
        if let Some(l) = &raw.light
            && !quantity.may_pick_light()
        {
            return Err(self.fail_at(
                l.span(),
                "light",
                format!("`{}` is not one light's", quantity.name()),
            ));
        }
        let light = self.index(&raw.light, "light", lights)?;
        Ok(if quantity.per_light() {
            Some(light.unwrap_or(0))
        } else {
            light
        })
    }
}

impl Question {
    fn parse(
        file: &Arc<Source>,
        base: &RawGivens,
        spanned: &Spanned<RawQuestion>,
        n: usize,
    ) -> Result<Question, Error> {
        let raw = spanned.get_ref();
        let p = Parse {
            file,
            span: spanned.span(),
            field: format!("questions[{n}] (id = {})", raw.id.get_ref()),
        };
        let id = p.id(raw)?;
        let quantity = p.quantity(raw)?;
        let merged = match &raw.overrides {
            Some(over) => base.overridden_by(over),
            None => base.clone(),
        };
        let reader = Reader {
            source: file,
            reading: Reading::Exact,
        };
        let givens = reader.givens(&merged)?;
        let term = p.term(raw, quantity)?;
        let vertex = p.index(&raw.vertex, "vertex", givens.vertices.len())?;
        if quantity == Quantity::VertexNormal && vertex.is_none() {
            return Err(p.fail("a vertex_normal question needs `vertex = k` (1-based)"));
        }
        p.check_needs(quantity, term, &givens, vertex)?;
        let channel = p.channel(raw, quantity)?;
        let kind = if channel.is_some() {
            Kind::Scalar
        } else {
            quantity.kind()
        };
        Ok(Question {
            light: p.light(raw, quantity, givens.lights.len())?,
            tolerance: p.tolerance(raw)?,
            expected: p.expected(&raw.expected, kind)?,
            overrides: raw
                .overrides
                .as_ref()
                .map_or(Vec::new(), |o| written_keys(file, o)),
            location: file.location(&spanned.span()),
            id,
            text: raw.text.clone(),
            quantity,
            channel,
            vertex,
            term,
            givens,
            raw: merged,
            file: file.clone(),
        })
    }

    /// The kind of value the answer is (a scalar when one channel is asked).
    pub fn kind(&self) -> Kind {
        if self.channel.is_some() {
            Kind::Scalar
        } else {
            self.quantity.kind()
        }
    }

    /// The givens read again in another mode (`None` when they cannot be read that way).
    pub fn givens_read(&self, reading: Reading) -> Option<Givens> {
        let reader = Reader {
            source: &self.file,
            reading,
        };
        reader.givens(&self.raw).ok()
    }

    /// `path:line:column: questions[k] (id = …)`, for errors while solving.
    pub fn context(&self) -> String {
        format!("{}: question `{}`", self.location, self.id)
    }
}

/// `key = value` for each key of an overrides table, as written in the file.
fn written_keys(file: &Source, over: &RawGivens) -> Vec<String> {
    over.written()
        .into_iter()
        .map(|(key, span)| {
            format!(
                "{key} = {}",
                file.text[span].split_whitespace().collect::<Vec<_>>().join(" ")
            )
        })
        .collect()
}
