//! Diagnosis by re-rendering: which conventions (or mistakes) explain the image.
//!
//! In: the image, a [`Renderer`] of the scene, the claimed conventions and model, and the
//! named sets (plus a declared set, for a peer's render).
//! Out: [`Candidate`]s ranked by how much of the image they leave unexplained (covered
//! pixels not within 2/255, coverage mismatches included), then by coverage mismatch, then
//! by how few changes they make: every single change of one convention (or of the shading
//! model) that has an effect on this scene, the pairs of the four best, the named sets, and
//! a greedy search that adds one change at a time while it explains more (so combinations of
//! any size, such as OpenGL's five, are found). The best candidate is then pruned of the
//! changes that explain nothing.
//!
//! Nothing here claims a match: [`super::compare::Comparison::matches`] decides that.

use super::compare::{Comparison, compare};
use super::render::Renderer;
use crate::conventions::{Conventions, KEYS, NAMED};
use crate::picture::Canvas;
use crate::shading::ShadingModel;

/// One explanation tried: conventions and model, and how well the image follows them.
#[derive(Clone, Debug)]
pub struct Candidate {
    pub conventions: Conventions,
    pub model: ShadingModel,
    /// What differs from the claimed conventions and model (`key=value`, `model=…`).
    pub changes: Vec<String>,
    /// Named sets drawing the same picture.
    pub same_as: Vec<String>,
    pub comparison: Comparison,
    /// The candidate's picture (for FLIP and the figure).
    pub canvas: Canvas,
}

impl Candidate {
    /// `lecture`, or the changes joined (`specular=blinn + clamp=vertex`).
    pub fn name(&self) -> String {
        if self.changes.is_empty() {
            "as claimed".into()
        } else {
            self.changes.join(" + ")
        }
    }

    fn rank(&self) -> (u64, u64, u64, usize) {
        (
            self.comparison.unexplained,
            self.comparison.coverage.mismatch(),
            self.comparison.error_total,
            self.changes.len(),
        )
    }

    fn score(&self) -> Score {
        Score {
            covered: self.comparison.covered,
            unexplained: self.comparison.unexplained,
            mismatch: self.comparison.coverage.mismatch(),
            error_total: self.comparison.error_total,
        }
    }
}

/// How much of the image a candidate leaves unexplained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Score {
    covered: u64,
    unexplained: u64,
    mismatch: u64,
    error_total: u64,
}

/// Decrease of the total error that counts as explaining more when the same pixels stay
/// unexplained: this share of the total, and at least one 8-bit step per this many covered
/// pixels (smaller ones are noise: a spurious change moves a few values by one).
const ERROR_DECREASE: f64 = 0.02;
const PIXELS_PER_STEP: f64 = 100.0;

impl Score {
    /// Whether `self` explains the image better than `other`: fewer pixels unexplained, or
    /// as many with no more coverage mismatch and a clearly smaller total error.
    fn better_than(&self, other: &Score) -> bool {
        self.unexplained < other.unexplained
            || (self.unexplained == other.unexplained
                && self.mismatch <= other.mismatch
                && (self.error_total as f64)
                    < other.error_total as f64
                        - (ERROR_DECREASE * other.error_total as f64)
                            .max(other.covered as f64 / PIXELS_PER_STEP))
    }
}

/// A search step: one convention set to one value, or the model changed.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Change {
    Set(&'static str, &'static str),
    Model(ShadingModel),
}

/// What a change means as a mistake (or a convention), for people.
pub fn meaning(change: &str) -> String {
    let text = match change {
        "specular=blinn" => "Blinn–Phong (N·H) instead of Phong (V·R)",
        "specular=phong" => "Phong (V·R) instead of Blinn–Phong (N·H)",
        "specular_gate=false" => "specular not gated on N·L",
        "specular_gate=true" => "specular gated on N·L",
        "normalize=false" => "interpolated normals not renormalized",
        "normalize=true" => "interpolated normals renormalized",
        "clamp=vertex" => "vertex colours clamped before interpolation (GL)",
        "clamp=export" => "colours clamped only at export",
        "flat_rule=provoking" => "flat colour from the provoking (last) vertex, not the centre",
        "flat_rule=centre" => "flat colour at the polygon's centre",
        "flat_normal=provoking" => "flat shading with the vertex normal, not the face normal",
        "flat_normal=face" => "flat shading with the face normal",
        "interpolation=perspective" => "perspective-correct instead of screen-linear interpolation",
        "interpolation=linear" => "screen-linear instead of perspective-correct interpolation",
        "fill_rule=gl" => "GL's tie rule (bottom edges own their centres)",
        "fill_rule=top-left" => "the image-top tie rule (top edges own their centres)",
        "pixel_centre=integer" => "half-pixel offset (pixels sampled at their corners)",
        "pixel_centre=half" => "pixels sampled at their centres",
        "normals=uniform" => "vertex normals: the plain average of the face normals",
        "normals=area" => "area-weighted vertex normals",
        "normals=angle" => "angle-weighted vertex normals",
        "encoding=srgb" => "sRGB-encoded output (gamma applied)",
        "encoding=linear" => "linear output (no gamma)",
        "rows=bottom-up" => "y flipped (rows written bottom first)",
        "rows=top-down" => "rows written top first",
        "polygons=triangles" => "polygons split into triangles",
        "polygons=whole" => "polygons drawn whole",
        "model=flat" => "flat shading instead",
        "model=gouraud" => "Gouraud instead of Phong",
        "model=phong" => "Phong shading instead",
        other => return other.to_string(),
    };
    text.to_string()
}

/// Whether a convention can change the picture of this model (the others are not tried).
fn relevant(key: &str, model: ShadingModel) -> bool {
    match model {
        ShadingModel::Flat => !matches!(key, "normalize" | "interpolation" | "clamp"),
        ShadingModel::Gouraud => !matches!(key, "flat_rule" | "flat_normal" | "normalize"),
        ShadingModel::Phong => !matches!(key, "flat_rule" | "flat_normal" | "clamp"),
    }
}

/// Runs the search; the candidates come back ranked, best first, one per distinct picture.
pub fn diagnose(
    image: &Canvas,
    renderer: &mut Renderer,
    claimed: &Conventions,
    model: ShadingModel,
    declared: Option<&Conventions>,
) -> crate::Result<Vec<Candidate>> {
    let mut search = Search {
        image,
        renderer,
        claimed: *claimed,
        model,
        tried: Vec::new(),
    };
    let base = search.try_changes(&[])?;
    // Every single change that makes a difference to the picture.
    let mut singles: Vec<(Change, u64)> = Vec::new();
    for change in single_changes(claimed, model) {
        if let Some(c) = search.try_changes(&[change])?
            && base.as_ref().is_none_or(|b| b.canvas != c.canvas)
        {
            singles.push((change, c.comparison.unexplained));
        }
    }
    singles.sort_by_key(|s| s.1);
    let effective: Vec<Change> = singles.iter().map(|s| s.0).collect();
    // The likely pairs: the four best singles two by two.
    let top: Vec<Change> = effective.iter().take(4).copied().collect();
    for (i, &a) in top.iter().enumerate() {
        for &b in &top[i + 1..] {
            search.try_changes(&[a, b])?;
        }
    }
    // The named sets (and the declared one).
    let mut sets: Vec<(String, Conventions)> = NAMED
        .iter()
        .filter_map(|(name, _, _)| Conventions::named(name).map(|c| (name.to_string(), c)))
        .collect();
    if let Some(d) = declared {
        sets.push(("declared".into(), *d));
    }
    for (_, set) in &sets {
        search.try_conventions(set, model)?;
    }
    // Greedy: from the best so far, add the change that explains most, while one does.
    let mut current = search.best_changes();
    for _ in 0..KEYS.len() {
        let now = search.score(&current)?;
        let mut best: Option<(Vec<Change>, Score)> = None;
        for &change in &effective {
            if current.iter().any(|c| same_slot(*c, change)) {
                continue;
            }
            let mut next = current.clone();
            next.push(change);
            let score = search.score(&next)?;
            if score.better_than(&now) && best.as_ref().is_none_or(|b| score.better_than(&b.1)) {
                best = Some((next, score));
            }
        }
        match best {
            Some((next, _)) => current = next,
            None => break,
        }
    }
    // Prune the changes that explain nothing from the best candidate (each pruned one is
    // tried, so it is ranked with the rest).
    let mut best = search.best_changes();
    let mut i = 0;
    while i < best.len() {
        let mut without = best.clone();
        without.remove(i);
        match search.score(&best)?.better_than(&search.score(&without)?) {
            true => i += 1,
            false => best = without,
        }
    }
    let mut ranked = search.tried;
    for candidate in &mut ranked {
        for (name, set) in &sets {
            if candidate.conventions == *set && candidate.model == model {
                candidate.same_as.push(name.clone());
            }
        }
    }
    ranked.sort_by_key(Candidate::rank);
    // The search's answer first: the pruned best (a candidate ranked above it by a total
    // error smaller by less than ERROR_DECREASE has a change that explains nothing).
    let (answer, answer_model) = search_apply(claimed, model, &best);
    if let Some(i) = ranked
        .iter()
        .position(|c| c.conventions == answer && c.model == answer_model)
    {
        let first = ranked.remove(i);
        ranked.insert(0, first);
    }
    // One candidate per picture: the one with the fewest changes, with every named set that
    // draws the same picture.
    let mut distinct: Vec<Candidate> = Vec::new();
    for candidate in ranked {
        match distinct
            .iter_mut()
            .find(|d| d.canvas == candidate.canvas && d.model == candidate.model)
        {
            Some(kept) => {
                let mut names = std::mem::take(&mut kept.same_as);
                names.extend(candidate.same_as.iter().cloned());
                if candidate.changes.len() < kept.changes.len() {
                    *kept = candidate;
                }
                kept.same_as = names;
            }
            None => distinct.push(candidate),
        }
    }
    Ok(distinct)
}

/// The claimed conventions and model with `changes` made.
fn search_apply(
    claimed: &Conventions,
    model: ShadingModel,
    changes: &[Change],
) -> (Conventions, ShadingModel) {
    let (mut c, mut m) = (*claimed, model);
    for change in changes {
        match *change {
            Change::Set(key, value) => c.set(key, value).expect("values from the key table"),
            Change::Model(other) => m = other,
        }
    }
    (c, m)
}

/// Whether two changes set the same convention (or both the model).
fn same_slot(a: Change, b: Change) -> bool {
    match (a, b) {
        (Change::Set(k, _), Change::Set(l, _)) => k == l,
        (Change::Model(_), Change::Model(_)) => true,
        _ => false,
    }
}

/// Every value of every relevant convention other than the claimed one, and the other models.
fn single_changes(claimed: &Conventions, model: ShadingModel) -> Vec<Change> {
    let mut changes = Vec::new();
    for key in KEYS.iter().filter(|k| relevant(k.key, model)) {
        for value in key.values.iter().filter(|v| **v != claimed.get(key.key)) {
            changes.push(Change::Set(key.key, value));
        }
    }
    for other in ShadingModel::ALL.into_iter().filter(|m| *m != model) {
        changes.push(Change::Model(other));
    }
    changes
}

struct Search<'a> {
    image: &'a Canvas,
    renderer: &'a mut Renderer,
    claimed: Conventions,
    model: ShadingModel,
    tried: Vec<Candidate>,
}

impl Search<'_> {
    fn try_changes(&mut self, changes: &[Change]) -> crate::Result<Option<Candidate>> {
        let (c, model) = search_apply(&self.claimed, self.model, changes);
        self.try_conventions(&c, model)
    }

    /// Renders and compares (once per conventions and model); `None` if it cannot be drawn.
    fn try_conventions(&mut self, c: &Conventions, model: ShadingModel) -> crate::Result<Option<Candidate>> {
        if let Some(done) = self
            .tried
            .iter()
            .find(|t| t.conventions == *c && t.model == model)
        {
            return Ok(Some(done.clone()));
        }
        let reference = self.renderer.reference(c, model)?;
        let comparison = compare(self.image, &reference);
        let mut changes = c.differences(&self.claimed);
        if model != self.model {
            changes.push(format!("model={}", model.name()));
        }
        let candidate = Candidate {
            conventions: *c,
            model,
            changes,
            same_as: Vec::new(),
            comparison,
            canvas: reference.canvas,
        };
        self.tried.push(candidate.clone());
        Ok(Some(candidate))
    }

    fn score(&mut self, changes: &[Change]) -> crate::Result<Score> {
        let candidate = self.try_changes(changes)?;
        Ok(candidate.expect("every candidate is drawn").score())
    }

    /// The changes of the best candidate tried so far, as search steps.
    fn best_changes(&self) -> Vec<Change> {
        // The best by score; among those no better than each other, the fewest changes.
        let mut best = &self.tried[0];
        for c in &self.tried {
            let (a, b) = (c.score(), best.score());
            if a.better_than(&b) || (!b.better_than(&a) && c.rank() < best.rank()) {
                best = c;
            }
        }
        let mut changes: Vec<Change> = KEYS
            .iter()
            .filter(|k| best.conventions.get(k.key) != self.claimed.get(k.key))
            .map(|k| {
                let value = k
                    .values
                    .iter()
                    .find(|v| **v == best.conventions.get(k.key))
                    .expect("a value");
                Change::Set(k.key, value)
            })
            .collect();
        if best.model != self.model {
            changes.push(Change::Model(best.model));
        }
        changes
    }
}
