//! An exercise file read and validated into questions ready to solve.
//!
//! In: a [`Source`] holding an exercise file.
//! Out: [`Exercise`]: its title, source, note, conventions and [`Question`]s, each with its
//! own givens (the file's givens with the question's overrides), conventions (the file's
//! with the question's), quantity, tolerance and location.
//!
//! Invariants: ids are unique and usable in `--answer ID=VALUE` and CSV headers; every given
//! a question's quantity needs is present (else an error naming the question and the key);
//! indices (`light`, `vertex`) are in range. Bad input never panics. Reading is linear in
//! the file's size (ids are checked with a hash set, locations by binary search).

use crate::error::{Error, excerpt};
use crate::exercise::check::Tolerance;
use crate::exercise::conventions;
use crate::exercise::format::{Field, RawExercise, RawGivens, RawQuestion, RawTolerance, RawValue};
use crate::exercise::givens::{Givens, Reader, Reading};
use crate::exercise::interpolate::{VertexNormalRule, vertex_normal};
use crate::exercise::quantity::{Kind, Need, Quantity, SHADING_TERMS, Value};
use crate::exercise::source::{ECHO_LIMIT, Source, cut_to};
use crate::illum::{Conventions, FaceNormal};
use crate::math::Rgb;
use glam::DVec3;
use std::collections::HashMap;
use std::ops::Range;
use std::sync::Arc;
use toml::Spanned;

#[derive(Clone, Debug)]
pub struct Exercise {
    pub path: String,
    pub title: Option<String>,
    pub source: Option<String>,
    pub note: Option<String>,
    /// The file's `[conventions]` (each question may change them).
    pub conventions: Conventions,
    pub questions: Vec<Question>,
    /// The file as read (variants rewrite it).
    pub file: Arc<Source>,
    index: HashMap<String, usize>,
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
    pub conventions: Conventions,
    pub expected: Option<Value>,
    /// `file:line:column` of the question.
    pub location: String,
    /// The overrides as written, `key = value`.
    pub overrides: Vec<String>,
    /// Shared by the questions without overrides (read once).
    pub givens: Arc<Givens>,
    raw: Arc<RawGivens>,
    file: Arc<Source>,
}

/// The file's own givens, read once for every question without overrides.
struct Base<'a> {
    raw: Arc<RawGivens>,
    givens: std::cell::OnceCell<Result<Arc<Givens>, Error>>,
    file: &'a Arc<Source>,
}

impl Base<'_> {
    fn givens(&self) -> Result<Arc<Givens>, Error> {
        self.givens
            .get_or_init(|| Reader::exact(self.file).givens(&self.raw).map(Arc::new))
            .clone()
    }
}

const CHANNELS: [&str; 3] = ["r", "g", "b"];

impl Exercise {
    /// Reads and validates an exercise file (`-`: standard input).
    pub fn read(path: &str) -> Result<Exercise, Error> {
        Exercise::parse(Source::read(path)?)
    }

    pub fn parse(source: Source) -> Result<Exercise, Error> {
        let raw: RawExercise = toml::from_str(&source.text).map_err(|e| source.toml_error(&e))?;
        let file = Arc::new(source);
        if raw.questions.is_empty() {
            return Err(Error::input(file.path.clone(), "the file has no [[questions]]"));
        }
        let conventions = match &raw.conventions {
            Some(c) => conventions::read(&file, Conventions::LECTURE, c.get_ref(), "conventions")?,
            None => Conventions::LECTURE,
        };
        let mut questions: Vec<Question> = Vec::with_capacity(raw.questions.len());
        let mut index: HashMap<String, usize> = HashMap::with_capacity(raw.questions.len());
        let base = Base {
            raw: Arc::new(raw.givens.clone()),
            givens: std::cell::OnceCell::new(),
            file: &file,
        };
        for (i, q) in raw.questions.iter().enumerate() {
            let question = Question::parse(&base, conventions, q, i + 1)?;
            if index.insert(question.id.clone(), i).is_some() {
                let span = q.get_ref().id.span();
                return Err(file.error(&span, "id", format!("`{}` is used twice", excerpt(&question.id))));
            }
            questions.push(question);
        }
        Ok(Exercise {
            path: file.path.clone(),
            title: raw.title,
            source: raw.source,
            note: raw.note,
            conventions,
            questions,
            file,
            index,
        })
    }

    pub fn question(&self, id: &str) -> Option<&Question> {
        self.index.get(id).map(|&i| &self.questions[i])
    }
}

/// Reads an answer or an expected value as the kind a question asks for.
pub fn read_value(kind: Kind, text: &str, field: &str) -> Result<Value, Error> {
    use crate::expr::{parse_number, parse_scalar_or_triple, parse_triple};
    Ok(match kind {
        Kind::Scalar => Value::Scalar(parse_number(text, field)?),
        Kind::Vector => Value::Vector(DVec3::from_array(parse_triple(text, field)?)),
        Kind::Colour => Value::Colour(Rgb::from_channels(parse_scalar_or_triple(text, field)?)),
        Kind::Boolean => Value::Boolean(match text.trim().to_lowercase().as_str() {
            "true" | "yes" => true,
            "false" | "no" => false,
            _ => {
                return Err(Error::Expression {
                    field: field.to_string(),
                    input: excerpt(text),
                    message: "expected true or false (or yes / no)".into(),
                });
            }
        }),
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
                format!(
                    "unknown quantity `{}`; expected one of: {}",
                    excerpt(name),
                    Quantity::list()
                ),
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
        let fail = |message: &str| self.fail_at(t.span(), "tolerance", message);
        let digits = |d: i64, low: i64| (low..=15).contains(&d).then_some(d as u32);
        match *t.get_ref() {
            RawTolerance {
                sigfigs: Some(d),
                decimals: None,
                relative: None,
                absolute: None,
            } => digits(d, 1)
                .map(|digits| Tolerance::SigFigs { sigfigs: digits })
                .ok_or_else(|| fail("sigfigs: expected a whole number from 1 to 15")),
            RawTolerance {
                decimals: Some(d),
                sigfigs: None,
                relative: None,
                absolute: None,
            } => digits(d, 0)
                .map(|digits| Tolerance::Decimals { decimals: digits })
                .ok_or_else(|| fail("decimals: expected a whole number from 0 to 15")),
            RawTolerance {
                sigfigs: None,
                decimals: None,
                relative,
                absolute,
            } => {
                let Tolerance::Relative {
                    relative: r,
                    absolute: a,
                } = Tolerance::DEFAULT
                else {
                    unreachable!("the default is relative")
                };
                let (relative, absolute) = (relative.unwrap_or(r), absolute.unwrap_or(a));
                if [relative, absolute].iter().any(|v| !v.is_finite() || *v < 0.0) {
                    return Err(fail("expected finite numbers ≥ 0"));
                }
                Ok(Tolerance::Relative { relative, absolute })
            }
            _ => Err(fail(
                "give one kind: { relative, absolute }, { sigfigs } or { decimals }",
            )),
        }
    }

    fn expected(&self, field: &Option<Field>, kind: Kind) -> Result<Option<Value>, Error> {
        let Some(f) = field else { return Ok(None) };
        let text = match f.get_ref() {
            RawValue::Boolean(b) => b.to_string(),
            other => other.written(&self.file.text[f.span()]),
        };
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
        let every_vertex = |f: fn(&crate::exercise::givens::VertexGiven) -> bool| {
            !givens.vertices.is_empty() && givens.vertices.iter().all(f)
        };
        match need {
            Need::Normal => givens.normal.is_some(),
            Need::Viewer => givens.viewer.is_some(),
            Need::Lights => !givens.lights.is_empty(),
            Need::AmbientIntensity => {
                givens.ambient_intensity.is_some() || givens.lights.iter().any(|l| !l.intensity.single)
            }
            Need::KA => givens.k_a.is_some() || every_vertex(|v| v.k_a.is_some()),
            Need::KD => givens.k_d.is_some() || every_vertex(|v| v.k_d.is_some()),
            Need::KS => givens.k_s.is_some() || every_vertex(|v| v.k_s.is_some()),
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
            Need::NormalOrPolygon => givens.normal.is_some() || givens.polygon.is_some(),
        }
    }

    fn check_needs(
        &self,
        quantity: Quantity,
        term: Quantity,
        conventions: &Conventions,
        givens: &Givens,
        vertex: Option<usize>,
    ) -> Result<(), Error> {
        let mut needs = quantity.needs(term);
        let polygon_normal = matches!(
            quantity,
            Quantity::FaceNormal | Quantity::Flat | Quantity::BackFacing
        );
        if conventions.face_normal == FaceNormal::VertexAverage && polygon_normal && givens.polygon.is_some()
        {
            needs.push(Need::VertexNormals);
        }
        for need in needs {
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
    /// The question as a student reads it: its `text`, or "What is <the quantity>?".
    pub fn prompt(&self) -> String {
        self.text
            .clone()
            .unwrap_or_else(|| format!("What is {}?", self.quantity.describe()))
    }

    fn parse(
        base: &Base,
        file_conventions: Conventions,
        spanned: &Spanned<RawQuestion>,
        n: usize,
    ) -> Result<Question, Error> {
        let file = base.file;
        let raw = spanned.get_ref();
        let p = Parse {
            file,
            span: spanned.span(),
            field: format!("questions[{n}] (id = {})", excerpt(raw.id.get_ref())),
        };
        let id = p.id(raw)?;
        let quantity = p.quantity(raw)?;
        let conventions = match &raw.conventions {
            Some(c) => conventions::read(
                file,
                file_conventions,
                c.get_ref(),
                &format!("{}.conventions", p.field),
            )?,
            None => file_conventions,
        };
        let (merged, givens) = match &raw.overrides {
            Some(over) => {
                let merged = base.raw.overridden_by(over);
                let givens = Reader::exact(file).givens(&merged)?;
                (Arc::new(merged), Arc::new(givens))
            }
            None => (base.raw.clone(), base.givens()?),
        };
        let term = p.term(raw, quantity)?;
        let vertex = p.index(&raw.vertex, "vertex", givens.vertices.len())?;
        if quantity == Quantity::VertexNormal && vertex.is_none() {
            return Err(p.fail("a vertex_normal question needs `vertex = k` (1-based)"));
        }
        p.check_needs(quantity, term, &conventions, &givens, vertex)?;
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
            conventions,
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

    /// The givens read again, values only, in another mode (`None` when they cannot be
    /// read that way).
    pub fn givens_read(&self, reading: Reading) -> Option<Givens> {
        let reader = Reader {
            source: &self.file,
            reading,
            exact: false,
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
                cut_to(
                    &file.text[span].split_whitespace().collect::<Vec<_>>().join(" "),
                    4 * ECHO_LIMIT
                )
            )
        })
        .collect()
}
